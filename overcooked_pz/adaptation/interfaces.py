"""The three MonTA module interfaces, the planning-tool oracles and the trivial monitors (never, always, random).

A **Monitor** says, fast (the paper's target is 7 Hz), whether anyone must adapt and at which
level; a **SubtaskAdapter** proposes new subtasks (and the instruction to the human); a
**PathAdapter** picks who gives way and to which temporary cell (target 0.5 Hz for adapters).
Each gets a :class:`~overcooked_pz.adaptation.frame.Situation` and returns a frozen result; a
module that cannot answer (a model's unparsable text) returns a result with ``failure`` set rather
than raising, so one bad answer costs one frame, not the run.

Other implementations (language-model and embedding modules in the ``monta`` package) only need
these protocols and register their kinds through entry points (:mod:`overcooked_pz.plugins`);
:data:`MODULE_KINDS` holds the built-in ones, and a config may also name any factory as
``kind: package.module:factory`` (see :func:`make_module`).
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Literal, Protocol, runtime_checkable

from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.constants import Pos
from overcooked_pz.errors import UserError
from overcooked_pz.plugins import did_you_mean, module_kinds
from overcooked_pz.tasks import Subtask
from overcooked_pz.validation import check_parameters

Level = Literal["subtask", "path"]
ROLES = ("monitor", "subtask_adapter", "path_adapter")


class ModuleConfigError(UserError):
    """A module entry of an evaluation config that cannot be built."""


@dataclass(frozen=True)
class MonitorDecision:
    """Whether to adapt, at which level, and how long the decision took (seconds)."""

    adapt: bool
    kind: Level | None = None
    latency_s: float = 0.0
    raw_text: str = ""
    failure: str | None = None


@dataclass(frozen=True)
class SubtaskProposal:
    """New subtasks: the robot's, and the human's when the robot asks it to change (else None)."""

    robot_subtask: Subtask | None
    human_subtask: Subtask | None
    instruction: str
    intent: Mapping[str, Any] = field(default_factory=dict)
    latency_s: float = 0.0
    raw_text: str = ""
    failure: str | None = None


@dataclass(frozen=True)
class PathProposal:
    """Who gives way (``robot`` or ``human``) and the temporary cell it walks to."""

    adapting_agent: Literal["robot", "human"] | None
    temp_cell: Pos | None
    instruction: str
    intent: Mapping[str, Any] = field(default_factory=dict)
    latency_s: float = 0.0
    raw_text: str = ""
    failure: str | None = None


@runtime_checkable
class Monitor(Protocol):
    def assess(self, situation: Situation) -> MonitorDecision: ...


@runtime_checkable
class SubtaskAdapter(Protocol):
    def propose(self, situation: Situation) -> SubtaskProposal: ...


@runtime_checkable
class PathAdapter(Protocol):
    def propose(self, situation: Situation) -> PathProposal: ...


# ------------------------------------------------------------------ oracles and baselines


class OracleMonitor:
    """The planning tools' answer: a recipe-DAG conflict, else a greedy-path collision."""

    def assess(self, situation: Situation) -> MonitorDecision:
        start = time.perf_counter()
        kind = oracle.assess(situation)
        return MonitorDecision(kind is not None, kind, time.perf_counter() - start)


class NeverAdaptMonitor:
    """The no-coordination baseline: never sees a conflict."""

    def assess(self, situation: Situation) -> MonitorDecision:
        return MonitorDecision(False, None, 0.0)


MONITOR_ANSWERS: tuple[str, ...] = ("none", "subtask", "path")
"""A monitor's three answers (the SR_m classes)."""


def _decision(answer: str, start: float) -> MonitorDecision:
    adapt = answer != "none"
    return MonitorDecision(adapt, answer if adapt else None, time.perf_counter() - start)  # type: ignore[arg-type]


@dataclass(frozen=True)
class ConstantMonitor:
    """A trivial baseline (kind ``always``): one answer for every moment (``answer: subtask`` is
    the majority class of a set drawn balanced by label type; ``none`` is never-adapt)."""

    answer: str = "subtask"

    def __post_init__(self) -> None:
        if self.answer not in MONITOR_ANSWERS:
            raise UserError(f"monitor.answer: expected one of {', '.join(MONITOR_ANSWERS)}, got {self.answer!r}")

    def assess(self, situation: Situation) -> MonitorDecision:
        return _decision(self.answer, time.perf_counter())


@dataclass(frozen=True)
class RandomMonitor:
    """A trivial baseline (kind ``random``): a uniformly random answer, drawn from the seed and the
    moment itself, so the same moment always gets the same answer (no state between calls)."""

    seed: int = 0

    def assess(self, situation: Situation) -> MonitorDecision:
        from overcooked_pz.adaptation.views import situation_key

        start = time.perf_counter()
        return _decision(random.Random(f"{self.seed}:{situation_key(situation)}").choice(MONITOR_ANSWERS), start)


class OracleSubtaskAdapter:
    """The oracle label's optimal subtask plan (the robot keeps its goal when the human adapts)."""

    def propose(self, situation: Situation) -> SubtaskProposal:
        start = time.perf_counter()
        label = oracle.label(situation, with_cbs=False)
        s = situation
        if label.conflict != "subtask" or label.plan is None or label.plan.goals is None:
            return SubtaskProposal(s.goals[s.robot], None, oracle.NO_ADAPTATION, oracle.NONE_INTENT, _since(start))
        goals = label.plan.goals
        human = goals[s.human] if label.plan.adapting == "human" else None
        return SubtaskProposal(goals[s.robot], human, label.instruction, label.intent, _since(start))


class OraclePathAdapter:
    """The oracle label's optimal give-way plan."""

    def propose(self, situation: Situation) -> PathProposal:
        start = time.perf_counter()
        label = oracle.label(situation, with_cbs=False)
        if label.conflict != "path" or label.plan is None:
            return PathProposal(None, None, oracle.NO_ADAPTATION, oracle.NONE_INTENT, _since(start))
        plan = label.plan
        return PathProposal(plan.adapting, plan.temp_cell, label.instruction, label.intent, _since(start))


def _since(start: float) -> float:
    return time.perf_counter() - start


# ------------------------------------------------------------------ registry


MODULE_KINDS: Mapping[str, Mapping[str, Callable[..., Any]]] = MappingProxyType(
    {
        "monitor": MappingProxyType(
            {"oracle": OracleMonitor, "never": NeverAdaptMonitor, "always": ConstantMonitor, "random": RandomMonitor}
        ),
        "subtask_adapter": MappingProxyType({"oracle": OracleSubtaskAdapter}),
        "path_adapter": MappingProxyType({"oracle": OraclePathAdapter}),
    }
)
"""The kitchen's own kinds per role. Other packages add theirs through the entry-point group
``overcooked_pz.modules`` (``"monitor.embedding" = "monta.monitors.embedding:EmbeddingMonitor"``,
see :mod:`overcooked_pz.plugins`); anything else is ``kind: package.module:factory``. A factory is
called with the entry's other keys as keyword arguments."""


def known_kinds(role: str) -> list[str]:
    """Every kind ``role`` accepts by name: built-in and registered through entry points."""
    return sorted({*MODULE_KINDS.get(role, {}), *module_kinds(role)})


def make_module(
    role: str, spec: Mapping[str, Any] | None, extra: Mapping[str, Mapping[str, Callable[..., Any]]] | None = None
) -> Any:
    """Build one module from a config entry like ``{kind: oracle}`` or
    ``{kind: monta.monitors.embedding:EmbeddingMonitor, model: ...}``; None when ``spec`` is None.

    ``extra`` adds kinds per role (a caller's own registry), looked up before the built-ins.
    """
    if spec is None:
        return None
    if not isinstance(spec, Mapping) or not isinstance(spec.get("kind"), str):
        raise ModuleConfigError(f"{role}: expected a mapping with a 'kind' string, got {spec!r}")
    kind = spec["kind"]
    params = {k: v for k, v in spec.items() if k != "kind"}
    table = {**MODULE_KINDS.get(role, {}), **((extra or {}).get(role, {}))}
    registered = module_kinds(role)
    try:
        if kind in table:
            factory = table[kind]
        elif ":" in kind or kind in registered:
            factory = registered.load(kind, f"{role}.kind")
        else:
            known = sorted({*table, *registered})
            raise ModuleConfigError(
                f"{role}.kind: unknown kind {kind!r} (known: {', '.join(known) or 'none'}; "
                f"or 'package.module:factory'){did_you_mean(kind, known)}"
            )
    except ModuleConfigError:
        raise
    except UserError as exc:
        raise ModuleConfigError(str(exc)) from None
    if not callable(factory):
        raise ModuleConfigError(f"{role}.kind: {kind!r} is not callable")
    try:
        check_parameters(factory, params, role, build=False)  # types first: ``threshold: lots``
    except UserError as exc:
        raise ModuleConfigError(str(exc)) from None
    try:
        return factory(**params)
    except TypeError as exc:
        raise ModuleConfigError(f"{role}: {kind} does not take {sorted(params)}: {exc}") from None
