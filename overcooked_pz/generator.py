"""Procedural kitchens with a chosen teaming fluency, for benchmarks beyond the shipped layouts.

A grid starts as counters; floor is grown from one seed cell, each step adding a counter cell
next to the floor. An *openness* drawn per layout weights cells by how many floor neighbours they
would have: low openness grows 1-wide corridors and dead ends (low fluency), high openness grows
rooms with pillars (high fluency). Pots, dishes, serving cells and dispensers go on counters next to
the floor, then two starts on distinct free cells.

``need_both`` kinds (:func:`need_both_layout`) are kitchens no player can serve alone: a wall of
counters splits the floor into two regions, one player in each, the stations are shared out so
that neither region can finish an order, and items go over the wall's *hand-over counters* (cells
that touch both regions), as in forced_coordination. ``handover``: ingredients and dishes on one
side, pots and serving on the other; ``split``: the stations shared out at random, each side
missing one; ``two_pots``: a pot on each side at the far ends, ingredients on one side and
serving on the other. Standing aside or parking then scores 0 by construction.

Filters, in order: the grid parses (:func:`parse_grid`); it is *solvable* by the rule of
:func:`overcooked_pz.analysis.solo_solvable`: some player (each player with ``every_solo``), with
its partner standing still on its start, reaches a pot, dishes, a serving cell and the dispensers of
some order, so a delivery exists even if the partner never moves (the floor is one region by
construction, so fluency is then above 0); its fluency lies in the asked range; and it is new up to
mirror images (the canonical terrain string, starts ignored). Only ``random.Random(seed)`` is used,
so equal arguments give equal layouts.
"""

from __future__ import annotations

import dataclasses
import math
import random
from collections.abc import Iterable, Sequence
from typing import Any

import yaml

from overcooked_pz.analysis import region_can_finish, solo_solvable, teaming_fluency
from overcooked_pz.constants import COUNTER, DIRECTIONS, DISH_DISPENSER, FLOOR, ONION, POT, SERVING, Pos
from overcooked_pz.layout import Layout, LayoutError, flood, parse_grid
from overcooked_pz.progress import Progress
from overcooked_pz.recipes import Recipe
from overcooked_pz.tiles import STANDARD_TILES

DEFAULT_ORDERS: tuple[tuple[str, ...], ...] = ((ONION, ONION, ONION),)
OPENNESS_RANGE = (0.03, 30.0)
"""Log-uniform range of the openness weight; see the module docstring."""
START_TRIES = 20
MAX_SIDE = 20
"""Largest generated grid side: beyond it the generator gets slow and pictures unwieldy."""


def _interior(width: int, height: int) -> list[Pos]:
    return [(x, y) for y in range(1, height - 1) for x in range(1, width - 1)]


def _floor_neighbours(cell: Pos, floor: set[Pos]) -> int:
    return sum((cell[0] + dx, cell[1] + dy) in floor for dx, dy in DIRECTIONS)


def carve_floor(
    rng: random.Random, width: int, height: int, num_free: int, openness: float, cells: Iterable[Pos] | None = None
) -> set[Pos]:
    """Grow a connected floor of ``num_free`` interior cells (of ``cells`` when given) from a random seed cell.

    A candidate with ``k`` floor neighbours has weight ``openness ** (k - 1)``.
    """
    interior = set(_interior(width, height) if cells is None else cells)
    floor = {rng.choice(sorted(interior))}
    while len(floor) < min(num_free, len(interior)):
        frontier = sorted(c for c in interior - floor if _floor_neighbours(c, floor))
        weights = [openness ** (_floor_neighbours(c, floor) - 1) for c in frontier]
        floor.add(rng.choices(frontier, weights=weights)[0])
    return floor


def add_pillars(rng: random.Random, floor: set[Pos], count: int) -> set[Pos]:
    """Turn up to ``count`` floor cells with four floor neighbours into counters (pillars),
    keeping the floor connected: open rooms with pillars are how high fluency looks."""
    floor = set(floor)
    for _ in range(count):
        spots = sorted(c for c in floor if _floor_neighbours(c, floor) == 4)
        rng.shuffle(spots)
        for spot in spots:
            rest = floor - {spot}
            if len(flood(frozenset(rest), next(iter(sorted(rest))))) == len(rest):
                floor = rest
                break
    return floor


def _feature_symbols(rng: random.Random, orders: Sequence[Recipe]) -> list[str]:
    """One pot (sometimes two), dishes, serving, and a dispenser per needed ingredient."""
    symbols = [POT, DISH_DISPENSER, SERVING]
    symbols += [STANDARD_TILES.dispenser_of[i] for i in sorted({i for r in orders for i in r.ingredients})]
    if rng.random() < 0.3:
        symbols.append(POT)
    return symbols


def place_features(
    rng: random.Random, width: int, height: int, floor: set[Pos], symbols: Sequence[str]
) -> dict[Pos, str] | None:
    """Put each symbol on a distinct non-floor cell next to the floor; ``None`` if there is no room."""
    spots = sorted(
        (x, y) for y in range(height) for x in range(width) if (x, y) not in floor and _floor_neighbours((x, y), floor)
    )
    if len(spots) < len(symbols):
        return None
    return dict(zip(rng.sample(spots, len(symbols)), symbols))


def grid_rows(width: int, height: int, floor: set[Pos], features: dict[Pos, str], starts: Sequence[Pos]) -> list[str]:
    """The grid text: counters, floor, features and player digits."""
    rows = []
    for y in range(height):
        row = []
        for x in range(width):
            cell = (x, y)
            row.append(features.get(cell, FLOOR if cell in floor else COUNTER))
        rows.append(row)
    for k, (x, y) in enumerate(starts):
        rows[y][x] = str(k + 1)
    return ["".join(r) for r in rows]


def canonical_terrain(layout: Layout) -> str:
    """The terrain string that is least among the layout and its mirror images (starts ignored)."""
    rows = list(layout.terrain)
    variants = [rows, [r[::-1] for r in rows], rows[::-1], [r[::-1] for r in rows[::-1]]]
    return min("\n".join(v) for v in variants)


def random_layout(
    rng: random.Random,
    *,
    size: tuple[int, int],
    num_free: int,
    orders: Sequence[Recipe],
    name: str,
    openness: float | None = None,
    pillars: int | None = None,
    every_solo: bool = False,
) -> Layout | None:
    """One candidate kitchen, or ``None`` when this draw fails to parse or is not solvable.

    ``openness`` and ``pillars`` are drawn when not given (pillars only in open, room-like draws).
    """
    width, height = size
    lo, hi = OPENNESS_RANGE
    weight = openness if openness is not None else math.exp(rng.uniform(math.log(lo), math.log(hi)))
    if pillars is None:
        pillars = rng.randint(0, max(0, num_free // 8)) if weight > 1.0 else 0
    interior = (width - 2) * (height - 2)
    grown = carve_floor(rng, width, height, min(interior, num_free + pillars), weight)
    floor = add_pillars(rng, grown, len(grown) - num_free)
    if len(floor) != num_free:
        return None
    features = place_features(rng, width, height, floor, _feature_symbols(rng, orders))
    if features is None or len(floor) < 2:
        return None
    cells = sorted(floor)
    for _ in range(START_TRIES):
        starts = rng.sample(cells, 2)
        try:
            layout = parse_grid(grid_rows(width, height, floor, features, starts), name=name, orders=orders)
        except LayoutError:
            return None
        if solo_solvable(layout, every=every_solo):
            return layout
    return None


NEED_BOTH_KINDS = ("handover", "split", "two_pots")
"""The kitchens that need both players (see the module docstring)."""


def _sides(rng: random.Random, width: int, height: int) -> tuple[list[Pos], list[Pos]]:
    """The interior cells on either side of a wall of counters (a column, or a row on tall grids)
    near the middle, the wall itself left out."""
    vertical = width >= height or height < 7
    if vertical:
        wall = rng.choice([width // 2 - (width % 2 == 0), width // 2])
        cells = _interior(width, height)
        return [c for c in cells if c[0] < wall], [c for c in cells if c[0] > wall]
    wall = rng.choice([height // 2 - (height % 2 == 0), height // 2])
    cells = _interior(width, height)
    return [c for c in cells if c[1] < wall], [c for c in cells if c[1] > wall]


def handover_counters(width: int, height: int, regions: Sequence[set[Pos]]) -> list[Pos]:
    """Counter cells that touch a floor cell of every region: where an item goes over the wall."""
    floor = set().union(*regions)
    return sorted(
        (x, y)
        for y in range(height)
        for x in range(width)
        if (x, y) not in floor and all(_floor_neighbours((x, y), r) for r in regions)
    )


def _stations(rng: random.Random, kind: str, orders: Sequence[Recipe]) -> tuple[list[str], list[str]]:
    """The symbols of each side (the first side holds the ingredients where a kind says so)."""
    dispensers = [STANDARD_TILES.dispenser_of[i] for i in sorted({i for r in orders for i in r.ingredients})]
    if kind == "handover":
        return dispensers + [DISH_DISPENSER], [POT, SERVING]
    if kind == "two_pots":
        dishes = rng.randrange(2)
        return dispensers + [POT] + [DISH_DISPENSER] * (1 - dishes), [POT, SERVING] + [DISH_DISPENSER] * dishes
    while True:  # split: every station on a random side, neither side complete
        sides: tuple[list[str], list[str]] = ([], [])
        for symbol in [POT, DISH_DISPENSER, SERVING, *dispensers]:
            sides[rng.randrange(2)].append(symbol)
        if all(sides):
            return sides


def _far_first(cells: list[Pos], symbols: list[str], wall: list[Pos]) -> list[Pos]:
    """The cells for ``symbols`` with the pots put as far from the wall as the side allows."""
    far = sorted(cells, key=lambda c: -min(abs(c[0] - w[0]) + abs(c[1] - w[1]) for w in wall))
    pots = [k for k, s in enumerate(symbols) if s == POT]
    rest = [c for c in cells if c not in far[: len(pots)]]
    out: list[Pos] = []
    for k in range(len(symbols)):
        out.append(far[pots.index(k)] if k in pots else rest.pop(0))
    return out


def need_both_layout(
    rng: random.Random,
    *,
    kind: str,
    size: tuple[int, int],
    orders: Sequence[Recipe],
    name: str,
    openness: float | None = None,
) -> Layout | None:
    """One kitchen of ``kind`` (:data:`NEED_BOTH_KINDS`) that needs both players, or ``None``
    when this draw leaves no hand-over counter or no room for the stations.

    Checked by construction: neither region can finish an order alone
    (:func:`~overcooked_pz.analysis.region_can_finish`), both together can, and at least one
    hand-over counter touches both regions. ``layout.notes`` names the kind.
    """
    width, height = size
    lo, hi = OPENNESS_RANGE
    weight = openness if openness is not None else math.exp(rng.uniform(math.log(lo), math.log(hi)))
    sides = _sides(rng, width, height)
    regions = []
    for cells in sides:
        count = rng.randint(max(3, round(0.4 * len(cells))), max(3, round(0.85 * len(cells))))
        regions.append(carve_floor(rng, width, height, min(count, len(cells)), weight, cells))
    shared = handover_counters(width, height, regions)
    if not shared:
        return None
    floor = regions[0] | regions[1]
    symbols = _stations(rng, kind, orders)
    if rng.random() < 0.5:
        symbols = (symbols[1], symbols[0])
    features: dict[Pos, str] = {}
    for own, other, mine in ((regions[0], regions[1], symbols[0]), (regions[1], regions[0], symbols[1])):
        spots = sorted(
            (x, y)
            for y in range(height)
            for x in range(width)
            if (x, y) not in floor
            and (x, y) not in features
            and _floor_neighbours((x, y), own)
            and not _floor_neighbours((x, y), other)
        )
        if len(spots) < len(mine):
            return None
        picked = rng.sample(spots, len(mine))
        if kind == "two_pots":
            picked = _far_first(spots, mine, shared)
        features.update(zip(picked, mine))
    if not handover_counters(width, height, regions):
        return None
    starts = [rng.choice(sorted(r)) for r in regions]
    rng.shuffle(starts)
    try:
        layout = parse_grid(grid_rows(width, height, floor, features, starts), name=name, orders=orders)
    except LayoutError:
        return None
    if any(region_can_finish(layout, r) for r in regions) or not region_can_finish(layout, floor):
        return None
    return dataclasses.replace(layout, notes=kind)


class _BlockDumper(yaml.SafeDumper):
    """Writes multi-line strings (the grid) as ``|`` blocks, as in the shipped YAML layouts."""


def _str_block(dumper: yaml.SafeDumper, value: str) -> Any:
    style = "|" if "\n" in value else None
    return dumper.represent_scalar("tag:yaml.org,2002:str", value, style=style)


_BlockDumper.add_representer(str, _str_block)


def layout_yaml(layout: Layout) -> str:
    """The layout in our YAML format (readable by :func:`overcooked_pz.layout.read_layout_file`)."""
    data = layout.to_yaml_dict()
    data["grid"] = data["grid"] + "\n"
    return yaml.dump(data, Dumper=_BlockDumper, sort_keys=False, default_flow_style=None, width=1000)


def _recipes(orders: Iterable[Iterable[str]]) -> tuple[Recipe, ...]:
    return tuple(Recipe.checked(o) for o in orders)


def generate_layouts(
    n: int,
    *,
    size: tuple[int, int] = (9, 7),
    fluency: tuple[float, float] = (0.0, 1.0),
    seed: int = 0,
    orders: Iterable[Iterable[str]] = DEFAULT_ORDERS,
    max_tries: int = 20_000,
    free_cells: tuple[int, int] | None = None,
    name_prefix: str = "generated",
    every_solo: bool = False,
    progress: Progress | None = None,
    need_both: Sequence[str] = (),
) -> list[Layout]:
    """Up to ``n`` distinct solvable kitchens of ``size`` (width, height) with fluency in ``fluency``.

    ``free_cells`` bounds the floor size (default: 35%..85% of the interior). Stops after
    ``max_tries`` candidates, so fewer than ``n`` come back when the range is hard to hit.
    ``every_solo`` asks that each player, not just one, can deliver while the other stands still.
    ``progress`` (the project's display, counting kitchens found) shows the candidates tried.
    ``need_both``: draw kitchens of these :data:`NEED_BOTH_KINDS` instead (``free_cells`` and
    ``every_solo`` do not apply; split floors have fluency 0 by the solo definition).
    """
    width, height = size
    unknown = sorted(set(need_both) - set(NEED_BOTH_KINDS))
    if unknown:
        raise ValueError(f"need_both: unknown kind {unknown[0]!r} (one of {', '.join(NEED_BOTH_KINDS)})")
    if need_both and (width < 7 or height < 5):
        raise ValueError(f"need_both kitchens need a grid of at least 7x5, got {width}x{height}")
    if width < 4 or height < 4:
        raise ValueError(f"size must be at least 4x4, got {width}x{height}")
    if n < 0 or max_tries < 0:
        raise ValueError(f"n and max_tries must be >= 0, got {n} and {max_tries}")
    lo, hi = fluency
    if not 0.0 <= lo <= hi <= 1.0:
        raise ValueError(f"fluency range must satisfy 0 <= lo <= hi <= 1, got {lo}:{hi}")
    interior = (width - 2) * (height - 2)
    free_lo, free_hi = free_cells or (max(2, round(0.35 * interior)), max(2, round(0.85 * interior)))
    if not 2 <= free_lo <= free_hi <= interior:
        raise ValueError(f"free_cells must lie in 2..{interior} for {width}x{height}, got {free_lo}:{free_hi}")
    recipes = _recipes(orders)
    if not recipes:
        raise ValueError("orders must name at least one recipe")
    rng = random.Random(seed)
    seen: set[str] = set()
    out: list[Layout] = []
    for tries in range(max_tries):
        if len(out) >= n:
            break
        if progress is not None and tries % 50 == 0:
            progress.update(0, postfix=f"{tries} of at most {max_tries} candidates tried")
        name = f"{name_prefix}_{len(out) + 1:03d}"
        num_free = rng.randint(free_lo, free_hi)
        if need_both:
            layout = need_both_layout(rng, kind=rng.choice(list(need_both)), size=size, orders=recipes, name=name)
        else:
            layout = random_layout(rng, size=size, num_free=num_free, orders=recipes, name=name, every_solo=every_solo)
        if layout is None:
            continue
        value = teaming_fluency(layout).fluency
        key = canonical_terrain(layout)
        if lo - 1e-9 <= value <= hi + 1e-9 and key not in seen:
            seen.add(key)
            kind = f", needs both players ({layout.notes})" if need_both else ""
            notes = f"generated (seed {seed}, {width}x{height}{kind}): fluency {value:.2%}"
            out.append(dataclasses.replace(layout, notes=notes))
            if progress is not None:
                progress.update(1, postfix=f"{tries + 1} of at most {max_tries} candidates tried")
    return out
