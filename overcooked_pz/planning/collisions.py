"""Collisions between timed plans, judged by the kitchen's own rule (:func:`rules.is_collision`).

A timed plan is an agent's cell at every time step (``cells[t]``, ``cells[0]`` the start); after
its last entry the agent stays where it is. Two plans collide when some step from ``t`` to
``t + 1`` is one the kitchen would reject, so planners and the game can never disagree.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Literal

from overcooked_pz.constants import Pos
from overcooked_pz.planning.bfs import Plan
from overcooked_pz.rules import is_collision

CollisionKind = Literal["vertex", "swap"]


@dataclass(frozen=True)
class Collision:
    """A step the kitchen rejects: the move from ``time - 1`` to ``time`` (``time`` 0: both start on
    one cell). ``cells`` are the positions (a, b) the move would have produced."""

    time: int
    kind: CollisionKind
    cells: tuple[Pos, Pos]


def cell_at(cells: Sequence[Pos], t: int) -> Pos:
    """Where a timed plan is at time ``t``: it waits at its last cell once it has run out."""
    return cells[t] if t < len(cells) else cells[-1]


def collisions(cells_a: Sequence[Pos], cells_b: Sequence[Pos]) -> Iterator[Collision]:
    """Every rejected step of two timed plans, earliest first."""
    if not cells_a or not cells_b:
        return
    if is_collision((cells_a[0], cells_b[0]), (cells_a[0], cells_b[0])):
        yield Collision(0, "vertex", (cells_a[0], cells_b[0]))
    for t in range(1, max(len(cells_a), len(cells_b))):
        old = (cell_at(cells_a, t - 1), cell_at(cells_b, t - 1))
        new = (cell_at(cells_a, t), cell_at(cells_b, t))
        if is_collision(old, new):
            yield Collision(t, "vertex" if new[0] == new[1] else "swap", new)


def first_collision(cells_a: Sequence[Pos], cells_b: Sequence[Pos]) -> Collision | None:
    """The earliest step of two timed plans that the kitchen would reject, or None."""
    return next(collisions(cells_a, cells_b), None)


def plans_collide(plan_a: Plan, plan_b: Plan) -> bool:
    """Whether two :class:`Plan` objects, started together, ever make the kitchen block a move."""
    return first_collision(plan_a.cells, plan_b.cells) is not None
