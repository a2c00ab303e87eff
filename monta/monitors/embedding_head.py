"""A small head on frozen sentence embeddings of the situation summary: kind ``embedding_head``.

The text is the embedding monitor's (:func:`~monta.monitors.embedding.embedding_text`: the
relations in words first, then agents, paths and grid), embedded by the frozen encoder (MiniLM by
default); the head is a :class:`~monta.monitors.classifier.SoftmaxClassifier` over the three
classes (``hidden: 64`` for a one-layer MLP, 0 for linear, ``auto``: the better on validation), fitted on generated frames of the
training layouts and calibrated (per-class logit offsets) on the validation layouts only
(:mod:`monta.training.monitor_data`). Unlike the nearest-example rule it does not depend on the
compressed cosine similarities (median nearest-neighbour cosine 0.99 between any two frames): the
head learns which directions of the embedding matter.

``monitor: {kind: embedding_head, path: FILE.json, build: {n, val, seed}}``: the file
is loaded when it exists, else trained once and saved there (embedding ~1700 texts: a few minutes
on one core).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from monta.backends import ModelBackend
from monta.monitors.classifier import SoftmaxClassifier, fit_softmax, load_or_build
from monta.monitors.embedding import VIEW_VERSION, _backend, _unit, embedding_text, truth_class
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.interfaces import MonitorDecision
from overcooked_pz.errors import UserError

HIDDEN_CHOICES = (0, 64)
"""``hidden: auto`` tries these (0: linear) and keeps the best on the validation layouts."""


class EmbeddingHeadMonitor:
    """The Monitor protocol: embed the situation text, apply the saved head."""

    def __init__(
        self,
        backend: ModelBackend | Mapping[str, Any] | str | None = None,
        *,
        path: str | None = None,
        build: Mapping[str, Any] | None = None,
        hidden: int | str = "auto",
        model: SoftmaxClassifier | None = None,
    ) -> None:
        self.backend = _backend(backend)
        if model is None:
            model = load_or_build("embedding_head", path, build, lambda n, val, seed: self.train(n, val, seed, hidden))
        for key, have in (("view_version", VIEW_VERSION), ("model", self.backend.backend_id)):
            if model.meta.get(key) != have:
                raise UserError(f"monitor.path: {path}: head trained with {key} {model.meta.get(key)!r}, not {have!r}")
        self.model = model

    def embed(self, situations: Sequence[Situation]) -> np.ndarray:
        return _unit(self.backend.embed([embedding_text(s) for s in situations]))

    def train(self, n: int, val: int, seed: int, hidden: int | str = "auto") -> SoftmaxClassifier:
        """Fit on ``n`` training-layout frames, calibrate on ``val`` validation-layout frames;
        ``hidden: auto`` keeps the better of a linear head and a 64-unit MLP on the validation
        layouts (the embeddings are computed once for both)."""
        from monta.training.monitor_data import labelled_situations, split_layouts

        train = [s for _, s in labelled_situations("train", n, seed)]
        held = [s for _, s in labelled_situations("val", val, seed)]
        meta = {
            "view_version": VIEW_VERSION,
            "model": self.backend.backend_id,
            "train_layouts": list(split_layouts("train")),
            "val_layouts": list(split_layouts("val")),
            "seed": seed,
        }
        if hidden != "auto" and (not isinstance(hidden, int) or hidden < 0):
            raise UserError(f"monitor.hidden: expected 'auto' or an int >= 0, got {hidden!r}")
        x, y = self.embed(train), [truth_class(s) for s in train]
        xv, yv = self.embed(held), [truth_class(s) for s in held]
        fits = [
            fit_softmax(x, y, hidden=h, seed=seed, meta=meta).calibrated(xv, yv)
            for h in (HIDDEN_CHOICES if hidden == "auto" else (hidden,))
        ]
        return max(fits, key=lambda m: m.meta["val_balanced_accuracy"])

    def assess(self, situation: Situation) -> MonitorDecision:
        return self.model.decide(lambda: self.embed([situation]), "embedding")


__all__ = ["EmbeddingHeadMonitor"]
