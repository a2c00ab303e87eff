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
    """Whether an agent still on ``cell`` can leave a partner on some other free cell stuck.

    The definition, one flood of ``floor - {cell}`` per call: :func:`teaming_fluency` answers the
    same question for every cell at once in linear time.
    """
    index = index or _FeatureIndex(layout)
    rest = layout.floor - {cell}
    return any(not index.region_can_finish(region) for region in _components(rest))


def _collision_points_reference(layout: Layout) -> tuple[Pos, ...]:
    """Collision points by the definition, one flood per free cell (quadratic): the test oracle
    of :func:`collision_points` and the baseline of ``scripts/bench_fluency.py``."""
    index = _FeatureIndex(layout)
    free = sorted(layout.floor, key=lambda p: (p[1], p[0]))
    return tuple(c for c in free if is_collision_point(layout, c, index))


@dataclass(frozen=True)
class _Counts:
    """Per-feature cell counts packed into one int (one field per feature bit, then the cell count),
    so the cells of a region can be added *and subtracted*, which OR-ed masks cannot."""

    num_bits: int
    width: int

    def of(self, mask: int) -> int:
        """The packed counts of one cell with feature ``mask``."""
        out = 1 << (self.num_bits * self.width)
        for k in range(self.num_bits):
            if mask >> k & 1:
                out |= 1 << (k * self.width)
        return out

    def mask(self, packed: int) -> int:
        """The features some counted cell touches."""
        field = (1 << self.width) - 1
        return sum(1 << k for k in range(self.num_bits) if packed >> (k * self.width) & field)

    def cells(self, packed: int) -> int:
        return packed >> (self.num_bits * self.width)


def collision_points(layout: Layout) -> tuple[Pos, ...]:
    """Every collision point in one depth-first pass (Tarjan's articulation points), linear time.

    Removing cell ``c`` leaves the other floor components untouched and splits ``c``'s component
    into the DFS subtrees of the children ``v`` with ``low[v] >= disc[c]`` plus the rest of the
    component; packed feature counts (:class:`_Counts`) give each piece's features by subtraction,
    so each piece is checked once. Same result as :func:`_collision_points_reference`.
    """
    index = _FeatureIndex(layout)
    floor = layout.floor
    counts = _Counts(len(index.bits), max(2, len(floor).bit_length() + 1))
    own = {c: counts.of(m) for c, m in index.cell_masks.items()}

    def fails(packed: int) -> bool:
        m = counts.mask(packed)
        return not any(m & need == need for need in index.order_masks)

    disc: dict[Pos, int] = {}
    low: dict[Pos, int] = {}
    sub: dict[Pos, int] = {}  # packed counts of the DFS subtree
    cut: dict[Pos, int] = {}  # packed counts of the subtrees cut off when the cell is removed
    cut_fails: set[Pos] = set()  # cells whose removal cuts off a subtree that cannot finish
    component_of: dict[Pos, int] = {}
    totals: list[int] = []
    for root in sorted(floor):
        if root in disc:
            continue
        comp = len(totals)
        parent: dict[Pos, Pos | None] = {root: None}
        disc[root] = low[root] = len(disc)
        sub[root], cut[root], component_of[root] = own[root], 0, comp
        stack = [(root, iter(DIRECTIONS))]
        while stack:
            u, moves = stack[-1]
            for dx, dy in moves:
                v = (u[0] + dx, u[1] + dy)
                if v not in floor:
                    continue
                if v not in disc:
                    parent[v] = u
                    disc[v] = low[v] = len(disc)
                    sub[v], cut[v], component_of[v] = own[v], 0, comp
                    stack.append((v, iter(DIRECTIONS)))
                    break
                if v != parent[u]:
                    low[u] = min(low[u], disc[v])
            else:
                stack.pop()
                p = parent[u]
                if p is not None:
                    low[p] = min(low[p], low[u])
                    sub[p] += sub[u]
                    if low[u] >= disc[p]:
                        cut[p] += sub[u]
                        if fails(sub[u]):
                            cut_fails.add(p)
        totals.append(sub[root])
    failing = [fails(t) for t in totals]
    num_failing = sum(failing)
    out = []
    for c in sorted(floor, key=lambda p: (p[1], p[0])):
        comp = component_of[c]
        rest = totals[comp] - own[c] - cut[c]
        if num_failing - failing[comp] > 0 or c in cut_fails or (counts.cells(rest) > 0 and fails(rest)):
            out.append(c)
    return tuple(out)


def teaming_fluency(layout: Layout) -> FluencyReport:
    """The paper's teaming fluency, from :func:`collision_points` (linear in the free cells)."""
    free = tuple(sorted(layout.floor, key=lambda p: (p[1], p[0])))
    collisions = collision_points(layout)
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
