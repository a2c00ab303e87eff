"""Build one MonTA module of a role from a config entry, for :class:`monta.agent.MonTA`.

MonTA's kinds (monitor: ``embedding``, ``prompted``, ``lora``; subtask_adapter / path_adapter:
``llm``) register through the entry-point group ``overcooked_pz.modules`` in ``pyproject.toml``,
so :func:`overcooked_pz.adaptation.interfaces.make_module` (and ``overcooked-pz evaluate-modules``)
finds them next to the built-in ``oracle`` and ``never`` without importing this package.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from overcooked_pz.adaptation.interfaces import make_module


def make(role: str, spec: Mapping[str, Any] | str | Any | None) -> Any:
    """One module of ``role`` from a config entry (``"oracle"``, ``{kind: llm, backend: ...}``) or
    an object already built (anything with ``assess``/``propose``); None stays None."""
    if spec is None or hasattr(spec, "assess") or hasattr(spec, "propose"):
        return spec
    if isinstance(spec, str):
        spec = {"kind": spec}
    return make_module(role, spec)


__all__ = ["make"]
