"""Text views of a :class:`~overcooked_pz.adaptation.frame.Situation` for the MonTA models.

The prompt inputs of the paper's appendix: a grid with ``X`` for every obstacle (counters and
features), ``a``/``A`` the robot and its target, ``b``/``B`` the human and its (inferred) target,
one line explaining coordinates, both greedy paths as cell lists, then per view the candidate
adaptation plans with their lengths or the numbered subtasks of each agent, the recipe book and
the kitchen's items. What matters comes first: an embedding model truncates at 256 tokens, so
:func:`monitor_view` is short (grid, positions, goals, paths) and the option lists come last.
Everything is derived from the layout, the state and the planners, so views never disagree with
the oracle.

Candidate lists (numbered subtasks, give-way plans) are shown in a seeded random order
(:func:`shuffled`), never sorted by cost: a model that always answers "1" must not score as if it
had judged the costs. The order depends only on the situation and :data:`ORDER_SEED`, so every
model (and a trivial chooser) sees the same list.
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TypeVar

from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.constants import FLOOR, POT, Pos
from overcooked_pz.tasks import DROP_ITEM, Subtask, interact_cost, valid_subtasks
from overcooked_pz.text_view import object_words, pot_words

COORDINATES = "Cells are (x, y): x counts columns from 0 at the left, y rows from 0 at the top."
LEGEND = "Legend: X obstacle, . floor, a you, A your target, b human, B human's target, * both targets."
MAX_PATH_OPTIONS = 3
"""Candidate give-way plans listed per agent in :func:`path_view`."""
MAX_DROPS = 3
"""Counters listed per agent to drop on in :func:`subtask_view` (the nearest)."""
ORDER_SEED = 0
"""Default seed of the candidate order (see :func:`shuffled`)."""
T = TypeVar("T")


def situation_key(situation: Situation) -> str:
    """A stable text of what makes a situation itself (layout, players, goals, objects)."""
    s = situation
    players = ";".join(f"{p.position}{p.orientation}{p.held.name if p.held else '-'}" for p in s.state.players)
    objects = ";".join(f"{pos}{o.name}" for pos, o in sorted(s.state.objects.items()))
    return f"{s.layout.name}|{players}|{s.goals[0]}|{s.goals[1]}|{s.robot}|{objects}"


def shuffled(items: Sequence[T], situation: Situation, seed: int = ORDER_SEED, salt: str = "") -> list[T]:
    """``items`` in a random order drawn from ``seed`` and the situation (reproducible)."""
    out = list(items)
    random.Random(f"{seed}:{salt}:{situation_key(situation)}").shuffle(out)
    return out


def _cell(pos: Pos) -> str:
    return f"({pos[0]},{pos[1]})"


def _cells(cells: Sequence[Pos]) -> str:
    return " ".join(_cell(c) for c in cells)


def grid_lines(situation: Situation) -> list[str]:
    """The kitchen as the appendix draws it, with an ``x`` ruler and ``y=`` row labels."""
    s = situation
    marks: dict[Pos, str] = {}
    targets = {s.goals[s.robot].target: "A", s.goals[s.human].target: "B"}
    if s.goals[s.robot].target == s.goals[s.human].target:
        targets = {s.goals[s.robot].target: "*"}
    marks.update({cell: m for cell, m in targets.items() if cell is not None})
    marks[s.state.players[s.robot].position] = "a"
    marks[s.state.players[s.human].position] = "b"
    width = len(str(s.layout.height - 1))
    lines = [f"{'x':>{width + 2}} " + "".join(str(x % 10) for x in range(s.layout.width))]
    for y, row in enumerate(s.layout.terrain):
        cells = "".join(marks.get((x, y), "." if c == FLOOR else "X") for x, c in enumerate(row))
        lines.append(f"y={y:<{width}} {cells}")
    return lines


def _goal_words(subtask: Subtask) -> str:
    return str(subtask)


def _agent_lines(situation: Situation) -> list[str]:
    s = situation
    out = []
    for agent, who, letter in ((s.robot, "You", "a"), (s.human, "Human", "b")):
        p = s.state.players[agent]
        out.append(
            f"{who} ({letter}) at {_cell(p.position)} holding {object_words(p.held)}; goal: "
            f"{_goal_words(s.goals[agent])} ({letter.upper()})."
        )
    return out


def _path_lines(situation: Situation) -> list[str]:
    s = situation
    out = []
    for agent, who in ((s.robot, "Your"), (s.human, "Human")):
        cells = s.paths[agent]
        out.append(f"{who} path ({len(cells) - 1} steps): {_cells(cells)}")
    return out


def _header(situation: Situation) -> list[str]:
    s = situation
    return [f"Kitchen {s.layout.name} ({s.layout.width}x{s.layout.height}). {COORDINATES}", LEGEND, *grid_lines(s)]


def monitor_view(situation: Situation) -> str:
    """The fast monitor's input: grid, positions, goals and both greedy paths."""
    return "\n".join([*_header(situation), *_agent_lines(situation), *_path_lines(situation)])


def recipe_lines(situation: Situation) -> list[str]:
    s = situation
    book = s.layout.recipe_book
    orders = "; ".join(
        f"{r} = {book.order_value(r, s.state.all_orders, s.state.bonus_orders):g}" for r in s.state.all_orders
    )
    return [f"Recipe book (soup = value): {orders}."]


def item_lines(situation: Situation) -> list[str]:
    """Pots with contents, objects on counters and held items (features by coordinates)."""
    s = situation
    lines = [f"Pot {_cell(p)}: {pot_words(s.state.objects.get(p))}." for p in s.layout.pots]
    placed = sorted((pos, o) for pos, o in s.state.objects.items() if s.layout.terrain_at(pos) != POT)
    if placed:
        lines.append("On counters: " + "; ".join(f"{object_words(o)} at {_cell(pos)}" for pos, o in placed) + ".")
    features = []
    for symbol, name in (("O", "onions"), ("T", "tomatoes"), ("D", "dishes"), ("S", "serving")):
        cells = s.layout.locations(symbol)
        if cells:
            features.append(f"{name} {' '.join(_cell(c) for c in cells)}")
    lines.append("Dispensers and serving: " + "; ".join(features) + ".")
    return lines


def agent_subtasks(situation: Situation, agent: int, drops: int = MAX_DROPS) -> list[Subtask]:
    """An agent's valid subtasks, with only its ``drops`` nearest counters to drop on."""
    s = situation
    player = s.state.players[agent]
    valid = valid_subtasks(s.layout, s.state, agent)
    near = sorted(
        (g for g in valid if g.kind == DROP_ITEM), key=lambda g: (interact_cost(s.layout, player, g.target), g)
    )
    keep = set(near[:drops])
    return [g for g in valid if g.kind != DROP_ITEM or g in keep]


def subtask_options(situation: Situation, seed: int = ORDER_SEED) -> tuple[list[Subtask], list[Subtask]]:
    """The numbered options of :func:`subtask_view`: the robot's subtasks, the human's, each in
    the seeded order of :func:`shuffled`."""
    s = situation
    return (
        shuffled(agent_subtasks(s, s.robot), s, seed, "robot"),
        shuffled(agent_subtasks(s, s.human), s, seed, "human"),
    )


def subtask_context(situation: Situation) -> list[str]:
    """What a subtask adapter reads before any option list: the monitor view, items, recipes."""
    return [monitor_view(situation), *item_lines(situation), *recipe_lines(situation)]


def subtask_view(situation: Situation, seed: int = ORDER_SEED) -> str:
    """The subtask adapter's input: the monitor view, kitchen items, recipes, numbered subtasks."""
    mine, theirs = subtask_options(situation, seed)
    lines = subtask_context(situation)
    lines.append("Your subtasks: " + "; ".join(f"{k}. {g}" for k, g in enumerate(mine, 1)) + ".")
    lines.append("Human subtasks: " + "; ".join(f"{k}. {g}" for k, g in enumerate(theirs, 1)) + ".")
    return "\n".join(lines)


def path_candidates(
    situation: Situation, per_agent: int = MAX_PATH_OPTIONS, seed: int = ORDER_SEED
) -> list[oracle.Option]:
    """The numbered options of :func:`path_view`, per agent: its cheapest give-way plan, the plan
    through its nearest temporary cell that does NOT clear the partner (a tempting wrong answer)
    and others drawn (seeded) from the rest of its collision-free plans, ``per_agent`` in all;
    everything in the seeded order of :func:`shuffled`, so neither "first", "cheapest-looking"
    nor "nearest cell" answers the question."""
    s = situation
    options: list[oracle.Option] = []
    for agent in (s.robot, s.human):
        clear = oracle.path_options(s, agent)
        if not clear:
            continue
        blocked = oracle.path_options(s, agent, blocked=True)[:1] if per_agent > 1 else []
        others = shuffled(clear[1:], s, seed, f"pick{agent}")[: max(0, per_agent - 1 - len(blocked))]
        options += clear[:1] + blocked + others
    return shuffled(options, s, seed, "path")


def path_view(situation: Situation, seed: int = ORDER_SEED) -> str:
    """The path adapter's input: the monitor view, then numbered give-way plans with lengths."""
    lines = [monitor_view(situation), "Plans (who moves to a temporary cell, waits, then goes on; team steps):"]
    for k, option in enumerate(path_candidates(situation, seed=seed), 1):
        who = "you" if option.adapting == "robot" else "human"
        if option.cost == math.inf:
            lines.append(f"{k}. {who} to {_cell(option.temp_cell)}: cannot let the other pass")
        else:
            lines.append(f"{k}. {who} to {_cell(option.temp_cell)} wait {option.wait}, {option.cost:g} steps")
    return "\n".join(lines)


def situation_summary(situation: Situation) -> str:
    """The monitor's situation in plain words, relations first: the two goals and whether they
    share a kind or a target, what each agent holds, the pots, and how the two greedy paths meet
    (shared cells, head-on or crossing, who gets there first). An embedding model reads only its
    first 256 tokens and cannot compare coordinate lists, so the relations it needs are spelled
    out; everything here is read off the state and the greedy BFS paths, never the oracle."""
    s = situation
    r, h = s.robot, s.human
    goal_r, goal_h = s.goals[r], s.goals[h]
    held = [s.state.players[i].held for i in (r, h)]
    kind = "the same kind of" if goal_r.kind == goal_h.kind else "different"
    target = "the same target" if goal_r.target == goal_h.target else "different targets"
    lines = [
        f"Blue (you) will {goal_r}; green (human) will {goal_h}.",
        f"They do {kind} subtasks at {target}.",
        f"Blue holds {object_words(held[0]) if held[0] else 'nothing'}; green holds "
        f"{object_words(held[1]) if held[1] else 'nothing'}.",
    ]
    lines += [f"Pot {_cell(p)} {pot_words(s.state.objects.get(p))}." for p in s.layout.pots]
    lines.append(_paths_sentence(s.paths[r], s.paths[h]))
    (xr, yr), (xh, yh) = s.state.players[r].position, s.state.players[h].position
    lines.append(f"Blue and green are {abs(xr - xh) + abs(yr - yh)} steps apart.")
    return " ".join(lines)


@dataclass(frozen=True)
class PathMeeting:
    """How two greedy paths meet: cells in common, whether they run head-on (one walks an edge
    the other walks the other way), and the step at which each first reaches a shared cell."""

    shared: int
    head_on: bool
    first_r: int
    first_h: int


def path_meeting(path_r: Sequence[Pos], path_h: Sequence[Pos]) -> PathMeeting | None:
    """The meeting of the robot's and the human's paths; None when they share no cell. The
    summary's sentence and the learned monitor's relation features both read it."""
    on_h, on_r = set(path_h), set(path_r)
    shared = on_r & on_h
    if not shared:
        return None
    first_r = next(i for i, c in enumerate(path_r) if c in on_h)
    first_h = next(i for i, c in enumerate(path_h) if c in on_r)
    moves_r = {(a, b) for a, b in zip(path_r, path_r[1:]) if a != b}
    head_on = any((b, a) in moves_r for a, b in zip(path_h, path_h[1:]) if a != b)
    return PathMeeting(len(shared), head_on, first_r, first_h)


def _paths_sentence(path_r: Sequence[Pos], path_h: Sequence[Pos]) -> str:
    meet = path_meeting(path_r, path_h)
    if meet is None:
        return "Their paths share no cell."
    how = "head-on, in opposite directions" if meet.head_on else "crossing or following"
    return (
        f"Their paths share {meet.shared} cells, {how}; blue reaches the first shared cell at step "
        f"{meet.first_r}, green at step {meet.first_h}."
    )
