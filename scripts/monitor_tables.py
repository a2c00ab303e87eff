"""The monitors page's tables from what the commands wrote: the validation table the default monitor
was chosen by (``selection.json`` beside it) and an evaluate-modules run's monitor rows
(``metrics.json``: SR_m overall and per class with n and 95% intervals, median frequency).

    python scripts/monitor_tables.py --selection monta/monitors/shipped/default/selection.json
    python scripts/monitor_tables.py --metrics runs/modules_fresh/metrics.json --part held_out
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

CLASSES = ("none", "subtask", "path")


def pct(value: float | None) -> str:
    return "-" if value is None else f"{100 * value:.1f}%"


def interval(ci: Sequence[float] | None) -> str:
    return "" if not ci else f" [{100 * ci[0]:.1f}, {100 * ci[1]:.1f}]"


def hz(value: float | None) -> str:
    return "-" if value is None else f"{value:,.1f}"


def selection_table(data: Mapping[str, Any]) -> str:
    lines = [
        "| candidate | training frames | val SR_m [95% CI] (n) | none / subtask / path recall | Hz (median, one core) | eligible (>= 20 Hz) |",
        "|---|---:|---:|---:|---:|---|",
    ]
    for row in data["candidates"]:
        recall = row.get("recall") or {}
        per = " / ".join(pct(recall.get(c)) for c in CLASSES) if recall else "not trained (excluded on speed)"
        sr = f"{pct(row['SR'])}{interval(row['SR_ci'])} ({row['n']})" if row["SR"] is not None else "-"
        mark = "**" if row["name"] == data["chosen"] else ""
        eligible = "yes" if row["ships"] and row["hz_median"] >= 20 else ("no (reference row)" if not row["ships"] else "no")
        lines.append(
            f"| {mark}{row['name']}{mark} | {row['train_n'] or '-'} | {sr} | {per} | {hz(row['hz_median'])} | {eligible} |"
        )
    return "\n".join(lines)


def curve_table(data: Mapping[str, Any]) -> str:
    lines = ["| training frames | val SR_m [95% CI] (n) |", "|---:|---:|"]
    for point in data["learning_curve"]:
        lines.append(f"| {point['train_n']} | {pct(point['SR'])}{interval(point['SR_ci'])} ({point['n']}) |")
    return "\n".join(lines)


def metrics_table(data: Mapping[str, Any], part: str) -> str:
    lines = [
        "| monitor | SR_m [95% CI] (n) | none | subtask | path | Hz (median, one core) |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for name, entry in data["models"].items():
        mon = (entry.get(part) or {}).get("monitor")
        if mon is None:
            continue
        recall = mon["class_recall"]
        per = [f"{pct(recall[c]['rate'])}{interval(recall[c]['ci'])} ({recall[c]['n']})" for c in CLASSES]
        median = mon.get("L_median")
        freq = None if not median else 1 / median
        lines.append(f"| {name} | {pct(mon['SR'])}{interval(mon['SR_ci'])} ({mon['SR_n']}) | {' | '.join(per)} | {hz(freq)} |")
    lines.append("| chance (uniform answer) | 33.3% | - | - | - | - |")
    return "\n".join(lines)


def decider_table(data: Mapping[str, Any], part: str) -> str:
    lines = ["| decider | SR_sa [95% CI] (n) | SR_pa [95% CI] (n) |", "|---|---:|---:|"]
    for name, entry in data["models"].items():
        cells = []
        for role, key in (("subtask_adapter", "SR"), ("path_adapter", "SR")):
            got = (entry.get(part) or {}).get(role)
            cells.append("-" if got is None else f"{pct(got[key])}{interval(got.get(f'{key}_ci'))} ({got.get(f'{key}_n')})")
        if cells != ["-", "-"]:
            lines.append(f"| {name} | {cells[0]} | {cells[1]} |")
    chance = []
    for role in ("subtask_adapter", "path_adapter"):
        got = [(e.get(part) or {}).get(role) for e in data["models"].values()]
        chance.append(next((pct(g["chance"]) for g in got if g and g.get("chance") is not None), "-"))
    lines.append(f"| chance (uniform pick from the listed options) | {chance[0]} | {chance[1]} |")
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--selection", default=None, help="a selection.json (monta.training.monitor_select)")
    parser.add_argument("--metrics", default=None, help="an evaluate-modules metrics.json")
    parser.add_argument("--part", default="held_out", help="the metrics part: held_out, human, ...")
    args = parser.parse_args(argv)
    if args.selection:
        data = json.loads(Path(args.selection).read_text())
        print(f"chosen: {data['chosen']} ({data['rule']})\n")
        print(selection_table(data) + "\n")
        print(curve_table(data) + "\n")
    if args.metrics:
        data = json.loads(Path(args.metrics).read_text())
        print(metrics_table(data, args.part) + "\n")
        print(decider_table(data, args.part))
    if not (args.selection or args.metrics):
        print("give --selection and/or --metrics", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
