"""What a LoRA monitor call costs on the first K decoder layers of its base (``train-monitor``'s
``base_layers``) with the compact prompt, against the full model in the same run.

For each depth K the base is cut (:func:`monta.backends.local.keep_layers`) and asked through the
tuned monitor's own path (:class:`~monta.monitors.lora.LoRAMonitor`: the static prefix cached, the
suffix and the options scored in one pass); a folded adapter has the base's shape, so an untuned
cut base costs what a tuned one does. Each call is an ``assess`` on a cold situation (the planner's
caches emptied, its input built from the state), 1 torch thread; the CPU time is the calling
thread's (``time.thread_time``: what the call costs on a core of its own, whatever the load), the
wall time includes waiting for a core on a shared machine. Rows: the full model with v3 and v4
(the reference), then every K with v4; ratios are against the full model with v3.

    python -m benchmarks monitor_depth [--layers 8,10,12,15] [--frames scenarios/live] [--n 20]
"""

from __future__ import annotations

import argparse
import copy
import json
import statistics
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

FULL = 0
"""``--layers`` entry meaning the uncut model."""


def _backend(model: Any, loaded: Any) -> Any:
    import dataclasses

    from monta.monitors.adapter_format import AdapterBackend

    return AdapterBackend(
        dataclasses.replace(loaded, model=model), name="bench", device="cpu", threads=1, use_cache=False
    )


def measure(monitor: Any, frames: Sequence[Any]) -> dict[str, float]:
    """Median CPU and wall seconds of one cold ``assess`` over ``frames`` (after one warm-up call)."""
    from overcooked_pz.adaptation.evaluate.metrics import cold_situation

    monitor.assess(cold_situation(frames[0].situation))  # the prefix's keys and values, computed once
    cpu, wall = [], []
    for frame in frames:
        situation = cold_situation(frame.situation)
        c0, w0 = time.thread_time(), time.perf_counter()
        monitor.assess(situation)
        cpu.append(time.thread_time() - c0)
        wall.append(time.perf_counter() - w0)
    return {"cpu_s": statistics.median(cpu), "wall_s": statistics.median(wall), "n": len(frames)}


def run(layers: Sequence[int], frames: Sequence[Any]) -> list[dict[str, Any]]:
    from monta.backends.local import apply_threads, keep_layers, load_private, resolve_model
    from monta.monitors.lora import LoRAMonitor
    from monta.prompts.choice import MONITOR_TEMPLATES

    apply_threads(1)
    import torch

    loaded = load_private(resolve_model("smollm2-135m"), torch.float32, "cpu")
    full = loaded.model.config.num_hidden_layers
    tok = loaded.tokenizer
    rows = []
    plan = [(FULL, "lora_monitor_v3"), (FULL, "lora_monitor_v4")] + [(k, "lora_monitor_v4") for k in layers]
    for k, prompt in plan:
        model = loaded.model if k == FULL else keep_layers(copy.deepcopy(loaded.model), k)
        template = MONITOR_TEMPLATES[prompt]
        monitor = LoRAMonitor(backend=_backend(model, loaded), template=template)
        suffix = statistics.median(
            len(tok(template.build(f.situation).suffix, add_special_tokens=False)["input_ids"]) for f in frames
        )
        got = measure(monitor, frames)
        rows.append({"layers": k or full, "prompt": prompt, "suffix_tokens": suffix, **got})
        base = rows[0]
        r = rows[-1]
        print(
            f"K={r['layers']:>2} {prompt}: suffix {suffix:.0f} tokens, median {r['cpu_s'] * 1e3:.0f} ms CPU "
            f"({1 / r['cpu_s']:.1f} Hz), {r['wall_s'] * 1e3:.0f} ms wall ({1 / r['wall_s']:.1f} Hz), n={r['n']}; "
            f"CPU x{r['cpu_s'] / base['cpu_s']:.2f} of the full model with v3",
            flush=True,
        )
        del monitor, model
    return rows


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layers", default="8,10,12,15", help="comma-separated depths K to cut the base to")
    parser.add_argument("--frames", default="scenarios/live", help="a frames folder (the calls' inputs)")
    parser.add_argument("--n", type=int, default=20, help="calls per row")
    parser.add_argument("--json", default=None, help="also write the rows here")
    args = parser.parse_args(argv)
    from overcooked_pz.adaptation.frame import load_frames

    try:
        layers = [int(x) for x in args.layers.split(",") if x.strip()]
    except ValueError:
        parser.error(f"--layers: expected comma-separated integers, got {args.layers!r}")
    frames = load_frames(args.frames)[: args.n]
    if not frames:
        parser.error(f"--frames: no frames in {args.frames}")
    rows = run(layers, frames)
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
