"""Latency models: how many seconds one decision of a policy's module costs under a realtime clock.

``measured`` charges what running the work actually took; ``fixed``, ``normal``, ``lognormal``
and ``uniform`` draw it, seeded, so a sweep can show what latency costs in score without a
model. A :class:`LatencySpec` holds one model per module (``monitor``, ``subtask_adapter``, ...)
with a default; :mod:`overcooked_pz.clock` samples it.

A latency is the wall time of real work, never a cache hit: a clock times each decision inside
:func:`deciding`; where the latency costs ticks (``measured`` under a real-time clock, a wall
clock) the model backends' result caches do not answer (:func:`cache_may_answer`), and under the
paused clock a decision a cache answered (:func:`note_cache_hit`) is left out of the latency
samples.
"""

from __future__ import annotations

import contextlib
import math
import random
import threading
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

from overcooked_pz.errors import UserError

LATENCY_KINDS = ("measured", "fixed", "normal", "lognormal", "uniform")

_LOCAL = threading.local()
"""Per thread: the decision a clock is timing there (see :func:`deciding`)."""


@dataclass
class Decision:
    """A decision a clock is timing: may result caches answer it, and how many did."""

    cache: bool
    hits: int = 0


@contextlib.contextmanager
def deciding(cache: bool) -> Iterator[Decision]:
    """Time the work run inside as one decision. ``cache=False`` (a measured latency that costs
    ticks): result caches stay silent, so the latency is real work, never a cache hit. With
    ``cache=True`` they may answer, and ``hits`` counts how many did (such a decision's wall time
    is no latency sample). Per thread, nestable."""
    previous = getattr(_LOCAL, "decision", None)
    decision = Decision(cache and (previous is None or previous.cache))
    _LOCAL.decision = decision
    try:
        yield decision
    finally:
        _LOCAL.decision = previous
        if previous is not None:
            previous.hits += decision.hits


def cache_may_answer() -> bool:
    """What a result cache asks before answering: False inside ``deciding(cache=False)``."""
    decision = getattr(_LOCAL, "decision", None)
    return decision is None or decision.cache


def note_cache_hit() -> None:
    """A result cache answered: the decision being timed (if any) was not all real work."""
    decision = getattr(_LOCAL, "decision", None)
    if decision is not None:
        decision.hits += 1


@dataclass(frozen=True)
class LatencyModel:
    """Seconds one decision takes: ``measured`` or drawn from a distribution.

    Parameters: ``fixed`` ``{seconds}``; ``normal`` ``{mean, std}`` (cut at 0); ``lognormal``
    ``{mean, std}`` of the latency itself in seconds (not of its logarithm); ``uniform``
    ``{low, high}``.
    """

    kind: str = "measured"
    params: tuple[tuple[str, float], ...] = ()

    def param(self, name: str) -> float:
        return dict(self.params)[name]

    def sample(self, rng: random.Random, measured: float) -> float:
        """This decision's latency, given what running it actually took."""
        if self.kind == "measured":
            return measured
        if self.kind == "fixed":
            return self.param("seconds")
        if self.kind == "normal":
            return max(0.0, rng.gauss(self.param("mean"), self.param("std")))
        if self.kind == "lognormal":
            mean, std = self.param("mean"), self.param("std")
            sigma2 = math.log1p((std / mean) ** 2)
            return rng.lognormvariate(math.log(mean) - sigma2 / 2, math.sqrt(sigma2))
        return rng.uniform(self.param("low"), self.param("high"))

    def label(self) -> str:
        if not self.params:
            return self.kind
        if self.kind == "fixed":
            return f"fixed{self.param('seconds'):g}"
        return self.kind + "(" + ",".join(f"{k}={v:g}" for k, v in self.params) + ")"

    def to_config(self) -> Any:
        if self.kind == "measured":
            return "measured"
        if self.kind == "fixed":
            return {"fixed": self.param("seconds")}
        return {self.kind: dict(self.params)}


_PARAMS = {"normal": ("mean", "std"), "lognormal": ("mean", "std"), "uniform": ("low", "high")}


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise UserError(f"{where}: expected a number, got {value!r}")
    if value < 0:
        raise UserError(f"{where}: expected seconds >= 0, got {value!r}")
    return float(value)


def parse_latency_model(data: Any, where: str) -> LatencyModel:
    """``measured`` | ``{fixed: 0.5}`` | ``{normal: {mean: 1, std: 0.3}}`` | ... as a model."""
    if data == "measured" or data == {"measured": None} or data == {"measured": True}:
        return LatencyModel()
    if isinstance(data, (int, float)) and not isinstance(data, bool):
        return LatencyModel("fixed", (("seconds", _number(data, where)),))
    if not isinstance(data, Mapping) or len(data) != 1:
        raise UserError(
            f"{where}: expected 'measured' or one of {{fixed: S}}, {{normal: {{mean, std}}}}, {{lognormal: {{mean, std}}}}, {{uniform: {{low, high}}}}; got {data!r}"
        )
    ((kind, value),) = data.items()
    if kind not in LATENCY_KINDS:
        raise UserError(f"{where}: unknown latency model {kind!r} (known: {', '.join(LATENCY_KINDS)})")
    if kind == "fixed":
        return LatencyModel("fixed", (("seconds", _number(value, f"{where}.fixed")),))
    names = _PARAMS[kind]
    if not isinstance(value, Mapping) or set(value) != set(names):
        raise UserError(f"{where}.{kind}: expected {{{', '.join(names)}}}, got {value!r}")
    params = tuple((n, _number(value[n], f"{where}.{kind}.{n}")) for n in names)
    model = LatencyModel(kind, params)
    if kind == "lognormal" and model.param("mean") <= 0:
        raise UserError(f"{where}.lognormal.mean: must be > 0, got {model.param('mean')!r}")
    if kind == "uniform" and model.param("low") > model.param("high"):
        raise UserError(f"{where}.uniform: low {model.param('low')!r} is above high {model.param('high')!r}")
    return model


@dataclass(frozen=True)
class LatencySpec:
    """A latency model per module, with a default for modules not named."""

    default: LatencyModel = field(default_factory=LatencyModel)
    modules: tuple[tuple[str, LatencyModel], ...] = ()

    def model(self, module: str) -> LatencyModel:
        return dict(self.modules).get(module, self.default)

    def label(self) -> str:
        parts = [self.default.label()] + [f"{m}={lm.label()}" for m, lm in self.modules]
        return ";".join(parts)

    def to_config(self) -> Any:
        if not self.modules:
            return self.default.to_config()
        return {"default": self.default.to_config(), "modules": {m: lm.to_config() for m, lm in self.modules}}


def parse_latency(data: Any, where: str) -> LatencySpec:
    """One model for every module, or ``{default: MODEL, modules: {monitor: MODEL, ...}}``."""
    if data is None:
        return LatencySpec()
    if not isinstance(data, Mapping) or not set(data) & {"default", "modules"}:
        return LatencySpec(parse_latency_model(data, where))
    extra = sorted(set(data) - {"default", "modules"})
    if extra:
        raise UserError(f"{where}.{extra[0]}: unknown field (known: default, modules)")
    default = parse_latency_model(data.get("default", "measured"), f"{where}.default")
    modules = data.get("modules") or {}
    if not isinstance(modules, Mapping):
        raise UserError(f"{where}.modules: expected a mapping of module names to models, got {modules!r}")
    parsed = tuple(sorted((str(m), parse_latency_model(v, f"{where}.modules.{m}")) for m, v in modules.items()))
    return LatencySpec(default, parsed)
