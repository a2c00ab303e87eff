"""The ceiling table of docs/results/needboth.md from a sweep's results (JSON Lines).

Per kitchen: each team's mean [95% bootstrap interval over seeds] (n), the fluency rule (park+GA
below fluency 0.45, else GA+GA), the best rival in hindsight (trivial teams, the rule and
MonTA-plan-oracle), and whether MonTA-oracle holds the ceiling (within 5% or 10 points); then the
mean over kitchens with a 95% bootstrap interval over kitchens. One table per partner (the
greedy one, then each population member: teams named ``BASE@POPULATION.MEMBER``) and clock; the
columns are the teams present. With MonTA-oracle in a table every team is shown on the seeds
MonTA-oracle played on that kitchen (paired); ``--without MonTA-oracle+GA`` shows every seed.

    python experiments/ceiling/table.py runs/ceiling/results.jsonl
    python experiments/ceiling/table.py runs/fresh_ceiling/results.jsonl --without MonTA-oracle+GA
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

from overcooked_pz.harness.bounds import holds
from overcooked_pz.harness.intervals import bootstrap_interval
from overcooked_pz.harness.population import population_of

ORACLE = "MonTA-oracle+GA"
TRIVIAL = ("GA+GA", "stay+GA", "park+GA")
RIVALS = (*TRIVIAL, "rule", "MonTA-plan-oracle+GA")
COLUMNS = (*TRIVIAL, "rule", "MonTA-plan-oracle+GA", "joint", ORACLE)
RULE_FLUENCY = 0.45


def _cell(values: list[float]) -> str:
    lo, hi = bootstrap_interval(values)
    return f"{sum(values) / len(values):.1f} [{lo:.0f}, {hi:.0f}] ({len(values)})"


def _condition(team: str) -> tuple[str, str]:
    """``(base team, partner)``: a population member's team names its member, any other team
    plays the greedy partner."""
    parsed = population_of(team)
    return (team, "greedy") if parsed is None else (parsed[0], f"{parsed[1]}.{parsed[2]}")


def _one_table(scores: dict[tuple[str, str], dict[int, float]], fluency: dict[str, float]) -> str:
    kitchens = sorted(fluency, key=lambda k: (fluency[k], k))
    for k in kitchens:
        scores[k, "rule"] = scores[k, "park+GA" if fluency[k] < RULE_FLUENCY else "GA+GA"]
    columns = [c for c in COLUMNS if any(scores[k, c] for k in kitchens)]
    oracle = ORACLE in columns
    rows = [
        "| kitchen (fluency) | " + " | ".join(columns) + (" | best rival | holds |" if oracle else " |"),
        "|---" * (len(columns) + 1 + 2 * oracle) + "|",
    ]
    held = 0
    means: dict[str, list[float]] = defaultdict(list)
    for k in kitchens:
        if oracle and not scores[k, ORACLE]:
            continue
        seeds = set(scores[k, ORACLE]) if oracle else None  # paired: the seeds the oracle played
        values = {c: [v for s, v in sorted(scores[k, c].items()) if seeds is None or s in seeds] for c in columns}
        mean = {c: sum(v) / len(v) for c, v in values.items() if v}
        for c in mean:
            means[c].append(mean[c])
        cells = [_cell(values[c]) if values[c] else "-" for c in columns]
        tail = ""
        if oracle:
            best = max(RIVALS, key=lambda c: mean.get(c, float("-inf")))
            ok = holds(mean[ORACLE], mean[best])
            held += ok
            tail = f" | {best} {mean[best]:.1f} | {'yes' if ok else 'NO'}"
        rows.append(f"| {k} ({fluency[k]:.2f}) | " + " | ".join(cells) + tail + " |")
    n = max(len(v) for v in means.values())
    rows.append(
        f"| mean over {n} kitchens | "
        + " | ".join(_cell(means[c]) if means[c] else "-" for c in columns)
        + (" | | |" if oracle else " |")
    )
    text = "\n".join(rows) + "\n"
    if oracle:
        text += f"\nThe ceiling holds on {held} of {n} kitchens (within 5% or 10 points of the best rival).\n"
    return text


def table(path: Path, without: tuple[str, ...] = (), seeds: tuple[int, ...] = ()) -> str:
    """One table per partner and clock (the greedy partner's first); with MonTA-oracle, every team
    on the seeds it played (paired), else every seed; ``without``: base teams left out; ``seeds``:
    only these seeds (all when empty)."""
    scores: dict[tuple[str, str], dict[tuple[str, str], dict[int, float]]] = defaultdict(
        lambda: defaultdict(dict)
    )
    fluency: dict[str, float] = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        record = json.loads(line)
        base, partner = _condition(str(record["team"]))
        if base in without or (seeds and int(record["seed"]) not in seeds):
            continue
        cell = scores[partner, str(record.get("clock", "paused"))][record["layout_name"], base]
        cell[int(record["seed"])] = float(record["score"])
        fluency[record["layout_name"]] = float(record["fluency"])
    parts = []
    for partner, clock in sorted(scores, key=lambda c: (c[0] != "greedy", c)):
        parts.append(f"Partner {partner}, clock {clock}:\n\n" + _one_table(scores[partner, clock], fluency))
    return "\n".join(parts)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path)
    parser.add_argument("--without", nargs="*", default=[], metavar="TEAM", help="base teams to leave out")
    parser.add_argument("--seeds", nargs="*", type=int, default=[], metavar="SEED", help="only these seeds")
    args = parser.parse_args()
    print(table(args.results, tuple(args.without), tuple(args.seeds)), end="")


if __name__ == "__main__":
    main()
