"""Oracle labels of a frame, computed from the task model and the planners, never hand-typed.

The rule, in order:

1. **Subtask conflict**: :func:`~overcooked_pz.tasks.subtasks_conflict` of the two goals. One agent
   must change subtask; each option keeps one goal and replaces the other by a valid subtask that
   no longer conflicts, costed by :func:`~overcooked_pz.tasks.estimate_delivery_time` (the
   estimate :func:`~overcooked_pz.tasks.optimal_assignment` minimises, restricted to pairs that
   keep one of the two goals). The cheaper side adapts; equal best costs are "both".
   A frame where neither goal is useful even alone (e.g. both fetch an onion the pots no longer
   need) is ill-posed (:func:`ill_posed`): no side "should" change, so it is no benchmark frame.
2. **Path conflict**: the two greedy BFS paths (:attr:`Situation.paths`; ties broken as the
   greedy agent breaks them, see :mod:`~overcooked_pz.planning.bfs`) collide under the kitchen's
   rule (:func:`~overcooked_pz.planning.first_collision`), where the agent that finishes first
   does not stand on its goal forever: after its interact it steps out of the partner's way if it
   can (:func:`expected_paths`, :func:`~overcooked_pz.planning.adaptation.step_aside`). Options are
   :func:`~overcooked_pz.planning.adaptation_plans` of each agent (go to a temporary cell, wait,
   continue), team cost = the plan's cost plus the partner's arrival on its unchanged path (as in
   :func:`~overcooked_pz.planning.best_adaptation`); the cheaper side adapts, ties are "both".
   :func:`~overcooked_pz.planning.cbs` gives the minimum total cost any joint plan could reach,
   recorded as ``cbs_cost`` (a lower bound of every option's cost).
3. Otherwise **no adaptation**.

"self" means the robot adapts, "other" the human (the robot must instruct it), "both" either at
equal cost; on "both" the oracle's own plan is the robot's (it costs the human nothing).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.constants import Pos
from overcooked_pz.planning import NoPlanError, adaptation_plans, arrival, cbs, first_collision
from overcooked_pz.planning.adaptation import step_aside
from overcooked_pz.state import Obj
from overcooked_pz.tasks import (
    DELIVER_SOUP,
    DROP_ITEM,
    PICKUP_DISH,
    PICKUP_ITEM,
    PICKUP_ONION,
    PICKUP_TOMATO,
    POT_INGREDIENT,
    SERVE_SOUP,
    START_COOKING,
    Conflict,
    Subtask,
    estimate_delivery_time,
    ingredient_needs,
    interact_cost,
    subtasks_conflict,
    valid_subtasks,
)

ConflictKind = Literal["subtask", "path"]
Who = Literal["self", "other", "both"]
Adapting = Literal["robot", "human"]
LABEL_TYPES: tuple[str, ...] = (
    "no_adapt",
    "subtask_self",
    "subtask_other",
    "subtask_both",
    "path_self",
    "path_other",
    "path_both",
)
"""Every label type, the balance classes of the generator."""
NO_ADAPTATION = "No adaptation"
DROP_CANDIDATES = 2
"""Drops costed per agent (its nearest empty counters), as in ``optimal_assignment``."""


@dataclass(frozen=True)
class Option:
    """One valid way to resolve the conflict: who adapts, to what, at what team cost."""

    adapting: Adapting
    cost: float
    instruction: str
    intent: Mapping[str, Any]
    goals: tuple[Subtask, Subtask] | None = None
    """Subtask options: the new goal pair (indexed by player)."""
    temp_cell: Pos | None = None
    """Path options: the adapting agent's temporary cell."""
    wait: int = 0
    cells: tuple[Pos, ...] = ()
    """Path options: the adapting agent's timed cells (go, wait, continue)."""

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"adapting": self.adapting, "cost": self.cost, "instruction": self.instruction}
        out["intent"] = dict(self.intent)
        if self.goals is not None:
            out["goals"] = [str(g) for g in self.goals]
        if self.temp_cell is not None:
            out["temp_cell"], out["wait"] = list(self.temp_cell), self.wait
        return out


@dataclass(frozen=True)
class Label:
    """The oracle's answer for one situation. ``type`` is one of :data:`LABEL_TYPES` (or
    ``path_none`` when no single agent can give way: such frames are not benchmark material)."""

    conflict: ConflictKind | None
    who: Who | None
    instruction: str
    intent: Mapping[str, Any]
    reason: str
    plan: Option | None = None
    alternatives: tuple[Option, ...] = ()
    cbs_cost: int | None = None

    @property
    def adapt(self) -> bool:
        return self.conflict is not None

    @property
    def type(self) -> str:
        if self.conflict is None:
            return "no_adapt"
        return f"{self.conflict}_{self.who or 'none'}"

    @property
    def resolvable(self) -> bool:
        return self.conflict is None or self.who is not None

    def to_dict(self) -> dict[str, Any]:
        """The label as stored in a frame's ``expected`` and printed by ``scenarios label``."""
        out: dict[str, Any] = {
            "type": self.type,
            "adapt": self.adapt,
            "conflict": self.conflict,
            "who": self.who,
            "instruction": self.instruction,
            "intent": dict(self.intent),
            "reason": self.reason,
        }
        if self.plan is not None:
            out["plan"] = self.plan.to_dict()
        if self.cbs_cost is not None:
            out["cbs_cost"] = self.cbs_cost
        out["alternatives"] = [o.to_dict() for o in self.alternatives]
        return out

    def summary(self) -> dict[str, Any]:
        """What a curated file keeps as ``expected``: type and instruction."""
        return {"type": self.type, "instruction": self.instruction}


# ------------------------------------------------------------------ instructions


def _held_word(held: Obj | None) -> str:
    return "item" if held is None else held.name


def subtask_phrase(subtask: Subtask, held: Obj | None = None) -> str:
    """A subtask as the verb phrase of an instruction, e.g. ``drop the onion onto the counter at (3, 0)``.
    ``held`` names the object: the one carried, or for a counter pickup the one lying there."""
    at = "" if subtask.target is None else f" at ({subtask.target[0]}, {subtask.target[1]})"
    kind = subtask.kind
    phrases = {
        PICKUP_ONION: "pick up the onion",
        PICKUP_TOMATO: "pick up the tomato",
        PICKUP_DISH: "pick up the dish",
        POT_INGREDIENT: f"put the {_held_word(held)} into the pot{at}",
        START_COOKING: f"start cooking the pot{at}",
        SERVE_SOUP: f"serve the soup from the pot{at}",
        DELIVER_SOUP: f"deliver the soup{at}",
        DROP_ITEM: f"drop the {_held_word(held)} onto the counter{at}",
        PICKUP_ITEM: f"pick up the {_held_word(held)} from the counter{at}",
    }
    return phrases[kind]


def subtask_instruction(adapting: Adapting, subtask: Subtask, held: Obj | None) -> str:
    """``Please pick up the dish`` (to the human) or ``I will pick up the dish`` (the robot)."""
    phrase = subtask_phrase(subtask, held)
    return f"Please {phrase}" if adapting == "human" else f"I will {phrase}"


def path_instruction(adapting: Adapting, cell: Pos) -> str:
    """The paper's two forms: ``I will adapt to location [x, y]`` / ``Could you adapt to location [x, y]?``."""
    where = f"[{cell[0]}, {cell[1]}]"
    return f"I will adapt to location {where}" if adapting == "robot" else f"Could you adapt to location {where}?"


def subtask_intent(adapting: Adapting, subtask: Subtask) -> dict[str, Any]:
    target = None if subtask.target is None else list(subtask.target)
    return {"action": "change_subtask", "agent": adapting, "subtask": subtask.kind, "target": target}


def path_intent(adapting: Adapting, cell: Pos) -> dict[str, Any]:
    return {"action": "adapt_to", "agent": adapting, "cell": list(cell)}


NONE_INTENT: Mapping[str, Any] = {"action": "none"}


# ------------------------------------------------------------------ conflicts


def subtask_conflict(situation: Situation) -> Conflict | None:
    """The recipe-DAG conflict between the two goals, if any."""
    s = situation
    return subtasks_conflict(s.layout, s.state, s.goals[0], s.goals[1])


def expected_paths(situation: Situation) -> tuple[tuple[Pos, ...], tuple[Pos, ...]]:
    """Both timed paths as the agents will walk them: the greedy paths, the one that ends first
    continued by :func:`~overcooked_pz.planning.adaptation.step_aside` (after its interact a
    real agent moves on rather than blocking its goal cell for ever)."""
    a, b = situation.paths
    if any(p is None for p in situation.plans) or len(a) == len(b):
        return a, b
    if len(a) < len(b):
        return step_aside(situation.layout, a, b), b
    return a, step_aside(situation.layout, b, a)


def paths_collide(situation: Situation) -> bool:
    """Whether the agents' expected paths collide (unreachable goals never count as a path conflict)."""
    if any(p is None for p in situation.plans):
        return False
    return first_collision(*expected_paths(situation)) is not None


def _dishes_wanted(situation: Situation) -> int:
    s = situation
    soups = sum(1 for p in s.layout.pots if s.state.objects.get(p) is not None)
    out = sum(1 for p in s.state.players if p.held is not None and p.held.name == "dish")
    out += sum(1 for pos, o in s.state.objects.items() if o.name == "dish" and pos not in s.layout.pots)
    return soups - out


def useful_alone(situation: Situation, agent: int) -> bool:
    """Whether ``agent``'s goal would be useful with no partner: a fetched ingredient some idle pot
    still needs, a dish some soup still needs; other kinds are useful when valid."""
    s = situation
    goal = s.goals[agent]
    if goal.kind in (PICKUP_ONION, PICKUP_TOMATO):
        return ingredient_needs(s.layout, s.state)[goal.item] >= 1
    if goal.kind == PICKUP_DISH:
        return _dishes_wanted(s) >= 1
    return True


def ill_posed(situation: Situation) -> str | None:
    """Why a subtask-conflict frame asks a question with no right answer (neither goal is useful
    even alone, so no side "should" change), or None when it is well posed."""
    if subtask_conflict(situation) is None or any(useful_alone(situation, i) for i in range(2)):
        return None
    s = situation
    return f"neither {s.goals[0]} nor {s.goals[1]} is useful on its own"


def assess(situation: Situation) -> ConflictKind | None:
    """The monitor's question only (cheap): which conflict, if any."""
    if subtask_conflict(situation) is not None:
        return "subtask"
    return "path" if paths_collide(situation) else None


# ------------------------------------------------------------------ subtask options


def subtask_options(situation: Situation, agent: int) -> list[Option]:
    """Every valid replacement of ``agent``'s goal that no longer conflicts with the partner's
    unchanged goal, cheapest team cost first."""
    s = situation
    player = s.state.players[agent]
    valid = [g for g in valid_subtasks(s.layout, s.state, agent) if g != s.goals[agent]]
    drops = sorted((g for g in valid if g.kind == DROP_ITEM), key=lambda g: interact_cost(s.layout, player, g.target))
    candidates = [g for g in valid if g.kind != DROP_ITEM] + drops[:DROP_CANDIDATES]
    adapting: Adapting = "robot" if agent == s.robot else "human"
    out = []
    for goal in candidates:
        pair = (goal, s.goals[1]) if agent == 0 else (s.goals[0], goal)
        if subtasks_conflict(s.layout, s.state, pair[0], pair[1]) is not None:
            continue
        cost = estimate_delivery_time(s.layout, s.state, pair)
        obj = s.state.objects.get(goal.target) if goal.kind == PICKUP_ITEM and goal.target else player.held
        instruction = subtask_instruction(adapting, goal, obj)
        out.append(Option(adapting, cost, instruction, subtask_intent(adapting, goal), goals=pair))
    out.sort(key=lambda o: (o.cost, str(o.goals)))
    return out


def _winner(robot_best: float, human_best: float) -> Who | None:
    if robot_best == math.inf and human_best == math.inf:
        return None
    if robot_best == human_best:
        return "both"
    return "self" if robot_best < human_best else "other"


def _label_subtask(situation: Situation, conflict: Conflict) -> Label:
    s = situation
    mine, theirs = subtask_options(s, s.robot), subtask_options(s, s.human)
    best_r = mine[0].cost if mine else math.inf
    best_h = theirs[0].cost if theirs else math.inf
    who = _winner(best_r, best_h)
    reason = f"{conflict.kind}: {conflict.reason}"
    alternatives = tuple(sorted(mine + theirs, key=lambda o: (o.cost, o.adapting != "robot", str(o.goals))))
    if who is None:
        return Label("subtask", None, NO_ADAPTATION, NONE_INTENT, reason + "; no valid replacement", None, ())
    plan = theirs[0] if who == "other" else mine[0]
    return Label("subtask", who, plan.instruction, plan.intent, reason, plan, alternatives)


# ------------------------------------------------------------------ path options


def path_options(situation: Situation, agent: int, blocked: bool = False) -> list[Option]:
    """Every collision-free "go to a temporary cell, wait, continue" plan of ``agent`` against the
    partner's unchanged greedy path, cheapest team cost first; with ``blocked``, the plans that
    cannot clear the partner instead (cost infinite), nearest temporary cell first."""
    s = situation
    paths = s.paths
    goals = tuple(p[-1] for p in paths)
    partner_arrival = arrival(paths[1 - agent], goals[1 - agent])
    adapting: Adapting = "robot" if agent == s.robot else "human"
    out = []
    for plan in adaptation_plans(s.layout, paths, agent, goals=goals):
        if plan.collides != blocked:
            continue
        cost = math.inf if blocked else plan.cost + partner_arrival
        out.append(
            Option(
                adapting,
                cost,
                path_instruction(adapting, plan.temp_cell),
                path_intent(adapting, plan.temp_cell),
                temp_cell=plan.temp_cell,
                wait=plan.wait,
                cells=plan.cells,
            )
        )
    out.sort(key=(lambda o: (len(o.cells), o.temp_cell)) if blocked else _path_order)
    return out


def _path_order(option: Option) -> tuple[float, float, Pos]:
    """Cheapest team cost first; among equals the fewest moves (waiting near the way beats a long
    walk, which is what a person asked to give way would expect), then by cell."""
    return (option.cost, option.cost - option.wait, option.temp_cell or (0, 0))


def cbs_cost(situation: Situation, time_limit: float = 2.0) -> int | None:
    """The minimum total cost of any collision-free joint plan to the two goal cells (None: none
    within the budget, e.g. both agents need one cell)."""
    paths = situation.paths
    try:
        return cbs(situation.layout, [p[0] for p in paths], [p[-1] for p in paths], time_limit=time_limit).cost
    except NoPlanError:
        return None


def _label_path(situation: Situation, with_cbs: bool) -> Label:
    s = situation
    mine, theirs = path_options(s, s.robot), path_options(s, s.human)
    best_r = mine[0].cost if mine else math.inf
    best_h = theirs[0].cost if theirs else math.inf
    who = _winner(best_r, best_h)
    hit = first_collision(*expected_paths(s))
    assert hit is not None
    reason = f"greedy paths collide at t={hit.time} ({hit.kind} at {list(hit.cells[0])}/{list(hit.cells[1])})"
    bound = cbs_cost(s) if with_cbs else None
    alternatives = tuple(sorted(mine + theirs, key=lambda o: (o.cost, o.adapting != "robot", *_path_order(o)[1:])))
    if who is None:
        return Label("path", None, NO_ADAPTATION, NONE_INTENT, reason + "; no agent can give way", None, (), bound)
    plan = theirs[0] if who == "other" else mine[0]
    return Label("path", who, plan.instruction, plan.intent, reason, plan, alternatives, bound)


# ------------------------------------------------------------------ the label


def label(situation: Situation, *, with_cbs: bool = True) -> Label:
    """The oracle label of a situation (see the module docstring for the rule)."""
    conflict = subtask_conflict(situation)
    if conflict is not None:
        return _label_subtask(situation, conflict)
    if paths_collide(situation):
        return _label_path(situation, with_cbs)
    return Label(None, None, NO_ADAPTATION, NONE_INTENT, "goals compatible and greedy paths do not collide")
