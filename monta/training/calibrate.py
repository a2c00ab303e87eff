"""Calibrating the embedding monitor: its threshold picked on a validation split, saved with its examples.

The examples come from one labelled frame folder (oracle labels), the threshold from another (the
cut on ``max_sim(adapt) - max_sim(no_adapt)`` with the best balanced accuracy, so a split with few
"none" frames cannot push the monitor to always adapt). Folders should hold different layouts, as
the generator's splits do, or the threshold is tuned on kitchens the examples already contain.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from overcooked_pz.adaptation.frame import Frame, load_frames
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.errors import UserError


@dataclass(frozen=True)
class Calibration:
    """The chosen cut and how it does on the validation split."""

    threshold: float
    balanced_accuracy: float
    true_positive_rate: float
    true_negative_rate: float
    n_positive: int
    n_negative: int


def rates(margins: Sequence[float], positive: Sequence[bool], threshold: float) -> tuple[float, float]:
    """(recall of adapt, recall of no-adapt) when ``adapt = margin > threshold``."""
    m, pos = np.asarray(margins, dtype=float), np.asarray(positive, dtype=bool)
    pred = m > threshold
    return float(pred[pos].mean()) if pos.any() else 0.0, float((~pred[~pos]).mean()) if (~pos).any() else 0.0


def calibrate_threshold(margins: Sequence[float], positive: Sequence[bool]) -> Calibration:
    """The balanced-accuracy-optimal cut (the embedding monitor's own rule) and its rates."""
    from monta.monitors.embedding import best_threshold

    pos = np.asarray(positive, dtype=bool)
    if len(pos) != len(margins):
        raise UserError(f"calibration: {len(margins)} margins for {len(pos)} labels")
    if pos.all() or not pos.any():
        raise UserError("calibration: the validation frames need both adapt and no-adapt moments")
    cut = best_threshold(np.asarray(margins, dtype=float), list(pos))
    tpr, tnr = rates(margins, pos, cut)
    return Calibration(cut, (tpr + tnr) / 2, tpr, tnr, int(pos.sum()), int((~pos).sum()))


def _frames(path: str | Path, what: str) -> list[Frame]:
    frames = load_frames(path)
    if not frames:
        raise UserError(f"{what}: no frames in {path}")
    return frames


def calibrate_monitor(
    frames: str | Path,
    examples: str | Path,
    out: str | Path,
    backend: Mapping[str, Any] | str | Any = None,
    limit: int | None = None,
) -> dict[str, Any]:
    """Embed ``examples``' frames, calibrate on ``frames``, save the monitor to ``out``; a summary back."""
    from monta.monitors.embedding import EmbeddingMonitor, truth_class

    train = _frames(examples, "--examples")[:limit]
    val = _frames(frames, "--frames")[:limit]
    shared = sorted({f.layout_name for f in train} & {f.layout_name for f in val})
    backend = _resolved(backend)
    monitor = EmbeddingMonitor(backend, examples=_example_set(backend, train), threshold=0.0)
    situations = [f.situation for f in val]
    margins, _ = monitor.scores(situations)
    result = calibrate_threshold(list(margins), [truth_class(s) != "none" for s in situations])
    monitor.threshold = result.threshold
    monitor.train_layouts = tuple(sorted({f.layout_name for f in [*train, *val]}))
    folder = monitor.save(out)
    return {
        "out": str(folder),
        "threshold": result.threshold,
        "balanced_accuracy": result.balanced_accuracy,
        "adapt_recall": result.true_positive_rate,
        "no_adapt_recall": result.true_negative_rate,
        "examples": len(train),
        "validation": {"adapt": result.n_positive, "none": result.n_negative},
        "shared_layouts": shared,
        "oracle_types": sorted({oracle.assess(s) or "none" for s in situations}),
    }


def _example_set(backend: Any, frames: Sequence[Frame]) -> Any:
    """The frames embedded by the monitor's own code (a throwaway monitor holds the backend)."""
    from monta.monitors.embedding import EmbeddingMonitor, ExampleSet

    placeholder = ExampleSet(np.eye(2, dtype=np.float32), ("none", "subtask"))
    return EmbeddingMonitor(backend, examples=placeholder).embed_examples([(f.id, f.situation) for f in frames])


def _resolved(backend: Any) -> Any:
    """One backend object for both monitors (so texts are embedded once, and the ids match)."""
    from monta.backends import ModelBackend, make_backend
    from monta.monitors.embedding import DEFAULT_BACKEND

    if isinstance(backend, ModelBackend):
        return backend
    return make_backend(dict(DEFAULT_BACKEND) if backend is None else backend, where="--backend")
