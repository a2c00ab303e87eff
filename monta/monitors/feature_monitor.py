"""The feature monitor: the planner's own signals into a small classifier, no language model.

Kind ``features`` (``monitor: {kind: features, path: FILE, build: {n, seed}}``). The input is
:func:`~monta.features.situation.situation_features` (greedy-path collision and its time, path
lengths, idle agents, distances, shared targets, corridor widths, pot states, held items, the
recipe-DAG conflict flags); the model a :class:`~monta.monitors.classifier.SoftmaxClassifier`
fitted on generated frames of the training layouts only and calibrated on the validation layouts
only (:mod:`monta.training.monitor_data`), saved as one small JSON file. ``exclude`` drops feature
groups (the ablation without ``conflict`` and ``collision`` shows how much of the answer the
other signals carry once the two flags the oracle is defined by are hidden).

With ``path`` and ``build``, the file is loaded when it exists, else trained once (about half a
minute on one core) and saved there, so a sweep trains it once.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from typing import Any

from monta.features.situation import check_groups, feature_matrix, situation_features
from monta.monitors.classifier import SoftmaxClassifier, fit_softmax, load_or_build
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.interfaces import MonitorDecision
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.errors import UserError

FEATURE_VERSION = "planner-signals:v2"


def truth_classes(situations: Sequence[Situation]) -> list[str]:
    return [oracle.assess(s) or "none" for s in situations]


def train_feature_classifier(
    n: int = 1400, val: int = 300, seed: int = 0, exclude: Sequence[str] = (), hidden: int = 0
) -> SoftmaxClassifier:
    """Fit on ``n`` training-layout frames, calibrate on ``val`` validation-layout frames."""
    from monta.training.monitor_data import labelled_situations, split_layouts

    groups = check_groups(exclude)
    train = [s for _, s in labelled_situations("train", n, seed)]
    held = [s for _, s in labelled_situations("val", val, seed)]
    meta = {
        "feature_version": FEATURE_VERSION,
        "groups": list(groups),
        "train_layouts": list(split_layouts("train")),
        "val_layouts": list(split_layouts("val")),
        "seed": seed,
    }
    model = fit_softmax(feature_matrix(train, groups), truth_classes(train), hidden=hidden, seed=seed, meta=meta)
    return model.calibrated(feature_matrix(held, groups), truth_classes(held))


class FeatureMonitor:
    """The Monitor protocol over :func:`situation_features` and a saved softmax classifier."""

    def __init__(
        self,
        *,
        path: str | None = None,
        build: Mapping[str, Any] | None = None,
        exclude: Sequence[str] = (),
        hidden: int = 0,
        model: SoftmaxClassifier | None = None,
    ) -> None:
        if model is None:
            model = load_or_build(
                "features", path, build, lambda n, val, seed: train_feature_classifier(n, val, seed, exclude, hidden)
            )
        if model.meta.get("feature_version") != FEATURE_VERSION:
            raise UserError(
                f"monitor.path: {path}: features {model.meta.get('feature_version')!r}, this code has {FEATURE_VERSION!r}"
            )
        groups = tuple(model.meta.get("groups", ()))
        if exclude and set(check_groups(exclude)) != set(groups):
            raise UserError(f"monitor.path: {path} was trained on groups {list(groups)}, not without {list(exclude)}")
        self.model = model
        self.groups = groups

    def assess(self, situation: Situation) -> MonitorDecision:
        start = time.perf_counter()
        logits = self.model.logits(situation_features(situation, self.groups))[0]
        kind = self.model.classes[int(logits.argmax())]
        adapt = kind != "none"
        raw = " ".join(f"{c}={v:.2f}" for c, v in zip(self.model.classes, logits))
        return MonitorDecision(adapt, kind if adapt else None, time.perf_counter() - start, raw)  # type: ignore[arg-type]


__all__ = ["FEATURE_VERSION", "FeatureMonitor", "train_feature_classifier"]
