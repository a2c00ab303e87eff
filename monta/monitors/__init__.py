"""MonTA's System-1 monitors, all behind the scenario :class:`~overcooked_pz.scenarios.modules.Monitor`
protocol: ``assess(situation) -> MonitorDecision``.

Kinds (config ``monitor: {kind: ..., ...}``): ``embedding`` (:class:`EmbeddingMonitor`, nearest
labelled examples by cosine similarity), ``prompted`` (:class:`PromptedMonitor`, an LLM's yes/no
scored, not generated), ``lora`` (a fine-tuned classifier, ``monta.monitors.lora:LoRAMonitor``),
``oracle`` and ``never`` (the planning-tool oracle and the no-coordination baseline). Classes are
imported on first use, so importing this package loads no model code.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from overcooked_pz.errors import UserError

if TYPE_CHECKING:
    from monta.monitors.embedding import EmbeddingMonitor
    from monta.monitors.prompted import PromptedMonitor

MONITOR_KINDS: Mapping[str, str] = {
    "embedding": "monta.monitors.embedding:EmbeddingMonitor",
    "prompted": "monta.monitors.prompted:PromptedMonitor",
    "lora": "monta.monitors.lora:LoRAMonitor",
    "oracle": "overcooked_pz.scenarios.modules:OracleMonitor",
    "never": "overcooked_pz.scenarios.modules:NeverAdaptMonitor",
}
"""Config kind -> ``module:Class`` (imported lazily)."""


def load_kind(dotted: str) -> Any:
    """The class or factory ``package.module:Name`` names."""
    module_name, _, attr = dotted.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise UserError(f"cannot import {module_name!r} for {dotted!r}: {exc}") from None
    factory = getattr(module, attr, None)
    if factory is None:
        raise UserError(f"{module_name} has no {attr!r}")
    return factory


def make_monitor(spec: Mapping[str, Any] | str | Any, where: str = "monitor") -> Any:
    """A monitor from ``{kind: embedding, path: DIR}``, ``"oracle"``, or an object already built."""
    if hasattr(spec, "assess"):
        return spec
    if isinstance(spec, str):
        spec = {"kind": spec}
    if not isinstance(spec, Mapping) or not isinstance(spec.get("kind"), str):
        raise UserError(f"{where}: expected {{kind: {'|'.join(MONITOR_KINDS)}, ...}}, got {spec!r:.80}")
    kind = spec["kind"]
    dotted = MONITOR_KINDS.get(kind, kind if ":" in kind else None)
    if dotted is None:
        raise UserError(f"{where}.kind: unknown monitor kind {kind!r} (known: {', '.join(MONITOR_KINDS)})")
    factory = load_kind(dotted)
    params = {k: v for k, v in spec.items() if k != "kind"}
    try:
        return factory(**params)
    except TypeError as exc:
        raise UserError(f"{where}: {kind} does not take {sorted(params)}: {exc}") from None


def __getattr__(name: str) -> Any:
    if name == "EmbeddingMonitor":
        return load_kind(MONITOR_KINDS["embedding"])
    if name == "PromptedMonitor":
        return load_kind(MONITOR_KINDS["prompted"])
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = ["MONITOR_KINDS", "EmbeddingMonitor", "PromptedMonitor", "load_kind", "make_monitor"]
