"""Replay Overcooked-AI's recorded traces and require every state and reward to match."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from overcooked_pz.constants import ACTION_INTERACT, ACTION_STAY, DIRECTION_ACTION
from overcooked_pz.layout import load_layout, parse_grid
from overcooked_pz.recipes import RecipeBook
from overcooked_pz.rules import step
from overcooked_pz.state import OvercookedState

DATA = Path(__file__).parent / "data" / "overcooked_ai"


def action_index(a) -> int:
    if a == "interact" or a == "INTERACT":
        return ACTION_INTERACT
    a = tuple(a)
    return ACTION_STAY if a == (0, 0) else DIRECTION_ACTION[a]


def normalise(d: dict) -> dict:
    """Compare states regardless of object order (Overcooked-AI keeps a dict of objects)."""
    d = json.loads(json.dumps(d))
    d["objects"] = sorted(d["objects"], key=lambda o: o["position"])
    for o in d["objects"] + [p["held_object"] for p in d["players"] if p["held_object"]]:
        o.pop("_cooking_tick", None)
        if o["name"] == "soup":
            o["cooking_tick"] = o.get("cooking_tick", o.get("_cooking_tick"))
    d["all_orders"] = sorted(map(json.dumps, d["all_orders"]))
    d["bonus_orders"] = sorted(map(json.dumps, d["bonus_orders"]))
    return d


def first_difference(expected: dict, actual: dict) -> str:
    for key in expected:
        if expected[key] != actual.get(key):
            return f"{key}: expected {expected[key]!r}, got {actual.get(key)!r}"
    return "equal"


def test_mdp_test_random_trace_matches_every_state_and_reward() -> None:
    trace = json.loads((DATA / "mdp_test_random_1500.json").read_text())
    layout = load_layout("mdp_test")
    states, actions, rewards = trace["ep_states"][0], trace["ep_actions"][0], trace["ep_rewards"][0]
    assert len(actions) == 1500
    assert len(states) == 1500  # states[t] is the state before actions[t]
    state = OvercookedState.from_dict(states[0], layout.recipe_book.time)
    for t, (joint, reward) in enumerate(zip(actions, rewards)):
        state, info = step(layout, state, [action_index(a) for a in joint])
        assert info.sparse == reward, f"step {t}: reward {info.sparse} != {reward}"
        if t + 1 == len(states):
            break
        expected = normalise(states[t + 1])
        actual = normalise(state.to_dict())
        assert actual == expected, f"step {t}: {first_difference(expected, actual)}"
    assert sum(rewards) > 0, "the trace delivers at least one soup"


def human_games():
    rows = list(csv.DictReader((DATA / "human_human_2020_sample.csv").open()))
    games: dict[str, list[dict]] = {}
    for r in rows:
        games.setdefault(r["trial_id"], []).append(r)
    return games


HUMAN_BOOK = RecipeBook(onion_value=21, tomato_value=13, onion_time=15, tomato_time=7)


@pytest.mark.parametrize("trial", sorted(human_games()))
def test_human_human_games_replay_exactly(trial: str) -> None:
    rows = human_games()[trial]
    terrain = json.loads(rows[0]["layout"])
    first = json.loads(rows[0]["state"])
    grid = ["".join(r) for r in terrain]
    # Starts come from the recorded state; mark them on the grid for the parser.
    marked = [list(r) for r in grid]
    for k, p in enumerate(first["players"]):
        marked[p["position"][1]][p["position"][0]] = str(k + 1)
    layout = parse_grid(["".join(r) for r in marked], name=rows[0]["layout_name"], recipe_book=HUMAN_BOOK)
    state = OvercookedState.from_dict(first, layout.recipe_book.time)
    chained = state
    for t in range(len(rows) - 1):
        joint = [action_index(a) for a in json.loads(rows[t]["joint_action"])]
        # Chained replay from the first state ...
        chained, info = step(layout, chained, joint)
        expected = normalise(json.loads(rows[t + 1]["state"]))
        assert normalise(chained.to_dict()) == expected, (
            f"{trial} step {t}: {first_difference(expected, normalise(chained.to_dict()))}"
        )
        assert info.sparse == float(rows[t]["reward"]), f"{trial} step {t}: reward {info.sparse} != {rows[t]['reward']}"
        # ... and one step from each recorded state.
        recorded = OvercookedState.from_dict(json.loads(rows[t]["state"]), layout.recipe_book.time)
        assert normalise(step(layout, recorded, joint)[0].to_dict()) == expected
