"""Latency of the free-text adapters (constrained decoding): L_sa and L_pa per call, real work.

Each call scores every well-formed answer of one held-out frame (:mod:`monta.free_text`) with the
result cache off; the variants are the base model without and with the reused KV cache of the
fixed instructions (the baseline and the ratio are measured in the same run), and the LoRA
adapters given with ``--subtask``/``--path`` (directories written by ``train-monitor``). Prints
the median wall time and the median CPU time of the calling thread: on a machine whose cores
other jobs share, the wall time includes waiting for a core, the CPU time is the work itself.

    python -m benchmarks adapters [--frames 12] [--subtask DIR] [--path DIR] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from monta.adapters import LLMPathAdapter, LLMSubtaskAdapter  # noqa: E402
from monta.backends import make_backend  # noqa: E402
from monta.training.adapter_data import heldout_frames  # noqa: E402
from overcooked_pz.scenarios import oracle  # noqa: E402

ADAPTERS = {"subtask": LLMSubtaskAdapter, "path": LLMPathAdapter}


def _time(adapter: Any, situations: list[Any]) -> dict[str, float]:
    walls, cpus = [], []
    adapter.propose(situations[0])  # warm-up (the first call also makes the prefix cache)
    for s in situations:
        wall, cpu = time.perf_counter(), time.thread_time()
        adapter.propose(s)
        walls.append(time.perf_counter() - wall)
        cpus.append(time.thread_time() - cpu)
    return {"wall_s": statistics.median(walls), "cpu_s": statistics.median(cpus), "n": len(walls)}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/modules_free_tuned.yaml", help="eval config (held-out frames)")
    parser.add_argument("--frames", type=int, default=12, help="frames per task")
    parser.add_argument("--subtask", help="a tuned free-text subtask adapter directory")
    parser.add_argument("--path", help="a tuned free-text path adapter directory")
    parser.add_argument("--json", help="write the results here")
    args = parser.parse_args(argv)
    frames, _ = heldout_frames(args.config)
    base = make_backend({"kind": "local", "model": "smollm2-135m", "threads": 1, "use_cache": False})
    results: dict[str, Any] = {}
    for task, cls in ADAPTERS.items():
        situations = [f.situation for f in frames if oracle.label(f.situation, with_cbs=False).conflict == task][
            : args.frames
        ]
        print(f"{task}: {len(situations)} held-out frames", flush=True)
        for reuse in (False, True):
            base.reuse_prefix = reuse
            name = f"{task}/base/{'prefix-cached' if reuse else 'full'}"
            results[name] = _time(cls(base, protocol="free_text", mode="score"), situations)
            print(f"  {name}: {results[name]}", flush=True)
        tuned = getattr(args, task)
        if tuned:
            name = f"{task}/tuned/prefix-cached"
            results[name] = _time(cls({"threads": 1}, protocol="free_text", mode="score", adapter=tuned), situations)
            print(f"  {name}: {results[name]}", flush=True)
        full, cached = results[f"{task}/base/full"], results[f"{task}/base/prefix-cached"]
        print(f"  prefix cache speed-up (wall): {full['wall_s'] / cached['wall_s']:.2f}x", flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
