"""``overcooked-pz study``: serve the instruction-rating study; ``study report``: its table and chart."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from overcooked_pz.errors import UserError


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "study",
        help="rate the agent's instructions on benchmark frames in the browser (and report)",
        description=(
            "Serve a page showing each frame with the agent's instruction, asking for 1-5 ratings "
            "of reasonability and consistency; ratings go to --db. "
            "'study report --db DB' prints mean (sd) per frame and saves a bar chart."
        ),
    )
    parser.add_argument("--frames", help="a frame file or a folder of frame files (YAML/JSON)")
    parser.add_argument(
        "--instructions",
        help="instructions to rate instead of the oracle's: YAML/JSON {frame id: text} or JSONL {id, instruction}",
    )
    parser.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    parser.add_argument("--port", type=int, default=8001, help="port (default 8001)")
    parser.add_argument("--db", default="study.sqlite", help="SQLite file for the ratings (default study.sqlite)")
    from overcooked_pz.cli.play import _add_access_arguments

    _add_access_arguments(parser)
    parser.set_defaults(func=run)
    sub = parser.add_subparsers(dest="study_command", metavar="SUBCOMMAND")
    report = sub.add_parser(
        "report",
        help="the ratings table (mean (sd) per frame) and a bar chart",
        description="Print the ratings table and save ratings.png (and ratings.md) in --out.",
    )
    report.add_argument(
        "--db",
        dest="report_db",
        default=None,
        help="the study's SQLite file, relative to the current folder (default: study's --db, study.sqlite)",
    )
    report.add_argument(
        "--out", default=None, help="folder for ratings.png and ratings.md (default: next to the database)"
    )
    report.set_defaults(func=run_report)


def run(args: argparse.Namespace) -> int:
    if not args.frames:
        raise UserError("--frames: give a frame file or folder (or use 'study report')")
    try:
        import aiohttp  # noqa: F401 - the server's dependency, checked before anything starts
    except ImportError:
        raise UserError("the study server needs aiohttp: pip install 'overcooked-pz[web]'") from None
    from overcooked_pz.web.guard import Access, banner_url
    from overcooked_pz.web.serving import serve
    from overcooked_pz.web.study import StudyConfig, make_study_app

    access = Access.for_host(args.host, args.allow_origin, args.token, args.allow_host)
    app = make_study_app(StudyConfig(args.frames, args.db, args.instructions), access=access)
    url, warning = banner_url(args.host, args.port, "/study", access)
    if warning:
        print(f"overcooked-pz study: {warning}")
    print(f"overcooked-pz study: open {url} (ratings go to {args.db}); Ctrl+C stops", flush=True)
    stopped_by = serve(app, args.host, args.port)
    print(f"overcooked-pz study: stopped on {stopped_by}; ratings are in {args.db}", flush=True)
    return 0


def run_report(args: argparse.Namespace) -> int:
    from overcooked_pz.web.study import plot_ratings, ratings_table, summarize_ratings

    db = Path(args.report_db or args.db)  # 'study --db X report' means X too
    if not db.is_file():
        raise UserError(f"{db}: no such database (looked in {db.resolve().parent}; give --db PATH)")
    skipped: list[str] = []
    rows = summarize_ratings(db, skipped=skipped)
    for line in skipped:
        print(f"overcooked-pz study report: skipped {line}", file=sys.stderr)
    if not rows:
        raise UserError(f"{db}: no ratings yet")
    table = ratings_table(rows)
    print(table)
    out = Path(args.out) if args.out else db.resolve().parent
    out.mkdir(parents=True, exist_ok=True)
    (out / "ratings.md").write_text(table + "\n")
    chart = plot_ratings(rows, out / "ratings.png")
    print(f"\nwrote {out / 'ratings.md'} and {chart}")
    return 0
