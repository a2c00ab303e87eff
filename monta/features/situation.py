"""The planner's own signals of a situation as a fixed-length vector: the feature monitor's input.

Everything here is read from the task model and the planners that the oracle also uses (the
recipe-DAG conflict rule, the greedy BFS paths as the agents will walk them
(:func:`~overcooked_pz.adaptation.labels.oracle.expected_paths`), the kitchen's collision rule), never re-derived:
whether and when the greedy paths collide, path lengths and who is idle, distances, shared and
same-kind targets, corridor widths at the agents and along their paths, pot states and held
items. Features come in named groups (:data:`GROUPS`) so an ablation can leave some out
(``exclude: [conflict, collision]`` shows what the remaining signals carry without the two flags
the oracle's answer is defined by).

Building the vector costs the two greedy plans (cached on the :class:`Situation`, as for any
monitor) plus one pass over the paths; no language model, numpy only.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.constants import MAX_INGREDIENTS
from overcooked_pz.planning import collisions
from overcooked_pz.state import Soup
from overcooked_pz.tasks import SUBTASK_KINDS, subtasks_conflict

CONFLICT_KINDS = (
    "same_pot_slot",
    "same_last_ingredient",
    "one_slot_left",
    "same_soup",
    "same_delivery",
    "same_start",
    "same_counter",
)
"""The recipe-DAG conflict reasons of :func:`~overcooked_pz.tasks.subtasks_conflict`."""
HELD = ("nothing", "onion", "tomato", "dish", "soup")
SCALE = 10.0
"""Lengths and times are divided by this, so every feature is of order one."""


def _agents(s: Situation) -> tuple[int, int]:
    return s.robot, s.human


def _conflict(s: Situation) -> list[float]:
    found = subtasks_conflict(s.layout, s.state, s.goals[0], s.goals[1])
    kind = found.kind if found is not None else None
    return [float(found is not None), *(float(kind == k) for k in CONFLICT_KINDS)]


def _collision(s: Situation) -> list[float]:
    reachable = all(p is not None for p in s.plans)
    hits = list(collisions(*oracle.expected_paths(s))) if reachable else []
    first = hits[0] if hits else None
    return [
        float(first is not None),
        first.time / SCALE if first else 0.0,
        float(first is not None and first.kind == "swap"),
        float(first is not None and first.time <= 2),
        len(hits) / SCALE,
    ]


def _paths(s: Situation) -> list[float]:
    out: list[float] = []
    for agent in _agents(s):
        cells = s.paths[agent]
        out += [float(s.plans[agent] is not None), (len(cells) - 1) / SCALE, float(len(cells) == 1)]
    r, h = (s.paths[a] for a in _agents(s))
    out += [float(r[0] in h), float(h[0] in r), float(r[-1] in h), float(h[-1] in r), len(set(r) & set(h)) / SCALE]
    return out


def _distances(s: Situation) -> list[float]:
    (ax, ay), (bx, by) = (s.state.players[a].position for a in _agents(s))
    manhattan = abs(ax - bx) + abs(ay - by)
    return [manhattan / SCALE, float(manhattan == 1)]


def _goals(s: Situation) -> list[float]:
    gr, gh = (s.goals[a] for a in _agents(s))
    out = [float(gr.target is not None and gr.target == gh.target), float(gr.kind == gh.kind)]
    for goal in (gr, gh):
        out += [float(goal.kind == k) for k in SUBTASK_KINDS]
    return out


def _corridors(s: Situation) -> list[float]:
    out: list[float] = []
    for agent in _agents(s):
        here = s.state.players[agent].position
        widths = [len(s.layout.neighbors(c)) for c in s.paths[agent]]
        out += [len(s.layout.neighbors(here)) / 4, min(widths) / 4, sum(w <= 2 for w in widths) / SCALE]
    return out


def _pots(s: Situation) -> list[float]:
    counts = [0, 0, 0, 0]  # empty, filling, cooking, ready
    for pot in s.layout.pots:
        soup = s.state.objects.get(pot)
        if not isinstance(soup, Soup) or not soup.ingredients:
            counts[0] += 1
        elif soup.is_ready:
            counts[3] += 1
        elif soup.is_cooking:
            counts[2] += 1
        else:
            counts[1] += 1
    total = max(1, len(s.layout.pots))
    return [c / total for c in counts]


def _held(s: Situation) -> list[float]:
    out: list[float] = []
    for agent in _agents(s):
        held = s.state.players[agent].held
        name = "nothing" if held is None else ("soup" if isinstance(held, Soup) else held.name)
        out += [float(name == h) for h in HELD]
    return out


GROUPS: dict[str, Callable[[Situation], list[float]]] = {
    "conflict": _conflict,
    "collision": _collision,
    "paths": _paths,
    "distances": _distances,
    "goals": _goals,
    "corridors": _corridors,
    "pots": _pots,
    "held": _held,
}
"""Feature groups in vector order (robot's features before the human's within a group)."""


def _meeting(s: Situation) -> list[float]:
    """How the two greedy paths meet, as the situation summary says it in words
    (:func:`~overcooked_pz.adaptation.views.path_meeting`: head-on, who reaches the first shared
    cell when), and how full the pot each goal targets is: state and path geometry, not the
    kitchen's collision rule or the recipe-DAG conflict rule."""
    from overcooked_pz.adaptation.views import path_meeting

    meet = path_meeting(*(s.paths[a] for a in _agents(s)))
    out = [0.0] * 6 if meet is None else [
        1.0,
        float(meet.head_on),
        meet.first_r / SCALE,
        meet.first_h / SCALE,
        abs(meet.first_r - meet.first_h) / SCALE,
        float(meet.first_r == meet.first_h),
    ]
    for agent in _agents(s):
        target = s.goals[agent].target
        soup = s.state.objects.get(target) if target in s.layout.pots else None
        filled = len(soup.ingredients) if isinstance(soup, Soup) else 0
        out += [float(target in s.layout.pots), filled / MAX_INGREDIENTS]
    return out


RELATION_GROUPS: dict[str, Callable[[Situation], list[float]]] = {"meeting": _meeting}
"""Groups read only when asked for by name (not in :data:`GROUPS`, so the feature monitor's saved
models keep their inputs): the combined monitor's relations."""


def check_groups(exclude: Sequence[str], where: str = "monitor.exclude") -> tuple[str, ...]:
    """The groups kept when ``exclude`` is left out; an unknown group name is refused."""
    unknown = [g for g in exclude if g not in GROUPS]
    if unknown:
        from overcooked_pz.errors import UserError

        raise UserError(f"{where}: unknown feature group(s) {unknown} (known: {', '.join(GROUPS)})")
    return tuple(g for g in GROUPS if g not in exclude)


def situation_features(situation: Situation, groups: Sequence[str] = tuple(GROUPS)) -> np.ndarray:
    """The feature vector of one situation (float32), groups in :data:`GROUPS` order."""
    values: list[float] = []
    for name in groups:
        values += (GROUPS.get(name) or RELATION_GROUPS[name])(situation)
    return np.asarray(values, dtype=np.float32)


def feature_matrix(situations: Sequence[Situation], groups: Sequence[str] = tuple(GROUPS)) -> np.ndarray:
    """One row per situation."""
    rows = [situation_features(s, groups) for s in situations]
    width = len(situation_features(situations[0], groups)) if situations else 0
    return np.stack(rows) if rows else np.zeros((0, width), np.float32)


__all__ = ["CONFLICT_KINDS", "GROUPS", "RELATION_GROUPS", "check_groups", "feature_matrix", "situation_features"]
