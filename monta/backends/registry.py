"""Backends from config: ``make_backend({"kind": "local", "model": "smollm2-135m", "threads": 1})``.

Kinds: ``local`` (:class:`LocalTransformersBackend`), ``openai`` (:class:`OpenAICompatibleBackend`),
``embedding`` (:class:`SentenceTransformerBackend`) and ``fake`` (:class:`FakeBackend`). The other
fields are the class's keyword arguments, so a config can say anything the constructor can; a
string ``"kind"`` or ``"kind:model"`` is shorthand for a dict with just those.
"""

from __future__ import annotations

import inspect
from collections.abc import Mapping
from typing import Any

from overcooked_pz.errors import UserError

from .base import BackendError, FakeBackend, ModelBackend
from .cache import ResultCache

__all__ = ["KINDS", "make_backend"]


def _local() -> type[ModelBackend]:
    from .local import LocalTransformersBackend

    return LocalTransformersBackend


def _openai() -> type[ModelBackend]:
    from .served import OpenAICompatibleBackend

    return OpenAICompatibleBackend


def _embedding() -> type[ModelBackend]:
    from .embeddings import SentenceTransformerBackend

    return SentenceTransformerBackend


def _fake() -> type[ModelBackend]:
    return FakeBackend


KINDS = {"local": _local, "openai": _openai, "embedding": _embedding, "fake": _fake}
_NOT_CONFIG = {"self", "cache"}  # passed by the caller, not by a config file


def _fields(cls: type[ModelBackend]) -> tuple[set[str], set[str]]:
    """The class's config fields, and those of them without a default."""
    params = [p for p in inspect.signature(cls.__init__).parameters.values() if p.name not in _NOT_CONFIG]
    return {p.name for p in params}, {p.name for p in params if p.default is inspect.Parameter.empty}


def _as_dict(spec: Mapping[str, Any] | str, where: str) -> dict[str, Any]:
    if isinstance(spec, str):
        kind, _, model = spec.partition(":")
        return {"kind": kind, "model": model} if model else {"kind": kind}
    if not isinstance(spec, Mapping):
        raise UserError(f"{where}: expected a mapping with a 'kind' or a 'kind:model' string, got {spec!r:.80}")
    return dict(spec)


def make_backend(
    spec: Mapping[str, Any] | str, *, where: str = "backend", cache: ResultCache | None = None
) -> ModelBackend:
    """The backend a config describes; ``where`` names it in errors (e.g. ``"monitor.backend"``).

    Raises UserError naming the field and value for an unknown kind, an unknown or missing field,
    or a value the backend rejects.
    """
    fields = _as_dict(spec, where)
    kind = fields.pop("kind", None)
    if kind not in KINDS:
        shown = "missing" if kind is None else f"unknown kind {kind!r}"
        raise UserError(f"{where}.kind: {shown} (expected one of {', '.join(KINDS)})")
    cls = KINDS[kind]()
    allowed, required = _fields(cls)
    for name, value in fields.items():
        if name not in allowed:
            raise UserError(
                f"{where}.{name}: unknown field for kind {kind!r} (value {value!r:.60}); "
                f"expected one of {', '.join(sorted(allowed))}"
            )
    missing = sorted(required - set(fields))
    if missing:
        raise UserError(f"{where}.{missing[0]}: missing, kind {kind!r} needs {', '.join(sorted(required))}")
    kwargs = dict(fields, cache=cache) if cache is not None else fields
    try:
        return cls(**kwargs)
    except BackendError as error:
        message = str(error)
        field = message.split(":", 1)[0]
        prefix = f"{where}." if field in allowed else f"{where}: "
        raise BackendError(prefix + message) from error
