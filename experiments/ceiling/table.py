"""The ceiling table of docs/results/needboth.md from a sweep's results (JSON Lines).

Per kitchen: each team's mean [95% bootstrap interval over seeds] (n), the fluency rule (park+GA
below fluency 0.45, else GA+GA), the best rival in hindsight (trivial teams, the rule and
MonTA-plan-oracle), and whether MonTA-oracle holds the ceiling (within 5% or 10 points); then the
mean over kitchens with a 95% bootstrap interval over kitchens.

    python experiments/ceiling/table.py runs/ceiling/results.jsonl
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

from overcooked_pz.harness.bounds import holds
from overcooked_pz.harness.intervals import bootstrap_interval

ORACLE = "MonTA-oracle+GA"
TRIVIAL = ("GA+GA", "stay+GA", "park+GA")
RIVALS = (*TRIVIAL, "rule", "MonTA-plan-oracle+GA")
COLUMNS = (*TRIVIAL, "rule", "MonTA-plan-oracle+GA", "joint", ORACLE)
RULE_FLUENCY = 0.45


def _cell(values: list[float]) -> str:
    lo, hi = bootstrap_interval(values)
    return f"{sum(values) / len(values):.1f} [{lo:.0f}, {hi:.0f}] ({len(values)})"


def table(path: Path) -> str:
    scores: dict[tuple[str, str], list[float]] = defaultdict(list)
    fluency: dict[str, float] = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        record = json.loads(line)
        scores[record["layout_name"], record["team"]].append(float(record["score"]))
        fluency[record["layout_name"]] = float(record["fluency"])
    kitchens = sorted(fluency, key=lambda k: (fluency[k], k))
    for k in kitchens:
        scores[k, "rule"] = scores[k, "park+GA" if fluency[k] < RULE_FLUENCY else "GA+GA"]
    rows = [
        "| kitchen (fluency) | " + " | ".join(COLUMNS) + " | best rival | holds |",
        "|---" * (len(COLUMNS) + 3) + "|",
    ]
    held = 0
    means: dict[str, list[float]] = defaultdict(list)
    for k in kitchens:
        if not scores[k, ORACLE]:
            continue
        mean = {c: sum(scores[k, c]) / len(scores[k, c]) for c in COLUMNS if scores[k, c]}
        best = max(RIVALS, key=lambda c: mean.get(c, float("-inf")))
        ok = holds(mean[ORACLE], mean[best])
        held += ok
        for c in mean:
            means[c].append(mean[c])
        cells = [_cell(scores[k, c]) if scores[k, c] else "-" for c in COLUMNS]
        rows.append(
            f"| {k} ({fluency[k]:.2f}) | "
            + " | ".join(cells)
            + f" | {best} {mean[best]:.1f} | {'yes' if ok else 'NO'} |"
        )
    n = len(means[ORACLE])
    rows.append(
        f"| mean over {n} kitchens | " + " | ".join(_cell(means[c]) if means[c] else "-" for c in COLUMNS) + " | | |"
    )
    return (
        "\n".join(rows)
        + f"\n\nThe ceiling holds on {held} of {n} kitchens (within 5% or 10 points of the best rival).\n"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path)
    print(table(parser.parse_args().results), end="")


if __name__ == "__main__":
    main()
