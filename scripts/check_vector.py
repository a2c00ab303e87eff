"""The full differential check of the batched kitchen: on every shipped layout, random and greedy
joint-action streams, new dynamics and (where the orders allow it) old dynamics, 256 kitchens x
400 steps each; every batch entry's state, rewards, done flag, grid and vector observations
must equal the scalar step's after every step (``overcooked_pz.vector.differential``). The test
suite runs a small rotation of this; run this before trusting a change to the batched step.

    python scripts/check_vector.py [--envs 256] [--steps 400] [--layouts cramped_room ...] [--jsonl runs.jsonl]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from baselines.batch import greedy_joint_actions  # noqa: E402
from overcooked_pz.layout import layout_names, load_layout  # noqa: E402
from overcooked_pz.progress import Progress  # noqa: E402
from overcooked_pz.vector.differential import Mismatch, random_actions, run_differential  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--envs", type=int, default=256)
    parser.add_argument("--steps", type=int, default=400)
    parser.add_argument("--layouts", nargs="+", default=None, help="default: every shipped layout")
    parser.add_argument("--streams", nargs="+", default=["random", "greedy"], choices=["random", "greedy"])
    parser.add_argument("--jsonl", default=None, help="append one line per finished run here (as it goes)")
    args = parser.parse_args()
    names = args.layouts or layout_names()
    jobs = []  # every layout once per (dynamics, stream) before the next pass
    for old in (False, True):
        for stream in args.streams:
            for name in names:
                if not old or all(len(r.ingredients) == 3 for r in load_layout(name).orders):
                    jobs.append((name, old, stream))
    progress = Progress(len(jobs), sys.stderr, unit="runs")
    results, failures = [], []
    start = time.perf_counter()
    for k, (name, old, stream) in enumerate(jobs):
        layout = load_layout(name)
        if stream == "random":
            source = random_actions(args.envs, layout.num_players, seed=k, interact_bias=0.3)
        else:
            source = greedy_joint_actions(layout, args.envs, old_dynamics=old, seed=k)
        t = time.perf_counter()
        try:
            r = run_differential(layout, args.envs, args.steps, source, old_dynamics=old)
            record = {**r.__dict__, "stream": stream, "seconds": round(time.perf_counter() - t, 1), "equal": True}
            results.append(record)
        except Mismatch as exc:
            failures.append(str(exc))
            record = {"layout": name, "old_dynamics": old, "stream": stream, "equal": False, "mismatch": str(exc)}
            print(f"MISMATCH {exc}", file=sys.stderr)
        if args.jsonl:
            with open(args.jsonl, "a") as fh:
                fh.write(json.dumps(record) + "\n")
        progress.update()
    progress.close()
    transitions = sum(r["transitions"] for r in results)
    deliveries = sum(r["deliveries"] for r in results)
    print(
        f"{len(results)}/{len(jobs)} runs equal ({len(names)} layouts, streams {'+'.join(args.streams)}, "
        f"{args.envs} kitchens x {args.steps} steps): {transitions:,} kitchen-steps, {deliveries:,} deliveries "
        f"compared, {len(failures)} mismatches, {time.perf_counter() - start:.0f} s"
    )
    for f in failures:
        print(f"  {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
