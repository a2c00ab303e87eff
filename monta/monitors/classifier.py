"""One small classifier for the learned monitors: a class-balanced softmax regression, numpy only.

Used by the feature monitor (planner signals) and the embedding head (frozen MiniLM vectors):
inputs are standardised with the training mean and spread, the weights fitted by full-batch
gradient descent on the class-balanced cross-entropy with L2, and an optional hidden layer
(``hidden > 0``: a one-layer tanh MLP) for inputs a linear cut cannot separate. Calibration adds
one logit offset per class, picked on a validation split (other layouts) for the best balanced
accuracy, the metric the monitor is judged by. The whole model is a small JSON file.
"""

from __future__ import annotations

import itertools
import json
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np

from overcooked_pz.adaptation.interfaces import MonitorDecision
from overcooked_pz.errors import UserError

CLASSES = ("none", "subtask", "path")
OFFSETS = tuple(np.round(np.arange(-3.0, 3.01, 0.25), 2))
"""Logit offsets tried per adapt class when calibrating (the ``none`` offset stays 0)."""


@dataclass(frozen=True)
class SoftmaxClassifier:
    """Standardise, (optionally tanh hidden layer), linear, softmax; ``offsets`` from calibration."""

    mean: np.ndarray
    scale: np.ndarray
    layers: tuple[tuple[np.ndarray, np.ndarray], ...]
    classes: tuple[str, ...] = CLASSES
    offsets: np.ndarray = field(default_factory=lambda: np.zeros(len(CLASSES), np.float32))
    meta: Mapping[str, Any] = field(default_factory=dict)

    def logits(self, x: np.ndarray) -> np.ndarray:
        h = (np.atleast_2d(x) - self.mean) / self.scale
        for k, (w, b) in enumerate(self.layers):
            h = h @ w + b
            if k < len(self.layers) - 1:
                h = np.tanh(h)
        return h + self.offsets

    def predict(self, x: np.ndarray) -> list[str]:
        return [self.classes[i] for i in self.logits(x).argmax(axis=1)]

    def decide(self, inputs: Callable[[], np.ndarray], what: str) -> MonitorDecision:
        """A monitor's verdict on one situation: the top class of ``inputs()``'s logits (adapt
        unless ``none``), timed from here; an input that fails (``what`` names it) is no verdict."""
        start = time.perf_counter()
        try:
            logits = self.logits(inputs())[0]
        except UserError as exc:
            return MonitorDecision(False, None, time.perf_counter() - start, "", f"{what} failed: {exc}")
        kind = self.classes[int(logits.argmax())]
        adapt = kind != "none"
        raw = " ".join(f"{c}={v:.2f}" for c, v in zip(self.classes, logits))
        return MonitorDecision(adapt, kind if adapt else None, time.perf_counter() - start, raw)  # type: ignore[arg-type]

    def calibrated(self, x: np.ndarray, truth: Sequence[str]) -> SoftmaxClassifier:
        """A copy whose per-class offsets maximise balanced accuracy on ``(x, truth)``; ties keep
        the smallest offsets (closest to the fitted model)."""
        base = self.logits(x) - self.offsets
        y = np.array([self.classes.index(t) for t in truth])
        best, best_off = -1.0, np.zeros(len(self.classes))
        grid = sorted(itertools.product(OFFSETS, repeat=len(self.classes) - 1), key=lambda o: sum(map(abs, o)))
        for off in grid:
            full = np.array([0.0, *off])
            score = balanced_accuracy(y, (base + full).argmax(axis=1), len(self.classes))
            if score > best + 1e-9:
                best, best_off = score, full
        meta = {**self.meta, "val_balanced_accuracy": best, "val_n": len(y)}
        return replace(self, offsets=best_off.astype(np.float32), meta=meta)

    # -------------------------------------------------------------- files

    def to_dict(self) -> dict[str, Any]:
        return {
            "classes": list(self.classes),
            "mean": self.mean.tolist(),
            "scale": self.scale.tolist(),
            "layers": [{"w": w.tolist(), "b": b.tolist()} for w, b in self.layers],
            "offsets": self.offsets.tolist(),
            "meta": dict(self.meta),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], source: str = "<classifier>") -> SoftmaxClassifier:
        try:
            layers = tuple((np.asarray(v["w"], np.float32), np.asarray(v["b"], np.float32)) for v in data["layers"])
            return cls(
                np.asarray(data["mean"], np.float32),
                np.asarray(data["scale"], np.float32),
                layers,
                tuple(data["classes"]),
                np.asarray(data["offsets"], np.float32),
                dict(data.get("meta", {})),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise UserError(f"{source}: not a saved monitor classifier ({type(exc).__name__}: {exc})") from None

    def save(self, path: str | Path) -> Path:
        out = Path(path)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(self.to_dict()))
        return out

    @classmethod
    def load(cls, path: str | Path) -> SoftmaxClassifier:
        try:
            data = json.loads(Path(path).read_text())
        except (OSError, ValueError) as exc:
            raise UserError(f"{path}: cannot read a saved monitor classifier ({exc})") from None
        return cls.from_dict(data, str(path))


BUILD_KEYS: Mapping[str, int] = MappingProxyType({"n": 1400, "val": 300, "seed": 0})
"""A learned monitor's ``build`` settings: training frames, validation frames, seed."""


def load_or_build(
    kind: str, path: str | None, build: Mapping[str, Any] | None, fit: Callable[[int, int, int], SoftmaxClassifier]
) -> SoftmaxClassifier:
    """The classifier saved at ``path``, else ``fit(n, val, seed)`` with the ``build`` settings
    (saved to ``path`` when given, so a sweep trains it once)."""
    if path is None and build is None:
        raise UserError(f"monitor: the {kind} kind needs 'path' (a saved model) or 'build' (or both)")
    if path is not None and Path(path).exists():
        return SoftmaxClassifier.load(path)
    opts = {**BUILD_KEYS, **(build or {})}
    unknown = sorted(set(opts) - set(BUILD_KEYS))
    if unknown:
        raise UserError(f"monitor.build: unknown key(s) {unknown} (known: {', '.join(BUILD_KEYS)})")
    model = fit(int(opts["n"]), int(opts["val"]), int(opts["seed"]))
    if path is not None:
        model.save(path)
    return model


def balanced_accuracy(truth: np.ndarray, pred: np.ndarray, classes: int) -> float:
    """Mean recall over the classes present in ``truth`` (the SR_m rule)."""
    recalls = [float((pred[truth == c] == c).mean()) for c in range(classes) if (truth == c).any()]
    return sum(recalls) / len(recalls) if recalls else 0.0


def fit_softmax(
    x: np.ndarray,
    truth: Sequence[str],
    *,
    hidden: int = 0,
    l2: float = 1e-3,
    steps: int = 1500,
    rate: float = 0.5,
    seed: int = 0,
    classes: tuple[str, ...] = CLASSES,
    meta: Mapping[str, Any] | None = None,
) -> SoftmaxClassifier:
    """Fit on rows ``x`` with class names ``truth``; deterministic for a seed."""
    x = np.asarray(x, np.float64)
    y = np.array([classes.index(t) for t in truth])
    if len(x) != len(y) or len(set(y.tolist())) < 2:
        raise UserError(f"classifier: need rows of at least two classes, got {len(x)} rows of {sorted(set(truth))}")
    mean = x.mean(axis=0)
    scale = np.where(x.std(axis=0) > 1e-6, x.std(axis=0), 1.0)
    z = (x - mean) / scale
    onehot = np.eye(len(classes))[y]
    counts = np.bincount(y, minlength=len(classes)).astype(float)
    weight = (len(y) / (len(classes) * np.maximum(counts, 1)))[y][:, None]
    rng = np.random.default_rng(seed)
    sizes = [z.shape[1], *([hidden] if hidden else []), len(classes)]
    params = [[rng.normal(0, 1 / np.sqrt(a), (a, b)), np.zeros(b)] for a, b in zip(sizes[:-1], sizes[1:])]
    for _ in range(steps):
        acts = [z]
        for k, (w, b) in enumerate(params):
            h = acts[-1] @ w + b
            acts.append(np.tanh(h) if k < len(params) - 1 else h)
        logits = acts[-1] - acts[-1].max(axis=1, keepdims=True)
        p = np.exp(logits)
        p /= p.sum(axis=1, keepdims=True)
        grad = (p - onehot) * weight / len(y)
        for k in range(len(params) - 1, -1, -1):
            w, b = params[k]
            gw, gb = acts[k].T @ grad + l2 * w, grad.sum(axis=0)
            if k:
                grad = (grad @ w.T) * (1 - acts[k] ** 2)
            params[k] = [w - rate * gw, b - rate * gb]
    layers = tuple((w.astype(np.float32), b.astype(np.float32)) for w, b in params)
    info = {"train_n": len(y), "hidden": hidden, "l2": l2, "steps": steps, **(meta or {})}
    offsets = np.zeros(len(classes), np.float32)
    return SoftmaxClassifier(mean.astype(np.float32), scale.astype(np.float32), layers, classes, offsets, meta=info)


__all__ = ["BUILD_KEYS", "CLASSES", "SoftmaxClassifier", "balanced_accuracy", "fit_softmax", "load_or_build"]
