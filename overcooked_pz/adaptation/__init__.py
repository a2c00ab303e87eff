"""The paper's adaptation benchmark: frames, labels, frame sets, text views, and the interfaces
and evaluation of the monitor and adapters (MonTA's, the oracles, the baselines).

:mod:`.frame` (files and the :class:`Situation` modules see), :mod:`.interfaces` (the module
protocols, the oracles and never-adapt, the ``make_module`` registry), :mod:`.candidates` (the
candidate adaptations of a live moment and the controller that plays one), :mod:`.views` (prompt
texts, candidate lists in a seeded order), :mod:`.proposals` (a chosen option as a proposal, and
the trivial choosers), :mod:`.draw` (figures); :mod:`.labels` (oracle, counterfactual, live),
:mod:`.sets` (generate, curated, harvest, human, dedup) and :mod:`.evaluate` (``evaluate-modules``).
"""

from overcooked_pz.adaptation.frame import Frame, FrameError, Situation, load_frame, load_frames, save_frame
from overcooked_pz.adaptation.interfaces import (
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
from overcooked_pz.adaptation.labels.oracle import LABEL_TYPES, Label, Option, label
from overcooked_pz.adaptation.views import monitor_view, path_view, subtask_view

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
