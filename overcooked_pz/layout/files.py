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

from overcooked_pz.constants import DEFAULT_SHAPING, INGREDIENTS, ONION, TOMATO
from overcooked_pz.layout.model import Layout, LayoutError, parse_grid
from overcooked_pz.plugins import did_you_mean
from overcooked_pz.recipes import Recipe, RecipeBook
from overcooked_pz.validation import shown, unknown_field

LAYOUT_DIR = Path(__file__).parent.parent / "layouts"
CLASSIC_LAYOUTS = (
    "cramped_room",
    "asymmetric_advantages",
    "coordination_ring",
    "forced_coordination",
    "counter_circuit_o_1order",
)
"""The five layouts of Carroll et al. (2019), the usual benchmark set (the one-order counter circuit)."""

MAX_COOK_TIME = 1_000_000
"""Cook times above this are refused: no episode is that long (sweeps cap the horizon there too)."""


_CONSTANTS = (str, int, float, bool, type(None))


def _literal(node: ast.AST, source: str) -> Any:
    """Evaluate a Python literal, allowing ``float('inf')``-style calls and nothing else."""
    line = getattr(node, "lineno", None)
    if isinstance(node, ast.Constant) and isinstance(node.value, _CONSTANTS):
        return node.value
    if isinstance(node, ast.Dict):
        if any(k is None for k in node.keys):
            raise LayoutError("only literals are allowed, found a '**' unpacking in a dict", source, line)
        out: dict[Any, Any] = {}
        for k, v in zip(node.keys, node.values):
            key = _literal(k, source)  # type: ignore[arg-type]
            if not isinstance(key, (str, int, float, bool, type(None))):
                raise LayoutError(f"a dict key must be a string or number, got {shown(key)}", source, line)
            out[key] = _literal(v, source)
        return out
    if isinstance(node, (ast.List, ast.Tuple)):
        return [_literal(e, source) for e in node.elts]
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        value = _literal(node.operand, source)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise LayoutError(f"a sign goes before a number, got {shown(value)}", source, line)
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
        arg = node.args[0].value
        try:
            if isinstance(arg, (bool, bytes, complex)) or not isinstance(arg, (str, int, float)):
                raise TypeError
            return float(arg) if node.func.id == "float" else int(arg)
        except (TypeError, ValueError, OverflowError):
            raise LayoutError(f"{node.func.id}({shown(arg)}) is not a number", source, line) from None
    raise LayoutError(f"only literals are allowed, found {ast.dump(node)[:60]}", source, line)


def read_overcooked_ai_dict(text: str, source: str) -> dict[str, Any]:
    try:
        tree = ast.parse(text, mode="eval")
        data = _literal(tree.body, source)
    except SyntaxError as exc:
        raise LayoutError(f"not a Python literal: {exc.msg}", source, exc.lineno) from None
    except (RecursionError, MemoryError):
        raise LayoutError("not a usable literal: nested too deeply", source) from None
    except ValueError as exc:  # e.g. an integer literal past Python's digit limit
        raise LayoutError(f"not a usable literal: {exc}", source) from None
    if not isinstance(data, dict):
        raise LayoutError("a .layout file holds one dict", source)
    return data


def _recipes(raw: Any, source: str, field_name: str) -> tuple[Recipe, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, list):
        raise LayoutError(f"{field_name}: expected a list of orders, got {shown(raw)}", source)
    out = []
    for k, item in enumerate(raw):
        ingredients = item.get("ingredients") if isinstance(item, dict) else item
        if not isinstance(ingredients, list) or not all(isinstance(i, str) for i in ingredients):
            raise LayoutError(f"{field_name}[{k}]: expected a list of ingredient names, got {shown(item)}", source)
        try:
            out.append(Recipe.checked(ingredients))
        except (TypeError, ValueError) as exc:
            raise LayoutError(f"{field_name}[{k}]: {exc}", source) from None
    return tuple(out)


def _number(data: Mapping[str, Any], key: str, source: str, *, time: bool = False, default: Any = None) -> Any:
    """``data[key]`` if it is a number (a cook time: an integer in 0..MAX_COOK_TIME), else a
    LayoutError naming the field; booleans are not numbers (``True`` would score 1)."""
    value = data.get(key, default)
    return _checked_number(value, key, source, time=time)


def _checked_number(
    value: Any, key: str, source: str, *, time: bool = False, infinite: bool = False, required: bool = False
) -> Any:
    if value is None and not required:
        return None
    if time:
        if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= MAX_COOK_TIME:
            raise LayoutError(f"{key}: expected an integer number of ticks in 0..{MAX_COOK_TIME}, got {shown(value)}", source)
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)) or (isinstance(value, float) and math.isnan(value)):
        raise LayoutError(f"{key}: expected a number, got {shown(value)}", source)
    if abs(value) > 1e300 and not (infinite and value == math.inf):  # an int that large overflows a float
        raise LayoutError(f"{key}: expected a finite number, got {shown(value)}", source)
    return value


def _shaping(raw: Any, source: str, key: str) -> dict[str, float] | None:
    """Reward shaping: a mapping of Overcooked-AI's shaping names to numbers."""
    if raw is None or raw == {}:
        return None
    if not isinstance(raw, Mapping):
        raise LayoutError(f"{key}: expected a mapping of shaping names to numbers, got {shown(raw)}", source)
    for name, value in raw.items():
        if name not in DEFAULT_SHAPING:
            raise LayoutError(
                f"{key}.{name}: unknown shaping reward (known: {', '.join(DEFAULT_SHAPING)}){did_you_mean(str(name), list(DEFAULT_SHAPING))}",
                source,
            )
        _checked_number(value, f"{key}.{name}", source)
    return dict(raw)


def _start_state(raw: Any, source: str) -> Mapping[str, Any] | None:
    if raw is None:
        return None
    if not isinstance(raw, Mapping):
        raise LayoutError(f"start_state: expected a state mapping (players, objects), got {shown(raw)}", source)
    return dict(raw)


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
        delivery_reward=_number(data, "delivery_reward", src),
        recipe_values=recipe_values,
        onion_value=_number(data, "onion_value", src),
        tomato_value=_number(data, "tomato_value", src),
        cook_time=_number(data, "cook_time", src, time=True),
        recipe_times=recipe_times,
        onion_time=_number(data, "onion_time", src, time=True),
        tomato_time=_number(data, "tomato_time", src, time=True),
        order_bonus=_checked_number(data.get("order_bonus", 2), "order_bonus", src, infinite=True, required=True),
    )
    start_state = _start_state(data.get("start_state"), src)
    if not isinstance(data["grid"], str):
        raise LayoutError(f"grid: expected a string, got {shown(data['grid'])}", src)
    rows = [row.strip() for row in data["grid"].strip("\n").split("\n")]  # as Overcooked-AI reads it
    return parse_grid(
        rows,
        name=name,
        source=source,
        orders=orders,
        bonus_orders=bonus,
        recipe_book=book,
        shaping=_shaping(data.get("rew_shaping_params"), src, "rew_shaping_params"),
        start_state=start_state,
    )


def _per_recipe(data: Mapping[str, Any], key: str, orders: tuple[Recipe, ...], source: str) -> dict[Recipe, Any]:
    values = data.get(key)
    if values is None:
        return {}
    if not isinstance(values, list) or not orders or len(values) != len(orders):
        raise LayoutError(
            f"{key}: needs one entry per order in start_all_orders ({len(orders)}), got {shown(values)}", source
        )
    time = key == "recipe_times"
    return {r: _checked_number(v, f"{key}[{k}]", source, time=time) for k, (r, v) in enumerate(zip(orders, values))}


# ------------------------------------------------------------ native YAML


def _yaml_recipe_settings(raw: Any, source: str, key: str) -> dict[str, Any]:
    """``values`` / ``cook_times``: a number for all recipes, or a mapping of ingredient or
    recipe (``onion+onion+tomato``) to number."""
    time = key == "cook_times"
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        return {"single": _checked_number(raw, key, source, time=time)}
    out: dict[str, Any] = {"per_recipe": {}}
    for k, v in raw.items():
        _checked_number(v, f"{key}.{k}", source, time=time)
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
    unknown = sorted(map(str, set(data) - YAML_FIELDS))
    if unknown:
        raise LayoutError(f"{unknown[0]}: {unknown_field(unknown[0], sorted(YAML_FIELDS))}", src)
    if "grid" not in data:
        raise LayoutError("missing field 'grid'", src)
    grid = data["grid"]
    if not isinstance(grid, (str, list)):
        raise LayoutError(f"grid: expected text or a list of rows, got {shown(grid)}", src)
    for key in ("name", "notes"):
        if not isinstance(data.get(key, ""), str):
            raise LayoutError(f"{key}: expected a string, got {shown(data[key])}", src)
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
        order_bonus=_checked_number(data.get("order_bonus", 2), "order_bonus", src, infinite=True, required=True),
    )
    return parse_grid(
        grid,
        name=str(data.get("name", default_name)),
        source=source,
        orders=_recipes(data.get("orders"), src, "orders"),
        bonus_orders=_recipes(data.get("bonus_orders"), src, "bonus_orders"),
        recipe_book=book,
        shaping=_shaping(data.get("rew_shaping"), src, "rew_shaping"),
        start_state=_start_state(data.get("start_state"), src),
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
    except UnicodeDecodeError as exc:
        raise LayoutError(f"not UTF-8 text (byte {exc.start})", source) from None
    if path.suffix == ".layout":
        return layout_from_overcooked_ai_dict(read_overcooked_ai_dict(text, source), path.stem, source)
    if path.suffix in (".yaml", ".yml"):
        try:
            data = yaml.safe_load(text)
        except RecursionError:
            raise LayoutError("invalid YAML: nested too deeply", source) from None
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
