"""The behaviour-cloned policy network, in numpy: a small ReLU MLP over one player's observation.

Saved as ``weights.npz`` (plain arrays, read with ``allow_pickle=False``) and ``meta.json``, so the
core install plays it without torch (training, :mod:`baselines.bc.train`, needs torch).

The observation is the encoding of :mod:`overcooked_pz.observations` named by ``meta["obs_type"]``
(``featurized``, Carroll et al.'s ``featurize_state``, for the shipped models; ``vector`` for
models without the field, which older releases wrote as ``meta["obs"]``) from the model's own
seat, ``meta["obs_size"]`` numbers: :meth:`BCModel.observe` and :meth:`BCModel.observations`
build it. The model standardises it with the saved ``mean`` and ``scale`` (a feature with scale 0
is ignored, e.g. ``vector``'s remaining-time value, since the recorded games run 1,200 ticks past
any training horizon), then clips the standardised values to ``meta["clip"]`` when the model
names one (a feature rare in training, such as a soup left on a counter, stays in range).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from overcooked_pz.constants import NUM_ACTIONS
from overcooked_pz.errors import UserError
from overcooked_pz.json_io import read_json
from overcooked_pz.layout import Layout
from overcooked_pz.observations import ENCODERS
from overcooked_pz.state import OvercookedState

WEIGHTS_FILE = "weights.npz"
META_FILE = "meta.json"
FORMAT = "overcooked_pz.bc"
VERSION = 1
MAX_WEIGHTS_BYTES = 64 * 2**20
"""A checkpoint's largest weights file (a 64x64 model is about 30 kB)."""
OBS_TYPES = ("featurized", "vector")
"""The observations a BC model may learn from (flat float vectors of :mod:`overcooked_pz.observations`)."""
DEFAULT_HORIZON = 400


def obs_type_of(meta: dict[str, Any]) -> str:
    """The observation a model's metadata names: ``obs_type``, else the older ``obs``, else ``vector``."""
    return str(meta.get("obs_type", meta.get("obs", "vector")))


def observation_batch(
    obs_type: str, items: Sequence[tuple[Layout, OvercookedState, int]], horizon: int = DEFAULT_HORIZON
) -> np.ndarray:
    """The ``obs_type`` observations of ``(layout, state, seat)`` items, shape ``(len(items), size)``
    (float32), for :meth:`BCModel.logits`; both seats of one state object are encoded once."""
    encode = ENCODERS[obs_type].encode_all
    done: dict[tuple[int, int], list] = {}
    rows = []
    for layout, state, seat in items:
        key = (id(layout), id(state))
        if key not in done:
            done[key] = encode(layout, state, horizon)
        rows.append(done[key][seat])
    return np.asarray(rows, dtype=np.float32)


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

    @property
    def obs_type(self) -> str:
        """The observation the model learned from (``featurized`` or ``vector``)."""
        return obs_type_of(self.meta)

    @property
    def horizon(self) -> int:
        return int(self.meta.get("horizon", DEFAULT_HORIZON))

    def observe(self, layout: Layout, state: OvercookedState, seat: int) -> np.ndarray:
        """The model's observation of ``state`` from ``seat``, shape ``(obs_size,)``."""
        return ENCODERS[self.obs_type].encode_all(layout, state, self.horizon)[seat]

    def observations(self, items: Sequence[tuple[Layout, OvercookedState, int]]) -> np.ndarray:
        """The batch of observations of ``(layout, state, seat)`` items for :meth:`logits`."""
        return observation_batch(self.obs_type, items, self.horizon)

    def logits(self, obs_batch: np.ndarray) -> np.ndarray:
        """Action logits, shape (batch, 6), for a batch of observations, shape (batch, obs_size)
        (one observation of shape (obs_size,) gives shape (6,))."""
        x = np.asarray(obs_batch, dtype=np.float32)
        single = x.ndim == 1
        x = x.reshape(1, -1) if single else x
        if x.ndim != 2 or x.shape[1] != self.obs_size:
            raise ValueError(f"expected observations of {self.obs_size} numbers, got shape {np.shape(obs_batch)}")
        h = (x - self.mean) * self.scale
        clip = self.meta.get("clip")
        if clip is not None:  # models without it (older ones) see the values unclipped
            np.clip(h, -float(clip), float(clip), out=h)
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
    meta = read_json(path, "a BC model's metadata", "train one with overcooked-pz train-bc")
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise UserError(f"{path}: format: expected {FORMAT!r} (a BC checkpoint)")
    if meta.get("version") != VERSION:
        raise UserError(f"{path}: version: this release reads version {VERSION}, got {meta.get('version')!r:.20}")
    if obs_type_of(meta) not in OBS_TYPES:
        raise UserError(f"{path}: obs_type: expected one of {', '.join(OBS_TYPES)}, got {obs_type_of(meta)!r:.40}")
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
