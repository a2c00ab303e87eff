"""The sixth stop's parts of the mode switch: event-triggered checks (``trigger_idle``), the check
read over the ticks since the event, and a check asked without the monitor and model first
(``check_alone``)."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import mode_model_spec

from monta.agent import MonTA
from monta.partner_inference import PartnerTracker
from overcooked_pz.clock import SimulatedRealtimeClock
from overcooked_pz.errors import UserError
from overcooked_pz.latency import parse_latency
from overcooked_pz.layout import load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state
from overcooked_pz.stats import PolicyStats

SIMULATE = {"switch_check": "simulate", "check_draws": 1, "partner_library": ["greedy", "stay"], "check_state": "snapshot"}


def _beside(partner: str, ticks: int, spec: dict, **params: object) -> MonTA:
    """A MonTA (seat 0) beside ``partner`` on cramped_room for ``ticks`` paused ticks."""
    layout = load_layout("cramped_room")
    robot = MonTA(strategy="modes", mode_model=spec, **SIMULATE, **params)
    other = make_policy(partner)
    robot.reset(layout, 0, 0)
    other.reset(layout, 1, 1)
    rollout(layout, initial_state(layout), [robot, other], ticks)
    return robot


@pytest.fixture
def never_park(tmp_path: Path) -> dict:
    """A model whose first pick says work and whose own switches are gated off (the check decides)."""
    return mode_model_spec(tmp_path / "m", {}, {"left": -1e4}, margin=None)


def test_a_partner_standing_still_triggers_a_check_between_periodic_ones(never_park: dict) -> None:
    # periodic checks at ticks 10 and 110; the idle partner has stood still 15 ticks at tick 15
    robot = _beside("stay", 40, never_park, switch_from=10, switch_every=100, trigger_idle=15)
    assert robot.stats.counters["mode_checks"] == 2


def test_without_a_trigger_the_same_game_checks_on_the_schedule_alone(never_park: dict) -> None:
    robot = _beside("stay", 40, never_park, switch_from=10, switch_every=100)
    assert robot.stats.counters["mode_checks"] == 1


def test_a_trigger_fires_once_a_still_stretch(never_park: dict) -> None:
    robot = _beside("stay", 90, never_park, switch_from=10, switch_every=100, trigger_idle=15)
    assert robot.stats.counters["mode_check_triggers"] == 1


def test_a_moving_partner_never_triggers_a_check(never_park: dict) -> None:
    # the greedy script on cramped_room never stands still 15 ticks in its first 60
    robot = _beside("greedy", 60, never_park, switch_from=10, switch_every=100, trigger_idle=15)
    assert robot.stats.counters.get("mode_check_triggers", 0) == 0


def _stopping_game(stop: int, ticks: int) -> list:
    layout = load_layout("cramped_room")
    robot, other = make_policy("greedy"), make_policy("switching", before="greedy", after="stay", at=stop)
    robot.reset(layout, 0, 0)
    other.reset(layout, 1, 5)
    game = rollout(layout, initial_state(layout), [robot, other], ticks, record=True)
    return [*game.states, game.final]


def test_a_partner_that_stopped_ten_ticks_ago_is_still_read_as_greedy_over_the_whole_window() -> None:
    tracker = PartnerTracker(load_layout("cramped_room"), 1, ("greedy", "stay"), 40, seed=9)
    tracker.observe(_stopping_game(40, 50))
    assert tracker.inference().partner == "greedy"


def test_read_over_the_ticks_since_it_stopped_the_same_partner_is_the_idle_member() -> None:
    tracker = PartnerTracker(load_layout("cramped_room"), 1, ("greedy", "stay"), 40, seed=9)
    tracker.observe(_stopping_game(40, 50))
    assert tracker.inference(last=10).partner == "stay"


def test_a_short_read_counts_only_its_ticks() -> None:
    tracker = PartnerTracker(load_layout("cramped_room"), 1, ("greedy", "stay"), 40, seed=9)
    tracker.observe(_stopping_game(40, 50))
    assert tracker.inference(last=10).ticks == 10


def _switch_tick(spec: dict, ticks: int, **params: object) -> int:
    """Ticks of forced_coordination under a real-time clock (every thought one tick late) after
    which the parked robot has switched to work (the check finds working wins there)."""
    layout = load_layout("forced_coordination")
    robot = MonTA(strategy="modes", mode_model=spec, switch_from=20, **SIMULATE, **params)
    other = make_policy("greedy")
    robot.reset(layout, 0, 0)
    other.reset(layout, 1, 1)
    clock = SimulatedRealtimeClock(PolicyStats(), tick_hz=10, latency=parse_latency({"fixed": 0.1}, "latency"))
    rollout(layout, initial_state(layout), [robot, other], ticks, clocks=[clock, SimulatedRealtimeClock(PolicyStats())])
    return robot.stats.counters.get("strategy_greedy", 0)


def test_a_check_asked_alone_lands_two_thoughts_earlier_in_real_time(tmp_path: Path) -> None:
    # asked at tick 20: alone it lands at 21; after the monitor (21) and the model (22) it lands at 23
    spec = mode_model_spec(tmp_path / "m", {"left": 1e4}, {"left": 1e4}, margin=None)  # parks first
    assert _switch_tick(spec, 22, check_alone=True) == 1


def test_a_check_after_the_monitor_and_model_has_not_landed_by_then(tmp_path: Path) -> None:
    spec = mode_model_spec(tmp_path / "m", {"left": 1e4}, {"left": 1e4}, margin=None)
    assert _switch_tick(spec, 22) == 0


def test_a_check_asked_alone_never_calls_the_monitor(never_park: dict) -> None:
    robot = _beside("greedy", 40, never_park, switch_from=10, check_alone=True)
    assert "monitor" not in robot.stats.latencies


def test_a_trigger_without_a_check_is_one_line(never_park: dict) -> None:
    with pytest.raises(UserError, match=r"monta\.trigger_idle: 20 triggers the mode check; it needs switch_check"):
        MonTA(strategy="modes", mode_model=never_park, trigger_idle=20)


def test_check_alone_beside_the_agree_rule_is_one_line(never_park: dict) -> None:
    with pytest.raises(UserError, match=r"monta\.check_alone: .* needs switch_check: simulate, got switch_check: agree"):
        MonTA(strategy="modes", mode_model=never_park, switch_check="agree", check_alone=True)


def test_a_negative_trigger_is_one_line(never_park: dict) -> None:
    with pytest.raises(UserError, match=r"monta\.trigger_idle"):
        MonTA(strategy="modes", mode_model=never_park, switch_check="simulate", trigger_idle=-1)


# ---------------------------------------------------------------- a still partner's items


def _pot_beside_a_still_partner(still_partner_items: int) -> tuple[str, ...]:
    """The pot's ingredients after 60 ticks of a greedy robot (seat 1) beside a partner that stands
    holding the pot's last onion (seat 0, :func:`conftest.holding_last_onion` with the seats' roles
    swapped)."""
    from conftest import LAST_ONION, holding_last_onion

    still, robot = make_policy("stay"), make_policy("greedy", still_partner_items=still_partner_items)
    still.reset(LAST_ONION, 0, 0)
    robot.reset(LAST_ONION, 1, 0)
    final = rollout(LAST_ONION, holding_last_onion(), [still, robot], 60).final
    return final.objects[(4, 4)].ingredients


def test_a_greedy_robot_waits_all_game_for_the_onion_a_still_partner_holds() -> None:
    assert _pot_beside_a_still_partner(0) == ("onion", "onion")


def test_with_still_partner_items_it_fetches_the_last_onion_itself() -> None:
    assert _pot_beside_a_still_partner(5) == ("onion", "onion", "onion")


def test_a_moving_partners_items_still_count_as_on_their_way() -> None:
    # the greedy partner on cramped_room never stands still 5 ticks in 30: no plan is made on emptied hands
    layout = load_layout("cramped_room")
    robot, other = make_policy("greedy", still_partner_items=5), make_policy("greedy")
    robot.reset(layout, 0, 0)
    other.reset(layout, 1, 1)
    rollout(layout, initial_state(layout), [robot, other], 30)
    assert robot.stats.counters.get("still_partner_plans", 0) == 0


def test_a_negative_still_partner_items_is_one_line() -> None:
    with pytest.raises(UserError, match=r"still_partner_items: -1 is not a whole number of ticks >= 0"):
        make_policy("greedy", still_partner_items=-1)


def test_monta_hands_still_partner_items_to_its_executor_and_its_forward_work(never_park: dict) -> None:
    robot = MonTA(strategy="modes", mode_model=never_park, **SIMULATE, still_partner_items=7)
    assert (robot.executor.still_partner_items, robot._work_player().still_partner_items) == (7, 7)


# ---------------------------------------------------------------- greedy draws


def test_more_greedy_draws_play_more_forward_games_against_the_greedy_member() -> None:
    from monta.mode_check import CheckConfig, check_modes

    layout = load_layout("cramped_room")
    robot, other = make_policy("greedy"), make_policy("greedy")
    robot.reset(layout, 0, 0)
    other.reset(layout, 1, 1)
    game = rollout(layout, initial_state(layout), [robot, other], 30, record=True)
    states = [*game.states, game.final]
    played: list[int] = []

    def work() -> object:
        played.append(1)
        return make_policy("greedy")

    config = CheckConfig("simulate", 20, 2, 0.0, 40, ("greedy",), "posterior", greedy_draws=3)
    check_modes(layout, states, 0, "work", config, PartnerTracker(layout, 1, ("greedy",), 40), work, seed=0)
    assert len(played) == 3  # one work game per draw (the park games play a park robot)


def test_a_zero_greedy_draws_is_one_line(never_park: dict) -> None:
    with pytest.raises(UserError, match=r"monta\.check_greedy_draws"):
        MonTA(strategy="modes", mode_model=never_park, switch_check="simulate", check_greedy_draws=0)


def test_a_parked_monta_keeps_counting_how_long_its_partner_has_stood_still(tmp_path: Path) -> None:
    # parks from tick 0 (its executor does not act), beside an idle partner: once it works, the count is not restarted
    spec = mode_model_spec(tmp_path / "m", {}, {"left": 1e4}, margin=None)
    layout = load_layout("cramped_room")
    robot = MonTA(strategy="modes", mode_model=spec, mode_switch=False, still_partner_items=5)
    other = make_policy("stay")
    robot.reset(layout, 0, 0)
    other.reset(layout, 1, 1)
    rollout(layout, initial_state(layout), [robot, other], 30)
    assert robot.executor.still_partner_ticks == 29
