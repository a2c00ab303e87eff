"""Partners that change behaviour mid-game (baselines/switching.py) and their population."""

from __future__ import annotations

import pytest
from conftest import play

from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import parse_config
from overcooked_pz.harness.population import POPULATIONS
from overcooked_pz.layout import load_layout
from overcooked_pz.plugins import make_policy


def test_greedy_then_idle_scores_what_greedy_scores_before_the_switch_and_nothing_after() -> None:
    layout = load_layout("asymmetric_advantages")
    alone = play(layout, [make_policy("stay"), make_policy("greedy")], 200).score
    switching = make_policy("switching", before="greedy", after="stay", at=200)
    episode = play(layout, [make_policy("stay"), switching], 400)
    assert alone > 0  # greedy alone serves orders in 200 ticks here
    assert episode.score == alone


def test_greedy_then_idle_stands_still_from_the_switch_tick_on() -> None:
    layout = load_layout("asymmetric_advantages")
    switching = make_policy("switching", before="greedy", after="stay", at=50)
    episode = play(layout, [make_policy("stay"), switching], 120)
    assert {a[1] for a in episode.actions[50:]} == {ACTION_STAY}


def test_idle_then_greedy_scores_only_after_it_starts_working() -> None:
    layout = load_layout("asymmetric_advantages")
    switching = make_policy("switching", before="stay", after="greedy", at=200)
    first_half = play(layout, [make_policy("stay"), switching], 200).score
    whole = play(layout, [make_policy("stay"), make_policy("switching", before="stay", after="greedy", at=200)], 400)
    assert first_half == 0.0
    assert whole.score > 0.0


def test_a_copy_started_mid_game_switches_at_the_same_tick() -> None:
    """The switch reads the state's tick, not a count of calls (the oracle simulates from mid-game)."""
    layout = load_layout("asymmetric_advantages")
    full = play(layout, [make_policy("stay"), make_policy("switching", before="greedy", after="stay", at=60)], 100)
    resumed = play(
        layout, [make_policy("stay"), make_policy("switching", before="greedy", after="stay", at=60)], 40,
        state=full.states[60],
    )
    assert {a[1] for a in resumed.actions} == {ACTION_STAY}


def test_a_bad_inner_policy_is_named_in_one_line() -> None:
    with pytest.raises(UserError, match=r"switching\.before: policy: unknown policy 'grredy'"):
        make_policy("switching", before="grredy")


def test_a_negative_switch_tick_is_refused() -> None:
    with pytest.raises(UserError, match=r"switching\.at: expected a whole number of ticks >= 0, got -1"):
        make_policy("switching", at=-1)


def test_the_switching_population_expands_into_its_four_members() -> None:
    data = {"teams": [{"name": "GA", "partners": ["greedy", {"population": "switching"}]}],
            "layouts": ["cramped_room"], "seeds": [0]}
    names = [t.name for t in parse_config(data).teams]
    assert names == [f"GA@switching.{m}" for m in POPULATIONS["switching"]]


def test_every_switching_member_builds_and_switches_at_tick_200() -> None:
    at = {m: spec["params"].get("at", spec["params"].get("switch_at")) for m, spec in POPULATIONS["switching"].items()}
    for spec in POPULATIONS["switching"].values():
        make_policy(spec["name"], **spec["params"])
    assert set(at.values()) == {200}
