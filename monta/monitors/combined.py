"""The learned monitor chosen on validation kitchens: kind ``combined``, MonTA's default monitor.

Its input is the planner's signals of the moment (:func:`~monta.features.situation.situation_features`)
WITHOUT the two groups the oracle's answer is defined by (``conflict``: the recipe-DAG conflict rule,
``collision``: the expected-path collision), optionally beside the frozen MiniLM embedding of the
situation text (:func:`~monta.monitors.embedding.embedding_text`); the head is the project's
:class:`~monta.monitors.classifier.SoftmaxClassifier` (linear or a one-layer MLP, numpy only),
fitted on frames of kitchens generated from training seeds and calibrated on kitchens of other
seeds (:mod:`monta.training.monitor_select`, which also picks which inputs and head ship).

A saved monitor is a folder: ``monitor.json`` (the classifier and what it reads), ``provenance.json``
(the kitchens it learned from, ``kitchens/*.yaml`` beside it, so the held-out guard and the
fresh-kitchen twin guard can check any evaluation against them) and ``selection.json`` (the
validation table it was chosen by). ``monitor: {kind: combined}`` loads the one shipped with
MonTA (:data:`SHIPPED`); ``path: DIR`` another.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from monta.features.situation import GROUPS, RELATION_GROUPS, check_groups, situation_features
from monta.monitors.classifier import SoftmaxClassifier
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.interfaces import MonitorDecision
from overcooked_pz.errors import UserError
from overcooked_pz.json_io import read_json

SHIPPED = Path(__file__).resolve().parent / "shipped" / "default"
"""MonTA's default monitor, chosen and trained by ``python -m monta.training.monitor_select``."""
MODEL_FILE = "monitor.json"
FORMAT = "monta.combined_monitor"
DEFINING_GROUPS = ("conflict", "collision")
"""The feature groups the oracle's answer is defined by: never inputs of this monitor."""


class CombinedMonitor:
    """The Monitor protocol over the planner's signals (and, when trained so, the MiniLM
    embedding) and a saved softmax head."""

    def __init__(
        self,
        *,
        path: str | None = None,
        backend: Mapping[str, Any] | str | None = None,
        model: SoftmaxClassifier | None = None,
        groups: Sequence[str] | None = None,
        embedding: bool = False,
    ) -> None:
        folder = Path(path) if path is not None else SHIPPED if model is None else Path("<in memory>")
        if model is None:
            meta, model = load_model(folder)
            groups, embedding = tuple(meta["groups"]), bool(meta["embedding"])
        self.groups = tuple(groups) if groups is not None else check_groups(DEFINING_GROUPS)
        unknown = sorted(set(self.groups) - set(GROUPS) - set(RELATION_GROUPS))
        if unknown:
            known = ", ".join([*GROUPS, *RELATION_GROUPS])
            raise UserError(f"monitor.path: {folder}: unknown feature group(s) {unknown} (known: {known})")
        if set(self.groups) & set(DEFINING_GROUPS):
            flags = sorted(set(self.groups) & set(DEFINING_GROUPS))
            raise UserError(f"monitor.path: {folder}: reads {flags}, the flags the oracle's answer is defined by")
        self.model = model
        self.backend = None
        if embedding:
            from monta.monitors.embedding import _backend

            self.backend = _backend(backend)
        self.path = folder

    def inputs(self, situations: Sequence[Situation]) -> np.ndarray:
        """One input row per situation: the features, then the unit embedding when used."""
        rows = np.stack([situation_features(s, self.groups) for s in situations]).reshape(len(situations), -1)
        if self.backend is None:
            return rows
        from monta.monitors.embedding import _unit, embedding_text

        vectors = _unit(self.backend.embed([embedding_text(s) for s in situations]))
        return np.concatenate([rows, vectors.astype(np.float32)], axis=1)

    def assess(self, situation: Situation) -> MonitorDecision:
        return self.model.decide(lambda: self.inputs([situation]), "input")


def load_model(folder: Path) -> tuple[dict[str, Any], SoftmaxClassifier]:
    """``folder/monitor.json`` checked field by field: (what it reads, the classifier)."""
    path = folder / MODEL_FILE
    if not path.is_file():
        raise UserError(f"monitor.path: {folder} holds no {MODEL_FILE} (train one: python -m monta.training.monitor_select)")
    data = read_json(path, "a saved combined monitor", "python -m monta.training.monitor_select writes one")
    if not isinstance(data, Mapping) or data.get("format") != FORMAT:
        got = data.get("format") if isinstance(data, Mapping) else type(data).__name__
        raise UserError(f"monitor.path: {path} field format: expected {FORMAT!r}, got {got!r}")
    groups = data.get("groups")
    if not isinstance(groups, list) or not all(isinstance(g, str) for g in groups):
        raise UserError(f"monitor.path: {path} field groups: expected a list of feature groups, got {groups!r}")
    if not isinstance(data.get("embedding"), bool):
        raise UserError(f"monitor.path: {path} field embedding: expected true or false, got {data.get('embedding')!r}")
    return dict(data), SoftmaxClassifier.from_dict(data.get("classifier") or {}, str(path))


def save_model(folder: Path, model: SoftmaxClassifier, groups: Sequence[str], embedding: bool) -> Path:
    """``folder/monitor.json`` (whole: a reader never sees half a file)."""
    folder.mkdir(parents=True, exist_ok=True)
    import json

    out = folder / MODEL_FILE
    partial = out.with_name(out.name + ".partial")
    data = {"format": FORMAT, "version": 1, "groups": list(groups), "embedding": embedding, "classifier": model.to_dict()}
    partial.write_text(json.dumps(data))
    partial.replace(out)
    return out


__all__ = ["DEFINING_GROUPS", "SHIPPED", "CombinedMonitor", "load_model", "save_model"]
