"""The LoRA monitor's learning curve: the validation points the run recorded, and each kept adapter
(``train.keep_curve``) on frames of kitchens generated at evaluation time (an ``evaluate-modules``
config's sets, drawn as that command draws them), with SR_m (n, 95% interval) and the median wall
time of one cold ``assess`` call (1 thread).

A drawn kitchen that twins (up to mirroring) a kitchen the run learned from or was validated on
(its ``provenance.json``) is refused in one line. Each point is cached beside its adapter
(``heldout.json``), so a rerun after a kill resumes; ``--steps`` picks the points to measure.

    python scripts/monitor_curve.py runs/monitor_lora_long_cpu                      # the val curve and cost so far
    python scripts/monitor_curve.py runs/monitor_lora_long_cpu --eval configs/modules_fresh.yaml --steps 0,100
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from monta.monitors.adapter_format import METADATA, read_metadata  # noqa: E402
from monta.training.checkpoint import CHECKPOINT, STATE  # noqa: E402
from monta.training.curve import CurvePoint, kept_adapters, measure_curve  # noqa: E402
from overcooked_pz.errors import UserError  # noqa: E402


def run_state(run: Path) -> dict[str, Any]:
    """The run's progress: its checkpoint's state while it trains, else the finished metadata (or,
    before the first checkpoint, the last kept curve point's); the curve also holds the points kept
    since the last checkpoint (each kept adapter's metadata has the curve up to it)."""
    state = run / CHECKPOINT / STATE
    if state.is_file():
        data = json.loads(state.read_text())
        out = {"steps": data["step"], "train_s": data["train_s"], "eval_s": data["eval_s"]}
        curve = data.get("curve", [])
    else:
        meta = read_metadata(run) if (run / METADATA).is_file() else read_metadata(kept_adapters(run)[-1])
        out = {"steps": meta["steps"], "train_s": meta["train_time_s"], "eval_s": meta["eval_time_s"]}
        curve = meta.get("learning_curve", [])
    kept = kept_adapters(run) if (run / "curve").is_dir() else []
    later = read_metadata(kept[-1]).get("learning_curve", []) if kept else []
    by_step = {e["step"]: e for e in [*curve, *later]}
    return {**out, "curve": [by_step[k] for k in sorted(by_step)]}


def fresh_frames(config: str, run: Path, kitchen_seeds: list[int] | None) -> list:
    """Every frame of the config's sets (kitchens drawn now), none on a kitchen the run learned from."""
    from overcooked_pz.adaptation.evaluate.config import load_eval_sets
    from overcooked_pz.harness.fresh import forbidden_kitchens
    from overcooked_pz.harness.heldout import kitchen_key

    first = kept_adapters(run)[0]
    learned = forbidden_kitchens([(str(first), "", {"monitor": {"kind": "lora", "adapter": str(first)}})])
    out = run / "fresh_eval" / Path(config).stem
    if kitchen_seeds is not None:
        out = out / ("kitchen_seeds_" + "_".join(str(k) for k in kitchen_seeds))
    drawn = load_eval_sets(config, out, sys.stderr, kitchen_seeds)
    frames = [f for s in drawn.sets for f in s.frames]
    for frame in frames:
        why = learned.get(kitchen_key(frame.situation.layout.terrain))
        if why is not None and why.startswith("the kitchen"):
            raise UserError(
                f"{config}: the evaluation kitchen {frame.layout_name} is {why}; pick other --kitchen-seeds"
            )
    return frames


def ci_text(ci: Any) -> str:
    return "-" if not ci else f"[{100 * ci[0]:.1f}, {100 * ci[1]:.1f}]"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path, help="a train-monitor output folder (task: monitor)")
    parser.add_argument(
        "--eval", default=None, help="an evaluate-modules config whose frames the kept adapters are scored on"
    )
    parser.add_argument(
        "--kitchen-seeds", type=int, nargs="+", default=None, help="its kitchen groups' seeds, one per group"
    )
    parser.add_argument("--steps", default=None, help="comma-separated kept steps to score (default: every kept one)")
    parser.add_argument("--threads", type=int, default=1, help="torch threads of the timed calls")
    args = parser.parse_args(argv)
    try:
        state = run_state(args.run)
        points: list[CurvePoint] = []
        if args.eval is not None:
            frames = fresh_frames(args.eval, args.run, args.kitchen_seeds)
            print(f"{len(frames)} frames of {args.eval}", file=sys.stderr, flush=True)
            steps = None if args.steps is None else [int(k) for k in args.steps.split(",")]
            points = measure_curve(args.run, frames, steps=steps, threads=args.threads, progress=sys.stderr)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    steps_done = state["steps"]
    print(f"{args.run}: {steps_done} steps")
    if steps_done:
        print(
            f"train wall time {state['train_s']:.0f} s ({state['train_s'] / steps_done:.1f} s a step), eval {state['eval_s']:.0f} s"
        )
    print(
        "\n| examples seen | step | val SR_m % [95% CI] | n | none / subtask / path recall % |\n|---|---|---|---|---|"
    )
    for e in sorted(state["curve"], key=lambda e: e["step"]):
        recall = e.get("class_recall") or {}
        per = " / ".join(f"{100 * (recall.get(c, {}).get('rate') or 0):.0f}" for c in ("none", "subtask", "path"))
        print(
            f"| {e['examples_seen']} | {e['step']} | {100 * (e.get('SR') or 0):.1f} {ci_text(e.get('SR_ci'))} | {e.get('SR_n')} | {per} |"
        )
    if points:
        print(
            "\n| examples seen | step | held-out SR_m % [95% CI] | n | Hz (1 / median wall) | Hz (1 / median CPU) |"
            "\n|---|---|---|---|---|---|"
        )
        for p in points:
            hz = "-" if not p.latency_median_s else f"{1 / p.latency_median_s:.1f}"
            cpu = "-" if not p.cpu_median_s else f"{1 / p.cpu_median_s:.1f}"
            print(f"| {p.examples_seen} | {p.step} | {100 * (p.SR or 0):.1f} {ci_text(p.ci)} | {p.n} | {hz} | {cpu} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
