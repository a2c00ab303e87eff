"""Plug-ins: one loader for ``package.module:Name`` and the entry-point registries.

The kitchen never imports the packages built on it (``baselines``, ``monta``); they announce what
they add through entry points in their ``pyproject.toml``, read here with :mod:`importlib.metadata`:

* ``overcooked_pz.policies``: ``name = "pkg.mod:Class"`` (a :class:`~overcooked_pz.policy.Policy`
  class whose constructor keywords are its parameters; ``greedy``, ``saa``, ...);
* ``overcooked_pz.modules``: ``"role.kind" = "pkg.mod:factory"`` (a MonTA module for a role of
  :data:`overcooked_pz.adaptation.interfaces.ROLES`, e.g. ``"monitor.embedding"``).

Entries load on first use, so listing a registry imports no model code. Anywhere a registered
name is accepted, a ``"pkg.mod:Name"`` spec is too (:func:`load_object`).
"""

from __future__ import annotations

import difflib
import importlib
import inspect
from collections.abc import Callable, Iterator, Mapping
from functools import cache
from importlib.metadata import EntryPoint, entry_points
from typing import Any, get_type_hints

from overcooked_pz.errors import UserError

POLICY_GROUP = "overcooked_pz.policies"
MODULE_GROUP = "overcooked_pz.modules"


def load_object(spec: str, where: str = "") -> Any:
    """The object ``"pkg.mod:Name"`` names (``Name`` may be dotted: ``mod:Class.attr``).

    Raises :class:`UserError` starting with ``where`` when the module cannot be imported or has no
    such name.
    """
    prefix = f"{where}: " if where else ""
    module_name, sep, attr = spec.partition(":") if isinstance(spec, str) else ("", "", "")
    if not sep or not module_name or not attr:
        raise UserError(f"{prefix}expected 'package.module:Name', got {spec!r}")
    try:
        obj: Any = importlib.import_module(module_name)
    except ImportError as exc:
        raise UserError(f"{prefix}cannot import {module_name!r} for {spec!r}: {exc}") from None
    for part in attr.split("."):
        if not hasattr(obj, part):
            raise UserError(f"{prefix}{module_name} has no {attr!r}")
        obj = getattr(obj, part)
    return obj


def did_you_mean(name: str, known: list[str] | tuple[str, ...]) -> str:
    """``"; did you mean 'x'?"`` for the closest known name, else ``""``."""
    close = difflib.get_close_matches(name, list(known), n=1)
    return f"; did you mean {close[0]!r}?" if close else ""


@cache
def _group(group: str) -> Mapping[str, EntryPoint]:
    """Entry points of one group by name (read once per process; installs do not change mid-run)."""
    return {ep.name: ep for ep in entry_points(group=group)}


class Registry(Mapping[str, Callable[..., Any]]):
    """A read-only name -> factory view of one entry-point group; ``registry[name]`` imports it."""

    def __init__(self, group: str, prefix: str = "", what: str = "name") -> None:
        self.group = group
        self.prefix = prefix
        self.what = what

    def _names(self) -> dict[str, EntryPoint]:
        n = len(self.prefix)
        return {k[n:]: ep for k, ep in _group(self.group).items() if k.startswith(self.prefix)}

    def __getitem__(self, name: str) -> Callable[..., Any]:
        entry = self._names().get(name)
        if entry is None:
            raise KeyError(name)
        return entry.load()

    def __iter__(self) -> Iterator[str]:
        return iter(sorted(self._names()))

    def __len__(self) -> int:
        return len(self._names())

    def __contains__(self, name: object) -> bool:
        return name in self._names()

    def load(self, name: str, where: str) -> Callable[..., Any]:
        """The factory registered as ``name``, or a ``pkg.mod:Name`` spec; else a did-you-mean error."""
        if ":" in name:
            return load_object(name, where)
        if name not in self:
            known = list(self)
            if not known:
                raise UserError(
                    f"{where}: unknown {self.what} {name!r}: no entry points in group {self.group!r} "
                    "(install the package: pip install -e .)"
                )
            raise UserError(
                f"{where}: unknown {self.what} {name!r} (known: {', '.join(known)}){did_you_mean(name, known)}"
            )
        try:
            return self[name]
        except ImportError as exc:
            raise UserError(f"{where}: cannot import {self.what} {name!r}: {exc}") from None


POLICIES = Registry(POLICY_GROUP, what="policy")
"""Registered policies: name -> policy class (entry-point group ``overcooked_pz.policies``)."""


def module_kinds(role: str) -> Registry:
    """Registered MonTA module kinds of one role (entry points named ``role.kind``)."""
    return Registry(MODULE_GROUP, prefix=f"{role}.", what=f"{role} kind")


# ----------------------------------------------------------------------------- policies
def policy_factory(name: str, where: str = "policy") -> Callable[..., Any]:
    """The class of a registered policy or of a ``pkg.mod:Class`` spec."""
    return POLICIES.load(name, where)


def effective_params(name: str, params: Mapping[str, Any]) -> Mapping[str, Any]:
    """A player's ``params`` with the modules its policy fills in when they are not given (a
    policy's ``module_params`` hook: MonTA's shipped default monitor), so the held-out and
    fresh-kitchen guards see every learned module that will play; the params as given when the
    policy has no hook, is unknown, or the params are invalid (validation says why later)."""
    try:
        hook = getattr(policy_factory(name), "module_params", None)
        return hook(params) if callable(hook) else params
    except UserError:
        return params


def parameters_of(factory: Callable[..., Any]) -> list[str]:
    """The keyword parameters a factory accepts, following ``**kwargs`` up the class hierarchy."""
    return list(parameter_types(factory))


def parameter_types(factory: Callable[..., Any]) -> dict[str, Any]:
    """Keyword parameter -> annotated type (``Any`` where unannotated) of a factory, following
    ``**kwargs`` up the class hierarchy: what config values are checked against."""
    out: dict[str, Any] = {}
    for cls in inspect.getmro(factory) if inspect.isclass(factory) else [factory]:
        init = getattr(cls, "__init__", None) if inspect.isclass(factory) else cls
        if init is None or init is object.__init__:
            continue
        try:
            hints = get_type_hints(init)
        except (NameError, TypeError, AttributeError):  # an annotation naming a type-checking import
            hints = {}
        signature = inspect.signature(init).parameters.values()
        for p in signature:
            if p.name != "self" and p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY):
                out.setdefault(p.name, hints.get(p.name, Any))
        if not any(p.kind == p.VAR_KEYWORD for p in signature):
            break
    return out


def policy_parameters(name: str) -> list[str]:
    """The keyword parameters a policy accepts (for error messages and the CLI)."""
    return parameters_of(policy_factory(name))


def make_policy(name: str, **params: Any) -> Any:
    """Build a policy by registry name (or ``pkg.mod:Class``); unknown names or parameters raise
    :class:`UserError` with the known ones."""
    factory = policy_factory(name)
    known = parameters_of(factory)
    unknown = sorted(set(params) - set(known))
    if unknown:
        raise UserError(
            f"policy {name!r}: unknown parameter(s) {', '.join(unknown)} (known: {', '.join(known) or 'none'})"
            f"{did_you_mean(unknown[0], known)}"
        )
    return factory(**params)
