"""The speed-accuracy trade-off of MonTA's monitor, measured: SR_m and frequency per monitor kind
(``scripts/bench_monitor.py``) against MonTA's real-time score with that monitor
(``overcooked-pz sweep configs/monitor_tradeoff.yaml``), as a table and one figure.

The score is the mean over the sweep's episodes (held-out layouts, real-time clock with measured
latencies) with its standard deviation and n; the in-loop monitor latency is the episodes' own
median (``latency.p0.monitor``), beside the bench's cold median.

    python scripts/monitor_tradeoff.py [--bench runs/bench_monitor.json ...] [--results runs/monitor_tradeoff/results.jsonl]
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
from collections import defaultdict
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any


def load_bench(paths: Sequence[str]) -> dict[str, Any]:
    """Monitor name -> the synthetic set's numbers (later files win)."""
    out: dict[str, Any] = {}
    for path in paths:
        if Path(path).is_file():
            for name, sets in json.loads(Path(path).read_text())["monitors"].items():
                if "synthetic" in sets:
                    out[name] = sets["synthetic"]
    return out


def load_scores(path: str) -> dict[str, dict[str, Any]]:
    """Team -> score mean, sd, n and the median in-loop monitor latency over its episodes."""
    groups: dict[str, list[Mapping[str, Any]]] = defaultdict(list)
    for line in Path(path).read_text().splitlines():
        if line.strip():
            rec = json.loads(line)
            groups[rec["team"]].append(rec)
    out = {}
    for team, recs in groups.items():
        scores = [float(r["score"]) for r in recs]
        loop = [r["latency"]["p0.monitor"]["p50"] for r in recs if r.get("latency", {}).get("p0.monitor", {}).get("n")]
        out[team] = {
            "score": statistics.fmean(scores),
            "sd": statistics.stdev(scores) if len(scores) > 1 else 0.0,
            "n": len(scores),
            "loop_ms": 1000 * statistics.median(loop) if loop else None,
        }
    return out


def table(bench: Mapping[str, Any], scores: Mapping[str, Mapping[str, Any]]) -> list[dict[str, Any]]:
    rows = []
    for team, s in scores.items():
        b = bench.get(team, {})
        rows.append({"monitor": team, **s, "SR": b.get("SR"), "SR_ci": b.get("SR_ci"), "Hz": b.get("Hz_median")})
    return sorted(rows, key=lambda r: -r["score"])


def plot(rows: Sequence[Mapping[str, Any]], path: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    for r in rows:
        if r["SR"] is None:
            continue
        left.errorbar(100 * r["SR"], r["score"], yerr=r["sd"], fmt="o", capsize=3)
        left.annotate(r["monitor"], (100 * r["SR"], r["score"]), fontsize=8, xytext=(4, 4), textcoords="offset points")
        if r["Hz"] and math.isfinite(r["Hz"]):
            right.errorbar(r["Hz"], r["score"], yerr=r["sd"], fmt="o", capsize=3)
            right.annotate(r["monitor"], (r["Hz"], r["score"]), fontsize=8, xytext=(4, 4), textcoords="offset points")
    left.set_xlabel("SR_m on held-out frames (%)")
    right.set_xlabel("monitor frequency, cold median (Hz, log)")
    right.set_xscale("log")
    for ax in (left, right):
        ax.set_ylabel("MonTA score, real time (mean ± sd)")
        ax.grid(alpha=0.3)
    fig.suptitle("Monitor speed and accuracy vs MonTA's real-time score (held-out kitchens)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    return path


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", nargs="+", default=["runs/bench_monitor.json"])
    parser.add_argument("--results", default="runs/monitor_tradeoff/results.jsonl")
    parser.add_argument("--plot", default="runs/monitor_tradeoff.png")
    args = parser.parse_args(argv)
    if not Path(args.results).is_file():
        print(f"--results: {args.results} not found (run: overcooked-pz sweep configs/monitor_tradeoff.yaml)", file=sys.stderr)
        return 2
    rows = table(load_bench(args.bench), load_scores(args.results))
    print("| monitor | SR_m held-out [95% CI] | Hz (cold median) | in-loop latency | score (mean ± sd, n) |")
    print("|---|---:|---:|---:|---:|")
    for r in rows:
        sr = "-" if r["SR"] is None else f"{100 * r['SR']:.0f}% [{100 * r['SR_ci'][0]:.0f}, {100 * r['SR_ci'][1]:.0f}]"
        hz = "-" if r["Hz"] is None else (f"{r['Hz']:.1f}" if r["Hz"] < 100 else f"{r['Hz']:,.0f}")
        loop = "-" if r["loop_ms"] is None else f"{r['loop_ms']:.2f} ms"
        print(f"| {r['monitor']} | {sr} | {hz} | {loop} | {r['score']:.1f} ± {r['sd']:.1f} ({r['n']}) |")
    print(f"wrote {plot(rows, Path(args.plot))}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
