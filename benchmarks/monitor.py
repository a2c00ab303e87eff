"""Every monitor kind side by side: SR_m (balanced, with n, 95% interval and per-class recall) and
frequency, on kitchens no monitor learned from.

Sets: ``synthetic`` (generated, oracle-balanced frames on the held-out layouts monta_18/24, the
same generator and layouts as ``configs/modules_minilm.yaml``'s ``generated_test``, 420 frames by
default for tighter intervals) and ``live`` (harvested frames
under ``scenarios/live/`` on layouts outside every monitor's training and validation kitchens,
when that folder exists). Truth is the oracle, recomputed per frame.

Frequency is 1 / the median wall time of one ``assess`` call *including building its input from
the state*: every call gets a fresh :class:`Situation` (its greedy plans not yet computed) and the
planner's BFS caches are emptied first, so no call reuses another's work; 1 torch thread, model
result caches off. Slow monitors (language models) run on a class-balanced subset of ``--slow-frames`` frames of
each set, which their n shows.

    python -m benchmarks monitor [--kinds features,embedding_head,...] [--slow-frames 60] [--json runs/bench_monitor.json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from overcooked_pz.adaptation.evaluate.metrics import (
    CLASSES,
    MONITOR_HZ,
    cold_situation,
    monitor_class,
    monitor_summary,
)
from overcooked_pz.adaptation.frame import Frame, Situation, load_frames
from overcooked_pz.adaptation.interfaces import make_module
from overcooked_pz.adaptation.labels import oracle

TARGET_HZ = 20.0
"""The issue's frequency target for the default monitor (the paper's is 7 Hz: ``MONITOR_HZ``)."""
MINILM = {"kind": "embedding", "model": "all-minilm-l6-v2", "threads": 1, "use_cache": False}
SMOL = {"kind": "local", "model": "smollm2-135m", "threads": 1, "use_cache": False}
LIVE = Path("scenarios/live")

MONITORS: dict[str, tuple[dict[str, Any], bool]] = {
    # name: (monitor spec, slow)
    "oracle": ({"kind": "oracle"}, False),
    "never": ({"kind": "never"}, False),
    "default": ({"kind": "combined"}, False),
    "features": (
        {"kind": "monta.monitors.feature_monitor:FeatureMonitor", "path": "runs/monitors/features_n1400_s0.json",
         "build": {"n": 1400, "val": 300, "seed": 0}},
        False,
    ),
    "features-no-flags": (
        {"kind": "monta.monitors.feature_monitor:FeatureMonitor", "path": "runs/monitors/features_noflags_n1400_s0.json",
         "build": {"n": 1400, "val": 300, "seed": 0}, "exclude": ["conflict", "collision"]},
        False,
    ),
    "minilm-nearest": (
        {"kind": "embedding", "backend": MINILM, "path": "runs/monitors/minilm_n420_s0", "build": {"n": 420, "seed": 0}},
        False,
    ),
    "minilm-logistic": (
        {"kind": "embedding", "backend": MINILM, "path": "runs/monitors/minilm_logistic_n2000_s0",
         "build": {"n": 2000, "seed": 0}, "classifier": "logistic"},
        False,
    ),
    "minilm-head": (
        {"kind": "monta.monitors.embedding_head:EmbeddingHeadMonitor", "backend": MINILM,
         "path": "runs/monitors/minilm_head_n1400_s0.json", "build": {"n": 1400, "val": 300, "seed": 0}},
        False,
    ),
    "smollm2-prompted": ({"kind": "prompted", "backend": SMOL}, True),
    "smollm2-lora": ({"kind": "lora", "adapter": "runs/monitor_lora_cpu", "threads": 1}, True),
}
"""The kinds compared (the feature and head monitors train on first use and are saved)."""


def fresh(situation: Situation) -> Situation:
    """The same moment, nothing computed yet, the planner's caches emptied (:func:`cold_situation`)."""
    return cold_situation(situation)


def rows_for(monitor: Any, frames: Sequence[Frame]) -> list[dict[str, Any]]:
    """Per frame: oracle class, predicted class, wall time of one cold ``assess`` call."""
    rows = []
    for frame in frames:
        truth = oracle.assess(frame.situation) or "none"
        situation = fresh(frame.situation)
        start = time.perf_counter()
        decision = monitor.assess(situation)
        latency = time.perf_counter() - start
        pred = monitor_class(decision)
        rows.append(
            {"id": frame.id, "layout": frame.layout_name, "truth": truth, "pred": pred, "ok": truth == pred,
             "latency_s": latency}
        )
    return rows


def balanced_subset(frames: Sequence[Frame], k: int) -> list[Frame]:
    """At most ``k`` frames, as many of each oracle class as the set allows (first come first)."""
    per = max(1, k // len(CLASSES))
    counts: dict[str, int] = {}
    out = []
    for frame in frames:
        c = oracle.assess(frame.situation) or "none"
        if counts.get(c, 0) < per:
            counts[c] = counts.get(c, 0) + 1
            out.append(frame)
    return out


def synthetic_set(n: int, seed: int) -> list[Frame]:
    from overcooked_pz.adaptation.evaluate.config import HELD_OUT_LAYOUTS
    from overcooked_pz.adaptation.frame import frame_from_dict
    from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate

    config = GenerateConfig(n=n, seed=seed, split=(1.0, 0.0, 0.0), layouts=HELD_OUT_LAYOUTS)
    return [frame_from_dict(d, d["id"]) for d in generate(config).frames["train"]]


def live_set(folder: Path) -> list[Frame]:
    """Harvested frames (every split of the folder) on the held-out layouts or on layouts outside
    the low-fluency benchmark set, which is where every learned monitor here trains and
    calibrates (the paper's embedding monitors on the seed-0 generator split, including
    monta_19/27); empty when there is no folder."""
    from overcooked_pz.adaptation.evaluate.config import HELD_OUT_LAYOUTS
    from overcooked_pz.adaptation.sets.generate import low_fluency_layouts

    if not folder.is_dir():
        return []
    learned_on = set(low_fluency_layouts()) - set(HELD_OUT_LAYOUTS)
    frames = [f for sub in sorted(p for p in folder.iterdir() if p.is_dir()) for f in load_frames(sub)]
    return [f for f in frames if f.layout_name not in learned_on]


def _pct(value: float | None) -> str:
    return "   -" if value is None else f"{100 * value:4.0f}"


def line(name: str, set_name: str, summary: Mapping[str, Any], latencies: Sequence[float]) -> str:
    ci = summary.get("SR_ci") or (None, None)
    recall = summary["class_recall"]
    per_class = " ".join(f"{c}={_pct(recall[c]['rate'])}%/{recall[c]['n']:<3d}" for c in CLASSES)
    med = statistics.median(latencies)
    hz = 1 / med if med > 0 else float("inf")
    return (
        f"{name:18s} {set_name:9s} SR_m {_pct(summary['SR'])}% [{_pct(ci[0])},{_pct(ci[1])}] n={summary['SR_n']:<4d}"
        f" {per_class}  {hz:8.1f} Hz  (median {med * 1000:7.2f} ms)"
    )


def run(names: Sequence[str], sets: Mapping[str, list[Frame]], slow_frames: int, say: Callable[[str], None]) -> dict:
    results: dict[str, Any] = {}
    for name in names:
        spec, slow = MONITORS[name]
        started = time.perf_counter()
        try:
            monitor = make_module("monitor", spec)
        except Exception as exc:  # a missing adapter or model: one line, the others still run
            say(f"{name:18s} skipped: {exc}")
            continue
        say(f"{name:18s} ready in {time.perf_counter() - started:.1f} s")
        for set_name, frames in sets.items():
            chosen = balanced_subset(frames, slow_frames) if slow else frames
            if not chosen:
                continue
            monitor.assess(fresh(chosen[0].situation))  # warm-up (lazy model loads), not timed
            rows = rows_for(monitor, chosen)
            summary = monitor_summary(rows)
            latencies = [r["latency_s"] for r in rows]
            say(line(name, set_name, summary, latencies))
            keep = {k: v for k, v in summary.items() if k != "frames"}
            keep["Hz_median"] = 1 / statistics.median(latencies)
            results.setdefault(name, {})[set_name] = keep
    return results


def ratio_lines(results: Mapping[str, Any], baseline: str = "features") -> list[str]:
    """Each monitor's SR_m and frequency beside the feature monitor's, measured in this run (the
    first monitor run stands in when the feature monitor did not run)."""
    if not results:
        return []
    base = baseline if baseline in results else next(iter(results))
    lines = [f"beside {base} (same run): SR_m difference in points, frequency ratio"]
    for set_name, ref in results[base].items():
        for name, by_set in results.items():
            row = by_set.get(set_name)
            if name != base and row is not None and row["SR"] is not None and ref["SR"] is not None:
                lines.append(
                    f"  {name:18s} {set_name:9s} SR_m {100 * (row['SR'] - ref['SR']):+5.1f}"
                    f"  {row['Hz_median'] / ref['Hz_median']:8.3f}x Hz"
                )
    return lines


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kinds", default=",".join(MONITORS), help=f"comma list of {', '.join(MONITORS)}")
    parser.add_argument("--n", type=int, default=420, help="synthetic held-out frames (balanced by label type)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--slow-frames", type=int, default=60, help="frames per set for language-model monitors")
    parser.add_argument("--live", default=str(LIVE), help="harvested live frames folder")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--sets", default="synthetic,live", help="which sets: synthetic, live")
    parser.add_argument("--json", default="runs/bench_monitor.json", help="where the numbers go")
    args = parser.parse_args(argv)
    names = [k.strip() for k in args.kinds.split(",") if k.strip()]
    unknown = [k for k in names if k not in MONITORS]
    if unknown:
        print(f"--kinds: unknown {unknown} (known: {', '.join(MONITORS)})", file=sys.stderr)
        return 2
    import torch

    torch.set_num_threads(args.threads)
    wanted = {k.strip() for k in args.sets.split(",")}
    sets = {
        "synthetic": synthetic_set(args.n, args.seed) if "synthetic" in wanted else [],
        "live": live_set(Path(args.live)) if "live" in wanted else [],
    }
    print(
        f"sets: synthetic {len(sets['synthetic'])} frames (held-out layouts), live {len(sets['live'])} frames"
        f"{'' if sets['live'] else f' (no {args.live} folder or no frame off the training layouts)'}; "
        f"targets {TARGET_HZ:g} Hz (default monitor), {MONITOR_HZ:g} Hz (paper); chance SR_m 33%",
        flush=True,
    )
    results = run(names, sets, args.slow_frames, lambda s: print(s, flush=True))
    print("\n".join(ratio_lines(results)))
    out = Path(args.json)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"sets": {k: len(v) for k, v in sets.items()}, "monitors": results}, indent=1))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
