"""The centralized joint planner: one planner controls both players, the ceiling of each layout.

Why it is a ceiling rather than a partner: it sees both players' next subtasks and plans both
paths together, so it never picks a pair of jobs whose paths cannot both be walked, and no
player ever waits on the other by accident. Each tick it

1. keeps the committed pair of subtasks until the kitchen's task state changes (something picked
   up, put down, cooked, delivered) or a committed subtask stops being valid, then re-assigns:
   every non-conflicting pair of the players' greedy options (or parking; hand-offs over
   counters only when nothing else is feasible), in order of estimated time to the next
   delivery (:func:`~overcooked_pz.tasks.estimate_delivery_time`), each planned jointly with
   :func:`~overcooked_pz.planning.cbs` to the subtasks' stand cells (a player without a subtask
   parks where it costs its partner least), the first ``candidates`` feasible pairs compared by
   estimate plus the delay the joint plan adds;
2. replans the two paths with CBS from where the players stand, and plays its own player's
   next step: a move, a wait, a turn towards the target, or the interact.

With ``check_horizon`` (default 400, 0 = off), before the first move both seats play the whole
team forward through the rules, :func:`~overcooked_pz.rules.step`, for that many ticks: the joint
plan and the trivial teams (both greedy; one standing still, or parked out of the other's work
routes, while the other works greedily, each way round), the greedy seats seeded as the runner
seeds players. The team then plays the strategy that scored most (ties keep the joint plan), so the ceiling is never below a trivial
team on the same seed over the checked horizon.

Both seats run this same deterministic computation on the same states, so they agree without
talking (CBS is bounded by expanded nodes, never by wall time, for that reason). Use it in
both seats: ``partners: [{name: joint}, {name: joint}]``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from baselines.greedy import GreedyAgent, waiting_cells
from baselines.simple import ParkAgent, StayAgent
from overcooked_pz.constants import ACTION_INTERACT, ACTION_STAY, DIRECTION_ACTION, DIRECTIONS, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import distances
from overcooked_pz.planning.cbs import NoPlanError, cbs
from overcooked_pz.policy import Policy
from overcooked_pz.rollout import Rollout as Played
from overcooked_pz.rollout import Team, best_strategy
from overcooked_pz.state import OvercookedState, Soup
from overcooked_pz.tasks import (
    DROP_ITEM,
    PICKUP_ITEM,
    Subtask,
    choice_order,
    estimate_delivery_time,
    greedy_choices,
    interact_cost,
    region,
    stand_cells,
    subtasks_conflict,
    valid_subtasks,
)

PARKING_CANDIDATES = 6
"""Cells an idle player considers to park on (its own cell first, then the nearest quiet cells)."""
IDLE_COST = 40.0
"""The first-step cost given to parking, so that a player only idles when its work would delay
the team's next delivery."""
HANDOFF_COST = 20.0
"""Extra first-step cost of a hand-off over a counter that the greedy rules did not propose."""
TIE_WEIGHT = 0.01
"""Weight of the summed first-step costs beside the estimated time to the next delivery."""
CBS_NODES = 400
"""Constraint-tree nodes per joint plan: bounded by count, so both seats compute the same plan."""


@dataclass(frozen=True)
class JointPlan:
    """The committed pair of subtasks and the stand (or parking) cell of each player."""

    subtasks: tuple[Subtask | None, Subtask | None]
    goals: tuple[Pos, Pos]
    score: float


def task_signature(state: OvercookedState) -> tuple[Any, ...]:
    """What the task assignment depends on: held items and objects, not cooking progress (a soup
    counts as cooking or ready)."""
    held = tuple(p.held.name if p.held else None for p in state.players)
    objects = []
    for pos, obj in sorted(state.objects.items()):
        if isinstance(obj, Soup):
            objects.append((pos, obj.name, obj.ingredients, obj.is_idle, obj.is_ready))
        else:
            objects.append((pos, obj.name))
    return held, tuple(objects)


def parking_cells(layout: Layout, position: Pos) -> list[Pos]:
    """The player's own cell, then the nearest quiet cells of its region; in corridors with no
    quiet cell, the nearest cells of any kind (a dead end or a bend out of the partner's way)."""
    dist = distances(layout, position)
    quiet = sorted((c for c in waiting_cells(layout, position) if c != position), key=lambda c: (dist.get(c, 99), c))
    near = sorted((c for c in dist if c != position and c not in quiet), key=lambda c: (dist[c], c))
    return [position, *(quiet + near)[: PARKING_CANDIDATES - 1]]


def joint_paths(layout: Layout, starts: tuple[Pos, Pos], goals: tuple[Pos, Pos]) -> tuple[tuple[Pos, ...], ...] | None:
    """Both players' collision-free timed paths (None when CBS finds none within its node budget)."""
    if goals[0] == goals[1]:
        return None
    try:
        result = cbs(layout, starts=list(starts), goals=list(goals), max_nodes=CBS_NODES, time_limit=60.0)
    except NoPlanError:
        return None
    return tuple(tuple(path) for path in result.paths)


class PathCache:
    """Joint paths of one layout by (starts, goals): the assignment and the step ask for the same
    plans many times within an episode."""

    def __init__(self, layout: Layout, size: int = 4096) -> None:
        self.layout = layout
        self._paths = lru_cache(maxsize=size)(lambda starts, goals: joint_paths(layout, starts, goals))

    def __call__(self, starts: tuple[Pos, Pos], goals: tuple[Pos, Pos]) -> tuple[tuple[Pos, ...], ...] | None:
        return self._paths(starts, goals)


def _goal_options(layout: Layout, state: OvercookedState, agent: int, subtask: Subtask | None) -> list[Pos]:
    position = state.players[agent].position
    if subtask is None or subtask.target is None:
        return parking_cells(layout, position)
    return list(stand_cells(layout, subtask.target, region(layout, position)))


def plan_pair(
    paths_of: PathCache, state: OvercookedState, pair: tuple[Subtask | None, Subtask | None], estimate: float
) -> JointPlan | None:
    """The best stand / parking cells for ``pair`` and its score: the estimated time to the next
    delivery plus what the joint paths add to the players' separate shortest walks."""
    layout = paths_of.layout
    starts = (state.players[0].position, state.players[1].position)
    dist = [distances(layout, s) for s in starts]
    best: JointPlan | None = None
    for g0 in _goal_options(layout, state, 0, pair[0]):
        for g1 in _goal_options(layout, state, 1, pair[1]):
            paths = paths_of(starts, (g0, g1))
            if paths is None:
                continue
            delay = 0.0
            for k, (goal, path) in enumerate(zip((g0, g1), paths)):
                if pair[k] is not None:
                    delay += _arrival(path) - dist[k].get(goal, math.inf)
                else:
                    delay += 0.1 * _arrival(path)  # idle: parking close by is cheaper
            score = estimate + delay
            if best is None or score < best.score:
                best = JointPlan(pair, (g0, g1), score)
    return best


def _arrival(path: Sequence[Pos]) -> int:
    """Steps until the path reaches its last cell for good."""
    last = len(path) - 1
    while last > 0 and path[last - 1] == path[-1]:
        last -= 1
    return last


def candidate_pairs(
    layout: Layout, state: OvercookedState, old_dynamics: bool = False, handoffs: bool = False
) -> list[tuple[tuple[Subtask | None, Subtask | None], float]]:
    """Every non-conflicting pair of the players' greedy options (or parking), with its estimated
    time to the next delivery, best first. The greedy rules propose the jobs (so counters are used
    for hand-offs only where a kitchen needs them); the joint planner chooses among them."""
    options: list[list[tuple[Subtask | None, float]]] = []
    for agent in (0, 1):
        choices = sorted(greedy_choices(layout, state, agent, old_dynamics), key=choice_order)
        extra = _extra_handoffs(layout, state, agent, choices, old_dynamics) if handoffs else []
        options.append([*choices, *extra, (None, IDLE_COST)])
    pairs = []
    for a, cost_a in options[0]:
        for b, cost_b in options[1]:
            if subtasks_conflict(layout, state, a, b) is not None:
                continue
            estimate = estimate_delivery_time(layout, state, (a, b), old_dynamics)
            # Ties on the next delivery are common (the other player's job does not change it):
            # then the cheaper first steps win, so nobody idles while there is work.
            pairs.append(((a, b), estimate + TIE_WEIGHT * (cost_a + cost_b)))
    pairs.sort(key=lambda p: (p[1], str(p[0])))
    return pairs


def _extra_handoffs(
    layout: Layout,
    state: OvercookedState,
    agent: int,
    choices: Sequence[tuple[Subtask, float]],
    old_dynamics: bool,
) -> list[tuple[Subtask, float]]:
    """Hand-offs the greedy rules do not offer in a connected kitchen: put the held item on one of
    the two nearest free counters reachable from two sides, or take an item off a counter. In a 1-wide corridor they are
    the only way past the partner; their extra cost keeps them for when nothing else is feasible."""
    player = state.players[agent]
    proposed = {s for s, _ in choices}
    extra: list[tuple[Subtask, float]] = []
    valid = [s for s in valid_subtasks(layout, state, agent, old_dynamics) if s not in proposed]
    drops = [s for s in valid if s.kind == DROP_ITEM and _between_cells(layout, s.target)]
    drops.sort(key=lambda s: (interact_cost(layout, player, s.target), s.sort_key))
    extra += [(s, interact_cost(layout, player, s.target) + HANDOFF_COST) for s in drops[:2]]
    pickups = [s for s in valid if s.kind == PICKUP_ITEM]
    extra += [(s, interact_cost(layout, player, s.target) + HANDOFF_COST) for s in pickups]
    return extra


def _between_cells(layout: Layout, counter: Pos | None) -> bool:
    """Whether a counter can be reached from two sides (a hand-off spot between two corridors)."""
    assert counter is not None
    return sum((counter[0] + dx, counter[1] + dy) in layout.floor for dx, dy in DIRECTIONS) >= 2


def assign(paths_of: PathCache, state: OvercookedState, old_dynamics: bool = False, candidates: int = 6) -> JointPlan:
    """The committed pair for this state: the best of the first ``candidates`` feasible pairs of
    the greedy options; only when those leave both players idle, hand-offs over counters too."""
    for handoffs in (False, True):
        plans: list[JointPlan] = []
        for pair, estimate in candidate_pairs(paths_of.layout, state, old_dynamics, handoffs):
            plan = plan_pair(paths_of, state, pair, estimate)
            if plan is not None:
                plans.append(plan)
            if len(plans) >= candidates:
                break
        best = min(plans, key=lambda p: (p.score, str(p.subtasks))) if plans else None
        if best is not None and best.subtasks != (None, None):
            return best
    return best or JointPlan((None, None), starts_of(state), math.inf)


def starts_of(state: OvercookedState) -> tuple[Pos, Pos]:
    return state.players[0].position, state.players[1].position


def still_valid(layout: Layout, state: OvercookedState, plan: JointPlan, old_dynamics: bool) -> bool:
    """Whether each committed subtask is still among the player's valid subtasks."""
    for agent, subtask in enumerate(plan.subtasks):
        if subtask is not None and subtask not in valid_subtasks(layout, state, agent, old_dynamics):
            return False
    return True


def next_action(paths_of: PathCache, state: OvercookedState, plan: JointPlan, agent: int) -> int:
    """The player's action this tick: follow the joint path; at the stand cell turn to the target,
    then interact."""
    paths = paths_of(starts_of(state), plan.goals)
    player = state.players[agent]
    if paths is None:
        return ACTION_STAY
    path = paths[agent]
    nxt = path[1] if len(path) > 1 else path[0]
    if nxt != player.position:
        return DIRECTION_ACTION[(nxt[0] - player.position[0], nxt[1] - player.position[1])]
    subtask = plan.subtasks[agent]
    if subtask is None or subtask.target is None or player.position != plan.goals[agent]:
        return ACTION_STAY
    facing = (subtask.target[0] - player.position[0], subtask.target[1] - player.position[1])
    if player.orientation == facing:
        return ACTION_INTERACT
    return DIRECTION_ACTION[facing]


STRATEGIES: tuple[tuple[str, str], ...] = (
    ("joint", "joint"),
    ("greedy", "greedy"),
    ("stay", "greedy"),
    ("greedy", "stay"),
    ("park", "greedy"),
    ("greedy", "park"),
)
"""The team strategies the rollout check compares, in tie-break order (the joint plan first)."""


@dataclass(frozen=True)
class Rollout:
    """The checked team strategy and its game played forward (states met, joint actions, score)."""

    strategy: tuple[str, str]
    played: Played


def _seat(layout: Layout, name: str, index: int, base_seed: int, candidates: int, old_dynamics: bool) -> Policy:
    if name == "joint":
        policy: Policy = JointPlanner(candidates, old_dynamics, check_horizon=0)
    elif name == "greedy":
        policy = GreedyAgent(old_dynamics=old_dynamics)
    elif name == "park":
        policy = ParkAgent()
    else:
        policy = StayAgent()
    policy.reset(layout, index, base_seed + index)
    return policy


@dataclass(frozen=True)
class CheckSpec:
    """What a rollout check depends on besides the layout and state."""

    base_seed: int
    candidates: int
    old_dynamics: bool
    horizon: int


def check_rollouts(layout: Layout, state: OvercookedState, spec: CheckSpec) -> Rollout:
    """Every strategy of :data:`STRATEGIES` played ``horizon`` ticks from ``state``
    (:func:`~overcooked_pz.rollout.best_strategy`): the best (ties: the earliest), recorded."""

    def team(strategy: tuple[str, str], k: int) -> Team:
        return Team(
            [
                _seat(layout, name, i, spec.base_seed, spec.candidates, spec.old_dynamics)
                for i, name in enumerate(strategy)
            ]
        )

    checked = best_strategy(
        layout, state, STRATEGIES, team, spec.horizon, old_dynamics=spec.old_dynamics, deliver=None, record=True
    )
    assert checked.rollout is not None
    return Rollout(checked.best, checked.rollout)


@dataclass(frozen=True, eq=False)
class _Check:
    """One rollout check's inputs, compared by value: ``key`` is the layout's definition and the
    state as JSON, so the two seats of a team (and two equal kitchens) ask the same check."""

    layout: Layout
    state: OvercookedState
    spec: CheckSpec
    key: str

    def __eq__(self, other: object) -> bool:
        return isinstance(other, _Check) and (other.key, other.spec) == (self.key, self.spec)

    def __hash__(self) -> int:
        return hash((self.key, self.spec))


@lru_cache(maxsize=4)
def _checked(check: _Check) -> Rollout:
    """:func:`check_rollouts`, memoised by value (a pure function of its inputs): the second seat
    of a joint team replays the first seat's check instead of playing it again."""
    return check_rollouts(check.layout, check.state, check.spec)


class JointPlanner(Policy):
    """One seat of the centralized joint-planner team (put it in both seats).

    ``candidates``: how many feasible pairs of subtasks to compare by estimate plus joint delay.
    ``check_horizon``: ticks of the rollout check against the trivial teams (0: off).
    """

    name = "joint"

    def __init__(self, candidates: int = 6, old_dynamics: bool = False, check_horizon: int = 400) -> None:
        super().__init__()
        if int(candidates) < 1:
            raise ValueError(f"joint: candidates must be at least 1, got {candidates!r}")
        if int(check_horizon) < 0:
            raise ValueError(f"joint: check_horizon must be >= 0, got {check_horizon!r}")
        self.candidates = int(candidates)
        self.old_dynamics = bool(old_dynamics)
        self.check_horizon = int(check_horizon)
        self.strategy: tuple[str, str] | None = None
        self._delegate: Policy | None = None
        self._rollout: Rollout | None = None
        self._tick = 0
        self._base_seed = 0
        self._plan: JointPlan | None = None
        self._signature: tuple[Any, ...] | None = None
        self._paths: PathCache | None = None

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        self._plan = None
        self._signature = None
        self._paths = PathCache(layout)
        self.strategy = None
        self._delegate = None
        self._rollout = None
        self._tick = 0
        self._base_seed = 0 if seed is None else seed - index  # the runner seeds player i with base + i

    def act(self, state: OvercookedState, clock: Any) -> int:
        assert self.layout is not None and self._paths is not None
        if self.strategy is None:
            self.strategy = self._check(state) if self.check_horizon else STRATEGIES[0]
            if self.strategy != STRATEGIES[0]:
                self.stats.count("trivial_strategy")
                self._delegate = self._seat(self.strategy[self.index], self.index)
        replayed = self._replayed(state)
        if replayed is not None:
            return replayed
        if self._delegate is not None:
            return self._delegate.act(state, clock)
        signature = task_signature(state)
        if (
            self._plan is None
            or signature != self._signature
            or not still_valid(self.layout, state, self._plan, self.old_dynamics)
        ):
            self._plan = assign(self._paths, state, self.old_dynamics, self.candidates)
            self._signature = signature
            self.stats.count("assignments")
        return next_action(self._paths, state, self._plan, self.index)

    def _seat(self, name: str, index: int) -> Policy:
        """A fresh player of a strategy's seat, seeded as the runner seeds that seat."""
        assert self.layout is not None
        return _seat(self.layout, name, index, self._base_seed, self.candidates, self.old_dynamics)

    def _check(self, state: OvercookedState) -> tuple[str, str]:
        """The strategy whose rollout from ``state`` scores most (ties: the earliest); its
        rollout is kept and replayed while the game follows it (both seats share one rollout)."""
        assert self.layout is not None
        spec = CheckSpec(self._base_seed, self.candidates, self.old_dynamics, self.check_horizon)
        key = json.dumps([self.layout.to_yaml_dict(), state.to_dict()], sort_keys=True, default=str)
        rollout = _checked(_Check(self.layout, state, spec, key))
        self._rollout, self._tick = rollout, 0
        return rollout.strategy

    def _replayed(self, state: OvercookedState) -> int | None:
        """The rollout's action for this seat while the game is still on the rollout, else None."""
        rollout = self._rollout
        played = None if rollout is None else rollout.played
        if played is None or self._tick >= len(played.actions) or played.states[self._tick] != state:
            self._rollout = None
            return None
        self._tick += 1
        return played.actions[self._tick - 1][self.index]
