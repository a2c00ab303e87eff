"""Progress on a subtask: whether a step completed it, and which cell a target-less one means."""

from __future__ import annotations

import math
from dataclasses import replace

from overcooked_pz.constants import DISH, INGREDIENTS, POT, SERVING, SOUP, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import interact_cost
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks.needs import counter_items, held_name, soon_soups, soup_at
from overcooked_pz.tasks.reach import front
from overcooked_pz.tasks.subtasks import (
    DELIVER_SOUP,
    DROP_ITEM,
    ITEMS_OF,
    PICKUP_ITEM,
    POT_INGREDIENT,
    SERVE_SOUP,
    SOURCE_TERRAIN,
    START_COOKING,
    TARGET_TERRAIN,
    Subtask,
)


def subtask_done(layout: Layout, before: OvercookedState, after: OvercookedState, agent: int, subtask: Subtask) -> bool:
    """Whether the step from ``before`` to ``after`` completed ``subtask`` for ``agent``: the held
    object changed as the subtask does, facing its target (any matching cell when it has none)."""
    p0, p1 = before.players[agent], after.players[agent]
    cell = front(p0)
    if subtask.target is not None and cell != subtask.target:
        return False
    terrain = layout.terrain_by_pos.get(cell)
    h0, h1 = held_name(p0), held_name(p1)
    kind = subtask.kind
    if kind in SOURCE_TERRAIN:
        item = ITEMS_OF[kind]
        return h0 is None and h1 == item and (terrain == SOURCE_TERRAIN[kind] or layout.holds_object(cell))
    if kind == PICKUP_ITEM:
        return h0 is None and h1 is not None and layout.holds_object(cell) and cell not in after.objects
    if kind == DROP_ITEM:
        return h0 is not None and h1 is None and layout.holds_object(cell) and cell in after.objects
    if kind == POT_INGREDIENT:
        s0, s1 = soup_at(before, cell), soup_at(after, cell)
        n0 = len(s0.ingredients) if s0 else 0
        return terrain == POT and h0 in INGREDIENTS and h1 is None and s1 is not None and len(s1.ingredients) == n0 + 1
    if kind == START_COOKING:
        s0, s1 = soup_at(before, cell), soup_at(after, cell)
        return terrain == POT and s0 is not None and s0.is_idle and s1 is not None and not s1.is_idle
    if kind == SERVE_SOUP:
        return terrain == POT and h0 == DISH and h1 == SOUP
    if kind == DELIVER_SOUP:
        return terrain == SERVING and h0 == SOUP and h1 is None
    return False


def _matches(layout: Layout, state: OvercookedState, subtask: Subtask) -> list[Pos]:
    """Cells a target-less subtask could use."""
    kind = subtask.kind
    if kind in SOURCE_TERRAIN:
        return list(layout.locations(SOURCE_TERRAIN[kind])) + counter_items(layout, state, ITEMS_OF[kind])
    if kind == PICKUP_ITEM:
        return [c for c in layout.counters if c in state.objects]
    if kind == DROP_ITEM:
        return [c for c in layout.counters if c not in state.objects]
    if kind == START_COOKING:
        return [p for p in layout.pots if (s := soup_at(state, p)) is not None and s.is_idle]
    if kind == SERVE_SOUP:
        return soon_soups(layout, state)
    if kind == POT_INGREDIENT:
        return [p for p in layout.pots if (s := soup_at(state, p)) is None or not s.is_full]
    return list(layout.locations(TARGET_TERRAIN[kind]))


def resolve_target(layout: Layout, state: OvercookedState, agent: int, subtask: Subtask) -> Subtask | None:
    """``subtask`` with its target filled in: the cheapest matching cell for ``agent``."""
    if subtask.target is not None:
        return subtask
    player = state.players[agent]
    options = [(interact_cost(layout, player, c), c) for c in _matches(layout, state, subtask)]
    options = [o for o in options if o[0] < math.inf]
    return replace(subtask, target=min(options)[1]) if options else None
