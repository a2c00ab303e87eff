"""MonTA's module kinds for the scenario evaluator and the agent: one table, imported lazily.

``overcooked-pz evaluate-modules`` builds modules with
:func:`overcooked_pz.scenarios.modules.make_module`; :data:`MONTA_KINDS` is the ``extra``
registry it takes (and :func:`make` builds one module of a role from a config entry the same
way, for :class:`monta.agent.MonTA`). Kinds per role:

* monitor: ``embedding``, ``prompted``, ``lora`` (plus the built-in ``oracle``, ``never``);
* subtask_adapter / path_adapter: ``llm`` (plus ``oracle``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import Any

from monta.monitors import MONITOR_KINDS, load_kind
from overcooked_pz.scenarios.modules import make_module


def _lazy(dotted: str) -> Callable[..., Any]:
    """A factory that imports ``module:Name`` when first called (no model code at import)."""

    def factory(**params: Any) -> Any:
        return load_kind(dotted)(**params)

    factory.__name__ = factory.__qualname__ = dotted.rpartition(":")[2]
    factory.__doc__ = f"Builds {dotted} (imported on first use)."
    return factory


MONTA_KINDS: Mapping[str, Mapping[str, Callable[..., Any]]] = MappingProxyType(
    {
        "monitor": MappingProxyType(
            {k: _lazy(v) for k, v in MONITOR_KINDS.items() if k in ("embedding", "prompted", "lora")}
        ),
        "subtask_adapter": MappingProxyType({"llm": _lazy("monta.adapters:LLMSubtaskAdapter")}),
        "path_adapter": MappingProxyType({"llm": _lazy("monta.adapters:LLMPathAdapter")}),
    }
)
"""Role -> kind -> factory: the ``extra`` registry of ``make_module``/``load_eval_config``."""


def make(role: str, spec: Mapping[str, Any] | str | Any | None) -> Any:
    """One module of ``role`` from a config entry (``"oracle"``, ``{kind: llm, backend: ...}``) or
    an object already built (anything with ``assess``/``propose``); None stays None."""
    if spec is None or hasattr(spec, "assess") or hasattr(spec, "propose"):
        return spec
    if isinstance(spec, str):
        spec = {"kind": spec}
    return make_module(role, spec, MONTA_KINDS)


__all__ = ["MONTA_KINDS", "make"]
