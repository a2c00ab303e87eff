"""Backends from config: ``make_backend({"kind": "local", "model": "smollm2-135m", "threads": 1})``.

Kinds: ``local`` (:class:`LocalTransformersBackend`), ``openai`` (:class:`OpenAICompatibleBackend`),
``embedding`` (:class:`SentenceTransformerBackend`) and ``fake`` (:class:`FakeBackend`). The other
fields are the class's keyword arguments, so a config can say anything the constructor can; a
string ``"kind"`` or ``"kind:model"`` is shorthand for a dict with just those. Local and embedding
models stay offline unless the spec says ``allow_download: true`` (:mod:`.resolve`);
:func:`check_backend` checks a spec that far without loading it (``sweep --dry-run``).
"""

from __future__ import annotations

import inspect
from collections.abc import Iterator, Mapping
from typing import Any

from overcooked_pz.errors import UserError

from .base import BackendError, FakeBackend, ModelBackend
from .cache import ResultCache
from .resolve import resolve_model_id

__all__ = ["KINDS", "backend_specs", "check_backend", "make_backend"]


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


def _checked(spec: Mapping[str, Any] | str, where: str) -> tuple[str, type[ModelBackend], dict[str, Any], set[str]]:
    """Kind, class, fields and allowed field names of a spec whose kind and fields are valid."""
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
    return kind, cls, fields, allowed


def _where(error: BackendError, where: str, allowed: set[str]) -> BackendError:
    """The backend's ``field: message`` with the spec's place in front."""
    message = str(error)
    prefix = f"{where}." if message.split(":", 1)[0] in allowed else f"{where}: "
    return BackendError(prefix + message)


def check_backend(spec: Mapping[str, Any] | str, *, where: str = "backend") -> None:
    """Everything :func:`make_backend` checks before loading: kind, fields, and the model id resolved
    to files (offline; see :mod:`.resolve`). Loads no weights and imports no torch."""
    kind, cls, fields, allowed = _checked(spec, where)
    if kind not in ("local", "embedding"):
        return
    model = fields.get("model", inspect.signature(cls.__init__).parameters["model"].default)
    if not isinstance(model, str) or not model:
        raise UserError(f"{where}.model: expected a model name, path or id, got {model!r}")
    try:
        resolve_model_id(model, allow_download=fields.get("allow_download"))
    except BackendError as error:
        raise _where(error, where, allowed) from error


def backend_specs(value: Any, where: str) -> Iterator[tuple[str, Any]]:
    """Every ``backend:`` entry nested anywhere in a policy's params, with its place (for ``--dry-run``)."""
    if isinstance(value, Mapping):
        for key, item in value.items():
            place = f"{where}.{key}"
            if key == "backend" and isinstance(item, Mapping | str):
                yield place, item
            else:
                yield from backend_specs(item, place)
    elif isinstance(value, list | tuple):
        for i, item in enumerate(value):
            yield from backend_specs(item, f"{where}[{i}]")


def make_backend(
    spec: Mapping[str, Any] | str, *, where: str = "backend", cache: ResultCache | None = None
) -> ModelBackend:
    """The backend a config describes; ``where`` names it in errors (e.g. ``"monitor.backend"``).

    Raises UserError naming the field and value for an unknown kind, an unknown or missing field,
    or a value the backend rejects.
    """
    _, cls, fields, allowed = _checked(spec, where)
    kwargs = dict(fields, cache=cache) if cache is not None else fields
    try:
        return cls(**kwargs)
    except BackendError as error:
        raise _where(error, where, allowed) from error
