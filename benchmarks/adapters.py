"""Latency of the free-text adapters (constrained decoding): L_sa and L_pa per call, real work.

Each call scores every well-formed answer of one held-out frame (:mod:`monta.prompts.free_text`) with the
result cache off, so no call is a cache hit of a whole answer. The variants, measured in the same run on
the same frames (so the ratios hold under any load):

* ``plain``: every answer laid out in full after the prompt, no KV cache kept between calls;
* ``cached``: the same, with the kept KV cache of the prompt prefix calls share;
* ``trie+cached``: the answers' shared token prefixes once each (the v1 prompt);
* ``trie+cached/v2``: the same with the shorter prompt ``free_*_adapter_v2`` (the kitchen cached too);
* ``trie+cached/v3``: the latency prompts ``free_*_adapter_v3`` (the instruction and kitchen as the cached
  prefix, then only the decisive relations; answers written ``you 3,2`` / ``you: pickup onion 6,3``);
* ``trie+cached/v3+int8``: v3 with the backend's ``quantize: int8`` (dynamic int8 decoder);
* ``trie+cached/v3+bf16``: v3 in bfloat16 (not in the default list: on a CPU without AVX512 it is
  several times slower than fp32);
* ``tuned/...``: the LoRA adapters (``--subtask``/``--path`` directories from ``train-monitor``; by
  default the best ones of docs/results/free_text_adapters.md where this checkout has them), each
  with the prompt it was trained on, with each backend of ``--tuned`` (default as is and with
  ``quantize: int8``; ``prepack`` adds ``prepack: true``, :mod:`monta.backends.cpu_kernels`).

The frames are taken kitchen by kitchen (as a game asks them); the first call of a variant is a
warm-up and not counted. Prints each variant's median wall time and median CPU time
(``time.process_time``: the work itself, where the wall time on a shared machine also counts waiting
for a core), the load average before and after, a summary against the 0.5 s target, and checks that
trie+cached chose the same answer as plain (v1 and v3 prompts, with the largest log-prob difference).

``--core N`` pins the process to that core (as ``taskset -c N``), so a call never migrates.

    python -m benchmarks adapters [--frames 12] [--agree 3] [--threads 1] [--core 0] [--subtask DIR|none] [--path DIR|none]
        [--tuned fp32,int8,prepack,int8+prepack] [--json out.json]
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
from overcooked_pz.adaptation.evaluate.config import load_eval_sets  # noqa: E402
from overcooked_pz.adaptation.labels import oracle  # noqa: E402
from overcooked_pz.errors import UserError  # noqa: E402

ADAPTERS = {"subtask": LLMSubtaskAdapter, "path": LLMPathAdapter}
VARIANTS = {  # name: (option trie, kept prefix cache, free-text prompt version, precision)
    "plain": (False, False, 1, None),
    "cached": (False, True, 1, None),
    "trie+cached": (True, True, 1, None),
    "trie+cached/v2": (True, True, 2, None),
    "trie+cached/v3": (True, True, 3, None),
    "trie+cached/v3+int8": (True, True, 3, "int8"),
    "trie+cached/v3+bf16": (True, True, 3, "bf16"),
}
DEFAULT_VARIANTS = [v for v in VARIANTS if v != "trie+cached/v3+bf16"]
TUNED: dict[str, str | None] = {"subtask": "monta/models/subtask_adapter_v3", "path": "monta/models/path_adapter_v6"}
"""The shipped tuned adapters (docs/results/free_text_adapters.md)."""
TUNED_BACKENDS = {  # --tuned name: the tuned adapter's backend settings
    "fp32": {},
    "int8": {"quantize": "int8"},
    "prepack": {"prepack": True},
    "int8+prepack": {"quantize": "int8", "prepack": True},
    "int8-mlp-in+prepack": {"quantize": "int8-mlp-in", "prepack": True},
}
TARGET_S = 0.5
"""The issue's target: each adapter call <= 0.5 s median wall on one idle core."""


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


def _agreement(base: Any, task: str, situations: list[Any], prompt_id: str | None) -> dict[str, float]:
    """Same chosen answer and largest |log-prob difference|, plain vs trie+cached, one prompt."""
    same, worst = 0, 0.0
    for s in situations:
        base.option_trie, base.reuse_prefix = False, False
        _, plain = constrained(base, f"{task}_adapter", s, prompt_id)
        base.option_trie, base.reuse_prefix = True, True
        _, fast = constrained(base, f"{task}_adapter", s, prompt_id)
        same += plain.best == fast.best
        worst = max(worst, max(abs(a - b) for a, b in zip(plain.logprobs, fast.logprobs)))
    return {"same_choice": same, "n": len(situations), "max_abs_logprob_diff": worst}


def _tuned_dir(parser: argparse.ArgumentParser, task: str, given: str | None) -> str | None:
    """The tuned adapter to time: ``--TASK DIR``, none for ``--TASK none``, else the default where it exists."""
    if given is not None and given.lower() == "none":
        return None
    if given is None and TUNED[task] is None:
        print(f"{task}/tuned: skipped (none ships; give --{task} DIR)", flush=True)
        return None
    folder = Path(given or str(TUNED[task]))
    if (folder / "monta_adapter.json").is_file():
        return str(folder)
    if given is not None:
        parser.error(f"--{task}: {given} is not an adapter folder (no monta_adapter.json)")
    print(f"{task}/tuned: skipped (no adapter at {folder}; give --{task} DIR)", flush=True)
    return None


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--config",
        default="configs/modules_free_tuned.yaml",
        help="evaluate-modules config: its held-out (and human-game) frames are timed",
    )
    parser.add_argument("--frames", type=int, default=12, help="frames (real calls) per task and variant")
    parser.add_argument(
        "--threads", type=int, default=1, help="torch threads (1 beat 2 by 4-5x on a loaded 2-core box)"
    )
    parser.add_argument("--agree", type=int, default=3, help="frames per task for the plain vs trie+cached check")
    parser.add_argument("--variants", default=",".join(DEFAULT_VARIANTS), help="comma-separated subset of the variants")
    parser.add_argument(
        "--subtask", help=f"a tuned free-text subtask adapter directory, or none (default {TUNED['subtask']})"
    )
    parser.add_argument("--path", help=f"a tuned free-text path adapter directory, or none (default {TUNED['path']})")
    parser.add_argument(
        "--tuned",
        default="fp32,int8",
        help=f"comma-separated backends of the tuned adapters (known: {', '.join(TUNED_BACKENDS)})",
    )
    parser.add_argument("--core", type=int, help="pin the process to this CPU core (as taskset -c CORE)")
    parser.add_argument("--json", help="write the results here")
    return parser


def _summary(results: dict[str, Any]) -> list[str]:
    """One line per timed configuration, best first per task, against :data:`TARGET_S`."""
    lines = [f"summary: median per call over real calls (result cache off), target <= {TARGET_S} s wall"]
    for task in ADAPTERS:
        rows = sorted(
            ((k, v) for k, v in results.items() if k.startswith(f"{task}/") and "wall_s" in v),
            key=lambda kv: kv[1]["wall_s"],
        )
        for k, v in rows:
            verdict = "met" if v["wall_s"] <= TARGET_S else f"missed by {v['wall_s'] - TARGET_S:.2f} s"
            lines.append(f"  {k:<34} wall {v['wall_s']:.3f} s  CPU {v['cpu_s']:.3f} s  (n={v['n']})  {verdict}")
    return lines


def main(argv: list[str] | None = None) -> None:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.frames < 1:
        parser.error(f"--frames: expected an int >= 1, got {args.frames}")
    if args.threads < 1:
        parser.error(f"--threads: expected an int >= 1, got {args.threads}")
    if args.core is not None:
        try:
            os.sched_setaffinity(0, {args.core})
        except (OSError, ValueError) as exc:
            parser.error(f"--core: cannot pin to core {args.core} ({exc})")
    names = args.variants.split(",")
    unknown = sorted(set(names) - set(VARIANTS))
    if unknown:
        parser.error(f"--variants: unknown {', '.join(unknown)} (known: {', '.join(VARIANTS)})")
    tuned = args.tuned.split(",")
    bad = sorted(set(tuned) - set(TUNED_BACKENDS))
    if bad:
        parser.error(f"--tuned: unknown {', '.join(bad)} (known: {', '.join(TUNED_BACKENDS)})")
    tuned_dirs = {task: _tuned_dir(parser, task, getattr(args, task)) for task in ADAPTERS}
    try:
        drawn = load_eval_sets(args.config, progress=sys.stderr)
    except UserError as exc:
        parser.error(f"--config: {exc}")
    held = set(drawn.held_out_layouts)
    frames = [f for fs in drawn.sets for f in fs.frames if f.layout_name in held or fs.kind == "human"]
    if not frames:
        parser.error(f"--config: {args.config} has no held-out or human-game frames")
    spec = {"kind": "local", "model": "smollm2-135m", "threads": args.threads, "use_cache": False}
    backends: dict[str | None, Any] = {None: make_backend(spec)}
    results: dict[str, Any] = {
        "load_average_before": os.getloadavg(),
        "threads": args.threads,
        "cores": sorted(os.sched_getaffinity(0)),
        "dtype": str(backends[None].dtype).removeprefix("torch."),
    }
    for task, cls in ADAPTERS.items():
        ordered = sorted(
            (f for f in frames if oracle.label(f.situation, with_cbs=False).conflict == task),
            key=lambda f: f.layout_name,
        )
        situations = [f.situation for f in ordered][: args.frames]
        print(f"{task}: {len(situations)} held-out frames", flush=True)
        for name in names:
            trie, reuse, version, precision = VARIANTS[name]
            if f"free_{task}_adapter_v{version}" not in VERSIONS:
                continue
            if precision not in backends:
                extra = {"quantize": "int8"} if precision == "int8" else {"dtype": "bfloat16"}
                backends[precision] = make_backend({**spec, **extra})
            base = backends[precision]
            base.option_trie, base.reuse_prefix, base._prefix = trie, reuse, None
            adapter = cls(base, protocol="free_text", mode="score", prompt=f"free_{task}_adapter_v{version}")
            results[f"{task}/{name}"] = _time(adapter, situations)
            print(f"  {task}/{name}: {results[f'{task}/{name}']}", flush=True)
        for setting in tuned if tuned_dirs[task] else ():
            name = f"{task}/tuned/trie+cached" + ("" if setting == "fp32" else f"+{setting}")
            tuned_spec = {"threads": args.threads, "use_cache": False, **TUNED_BACKENDS[setting]}
            try:
                adapter = cls(tuned_spec, protocol="free_text", mode="score", adapter=tuned_dirs[task])
            except UserError as exc:
                parser.error(f"--{task}: {exc}")
            results[name] = _time(adapter, situations)
            results[name]["adapter"] = tuned_dirs[task]
            print(f"  {name} ({tuned_dirs[task]}): {results[name]}", flush=True)
        if f"{task}/plain" in results:
            plain = results[f"{task}/plain"]
            for name in names:
                if f"{task}/{name}" in results:
                    mine = results[f"{task}/{name}"]
                    print(
                        f"  {name} speed-up over plain: {plain['wall_s'] / mine['wall_s']:.2f}x wall, "
                        f"{plain['cpu_s'] / mine['cpu_s']:.2f}x cpu",
                        flush=True,
                    )
        base = backends[None]
        for version in (1, 3):
            key = f"{task}/agreement/v{version}"
            results[key] = _agreement(base, task, situations[: args.agree], f"free_{task}_adapter_v{version}")
            print(f"  plain vs trie+cached (v{version}): {results[key]}", flush=True)
    results["load_average_after"] = os.getloadavg()
    for line in _summary(results):
        print(line)
    print(
        f"load average (1, 5, 15 min): before {results['load_average_before']}, after {results['load_average_after']}"
        f"; {results['dtype']}, {args.threads} torch thread(s), cores {results['cores']}"
    )
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
