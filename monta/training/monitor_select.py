"""Choose, train and ship MonTA's default monitor on kitchens generated from training seeds.

Kitchens: :data:`TRAIN_KITCHENS` and :data:`VALIDATION_KITCHENS` are groups of the generator
(:func:`~overcooked_pz.harness.fresh.draw_kitchens`, the sweep's ``layouts.generate``), drawn from
seeds no evaluation uses; a kitchen that is a twin (up to mirroring) of a shipped kitchen or of a
kitchen of the other group is refused, so training, validation and every shipped evaluation
kitchen (the benchmark's, the classic ones of the human games) are disjoint by kitchen, hence no
training frame can be an evaluation frame. The kitchens evaluated at evaluation time
(``configs/modules_fresh.yaml``) are checked against the shipped monitor's provenance there.

Frames: oracle-labelled, balanced by label type (:mod:`overcooked_pz.adaptation.sets.generate`).
Candidates (:data:`CANDIDATES`): the planner's signals without the two defining flags into a linear
or an MLP head, the same beside the MiniLM embedding, the MiniLM embedding alone with the MLP head,
and the paper's rule (MiniLM + logistic, reported beside, not shipped: it is ``paper_overall``'s row).
Each head is fitted on the training frames and calibrated (per-class logit offsets) on the
validation frames.

The rule (:func:`choose`): among candidates whose median wall time of one cold call on the
validation frames is at most 1/20 s (>= 20 Hz, one core, one torch thread), the highest SR_m on the
validation frames; SR_m equal to 0.1 point goes to the faster. Nothing of the evaluation kitchens
is read. Embeddings of the training and validation frames are cached (``runs/monitors/cache``);
every latency is a real call on a cold situation, never a cache hit.

    python -m monta.training.monitor_select [--n 2000] [--embed-n 600] [--out DIR]
"""

from __future__ import annotations

import argparse
import hashlib
import json
import statistics
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from monta.features.situation import check_groups, feature_matrix, situation_features
from monta.monitors.classifier import SoftmaxClassifier, fit_softmax
from monta.monitors.combined import DEFINING_GROUPS, SHIPPED, CombinedMonitor, save_model
from overcooked_pz.adaptation.evaluate.metrics import cold_situation, monitor_summary
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.errors import UserError
from overcooked_pz.harness.heldout import Provenance, write_provenance

TRAIN_KITCHENS: tuple[Mapping[str, Any], ...] = (
    {"seed": 40001, "count": 10, "fluency": "0:0.5", "size": [9, 7], "prefix": "train_a"},
    {"seed": 40002, "count": 8, "fluency": "0:0.5", "size": [8, 6], "prefix": "train_b"},
    {"seed": 40003, "count": 8, "fluency": "0:0.5", "size": [10, 7], "prefix": "train_c"},
    {"seed": 40004, "count": 6, "fluency": "0:0.5", "size": [7, 6], "prefix": "train_d"},
)
VALIDATION_KITCHENS: tuple[Mapping[str, Any], ...] = (
    {"seed": 50001, "count": 4, "fluency": "0:0.5", "size": [9, 7], "prefix": "val_a"},
    {"seed": 50002, "count": 2, "fluency": "0:0.5", "size": [8, 6], "prefix": "val_b"},
)
"""Generator groups (seed, count, fluency band, size, prefix) of the two learning splits."""
TARGET_HZ = 20.0
TIE = 0.001
"""SR_m differences up to this (0.1 point) are ties, broken by speed."""
MINILM: Mapping[str, Any] = {"kind": "embedding", "model": "all-minilm-l6-v2", "threads": 1, "use_cache": False}
NO_FLAGS = check_groups(DEFINING_GROUPS)
PROBE_N = 24
"""Training frames a language-model candidate's stand-in head is fitted on, to time it first."""


WITH_RELATIONS = (*NO_FLAGS, "meeting")


@dataclass(frozen=True)
class Candidate:
    """One monitor the rule may pick: which feature groups, whether the MiniLM embedding too,
    which head, whether it can ship."""

    name: str
    groups: tuple[str, ...]
    embedding: bool
    hidden: int
    ships: bool = True
    logistic: bool = False


CANDIDATES = (
    Candidate("features-linear", NO_FLAGS, False, 0),
    Candidate("features-mlp", NO_FLAGS, False, 64),
    Candidate("relations-linear", WITH_RELATIONS, False, 0),
    Candidate("relations-mlp", WITH_RELATIONS, False, 64),
    Candidate("combined-mlp", WITH_RELATIONS, True, 64),
    Candidate("minilm-mlp", (), True, 64),
    Candidate("paper-rule", (), True, 0, ships=False, logistic=True),
)
"""``features``: the planner's signals without the defining flags; ``relations``: plus how the
two paths meet and the targeted pots' fill (:data:`~monta.features.situation.RELATION_GROUPS`);
``combined``: plus the MiniLM embedding; ``paper-rule``: MiniLM + logistic (paper_overall's)."""


@dataclass(frozen=True)
class Split:
    """One learning split's kitchens (files) and labelled frames."""

    kitchens: tuple[str, ...]
    situations: tuple[Situation, ...]
    ids: tuple[str, ...]

    @property
    def truth(self) -> list[str]:
        from overcooked_pz.adaptation.labels import oracle

        return [oracle.assess(s) or "none" for s in self.situations]


def draw_kitchens_for(out: Path) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """Training and validation kitchen files under ``out/kitchens``, disjoint from every shipped
    kitchen and from each other (up to mirroring)."""
    from monta.training.kitchens import draw_training_kitchens

    drawn = draw_training_kitchens({"train": TRAIN_KITCHENS, "val": VALIDATION_KITCHENS}, out / "kitchens",
                                   where="TRAIN_KITCHENS/VALIDATION_KITCHENS")
    return tuple(drawn["train"]), tuple(drawn["val"])


def labelled(kitchens: Sequence[str], n: int, seed: int, stream: TextIO | None, split: str = "train") -> Split:
    """``n`` balanced oracle-labelled frames on ``kitchens`` (ids ``SPLIT:FRAME``)."""
    from overcooked_pz.adaptation.frame import frame_from_dict
    from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate

    data = generate(GenerateConfig(n=n, seed=seed, split=(1.0, 0.0, 0.0), layouts=tuple(kitchens)), stream).frames
    frames = [frame_from_dict(d, d["id"]) for d in data["train"]]
    return Split(tuple(kitchens), tuple(f.situation for f in frames), tuple(f"{split}:{f.id}" for f in frames))


def cached_embeddings(backend: Any, situations: Sequence[Situation], cache: Path, what: str) -> np.ndarray:
    """Unit MiniLM vectors of the situations' texts, from ``cache`` when it holds exactly these
    texts (their SHA-1s), else embedded (counted) and saved there. Used for fitting and scoring
    only: latencies are measured on real calls."""
    from monta.monitors.embedding import _unit, embed_counted, embedding_text

    texts = [embedding_text(s) for s in situations]
    keys = np.array([hashlib.sha1(t.encode()).hexdigest() for t in texts])
    if cache.is_file():
        with np.load(cache, allow_pickle=False) as saved:  # never unpickle a file
            if saved["keys"].shape == keys.shape and bool((saved["keys"] == keys).all()):
                return saved["vectors"]
    vectors = _unit(embed_counted(backend, texts, what)).astype(np.float32)
    cache.parent.mkdir(parents=True, exist_ok=True)
    partial = cache.with_name(cache.stem + ".partial.npz")
    np.savez(partial, keys=keys, vectors=vectors)
    partial.replace(cache)
    return vectors


def inputs(c: Candidate, features: np.ndarray, vectors: np.ndarray | None, sizes: Mapping[str, int]) -> np.ndarray:
    """The candidate's columns of the all-groups feature matrix (:data:`WITH_RELATIONS` order,
    ``sizes``: each group's width), then the embedding when it reads one."""
    starts = np.cumsum([0, *(sizes[g] for g in WITH_RELATIONS)])
    cols = [i for g, a, b in zip(WITH_RELATIONS, starts, starts[1:]) if g in c.groups for i in range(a, b)]
    parts = [features[:, np.array(cols, dtype=int)]]
    if c.embedding and vectors is not None:
        parts.append(vectors)
    return np.concatenate(parts, axis=1)


def fit(c: Candidate, x: np.ndarray, y: Sequence[str], xv: np.ndarray, yv: Sequence[str], seed: int) -> SoftmaxClassifier:
    """The candidate's head fitted on the training rows and calibrated on the validation rows."""
    return fit_softmax(x, y, hidden=c.hidden, seed=seed, meta={"candidate": c.name}).calibrated(xv, yv)


def monitor_for(c: Candidate, model: SoftmaxClassifier, backend: Any, x_train: np.ndarray, y_train: Sequence[str]) -> Any:
    """The candidate as a real monitor (what a game calls), for its latency."""
    if c.logistic:
        from monta.monitors.embedding import EmbeddingMonitor, ExampleSet

        return EmbeddingMonitor(backend, examples=ExampleSet(x_train, tuple(y_train)), classifier="logistic")
    monitor = CombinedMonitor(model=model, groups=c.groups, embedding=False)
    monitor.backend = backend if c.embedding else None
    return monitor


def paper_rule(monitor: Any, x: np.ndarray, y: Sequence[str], xv: np.ndarray) -> list[str]:
    """The embedding monitor's own decision on cached vectors: adapt when the logistic margin is
    above its threshold, at the level of the nearest adapt example."""
    weights = monitor.weights
    margins = xv @ weights[:-1] + weights[-1]
    adapt = np.array([t != "none" for t in y])
    nearest = np.where(adapt, xv @ x.T, -np.inf).argmax(axis=1)
    return [y[j] if m > monitor.threshold else "none" for m, j in zip(margins, nearest)]


def latency(monitor: Any, situations: Sequence[Situation]) -> float:
    """Median wall seconds of one call on a cold situation (the planner's caches emptied)."""
    times = []
    monitor.assess(cold_situation(situations[0]))  # warm-up: lazy model loads, not timed
    for s in situations:
        cold = cold_situation(s)
        start = time.perf_counter()
        monitor.assess(cold)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def summary(truth: Sequence[str], pred: Sequence[str]) -> dict[str, Any]:
    """SR_m with its interval and per-class recall (the evaluation's own summary)."""
    rows = [{"truth": t, "pred": p, "ok": t == p, "latency_s": 0.0} for t, p in zip(truth, pred)]
    out = monitor_summary(rows)
    return {
        "SR": out["SR"],
        "SR_ci": out["SR_ci"],
        "n": out["n"],
        "recall": {c: out["class_recall"][c]["rate"] for c in out["class_recall"]},
    }


def choose(rows: Sequence[Mapping[str, Any]], target_hz: float = TARGET_HZ) -> Mapping[str, Any]:
    """The rule: among shippable rows at >= ``target_hz`` median, the highest validation SR_m;
    SR_m within :data:`TIE` goes to the faster."""
    eligible = [r for r in rows if r["ships"] and r["hz_median"] >= target_hz]
    if not eligible:
        raise UserError(f"monitor selection: no candidate reaches {target_hz:g} Hz median on the validation frames")
    best = max(r["SR"] for r in eligible)
    return max((r for r in eligible if r["SR"] >= best - TIE), key=lambda r: r["hz_median"])


def learning_curve(
    c: Candidate, x: np.ndarray, y: Sequence[str], xv: np.ndarray, yv: Sequence[str], seed: int, sizes: Sequence[int]
) -> list[dict[str, Any]]:
    """Validation SR_m of the chosen candidate trained on the first ``n`` training frames."""
    out = []
    for n in sizes:
        if len(set(y[:n])) < 2:
            continue
        model = fit(c, x[:n], y[:n], xv, yv, seed)
        out.append({**summary(yv, model.predict(xv)), "train_n": n})
    return out


def select(
    out: Path,
    n: int = 2000,
    val_n: int = 420,
    embed_n: int = 600,
    seed: int = 0,
    hz_frames: int = 40,
    slow_frames: int = 15,
    skip_slow: bool = True,
    cache: Path = Path("runs/monitors/cache"),
    names: Sequence[str] | None = None,
    stream: TextIO | None = None,
) -> dict[str, Any]:
    """Draw the kitchens, label frames, fit every candidate, pick one by :func:`choose`, write it
    to ``out`` (``monitor.json``, ``provenance.json``, ``kitchens/``, ``selection.json``)."""
    say: Callable[[str], None] = (lambda s: stream.write(s + "\n")) if stream else (lambda s: None)
    chosen_candidates = [c for c in CANDIDATES if names is None or c.name.split(" ")[0] in names]
    train_files, val_files = draw_kitchens_for(out)
    say(f"kitchens: {len(train_files)} training, {len(val_files)} validation -> {out / 'kitchens'}")
    train = labelled(train_files, n, seed, stream)
    val = labelled(val_files, val_n, seed + 1, stream, "val")
    y, yv = train.truth, val.truth
    feats, feats_v = feature_matrix(train.situations, WITH_RELATIONS), feature_matrix(val.situations, WITH_RELATIONS)
    sizes = {g: len(situation_features(train.situations[0], (g,))) for g in WITH_RELATIONS}
    backend = None
    if any(c.embedding for c in chosen_candidates):
        from monta.monitors.embedding import _backend

        backend = _backend(dict(MINILM))
    vectors: dict[str, np.ndarray] = {}

    def embedded(split: str, situations: Sequence[Situation]) -> np.ndarray:
        key = f"{split}_n{len(situations)}_s{seed}"
        if key not in vectors:
            vectors[key] = cached_embeddings(backend, situations, cache / f"{key}.npz", f"{split} texts")
        return vectors[key]

    rows, models = [], {}
    for c in chosen_candidates:
        k = min(embed_n, n) if c.embedding else n
        if c.embedding:  # speed first: the embedding's cost does not depend on the head
            k0 = min(PROBE_N, n)
            x0 = inputs(c, feats[:k0], embedded("probe", train.situations[:k0]), sizes)
            probe = fit_softmax(x0, y[:k0], hidden=c.hidden, seed=seed, steps=50)
            med = latency(monitor_for(c, probe, backend, x0, y[:k0]), val.situations[:slow_frames])
            if skip_slow and 1 / med < TARGET_HZ:
                rows.append({"name": c.name, "ships": c.ships, "train_n": None, "SR": None, "SR_ci": None, "n": 0,
                             "recall": None, "hz_median": 1 / med, "median_ms": 1000 * med, "hz_frames": slow_frames})
                say(f"{c.name:20s} {1 / med:9.1f} Hz median on {slow_frames} validation frames: below "
                    f"{TARGET_HZ:g} Hz, so the rule excludes it; not trained (--no-skip-slow trains it)")
                continue
        x = inputs(c, feats[:k], embedded("train", train.situations[:k]) if c.embedding else None, sizes)
        xv = inputs(c, feats_v, embedded("val", val.situations) if c.embedding else None, sizes)
        started = time.perf_counter()
        model = fit(c, x, y[:k], xv, yv, seed)
        monitor = monitor_for(c, model, backend, x, y[:k])
        pred = paper_rule(monitor, x, y[:k], xv) if c.logistic else model.predict(xv)
        fit_s = time.perf_counter() - started
        timing = val.situations[: slow_frames if c.embedding else hz_frames]
        med = latency(monitor, timing)
        row = {"name": c.name, "ships": c.ships, "train_n": k, **summary(yv, pred), "hz_median": 1 / med,
               "median_ms": 1000 * med, "fit_s": round(fit_s, 1), "hz_frames": len(timing)}
        rows.append(row)
        models[c.name] = (c, model, x, xv)
        say(f"{c.name:20s} val SR_m {100 * row['SR']:5.1f}% [{100 * row['SR_ci'][0]:.1f}, {100 * row['SR_ci'][1]:.1f}]"
            f" n={row['n']} (train {k})  {row['hz_median']:9.1f} Hz median")
    pick = choose(rows)
    c, model, x, xv = models[pick["name"]]
    say(f"chosen: {c.name} (the rule: highest validation SR_m at >= {TARGET_HZ:g} Hz median, ties by speed)")
    steps = [s for s in (50, 100, 200, 400, 800, 1600, 3200, 6400) if s < len(x)] + [len(x)]
    curve = learning_curve(c, x, y[: len(x)], xv, yv, seed, steps)
    for point in curve:
        say(f"  learning curve: train {point['train_n']:5d} -> val SR_m {100 * point['SR']:.1f}%")
    write_monitor(out, c, model, train, val, rows, curve, {"n": n, "val_n": val_n, "embed_n": embed_n, "seed": seed})
    say(f"wrote {out}")
    return {"rows": rows, "chosen": pick["name"], "curve": curve}


def write_monitor(
    out: Path,
    c: Candidate,
    model: SoftmaxClassifier,
    train: Split,
    val: Split,
    rows: Sequence[Mapping[str, Any]],
    curve: Sequence[Mapping[str, Any]],
    settings: Mapping[str, Any],
) -> None:
    """The chosen monitor's folder: model, provenance (kitchen files relative to it), the table."""
    save_model(out, model, c.groups, c.embedding)
    layouts = {
        split: tuple(str(Path(k).resolve().relative_to(out.resolve())) for k in part.kitchens)
        for split, part in (("train", train), ("val", val))
    }
    write_provenance(out, Provenance(layouts, frames=(*train.ids, *val.ids)))
    table = {
        "rule": f"highest validation SR_m among shippable candidates at >= {TARGET_HZ:g} Hz median (one core, "
        f"cold calls); SR_m within {100 * TIE:g} point: the faster",
        "chosen": c.name,
        "candidates": list(rows),
        "learning_curve": list(curve),
        "settings": dict(settings),
        "train_kitchens": [dict(g) for g in TRAIN_KITCHENS],
        "validation_kitchens": [dict(g) for g in VALIDATION_KITCHENS],
    }
    (out / "selection.json").write_text(json.dumps(table, indent=1))


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="runs/monitors/selected", help=f"where the chosen monitor goes (shipped: {SHIPPED})")
    parser.add_argument("--n", type=int, default=2000, help="training frames")
    parser.add_argument("--val-n", type=int, default=420, help="validation frames")
    parser.add_argument("--embed-n", type=int, default=600, help="training frames the MiniLM candidates embed")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--hz-frames", type=int, default=40, help="validation frames each candidate is timed on")
    parser.add_argument("--slow-frames", type=int, default=15, help="validation frames a MiniLM candidate is timed on")
    parser.add_argument(
        "--no-skip-slow", action="store_true", help="train and score candidates below 20 Hz too (embeds every frame)"
    )
    parser.add_argument("--candidates", default="", help="comma list of candidate names (default: all)")
    args = parser.parse_args(argv)
    names = [s.strip() for s in args.candidates.split(",") if s.strip()] or None
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:
        pass
    try:
        select(
            Path(args.out), args.n, args.val_n, args.embed_n, args.seed, args.hz_frames, args.slow_frames,
            not args.no_skip_slow, names=names, stream=sys.stderr,
        )
    except UserError as exc:
        print(f"monitor_select: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
