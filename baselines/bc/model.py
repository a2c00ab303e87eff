"""The behaviour-cloned policy network, in numpy: a small ReLU MLP over one player's observation.

Saved as ``weights.npz`` (plain arrays, read with ``allow_pickle=False``) and ``meta.json``, so the
core install plays it without torch (training, :mod:`baselines.bc.train`, needs torch).

The observation is the ``vector`` encoding of :mod:`overcooked_pz.observations` from the model's
own seat (``feature_vector(layout, state, seat, horizon)``, or the ``vector`` observation of the
environment and of the batched kitchen), ``meta["obs_size"]`` numbers; the model standardises it
with the saved ``mean`` and ``scale`` (a feature with scale 0 is ignored: the remaining-time value,
since the recorded games run 1,200 ticks past any training horizon).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from overcooked_pz.constants import NUM_ACTIONS
from overcooked_pz.errors import UserError

WEIGHTS_FILE = "weights.npz"
META_FILE = "meta.json"
FORMAT = "overcooked_pz.bc"
VERSION = 1
MAX_WEIGHTS_BYTES = 64 * 2**20
"""A checkpoint's largest weights file (a 64x64 model is about 30 kB)."""


@dataclass(frozen=True)
class BCModel:
    """Weights of an MLP ``obs -> (hidden ReLU)* -> NUM_ACTIONS logits`` and its metadata."""

    weights: tuple[np.ndarray, ...] = field(repr=False)
    """``W0, b0, W1, b1, ...``: ``W`` of shape (inputs, outputs)."""
    mean: np.ndarray = field(repr=False)
    scale: np.ndarray = field(repr=False)
    meta: dict[str, Any] = field(default_factory=dict)

    @property
    def obs_size(self) -> int:
        return int(self.mean.shape[0])

    def logits(self, obs_batch: np.ndarray) -> np.ndarray:
        """Action logits, shape (batch, 6), for a batch of observations, shape (batch, obs_size)
        (one observation of shape (obs_size,) gives shape (6,))."""
        x = np.asarray(obs_batch, dtype=np.float32)
        single = x.ndim == 1
        x = x.reshape(1, -1) if single else x
        if x.ndim != 2 or x.shape[1] != self.obs_size:
            raise ValueError(f"expected observations of {self.obs_size} numbers, got shape {np.shape(obs_batch)}")
        h = (x - self.mean) * self.scale
        layers = len(self.weights) // 2
        for k in range(layers):
            h = h @ self.weights[2 * k] + self.weights[2 * k + 1]
            if k < layers - 1:
                np.maximum(h, 0.0, out=h)
        return h[0] if single else h

    def probabilities(self, obs_batch: np.ndarray) -> np.ndarray:
        """The softmax of :meth:`logits`."""
        z = self.logits(obs_batch)
        z = z - z.max(axis=-1, keepdims=True)
        e = np.exp(z)
        return e / e.sum(axis=-1, keepdims=True)


def save_model(model: BCModel, folder: str | Path) -> Path:
    """Write ``weights.npz`` and ``meta.json`` into ``folder`` (created)."""
    root = Path(folder)
    root.mkdir(parents=True, exist_ok=True)
    arrays = {f"w{k}": np.asarray(w, dtype=np.float32) for k, w in enumerate(model.weights)}
    np.savez(root / WEIGHTS_FILE, mean=model.mean.astype(np.float32), scale=model.scale.astype(np.float32), **arrays)
    meta = {"format": FORMAT, "version": VERSION, **model.meta, "obs_size": model.obs_size}
    (root / META_FILE).write_text(json.dumps(meta, indent=2) + "\n")
    return root


def read_meta(folder: str | Path) -> dict[str, Any]:
    """A checkpoint's ``meta.json``, checked to be a BC model's (one line naming the file if not)."""
    path = Path(folder) / META_FILE
    try:
        if path.stat().st_size > 2**20:
            raise UserError(f"{path}: larger than 1 MB, not a BC model's metadata")
        meta = json.loads(path.read_text())
    except OSError as exc:
        raise UserError(f"{path}: cannot read: {exc.strerror or exc} (train one with overcooked-pz train-bc)") from None
    except (ValueError, RecursionError) as exc:
        raise UserError(f"{path}: invalid JSON: {exc}") from None
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise UserError(f"{path}: format: expected {FORMAT!r} (a BC checkpoint)")
    if meta.get("version") != VERSION:
        raise UserError(f"{path}: version: this release reads version {VERSION}, got {meta.get('version')!r:.20}")
    return meta


def load_model(folder: str | Path) -> BCModel:
    """A saved model (``weights.npz`` read without pickle, shapes checked against ``meta.json``)."""
    root = Path(folder)
    meta = read_meta(root)
    path = root / WEIGHTS_FILE
    try:
        if path.stat().st_size > MAX_WEIGHTS_BYTES:
            raise UserError(f"{path}: more than {MAX_WEIGHTS_BYTES} bytes, not a small BC model")
        with np.load(path, allow_pickle=False) as data:
            arrays = {k: data[k] for k in data.files}
    except OSError as exc:
        raise UserError(f"{path}: cannot read: {exc.strerror or exc}") from None
    except ValueError as exc:
        raise UserError(f"{path}: not a weights file without pickles: {exc}") from None
    n = sum(1 for k in arrays if k.startswith("w"))
    try:
        weights = tuple(arrays[f"w{k}"] for k in range(n))
        mean, scale = arrays["mean"], arrays["scale"]
    except KeyError as exc:
        raise UserError(f"{path}: missing array {exc}") from None
    size = mean.shape[0] if mean.ndim == 1 else -1
    sizes = [size] + [w.shape[-1] for w in weights[::2]]
    ok = (
        n >= 2
        and n % 2 == 0
        and scale.shape == mean.shape
        and meta.get("obs_size") == size
        and all(w.ndim == 2 and w.shape[0] == a for w, a in zip(weights[::2], sizes))
        and all(b.shape == (w.shape[1],) for w, b in zip(weights[::2], weights[1::2]))
        and sizes[-1] == NUM_ACTIONS
    )
    if not ok:
        raise UserError(
            f"{path}: the arrays do not form an MLP from {meta.get('obs_size')} inputs to {NUM_ACTIONS} actions"
        )
    return BCModel(weights, mean, scale, meta)
