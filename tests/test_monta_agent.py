"""MonTA and SAA in whole episodes: oracle MonTA unsticks kitchens where greedy pairs score 0,
SAA delivers with a model that picks greedy subtasks, and bad model output never ends a run."""

from __future__ import annotations

from typing import Any

import pytest

from baselines import make_policy, policy_parameters
from monta.agent import MonTA, handoff_counter, partner_intent
from monta.backends import FakeBackend, ResultCache
from monta.backends.base import NormalPrompt, OptionScores
from monta.saa import SAA, saa_options
from overcooked_pz.clock import ClockSpec, PausedClock, make_clock
from overcooked_pz.errors import UserError
from overcooked_pz.latency import parse_latency
from overcooked_pz.layout import load_layout
from overcooked_pz.policy import Policy, exchange_messages
from overcooked_pz.rules import initial_state, step
from overcooked_pz.tasks import Subtask, greedy_subtask

ORACLE = {"monitor": "oracle", "subtask_adapter": "oracle", "path_adapter": "oracle", "allow_oracle": True}


def play(layout_name: str, policies: list[Policy], horizon: int = 400, clock: ClockSpec | None = None) -> float:
    """Score of one episode (messages delivered each tick, as the harness does)."""
    layout = load_layout(layout_name)
    state = initial_state(layout)
    clocks = []
    for i, policy in enumerate(policies):
        policy.reset(layout, i, seed=i)
        clocks.append(make_clock(clock, policy.stats, seed=i) if clock else PausedClock(policy.stats))
    score = 0.0
    for _ in range(horizon):
        actions = [p.act(state, c) for p, c in zip(policies, clocks)]
        exchange_messages(policies)
        state, info = step(layout, state, actions)
        score += sum(info.sparse_by_agent)
        for c in clocks:
            c.advance()
    return score


def test_registry_knows_monta_and_saa() -> None:
    assert {"monitor", "subtask_adapter", "path_adapter", "cooldown", "noise"} <= set(policy_parameters("monta"))
    assert {"backend", "while_thinking"} <= set(policy_parameters("saa"))
    assert isinstance(make_policy("monta", **ORACLE), MonTA)
    with pytest.raises(UserError, match="allow_oracle"):
        make_policy("monta", monitor="oracle")
    with pytest.raises(UserError, match=r"monta\.monitor: decide: adapters needs a monitor"):
        make_policy("monta", subtask_adapter="oracle", allow_oracle=True)


@pytest.mark.parametrize("layout", ["monta_20", "monta_22"])
def test_oracle_monta_beats_greedy_pairs_where_they_get_stuck(layout: str) -> None:
    """The planner-label path (counterfactual off): instructions the partner follows."""
    greedy = play(layout, [make_policy("greedy"), make_policy("greedy")])
    monta = make_policy("monta", **ORACLE, counterfactual=False)
    partner = make_policy("instructable")
    score = play(layout, [monta, partner])
    assert greedy == 0
    assert score > greedy
    assert monta.stats.counters["adaptations"] > 0
    assert monta.stats.counters["instructions_sent"] > 0
    assert partner.stats.counters["instructions_followed"] > 0
    assert monta.stats.latencies["monitor"]


@pytest.mark.slow
@pytest.mark.parametrize("layout", ["monta_20", "monta_22"])
def test_counterfactual_oracle_monta_beats_greedy_pairs_where_they_get_stuck(layout: str) -> None:
    greedy = play(layout, [make_policy("greedy"), make_policy("greedy")])
    monta = make_policy("monta", **ORACLE)
    score = play(layout, [monta, make_policy("instructable")])
    assert greedy == 0
    assert score > greedy
    assert monta.stats.counters["adaptations"] > 0


@pytest.mark.slow
def test_monta_in_simulated_real_time_keeps_playing_while_it_thinks() -> None:
    clock = ClockSpec(
        "realtime",
        6.67,
        parse_latency(
            {
                "default": {"fixed": 0.05},
                "modules": {"path_adapter": {"fixed": 1.0}, "subtask_adapter": {"fixed": 1.0}},
            },
            "latency",
        ),
    )
    monta = make_policy("monta", **ORACLE, strategy_check=False)  # adaptive play all game
    score = play("monta_07", [monta, make_policy("instructable")], horizon=200, clock=clock)
    assert score > 0
    assert monta.stats.counters["adaptations"] > 0
    assert all(x == 1.0 for x in monta.stats.latencies.get("path_adapter", [1.0]))


def test_partner_intents_are_what_instructable_greedy_follows() -> None:
    assert partner_intent(Subtask("drop_item", (2, 0)), "onion")["action"] == "drop"
    assert partner_intent(Subtask("pickup_dish", (4, 3)), None) == {
        "subtask": "pickup dish from (4, 3)",
        "target": [4, 3],
        "action": "pickup",
        "item": "dish",
    }
    assert partner_intent(Subtask("pickup_item", (3, 2)), None)["action"] == "subtask"
    layout = load_layout("monta_22")
    assert handoff_counter(layout, initial_state(layout), 0, 1) is not None


class GreedyPicker(FakeBackend):
    """A fake model that answers with the option holding the greedy subtask of the agent it serves."""

    def __init__(self) -> None:
        super().__init__("greedy-picker", cache=ResultCache(), use_cache=False)
        self.agent: SAA | None = None

    def _score_options(self, prompt: NormalPrompt, options: tuple[str, ...]) -> OptionScores:
        agent = self.agent
        assert agent is not None
        assert agent.layout is not None
        assert agent._prev is not None
        state = agent._prev
        listed = saa_options(agent.layout, state, agent.index)
        want = greedy_subtask(agent.layout, state, agent.index)
        k = listed.index(want) if want in listed else 0
        return OptionScores.build(
            options, [0.0 if i == k else -5.0 for i in range(len(options))], [1] * len(options), method="fake"
        )


def test_saa_delivers_with_a_model_that_picks_greedy_subtasks() -> None:
    picker = GreedyPicker()
    saa = SAA(picker)
    picker.agent = saa
    score = play("monta_07", [saa, make_policy("greedy")], horizon=300)
    assert score > 0
    assert saa.stats.counters["decisions"] > 5
    assert not saa.stats.failures


def test_malformed_model_output_never_crashes_an_episode() -> None:
    garbage = {"kind": "fake", "default_reply": "}{ not json, plan 99, bananas"}
    monta = make_policy(
        "monta",
        monitor={"kind": "prompted", "backend": {"kind": "fake", "scores": {" yes": 0.0}}},
        subtask_adapter={"kind": "llm", "mode": "generate", "backend": garbage},
        path_adapter={"kind": "llm", "mode": "generate", "backend": garbage},
        handoff=False,
    )
    saa = make_policy("saa", backend=garbage, mode="generate")
    play("monta_07", [monta, saa], horizon=120)
    assert monta.stats.counters["failures"] > 0
    assert monta.stats.failures[0]["raw_text"].startswith("}{")
    assert saa.stats.counters["failures"] > 0
    assert "bananas" in saa.stats.failures[0]["raw_text"]


class Exploding:
    """A monitor that raises: MonTA must count it and keep its greedy plan."""

    def assess(self, situation: Any) -> Any:
        raise RuntimeError("boom")


def test_a_module_that_raises_is_a_failure_not_a_crash() -> None:
    monta = MonTA(monitor=Exploding())
    score = play("monta_07", [monta, make_policy("greedy")], horizon=200)
    # a failing monitor leaves MonTA playing exactly as with one that never asks to adapt
    assert score == play("monta_07", [MonTA(monitor="never"), make_policy("greedy")], horizon=200)
    assert score > 0
    assert monta.stats.failures
    assert "boom" in monta.stats.failures[0]["failure"]


class _CountingMonitor:
    """A monitor that never adapts and remembers what it was shown."""

    def __init__(self) -> None:
        self.seen: list[Any] = []

    def assess(self, situation: Any) -> Any:
        from overcooked_pz.adaptation.interfaces import MonitorDecision

        self.seen.append(situation)
        return MonitorDecision(False)


def test_robot_without_a_subtask_still_consults_its_monitor() -> None:
    from overcooked_pz.adaptation.labels.live import standin_goal

    monitor = _CountingMonitor()
    robot = MonTA(monitor=monitor)
    robot.executor.choose_subtask = lambda state: None  # an idle robot: no greedy subtask
    layout = load_layout("cramped_room")
    robot.reset(layout, 0, seed=0)
    state = initial_state(layout)
    robot.act(state, PausedClock(robot.stats))
    assert len(monitor.seen) == 1
    assert monitor.seen[0].goals[0] == standin_goal(layout, state, 0)


UPPER = {**ORACLE, "decide_every": 16}


@pytest.mark.slow
@pytest.mark.parametrize(
    ("layout", "partner", "model"),
    [("monta_27", "instructable", "instructable"), ("monta_19", "greedy", "greedy")],
)
def test_counterfactual_monta_oracle_beats_the_best_trivial_team(layout: str, partner: str, model: str) -> None:
    trivial = [("greedy", "greedy"), ("stay", partner), ("greedy", "stay")]
    best = max(play(layout, [make_policy(a), make_policy(b)]) for a, b in trivial)
    monta = make_policy("monta", **UPPER, counterfactual={"horizon": 100, "partner": model})
    score = play(layout, [monta, make_policy(partner)])
    assert score >= best
    assert monta.stats.counters["counterfactual_decisions"] > 0


def test_a_never_monitor_is_not_asked_so_it_records_no_calls() -> None:
    monta = MonTA(monitor="never")
    play("monta_07", [monta, make_policy("greedy")], horizon=100)
    assert "monitor" not in monta.stats.latencies
