"""``overcooked-pz report RESULTS``: the score table, summary.csv and plots of a results file."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from overcooked_pz.harness.report import default_report_dir, write_report
from overcooked_pz.harness.results import load_records


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "report",
        help="summarize a results file: table, CSV, plots",
        description=(
            "Print the mean ± std score per team and layout (layouts by teaming fluency, most fluent "
            "first) as Markdown, and write report.md, summary.csv, score_vs_fluency.png and, when "
            "policies recorded latencies, latency_hist.png."
        ),
    )
    parser.add_argument("results", metavar="RESULTS", help="a results .jsonl file written by 'overcooked-pz sweep'")
    parser.add_argument(
        "--out", default=None, help="report folder (default: 'report' beside results.jsonl, else RESULTS_report)"
    )
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    path = Path(args.results)
    records = load_records(path)
    hashes = sorted({str(r.get("config_hash")) for r in records})
    if len(hashes) > 1:
        print(
            f"note: {path} mixes {len(hashes)} config hashes ({', '.join(hashes)}: different horizons or "
            "dynamics); rows pool them",
            file=sys.stderr,
        )
    out = Path(args.out) if args.out else default_report_dir(path)
    report = write_report(records, out, title=path.parent.name if path.stem == "results" else path.stem)
    print(report.table)
    print()
    print("wrote " + ", ".join(str(f) for f in report.files))
    return 0
