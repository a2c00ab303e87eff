"""The mode check: the partner's type inferred from its last ticks, both modes played forward
against it, and the switch refused where the forward games say it loses."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from conftest import LAST_ONION, doorway_standoff, holding_last_onion

from monta.agent import MonTA
from monta.features.modes import DESIGN
from monta.mode_check import CheckConfig, check_modes, draw_seed, mode_robot, partner_weights
from monta.partner_inference import (
    ForwardPartners,
    Inference,
    PartnerTracker,
    available,
    infer_partner,
    partner_moves,
    replay,
)
from monta.training.modes import MODEL_FILE, ModeModel
from overcooked_pz.constants import ACTION_NORTH, ACTION_SOUTH, ACTION_STAY
from overcooked_pz.errors import UserError
from overcooked_pz.layout import load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state, step

FOUR = ("greedy", "paced", "slow", "fast")


def _game(layout_name: str, partner: str, ticks: int = 60, **params: object) -> list:
    """The states of a game of a greedy robot (seat 0) beside ``partner``, the last one included."""
    layout = load_layout(layout_name)
    robot, other = make_policy("greedy"), make_policy(partner, **params)
    robot.reset(layout, 0, 0)
    other.reset(layout, 1, 5)
    game = rollout(layout, initial_state(layout), [robot, other], ticks, record=True)
    return [*game.states, game.final]


def test_partner_inference_picks_greedy_for_a_greedy_partners_window() -> None:
    states = _game("cramped_room", "greedy")
    assert infer_partner(load_layout("cramped_room"), states, 1, FOUR, 40, seed=9).partner == "greedy"


def test_partner_inference_finds_a_slow_humanlike_partner_least_like_greedy() -> None:
    states = _game("forced_coordination", "humanlike", tempo=0.5)
    loglik = infer_partner(load_layout("forced_coordination"), states, 1, FOUR, 40, seed=9).loglik
    assert min(loglik, key=loglik.__getitem__) == "greedy"


def test_an_inference_fed_in_steps_equals_one_fed_the_game_at_once() -> None:
    layout = load_layout("cramped_room")
    states = _game("cramped_room", "humanlike", tempo=0.5)
    tracker = PartnerTracker(layout, 1, FOUR, 40, seed=9)
    for end in (11, 31, len(states)):
        tracker.observe(states[:end])
    assert tracker.inference().loglik == infer_partner(layout, states, 1, FOUR, 40, seed=9).loglik


def test_partner_moves_of_a_step_south_are_that_step_alone() -> None:
    layout = load_layout("cramped_room")
    start = initial_state(layout)
    after, _ = step(layout, start, [ACTION_STAY, ACTION_SOUTH])
    assert partner_moves(layout, start, after, 1) == frozenset({ACTION_SOUTH})


def test_the_library_offers_bc_only_where_a_model_learned_from_train_games_ships() -> None:
    names = ("greedy", "bc")
    assert (available(names, load_layout("cramped_room")), available(names, load_layout("monta_01"))) == (
        ("greedy", "bc"),
        ("greedy",),
    )


def _save(folder: Path, beta: dict[str, float], first: dict[str, float], margin: float | None) -> dict:
    folder.mkdir(exist_ok=True)
    vec = [np.asarray([terms.get(n, 0.0) for n in DESIGN]) for terms in (beta, first)]
    (folder / MODEL_FILE).write_text(json.dumps(ModeModel(vec[0], margin, {}, vec[1]).to_dict()))
    return {"kind": "modes", "path": str(folder)}


def _play(layout_name: str, spec: dict, ticks: int, **params: object) -> MonTA:
    layout = load_layout(layout_name)
    robot = MonTA(strategy="modes", mode_model=spec, **params)
    partner = make_policy("greedy")
    robot.reset(layout, 0, 0)
    partner.reset(layout, 1, 1)
    rollout(layout, initial_state(layout), [robot, partner], ticks)
    return robot


def test_the_simulation_gate_refuses_a_switch_the_simulation_says_loses(tmp_path: Path) -> None:
    # works first, and the model always proposes parking; on forced_coordination parking scores 0
    spec = _save(tmp_path / "m", {"left": 1e4}, {"left": -1e4}, margin=0.0)
    robot = _play("forced_coordination", spec, 90, switch_check="agree")
    assert (robot.stats.counters.get("mode_switches", 0), robot.stats.counters["mode_check_vetoes"]) == (0, 3)  # ticks 40, 60, 80


def test_without_the_check_the_same_model_switches_to_park(tmp_path: Path) -> None:
    spec = _save(tmp_path / "m", {"left": 1e4}, {"left": -1e4}, margin=0.0)
    robot = _play("forced_coordination", spec, 90)
    assert robot.stats.counters["strategy_park"] == 1


def test_the_simulate_rule_turns_a_park_to_work_where_the_partner_cannot_finish_alone(tmp_path: Path) -> None:
    # parks first, and the model (gated off) never proposes; the forward games find working wins
    spec = _save(tmp_path / "m", {"left": 1e4}, {"left": 1e4}, margin=None)
    robot = _play("forced_coordination", spec, 30, switch_check="simulate", switch_from=20, check_draws=1)
    assert robot.stats.counters.get("strategy_greedy", 0) == 1


def test_a_gated_off_model_with_the_agree_rule_never_checks(tmp_path: Path) -> None:
    spec = _save(tmp_path / "m", {"left": 1e4}, {"left": 1e4}, margin=None)
    robot = _play("forced_coordination", spec, 60, switch_check="agree", switch_from=20)
    assert robot.stats.counters.get("mode_checks", 0) == 0


def test_a_parked_robots_forward_game_keeps_its_park_cell() -> None:
    # a cell picked again from a later state can stand in the partner's way (gain2_low_006: 0 vs 100)
    layout = load_layout("cramped_room")
    robot = mode_robot("park", lambda: make_policy("greedy"), parked_on=(3, 2))  # a fresh park robot picks (2, 2)
    robot.reset(layout, 0, 0)
    final = rollout(layout, initial_state(layout), [robot, make_policy("stay")], 20).final
    assert final.players[0].position == (3, 2)


def test_an_unknown_library_member_is_one_line(tmp_path: Path) -> None:
    spec = _save(tmp_path / "m", {}, {}, margin=0.0)
    with pytest.raises(UserError, match=r"monta\.partner_library: unknown member 'robot'"):
        MonTA(strategy="modes", mode_model=spec, switch_check="simulate", partner_library=["greedy", "robot"])


def test_a_partner_pressing_into_the_wall_it_faces_may_have_stayed() -> None:
    layout = load_layout("cramped_room")
    start = initial_state(layout)
    after, _ = step(layout, start, [ACTION_STAY, ACTION_NORTH])  # it faces north, a counter there
    assert ACTION_STAY in partner_moves(layout, start, after, 1)


# ---------------------------------------------------------------- the third stop's parts


def test_a_work_first_robot_works_at_tick_0_where_the_model_would_park(tmp_path: Path) -> None:
    # the model's first value says park by a mile; first_pick: work does not assume the partner
    spec = _save(tmp_path / "m", {}, {"left": 1e4}, margin=None)
    robot = _play("cramped_room", spec, 5, switch_check="simulate", first_pick="work")
    assert (robot.stats.counters.get("strategy_greedy", 0), robot.stats.counters.get("strategy_park", 0)) == (1, 0)


def test_first_pick_work_outside_the_modes_strategy_is_one_line() -> None:
    with pytest.raises(UserError, match=r"monta\.first_pick: work is a first pick of strategy: modes"):
        MonTA(strategy="none", monitor="never", first_pick="work")


def test_an_idle_partner_is_inferred_as_the_stay_member() -> None:
    states = _game("cramped_room", "stay")
    assert infer_partner(load_layout("cramped_room"), states, 1, (*FOUR, "stay"), 40, seed=9).partner == "stay"


def test_before_any_tick_the_posterior_weighs_every_member_the_same() -> None:
    tracker = PartnerTracker(load_layout("cramped_room"), 1, FOUR, 40, seed=9)
    assert set(tracker.inference().posterior().values()) == {0.25}


def test_the_posterior_check_plays_against_both_of_two_tied_members_and_drops_an_unlikely_one() -> None:
    inference = Inference("slow", {"slow": -10.0, "paced": -10.0, "greedy": -60.0}, 40)
    assert partner_weights(inference, "posterior") == {"slow": 0.5, "paced": 0.5}


def test_the_likeliest_check_plays_against_the_likeliest_member_alone() -> None:
    inference = Inference("slow", {"slow": -10.0, "paced": -10.0, "greedy": -60.0}, 40)
    assert partner_weights(inference, "likeliest") == {"slow": 1.0}


def test_a_margin_above_what_the_other_mode_wins_keeps_the_robot_parked(tmp_path: Path) -> None:
    # the same game as the simulate rule's turn to work above, with a hysteresis no forward game passes
    spec = _save(tmp_path / "m", {"left": 1e4}, {"left": 1e4}, margin=None)
    robot = _play("forced_coordination", spec, 30, switch_check="simulate", switch_from=20, check_draws=1,
                  check_margin=1e6)
    assert robot.stats.counters.get("strategy_greedy", 0) == 0


def test_beside_an_idle_partner_the_posterior_check_scores_parking_at_nothing() -> None:
    layout = load_layout("cramped_room")
    states = _game("cramped_room", "stay", ticks=30)
    tracker = PartnerTracker(layout, 1, ("greedy", "stay"), 40, seed=9)
    config = CheckConfig("simulate", 100, 1, 0.0, 40, ("greedy", "stay"), "posterior")
    verdict = check_modes(layout, states, 0, "work", config, tracker, lambda: make_policy("greedy"), seed=0)
    assert verdict.scores["park"] == 0.0


def test_a_snapshot_partner_plays_the_forward_games_a_rebuilt_one_with_its_seed_plays() -> None:
    from monta.strategy.simulate import play_forward

    layout = load_layout("cramped_room")
    states = _game("cramped_room", "humanlike", ticks=200)
    forward = ForwardPartners(layout, 1)

    def scores(partner_of) -> list[int]:
        out = []
        for t in (40, 120, 200):  # one replica fed on from tick to tick, as a game's checks feed it
            for name in ("greedy", "paced", "slow", "stay"):
                for seed in (11, 12):
                    robot = make_policy("greedy")
                    robot.reset(layout, 0, 0)
                    out.append(play_forward(layout, states[t], robot, partner_of(name, seed, states[:t]), 0, 80, False))
        return out

    rebuilt = scores(lambda name, seed, history: replay(name, layout, 1, seed, history))
    assert scores(forward.partner) == rebuilt


def test_the_snapshot_check_reaches_the_verdict_of_the_rebuild_with_the_same_seeds() -> None:
    layout = load_layout("cramped_room")
    states = _game("cramped_room", "humanlike", ticks=150)
    config = CheckConfig("simulate", 80, 2, 0.0, 40, ("greedy", "paced", "slow", "stay"), "posterior", "snapshot")
    verdicts = []
    for forward in (None, ForwardPartners(layout, 1)):  # None: every partner rebuilt with draw_seed's seeds
        tracker = PartnerTracker(layout, 1, config.library, 40, seed=3)
        verdict = check_modes(layout, states, 0, "work", config, tracker, lambda: make_policy("greedy"), 3,
                              forward=forward)
        verdicts.append(verdict.scores)
    assert verdicts[1] == verdicts[0]


def test_snapshot_draw_seeds_are_fixed_for_the_game() -> None:
    # its replicas are seeded once; a seed that moved with the tick would need a rebuild
    assert draw_seed(3, 10, 1, "snapshot") == draw_seed(3, 30, 1, "snapshot")


def _forward_first_pick(layout_name: str, library: tuple[str, ...]) -> str:
    from monta.strategy.modes import ForwardFirst

    layout = load_layout(layout_name)
    check = CheckConfig("simulate", 150, 1, 10.0, 40, library, "likeliest", "snapshot")
    return ForwardFirst(check, lambda: make_policy("greedy")).pick(layout, initial_state(layout), 0, False).best


def test_a_forward_first_pick_parks_where_parking_wins_beside_the_only_member() -> None:
    # modes_low_003 (a training kitchen of the mode model: fine for a test): 40 parked vs 0 working in 150 ticks
    assert _forward_first_pick("monta/models/modes/kitchens/modes_low_003.yaml", ("greedy",)) == "park"


def test_a_forward_first_pick_works_where_an_idle_member_could_be_the_partner() -> None:
    # the same kitchen: beside a stay member parking scores nothing, and the uniform prior weighs it as much
    assert _forward_first_pick("monta/models/modes/kitchens/modes_low_003.yaml", ("greedy", "stay")) == "greedy"


def _park_verdict(hands: str) -> float:
    state = holding_last_onion()
    tracker = PartnerTracker(LAST_ONION, 1, ("greedy",), 40, seed=9)
    config = CheckConfig("simulate", 100, 1, 0.0, 40, ("greedy",), "posterior", park_hands=hands)
    verdict = check_modes(LAST_ONION, [state], 0, "work", config, tracker, lambda: make_policy("greedy"), seed=0)
    return verdict.scores["park"]


def test_the_checks_park_holding_the_pots_last_onion_scores_nothing_beside_a_greedy_partner() -> None:
    assert _park_verdict("keep") == 0.0


def test_the_checks_park_that_sets_down_first_scores_what_the_greedy_partner_then_cooks() -> None:
    assert _park_verdict("set_down") == 40.0


def test_a_set_down_park_of_the_live_robot_empties_its_hands_before_parking() -> None:
    robot = make_policy("monta", strategy="modes", mode_model={"kind": "modes", "path": "monta/models/modes"},
                        mode_switch=False, monitor="never", park_hands="set_down")
    robot.reset(LAST_ONION, 0, 0)
    robot.strategy.switch("park", holding_last_onion())  # as the mode switch's adaptation does
    state = holding_last_onion()
    for _ in range(8):
        state = step(LAST_ONION, state, [robot.act(state, None), ACTION_STAY])[0]
    assert state.players[0].held is None


def _standoff_verdict(yield_way: bool, seed: int = 3) -> float:
    tracker = PartnerTracker(LAST_ONION, 1, ("greedy",), 40, seed=9)
    config = CheckConfig("simulate", 100, 1, 0.0, 40, ("greedy",), "posterior", park_yield=yield_way)
    verdict = check_modes(LAST_ONION, [doorway_standoff()], 0, "work", config, tracker, lambda: make_policy("greedy"),
                          seed=seed)
    return verdict.scores["park"]


def test_the_checks_park_waiting_in_the_doorway_scores_nothing_on_a_draw_where_the_partner_waits_too() -> None:
    # robot seed 3: the greedy partner's draw never steps back either (on most draws it does)
    assert _standoff_verdict(False) == 0.0


def test_the_checks_yielding_park_scores_what_the_partner_serves_once_let_through() -> None:
    assert [_standoff_verdict(True, seed) for seed in range(6)] == [40.0] * 6
