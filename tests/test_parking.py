"""Parking out of the partner's way for a whole game: the cell, the trivial team, and the strategy
MonTA-oracle's check, its learned strategy model and the joint planner's check compare."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
import pytest
from conftest import LAST_ONION, Prefers, doorway_standoff, holding_last_onion, play

from baselines import joint
from baselines.joint import STRATEGIES as TEAM_STRATEGIES
from baselines.simple import ParkAgent, set_down_action
from monta.features.candidate_rows import start_features
from monta.strategy.simulate import STRATEGIES, StrategyCheckConfig, check_strategies
from monta.training.strategy_model import StrategyModel
from overcooked_pz.adaptation.candidates import PartnerModel
from overcooked_pz.constants import ACTION_SOUTH, ACTION_STAY, DIRECTION_ACTION
from overcooked_pz.errors import UserError
from overcooked_pz.layout import load_layout
from overcooked_pz.layout.files import layout_from_yaml_dict
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state
from overcooked_pz.tasks import park_cell
from overcooked_pz.tasks.reach import reachable

# the robot (1) starts on the cell between the pot stub and the dish, the human (2) in a side
# corridor that no work needs: standing still shuts the human off, parking in that corridor does not
SIDE = layout_from_yaml_dict({"name": "park_side", "grid": "XXXXXXX\nX  2  X\nXXX XXX\nD 1  OX\nXXXSPXX"})


def _score(robot: str, partner: str, layout, seed: int = 0) -> float:
    return play(layout, [make_policy(robot), make_policy(partner)], 400, seeds=(seed, 7919 + seed)).score


def test_the_park_cell_is_off_every_work_route_of_the_partner() -> None:
    # the upper corridor's cells off the doorway column (x = 3) are on no route to the dish,
    # onions, pot or serving cell; the nearest to the robot at (2, 3) via the doorway is (2, 1)
    assert park_cell(SIDE, initial_state(SIDE), 0) == (2, 1)


def test_the_park_cell_on_monta_27_is_in_the_upper_corridor() -> None:
    layout = load_layout("monta_27")
    assert park_cell(layout, initial_state(layout), 0)[1] == 1


def test_parking_beats_standing_still_where_the_start_is_a_chokepoint() -> None:
    layout = load_layout("monta_27")
    assert (_score("stay", "greedy", layout), _score("park", "greedy", layout)) == (0.0, 180.0)


def test_a_parked_robot_ends_on_its_park_cell() -> None:
    episode = play(SIDE, [make_policy("park"), make_policy("greedy")], 30)
    assert episode.states[-1].players[0].position == (2, 1)


def test_the_strategy_check_parks_on_monta_27_with_a_greedy_partner() -> None:
    layout = load_layout("monta_27")

    def adaptive() -> Policy:  # a cheap stand-in for adaptive play: parking must beat it and the trivial ones
        return make_policy("greedy")

    config = StrategyCheckConfig(seeds=1)
    scores = check_strategies(layout, initial_state(layout), 0, PartnerModel("greedy"), config, adaptive, 0)
    assert scores.best == "park"


@pytest.mark.slow
def test_monta_oracle_parks_on_monta_27_and_scores_what_the_check_played() -> None:
    layout = load_layout("monta_27")
    robot = make_policy(
        "monta",
        monitor="oracle",
        subtask_adapter="oracle",
        path_adapter="oracle",
        allow_oracle=True,
        decide_every=16,
        counterfactual={"horizon": 100, "partner": "greedy"},
    )
    assert _score_policy(robot, layout) == 180.0


def _score_policy(robot, layout) -> float:
    return play(layout, [robot, make_policy("greedy")], 400).score


@pytest.mark.parametrize("parked", [0, 1])
def test_the_joint_planners_check_plays_parking_in_either_seat(monkeypatch: pytest.MonkeyPatch, parked: int) -> None:
    # the check offered only the joint plan (160 on monta_27) and the shipped parking strategy for
    # one seat (180): the team takes the parking strategy, and the parked seat ends on its park cell
    strategy = ("park", "greedy") if parked == 0 else ("greedy", "park")
    offered = tuple(s for s in TEAM_STRATEGIES if s in {("joint", "joint"), strategy})
    monkeypatch.setattr(joint, "STRATEGIES", offered)
    joint._checked.cache_clear()  # no check cached by an earlier test with every strategy offered
    layout = load_layout("monta_27")
    seats = [make_policy("joint"), make_policy("joint")]
    try:
        episode = play(layout, seats, 400)
    finally:
        joint._checked.cache_clear()  # nor one with two strategies left for a later test
    cell = park_cell(layout, initial_state(layout), parked)
    assert (seats[0].strategy, episode.score) == (strategy, 180.0)
    assert cell in {s.players[parked].position for s in episode.states}


def test_a_strategy_model_saved_before_parking_never_parks() -> None:
    layout = load_layout("monta_27")
    row = start_features(layout, initial_state(layout), 0, False)[0]
    n = len(row) - 1  # the park feature is the one appended last
    saved = {
        "strategies": ["adaptive", "greedy", "stay", "human_wait"],
        "mean": [0.0] * n,
        "scale": [1.0] * n,
        "weights": [[0.0] * (n + 1), [0.0] * n + [-5.0], [0.0] * n + [-5.0], [0.0] * n + [50.0]],
        "ridge": 1.0,
    }
    picks = StrategyModel.from_dict(saved).pick(row, listens=False)
    assert (picks.best, sorted(picks.scores)) == ("adaptive", ["adaptive", "greedy", "human_wait", "stay"])


def test_the_start_features_say_whether_the_partner_finishes_alone_with_the_robot_parked() -> None:
    layout = load_layout("monta_27")
    row = start_features(layout, initial_state(layout), 0, False)[0]
    frozen_at_start, parked = row[-5], row[-1]  # the human alone with the robot at its start / parked
    assert (float(frozen_at_start), float(parked)) == (0.0, 1.0)


def test_parking_scores_as_the_trivial_team_plays_it() -> None:
    layout = load_layout("monta_27")
    scores = [_score("park", "greedy", layout, seed) for seed in range(2)]
    assert np.mean(scores) == 180.0


def _predicting(strategy: str) -> Any:
    """A stand-in chooser whose strategy model predicts ``strategy`` everywhere (and no features)."""
    weights = np.zeros((len(STRATEGIES), 3))
    weights[STRATEGIES.index(strategy), -1] = 50.0
    return Prefers("nothing", StrategyModel(np.zeros(2), np.ones(2), weights, 1.0))


def test_a_strategy_model_beside_the_adapters_parks_the_robot() -> None:
    layout = load_layout("monta_27")
    robot = make_policy("monta", monitor="never", strategy_model=_predicting("park"))
    assert (_score_policy(robot, layout), robot.strategy.chosen) == (180.0, "park")


def test_a_strategy_model_predicting_adaptive_play_leaves_the_adapters_path_alone() -> None:
    layout = load_layout("monta_27")
    robot = make_policy("monta", monitor="never", strategy_model=_predicting("adaptive"))
    plain = make_policy("monta", monitor="never")
    assert _score_policy(robot, layout) == _score_policy(plain, layout)


def test_a_strategy_model_is_refused_beside_the_oracles_own_check() -> None:
    with pytest.raises(UserError, match="monta.strategy_model: only for the monitor-and-adapters path"):
        make_policy("monta", monitor="oracle", allow_oracle=True, strategy_model=_predicting("park"))


def test_a_late_predicted_park_first_steps_off_the_partners_route() -> None:
    # one tick in, the robot stands under monta_27's doorway with the human in it: no way round
    layout = load_layout("monta_27")
    start = initial_state(layout)
    robot_at, human_at = (replace(start.players[0], position=(4, 3)), replace(start.players[1], position=(4, 2)))
    state = start.with_players((robot_at, human_at))
    robot = make_policy("monta", monitor="never", strategy_model=_predicting("park"))
    robot.reset(layout, 0, 0)
    assert (robot.act(state, None), robot.stats.counters.get("park_cleared_way")) == (DIRECTION_ACTION[(-1, 0)], 1)


def test_a_predicted_park_with_a_free_way_walks_to_its_cell() -> None:
    layout = load_layout("monta_27")
    robot = make_policy("monta", monitor="never", strategy_model=_predicting("park"))
    robot.reset(layout, 0, 0)
    robot.act(initial_state(layout), None)
    assert robot.stats.counters.get("park_cleared_way") is None


def _parked_score(hands: str) -> float:
    robot, partner = ParkAgent(hands=hands), make_policy("greedy")
    robot.reset(LAST_ONION, 0, 0)
    partner.reset(LAST_ONION, 1, 0)
    return rollout(LAST_ONION, holding_last_onion(), [robot, partner], 100).score


def test_parking_with_the_pots_last_onion_in_hand_leaves_a_greedy_partner_waiting_for_it() -> None:
    assert _parked_score("keep") == 0.0


def test_a_park_that_sets_down_what_it_holds_lets_the_greedy_partner_cook_and_serve() -> None:
    assert _parked_score("set_down") == 40.0


def test_setting_down_puts_the_onion_on_a_free_counter_the_partner_reaches() -> None:
    robot = ParkAgent(hands="set_down")
    robot.reset(LAST_ONION, 0, 0)
    game = rollout(LAST_ONION, holding_last_onion(), [robot, make_policy("stay")], 8, record=True)
    dropped = {c for c, o in game.final.objects.items() if getattr(o, "name", None) == "onion"}
    assert (game.final.players[0].held, dropped <= set(reachable(LAST_ONION, (3, 1))), len(dropped)) == (None, True, 1)


def test_setting_down_with_empty_hands_is_no_move() -> None:
    assert set_down_action(LAST_ONION, initial_state(LAST_ONION), 0) is None


def test_an_unknown_park_hands_value_is_one_line() -> None:
    with pytest.raises(UserError, match="park.hands: expected one of keep, set_down, got 'drop'"):
        ParkAgent(hands="drop")


def test_an_unknown_monta_park_hands_value_is_one_line() -> None:
    with pytest.raises(UserError, match="monta.park_hands: expected one of 'keep' or 'set_down', got 'drop'"):
        make_policy("monta", monitor="never", park_hands="drop")


def _yielding(yield_way: bool) -> ParkAgent:
    robot = ParkAgent(yield_way=yield_way)
    robot.reset(LAST_ONION, 0, 0)
    return robot


def test_a_park_blocked_by_its_partner_waits_where_it_stands() -> None:
    assert _yielding(False).act(doorway_standoff()) == ACTION_STAY


def test_a_yielding_park_blocked_by_its_partner_backs_out_of_the_doorway() -> None:
    assert _yielding(True).act(doorway_standoff()) == ACTION_SOUTH


def _standoff_score(yield_way: bool, seed: int = 0) -> float:
    partner = make_policy("greedy")
    partner.reset(LAST_ONION, 1, seed)
    return rollout(LAST_ONION, doorway_standoff(), [_yielding(yield_way), partner], 100).score


def test_a_waiting_park_in_the_doorway_costs_every_order_where_the_partner_waits_too() -> None:
    # partner seed 0: the greedy script's unstuck draws never step it back (on most seeds they do)
    assert _standoff_score(False) == 0.0


def test_a_yielding_park_lets_the_greedy_partner_through_to_serve_on_every_seed() -> None:
    assert [_standoff_score(True, seed) for seed in range(6)] == [40.0] * 6


def test_a_non_boolean_park_yield_is_one_line() -> None:
    with pytest.raises(UserError, match="park.yield_way: expected true or false, got 'yes'"):
        ParkAgent(yield_way="yes")  # type: ignore[arg-type]


def test_a_non_boolean_monta_park_yield_is_one_line() -> None:
    with pytest.raises(UserError, match="monta.park_yield"):
        make_policy("monta", monitor="never", park_yield="often")
