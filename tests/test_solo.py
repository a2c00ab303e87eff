"""The seventh stop's mode ``solo``: greedy play planned as if the partner held and claimed nothing
(:class:`baselines.greedy.GreedyAgent`'s ``solo``), a third mode the mode check plays forward
(``check_modes``), and MonTA switching to it."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest
from conftest import LAST_ONION, holding_last_onion, mode_model_spec

from monta.agent import MonTA
from monta.mode_check import CheckConfig, check_modes
from monta.partner_inference import PartnerTracker
from overcooked_pz.errors import UserError
from overcooked_pz.layout import load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state

SIMULATE = {"switch_check": "simulate", "check_draws": 1, "partner_library": ["greedy", "stay"],
            "check_state": "snapshot", "switch_from": 10, "max_switches": 3, "first_pick": "work",
            "check_horizon": 150}
POT = (4, 4)


@pytest.fixture
def never_park(tmp_path: Path) -> dict:
    """A model whose first pick says work and whose own switches are gated off (the check decides)."""
    return mode_model_spec(tmp_path / "m", {}, {"left": -1e4}, margin=None)


def _beside_a_still_partner(robot: object, ticks: int) -> object:
    """``robot`` (seat 1, in the side corridor) for ``ticks`` ticks beside a partner that stands
    holding the pot's last onion (seat 0, :func:`conftest.holding_last_onion` with the roles swapped,
    moved to the corridor's far end (1, 1), off every way to the dish, the pot and the serving cell):
    the rollout."""
    s = holding_last_onion()
    start = s.with_players((replace(s.players[0], position=(1, 1)), s.players[1]))
    still = make_policy("stay")
    still.reset(LAST_ONION, 0, 0)
    robot.reset(LAST_ONION, 1, 0)
    return rollout(LAST_ONION, start, [still, robot], ticks, record=True)


# ---------------------------------------------------------------- the greedy play


def test_a_greedy_robot_beside_a_partner_holding_the_last_onion_scores_nothing() -> None:
    assert _beside_a_still_partner(make_policy("greedy"), 60).score == 0


def test_a_solo_greedy_robot_fetches_that_onion_itself_and_serves_the_soup() -> None:
    assert _beside_a_still_partner(make_policy("greedy", solo=True), 60).score == 20


def test_solo_plans_on_emptied_hands_from_the_first_tick() -> None:
    robot = make_policy("greedy", solo=True)
    _beside_a_still_partner(robot, 3)
    assert robot.stats.counters["solo_plans"] == 3


def test_solo_still_plans_around_the_partners_cell() -> None:
    # the only way from (3, 1) down is the doorway (3, 2): with the partner there the solo robot
    # gets no plan through it, as the greedy rules (blocked cells are the partner's, hands or not)
    layout = load_layout("cramped_room")
    robot = make_policy("greedy", solo=True)
    robot.reset(layout, 0, 0)
    state = initial_state(layout)
    assert robot._blocked(state) == (state.players[1].position,)


def test_a_solo_value_that_is_not_a_bool_is_one_line() -> None:
    with pytest.raises(UserError, match=r"solo: 'yes' is not true or false"):
        make_policy("greedy", solo="yes")


# ---------------------------------------------------------------- the check


def _check(modes: tuple[str, ...]):
    game = _beside_a_still_partner(make_policy("greedy"), 20)
    states = [*game.states, game.final]
    config = CheckConfig("simulate", 100, 1, 0.0, 40, ("greedy", "stay"), "posterior", "snapshot", modes=modes)
    tracker = PartnerTracker(LAST_ONION, 0, ("greedy", "stay"), 40)

    def work(solo: bool = False) -> object:
        return make_policy("greedy", solo=solo)

    return check_modes(LAST_ONION, states, 1, "work", config, tracker, work, seed=0)


def test_by_default_the_check_plays_work_and_park_only() -> None:
    assert sorted(_check(("work", "park")).scores) == ["park", "work"]


def test_beside_a_still_partner_holding_the_last_onion_solo_wins_the_forward_games() -> None:
    verdict = _check(("work", "park", "solo"))
    assert verdict.scores["solo"] > max(verdict.scores["work"], verdict.scores["park"])


def test_the_check_switches_to_the_mode_that_won() -> None:
    assert _check(("work", "park", "solo")).switch_to == "solo"


def test_with_two_modes_the_switch_goes_to_the_other_one() -> None:
    assert _check(("work", "park")).switch_to == "park"


# ---------------------------------------------------------------- MonTA


def test_monta_switches_to_solo_beside_a_still_partner_and_serves(never_park: dict) -> None:
    robot = MonTA(strategy="modes", mode_model=never_park, **SIMULATE, check_modes=["work", "park", "solo"])
    assert _beside_a_still_partner(robot, 60).score == 20


def test_monta_plays_solo_through_its_executor(never_park: dict) -> None:
    robot = MonTA(strategy="modes", mode_model=never_park, **SIMULATE, check_modes=["work", "park", "solo"])
    _beside_a_still_partner(robot, 40)
    assert (robot.strategy.chosen, robot.executor.solo) == ("solo", True)


def test_monta_without_solo_in_its_modes_waits_for_the_onion(never_park: dict) -> None:
    robot = MonTA(strategy="modes", mode_model=never_park, **SIMULATE)
    assert _beside_a_still_partner(robot, 60).score == 0


def test_monta_builds_a_solo_forward_player(never_park: dict) -> None:
    robot = MonTA(strategy="modes", mode_model=never_park, **SIMULATE, check_modes=["work", "park", "solo"])
    assert (robot._work_player().solo, robot._work_player(solo=True).solo) == (False, True)


def test_an_unknown_check_mode_is_one_line(never_park: dict) -> None:
    with pytest.raises(UserError, match=r"monta\.check_modes: unknown mode 'wait' \(known: work, park, solo\)"):
        MonTA(strategy="modes", mode_model=never_park, **SIMULATE, check_modes=["work", "park", "wait"])


def test_check_modes_without_park_is_one_line(never_park: dict) -> None:
    with pytest.raises(UserError, match=r"monta\.check_modes: \['work', 'solo'\] must hold work and park"):
        MonTA(strategy="modes", mode_model=never_park, **SIMULATE, check_modes=["work", "solo"])


def test_check_modes_without_a_check_is_one_line(never_park: dict) -> None:
    with pytest.raises(UserError, match=r"monta\.check_modes: .* needs switch_check: agree or simulate"):
        MonTA(strategy="modes", mode_model=never_park, check_modes=["work", "park", "solo"])
