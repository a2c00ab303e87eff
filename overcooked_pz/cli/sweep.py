"""``overcooked-pz sweep CONFIG.yaml``: run a sweep (resuming), then print its report table."""

from __future__ import annotations

import argparse
import signal
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path
from types import FrameType

from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import SweepConfig, load_config
from overcooked_pz.harness.executors import EXECUTORS, SweepInterrupted, run_sweep
from overcooked_pz.harness.fresh import kitchens_table
from overcooked_pz.harness.gain import gain_section
from overcooked_pz.harness.keys import record_key
from overcooked_pz.harness.population import base_teams, pooled_records
from overcooked_pz.harness.report import default_report_dir, write_report
from overcooked_pz.harness.results import load_records
from overcooked_pz.harness.runner import episodes


def _positive(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "sweep",
        help="run teams x layouts x seeds x clocks from a YAML config",
        description=(
            "Run every episode of a sweep config not yet in its results file (JSON Lines; a rerun "
            "resumes), then write the report (report.md, summary.csv, plots) next to the results "
            "and print the score table."
        ),
    )
    parser.add_argument("config", metavar="CONFIG", help="sweep YAML (e.g. configs/quickstart.yaml)")
    parser.add_argument(
        "--workers",
        type=_positive,
        default=1,
        help="processes to run episodes on (default 1; >1 implies --executor process)",
    )
    parser.add_argument(
        "--executor",
        choices=EXECUTORS,
        default=None,
        help="serial (default), process, or ray (address from the config or RAY_ADDRESS)",
    )
    parser.add_argument(
        "--kitchen-seeds",
        nargs="+",
        type=int,
        default=None,
        metavar="SEED",
        help="draw the config's generated kitchens (layouts: {generate: ...}) from these seeds instead, one per "
        "group; results go to kitchen_seeds_S1_S2/ under the config's output folder",
    )
    parser.add_argument("--output", default=None, help="results file (default: the config's output)")
    parser.add_argument("--limit", type=_positive, default=None, help="run at most N unfinished episodes")
    parser.add_argument(
        "--teams",
        nargs="+",
        default=None,
        metavar="TEAM",
        help="run (and report) only these teams of the config; their episodes are the full sweep's, so "
        "the full sweep later skips them",
    )
    parser.add_argument(
        "--report-dir",
        default=None,
        help="where the report goes (default: 'report' beside results.jsonl, else RESULTS_report)",
    )
    parser.add_argument("--no-report", action="store_true", help="skip the report at the end")
    parser.add_argument("--dry-run", action="store_true", help="validate the config and its backend specs (models resolved, not loaded), list the episodes to run")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    config = select_teams(load_config(args.config, args.kitchen_seeds), args.teams)
    executor = args.executor or ("process" if args.workers > 1 else "serial")
    if executor == "serial" and args.workers > 1:
        raise UserError("--workers: needs --executor process or ray (serial runs one episode at a time)")
    output = Path(args.output or config.output)
    if args.dry_run:
        return _dry_run(config, output, args.limit)
    try:
        with _sigterm_as_interrupt():
            summary = run_sweep(
                config,
                output=str(output),
                executor=executor,
                workers=args.workers,
                limit=args.limit,
                progress=None if args.quiet else sys.stderr,
            )
    except SweepInterrupted as stop:
        print(
            f"overcooked-pz sweep: {stop.reason}: stopped; {stop.ran} episode(s) finished in this run"
            f" are saved in {stop.path}; rerun the same command to resume",
            file=sys.stderr,
        )
        return 143 if stop.reason == "SIGTERM" else 130
    print(
        f"{config.name}: ran {summary.ran} episodes in {summary.wall_s:.1f}s ({summary.skipped} already finished, {summary.total} in the config) -> {summary.path}"
    )
    if args.no_report:
        return 0
    keys = {spec.key for spec in episodes(config)}
    records = [r for r in load_records(output) if record_key(r) in keys]
    out_dir = args.report_dir or default_report_dir(output)
    report = write_report(records, out_dir, title=config.name, ceiling=config.ceiling, sections=sweep_sections(config, records))
    print()
    print(report.table)
    print()
    print("wrote " + ", ".join(str(f) for f in report.files))
    return 0


def sweep_sections(config: SweepConfig, records: list[dict]) -> list[str]:
    """The report sections a config asks for: its generated kitchens and the adaptation gain."""
    sections = [kitchens_table(config.kitchens)] if config.kitchens else []
    if config.gain is not None:
        named = {config.gain.rule.below, config.gain.rule.otherwise, *config.gain.ablations, *config.gain.ablations.values()}
        teams = {str(r.get("team")) for r in records}
        sections.append(gain_section(pooled_records(records) if named - teams else records, config.gain))
    return sections


def select_teams(config: SweepConfig, names: list[str] | None) -> SweepConfig:
    """The config with only the named teams (episode keys do not depend on the other teams); a
    population's base team (``park+HL``) names all its members (``park+HL@humanlike.slow``, ...)."""
    if not names:
        return config
    known = [team.name for team in config.teams]
    base = base_teams(known)
    unknown = [name for name in names if name not in known and name not in base.values()]
    if unknown:
        shown = list(dict.fromkeys(base.get(name, name) for name in known))
        raise UserError(f"--teams: no team {unknown[0]!r} in {config.name} (teams: {', '.join(shown)})")
    chosen = set(names)
    ceiling = config.ceiling if config.ceiling in chosen else None  # its share table needs the ceiling team
    teams = tuple(team for team in config.teams if team.name in chosen or base.get(team.name) in chosen)
    return replace(config, teams=teams, ceiling=ceiling)


@contextmanager
def _sigterm_as_interrupt() -> Iterator[None]:
    """SIGTERM stops a sweep as Ctrl-C does (workers ended, finished records kept, one line)."""

    def handler(signum: int, frame: FrameType | None) -> None:
        raise KeyboardInterrupt("SIGTERM")

    try:
        previous = signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread: leave signals alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _dry_run(config, output: Path, limit: int | None) -> int:
    from monta.backends.registry import backend_specs, check_backend
    from overcooked_pz.harness.executors import pending_specs
    from overcooked_pz.harness.results import ResultsFile

    checked = 0
    for t, team in enumerate(config.teams):
        for p, partner in enumerate(team.partners):
            for where, spec in backend_specs(partner.params, f"teams[{t}].partners[{p}].params"):
                check_backend(spec, where=where)
                checked += 1
    pending = pending_specs(config, ResultsFile(output), limit)
    todo, skipped = pending.todo, pending.skipped
    print(
        f"{config.name}: {config.num_episodes} episodes ({len(config.teams)} teams x {len(config.layouts)} layouts x {len(config.clocks)} clocks x {len(config.seeds)} seeds), config hash {config.config_hash}"
    )
    print(f"{checked} backend spec(s) resolved offline (no weights loaded)")
    print(f"{skipped} already in {output}; {len(todo)} to run")
    for line in pending.changed:
        print(f"  note: {line}")
    for spec in todo:
        print(f"  {spec.team.name}  {spec.layout}  seed {spec.seed}  {spec.clock.label}")
    return 0
