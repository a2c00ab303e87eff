"""How fast MonTA's modules are on this machine: monitor frequency and adapter latency.

Measures, on held-out generated frames (seed-0 test layouts) with 1 torch thread and no result
cache (every call computes):

* the MiniLM embedding monitor (examples from the saved monitor, or built from the seed-0 train
  split on first use) in Hz, against the 7 Hz target;
* the SmolLM2 prompted monitor (two scored yes/no prompts at most) in Hz;
* the SmolLM2 subtask and path adapters' latency (s) on subtask- and path-conflict frames.

    python scripts/bench_monitor.py [--frames 20] [--threads 1] [--monitor-dir runs/monitors/minilm_n420_s0]
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable, Sequence
from typing import Any

from overcooked_pz.scenarios import oracle
from overcooked_pz.scenarios.frame import Situation
from overcooked_pz.scenarios.metrics import MONITOR_HZ

TARGET_MONITOR_HZ = MONITOR_HZ


def held_out(n: int) -> list[Situation]:
    from monta.monitors.embedding import generated_situations

    return [s for _, s in generated_situations(140, 0, "test")][:n] + [
        s for _, s in generated_situations(140, 1, "test")
    ][: max(0, n - 21)]


def timed(fn: Callable[[Situation], Any], items: Sequence[Situation]) -> list[float]:
    out = []
    for s in items:
        start = time.perf_counter()
        fn(s)
        out.append(time.perf_counter() - start)
    return out


def report(name: str, latencies: list[float], hz_target: float | None = None) -> None:
    med = statistics.median(latencies)
    mean = statistics.fmean(latencies)
    p90 = sorted(latencies)[int(0.9 * (len(latencies) - 1))]
    line = f"{name:34s} n={len(latencies):3d}  median {med * 1000:7.1f} ms  mean {mean * 1000:7.1f} ms  p90 {p90 * 1000:7.1f} ms"
    line += f"  -> {1 / med:6.2f} Hz (median)"
    if hz_target is not None:
        line += f"  [{'meets' if 1 / med >= hz_target else 'below'} {hz_target:g} Hz]"
    print(line, flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=20)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--monitor-dir", default="runs/monitors/minilm_n420_s0")
    parser.add_argument("--skip-smollm2", action="store_true")
    args = parser.parse_args()

    from monta.adapters import LLMPathAdapter, LLMSubtaskAdapter
    from monta.backends import make_backend
    from monta.monitors.embedding import EmbeddingMonitor
    from monta.monitors.prompted import PromptedMonitor

    frames = held_out(args.frames)
    labels = [oracle.label(s, with_cbs=False) for s in frames]
    print(f"{len(frames)} held-out frames; torch threads {args.threads}; no result cache", flush=True)

    start = time.perf_counter()
    emb = make_backend({"kind": "embedding", "threads": args.threads, "use_cache": False})
    monitor = EmbeddingMonitor(emb, path=args.monitor_dir, build={"n": 420, "seed": 0})
    print(f"MiniLM monitor ready in {time.perf_counter() - start:.1f} s ({len(monitor.examples.classes)} examples)")
    monitor.assess(frames[0])
    report("embedding monitor (MiniLM)", timed(monitor.assess, frames), TARGET_MONITOR_HZ)
    if args.skip_smollm2:
        return

    start = time.perf_counter()
    smol = make_backend({"kind": "local", "model": "smollm2-135m", "threads": args.threads, "use_cache": False})
    print(f"SmolLM2 loaded in {time.perf_counter() - start:.1f} s", flush=True)
    prompted = PromptedMonitor(smol)
    prompted.assess(frames[0])
    report("prompted monitor (SmolLM2, 2 prompts)", timed(prompted.assess, frames), TARGET_MONITOR_HZ)
    one = PromptedMonitor(smol, levels=("subtask",))
    report("prompted monitor (SmolLM2, 1 prompt)", timed(one.assess, frames), TARGET_MONITOR_HZ)
    sub = [s for s, lb in zip(frames, labels) if lb.conflict == "subtask"] or frames
    path = [s for s, lb in zip(frames, labels) if lb.conflict == "path"] or frames
    report("subtask adapter (SmolLM2)", timed(LLMSubtaskAdapter(smol).propose, sub), 0.5)
    report("path adapter (SmolLM2)", timed(LLMPathAdapter(smol).propose, path), 0.5)


if __name__ == "__main__":
    main()
