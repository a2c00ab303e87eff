"""Malformed layout files: each one a LayoutError naming the file, field and value (issue 13).

The failing inputs of the hardening report are regression cases here; a property test mutates
shipped layouts (both the ``.layout`` and the YAML form) and asserts that loading raises only
:class:`LayoutError`, or loads a kitchen that then steps without error.
"""

from __future__ import annotations

import copy
import re
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from overcooked_pz.env import KitchenEnv
from overcooked_pz.layout import LayoutError, read_layout_file, read_overcooked_ai_dict, shipped_layout_paths

GRID = "XXPXX\nO1 2O\nXDXSX"
OAI = '{"grid": """XXPXX\n O1 2O\n XDXSX""", %s}'


def _yaml(tmp_path: Path, data: Any, name: str = "k.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return path


def _layout(tmp_path: Path, extra: str, name: str = "k.layout") -> Path:
    path = tmp_path / name
    path.write_text(OAI % extra)
    return path


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"grid": ["XXPXX", 12345, "XDXSX"]}, "k.yaml: row 1: grid: a row is text like 'XXPXX', got 12345"),
        ({"grid": GRID, "start_state": "players"}, "k.yaml: start_state: expected a state mapping (players, objects), got 'players'"),
        ({"grid": GRID, "start_state": {"players": 3}}, "k.yaml: start_state.players: expected a list of players, got 3"),
        ({"grid": GRID, "cook_times": ""}, "k.yaml: cook_times: expected an integer number of ticks in 0..1000000, got ''"),
        ({"grid": GRID, "cook_times": 2.5}, "k.yaml: cook_times: expected an integer number of ticks"),
        ({"grid": GRID, "values": True}, "k.yaml: values: expected a number, got True"),
        ({"grid": GRID, "values": {"onion": float("nan")}}, "k.yaml: values.onion: expected a number, got nan"),
        ({"grid": GRID, "order_bonus": "big"}, "k.yaml: order_bonus: expected a number, got 'big'"),
        ({"grid": GRID, "rew_shaping": [[1]]}, "k.yaml: rew_shaping: expected a mapping of shaping names to numbers, got [[1]]"),
        ({"grid": GRID, "rew_shaping": {"DISH_PICKUP_REWAD": 1}}, "k.yaml: rew_shaping.DISH_PICKUP_REWAD: unknown shaping reward"),
        ({"grid": GRID, "rew_shaping": {"DISH_PICKUP_REWARD": "x"}}, "k.yaml: rew_shaping.DISH_PICKUP_REWARD: expected a number, got 'x'"),
        ({"grid": GRID, "orders": [3]}, "k.yaml: orders[0]: expected a list of ingredient names, got 3"),
        ({"grid": GRID, "name": ["a"]}, "k.yaml: name: expected a string, got ['a']"),
        ({"grid": GRID, "gird": 1}, "k.yaml: gird: unknown field; did you mean 'grid'?"),
        ({"grid": GRID, "zzz": 1}, "k.yaml: zzz: unknown field (known: bonus_orders, cook_times, grid, "),
        ({"grid": GRID, 7: 1}, "k.yaml: 7: unknown field"),
        (
            {"grid": GRID, "start_state": {"players": [{"position": [1, 1]}, {"position": [9, 9]}]}},
            "k.yaml: start_state.players[1].position: [9, 9] is not a floor cell",
        ),
    ],
)
def test_malformed_yaml_fields_are_named(tmp_path: Path, data: Any, message: str) -> None:
    with pytest.raises(LayoutError, match="^" + re.escape(str(tmp_path / message.split(": ", 1)[0])) + re.escape(": " + message.split(": ", 1)[1])):
        read_layout_file(_yaml(tmp_path, data))


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ('"rew_shaping_params": [[1]]', "rew_shaping_params: expected a mapping of shaping names to numbers, got [[1]]"),
        ('"cook_time": ""', "cook_time: expected an integer number of ticks in 0..1000000, got ''"),
        ('"delivery_reward": True', "delivery_reward: expected a number, got True"),
        ('"order_bonus": None', "order_bonus: expected a number, got None"),
        ('"delivery_reward": 1' + "0" * 400, "delivery_reward: expected a finite number, got 1000"),
        ('"delivery_reward": float("inf")', "delivery_reward: expected a finite number, got inf"),
        ('"order_bonus": 1' + "0" * 400, "order_bonus: expected a finite number, got 1000"),
        ('"onion_value": "21"', "onion_value: expected a number, got '21'"),
        ('"start_state": [1]', "start_state: expected a state mapping (players, objects), got [1]"),
        ('"start_all_orders": [{"ingredients": ["onion"]}], "recipe_values": 5', "recipe_values: needs one entry per order"),
        ('"start_all_orders": [{"ingredients": ["onion"]}], "recipe_times": ["x"]', "recipe_times[0]: expected an integer number of ticks"),
        ('**{"cook_time": 1}', "only literals are allowed, found a '**' unpacking in a dict"),
        ('"cook_time": int("abc")', "int('abc') is not a number"),
        ('"cook_time": int(1e400)', "int(inf) is not a number"),
        ('"cook_time": int(b"1")', "int(b'1') is not a number"),
        ('"cook_time": float("x")', "float('x') is not a number"),
        ('"cook_time": __import__("os").system("true")', "only literals are allowed"),
        ('"cook_time": (lambda: 1)()', "only literals are allowed"),
        ('"cook_time": [x for x in "ab"]', "only literals are allowed"),
        ('"cook_time": {1, 2}', "only literals are allowed"),
        ('"cook_time": f"{1}"', "only literals are allowed"),
        ('"cook_time": b"1"', "only literals are allowed"),
        ('"cook_time": 1j', "only literals are allowed"),
        ('"cook_time": -"a"', "a sign goes before a number, got 'a'"),
        ('"cook_time": [*"ab"]', "only literals are allowed"),
        ('"cook_time": {[1]: 2}', "a dict key must be a string or number, got [1]"),
        ('"cook_time": ' + "9" * 5000, "not a Python literal: Exceeds the limit (4300 digits)"),
        ('"cook_time": ' + "[" * 3000 + "]" * 3000, "not a "),
    ],
)
def test_malformed_layout_files_and_literals_are_named(tmp_path: Path, extra: str, message: str) -> None:
    path = _layout(tmp_path, extra)
    with pytest.raises(LayoutError, match=re.escape(f"{path}: ") + r"(row \d+: )?" + re.escape(message)):
        read_layout_file(path)


def test_an_impossible_start_state_is_a_layout_error_naming_the_field(tmp_path: Path) -> None:
    soup_on_floor = {
        "players": [{"position": [1, 1], "orientation": [0, -1]}, {"position": [3, 1], "orientation": [0, -1]}],
        "objects": [{"name": "onion", "position": [2, 1]}],
    }
    path = _yaml(tmp_path, {"grid": "XXPXX\nO1 2O\nXDXSX", "start_state": soup_on_floor})
    layout = read_layout_file(path)
    with pytest.raises(LayoutError, match=re.escape(f"{path}: start_state.objects[0].position: onion at [2, 1] is not on a counter")):
        KitchenEnv(layout)


def test_a_layout_file_that_is_not_utf8_is_named(tmp_path: Path) -> None:
    for name in ("k.layout", "k.yaml"):
        path = tmp_path / name
        path.write_bytes(b"grid: caf\xe9\n")
        with pytest.raises(LayoutError, match=re.escape(f"{path}: not UTF-8 text (byte 9)")):
            read_layout_file(path)


def test_a_3000_deep_yaml_layout_is_named(tmp_path: Path) -> None:
    path = tmp_path / "deep.yaml"
    path.write_text("grid: " + "[" * 3000 + "]" * 3000 + "\n")
    with pytest.raises(LayoutError, match=re.escape(f"{path}: invalid YAML: nested too deeply")):
        read_layout_file(path)


# ----------------------------------------------------------------------------- property
JUNK = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**30), 10**30),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=8),
    st.lists(st.one_of(st.integers(-3, 12), st.text(max_size=6)), max_size=4),
    st.dictionaries(st.text(max_size=6), st.one_of(st.integers(-3, 12), st.text(max_size=6)), max_size=3),
    st.just([[1]]),
    st.just({"players": [{"position": [1, 1]}]}),
    st.just([["onion", "onion"]]),
)
LAYOUT_KEYS = (
    "grid", "start_state", "cook_time", "delivery_reward", "rew_shaping_params", "start_all_orders",
    "start_bonus_orders", "recipe_values", "recipe_times", "onion_value", "tomato_value", "onion_time",
    "tomato_time", "order_bonus",
)  # fmt: skip
YAML_KEYS = ("grid", "start_state", "cook_times", "values", "rew_shaping", "orders", "bonus_orders", "order_bonus", "name", "notes")
SHIPPED = sorted(shipped_layout_paths().items())


def _loads_and_steps(path: Path) -> None:
    """Loading (the file, then the kitchen's start state) raises LayoutError or nothing; a
    kitchen that loads then steps without error."""
    try:
        env = KitchenEnv(read_layout_file(path), horizon=8)
    except LayoutError:
        return
    env.reset(seed=0)
    for tick in range(8):
        env.step({agent: (tick + i) % 6 for i, agent in enumerate(env.agents)})


@pytest.mark.slow
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    pick=st.integers(0, len(SHIPPED) - 1),
    as_yaml=st.booleans(),
    changes=st.lists(st.tuples(st.integers(0, 20), JUNK, st.integers(0, 20)), min_size=1, max_size=3),
)
def test_random_mutations_of_shipped_layouts_raise_only_layout_errors(
    tmp_path: Path, pick: int, as_yaml: bool, changes: list[tuple[int, Any, int]]
) -> None:
    name, path = SHIPPED[pick]
    layout = read_layout_file(path)
    if as_yaml:
        data: dict[Any, Any] = copy.deepcopy(layout.to_yaml_dict())
        if layout.start_state is not None:
            data["start_state"] = copy.deepcopy(dict(layout.start_state))
        keys: tuple[str, ...] = YAML_KEYS
    else:
        data = read_overcooked_ai_dict(path.read_text(), str(path)) if path.suffix == ".layout" else {}
        data = data or {"grid": layout.grid_string()}
        keys = LAYOUT_KEYS
    for key_index, junk, row in changes:
        key = keys[key_index % len(keys)]
        grid = data.get("grid")
        if key == "grid" and isinstance(grid, str) and row % 2:
            rows = grid.split("\n")
            rows[row % len(rows)] = junk if isinstance(junk, str) else str(junk)
            data["grid"] = "\n".join(rows)
        else:
            data[key] = junk
    target = tmp_path / (f"{name}.yaml" if as_yaml else f"{name}.layout")
    target.write_text(yaml.safe_dump(data) if as_yaml else repr(data))
    _loads_and_steps(target)
