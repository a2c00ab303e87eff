"""MonTA-oracle's strategy check: whole games played forward before the first move, so the upper
bound keeps the trivial strategy where adaptive play loses over a game."""

from __future__ import annotations

import pytest

from baselines import make_policy
from monta.strategy.simulate import StrategyCheckConfig, check_strategies, play_forward, strategies_for
from overcooked_pz.adaptation.candidates import PartnerModel
from overcooked_pz.clock import ClockSpec, PausedClock, make_clock
from overcooked_pz.errors import UserError
from overcooked_pz.latency import parse_latency
from overcooked_pz.layout import load_layout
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
