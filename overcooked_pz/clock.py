"""Clocks: how long a policy's thinking costs in game time.

Every :meth:`overcooked_pz.policy.Policy.act` gets a clock. Slow work (a language-model call, a
planner) goes through :meth:`Clock.think`, which returns a :class:`Thought` handle; the policy
checks ``thought.ready`` each tick and uses ``thought.result()`` once it is. Three clocks share
that interface:

* ``paused``: the game waits for every decision (as in turn-based LLM papers): the thought is
  ready on the tick it was asked for.
* ``realtime`` at ``tick_hz``: a decision that took ``latency`` seconds lands
  ``ceil(latency * tick_hz)`` ticks later; meanwhile the game goes on and the policy keeps
  executing its previous plan or stays (its ``while_thinking`` option, see
  :data:`WHILE_THINKING`). The latency is ``measured`` (``fn`` runs now and its
  ``perf_counter`` time is charged: a deterministic simulation of real time, the game never
  waits) or drawn, seeded, from a latency model per module (``fixed``, ``normal``,
  ``lognormal``, ``uniform``), so a sweep can show what latency costs in score.
* ``wallclock``: for live play (the browser): ``fn`` runs on a background thread and the result
  lands when the thread finishes.

Every latency is recorded into the policy's :class:`~overcooked_pz.stats.PolicyStats`. The latency
models are :mod:`overcooked_pz.latency`; a policy made to pay for every decision is
:class:`overcooked_pz.deliberating.DeliberatingPolicy`.
"""

from __future__ import annotations

import math
import random
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.latency import LatencySpec, deciding, parse_latency
from overcooked_pz.stats import PolicyStats

CLOCK_MODES = ("paused", "realtime", "wallclock")
WHILE_THINKING = ("continue", "stay")
"""What a policy does while a thought is pending: keep executing its previous plan, or stay."""
DEFAULT_TICK_HZ = 6.67
"""Overcooked-AI's browser game runs at about 150 ms a tick."""

_EPS = 1e-9


class NotReady(RuntimeError):
    """``Thought.result()`` was called before the thought landed."""


def check_while_thinking(value: Any, where: str = "while_thinking") -> str:
    """Validate a policy's ``while_thinking`` option (for policies that take it)."""
    if value not in WHILE_THINKING:
        raise UserError(f"{where}: expected one of {', '.join(WHILE_THINKING)}, got {value!r}")
    return str(value)


# ----------------------------------------------------------------------------- clock specs
@dataclass(frozen=True)
class ClockSpec:
    """How an episode's game time relates to thinking time (one entry of a sweep's ``clocks``)."""

    mode: str = "paused"
    tick_hz: float = DEFAULT_TICK_HZ
    latency: LatencySpec = field(default_factory=LatencySpec)
    name: str | None = None
    """A short label of your own for tables (e.g. ``rt-0.6s``); else one is made from the spec."""

    @property
    def label(self) -> str:
        """A short stable name, part of each episode's key in a results file."""
        if self.name:
            return self.name
        if self.mode == "paused":
            return "paused"
        return f"{self.mode}@{self.tick_hz:g}Hz/{self.latency.label()}"

    def to_config(self) -> dict[str, Any]:
        out: dict[str, Any] = (
            {"mode": "paused"}
            if self.mode == "paused"
            else {"mode": self.mode, "tick_hz": self.tick_hz, "latency": self.latency.to_config()}
        )
        if self.name:
            out["name"] = self.name
        return out


def parse_clock(data: Any, where: str) -> ClockSpec:
    """``{mode: paused}`` | ``{mode: realtime, tick_hz: 6.67, latency: MODEL}`` | ``"paused"``."""
    if isinstance(data, str):
        data = {"mode": data}
    if not isinstance(data, Mapping):
        raise UserError(f"{where}: expected a mapping like {{mode: paused}}, got {data!r}")
    unknown = sorted(set(data) - {"mode", "tick_hz", "latency", "name"})
    if unknown:
        raise UserError(f"{where}.{unknown[0]}: unknown field (known: mode, tick_hz, latency, name)")
    name = data.get("name")
    if name is not None and (not isinstance(name, str) or not name.strip()):
        raise UserError(f"{where}.name: expected a non-empty string, got {name!r}")
    mode = data.get("mode", "paused")
    if mode not in CLOCK_MODES:
        raise UserError(f"{where}.mode: unknown clock mode {mode!r} (known: {', '.join(CLOCK_MODES)})")
    hz = data.get("tick_hz", DEFAULT_TICK_HZ)
    if isinstance(hz, bool) or not isinstance(hz, (int, float)) or not hz > 0 or not math.isfinite(hz):
        raise UserError(f"{where}.tick_hz: expected a positive number, got {hz!r}")
    latency = parse_latency(data.get("latency"), f"{where}.latency")
    return ClockSpec(mode, float(hz), latency, name)


# ----------------------------------------------------------------------------- thoughts
class Thought:
    """A pending decision: ready at a game tick (simulated clocks) or when its thread ends."""

    def __init__(self, clock: Clock, module: str, issued_tick: int) -> None:
        self.clock = clock
        self.module = module
        self.issued_tick = issued_tick
        self.ready_tick: int | None = None
        self.latency: float | None = None
        self._value: Any = None
        self._error: BaseException | None = None
        self._future: Future | None = None

    @property
    def ready(self) -> bool:
        """Whether the result has landed by the clock's current tick."""
        if self._future is not None:
            return self._future.done()
        return self.ready_tick is not None and self.clock.tick >= self.ready_tick

    @property
    def ticks_late(self) -> int | None:
        """How many ticks after it was asked for the result lands (simulated clocks)."""
        return None if self.ready_tick is None else self.ready_tick - self.issued_tick

    def result(self) -> Any:
        """The value ``fn`` returned (re-raising what it raised); :class:`NotReady` before."""
        if not self.ready:
            raise NotReady(
                f"{self.module}: asked at tick {self.issued_tick}, lands at tick {self.ready_tick} (now {self.clock.tick})"
            )
        if self._future is not None:
            return self._future.result()
        if self._error is not None:
            raise self._error
        return self._value


# ----------------------------------------------------------------------------- clocks
class Clock(ABC):
    """What :meth:`Policy.act` is handed: the game tick and a way to spend thinking time."""

    mode: str = "clock"

    def __init__(self, stats: PolicyStats | None = None, tick_hz: float = DEFAULT_TICK_HZ) -> None:
        self.stats = stats if stats is not None else PolicyStats()
        self.tick_hz = tick_hz
        self.tick = 0

    @property
    def realtime(self) -> bool:
        """Whether the game goes on while a policy thinks."""
        return self.mode != "paused"

    @property
    def seconds(self) -> float:
        """Game time elapsed, in seconds at ``tick_hz``."""
        return self.tick / self.tick_hz

    def advance(self, ticks: int = 1) -> None:
        """Called by the runner once per game step."""
        self.tick += ticks

    def bind(self, stats: PolicyStats) -> None:
        """Record into this stats object from now on (a policy's ``reset`` replaces its stats)."""
        self.stats = stats

    @abstractmethod
    def think(self, module: str, fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Thought:
        """Run ``fn(*args, **kwargs)`` as module ``module``'s decision; see the module docstring."""

    def close(self) -> None:
        """Stop background work (the wallclock's threads)."""


def _measured(fn: Callable[..., Any], args: tuple, kwargs: dict) -> Any:
    """``fn`` run as a measured decision (on a wall clock's worker thread): no cached answers."""
    with deciding(cache=False):
        return fn(*args, **kwargs)


def _run_timed(fn: Callable[..., Any], args: tuple, kwargs: dict) -> tuple[Any, BaseException | None, float]:
    start = time.perf_counter()
    try:
        value, error = fn(*args, **kwargs), None
    except Exception as exc:  # handed to the policy at result(), like a future would
        value, error = None, exc
    return value, error, time.perf_counter() - start


class PausedClock(Clock):
    """The game waits: every thought is ready on the tick it was asked for."""

    mode = "paused"

    def think(self, module: str, fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Thought:
        thought = Thought(self, module, self.tick)
        with deciding(cache=True) as decision:  # the game waits: caches may answer, off the record
            thought._value, thought._error, thought.latency = _run_timed(fn, args, kwargs)
        thought.ready_tick = self.tick
        if decision.hits:
            self.stats.count("cached_decisions")  # not real work: no latency sample
        else:
            self.stats.record_latency(module, thought.latency)
        return thought


class SimulatedRealtimeClock(Clock):
    """Real time, simulated: ``fn`` runs now, its result lands ``ceil(latency * tick_hz)`` ticks
    later, where the latency is measured or drawn from the module's model (seeded)."""

    mode = "realtime"

    def __init__(
        self,
        stats: PolicyStats | None = None,
        tick_hz: float = DEFAULT_TICK_HZ,
        latency: LatencySpec | None = None,
        seed: Any = 0,
    ) -> None:
        super().__init__(stats, tick_hz)
        self.latency = latency or LatencySpec()
        self.rng = random.Random(seed)

    def delay_ticks(self, seconds: float) -> int:
        """Whole ticks a decision of ``seconds`` costs (exact multiples are not rounded up)."""
        return max(0, math.ceil(seconds * self.tick_hz - _EPS))

    def think(self, module: str, fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Thought:
        thought = Thought(self, module, self.tick)
        model = self.latency.model(module)
        with deciding(cache=model.kind != "measured"):  # a measured latency is real work, never a hit
            thought._value, thought._error, measured = _run_timed(fn, args, kwargs)
        thought.latency = model.sample(self.rng, measured)
        thought.ready_tick = self.tick + self.delay_ticks(thought.latency)
        self.stats.record_latency(module, thought.latency)
        return thought


class WallClock(Clock):
    """Live play: ``fn`` runs on a worker thread and lands when it finishes. The caller advances
    ``tick`` at ``tick_hz`` in real time."""

    mode = "wallclock"

    def __init__(
        self, stats: PolicyStats | None = None, tick_hz: float = DEFAULT_TICK_HZ, max_workers: int = 2
    ) -> None:
        super().__init__(stats, tick_hz)
        self._pool = ThreadPoolExecutor(max_workers=max_workers, thread_name_prefix="overcooked-pz-think")
        self._lock = threading.Lock()

    def think(self, module: str, fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Thought:
        thought = Thought(self, module, self.tick)
        start = time.perf_counter()

        def done(_future: Future) -> None:
            thought.latency = time.perf_counter() - start
            thought.ready_tick = self.tick
            with self._lock:
                self.stats.record_latency(module, thought.latency)

        thought._future = self._pool.submit(_measured, fn, args, kwargs)
        thought._future.add_done_callback(done)
        return thought

    def close(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)


def make_clock(spec: ClockSpec, stats: PolicyStats | None = None, seed: Any = 0) -> Clock:
    """The clock a spec describes; ``seed`` seeds the latency draws of a realtime clock."""
    if spec.mode == "paused":
        return PausedClock(stats, spec.tick_hz)
    if spec.mode == "realtime":
        return SimulatedRealtimeClock(stats, spec.tick_hz, spec.latency, seed)
    return WallClock(stats, spec.tick_hz)
