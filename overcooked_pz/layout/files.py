"""Layout files: Overcooked-AI ``.layout`` files, our YAML format, and the registry of shipped
layouts. Every problem raises :class:`~overcooked_pz.layout.model.LayoutError` naming the file,
row, column and reason.

Overcooked-AI reads layouts with ``eval``; here a ``.layout`` file is parsed as a literal with
``ast`` (``float('inf')`` is the one call allowed).
"""

from __future__ import annotations

import ast
import difflib
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml

from overcooked_pz.constants import INGREDIENTS, ONION, TOMATO
from overcooked_pz.layout.model import Layout, LayoutError, parse_grid
from overcooked_pz.recipes import Recipe, RecipeBook

LAYOUT_DIR = Path(__file__).parent.parent / "layouts"
CLASSIC_LAYOUTS = (
    "cramped_room",
    "asymmetric_advantages",
    "coordination_ring",
    "forced_coordination",
    "counter_circuit_o_1order",
)
"""The five layouts of Carroll et al. (2019), the usual benchmark set (the one-order counter circuit)."""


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
            out.append(Recipe.checked(ingredients))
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
                out["per_recipe"][Recipe.checked(str(k).replace(",", "+").split("+"))] = v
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
        onion_value=values.get(ONION),
        tomato_value=values.get(TOMATO),
        cook_time=times.get("single"),
        recipe_times=times.get("per_recipe", {}),
        onion_time=times.get(ONION),
        tomato_time=times.get(TOMATO),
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


def unknown_layout_message(name: str, names: Sequence[str]) -> str:
    """The one wording for a layout name not shipped: the 3 closest names, and where to see them all."""
    close = difflib.get_close_matches(name, list(names), n=3, cutoff=0.5)
    hint = f"; did you mean {', '.join(map(repr, close))}?" if close else ""
    return f"unknown layout {name!r}{hint} ('overcooked-pz layouts list' shows all {len(names)})"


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
            raise LayoutError(unknown_layout_message(key, sorted(paths)))
        layout = read_layout_file(paths[key])
    _CACHE[key] = layout
    return layout
