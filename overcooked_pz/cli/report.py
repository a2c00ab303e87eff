"""``overcooked-pz report RESULTS``: the score table, summary.csv and plots of a results file."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import load_config
from overcooked_pz.harness.report import default_report_dir, write_report
from overcooked_pz.harness.results import load_records


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "report",
        help="summarize a results file: table, CSV, plots",
        description=(
            "Print the mean ± std score per team and layout (layouts by teaming fluency, most fluent "
            "first) as Markdown, then the mean with its seeded 95% bootstrap interval and n, marked where "
            "it differs significantly from --baseline (paired permutation test), and write report.md, "
            "summary.csv, score_vs_fluency.png, score_against_fluency.png (4+ layouts) and, when "
            "policies recorded latencies, latency_hist.png."
        ),
    )
    parser.add_argument(
        "results",
        metavar="RESULTS",
        help="a results .jsonl file written by 'overcooked-pz sweep', or its folder (reads FOLDER/results.jsonl)",
    )
    parser.add_argument(
        "--out", default=None, help="report folder (default: 'report' beside results.jsonl, else RESULTS_report)"
    )
    parser.add_argument(
        "--baseline",
        default=None,
        metavar="TEAM",
        help="team the significance marks compare against (default: GA+GA if present, else the first team)",
    )
    parser.add_argument("--seed", type=int, default=0, help="seed of the bootstrap and permutation resampling (default 0)")
    parser.add_argument(
        "--ceiling", default=None, metavar="TEAM", help="also report every score as a share of this team's (e.g. joint)"
    )
    parser.set_defaults(func=run)


def results_in(path: Path) -> Path:
    """``FOLDER`` -> ``FOLDER/results.jsonl`` (what a sweep writes), or one line saying exactly
    what the folder lacks and which results files it does hold."""
    if not path.is_dir():
        return path
    inside = path / "results.jsonl"
    if inside.is_file():
        return inside
    found = sorted(p.name for p in path.glob("*.jsonl") if p.is_file())
    hint = (
        f"it holds {', '.join(found[:4])}{f' and {len(found) - 4} more' if len(found) > 4 else ''}: "
        f"give one, e.g. overcooked-pz report {path / found[0]}"
        if found
        else "it holds no .jsonl file; run 'overcooked-pz sweep CONFIG' first"
    )
    raise UserError(f"{path}: a folder without results.jsonl; {hint}")


def check_results_path(path: Path) -> None:
    """One line for a file that is no results file at all (a sweep config, say), not a warning per line."""
    if not path.is_file():
        return  # load_records says so
    if path.suffix in (".yaml", ".yml"):
        hint = f"run 'overcooked-pz sweep {path}', then report its output"
        try:
            output = Path(load_config(path).output)
            if output.is_file():
                hint = f"its results are in {output}: overcooked-pz report {output}"
        except UserError:
            pass
        raise UserError(f"{path}: this is a config, not a results file; {hint}")
    with path.open("rb") as f:
        first = next((line.strip() for line in f if line.strip()), b"")
    if first and not first.startswith(b"{"):
        raise UserError(f"{path}: not a results file (JSON Lines, one episode per line, as 'overcooked-pz sweep' writes)")


def run(args: argparse.Namespace) -> int:
    path = results_in(Path(args.results))
    check_results_path(path)
    records = load_records(path)
    hashes = sorted({str(r.get("config_hash")) for r in records})
    if len(hashes) > 1:
        print(
            f"note: {path} mixes {len(hashes)} config hashes ({', '.join(hashes)}: different horizons or "
            "dynamics); rows pool them",
            file=sys.stderr,
        )
    out = Path(args.out) if args.out else default_report_dir(path)
    title = path.parent.name if path.stem == "results" else path.stem
    report = write_report(records, out, title=title, baseline=args.baseline, seed=args.seed, ceiling=args.ceiling)
    print(report.table)
    print()
    print("wrote " + ", ".join(str(f) for f in report.files))
    return 0
