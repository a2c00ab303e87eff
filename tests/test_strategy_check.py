"""MonTA-oracle's strategy check: whole games played forward before the first move, so the upper
bound keeps the trivial strategy where adaptive play loses over a game."""

from __future__ import annotations

from dataclasses import replace
from types import SimpleNamespace

import pytest

from baselines import make_policy
from baselines.joint import JointPlanner
from monta.memory import LISTEN_TICKS, Memory, watch_listener
from monta.strategy.simulate import (
    ORACLE_STRATEGIES,
    StrategyCheckConfig,
    check_strategies,
    play_forward,
    strategies_for,
)
from overcooked_pz.adaptation.candidates import PartnerModel
from overcooked_pz.clock import ClockSpec, PausedClock, make_clock
from overcooked_pz.errors import UserError
from overcooked_pz.latency import parse_latency
from overcooked_pz.layout import load_layout
from overcooked_pz.rollout import StrategyScores, rollout
from overcooked_pz.rules import initial_state

ORACLE = {"monitor": "oracle", "subtask_adapter": "oracle", "path_adapter": "oracle", "allow_oracle": True}
GREEDY_MODEL = {"horizon": 100, "partner": "greedy"}


def adaptive_factory():
    return lambda: make_policy("monta", **ORACLE, counterfactual=GREEDY_MODEL, strategy_check=False)


@pytest.mark.slow
def test_the_check_keeps_greedy_work_where_adaptations_lose_over_a_game() -> None:
    """monta_01: two greedy players score 184 on average, adaptive MonTA-oracle about 150."""
    layout = load_layout("monta_01")
    scores = check_strategies(
        layout, initial_state(layout), 0, PartnerModel("greedy"), StrategyCheckConfig(), adaptive_factory(), 0
    )
    assert scores.best == "greedy"
    assert scores.scores["greedy"] > scores.scores["adaptive"]


def test_asking_to_wait_is_checked_only_with_a_partner_that_listens() -> None:
    assert "human_wait" not in strategies_for(PartnerModel("greedy"))
    assert "human_wait" in strategies_for(PartnerModel("instructable"))


def test_the_wait_strategy_keeps_an_instructable_partner_in_place_all_game() -> None:
    layout = load_layout("monta_27")
    state = initial_state(layout)
    robot, human = make_policy("greedy"), make_policy("instructable")
    robot.reset(layout, 0, 0)
    human.reset(layout, 1, 1)
    seen = []
    original = human.act

    def watched(s, clock):
        seen.append(s.players[1].position)
        return original(s, clock)

    human.act = watched
    score = play_forward(layout, state, robot, human, 0, 400, False, wait_every=400)
    assert set(seen) == {state.players[1].position}
    assert score == 180.0  # GA+stay's score on monta_27: the robot works alone


@pytest.mark.slow
def test_monta_oracle_plays_the_strategy_its_check_chose() -> None:
    layout = load_layout("monta_24")
    monta = make_policy("monta", **ORACLE, counterfactual=GREEDY_MODEL)
    partner = make_policy("greedy")
    monta.reset(layout, 0, 0)
    partner.reset(layout, 1, 1)
    state = initial_state(layout)
    clock = PausedClock(monta.stats)
    monta.act(state, clock)
    assert monta.strategy.chosen in ("stay", "greedy")  # stay+GA and GA+stay both score 160, adaptive less
    assert monta.stats.counters[f"strategy_{monta.strategy.chosen}"] == 1


def test_the_check_costs_ticks_under_a_real_time_clock() -> None:
    """Its wall time is a real latency: recorded as module ``strategy_check``, adaptive play meanwhile."""
    layout = load_layout("monta_24")
    monta = make_policy("monta", **ORACLE, counterfactual=GREEDY_MODEL, strategy_check={"horizon": 50, "seeds": 1})
    monta.reset(layout, 0, 0)
    spec = ClockSpec("realtime", 6.67, parse_latency({"fixed": 2.0}, "latency"))
    clock = make_clock(spec, monta.stats, seed=0)
    monta.act(initial_state(layout), clock)
    assert monta.stats.latencies["strategy_check"] == [2.0]
    assert monta.strategy.chosen is None  # lands 14 ticks later


def test_strategy_check_settings_are_validated() -> None:
    with pytest.raises(UserError, match=r"monta\.strategy_check: needs the counterfactual decisions"):
        make_policy("monta", **ORACLE, counterfactual=False, strategy_check=True)
    with pytest.raises(UserError, match=r"monta\.strategy_check\.seeds: expected a whole number >= 1, got 0"):
        make_policy("monta", **ORACLE, strategy_check={"seeds": 0})
    with pytest.raises(UserError, match=r"monta\.strategy_check: unknown field\(s\) horizn"):
        make_policy("monta", **ORACLE, strategy_check={"horizn": 10})


class _Chosen:
    """A strategy source that always picks ``best`` and records what it was told about listening."""

    module = "strategy_check"
    predicted = False

    def __init__(self, best: str, delegates: dict | None = None) -> None:
        self.best, self.delegates, self.seed, self.told = best, delegates or {}, 0, []

    def pick(self, layout, state, robot, listens):
        self.told.append(listens)
        return StrategyScores(self.best, {self.best: 0.0})


def _played(layout, robot, ticks: int):
    partner = make_policy("greedy")
    partner.reset(layout, 1, 1)
    return rollout(layout, initial_state(layout), [robot, partner], ticks, record=True).actions


@pytest.mark.slow
def test_monta_oracles_check_also_plays_the_plan_oracle_and_the_joint_planner() -> None:
    layout = load_layout("monta_24")
    monta = make_policy("monta", **ORACLE, counterfactual=GREEDY_MODEL, strategy_check={"horizon": 40, "seeds": 1})
    monta.reset(layout, 0, 0)
    scores = monta.strategy.source.pick(layout, initial_state(layout), 0, False)
    assert set(ORACLE_STRATEGIES) <= set(scores.scores)


def test_a_delegate_strategy_plays_the_player_the_check_played() -> None:
    layout = load_layout("monta_24")
    monta = make_policy("monta", **ORACLE, counterfactual=GREEDY_MODEL)
    monta.reset(layout, 0, 0)
    monta.strategy.source = _Chosen("joint", {"joint": lambda: JointPlanner(check_horizon=0)})
    joint = JointPlanner(check_horizon=0)
    joint.reset(layout, 0, 0)
    assert _played(layout, monta, 60) == _played(layout, joint, 60)


def test_the_first_tick_strategy_assumes_no_listening_partner() -> None:
    layout = load_layout("monta_24")
    monta = make_policy("monta", **ORACLE, counterfactual={"horizon": 100, "partner": "instructable"})
    monta.reset(layout, 0, 0)
    source = _Chosen("greedy")
    monta.strategy.source = source
    monta.act(initial_state(layout), PausedClock(monta.stats))
    assert source.told == [False]


def test_a_partner_shows_it_listens_by_standing_through_a_request() -> None:
    memory = Memory()
    seat = SimpleNamespace(human=1, stats=SimpleNamespace(count=lambda key: None))
    state = initial_state(load_layout("monta_24"))
    memory.wait_watch = (0, None)
    for tick in range(LISTEN_TICKS + 3):
        watch_listener(memory, seat, replace(state, timestep=tick))
    assert memory.shown_listening


# ----------------------------------------------------------------------------- known partner draws
def test_known_partner_draws_seed_the_partner_as_the_runner_seeds_it() -> None:
    from overcooked_pz.harness.runner import player_seed

    config = StrategyCheckConfig(partner_draws="known")
    seeds = [config.partner_seed(player_seed(7, robot), robot, 0) for robot in (0, 1)]
    assert seeds == [player_seed(7, 1), player_seed(7, 0)]


def test_known_partner_draws_play_each_strategy_once() -> None:
    assert StrategyCheckConfig(seeds=3, partner_draws="known").games == 1


def test_a_bad_partner_draws_value_is_named_in_one_line() -> None:
    params = {**ORACLE, "counterfactual": GREEDY_MODEL, "strategy_check": {"partner_draws": "sometimes"}}
    with pytest.raises(UserError, match="monta.strategy_check.partner_draws: expected unknown or known, got 'sometimes'"):
        make_policy("monta", **params)


ORACLE_KNOWN = {**ORACLE, "counterfactual": GREEDY_MODEL, "strategy_check": {"partner_draws": "known"}}
CANDIDATE_TEAMS = {
    "GA+GA": [{"name": "greedy"}, {"name": "greedy"}],
    "stay+GA": [{"name": "stay"}, {"name": "greedy"}],
    "park+GA": [{"name": "park"}, {"name": "greedy"}],
    "plan-oracle+GA": [{"name": "monta", "params": {**ORACLE, "counterfactual": False}}, {"name": "greedy"}],
    "oracle+GA": [{"name": "monta", "params": ORACLE_KNOWN}, {"name": "greedy"}],
}


@pytest.fixture(scope="module")
def known_draws_records() -> dict[str, dict]:
    """One paused episode of each team on a generated 9x7 kitchen of the ceiling experiment, seed 1."""
    from conftest import REPO

    from overcooked_pz.harness.config import parse_config
    from overcooked_pz.harness.runner import episodes, run_episode

    kitchen = str(REPO / "experiments/ceiling/kitchens/ceiling_low_004.yaml")
    data = {
        "teams": [{"name": name, "partners": partners} for name, partners in CANDIDATE_TEAMS.items()],
        "layouts": [kitchen],
        "seeds": [1],
        "horizon": 400,
    }
    return {spec.team.name: run_episode(spec) for spec in episodes(parse_config(data))}


@pytest.mark.slow
def test_with_known_partner_draws_the_oracle_plays_the_game_its_check_played(known_draws_records) -> None:
    oracle = known_draws_records["oracle+GA"]
    assert oracle["score"] == oracle["counters"][0]["strategy_check_score"]


@pytest.mark.slow
def test_with_known_partner_draws_the_oracle_scores_at_least_every_candidate_team(known_draws_records) -> None:
    best_rival = max(r["score"] for name, r in known_draws_records.items() if name != "oracle+GA")
    assert known_draws_records["oracle+GA"]["score"] >= best_rival


class _StubSource:
    """A played-forward source whose pick is fixed (the replay is what is tested)."""

    module = "strategy_check"
    predicted = False

    def __init__(self, scores: StrategyScores) -> None:
        self.scores = scores

    def pick(self, layout, state, robot, listens) -> StrategyScores:
        return self.scores


def _greedy_game(layout, ticks: int):
    players = [make_policy("greedy"), make_policy("greedy")]
    for i, player in enumerate(players):
        player.reset(layout, i, i)
    return rollout(layout, initial_state(layout), players, ticks, record=True)


def _replaying_play(layout, states, actions):
    from monta.memory import Seat
    from monta.strategy.play import StrategyPlay
    from overcooked_pz.rollout import Rollout
    from overcooked_pz.stats import PolicyStats

    game = Rollout(0.0, states[-1], tuple(states), tuple(actions))
    play = StrategyPlay(_StubSource(StrategyScores("greedy", {"greedy": 0.0}, game, {"adaptations": 3})), Memory(), 400)
    seat = Seat(layout, 0, PolicyStats(), lambda *a, **k: None, False)
    play.reset(seat)
    return play, seat


def test_the_robot_replays_the_checked_game_move_for_move() -> None:
    layout = load_layout("cramped_room")
    game = _greedy_game(layout, 5)
    play, _ = _replaying_play(layout, game.states, game.actions)
    moves = []
    for state in game.states:
        play.step(state)
        moves.append(play.move(state))
    assert moves == [a[0] for a in game.actions]


def test_the_replay_counts_the_checked_games_module_calls() -> None:
    layout = load_layout("cramped_room")
    game = _greedy_game(layout, 3)
    play, seat = _replaying_play(layout, game.states, game.actions)
    play.step(game.states[0])
    assert seat.stats.counters["adaptations"] == 3


def test_the_replay_ends_on_the_first_state_the_check_did_not_play() -> None:
    layout = load_layout("cramped_room")
    game = _greedy_game(layout, 5)
    play, seat = _replaying_play(layout, game.states, game.actions)
    play.step(game.states[0])
    play.move(game.states[0])
    other = replace(game.states[1], players=(game.states[1].players[1], game.states[1].players[0]))
    play.move(other)
    assert seat.stats.counters["strategy_replay_diverged"] == 1
