"""Teaming fluency of a kitchen, as defined in the MonTA paper.

A free (floor) cell ``c`` is a *collision point* when an agent standing still on it can leave its
partner, wherever the partner stands on another free cell, unable to finish an order alone: the
partner's connected region of ``floor - {c}`` must touch (hold a cell 4-adjacent to) a pot, a dish
dispenser, a serving cell and a dispenser of every ingredient of at least one order. Fluency is the
share of free cells that are not collision points; low fluency means the agents must get out of
each other's way to work.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from overcooked_pz.constants import DIRECTIONS, DISH_DISPENSER, POT, SERVING, Pos
from overcooked_pz.layout import LAYOUT_DIR, Layout, flood
from overcooked_pz.tiles import STANDARD_TILES

_BASE_FEATURES = (POT, DISH_DISPENSER, SERVING)
BENCHMARK_DIR = LAYOUT_DIR / "benchmark"
BENCHMARK_IDS: tuple[int, ...] = (1, 2, 5, 6, 7, 8, 10, 11, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27)
"""The paper's ids of its 22 benchmark layouts (3, 4, 9, 12 and 13 are not in the set)."""


def benchmark_layout_names() -> list[str]:
    """``monta_01`` ... ``monta_27``: the shipped names of the paper's benchmark layouts."""
    return [f"monta_{i:02d}" for i in BENCHMARK_IDS]


@dataclass(frozen=True)
class FluencyReport:
    """Free cells, collision points and their fluency ``(free - collision) / free``."""

    free_cells: tuple[Pos, ...]
    collision_points: tuple[Pos, ...]
    fluency: float

    @property
    def num_free(self) -> int:
        return len(self.free_cells)

    @property
    def num_collision(self) -> int:
        return len(self.collision_points)


@dataclass(frozen=True)
class _FeatureIndex:
    """Which features each floor cell touches, as bit masks, so a region test is a few ORs."""

    layout: Layout

    @cached_property
    def bits(self) -> dict[str, int]:
        symbols = list(_BASE_FEATURES) + sorted(STANDARD_TILES.ingredient_dispensers)
        return {s: 1 << k for k, s in enumerate(symbols)}

    @cached_property
    def cell_masks(self) -> dict[Pos, int]:
        masks: dict[Pos, int] = {}
        for cell in self.layout.floor:
            mask = 0
            for dx, dy in DIRECTIONS:
                symbol = self.layout.terrain_by_pos.get((cell[0] + dx, cell[1] + dy))
                mask |= self.bits.get(symbol or "", 0)
            masks[cell] = mask
        return masks

    @cached_property
    def order_masks(self) -> tuple[int, ...]:
        """One mask per order: the base features plus that order's ingredient dispensers."""
        base = 0
        for symbol in _BASE_FEATURES:
            base |= self.bits[symbol]
        out = set()
        for recipe in self.layout.orders:
            mask = base
            for ingredient in recipe.ingredients:
                mask |= self.bits[STANDARD_TILES.dispenser_of[ingredient]]
            out.add(mask)
        return tuple(sorted(out))

    def region_can_finish(self, region: set[Pos] | frozenset[Pos]) -> bool:
        mask = 0
        for cell in region:
            mask |= self.cell_masks[cell]
        return any(mask & need == need for need in self.order_masks)


def region_can_finish(layout: Layout, region: set[Pos] | frozenset[Pos]) -> bool:
    """Whether one agent confined to ``region`` (floor cells) can deliver some order alone."""
    return _FeatureIndex(layout).region_can_finish(region)


def _components(cells: frozenset[Pos]) -> list[set[Pos]]:
    """The 4-connected regions of ``cells``."""
    left = set(cells)
    out = []
    while left:
        region = flood(cells, next(iter(left)))
        left -= region
        out.append(region)
    return out


def is_collision_point(layout: Layout, cell: Pos, index: _FeatureIndex | None = None) -> bool:
    """Whether an agent still on ``cell`` can leave a partner on some other free cell stuck."""
    index = index or _FeatureIndex(layout)
    rest = layout.floor - {cell}
    return any(not index.region_can_finish(region) for region in _components(rest))


def teaming_fluency(layout: Layout) -> FluencyReport:
    """The paper's teaming fluency: regions are labelled once per blocked cell, not per partner."""
    index = _FeatureIndex(layout)
    free = tuple(sorted(layout.floor, key=lambda p: (p[1], p[0])))
    collisions = tuple(c for c in free if is_collision_point(layout, c, index))
    fluency = (len(free) - len(collisions)) / len(free) if free else 0.0
    return FluencyReport(free_cells=free, collision_points=collisions, fluency=fluency)


def solo_solvable(layout: Layout, *, every: bool = False) -> bool:
    """Whether some player (every player with ``every``) can deliver alone while the partners stand
    still on their starts: a cheap proof that two cooperating agents can deliver, since one of them
    never has to move."""
    index = _FeatureIndex(layout)
    starts = layout.start_positions
    if len(set(starts)) != len(starts):
        return False
    results = []
    for i, start in enumerate(starts):
        others = frozenset(s for j, s in enumerate(starts) if j != i)
        results.append(index.region_can_finish(flood(layout.floor - others, start)))
    return all(results) if every else any(results)
