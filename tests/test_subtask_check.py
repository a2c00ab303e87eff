"""The eighth stop's subtask check (:mod:`monta.subtask_check`): the robot's next subtask played
forward against the inferred partner, a commitment to a candidate that beats greedy play, and its
config (one line per bad value)."""

from __future__ import annotations

import copy
from functools import lru_cache
from pathlib import Path

import pytest
from conftest import mode_model_spec

from monta.agent import MonTA
from monta.execute import Executor
from monta.memory import Memory
from monta.partner_inference import ForwardPartners, PartnerTracker
from monta.strategy.simulate import forward_game
from monta.subtask_check import Commitment, SubtaskCheckConfig, candidate_subtasks, check_subtasks, progress
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout, load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state
from overcooked_pz.state import Item, OvercookedState, Soup
from overcooked_pz.tasks import POT_INGREDIENT, Subtask, greedy_subtask

TICK = 44
"""The tick of a GA+GA game of forced_coordination (seed 0) where the robot (seat 0, the onion
side) holds an onion: greedy play pots it into (3, 0), the pot the partner fills too."""
OTHER_POT = Subtask(POT_INGREDIENT, (4, 1))
CHECK = SubtaskCheckConfig(candidates=4, horizon=60, draws=1, margin=0.0)
LIVE = {"strategy": "modes", "switch_check": "simulate", "check_draws": 1, "partner_library": ["greedy"],
        "check_state": "snapshot", "switch_from": 10, "max_switches": 0, "first_pick": "work", "check_horizon": 60}


@lru_cache(maxsize=1)
def _game() -> tuple[Layout, tuple[OvercookedState, ...], Policy]:
    """forced_coordination's GA+GA game to :data:`TICK` (the states, the partner as it is then).
    The two players stand in separate rooms, so the greedy script never takes a random unstuck move:
    its forward games are the game."""
    layout = load_layout("forced_coordination")
    robot, partner = make_policy("greedy"), make_policy("greedy")
    robot.reset(layout, 0, 0)
    partner.reset(layout, 1, 0)
    game = rollout(layout, initial_state(layout), [robot, partner], TICK, record=True)
    return layout, (*game.states, game.final), partner


def _played(subtask: Subtask | None) -> float:
    """Points in 60 ticks from :data:`TICK`, the robot committed to ``subtask`` (None: greedy play)."""
    layout, states, partner = _game()
    memory = Memory()
    robot = Executor(memory)
    robot.reset(layout, 0, 0)
    commitment = Commitment(memory, layout, 0)
    if subtask is not None:
        commitment.commit(subtask, TICK + 30, states[-1])
    return forward_game(layout, states[-1], robot, copy.deepcopy(partner, {id(layout): layout}), 0, 60, False,
                        before=commitment.step).score


def _verdict():
    layout, states, _ = _game()
    tracker = PartnerTracker(layout, 1, ("greedy",), 40)
    return check_subtasks(layout, states, 0, CHECK, tracker, ForwardPartners(layout, 1), Executor, seed=0)


@pytest.fixture
def work_model(tmp_path: Path) -> dict:
    """A mode model whose first pick is work and whose own switches are gated off."""
    return mode_model_spec(tmp_path / "m", {}, {"left": -1e4}, margin=None)


def _live(robot: MonTA) -> float:
    """``robot`` (seat 0) from :data:`TICK` for 60 ticks beside the greedy script: the points."""
    layout, states, partner = _game()
    robot.reset(layout, 0, 0)
    return rollout(layout, states[-1], [robot, copy.deepcopy(partner, {id(layout): layout})], 60).score


# ---------------------------------------------------------------- the scenario


def test_greedy_play_pots_the_onion_into_the_other_pot_than_the_check_picks() -> None:
    layout, states, _ = _game()
    assert greedy_subtask(layout, states[-1], 0) == Subtask(POT_INGREDIENT, (3, 0))


def test_greedy_play_serves_one_soup_in_the_next_60_ticks() -> None:
    assert _played(None) == 20


def test_committing_to_the_other_pot_serves_two() -> None:
    assert _played(OTHER_POT) == 40


def test_the_check_picks_the_other_pot() -> None:
    assert _verdict().best == OTHER_POT


def test_the_checks_gain_over_greedy_play_is_the_soup_it_wins() -> None:
    verdict = _verdict()
    assert verdict.gain > 10


def test_the_candidates_leave_the_greedy_pick_out() -> None:
    layout, states, _ = _game()
    assert Subtask(POT_INGREDIENT, (3, 0)) not in candidate_subtasks(layout, states[-1], 0, 4)


# ---------------------------------------------------------------- MonTA


def test_monta_with_the_subtask_check_commits_and_serves_two(work_model: dict) -> None:
    assert _live(MonTA(mode_model=work_model, **LIVE, subtask_check=True)) == 40


def test_monta_counts_the_pick_as_an_adaptation(work_model: dict) -> None:
    robot = MonTA(mode_model=work_model, **LIVE, subtask_check=True)
    _live(robot)
    assert robot.stats.counters["subtask_check_picks"] >= 1


def test_monta_without_the_subtask_check_has_no_such_part(work_model: dict) -> None:
    assert MonTA(mode_model=work_model, **LIVE).subtasks is None


def test_monta_without_the_subtask_check_plays_greedy_and_serves_one(work_model: dict) -> None:
    assert _live(MonTA(mode_model=work_model, **LIVE)) == 20


def test_a_check_beside_no_allowed_member_never_commits(work_model: dict) -> None:
    assert _live(MonTA(mode_model=work_model, **LIVE, subtask_check=True, subtask_beside=["bc"])) == 20


def test_a_wide_margin_keeps_greedy_play(work_model: dict) -> None:
    assert _live(MonTA(mode_model=work_model, **LIVE, subtask_check=True, subtask_margin=50)) == 20


def test_the_checks_wall_time_is_recorded_only_when_made(work_model: dict) -> None:
    robot = MonTA(mode_model=work_model, **LIVE, subtask_check=True)
    _live(robot)
    assert len(robot.stats.latencies["subtask_check"]) == robot.stats.counters["subtask_checks"]


# ---------------------------------------------------------------- the commitment and the value


def test_a_commitment_ends_once_its_subtask_is_done() -> None:
    layout, states, _ = _game()
    memory = Memory()
    commitment = Commitment(memory, layout, 0)
    commitment.commit(OTHER_POT, TICK + 30, states[-1])
    robot = Executor(memory)
    robot.reset(layout, 0, 0)
    partner = make_policy("greedy")
    partner.reset(layout, 1, 0)
    rollout(layout, states[-1], [robot, partner], 20, before=commitment.step)
    assert memory.robot_override is None


def test_a_commitment_ends_at_its_deadline() -> None:
    layout, states, _ = _game()
    memory = Memory()
    commitment = Commitment(memory, layout, 0)
    commitment.commit(OTHER_POT, TICK - 1, states[-1])
    assert commitment.step(states[-1]) is False


def test_progress_counts_a_cooking_soup_and_what_is_in_hand() -> None:
    layout = load_layout("cramped_room")
    s = initial_state(layout)
    players = (s.players[0].__class__(s.players[0].position, s.players[0].orientation, Item("dish")), s.players[1])
    state = s.next_tick(players, {(2, 0): Soup(("onion",) * 3, cooking_tick=1, cook_time=20)})
    assert progress(state) == 5.5


# ---------------------------------------------------------------- bad config


def test_a_subtask_check_without_a_mode_check_is_one_line(work_model: dict) -> None:
    with pytest.raises(UserError, match=r"monta\.subtask_check: true .* needs strategy: modes and switch_check"):
        MonTA(strategy="modes", mode_model=work_model, subtask_check=True)


def test_an_unknown_member_beside_which_it_acts_is_one_line(work_model: dict) -> None:
    with pytest.raises(UserError, match=r"monta\.subtask_beside: unknown member 'human'"):
        MonTA(mode_model=work_model, **LIVE, subtask_check=True, subtask_beside=["human"])


def test_a_negative_margin_is_one_line(work_model: dict) -> None:
    with pytest.raises(UserError, match=r"subtask_margin"):
        MonTA(mode_model=work_model, **LIVE, subtask_check=True, subtask_margin=-1)


def test_no_candidates_is_one_line(work_model: dict) -> None:
    with pytest.raises(UserError, match=r"subtask_candidates"):
        MonTA(mode_model=work_model, **LIVE, subtask_check=True, subtask_candidates=0)


def test_a_subtask_check_that_is_not_a_bool_is_one_line(work_model: dict) -> None:
    with pytest.raises(UserError, match=r"subtask_check"):
        MonTA(mode_model=work_model, **LIVE, subtask_check="yes")


def _games(monkeypatch: pytest.MonkeyPatch, confirm: int) -> list[int]:
    """One entry per forward game one check plays (draws: 1, the greedy member only)."""
    import monta.subtask_check as module

    seeds: list[int] = []

    def counting(layout, state, robot, partner, *args, **kwargs):  # noqa: ANN001, ANN002, ANN003, ANN202
        seeds.append(1)
        return forward_game(layout, state, robot, partner, *args, **kwargs)

    monkeypatch.setattr(module, "forward_game", counting)
    layout, states, _ = _game()
    config = SubtaskCheckConfig(candidates=4, horizon=60, draws=1, margin=0.0, confirm=confirm)
    check_subtasks(layout, states, 0, config, PartnerTracker(layout, 1, ("greedy",), 40), ForwardPartners(layout, 1),
                   Executor, seed=0)
    return seeds


def test_without_confirmation_greedy_play_and_each_candidate_are_played_once(monkeypatch: pytest.MonkeyPatch) -> None:
    layout, states, _ = _game()
    assert len(_games(monkeypatch, 0)) == 1 + len(candidate_subtasks(layout, states[-1], 0, 4))


def test_a_confirmation_plays_greedy_play_and_the_pick_again(monkeypatch: pytest.MonkeyPatch) -> None:
    assert len(_games(monkeypatch, 1)) - len(_games(monkeypatch, 0)) == 2


def test_a_negative_confirmation_count_is_one_line(work_model: dict) -> None:
    with pytest.raises(UserError, match=r"subtask_confirm"):
        MonTA(mode_model=work_model, **LIVE, subtask_check=True, subtask_confirm=-1)


# ---------------------------------------------------------------- the stall trigger


def _stalled(robot: MonTA) -> MonTA:
    """``robot`` (seat 1) 60 ticks beside a partner that stands holding the pot's last onion in
    :data:`conftest.LAST_ONION`'s corridor: the kitchen makes no progress."""
    from dataclasses import replace

    from conftest import LAST_ONION, holding_last_onion

    s = holding_last_onion()
    start = s.with_players((replace(s.players[0], position=(1, 1)), s.players[1]))
    still = make_policy("stay")
    still.reset(LAST_ONION, 0, 0)
    robot.reset(LAST_ONION, 1, 0)
    rollout(LAST_ONION, start, [still, robot], 60)
    return robot


def test_a_stalled_kitchen_makes_a_check_due(work_model: dict) -> None:
    params = {**LIVE, "partner_library": ["greedy", "stay"]}
    robot = _stalled(MonTA(mode_model=work_model, **params, subtask_check=True, subtask_stall=10))
    assert robot.stats.counters["subtask_check_stalls"] >= 1


def test_without_the_stall_trigger_no_stall_check_is_made(work_model: dict) -> None:
    params = {**LIVE, "partner_library": ["greedy", "stay"]}
    robot = _stalled(MonTA(mode_model=work_model, **params, subtask_check=True))
    assert "subtask_check_stalls" not in robot.stats.counters


def _ring_onion() -> tuple[Layout, OvercookedState]:
    """coordination_ring's GA+GA game (seed 0) at tick 17: the robot holds an onion and the greedy
    rule offers only the pot it completes first."""
    layout = load_layout("coordination_ring")
    robot, partner = make_policy("greedy"), make_policy("greedy")
    robot.reset(layout, 0, 0)
    partner.reset(layout, 1, 0)
    return layout, rollout(layout, initial_state(layout), [robot, partner], 17).final


def test_the_narrow_candidates_offer_no_other_pot() -> None:
    layout, state = _ring_onion()
    assert candidate_subtasks(layout, state, 0, 20) == []


def test_the_wide_candidates_offer_the_other_pot() -> None:
    layout, state = _ring_onion()
    assert candidate_subtasks(layout, state, 0, 20, wide=True) == [Subtask(POT_INGREDIENT, (3, 0))]
