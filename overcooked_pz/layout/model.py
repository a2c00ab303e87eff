"""The kitchen model: a frozen, validated :class:`Layout` built from grid rows by
:func:`parse_grid`, with what each symbol does taken from its tile table."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Hashable, Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, TypeVar

from overcooked_pz.constants import DEFAULT_SHAPING, DIRECTIONS, DISH_DISPENSER, FLOOR, ONION, POT, SERVING, TOMATO, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.recipes import ALL_RECIPES, Recipe, RecipeBook
from overcooked_pz.tiles import STANDARD_TILES, TileSet

T = TypeVar("T")


class LayoutError(UserError):
    """A layout that cannot be used, with where and why."""

    def __init__(self, reason: str, source: str | None = None, row: int | None = None, col: int | None = None):
        self.reason, self.source, self.row, self.col = reason, source, row, col
        where = source or "<layout>"
        if row is not None:
            where += f": row {row}" + (f", column {col}" if col is not None else "")
        super().__init__(f"{where}: {reason}")


@dataclass(frozen=True)
class Layout:
    """A kitchen: terrain, player starts, orders and recipe settings. Built by :func:`parse_grid`."""

    name: str
    terrain: tuple[str, ...]
    start_positions: tuple[Pos, ...]
    orders: tuple[Recipe, ...] = ALL_RECIPES
    bonus_orders: tuple[Recipe, ...] = ()
    recipe_book: RecipeBook = field(default_factory=RecipeBook)
    shaping: Mapping[str, float] = field(default_factory=lambda: dict(DEFAULT_SHAPING))
    start_state: Mapping[str, Any] | None = None
    notes: str = ""
    source: str | None = None
    tiles: TileSet = STANDARD_TILES
    """What each terrain symbol does and how it is drawn (the standard seven unless given)."""

    # ------------------------------------------------------------ geometry
    @property
    def width(self) -> int:
        return len(self.terrain[0])

    @property
    def height(self) -> int:
        return len(self.terrain)

    @property
    def num_players(self) -> int:
        if self.start_state is not None and self.start_state.get("players"):
            return len(self.start_state["players"])
        return len(self.start_positions)

    def terrain_at(self, pos: Pos) -> str:
        return self.terrain[pos[1]][pos[0]]

    @cached_property
    def terrain_by_pos(self) -> dict[Pos, str]:
        return {(x, y): c for y, row in enumerate(self.terrain) for x, c in enumerate(row)}

    @cached_property
    def floor(self) -> frozenset[Pos]:
        """Cells a player can stand on."""
        return frozenset(p for p, c in self.terrain_by_pos.items() if self.tiles[c].walkable)

    def locations(self, symbol: str) -> tuple[Pos, ...]:
        return self._locations.get(symbol, ())

    def derived(self, key: Hashable, build: Callable[[Layout], T]) -> T:
        """``build(self)``, computed once per layout and kept on it (like a ``cached_property``):
        for per-layout constants of other modules (the lossless grid's template), so a step never
        recomputes them and no module keeps a cache keyed by ``id(layout)``."""
        store = self.__dict__.setdefault("_derived", {})
        if key not in store:
            store[key] = build(self)
        return store[key]

    @cached_property
    def _locations(self) -> dict[str, tuple[Pos, ...]]:
        out: dict[str, list[Pos]] = {}
        for y, row in enumerate(self.terrain):
            for x, c in enumerate(row):
                out.setdefault(c, []).append((x, y))
        return {k: tuple(v) for k, v in out.items()}

    @cached_property
    def pots(self) -> tuple[Pos, ...]:
        return self.locations(POT)

    def holds_object(self, pos: Pos) -> bool:
        """Whether an object can be put down on ``pos`` (a counter, in the standard tile table)."""
        symbol = self.terrain_by_pos.get(pos)
        return symbol is not None and self.tiles[symbol].holds_object

    @cached_property
    def counters(self) -> tuple[Pos, ...]:
        """Cells an object can be put down on (the tiles that hold objects)."""
        return tuple(p for s, t in self.tiles.tiles.items() if t.holds_object for p in self.locations(s))

    @cached_property
    def moves(self) -> dict[tuple[Pos, Pos], Pos]:
        """``(cell, direction) -> cell`` after a move ignoring players: blocked moves stay put."""
        table = {}
        for pos in self.floor:
            for d in DIRECTIONS:
                nxt = (pos[0] + d[0], pos[1] + d[1])
                table[(pos, d)] = nxt if nxt in self.floor else pos
        return table

    @cached_property
    def moves_by_cell(self) -> dict[Pos, tuple[Pos, ...]]:
        """``cell -> `` the cells after actions 0..3 (:attr:`action_moves` by cell): the step looks
        a move up with one hash of the cell instead of one of a ``((x, y), action)`` key."""
        return {pos: tuple(self.moves[(pos, d)] for d in DIRECTIONS) for pos in self.floor}

    @cached_property
    def action_moves(self) -> dict[tuple[Pos, int], Pos]:
        """``(cell, action index 0..3) -> cell``: :attr:`moves` keyed by action, for the step."""
        return {(pos, a): self.moves[(pos, d)] for (pos, d) in self.moves for a in (DIRECTIONS.index(d),)}

    def neighbors(self, pos: Pos) -> list[Pos]:
        """Floor cells one step from ``pos``."""
        return [n for d in DIRECTIONS if (n := (pos[0] + d[0], pos[1] + d[1])) in self.floor]

    def grid_string(self) -> str:
        """The terrain with player starts as digits, as in a ``.layout`` file."""
        rows = [list(r) for r in self.terrain]
        for i, (x, y) in enumerate(self.start_positions):
            rows[y][x] = str(i + 1)
        return "\n".join("".join(r) for r in rows)

    @property
    def required_ingredients(self) -> frozenset[str]:
        return frozenset(i for r in self.orders for i in r.ingredients)

    def to_yaml_dict(self) -> dict[str, Any]:
        """Our native format (see :func:`layout_from_yaml_dict`)."""
        book = self.recipe_book
        data: dict[str, Any] = {"name": self.name, "grid": self.grid_string()}
        if self.orders != ALL_RECIPES:
            data["orders"] = [list(r.ingredients) for r in self.orders]
        if self.bonus_orders:
            data["bonus_orders"] = [list(r.ingredients) for r in self.bonus_orders]
        for key, single, per_recipe, onion, tomato in (
            ("values", book.delivery_reward, book.recipe_values, book.onion_value, book.tomato_value),
            ("cook_times", book.cook_time, book.recipe_times, book.onion_time, book.tomato_time),
        ):
            if single is not None:
                data[key] = single
            elif per_recipe or onion:
                entry: dict[str, Any] = {}
                if onion:
                    entry.update({ONION: onion, TOMATO: tomato})
                entry.update({str(r): v for r, v in per_recipe.items()})
                data[key] = entry
        if book.order_bonus != 2:
            data["order_bonus"] = book.order_bonus
        if dict(self.shaping) != DEFAULT_SHAPING:
            data["rew_shaping"] = dict(self.shaping)
        if self.notes:
            data["notes"] = self.notes
        return data


# ---------------------------------------------------------------- parsing


def parse_grid(
    grid: str | Iterable[str],
    *,
    name: str = "custom",
    source: str | None = None,
    orders: Iterable[Recipe] = (),
    bonus_orders: Iterable[Recipe] = (),
    recipe_book: RecipeBook | None = None,
    shaping: Mapping[str, float] | None = None,
    start_state: Mapping[str, Any] | None = None,
    notes: str = "",
    tiles: TileSet = STANDARD_TILES,
) -> Layout:
    """Build and validate a :class:`Layout` from grid rows (digits mark player starts); ``tiles``
    says which symbols exist and what they do."""
    rows = grid.strip("\n").split("\n") if isinstance(grid, str) else list(grid)
    for y, row in enumerate(rows):
        if not isinstance(row, str):
            raise LayoutError(f"grid: a row is text like 'XXPXX', got {row!r:.60}", source, y)
    rows = [r.rstrip("\r") for r in rows]
    if not rows or not rows[0]:
        raise LayoutError("the grid is empty", source)
    width = len(rows[0])
    starts: dict[int, Pos] = {}
    terrain: list[str] = []
    for y, row in enumerate(rows):
        if len(row) != width:
            raise LayoutError(f"ragged grid: this row has {len(row)} cells, the first has {width}", source, y)
        out = []
        for x, c in enumerate(row):
            if c.isdigit() and c != "0":
                if int(c) in starts:
                    raise LayoutError(f"player start {c} appears twice", source, y, x)
                starts[int(c)] = (x, y)
                c = FLOOR
            elif c not in tiles:
                raise LayoutError(
                    f"unknown symbol {c!r} (known: {_known_symbols(tiles)}, space floor, 1-9 player starts)",
                    source,
                    y,
                    x,
                )
            out.append(c)
            if tiles[c].walkable and (x in (0, width - 1) or y in (0, len(rows) - 1)):
                raise LayoutError("floor on the border: the kitchen must be closed", source, y, x)
        terrain.append("".join(out))
    if start_state is None:
        if not starts:
            raise LayoutError("no player start: put digits 1, 2, ... on floor cells", source)
        if sorted(starts) != list(range(1, len(starts) + 1)):
            raise LayoutError(f"player starts must be numbered 1..n without gaps, got {sorted(starts)}", source)
    orders_t = tuple(orders) or ALL_RECIPES
    layout = Layout(
        name=name,
        terrain=tuple(terrain),
        start_positions=tuple(starts[k] for k in sorted(starts)),
        orders=orders_t,
        bonus_orders=tuple(bonus_orders),
        recipe_book=recipe_book or RecipeBook(),
        shaping=dict(DEFAULT_SHAPING) | dict(shaping or {}),
        start_state=start_state,
        notes=notes,
        source=source,
        tiles=tiles,
    )
    _check_features(layout)
    return layout



def _known_symbols(tiles: TileSet) -> str:
    """``X counter, O onion, ..., S serving``: the non-floor symbols, each with its first word."""
    return ", ".join(f"{s} {t.name.split()[0]}" for s, t in tiles.tiles.items() if not t.walkable)


def _check_features(layout: Layout) -> None:
    """Every feature a delivery needs exists and is reachable from some player start."""
    tiles = layout.tiles
    needed = {s: tiles.describe(s) for s in (POT, DISH_DISPENSER, SERVING)}
    for ingredient in sorted(layout.required_ingredients):
        symbol = tiles.dispenser_of.get(ingredient)
        if symbol is None:
            raise LayoutError(f"the orders need {ingredient!r}, which no tile dispenses", layout.source)
        needed[symbol] = tiles.describe(symbol)
    dispensers = tiles.ingredient_dispensers
    starts = list(layout.start_positions)
    if layout.start_state is not None:
        players = layout.start_state.get("players")
        if not isinstance(players, list) or not players:
            raise LayoutError(f"start_state.players: expected a list of players, got {players!r:.60}", layout.source)
        for i, p in enumerate(players):
            position = p.get("position") if isinstance(p, Mapping) else None
            if (
                not isinstance(position, (list, tuple))
                or len(position) != 2
                or not all(isinstance(v, int) and not isinstance(v, bool) for v in position)
            ):
                raise LayoutError(f"start_state.players[{i}].position: expected [x, y], got {position!r:.60}", layout.source)
            if (position[0], position[1]) not in layout.floor:
                raise LayoutError(f"start_state.players[{i}].position: {list(position)} is not a floor cell", layout.source)
            starts.append((position[0], position[1]))
    reachable: set[Pos] = set()
    for start in starts:
        if start not in layout.floor:
            raise LayoutError("a player starts off the floor", layout.source, start[1], start[0])
        reachable |= flood(layout.floor, start)
    for symbol, what in needed.items():
        cells = layout.locations(symbol)
        if not cells:
            if symbol in dispensers and len(layout.orders) < len(ALL_RECIPES):
                raise LayoutError(f"the orders need a {what}, and the grid has none", layout.source)
            if symbol in dispensers:
                continue
            raise LayoutError(f"missing feature: the grid has no {what} ({symbol})", layout.source)
        if not any(adjacent_floor(layout, c) & reachable for c in cells):
            x, y = cells[0]
            raise LayoutError(f"unreachable {what}: no player can stand next to it", layout.source, y, x)
    if not any(layout.locations(s) for s in dispensers):
        names = " or ".join(dispensers)
        raise LayoutError(f"missing feature: the grid has no ingredient dispenser ({names})", layout.source)


def adjacent_floor(layout: Layout, cell: Pos) -> set[Pos]:
    return {(cell[0] + dx, cell[1] + dy) for dx, dy in DIRECTIONS} & layout.floor


def flood(cells: frozenset[Pos] | set[Pos], start: Pos) -> set[Pos]:
    """The connected region of ``cells`` containing ``start`` (4-neighbourhood)."""
    if start not in cells:
        return set()
    seen, queue = {start}, deque([start])
    while queue:
        x, y = queue.popleft()
        for dx, dy in DIRECTIONS:
            n = (x + dx, y + dy)
            if n in cells and n not in seen:
                seen.add(n)
                queue.append(n)
    return seen



def describe_terrain(symbol: str) -> str:
    return STANDARD_TILES.describe(symbol)
