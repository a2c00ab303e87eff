"""``overcooked-pz report RESULTS``: the score table, summary.csv and plots of a results file."""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.harness.bounds import UPPER_BOUNDS, bound_report, parse_bound
from overcooked_pz.harness.comparisons import paired_over_layouts_text, share_of_table
from overcooked_pz.harness.config import load_config, parse_fluency_range
from overcooked_pz.harness.gain import FluencyRule, GainSettings, gain_section
from overcooked_pz.harness.population import pooled_records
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
    compare = parser.add_argument_group("comparisons (each adds a section to the table and report.md)")
    compare.add_argument(
        "--share-of",
        default=None,
        metavar="TEAM",
        help="every team's score as a share of TEAM's: ratio of means, 95%% paired bootstrap over seeds, per "
        "layout and over all layouts (e.g. MonTA-oracle+GA)",
    )
    compare.add_argument(
        "--paired-over-layouts",
        nargs=2,
        action="append",
        default=[],
        metavar=("TEAM", "OTHER"),
        help="TEAM minus OTHER paired over the layouts both played (95%% bootstrap over layouts), and TEAM as a "
        "share of OTHER; repeatable",
    )
    compare.add_argument(
        "--bound",
        action="append",
        default=[],
        metavar="TEAM>=RIVAL,...",
        help="check that TEAM scores at least the best RIVAL on every layout (within 5%% or 10 points); repeatable",
    )
    compare.add_argument(
        "--upper-bounds",
        action="store_true",
        help="the bounds experiments/upper_bounds checks: "
        + "; ".join(str(b) for b in UPPER_BOUNDS),
    )
    compare.add_argument(
        "--gain",
        action="store_true",
        help="the adaptation-gain section: beside every non-trivial team the fluency rule, the best trivial team "
        "per layout in hindsight and, with --ablation, the gain over its strategy-only ablation (paired intervals)",
    )
    compare.add_argument(
        "--ablation",
        action="append",
        default=[],
        metavar="TEAM=ABLATION",
        help="with --gain: ABLATION is TEAM with the same whole-game pick and adapters off; repeatable",
    )
    compare.add_argument(
        "--pool-population",
        action="store_true",
        help="each population team as one team (its base name), the members pooled per kitchen, in --gain, "
        "--paired-over-layouts, --share-of and the bounds",
    )
    compare.add_argument(
        "--fluency-rule",
        default=None,
        metavar="BELOW,OTHERWISE",
        help="with --gain: the rule's teams (default park+GA,GA+GA; the threshold stays 0.45)",
    )
    select = parser.add_argument_group("which episodes")
    select.add_argument(
        "--first-seeds", type=int, default=None, metavar="N", help="only seeds below N (compare sweeps on their common seeds)"
    )
    select.add_argument(
        "--without-layouts", nargs="+", default=[], metavar="LAYOUT", help="leave these layouts out of every table"
    )
    select.add_argument(
        "--fluency",
        default=None,
        metavar="LO:HI",
        help="only layouts whose teaming fluency lies in LO:HI (as a sweep's layouts: {fluency: LO:HI})",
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


def select_records(
    records: list[dict[str, Any]], first_seeds: int | None, without: list[str], fluency: str | None = None
) -> list[dict[str, Any]]:
    """The episodes the options keep; one line when none is left (a typo in a layout name, say)."""
    if first_seeds is not None and first_seeds < 1:
        raise UserError(f"--first-seeds: expected a positive number of seeds, got {first_seeds}")
    layouts = {str(r["layout"]) for r in records}
    unknown = [name for name in without if name not in layouts]
    if unknown:
        raise UserError(f"--without-layouts: no layout {unknown[0]!r} in the results")
    band = parse_fluency_range(fluency, "--fluency") if fluency is not None else None

    def in_band(record: dict[str, Any]) -> bool:
        value = record.get("fluency")
        return band is None or (value is not None and band[0] - 1e-9 <= float(value) <= band[1] + 1e-9)

    kept = [
        r
        for r in records
        if (first_seeds is None or int(r["seed"]) < first_seeds) and str(r["layout"]) not in without and in_band(r)
    ]
    if not kept:
        raise UserError("no episodes left after --first-seeds, --without-layouts and --fluency")
    return kept


def comparison_sections(records: list[dict[str, Any]], args: argparse.Namespace) -> list[str]:
    """The Markdown sections the comparison options ask for, in the options' order."""
    sections = []
    if args.pool_population:
        records = pooled_records(records)
    if args.share_of:
        sections.append(share_of_table(records, args.share_of, seed=args.seed))
    sections += [paired_over_layouts_text(records, a, b, seed=args.seed) for a, b in args.paired_over_layouts]
    bounds = [*(UPPER_BOUNDS if args.upper_bounds else ()), *(parse_bound(spec) for spec in args.bound)]
    if bounds:
        option = "--upper-bounds" if args.upper_bounds and not args.bound else "--bound"
        sections.append(bound_report(records, bounds, seed=args.seed, option=option))
    if args.gain or args.ablation:
        settings = gain_settings(records, args.ablation, args.fluency_rule)
        sections.append(gain_section(records, settings, seed=args.seed))
    return sections


def gain_settings(records: list[dict[str, Any]], specs: list[str], rule: str | None = None) -> GainSettings:
    """``--ablation TEAM=ABLATION`` options and ``--fluency-rule BELOW,OTHERWISE`` -> settings, teams checked."""
    ablations = {}
    for spec in specs:
        team, sep, ablation = spec.partition("=")
        if not sep or not team or not ablation:
            raise UserError(f"--ablation: expected TEAM=ABLATION, got {spec!r}")
        ablations[team] = ablation
    settings = GainSettings(ablations=ablations)
    if rule is not None:
        below, sep, otherwise = rule.partition(",")
        if not sep or not below or not otherwise:
            raise UserError(f"--fluency-rule: expected BELOW,OTHERWISE (two team names), got {rule!r}")
        settings = replace(settings, rule=FluencyRule(below, otherwise))
    teams = list(dict.fromkeys(str(r["team"]) for r in records))
    for team, ablation in ablations.items():
        for name in (team, ablation):
            if name not in teams:
                raise UserError(f"--ablation: no team {name!r} in the results (teams: {', '.join(teams)})")
    return settings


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
    records = select_records(load_records(path), args.first_seeds, args.without_layouts, args.fluency)
    sections = comparison_sections(records, args)
    hashes = sorted({str(r.get("config_hash")) for r in records})
    if len(hashes) > 1:
        print(
            f"note: {path} mixes {len(hashes)} config hashes ({', '.join(hashes)}: different horizons or "
            "dynamics); rows pool them",
            file=sys.stderr,
        )
    out = Path(args.out) if args.out else default_report_dir(path)
    title = path.parent.name if path.stem == "results" else path.stem
    report = write_report(records, out, title=title, baseline=args.baseline, seed=args.seed, ceiling=args.ceiling, sections=sections)
    print(report.table)
    print()
    print("wrote " + ", ".join(str(f) for f in report.files))
    return 0
