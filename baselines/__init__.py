"""Baseline partners and the policy registry: ``make_policy("greedy", noise=0.1)``.

Later agents ("saa", "monta") are added as entries of :data:`POLICIES`, a read-only mapping built
here once, so importing a module never changes what another sees.
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import Any

from baselines.greedy import GreedyAgent, InstructableGreedy
from baselines.simple import RandomAgent, StayAgent
from overcooked_pz.errors import UserError
from overcooked_pz.policy import Policy


class LazyPolicy:
    """A registry entry imported on first use (``module:Class``), so listing the registry never
    loads model code."""

    def __init__(self, dotted: str) -> None:
        self.dotted = dotted

    def load(self) -> Callable[..., Policy]:
        module_name, _, attr = self.dotted.partition(":")
        return getattr(importlib.import_module(module_name), attr)

    def __call__(self, **params: Any) -> Policy:
        return self.load()(**params)


POLICIES: Mapping[str, Callable[..., Policy]] = MappingProxyType(
    {
        "greedy": GreedyAgent,
        "instructable": InstructableGreedy,
        "random": RandomAgent,
        "stay": StayAgent,
        "saa": LazyPolicy("baselines.saa:SAA"),
        "monta": LazyPolicy("monta.agent:MonTA"),
        "ppo": LazyPolicy("baselines.ppo.policy:PPOPolicy"),
    }
)
"""Name -> policy class (constructor keyword arguments are the policy's parameters)."""


def policy_parameters(name: str) -> list[str]:
    """The keyword parameters a policy accepts (for error messages and the CLI)."""
    factory = _factory(name)
    params: list[str] = []
    for cls in inspect.getmro(factory) if inspect.isclass(factory) else [factory]:
        init = getattr(cls, "__init__", None)
        if init is None or init is object.__init__:
            continue
        for p in inspect.signature(init).parameters.values():
            if p.name != "self" and p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY) and p.name not in params:
                params.append(p.name)
        if not any(p.kind == p.VAR_KEYWORD for p in inspect.signature(init).parameters.values()):
            break
    return params


def _factory(name: str) -> Callable[..., Policy]:
    if name not in POLICIES:
        raise UserError(f"unknown policy {name!r} (known: {', '.join(sorted(POLICIES))})")
    factory = POLICIES[name]
    return factory.load() if isinstance(factory, LazyPolicy) else factory


def make_policy(name: str, **params: Any) -> Policy:
    """Build a policy by registry name; unknown names or parameters raise :class:`UserError`."""
    factory = _factory(name)
    known = policy_parameters(name)
    unknown = sorted(set(params) - set(known))
    if unknown:
        raise UserError(
            f"policy {name!r}: unknown parameter(s) {', '.join(unknown)} (known: {', '.join(known) or 'none'})"
        )
    return factory(**params)


__all__ = [
    "POLICIES",
    "GreedyAgent",
    "InstructableGreedy",
    "RandomAgent",
    "StayAgent",
    "make_policy",
    "policy_parameters",
]
