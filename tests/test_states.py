"""Impossible states are refused with a StateError naming the field (issue 13's accepted or
crashing cases become regression tests), and a hypothesis property: a mutated state dict either
loads into a state the env can observe and step, or raises StateError, nothing else."""

from __future__ import annotations

import copy
import random
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import overcooked_pz
from overcooked_pz.errors import StateError, UserError
from overcooked_pz.layout import load_layout
from overcooked_pz.state import OvercookedState, check_state

LAYOUT = "cramped_room"  # XXPXX / O  2O / X1  X / XDXSX


def _state(**changes: Any) -> dict[str, Any]:
    """A possible cramped_room state: an onion on a counter, an idle soup in the pot."""
    env = overcooked_pz.parallel_env(layout=LAYOUT)
    env.reset()
    data = env.state_dict()
    data["objects"] = [
        {"name": "onion", "position": [0, 2]},
        {"name": "soup", "position": [2, 0], "_ingredients": [{"name": "onion"}], "cooking_tick": -1, "cook_time": -1},
    ]
    data.update(changes)
    return data


def _reset(data: dict[str, Any]) -> None:
    overcooked_pz.parallel_env(layout=LAYOUT).reset(options={"state": data})


def test_the_base_state_is_possible() -> None:
    env = overcooked_pz.parallel_env(layout=LAYOUT)
    env.reset(options={"state": _state()})
    assert len(env.game_state.objects) == 2


IMPOSSIBLE = {
    "object on a floor cell": (
        {"objects": [{"name": "onion", "position": [2, 1]}]},
        r"objects\[0\]\.position: onion at \[2, 1\] is not on a counter or pot \(floor\)",
    ),
    "object on a dispenser": (
        {"objects": [{"name": "dish", "position": [0, 1]}]},
        r"objects\[0\]\.position: dish at \[0, 1\] is not on a counter or pot \(onion dispenser\)",
    ),
    "object at negative coordinates numpy would wrap": (
        {"objects": [{"name": "onion", "position": [-3, 0]}]},
        r"objects\[0\]\.position: onion at \[-3, 0\] is not on a counter or pot \(outside the 5x4 grid\)",
    ),
    "object off the grid": (
        {"objects": [{"name": "onion", "position": [40, 0]}]},
        r"objects\[0\]\.position: .* \(outside the 5x4 grid\)",
    ),
    "onion as a pot's object": (
        {"objects": [{"name": "onion", "position": [2, 0]}]},
        r"objects\[0\]\.name: a pot holds a soup, not 'onion'",
    ),
    "cooking soup on a counter": (
        {
            "objects": [
                {"name": "soup", "position": [0, 2], "_ingredients": ["onion"] * 3, "cooking_tick": 3, "cook_time": 20}
            ]
        },
        r"objects\[0\]: a soup on a counter is a plated, ready soup; this one is cooking \(tick 3 of 20\)",
    ),
    "soup with no ingredients": (
        {"objects": [{"name": "soup", "position": [2, 0], "_ingredients": [], "cooking_tick": -1}]},
        r"objects\[0\]\._ingredients: a soup with no ingredients",
    ),
    "negative timestep": ({"timestep": -5}, r"timestep: -5 is not in 0\.\.2147483647"),
    "cooking tick past the cook time": (
        {
            "objects": [
                {"name": "soup", "position": [2, 0], "_ingredients": ["onion"], "cooking_tick": 10**30, "cook_time": 20}
            ]
        },
        r"objects\[0\]\.cooking_tick: 1000000000000000000000000000000 is past the cook time 20",
    ),
    "infinite timestep": ({"timestep": float("inf")}, r"timestep: expected an integer, got inf"),
    "infinite cooking tick": (
        {"objects": [{"name": "soup", "position": [2, 0], "_ingredients": ["onion"], "cooking_tick": float("inf")}]},
        r"objects\[0\]\.cooking_tick: expected an integer, got inf",
    ),
    "legacy soup of a billion onions": (
        {"objects": [{"name": "soup", "position": [2, 0], "state": ["onion", 10**9, 0]}]},
        r"objects\[0\]\.state: expected \[ingredient, 1\.\.3, cook time\]",
    ),
    "cooking tick below idle": (
        {"objects": [{"name": "soup", "position": [2, 0], "_ingredients": ["onion"], "cooking_tick": -7}]},
        r"objects\[0\]\.cooking_tick: -7",
    ),
}


@pytest.mark.parametrize("case", sorted(IMPOSSIBLE))
def test_impossible_state_is_refused_naming_the_field(case: str) -> None:
    changes, message = IMPOSSIBLE[case]
    with pytest.raises(StateError, match=message):
        _reset(_state(**changes))


def test_player_holding_an_unready_soup_is_refused() -> None:
    data = _state()
    soup = {"name": "soup", "position": [1, 2], "_ingredients": ["onion"] * 3, "cooking_tick": 5, "cook_time": 20}
    data["players"][0]["held_object"] = soup
    with pytest.raises(StateError, match=r"players\[0\]\.held_object: a player only ever holds a ready soup"):
        _reset(data)


def test_player_holding_a_ready_soup_is_possible() -> None:
    data = _state()
    soup = {"name": "soup", "position": [1, 2], "_ingredients": ["onion"] * 3, "cooking_tick": 20, "cook_time": 20}
    data["players"][0]["held_object"] = soup
    env = overcooked_pz.parallel_env(layout=LAYOUT)
    env.reset(options={"state": data})
    assert env.game_state.players[0].held.is_ready


def test_player_off_the_floor_is_refused() -> None:
    data = _state()
    data["players"][1]["position"] = [0, 0]
    with pytest.raises(StateError, match=r"players\[1\]\.position: \[0, 0\] is not a floor cell \(counter\)"):
        _reset(data)


def test_state_objects_are_checked_as_well_as_dicts() -> None:
    layout = load_layout(LAYOUT)
    state = OvercookedState.from_dict(_state(objects=[{"name": "onion", "position": [2, 1]}]))  # no layout: parsed only
    with pytest.raises(StateError, match=r"objects\[0\]\.position"):
        check_state(state, layout)


def test_from_dict_with_a_layout_checks_the_state() -> None:
    with pytest.raises(StateError, match=r"objects\[0\]\.name: a pot holds a soup"):
        OvercookedState.from_dict(_state(objects=[{"name": "dish", "position": [2, 0]}]), layout=load_layout(LAYOUT))


def test_state_error_is_a_user_error_with_field_and_reason() -> None:
    with pytest.raises(StateError, match="timestep") as info:
        _reset(_state(timestep=-5))
    assert isinstance(info.value, UserError)
    assert info.value.field == "timestep"
    assert info.value.reason == "-5 is not in 0..2147483647"


# ------------------------------------------------------------------ property: StateError or a usable state

HOSTILE_VALUES = [
    -3,
    -1,
    0,
    1,
    2,
    3,
    7,
    10**30,
    float("inf"),
    float("nan"),
    1e400,
    -5,
    True,
    None,
    "x",
    "soup",
    "onion",
    "dish",
    [],
    {},
    [-3, 0],
    [2, 0],
    [0, 2],
    [100, 100],
    [1, 1],
    [2, 1],
    [0, -1],
    ["onion"],
    [{"name": "onion"}],
]


def _paths(value: Any, prefix: tuple = ()) -> list[tuple]:
    """Every key/index path inside a JSON-like value."""
    out = [prefix] if prefix else []
    if isinstance(value, dict):
        for k, v in value.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            out += _paths(v, (*prefix, i))
    return out


def _mutate(data: dict[str, Any], rng: random.Random, count: int) -> dict[str, Any]:
    data = copy.deepcopy(data)
    for _ in range(count):
        paths = _paths(data)
        if not paths:
            break
        path = rng.choice(paths)
        parent = data
        for key in path[:-1]:
            parent = parent[key]
        if rng.random() < 0.15 and isinstance(parent, dict):
            del parent[path[-1]]
        else:
            parent[path[-1]] = copy.deepcopy(rng.choice(HOSTILE_VALUES))
    return data


def _cooking_state() -> dict[str, Any]:
    data = _state()
    data["objects"][1].update({"_ingredients": ["onion"] * 3, "cooking_tick": 4, "cook_time": 20})
    data["players"][1]["held_object"] = {"name": "onion", "position": data["players"][1]["position"]}
    return data


@settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**32 - 1), st.integers(1, 3), st.booleans())
def test_mutated_state_loads_or_raises_state_error(seed: int, count: int, cooking: bool) -> None:
    data = _mutate(_cooking_state() if cooking else _state(), random.Random(seed), count)
    env = overcooked_pz.parallel_env(layout=LAYOUT)
    try:
        env.reset(options={"state": data})
    except StateError as exc:
        assert not str(exc).startswith("malformed state"), "the refusal names the field, not a Python error"
        return
    check_state(env.game_state, env.layout)  # what loaded is possible, so the engine can use it
    observations, *_ = env.step({a: 5 for a in env.agents})
    assert set(observations) == set(env.possible_agents)
