"""MonTA's System-1 monitors, all behind the scenario :class:`~overcooked_pz.adaptation.interfaces.Monitor`
protocol: ``assess(situation) -> MonitorDecision``.

Kinds (config ``monitor: {kind: ..., ...}``): ``embedding`` (:class:`EmbeddingMonitor`, nearest
labelled examples by cosine similarity), ``prompted`` (:class:`PromptedMonitor`, an LLM's yes/no
scored, not generated), ``lora`` (a fine-tuned classifier, ``monta.monitors.lora:LoRAMonitor``),
``oracle`` and ``never`` (the planning-tool oracle and the no-coordination baseline). The first
three register as entry points (``overcooked_pz.modules``), so importing this package loads no
model code.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from overcooked_pz.adaptation.interfaces import make_module
from overcooked_pz.plugins import load_object

if TYPE_CHECKING:
    from monta.monitors.embedding import EmbeddingMonitor
    from monta.monitors.prompted import PromptedMonitor


def make_monitor(spec: Mapping[str, Any] | str | Any) -> Any:
    """A monitor from ``{kind: embedding, path: DIR}``, ``"oracle"``, or an object already built
    (:func:`~overcooked_pz.adaptation.interfaces.make_module` for the ``monitor`` role)."""
    if hasattr(spec, "assess"):
        return spec
    return make_module("monitor", {"kind": spec} if isinstance(spec, str) else spec)


def __getattr__(name: str) -> Any:
    if name == "EmbeddingMonitor":
        return load_object("monta.monitors.embedding:EmbeddingMonitor")
    if name == "PromptedMonitor":
        return load_object("monta.monitors.prompted:PromptedMonitor")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = ["EmbeddingMonitor", "PromptedMonitor", "make_monitor"]
