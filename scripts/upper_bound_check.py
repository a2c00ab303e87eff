"""Does MonTA-oracle bound every trivial team? Reads an upper_bounds results file.

    PYTHONPATH=. python scripts/upper_bound_check.py runs/upper_bounds/results.jsonl

Per layout: each team's mean score, 95% percentile-bootstrap interval of the mean (seeded, 2000
resamples) and n; then whether MonTA-oracle+GA >= max(GA+GA, stay+GA, park+GA) and MonTA-oracle+IG >=
max(GA+GA, stay+GA, park+GA, GA+stay), each within 5% or 10 points, and the count of layouts where both
hold (the issue's criterion; the teams' names are those of experiments/upper_bounds/config.yaml).
"""

from __future__ import annotations

import argparse
import random
import sys
from collections import defaultdict
from collections.abc import Sequence

from overcooked_pz.errors import UserError
from overcooked_pz.harness.results import load_records

TEAMS = (
    "GA+GA",
    "stay+GA",
    "park+GA",
    "GA+stay",
    "GA+IG",
    "stay+IG",
    "park+IG",
    "MonTA-oracle+GA",
    "MonTA-oracle+IG",
    "joint",
)
BOUNDS = {
    "MonTA-oracle+GA": ("GA+GA", "stay+GA", "park+GA"),
    "MonTA-oracle+IG": ("GA+GA", "stay+GA", "park+GA", "GA+stay"),
}


def interval(xs: Sequence[float], seed: int = 0, resamples: int = 2000) -> tuple[float, float]:
    if min(xs) == max(xs):
        return xs[0], xs[0]
    rng = random.Random(seed)
    means = sorted(sum(rng.choices(xs, k=len(xs))) / len(xs) for _ in range(resamples))
    return means[int(0.025 * (resamples - 1))], means[int(0.975 * (resamples - 1))]


def holds(score: float, best: float) -> bool:
    """At least ``best`` within 5% or 10 points."""
    return score >= best - max(10.0, 0.05 * best)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("--seeds", type=int, default=None, help="only seeds below this (a paired comparison)")
    args = parser.parse_args(argv)
    try:
        records = load_records(args.results)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    scores: dict[tuple[str, str], list[float]] = defaultdict(list)
    for r in records:
        if args.seeds is not None and int(r["seed"]) >= args.seeds:
            continue
        scores[(r["layout"], r["team"])].append(float(r["score"]))
    layouts = sorted({layout for layout, _ in scores})
    teams = [t for t in TEAMS if any((lay, t) in scores for lay in layouts)]
    print("| layout | " + " | ".join(teams) + " | bound GA | bound IG |")
    print("|---|" + "---:|" * len(teams) + "---|---|")
    count, each = 0, dict.fromkeys(BOUNDS, 0)
    for layout in layouts:
        cells, mean = [], {}
        for team in teams:
            xs = scores.get((layout, team))
            if not xs:
                cells.append("")
                continue
            mean[team] = sum(xs) / len(xs)
            low, high = interval(xs)
            cells.append(f"{mean[team]:.0f} [{low:.0f}, {high:.0f}] ({len(xs)})")
        verdicts: list[str] = []
        for team, rivals in BOUNDS.items():
            if team in mean and all(r in mean for r in rivals):
                ok = holds(mean[team], max(mean[r] for r in rivals))
                each[team] += ok
                verdicts.append("yes" if ok else "no")
            else:
                verdicts.append("-")
        count += verdicts == ["yes"] * len(BOUNDS)
        print(f"| {layout} | " + " | ".join(cells) + " | " + " | ".join(verdicts) + " |")
    for team, k in each.items():
        print(f"\n{team} >= best of {', '.join(BOUNDS[team])} (within 5% or 10 points): {k} of {len(layouts)} layouts")
    print(f"\nboth bounds hold on {count} of {len(layouts)} layouts")
    return 0


if __name__ == "__main__":
    sys.exit(main())
