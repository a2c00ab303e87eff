"""Human-likeness scoring (overcooked_pz.likeness) and ``overcooked-pz partners likeness``."""

from __future__ import annotations

import dataclasses
import json
import math

import pytest

from overcooked_pz import human_data
from overcooked_pz.cli import main
from overcooked_pz.constants import ACTION_STAY, ACTION_WEST, EAST, NORTH, WEST
from overcooked_pz.errors import UserError
from overcooked_pz.layout import load_layout
from overcooked_pz.likeness import EPSILON, Predictor, score_row, smoothed, state_facts
from overcooked_pz.plugins import make_policy
from overcooked_pz.rules import initial_state
from overcooked_pz.state import PlayerState

CRAMPED = load_layout("cramped_room")


@pytest.fixture(scope="module")
def game() -> human_data.HumanGame:
    return human_data.load_games("cramped_room", "test")[0]


def test_smoothing_gives_the_chosen_action_one_minus_epsilon_plus_its_share() -> None:
    probs = smoothed(2, 0.06)
    assert probs == pytest.approx((0.01, 0.01, 0.95, 0.01, 0.01, 0.01))


def test_always_stay_log_likelihood_is_the_smoothed_closed_form(game: human_data.HumanGame) -> None:
    row = score_row(Predictor("stay", lambda: make_policy("stay")), [game], "test", play=False)
    expected = []
    for seat in (0, 1):
        stays = sum(1 for joint in game.actions if joint[seat] == ACTION_STAY)
        hit, miss = math.log(1 - EPSILON + EPSILON / 6), math.log(EPSILON / 6)
        expected.append((stays * hit + (game.ticks - stays) * miss) / game.ticks)
    assert row.metrics["ll"].mean == pytest.approx(sum(expected) / 2)


def test_random_policy_is_scored_on_its_uniform_distribution(game: human_data.HumanGame) -> None:
    row = score_row(Predictor("random", lambda: make_policy("random")), [game], "test", play=False)
    assert row.metrics["ll"].mean == pytest.approx(math.log(1 / 6))


def test_people_row_stay_share_is_the_share_of_stay_actions(game: human_data.HumanGame) -> None:
    row = score_row(Predictor("people", kind="human"), [game], "test")
    shares = [sum(j[s] == ACTION_STAY for j in game.actions) / game.ticks for s in (0, 1)]
    assert row.metrics["stay"].mean == pytest.approx(sum(shares) / 2)


def test_people_row_score_is_their_first_400_ticks(game: human_data.HumanGame) -> None:
    row = score_row(Predictor("people", kind="human"), [game], "test")
    assert row.metrics["score400"].mean == game.score_until(400)


def test_people_row_has_no_likelihood(game: human_data.HumanGame) -> None:
    row = score_row(Predictor("people", kind="human"), [game], "test")
    assert row.metrics["ll"] is None


def test_repeat_last_action_predicts_the_previous_action(game: human_data.HumanGame) -> None:
    row = score_row(Predictor("repeat_last", kind="repeat"), [game], "test", play=False)
    hits = []
    for seat in (0, 1):
        previous = [ACTION_STAY] + [j[seat] for j in game.actions[:-1]]
        hits.append(sum(p == j[seat] for p, j in zip(previous, game.actions)) / game.ticks)
    assert row.metrics["accuracy"].mean == pytest.approx(sum(hits) / 2)


def test_a_move_into_the_partner_is_blocked() -> None:
    state = initial_state(CRAMPED).with_players((PlayerState((1, 1), NORTH), PlayerState((2, 1), NORTH)))
    facts = state_facts(CRAMPED, state)
    assert facts.blocked[0] == (False, False, True, False)  # N S E W: east is the partner's cell


def test_the_partner_blocks_the_mirror_move() -> None:
    state = initial_state(CRAMPED).with_players((PlayerState((1, 1), NORTH), PlayerState((2, 1), NORTH)))
    assert state_facts(CRAMPED, state).blocked[1][ACTION_WEST] is True


def test_interacting_with_a_dispenser_is_no_noop() -> None:
    state = initial_state(CRAMPED).with_players((PlayerState((1, 1), WEST), PlayerState((3, 2), NORTH)))
    assert state_facts(CRAMPED, state).noop_interact[0] is False  # (0, 1) is an onion dispenser


def test_interacting_with_an_empty_counter_empty_handed_is_a_noop() -> None:
    state = initial_state(CRAMPED).with_players((PlayerState((1, 1), WEST), PlayerState((3, 2), EAST)))
    assert state_facts(CRAMPED, state).noop_interact[1] is True  # (4, 2) is an empty counter


@pytest.mark.slow
def test_likeness_command_writes_the_table_and_csv(tmp_path, capsys) -> None:
    out = tmp_path / "lk"
    code = main(["partners", "likeness", "--rows", "people,stay,random", "--layouts", "cramped_room",
                 "--max-games", "1", "--no-play", "--out", str(out)])
    assert code == 0
    rows = json.loads((out / "likeness.json").read_text())
    assert [r["partner"] for r in rows] == ["people", "stay", "random"]


def test_likeness_command_refuses_an_unknown_split_in_one_line(capsys) -> None:
    code = main(["partners", "likeness", "--rows", "greedy@dev", "--no-play", "--max-games", "1"])
    assert code == 2
    assert "greedy@dev" in capsys.readouterr().err


def test_likeness_command_refuses_an_unknown_policy_in_one_line(capsys) -> None:
    code = main(["partners", "likeness", "--rows", "nosuchpolicy", "--no-play", "--max-games", "1"])
    assert code == 2
    assert "nosuchpolicy" in capsys.readouterr().err



def test_a_model_is_never_scored_on_the_games_it_learned_from() -> None:
    proxy = make_policy("human_proxy")
    proxy.reset(CRAMPED, 0, seed=0)
    learned = [g for g in human_data.load_games("cramped_room", "test") if g.game_id in proxy.trained_games][:1]
    with pytest.raises(UserError, match="human_proxy: learned from test/cramped_room/"):
        score_row(Predictor("human_proxy", lambda: make_policy("human_proxy")), learned, "test", play=False)


def test_a_model_with_probabilities_is_scored_on_its_distribution(game: human_data.HumanGame) -> None:
    short = dataclasses.replace(game, actions=game.actions[:50], rewards=game.rewards[:50])
    row = score_row(Predictor("bc", lambda: make_policy("bc", unstuck_ticks=0)), [short], "test", play=False)
    bc = make_policy("bc", unstuck_ticks=0)
    expected = []
    for seat in (0, 1):
        bc.reset(game.kitchen, seat, seed=0)
        expected.append(sum(math.log(bc.probabilities(s)[a[seat]]) for s, a in zip(game.states, short.actions)) / 50)
    assert row.metrics["ll"].mean == pytest.approx(sum(expected) / 2, rel=1e-9)
