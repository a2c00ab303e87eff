"""Clocks: paused thoughts land at once, realtime ones ceil(latency * tick_hz) ticks later."""

from __future__ import annotations

import random
import re
import threading
import time

import pytest

from overcooked_pz.clock import (
    ClockSpec,
    NotReady,
    PausedClock,
    SimulatedRealtimeClock,
    WallClock,
    check_while_thinking,
    make_clock,
    parse_clock,
)
from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.deliberating import DeliberatingPolicy
from overcooked_pz.errors import UserError
from overcooked_pz.latency import LatencyModel, parse_latency
from overcooked_pz.policy import Policy, PolicyStats


def _landing_tick(clock, module: str = "planner") -> int:
    thought = clock.think(module, lambda: "plan")
    for _ in range(100):
        if thought.ready:
            return clock.tick
        clock.advance()
    raise AssertionError("never landed")


def test_paused_lands_at_once_and_records_latency() -> None:
    stats = PolicyStats()
    clock = PausedClock(stats)
    clock.advance(7)
    thought = clock.think("monitor", lambda x: (time.sleep(0.002), x * 2)[1], 21)
    assert thought.ready
    assert thought.result() == 42
    assert thought.ready_tick == 7
    assert thought.ticks_late == 0
    assert len(stats.latencies["monitor"]) == 1
    assert stats.latencies["monitor"][0] >= 0.002  # the measured time of the work, not a default
    assert not clock.realtime


def test_fixed_half_second_at_6hz_lands_three_ticks_later() -> None:
    spec = parse_clock({"mode": "realtime", "tick_hz": 6, "latency": {"fixed": 0.5}}, "clock")
    stats = PolicyStats()
    clock = make_clock(spec, stats)
    clock.advance(10)
    thought = clock.think("planner", lambda: "plan")
    assert thought.ticks_late == 3
    assert _landing_tick(make_clock(spec)) == 3
    for _ in range(2):
        clock.advance()
        assert not thought.ready
        with pytest.raises(NotReady, match="lands at tick"):
            thought.result()
    clock.advance()
    assert thought.ready
    assert thought.result() == "plan"
    assert stats.latencies == {"planner": [0.5]}


@pytest.mark.parametrize(
    ("seconds", "hz", "ticks"), [(0.0, 6, 0), (0.1, 6, 1), (0.5, 6.67, 4), (1.0, 6.67, 7), (2.0, 1, 2)]
)
def test_delay_is_ceil_of_latency_times_rate(seconds: float, hz: float, ticks: int) -> None:
    clock = SimulatedRealtimeClock(tick_hz=hz, latency=parse_latency({"fixed": seconds}, "latency"))
    assert clock.think("m", lambda: None).ticks_late == ticks


def test_measured_latency_charges_the_real_run_time() -> None:
    clock = SimulatedRealtimeClock(tick_hz=10, latency=parse_latency("measured", "latency"))
    thought = clock.think("slow", time.sleep, 0.25)
    assert thought.latency >= 0.25
    assert thought.ticks_late >= 3
    assert clock.stats.latencies["slow"] == [thought.latency]


def test_per_module_models_and_seeded_draws() -> None:
    spec = parse_latency(
        {"default": {"fixed": 0.2}, "modules": {"llm": {"normal": {"mean": 1.0, "std": 0.2}}}}, "latency"
    )
    assert spec.model("other") == LatencyModel("fixed", (("seconds", 0.2),))
    assert spec.model("llm").kind == "normal"

    def draws(seed: int) -> list[float]:
        clock = SimulatedRealtimeClock(tick_hz=6, latency=spec, seed=seed)
        return [clock.think("llm", lambda: None).latency for _ in range(20)]

    assert draws(1) == draws(1) != draws(2)
    cut = LatencyModel("normal", (("mean", 0.0), ("std", 1.0)))
    rng = random.Random(0)
    samples = [cut.sample(rng, 0.0) for _ in range(200)]
    assert min(samples) == 0.0  # a draw below zero is cut at zero
    assert max(samples) > 0.0
    assert parse_latency(spec.to_config(), "latency") == spec


@pytest.mark.parametrize(
    "model",
    [
        {"normal": {"mean": 1.0, "std": 0.3}},
        {"lognormal": {"mean": 1.0, "std": 0.3}},
        {"uniform": {"low": 0.5, "high": 1.5}},
    ],
)
def test_distributions_have_the_configured_mean(model: dict) -> None:
    lm = parse_latency(model, "latency").default
    rng = random.Random(0)
    xs = [lm.sample(rng, 0.0) for _ in range(4000)]
    assert abs(sum(xs) / len(xs) - 1.0) < 0.03


def test_errors_are_kept_for_result() -> None:
    clock = PausedClock()

    def boom() -> None:
        raise KeyError("bad output")

    thought = clock.think("llm", boom)
    assert thought.ready
    with pytest.raises(KeyError, match="bad output"):
        thought.result()


def test_wallclock_lands_when_the_thread_finishes() -> None:
    stats = PolicyStats()
    clock = WallClock(stats)
    gate = threading.Event()
    thought = clock.think("llm", lambda: gate.wait(5) and "done")
    assert not thought.ready
    gate.set()
    deadline = time.monotonic() + 5
    while not thought.ready and time.monotonic() < deadline:
        time.sleep(0.005)
    assert thought.result() == "done"
    deadline = time.monotonic() + 5
    while not stats.latencies and time.monotonic() < deadline:
        time.sleep(0.005)
    assert len(stats.latencies["llm"]) == 1
    clock.close()


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"mode": "turbo"}, "clocks[0].mode: unknown clock mode 'turbo'"),
        ({"mode": "realtime", "tick_hz": 0}, "clocks[0].tick_hz: expected a positive number, got 0"),
        ({"mode": "realtime", "latency": {"gamma": 1}}, "clocks[0].latency: unknown latency model 'gamma'"),
        ({"mode": "realtime", "latency": {"normal": {"mean": 1}}}, "clocks[0].latency.normal: expected {mean, std}"),
        ({"mode": "realtime", "latency": {"fixed": -1}}, "clocks[0].latency.fixed: expected seconds >= 0, got -1"),
        (
            {"mode": "realtime", "latency": {"uniform": {"low": 2, "high": 1}}},
            "clocks[0].latency.uniform: low 2.0 is above high 1.0",
        ),
        ({"mode": "realtime", "hz": 6}, "clocks[0].hz: unknown field"),
    ],
)
def test_bad_clock_specs_name_the_field(data: dict, message: str) -> None:
    with pytest.raises(UserError, match="^" + re.escape(message)):
        parse_clock(data, "clocks[0]")


def test_labels_are_stable_and_distinct() -> None:
    paused = parse_clock("paused", "c")
    fixed = parse_clock({"mode": "realtime", "tick_hz": 6.67, "latency": {"fixed": 0.5}}, "c")
    normal = parse_clock({"mode": "realtime", "latency": {"normal": {"mean": 1, "std": 0.2}}}, "c")
    assert paused.label == "paused"
    assert paused == ClockSpec()
    assert fixed.label == "realtime@6.67Hz/fixed0.5"
    assert len({paused.label, fixed.label, normal.label}) == 3
    assert parse_clock(fixed.to_config(), "c") == fixed


def test_while_thinking_option() -> None:
    assert check_while_thinking("stay") == "stay"
    with pytest.raises(UserError, match="while_thinking: expected one of continue, stay, got 'wait'"):
        check_while_thinking("wait")


class _Counter(Policy):
    """Moves east, west, east...: the action tells which decision it was."""

    name = "counter"

    def reset(self, layout, index, seed=None) -> None:
        super().reset(layout, index, seed)
        self.decisions = 0

    def act(self, state, clock) -> int:
        self.decisions += 1
        self.stats.count("decisions")
        return 2 if self.decisions % 2 else 3


@pytest.mark.parametrize("while_thinking", ["stay", "continue"])
def test_deliberating_policy_pays_for_each_decision(while_thinking: str) -> None:
    from overcooked_pz.layout import load_layout
    from overcooked_pz.rules import initial_state

    layout = load_layout("cramped_room")
    state = initial_state(layout)
    policy = DeliberatingPolicy(_Counter(), while_thinking=while_thinking)
    policy.reset(layout, 0, seed=0)
    paused = PausedClock(policy.stats)
    assert [policy.act(state, paused) for _ in range(4)] == [2, 3, 2, 3]
    policy.reset(layout, 0, seed=0)
    clock = SimulatedRealtimeClock(policy.stats, tick_hz=6, latency=parse_latency({"fixed": 0.5}, "l"))
    actions = []
    for _ in range(8):
        actions.append(policy.act(state, clock))
        clock.advance()
    wait = [ACTION_STAY] * 3 if while_thinking == "stay" else None
    if wait:
        assert actions == wait + [2] + wait + [3]
    else:
        assert actions == [ACTION_STAY] * 3 + [2, 2, 2, 2, 3]
    assert policy.stats.counters["decisions"] == 2
    assert policy.stats.latencies["decide"] == [0.5, 0.5]
    policy.send("hi")
    assert policy.inner.outbox
    assert policy.outbox is policy.inner.outbox


def test_named_clock_labels() -> None:
    spec = parse_clock({"mode": "realtime", "name": "rt-0.6s", "latency": {"fixed": 0.6}}, "c")
    assert spec.label == "rt-0.6s"
    assert parse_clock(spec.to_config(), "c") == spec
