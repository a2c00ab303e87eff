"""Kitchen layouts: a frozen, validated :class:`Layout`, read from Overcooked-AI ``.layout`` files
or from our YAML format, and the registry of shipped layouts.

Overcooked-AI reads layouts with ``eval``; here a ``.layout`` file is parsed as a literal with
``ast`` (``float('inf')`` is the one call allowed), and every problem raises :class:`LayoutError`
naming the file, row, column and reason.
"""

from __future__ import annotations

import ast
import difflib
import math
from collections import deque
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import yaml

from overcooked_pz.constants import (
    COUNTER,
    DEFAULT_SHAPING,
    DIRECTIONS,
    DISH_DISPENSER,
    FLOOR,
    INGREDIENTS,
    ONION_DISPENSER,
    POT,
    SERVING,
    TERRAIN_NAMES,
    TERRAIN_SYMBOLS,
    TOMATO_DISPENSER,
    Pos,
)
from overcooked_pz.errors import UserError
from overcooked_pz.recipes import ALL_RECIPES, Recipe, RecipeBook

LAYOUT_DIR = Path(__file__).parent / "layouts"
CLASSIC_LAYOUTS = (
    "cramped_room",
    "asymmetric_advantages",
    "coordination_ring",
    "forced_coordination",
    "counter_circuit_o_1order",
)
"""The five layouts of Carroll et al. (2019), the usual benchmark set (the one-order counter circuit)."""
INGREDIENT_DISPENSER = {"onion": ONION_DISPENSER, "tomato": TOMATO_DISPENSER}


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
        return frozenset(p for p, c in self.terrain_by_pos.items() if c == FLOOR)

    def locations(self, symbol: str) -> tuple[Pos, ...]:
        return self._locations.get(symbol, ())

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

    @property
    def counters(self) -> tuple[Pos, ...]:
        return self.locations(COUNTER)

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
                    entry.update(onion=onion, tomato=tomato)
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
) -> Layout:
    """Build and validate a :class:`Layout` from grid rows (digits mark player starts)."""
    rows = grid.strip("\n").split("\n") if isinstance(grid, str) else list(grid)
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
            elif c not in TERRAIN_SYMBOLS:
                raise LayoutError(
                    f"unknown symbol {c!r} (known: X counter, O onion, T tomato, P pot, D dish, S serving,"
                    " space floor, 1-9 player starts)",
                    source,
                    y,
                    x,
                )
            out.append(c)
            if c == FLOOR and (x in (0, width - 1) or y in (0, len(rows) - 1)):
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
    )
    _check_features(layout)
    return layout


def _check_features(layout: Layout) -> None:
    """Every feature a delivery needs exists and is reachable from some player start."""
    needed = {POT: "pot", DISH_DISPENSER: "dish dispenser", SERVING: "serving cell"}
    for ingredient in sorted(layout.required_ingredients):
        needed[INGREDIENT_DISPENSER[ingredient]] = f"{ingredient} dispenser"
    starts = list(layout.start_positions)
    if layout.start_state is not None:
        starts += [tuple(p["position"]) for p in layout.start_state.get("players", [])]
    reachable: set[Pos] = set()
    for start in starts:
        if start not in layout.floor:
            raise LayoutError("a player starts off the floor", layout.source, start[1], start[0])
        reachable |= flood(layout.floor, start)
    for symbol, what in needed.items():
        cells = layout.locations(symbol)
        if not cells:
            if symbol in (ONION_DISPENSER, TOMATO_DISPENSER) and len(layout.orders) < len(ALL_RECIPES):
                raise LayoutError(f"the orders need a {what}, and the grid has none", layout.source)
            if symbol in (ONION_DISPENSER, TOMATO_DISPENSER):
                continue
            raise LayoutError(f"missing feature: the grid has no {what} ({symbol})", layout.source)
        if not any(adjacent_floor(layout, c) & reachable for c in cells):
            x, y = cells[0]
            raise LayoutError(f"unreachable {what}: no player can stand next to it", layout.source, y, x)
    if not (layout.locations(ONION_DISPENSER) or layout.locations(TOMATO_DISPENSER)):
        raise LayoutError("missing feature: the grid has no ingredient dispenser (O or T)", layout.source)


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


# ------------------------------------------------------- Overcooked-AI files


def _literal(node: ast.AST, source: str) -> Any:
    """Evaluate a Python literal, allowing ``float('inf')``-style calls and nothing else."""
    if isinstance(node, ast.Constant):
        return node.value
    if isinstance(node, ast.Dict):
        return {_literal(k, source): _literal(v, source) for k, v in zip(node.keys, node.values)}  # type: ignore[arg-type]
    if isinstance(node, (ast.List, ast.Tuple)):
        return [_literal(e, source) for e in node.elts]
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        value = _literal(node.operand, source)
        return -value if isinstance(node.op, ast.USub) else value
    if isinstance(node, ast.Name) and node.id in ("None", "True", "False", "inf"):
        return {"None": None, "True": True, "False": False, "inf": math.inf}[node.id]
    if (
        isinstance(node, ast.Call)
        and isinstance(node.func, ast.Name)
        and node.func.id in ("float", "int")
        and len(node.args) == 1
        and not node.keywords
        and isinstance(node.args[0], ast.Constant)
    ):
        return float(node.args[0].value) if node.func.id == "float" else int(node.args[0].value)
    raise LayoutError(f"only literals are allowed, found {ast.dump(node)[:60]}", source, getattr(node, "lineno", None))


def read_overcooked_ai_dict(text: str, source: str) -> dict[str, Any]:
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as exc:
        raise LayoutError(f"not a Python literal: {exc.msg}", source, exc.lineno) from None
    data = _literal(tree.body, source)
    if not isinstance(data, dict):
        raise LayoutError("a .layout file holds one dict", source)
    return data


def _recipes(raw: Any, source: str, field_name: str) -> tuple[Recipe, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, list):
        raise LayoutError(f"{field_name}: expected a list of orders, got {raw!r}", source)
    out = []
    for k, item in enumerate(raw):
        ingredients = item.get("ingredients") if isinstance(item, dict) else item
        try:
            out.append(Recipe(tuple(ingredients)))
        except (TypeError, ValueError) as exc:
            raise LayoutError(f"{field_name}[{k}]: {exc}", source) from None
    return tuple(out)


def layout_from_overcooked_ai_dict(data: Mapping[str, Any], name: str, source: str | None = None) -> Layout:
    """Build a layout from the dict in an Overcooked-AI ``.layout`` file."""
    src = source or name
    if "grid" not in data:
        raise LayoutError("missing field 'grid'", src)
    orders = _recipes(data.get("start_all_orders"), src, "start_all_orders")
    bonus = _recipes(data.get("start_bonus_orders"), src, "start_bonus_orders")
    recipe_values = _per_recipe(data, "recipe_values", orders, src)
    recipe_times = _per_recipe(data, "recipe_times", orders, src)
    book = RecipeBook(
        delivery_reward=data.get("delivery_reward"),
        recipe_values=recipe_values,
        onion_value=data.get("onion_value"),
        tomato_value=data.get("tomato_value"),
        cook_time=data.get("cook_time"),
        recipe_times=recipe_times,
        onion_time=data.get("onion_time"),
        tomato_time=data.get("tomato_time"),
        order_bonus=data.get("order_bonus", 2),
    )
    start_state = data.get("start_state")
    if start_state is not None and not start_state.get("all_orders"):
        start_state = dict(start_state)
    if not isinstance(data["grid"], str):
        raise LayoutError(f"grid: expected a string, got {data['grid']!r}", src)
    rows = [row.strip() for row in data["grid"].strip("\n").split("\n")]  # as Overcooked-AI reads it
    return parse_grid(
        rows,
        name=name,
        source=source,
        orders=orders,
        bonus_orders=bonus,
        recipe_book=book,
        shaping=data.get("rew_shaping_params") or None,
        start_state=start_state,
    )


def _per_recipe(data: Mapping[str, Any], key: str, orders: tuple[Recipe, ...], source: str) -> dict[Recipe, Any]:
    values = data.get(key)
    if values is None:
        return {}
    if not orders or len(values) != len(orders):
        raise LayoutError(
            f"{key}: needs one entry per order in start_all_orders ({len(orders)}), got {values!r}", source
        )
    return dict(zip(orders, values))


# ------------------------------------------------------------ native YAML


def _yaml_recipe_settings(raw: Any, source: str, key: str) -> dict[str, Any]:
    """``values`` / ``cook_times``: a number for all recipes, or a mapping of ingredient or
    recipe (``onion+onion+tomato``) to number."""
    if raw is None:
        return {}
    if isinstance(raw, (int, float)) and not isinstance(raw, bool):
        return {"single": raw}
    if not isinstance(raw, dict):
        raise LayoutError(f"{key}: expected a number or a mapping, got {raw!r}", source)
    out: dict[str, Any] = {"per_recipe": {}}
    for k, v in raw.items():
        if not isinstance(v, (int, float)) or isinstance(v, bool):
            raise LayoutError(f"{key}.{k}: expected a number, got {v!r}", source)
        if k in INGREDIENTS:
            out[k] = v
        else:
            try:
                out["per_recipe"][Recipe(tuple(str(k).replace(",", "+").split("+")))] = v
            except ValueError as exc:
                raise LayoutError(f"{key}: bad key {k!r}: {exc}", source) from None
    return out


YAML_FIELDS = {
    "name",
    "grid",
    "orders",
    "bonus_orders",
    "values",
    "cook_times",
    "order_bonus",
    "rew_shaping",
    "notes",
    "start_state",
}


def layout_from_yaml_dict(data: Mapping[str, Any], source: str | None = None, default_name: str = "custom") -> Layout:
    """Build a layout from our YAML format. Fields: ``name``, ``grid`` (rows, digits = starts),
    ``orders`` and ``bonus_orders`` (lists of ingredient lists), ``values`` and ``cook_times`` (a
    number, or a mapping of ``onion``/``tomato``/recipe to number), ``order_bonus``,
    ``rew_shaping``, ``notes``, ``start_state``."""
    src = source or default_name
    if not isinstance(data, Mapping):
        raise LayoutError("a layout YAML file holds a mapping", src)
    unknown = set(data) - YAML_FIELDS
    if unknown:
        raise LayoutError(f"unknown field(s) {sorted(unknown)} (known: {sorted(YAML_FIELDS)})", src)
    if "grid" not in data:
        raise LayoutError("missing field 'grid'", src)
    grid = data["grid"]
    if not isinstance(grid, (str, list)):
        raise LayoutError(f"grid: expected text or a list of rows, got {grid!r}", src)
    values = _yaml_recipe_settings(data.get("values"), src, "values")
    times = _yaml_recipe_settings(data.get("cook_times"), src, "cook_times")
    book = RecipeBook(
        delivery_reward=values.get("single"),
        recipe_values=values.get("per_recipe", {}),
        onion_value=values.get("onion"),
        tomato_value=values.get("tomato"),
        cook_time=times.get("single"),
        recipe_times=times.get("per_recipe", {}),
        onion_time=times.get("onion"),
        tomato_time=times.get("tomato"),
        order_bonus=float(data.get("order_bonus", 2)),
    )
    return parse_grid(
        grid,
        name=str(data.get("name", default_name)),
        source=source,
        orders=_recipes(data.get("orders"), src, "orders"),
        bonus_orders=_recipes(data.get("bonus_orders"), src, "bonus_orders"),
        recipe_book=book,
        shaping=data.get("rew_shaping"),
        start_state=data.get("start_state"),
        notes=str(data.get("notes", "")),
    )


# ---------------------------------------------------------------- loading


def read_layout_file(path: str | Path) -> Layout:
    """Load a ``.layout`` (Overcooked-AI) or ``.yaml``/``.yml`` (ours) file."""
    path = Path(path)
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise LayoutError(f"cannot read: {exc.strerror}", source) from None
    if path.suffix == ".layout":
        return layout_from_overcooked_ai_dict(read_overcooked_ai_dict(text, source), path.stem, source)
    if path.suffix in (".yaml", ".yml"):
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as exc:
            mark = getattr(exc, "problem_mark", None)
            raise LayoutError(
                f"invalid YAML: {getattr(exc, 'problem', exc)}", source, mark.line if mark else None
            ) from None
        return layout_from_yaml_dict(data, source, path.stem)
    raise LayoutError("unknown layout file type (expected .layout, .yaml or .yml)", source)


def shipped_layout_paths() -> dict[str, Path]:
    """Name -> file of every layout shipped in the package (benchmark names win ties)."""
    paths: dict[str, Path] = {}
    for path in sorted(LAYOUT_DIR.rglob("*")):
        if path.suffix in (".layout", ".yaml", ".yml"):
            paths.setdefault(path.stem, path)
    return paths


def layout_names() -> list[str]:
    return sorted(shipped_layout_paths())


_CACHE: dict[str, Layout] = {}


def load_layout(name_or_path: str | Path | Layout) -> Layout:
    """A shipped layout by name, a layout file by path, or the given :class:`Layout` itself."""
    if isinstance(name_or_path, Layout):
        return name_or_path
    key = str(name_or_path)
    if key in _CACHE:
        return _CACHE[key]
    path = Path(key)
    if path.suffix in (".layout", ".yaml", ".yml") or path.exists():
        layout = read_layout_file(path)
    else:
        paths = shipped_layout_paths()
        if key not in paths:
            names = sorted(paths)
            close = difflib.get_close_matches(key, names, n=len(names), cutoff=0.0)
            raise LayoutError(f"unknown layout {key!r}; shipped layouts, closest first: {', '.join(close)}")
        layout = read_layout_file(paths[key])
    _CACHE[key] = layout
    return layout


def describe_terrain(symbol: str) -> str:
    return TERRAIN_NAMES[symbol]
