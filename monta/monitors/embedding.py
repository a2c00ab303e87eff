"""The paper's embedding monitor: is this moment closer to labelled "adapt" or "no-adapt" moments?

The situation is written as text (:func:`embedding_text`), embedded (MiniLM by default) and
compared by cosine similarity with two labelled example sets built from generated frames with
oracle labels. The margin ``max_sim(adapt) - max_sim(no_adapt)`` is compared against a threshold
calibrated on a validation split (best balanced accuracy); the conflict level is the nearest
adapt example's. ``top_k > 1`` uses the mean of the ``k`` highest similarities per set.
``classifier: logistic`` replaces the nearest-example rule by a class-balanced linear classifier
on the same embeddings (our addition: the "embedding classifier" of the brief).

Measured (``configs/modules_minilm.yaml``: curated 41 frames + 70 held-out generated frames, 2
CPU cores): with the paper's text (the monitor view alone) the nearest rule reached SR_m 45%;
spelling the relations out first (:func:`~overcooked_pz.adaptation.views.situation_summary`)
lifted it to 60%, and the logistic classifier on n=2000 generated frames to 81.5%, at 9-18 Hz.

MiniLM reads only the first 256 tokens, so the embedded text puts the summary, the agents, their
goals and their paths first and the grid after; its version is saved with the examples, and a
monitor refuses to load examples embedded from another view.
"""

from __future__ import annotations

import json
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from monta.backends import ModelBackend, make_backend
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.interfaces import MonitorDecision
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.views import COORDINATES, LEGEND, monitor_view, situation_summary
from overcooked_pz.errors import UserError
from overcooked_pz.harness.heldout import Provenance, write_provenance
from overcooked_pz.progress import Progress, ambient_stream

VIEW_VERSION = "summary+monitor_view:agents-first:v2"
DEFAULT_BACKEND: Mapping[str, Any] = {"kind": "embedding", "threads": 1}
CLASSES = ("none", "subtask", "path")
CLASSIFIERS = ("nearest", "logistic")
"""``nearest``: the paper's rule (max cosine similarity to each labelled set), its threshold
calibrated on the val split; ``logistic``: a class-balanced linear classifier on the same
embeddings, deciding at logit 0 unless calibrated (``calibrate-monitor``): the generated val
split holds few no-adapt frames, too few to move a threshold reliably."""
_FRONT = ("You (", "Human (", "Your path", "Human path")


def embedding_text(situation: Situation) -> str:
    """What matters first: the situation in words (:func:`situation_summary`), then the monitor
    view's agents and paths, then the grid (no legend)."""
    lines = [ln for ln in monitor_view(situation).splitlines() if ln not in (LEGEND,) and COORDINATES not in ln]
    first = [ln for ln in lines if ln.startswith(_FRONT)]
    rest = [ln for ln in lines if not ln.startswith(_FRONT)]
    return "\n".join([situation_summary(situation), *first, *rest])


def truth_class(situation: Situation) -> str:
    """The oracle's monitor answer as a class name (``none``, ``subtask``, ``path``)."""
    return oracle.assess(situation) or "none"


@dataclass(frozen=True)
class ExampleSet:
    """Labelled examples: unit embeddings (rows) and their classes."""

    vectors: np.ndarray
    classes: tuple[str, ...]
    ids: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if len(self.vectors) != len(self.classes):
            raise UserError(f"examples: {len(self.vectors)} vectors for {len(self.classes)} classes")
        if "none" not in self.classes or not set(self.classes) - {"none"}:
            raise UserError("examples: need both no-adapt ('none') and adapt ('subtask'/'path') examples")


def _unit(rows: np.ndarray) -> np.ndarray:
    norms = np.linalg.norm(rows, axis=-1, keepdims=True)
    return rows / np.where(norms > 0, norms, 1.0)


def _backend(spec: ModelBackend | Mapping[str, Any] | str | None) -> ModelBackend:
    if isinstance(spec, ModelBackend):
        return spec
    return make_backend(dict(DEFAULT_BACKEND) if spec is None else spec, where="monitor.backend")


def generated_situations(
    n: int, seed: int, split: str, exclude_layouts: tuple[str, ...] = (), layouts: tuple[str, ...] = ()
) -> tuple[tuple[str, Situation], ...]:
    """Oracle-balanced generated frames of one split, as (id, situation); cached per process.
    ``layouts``: the kitchens drawn from (default: the low-fluency benchmark ones);
    ``exclude_layouts``: kitchens never drawn from (the ones the monitor will be evaluated on)."""
    return _generated_splits(n, seed, tuple(exclude_layouts), tuple(layouts))[split]


@lru_cache(maxsize=8)
def _generated_splits(
    n: int, seed: int, exclude_layouts: tuple[str, ...], layouts: tuple[str, ...]
) -> dict[str, tuple[tuple[str, Situation], ...]]:
    """Every split of one generated set, drawn once (the train and val splits of a build used to
    generate the whole set twice); the frames are counted on :func:`ambient_stream`."""
    from overcooked_pz.adaptation.frame import frame_from_dict
    from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate

    stream = ambient_stream()
    if stream is not None:
        stream.write(f"generating the monitor's {n} oracle-labelled examples (seed {seed}; once per process) ...\n")
    config = GenerateConfig(n=n, seed=seed, layouts=layouts, exclude_layouts=exclude_layouts)
    frames = generate(config, stream).frames
    return {
        split: tuple((d["id"], frame_from_dict(d, d["id"]).situation) for d in data) for split, data in frames.items()
    }


EMBED_CHUNK = 64
"""Texts per embedding call while building: the display counts each chunk."""


def embed_counted(backend: ModelBackend, texts: Sequence[str], what: str) -> np.ndarray:
    """``backend.embed(texts)`` in chunks, counted on :func:`ambient_stream` (a few thousand
    texts take minutes on one CPU thread); one call when no display is shown."""
    stream = ambient_stream()
    if stream is None or len(texts) <= EMBED_CHUNK:
        return backend.embed(list(texts))
    bar = Progress(len(texts), stream, unit=what)
    parts = []
    try:
        for i in range(0, len(texts), EMBED_CHUNK):
            parts.append(backend.embed(list(texts[i : i + EMBED_CHUNK])))
            bar.update(len(parts[-1]))
    finally:
        bar.close()
    return np.concatenate(parts, axis=0)


def live_situations(folder: str, split: str) -> tuple[tuple[str, Situation], ...]:
    """Harvested live frames of one split (``overcooked-pz scenarios harvest``), as (id, situation)."""
    from overcooked_pz.adaptation.frame import load_frames

    path = Path(folder) / split
    if not Path(folder).is_dir():
        raise UserError(f"monitor.build.live: {folder} is not a folder of harvested frames")
    return tuple((f.id, f.situation) for f in load_frames(path)) if path.is_dir() else ()


BUILD_FIELDS = ("n", "seed", "layouts", "exclude_layouts", "live")


@dataclass(frozen=True)
class BuildOptions:
    """``build: {n, seed, layouts, exclude_layouts, live}``: what the examples are generated from."""

    n: int = 420
    seed: int = 0
    layouts: tuple[str, ...] = ()
    exclude_layouts: tuple[str, ...] = ()
    live: str | None = None


def _names(opts: Mapping[str, Any], key: str) -> tuple[str, ...]:
    names = opts.get(key) or []
    if isinstance(names, str) or not all(isinstance(x, str) for x in names):
        raise UserError(f"monitor.build.{key}: expected a list of layout names, got {names!r}")
    return tuple(names)


def _build_options(build: Mapping[str, Any] | None) -> BuildOptions:
    """The ``build`` mapping checked, every error naming the field."""
    opts = dict(build or {})
    for key in opts:
        if key not in BUILD_FIELDS:
            raise UserError(f"monitor.build.{key}: unknown field (known: {', '.join(BUILD_FIELDS)})")
    live = opts.get("live")
    if live is not None and (not isinstance(live, str) or not live):
        raise UserError(f"monitor.build.live: expected a folder of harvested frames, got {live!r}")
    return BuildOptions(
        int(opts.get("n", 420)), int(opts.get("seed", 0)), _names(opts, "layouts"), _names(opts, "exclude_layouts"), live
    )


class EmbeddingMonitor:
    """Nearest labelled examples by cosine similarity (see the module docstring).

    Build from a saved folder (``path``), from generated frames (``build: {n, seed,
    exclude_layouts, live}``: the train split, plus the harvested live frames' train split when
    ``live`` names a harvest folder, gives the examples, the val splits calibrate the threshold
    unless ``threshold`` is given) or from an :class:`ExampleSet`. With both ``path`` and ``build``, the folder is loaded
    when it holds a saved monitor, else built once and saved there (so a sweep builds it once).
    """

    def __init__(
        self,
        backend: ModelBackend | Mapping[str, Any] | str | None = None,
        *,
        path: str | None = None,
        build: Mapping[str, Any] | None = None,
        examples: ExampleSet | None = None,
        threshold: float | None = None,
        top_k: int = 1,
        classifier: str = "nearest",
    ) -> None:
        if not isinstance(top_k, int) or top_k < 1:
            raise UserError(f"monitor.top_k: expected an int >= 1, got {top_k!r}")
        if classifier not in CLASSIFIERS:
            raise UserError(f"monitor.classifier: {classifier!r} is not one of {', '.join(CLASSIFIERS)}")
        self.top_k = top_k
        self.classifier = classifier
        self.weights: np.ndarray | None = None
        self.backend = _backend(backend)
        self.model_id = self.backend.backend_id
        self.view_version = VIEW_VERSION
        val: tuple[tuple[str, Situation], ...] = ()
        self.train_layouts: tuple[str, ...] | None = None
        """The kitchens the examples (and the calibration frames) come from; None: not recorded."""
        if path is not None and (build is None or (Path(path) / "monitor.json").exists()):
            examples, stored, self.top_k, self.weights = _read(Path(path), self.model_id, top_k, classifier)
            threshold = stored if threshold is None else threshold
            self.train_layouts = _stored_layouts(Path(path))
        elif examples is None:
            b = _build_options(build)
            extra = {s: live_situations(b.live, s) if b.live else () for s in ("train", "val")}
            train = generated_situations(b.n, b.seed, "train", b.exclude_layouts, b.layouts) + extra["train"]
            examples = self.embed_examples(train)
            if threshold is None and self.classifier == "nearest":
                val = generated_situations(b.n, b.seed, "val", b.exclude_layouts, b.layouts) + extra["val"]
            self.train_layouts = tuple(sorted({s.layout.name for _, s in train + val}))
        self._set_examples(examples)
        self.threshold = 0.0 if threshold is None else float(threshold)
        if val:
            self.calibrate([s for _, s in val], [truth_class(s) for _, s in val])
        if path is not None and build is not None and not (Path(path) / "monitor.json").exists():
            self.save(path)

    def _set_examples(self, examples: ExampleSet) -> None:
        self.examples = examples
        self._adapt = np.array([c != "none" for c in examples.classes])
        if self.classifier == "logistic" and self.weights is None:
            self.weights = fit_logistic(examples.vectors, self._adapt)

    # -------------------------------------------------------------- examples

    def embed_examples(self, items: Sequence[tuple[str, Situation]]) -> ExampleSet:
        """Embed labelled situations (labels from the oracle) as an example set."""
        texts = [embedding_text(s) for _, s in items]
        vectors = _unit(embed_counted(self.backend, texts, "examples embedded")) if texts else np.zeros((0, 1), np.float32)
        return ExampleSet(
            vectors.astype(np.float32), tuple(truth_class(s) for _, s in items), tuple(i for i, _ in items)
        )

    # -------------------------------------------------------------- deciding

    def scores(self, situations: Sequence[Situation]) -> tuple[np.ndarray, list[str]]:
        """Per situation: the margin (adapt minus no-adapt similarity) and the nearest adapt class."""
        if not situations:
            return np.zeros(0), []
        query = _unit(embed_counted(self.backend, [embedding_text(s) for s in situations], "frames embedded"))
        sims = query @ self.examples.vectors.T
        nearest = np.where(self._adapt, sims, -np.inf).argmax(axis=1)
        kinds = [self.examples.classes[k] for k in nearest]
        if self.weights is not None:
            return query @ self.weights[:-1] + self.weights[-1], kinds
        adapt = _top_mean(np.where(self._adapt, sims, -np.inf), self.top_k)
        keep = _top_mean(np.where(~self._adapt, sims, -np.inf), self.top_k)
        return adapt - keep, kinds

    def assess(self, situation: Situation) -> MonitorDecision:
        start = time.perf_counter()
        try:
            margins, kinds = self.scores([situation])
        except UserError as exc:
            return MonitorDecision(False, None, time.perf_counter() - start, "", f"embedding failed: {exc}")
        margin = float(margins[0])
        adapt = margin > self.threshold
        raw = f"margin={margin:.4f} threshold={self.threshold:.4f} nearest={kinds[0]}"
        return MonitorDecision(adapt, kinds[0] if adapt else None, time.perf_counter() - start, raw)  # type: ignore[arg-type]

    def calibrate(self, situations: Sequence[Situation], classes: Sequence[str]) -> float:
        """The threshold with the best balanced accuracy (adapt vs none) on labelled situations;
        sets and returns it."""
        margins, _ = self.scores(situations)
        self.threshold = best_threshold(margins, [c != "none" for c in classes])
        return self.threshold

    # -------------------------------------------------------------- files

    def save(self, folder: str | Path) -> Path:
        """``examples.npy`` (unit embeddings) and ``monitor.json`` (threshold, model, view, labels)."""
        out = Path(folder)
        out.mkdir(parents=True, exist_ok=True)
        np.save(out / "examples.npy", self.examples.vectors)
        if self.weights is not None:
            np.save(out / "classifier.npy", self.weights)
        meta = {
            "classifier": self.classifier,
            "kind": "embedding",
            "threshold": self.threshold,
            "model": self.model_id,
            "view_version": self.view_version,
            "top_k": self.top_k,
            "classes": list(self.examples.classes),
            "ids": list(self.examples.ids),
            "dim": int(self.examples.vectors.shape[1]),
            "train_layouts": None if self.train_layouts is None else list(self.train_layouts),
        }
        (out / "monitor.json").write_text(json.dumps(meta, indent=1))
        if self.train_layouts is not None:
            write_provenance(out, Provenance({"train": tuple(self.train_layouts)}, frames=tuple(self.examples.ids)))
        return out

    @classmethod
    def load(
        cls, folder: str | Path, backend: ModelBackend | Mapping[str, Any] | str | None = None
    ) -> EmbeddingMonitor:
        try:
            classifier = json.loads((Path(folder) / "monitor.json").read_text()).get("classifier", "nearest")
        except (OSError, ValueError) as exc:
            raise UserError(f"monitor.path: {folder}: cannot read a saved embedding monitor ({exc})") from None
        return cls(backend, path=str(folder), classifier=classifier)


def _stored_layouts(folder: Path) -> tuple[str, ...] | None:
    layouts = json.loads((folder / "monitor.json").read_text()).get("train_layouts")
    return None if layouts is None else tuple(layouts)


def _top_mean(sims: np.ndarray, k: int) -> np.ndarray:
    """Per row, the mean of the ``k`` largest finite similarities (k=1: the paper's maximum)."""
    k = max(1, min(k, int(np.isfinite(sims[0]).sum()) if len(sims) else 1))
    return np.sort(sims, axis=1)[:, -k:].mean(axis=1)


def _read(folder: Path, model_id: str, top_k: int, classifier: str) -> tuple[ExampleSet, float, int, np.ndarray | None]:
    try:
        meta = json.loads((folder / "monitor.json").read_text())
        vectors = np.load(folder / "examples.npy", allow_pickle=False)  # never unpickle a user file
        weights = (
            np.load(folder / "classifier.npy", allow_pickle=False) if meta.get("classifier") == "logistic" else None
        )
    except (OSError, ValueError) as exc:
        raise UserError(f"monitor.path: {folder}: cannot read a saved embedding monitor ({exc})") from None
    if meta.get("classifier", "nearest") != classifier:
        raise UserError(
            f"monitor.path: {folder} holds a {meta.get('classifier', 'nearest')!r} monitor, not {classifier!r}"
        )
    if meta.get("view_version") != VIEW_VERSION:
        raise UserError(
            f"monitor.path: {folder} was embedded from view {meta.get('view_version')!r}, not {VIEW_VERSION!r}"
        )
    if meta.get("model") != model_id:
        raise UserError(f"monitor.path: {folder} was embedded with {meta.get('model')!r}, this backend is {model_id!r}")
    examples = ExampleSet(vectors.astype(np.float32), tuple(meta["classes"]), tuple(meta.get("ids", ())))
    stored_k = int(meta.get("top_k", 1))
    if stored_k != top_k and top_k != 1:
        raise UserError(f"monitor.path: {folder} was calibrated with top_k={stored_k}, not {top_k}")
    return examples, float(meta["threshold"]), stored_k, weights


def fit_logistic(
    vectors: np.ndarray, positive: np.ndarray, *, l2: float = 1e-4, steps: int = 4000, rate: float = 0.5
) -> np.ndarray:
    """A class-balanced L2 logistic regression (adapt vs no-adapt) on the example embeddings by
    full-batch gradient descent; returns ``[w..., b]``. Deterministic, numpy only, and the same
    one matrix product per decision as the nearest-example rule."""
    x = np.asarray(vectors, dtype=np.float64)
    y = np.asarray(positive, dtype=np.float64)
    weight = np.where(y > 0, 0.5 / max(y.mean(), 1e-9), 0.5 / max(1 - y.mean(), 1e-9))
    w, b = np.zeros(x.shape[1]), 0.0
    for _ in range(steps):
        p = 1 / (1 + np.exp(-(x @ w + b)))
        g = (p - y) * weight
        w -= rate * (x.T @ g / len(y) + l2 * w)
        b -= rate * float(g.mean())
    return np.concatenate([w, [b]]).astype(np.float32)


def best_threshold(margins: np.ndarray, positive: Sequence[bool]) -> float:
    """The cut (``adapt`` when margin > cut) maximising balanced accuracy; midpoints between
    sorted margins are tried, ties go to the smaller cut."""
    pos = np.asarray(positive, dtype=bool)
    values = np.sort(np.unique(np.asarray(margins, dtype=float)))
    if values.size == 0 or pos.all() or not pos.any():
        return 0.0
    cuts = np.concatenate([[values[0] - 1e-6], (values[:-1] + values[1:]) / 2, [values[-1] + 1e-6]])
    best, best_cut = -1.0, 0.0
    for cut in cuts:
        pred = margins > cut
        score = (pred[pos].mean() + (~pred[~pos]).mean()) / 2
        if score > best + 1e-12:
            best, best_cut = float(score), float(cut)
    return best_cut


__all__ = [
    "CLASSES",
    "CLASSIFIERS",
    "VIEW_VERSION",
    "EmbeddingMonitor",
    "ExampleSet",
    "best_threshold",
    "embedding_text",
    "generated_situations",
    "truth_class",
]
