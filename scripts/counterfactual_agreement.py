"""How often the planner oracle and the counterfactual oracle agree on who adapts, on frame sets.

    python scripts/counterfactual_agreement.py scenarios/path_adaptation scenarios/subtask_adaptation \\
        --horizon 40 --partner instructable

Prints one line per frame set (agreements / frames with a 95% Wilson interval) and the frames
where the two disagree (planner type, the counterfactual's best candidate and the outcomes).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from overcooked_pz.adaptation.candidates import CounterfactualConfig
from overcooked_pz.adaptation.evaluate.metrics import wilson
from overcooked_pz.adaptation.frame import load_frames
from overcooked_pz.adaptation.labels.counterfactual import compare_with_planner
from overcooked_pz.errors import UserError


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sets", nargs="+", help="frame files or folders")
    parser.add_argument("--horizon", type=int, default=40)
    parser.add_argument("--partner", default="instructable", help="partner model: greedy or instructable")
    parser.add_argument("--examples", type=int, default=5, help="disagreements shown per set")
    args = parser.parse_args(argv)
    try:
        config = CounterfactualConfig.parse({"horizon": args.horizon, "partner": args.partner}, "--horizon/--partner")
        for path in args.sets:
            frames = load_frames(Path(path))
            rows = []
            for i, frame in enumerate(frames, 1):
                print(f"\\r{path}: {i}/{len(frames)} frames", end="", file=sys.stderr, flush=True)
                rows.append((frame, compare_with_planner(frame.situation, config)))
            print(file=sys.stderr)
            agree = sum(a.agree for _, a in rows)
            low, high = wilson(agree, len(rows)) or (0.0, 0.0)
            print(
                f"{path}: agree {agree}/{len(rows)} = {100 * agree / max(1, len(rows)):.0f}% [95% {100 * low:.0f}-{100 * high:.0f}]"
            )
            for frame, a in [r for r in rows if not r[1].agree][: args.examples]:
                outcomes = ", ".join(
                    f"{o.candidate}={o.reward:.0f}/{o.remaining:.0f}" for o in a.counterfactual.outcomes
                )
                print(f"  {frame.id}: planner {a.planner}, counterfactual {a.counterfactual.best} ({outcomes})")
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
