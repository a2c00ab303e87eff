"""Baseline partners: :class:`GreedyAgent`, :class:`InstructableGreedy`, :class:`RandomAgent`,
:class:`StayAgent`.

They register as policies through the entry points in ``pyproject.toml``
(``[project.entry-points."overcooked_pz.policies"]``), so the kitchen finds them by name without
importing this package; :func:`make_policy` and :data:`POLICIES` are the kitchen's registry
(:mod:`overcooked_pz.plugins`), re-exported here for convenience.
"""

from __future__ import annotations

from baselines.greedy import GreedyAgent
from baselines.instructable import InstructableGreedy
from baselines.simple import RandomAgent, StayAgent
from overcooked_pz.plugins import POLICIES, make_policy, policy_parameters

__all__ = [
    "POLICIES",
    "GreedyAgent",
    "InstructableGreedy",
    "RandomAgent",
    "StayAgent",
    "make_policy",
    "policy_parameters",
]
