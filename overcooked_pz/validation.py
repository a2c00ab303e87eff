"""The one config validator: declarative pydantic v2 schemas in, one clear line out.

Every config file the project reads (sweeps, ``evaluate-modules``, ``train-monitor``, ...)
declares its fields as a :class:`Schema` (a pydantic model, unknown fields forbidden) or a
pydantic dataclass, and is checked by :func:`validate`. Whatever pydantic finds becomes the
project's one line, ``FILE: field.path: what was expected, got VALUE``, with a "did you mean"
for a misspelled field; the same wording wherever the field is.

Field types say what they accept and why: :data:`Str` and :data:`Bool` take no coercion
(``"yes"`` is not true), :func:`Int` and :func:`Number` refuse booleans, text and infinities and
carry their bounds with the reason for each (``horizon`` at most 1e6, ``seeds.n`` likewise,
before anything is allocated). :func:`check_parameters` checks a policy's or module's keyword
parameters against its constructor's annotated types, so ``noise: lots`` is refused at load
time, not inside an episode.
"""

from __future__ import annotations

import difflib
import math
import types
import typing
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cache
from typing import Annotated, Any, TypeVar, Union, get_args, get_origin, get_type_hints

from pydantic import BaseModel, BeforeValidator, ConfigDict, Strict, TypeAdapter, ValidationError
from pydantic_core import PydanticCustomError

from overcooked_pz.errors import UserError
from overcooked_pz.plugins import parameter_types

T = TypeVar("T")

CONFIG = ConfigDict(extra="forbid", arbitrary_types_allowed=True)
"""What every schema shares: unknown fields are errors (for a pydantic dataclass, pass it as
``@dataclass(frozen=True, config=CONFIG)``)."""


class Schema(BaseModel):
    """Base of every config section: unknown fields forbidden, values frozen."""

    model_config = ConfigDict(**CONFIG, frozen=True)


Str = Annotated[str, Strict()]
Bool = Annotated[bool, Strict()]


# ----------------------------------------------------------------------------- numbers
def shown(value: Any, limit: int = 80) -> str:
    """``repr(value)``, cut to ``limit`` characters (a config value can be huge)."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def refuse(text: str) -> typing.NoReturn:
    """Fail a field with ``text`` as its whole message (inside a validator)."""
    raise PydanticCustomError("user", "{text}", {"text": text})


@dataclass(frozen=True)
class _Bounded:
    """A number check with the project's wording: bounds inclusive, ``why`` says the upper one."""

    integer: bool
    lo: float | None
    hi: float | None
    why: str

    def describe(self) -> str:
        kind = "an integer" if self.integer else "a number"
        if self.lo == 1 and self.integer:
            return "a positive integer"
        if self.lo == 0 and self.hi is None:
            return f"{kind} >= 0" if self.integer else "a non-negative number"
        if self.lo is not None and self.hi is not None:
            return f"{kind} in [{self.lo:g}, {self.hi:g}]"
        if self.lo is not None:
            return f"{kind} >= {self.lo:g}"
        return kind

    def __call__(self, value: Any) -> Any:
        ok = isinstance(value, int) if self.integer else isinstance(value, (int, float))
        if isinstance(value, bool) or not ok or (isinstance(value, float) and not math.isfinite(value)):
            refuse(f"expected {self.describe()}, got {shown(value)}")
        if self.lo is not None and value < self.lo:
            refuse(f"expected {self.describe()}, got {shown(value)}")
        if self.hi is not None and value > self.hi:
            reason = f" ({self.why})" if self.why else ""
            refuse(f"at most {self.hi:g}{reason}, got {shown(value)}")
        return value if self.integer else float(value)


def Int(lo: int | None = None, hi: int | None = None, why: str = "") -> BeforeValidator:  # noqa: N802
    """Metadata for ``Annotated[int, Int(1, 10**6, "why")]``: an integer (not a bool, not text)
    within the bounds; ``why`` is shown when the upper bound is passed."""
    return BeforeValidator(_Bounded(True, lo, hi, why))


def Number(lo: float | None = None, hi: float | None = None, why: str = "") -> BeforeValidator:  # noqa: N802
    """Like :func:`Int` for a finite float (integers accepted)."""
    return BeforeValidator(_Bounded(False, lo, hi, why))


# ----------------------------------------------------------------------------- errors
_TAGS = {"str", "int", "float", "bool", "list", "dict", "tuple", "none"}


def _is_tag(part: Any) -> bool:
    """Whether a location part names a union member or a wrapper (``dict[str,any]``), not a field."""
    return isinstance(part, str) and ("[" in part or part in _TAGS)


def _path(loc: tuple[Any, ...]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif not _is_tag(part):
            out += f".{part}" if out else str(part)
    return out


def _union_error(errors: list[Any], err: Any) -> Any:
    """For a value no member of a union accepts: one error saying every member's type."""
    loc = tuple(err["loc"])
    cut = next((i for i, part in enumerate(loc) if _is_tag(part)), None)
    if cut is None:
        return err
    prefix = loc[:cut]
    direct = [e for e in errors if tuple(e["loc"][:cut]) == prefix and len(e["loc"]) == cut + 1]
    wanted = list(dict.fromkeys(_WANTED[e["type"]] for e in direct if e["type"] in _WANTED))
    if len(wanted) < 2:
        return err
    text = f"expected {' or '.join(wanted)}, got {shown(err.get('input'))}"
    return {"loc": prefix, "type": "user", "input": err.get("input"), "ctx": {"text": text}, "msg": text}


def _strip(hint: Any) -> Any:
    """The type inside ``Annotated[...]`` and ``X | None``."""
    while True:
        origin = get_origin(hint)
        if origin is Annotated:
            hint = get_args(hint)[0]
        elif origin in (Union, types.UnionType):
            members = [a for a in get_args(hint) if a is not type(None)]
            if len(members) != 1:
                return hint
            hint = members[0]
        else:
            return hint


def fields_of(kind: Any) -> dict[str, Any]:
    """Field name -> type of a schema or (pydantic) dataclass; ``{}`` for anything else."""
    if isinstance(kind, type) and issubclass(kind, BaseModel):
        return {k: f.annotation for k, f in kind.model_fields.items()}
    if isinstance(kind, type) and hasattr(kind, "__dataclass_fields__"):
        try:
            return get_type_hints(kind, include_extras=True)
        except (NameError, TypeError):
            return dict.fromkeys(kind.__dataclass_fields__)
    return {}


def _type_at(root: Any, loc: tuple[Any, ...]) -> Any:
    """The declared type at ``loc`` below ``root`` (``None`` where it cannot be followed)."""
    kind = root
    for part in loc:
        kind = _strip(kind)
        if isinstance(part, int):
            args = get_args(kind)
            kind = args[-1] if get_origin(kind) in (list, tuple, dict) and args else None
        else:
            kind = fields_of(kind).get(part)
        if kind is None:
            return None
    return _strip(kind)


def unknown_field(name: str, known: list[str] | tuple[str, ...]) -> str:
    """``unknown field; did you mean 'x'?``, or the known fields when none is close."""
    close = difflib.get_close_matches(str(name), list(known), n=1)
    return f"unknown field; did you mean {close[0]!r}?" if close else f"unknown field (known: {', '.join(known)})"


_WANTED = {
    "string_type": "a string",
    "bool_type": "true or false",
    "int_type": "an integer",
    "float_type": "a number",
    "list_type": "a list",
    "tuple_type": "a list",
    "dict_type": "a mapping",
    "mapping_type": "a mapping",
    "model_type": "a mapping",
    "model_attributes_type": "a mapping",
    "dataclass_type": "a mapping",
}


def one_line(exc: ValidationError, root: Any = None, at: str = "") -> str:
    """The first of pydantic's errors as ``field.path: what, got VALUE`` (the project's style);
    ``at`` is the path of ``root`` itself in a larger document (``seeds``)."""
    errors = exc.errors(include_url=False)
    typos = [e for e in errors if e["type"] in ("extra_forbidden", "unexpected_keyword_argument")]
    err = _union_error(errors, (typos or errors)[0])  # a misspelled field explains the "required" beside it
    loc, kind, value, ctx = tuple(err["loc"]), err["type"], err.get("input"), err.get("ctx") or {}
    inner = _path(loc)
    where = at + ("." if at and inner and not inner.startswith("[") else "") + inner
    if kind == "user":
        text = str(ctx["text"])
    elif kind in ("value_error", "assertion_error") and isinstance(ctx.get("error"), BaseException):
        text = str(ctx["error"])
    elif kind in ("extra_forbidden", "unexpected_keyword_argument"):
        text = unknown_field(str(loc[-1]) if loc else "?", list(fields_of(_type_at(root, loc[:-1]))))
    elif kind in ("missing", "missing_keyword_argument"):
        text = "required"
    elif kind == "literal_error":
        text = f"expected one of {ctx.get('expected')}, got {shown(value)}"
    elif kind in ("too_short", "too_long"):
        text = f"expected {_length(ctx)} item(s), got {shown(value)}"
    elif kind in _WANTED:
        text = f"expected {_WANTED[kind]}, got {shown(value)}"
    else:
        text = f"{err['msg'][:1].lower()}{err['msg'][1:]}, got {shown(value)}"
    return f"{where}: {text}" if where else text


def _length(ctx: Mapping[str, Any]) -> str:
    lo, hi = ctx.get("min_length"), ctx.get("max_length")
    if lo is not None and lo == hi:
        return str(lo)
    return f"at least {lo}" if lo is not None else f"at most {hi}"


def validate(
    schema: type[T], data: Any, *, error: type[UserError] = UserError, where: str = "", at: str = ""
) -> T:
    """``data`` checked against ``schema`` (a :class:`Schema` or dataclass), or ``error`` with one
    line naming ``where`` (the file), the field path (below ``at``) and the value."""
    try:
        return _adapter(schema).validate_python(data)
    except ValidationError as exc:
        message = one_line(exc, schema, at)
    except UserError as exc:  # raised as is by a check that names its own field
        message = str(exc)
    raise error(f"{where}: {message}" if where else message) from None


@cache
def _adapter(schema: type[T]) -> TypeAdapter[T]:
    """One compiled validator per schema (building one costs milliseconds)."""
    return TypeAdapter(schema)


# ----------------------------------------------------------------------------- parameters
_STRICT = ConfigDict(strict=True, arbitrary_types_allowed=True)


def check_parameters(factory: Callable[..., Any], params: Mapping[str, Any], where: str, build: bool = True) -> None:
    """Refuse (:class:`UserError` naming ``where.NAME``) a parameter whose value does not fit
    its annotated type; then, if ``build``, call ``factory(**params)`` once so the constructor's
    own range checks (``noise`` in [0, 1]) run now and not inside an episode."""
    types_ = parameter_types(factory)
    for name, value in params.items():
        hint = types_.get(name, Any)
        if hint is Any:
            continue
        try:
            adapter = TypeAdapter(hint, config=_STRICT)
        except Exception:  # noqa: BLE001 - a type pydantic cannot check: the constructor will
            continue
        try:
            adapter.validate_python(value)
        except ValidationError as exc:
            raise UserError(f"{where}.{name}: {_parameter_message(exc, hint, value)}") from None
    if build:
        try:
            factory(**params)
        except (UserError, TypeError, ValueError) as exc:
            raise UserError(f"{where}: {exc}") from None


def _parameter_message(exc: ValidationError, hint: Any, value: Any) -> str:
    if exc.error_count() == 1:
        return one_line(exc)
    return f"expected {_type_name(hint)}, got {shown(value)}"


def _type_name(hint: Any) -> str:
    """``float | None`` -> ``a number or null``: a constructor annotation in words."""
    if get_origin(hint) in (Union, types.UnionType):
        return " or ".join(_type_name(a) for a in get_args(hint))
    names = {int: "an integer", float: "a number", bool: "true or false", str: "a string", type(None): "null"}
    return names.get(hint, getattr(hint, "__name__", str(hint)))


# ----------------------------------------------------------------------------- small shapes
def _non_empty(value: Any) -> Any:
    if not isinstance(value, str) or not value.strip():
        refuse(f"expected a non-empty string, got {shown(value)}")
    return value


def _non_empty_list(value: Any) -> Any:
    if not isinstance(value, (list, tuple)) or not value:
        refuse(f"expected a non-empty list, got {shown(value)}")
    return value


Name = Annotated[str, BeforeValidator(_non_empty)]
"""A non-empty string (a name, a path)."""
NON_EMPTY = BeforeValidator(_non_empty_list)
"""Metadata for a list field that must hold something: ``Annotated[list[X], NON_EMPTY]``."""


def parse_fluency_range(value: Any, where: str, error: type[UserError] = UserError) -> tuple[float, float]:
    """A teaming-fluency band ``"LO:HI"`` (or ``[LO, HI]``) with ``0 <= LO <= HI <= 1``: the one
    parser of configs and the CLI (``error`` is the caller's error class)."""
    text = f"{value[0]}:{value[1]}" if isinstance(value, (list, tuple)) and len(value) == 2 else value
    parts = text.split(":") if isinstance(text, str) else []
    try:
        lo, hi = (float(p) for p in parts) if len(parts) == 2 else (math.nan, math.nan)
    except ValueError:
        lo, hi = math.nan, math.nan
    if not 0.0 <= lo <= hi <= 1.0:  # false for nan too
        raise error(f"{where}: expected LO:HI with 0 <= LO <= HI <= 1 (e.g. 0.1:0.3), got {text!r}")
    return lo, hi
