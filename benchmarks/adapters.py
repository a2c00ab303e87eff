"""Latency of the free-text adapters (constrained decoding): L_sa and L_pa per call, real work.

Each call scores every well-formed answer of one held-out frame (:mod:`monta.prompts.free_text`) with the
result cache off. The variants, measured in the same run on the same frames (so the ratios hold
under any load):

* ``plain``: every answer laid out in full after the prompt, no KV cache kept between calls;
* ``cached``: the same, with the kept KV cache of the prompt prefix calls share (until the trie, the default);
* ``trie+cached``: the answers' shared token prefixes once each (the default now);
* ``trie+cached/v2``: the same with the shorter prompt ``free_*_adapter_v2`` (the kitchen cached too);
* ``trie+cached/v3``: the path adapter's latency prompt ``free_path_adapter_v3`` (the kitchen cached,
  then only the clash and both agents' cells near it; answers end at their y digit), skipped for a
  task without a v3 prompt;
* ``tuned/...``: the LoRA adapters given with ``--subtask``/``--path`` (directories from ``train-monitor``),
  each with the prompt it was trained on, as is and with the backend's ``quantize: int8`` option.

The frames are taken kitchen by kitchen (as a game asks them). Prints each variant's median wall time
and median CPU time (``time.process_time``: the work itself, where the wall time on a shared machine
also counts waiting for a core), the load average before and after, and checks that ``trie+cached``
chose the same answer as ``plain`` on every frame (with the largest log-prob difference).

``--core N`` pins the process to that core (as ``taskset -c N``), so a call never migrates.

    python -m benchmarks adapters [--frames 24] [--agree N] [--threads 1] [--core 1] [--subtask DIR] [--path DIR] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from monta.adapters import LLMPathAdapter, LLMSubtaskAdapter, constrained  # noqa: E402
from monta.backends import make_backend  # noqa: E402
from monta.prompts.free_text import VERSIONS  # noqa: E402
from monta.training.adapter_data import heldout_frames  # noqa: E402
from overcooked_pz.adaptation.labels import oracle  # noqa: E402

ADAPTERS = {"subtask": LLMSubtaskAdapter, "path": LLMPathAdapter}
VARIANTS = {  # name: (option trie, kept prefix cache, free-text prompt version)
    "plain": (False, False, 1),
    "cached": (False, True, 1),
    "trie+cached": (True, True, 1),
    "trie+cached/v2": (True, True, 2),
    "trie+cached/v3": (True, True, 3),
}


def _time(adapter: Any, situations: list[Any]) -> dict[str, float]:
    walls, cpus = [], []
    adapter.propose(situations[0])  # warm-up (the first call also makes the prefix cache)
    for s in situations:
        wall, cpu = time.perf_counter(), time.process_time()
        adapter.propose(s)
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    return {
        "wall_s": statistics.median(walls),
        "cpu_s": statistics.median(cpus),
        "wall_max_s": max(walls),
        "n": len(walls),
    }


def _agreement(base: Any, task: str, situations: list[Any]) -> dict[str, float]:
    """Same chosen answer and largest |log-prob difference|, plain vs trie+cached (v1 prompt)."""
    same, worst = 0, 0.0
    for s in situations:
        base.option_trie, base.reuse_prefix = False, False
        _, plain = constrained(base, f"{task}_adapter", s)
        base.option_trie, base.reuse_prefix = True, True
        _, fast = constrained(base, f"{task}_adapter", s)
        same += plain.best == fast.best
        worst = max(worst, max(abs(a - b) for a, b in zip(plain.logprobs, fast.logprobs)))
    return {"same_choice": same, "n": len(situations), "max_abs_logprob_diff": worst}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/modules_free_tuned.yaml", help="eval config (held-out frames)")
    parser.add_argument("--frames", type=int, default=24, help="frames (calls) per task and variant")
    parser.add_argument(
        "--threads", type=int, default=1, help="torch threads (1 beat 2 by 4-5x on a loaded 2-core box)"
    )
    parser.add_argument("--agree", type=int, help="frames per task for the plain vs trie+cached check (default: all)")
    parser.add_argument("--variants", default=",".join(VARIANTS), help="comma-separated subset of the variants")
    parser.add_argument("--subtask", help="a tuned free-text subtask adapter directory")
    parser.add_argument("--path", help="a tuned free-text path adapter directory")
    parser.add_argument("--core", type=int, help="pin the process to this CPU core (as taskset -c CORE)")
    parser.add_argument("--json", help="write the results here")
    args = parser.parse_args(argv)
    if args.core is not None:
        try:
            os.sched_setaffinity(0, {args.core})
        except (OSError, ValueError) as exc:
            parser.error(f"--core: cannot pin to core {args.core} ({exc})")
    unknown = sorted(set(args.variants.split(",")) - set(VARIANTS))
    if unknown:
        parser.error(f"--variants: unknown {', '.join(unknown)} (known: {', '.join(VARIANTS)})")
    frames, _ = heldout_frames(args.config)
    spec = {"kind": "local", "model": "smollm2-135m", "threads": args.threads, "use_cache": False}
    base = make_backend(spec)
    results: dict[str, Any] = {
        "load_average_before": os.getloadavg(),
        "threads": args.threads,
        "cores": sorted(os.sched_getaffinity(0)),
        "dtype": str(base.dtype).removeprefix("torch."),
    }
    for task, cls in ADAPTERS.items():
        ordered = sorted(
            (f for f in frames if oracle.label(f.situation, with_cbs=False).conflict == task),
            key=lambda f: f.layout_name,
        )
        situations = [f.situation for f in ordered][: args.frames]
        print(f"{task}: {len(situations)} held-out frames", flush=True)
        for name in args.variants.split(","):
            trie, reuse, version = VARIANTS[name]
            if f"free_{task}_adapter_v{version}" not in VERSIONS:
                continue
            base.option_trie, base.reuse_prefix, base._prefix = trie, reuse, None
            adapter = cls(base, protocol="free_text", mode="score", prompt=f"free_{task}_adapter_v{version}")
            results[f"{task}/{name}"] = _time(adapter, situations)
            print(f"  {task}/{name}: {results[f'{task}/{name}']}", flush=True)
        tuned = getattr(args, task)
        for quantize in (None, "int8") if tuned else ():
            name = f"{task}/tuned/trie+cached" + ("" if quantize is None else f"+{quantize}")
            spec = {"threads": args.threads, "use_cache": False, "quantize": quantize}
            results[name] = _time(cls(spec, protocol="free_text", mode="score", adapter=tuned), situations)
            print(f"  {name}: {results[name]}", flush=True)
        if f"{task}/plain" in results:
            plain = results[f"{task}/plain"]
            for name in args.variants.split(","):
                if f"{task}/{name}" not in results:
                    continue
                mine = results[f"{task}/{name}"]
                print(
                    f"  {name} speed-up over plain: {plain['wall_s'] / mine['wall_s']:.2f}x wall, "
                    f"{plain['cpu_s'] / mine['cpu_s']:.2f}x cpu",
                    flush=True,
                )
        results[f"{task}/agreement"] = _agreement(base, task, situations[: args.agree])
        print(f"  plain vs trie+cached (v1): {results[f'{task}/agreement']}", flush=True)
    results["load_average_after"] = os.getloadavg()
    print(
        f"load average (1, 5, 15 min): before {results['load_average_before']}, after {results['load_average_after']}"
    )
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
