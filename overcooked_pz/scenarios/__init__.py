"""The paper's fine-grained benchmark: frames, oracle labels, generated sets, text views, and the
interfaces and evaluation of MonTA's monitor and adapters.

``frame`` (files and the :class:`Situation` modules see), ``oracle`` (labels from the planners),
``generate`` (balanced sets split by layout), ``dedup`` (keys that keep evaluation frames out of
training sets), ``views`` (prompt texts, candidate lists in a seeded order), ``modules``
(protocols, oracles, registry), ``choices`` (trivial choosers), ``closed_loop`` (the path
adapter's rollout), ``metrics`` (SR, who, regret, chance, intervals), ``eval_config`` and
``report`` (the evaluate-modules YAML and tables), ``evaluate`` (the run), ``draw`` (figures).
"""

from overcooked_pz.scenarios.frame import Frame, FrameError, Situation, load_frame, load_frames, save_frame
from overcooked_pz.scenarios.modules import (
    MODULE_KINDS,
    Monitor,
    MonitorDecision,
    NeverAdaptMonitor,
    OracleMonitor,
    OraclePathAdapter,
    OracleSubtaskAdapter,
    PathAdapter,
    PathProposal,
    SubtaskAdapter,
    SubtaskProposal,
    make_module,
)
from overcooked_pz.scenarios.oracle import LABEL_TYPES, Label, Option, label
from overcooked_pz.scenarios.views import monitor_view, path_view, subtask_view

__all__ = [
    "LABEL_TYPES",
    "MODULE_KINDS",
    "Frame",
    "FrameError",
    "Label",
    "Monitor",
    "MonitorDecision",
    "NeverAdaptMonitor",
    "Option",
    "OracleMonitor",
    "OraclePathAdapter",
    "OracleSubtaskAdapter",
    "PathAdapter",
    "PathProposal",
    "Situation",
    "SubtaskAdapter",
    "SubtaskProposal",
    "label",
    "load_frame",
    "load_frames",
    "make_module",
    "monitor_view",
    "path_view",
    "save_frame",
    "subtask_view",
]
