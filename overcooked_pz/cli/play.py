"""``overcooked-pz play``: play in the browser with an agent partner; ``play export``: the
recorded games as a results file for ``report`` and ``replay``."""

from __future__ import annotations

import argparse
from typing import Any

import yaml

from overcooked_pz.errors import UserError


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "play",
        help="play in the browser with an agent partner (and export recorded games)",
        description=(
            "Serve the kitchen on a local web page: you are the green cook, the agent partner is "
            "blue. Arrow keys move, space interacts. Every game is recorded in --db. "
            "'play export DB --out games.jsonl' writes the recorded games as a results file."
        ),
    )
    parser.add_argument(
        "--layout", default="cramped_room", help="default layout (a page may ask for another with ?layout=NAME)"
    )
    parser.add_argument(
        "--partner", default="greedy", help="the agent: a registry name or module:Class (default greedy)"
    )
    parser.add_argument(
        "--partner-param",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a partner parameter (YAML value); repeatable",
    )
    parser.add_argument(
        "--host",
        default="127.0.0.1",
        help="address to listen on (default 127.0.0.1, this machine only; any other needs the printed token)",
    )
    parser.add_argument("--port", type=int, default=8000, help="port (default 8000)")
    parser.add_argument("--tick-hz", type=float, default=6.0, help="game ticks a second (default 6)")
    parser.add_argument("--horizon", type=int, default=400, help="ticks per game (default 400)")
    parser.add_argument("--db", default="games.sqlite", help="SQLite file recording every game (default games.sqlite)")
    parser.add_argument(
        "--grace", type=float, default=60.0, help="seconds a game waits for a dropped page to come back (default 60)"
    )
    parser.add_argument("--max-sessions", type=int, default=64, help="most games at once (default 64)")
    parser.add_argument(
        "--max-sessions-per-client", type=int, default=8, help="most games one client address holds (default 8)"
    )
    _add_access_arguments(parser)
    parser.set_defaults(func=run)
    sub = parser.add_subparsers(dest="play_command", metavar="SUBCOMMAND")
    export = sub.add_parser(
        "export",
        help="write recorded games as a results JSONL file",
        description="Write the games in DB as harness results records (one per game, with the trajectory).",
    )
    export.add_argument("db", metavar="DB", help="the SQLite file 'play' recorded into")
    export.add_argument("--out", default="games.jsonl", help="results file to write (default games.jsonl)")
    export.add_argument(
        "--status",
        action="append",
        default=None,
        choices=("finished", "abandoned", "interrupted", "running"),
        help="export games with this status (repeatable; default finished)",
    )
    export.add_argument(
        "--include-aborted",
        action="store_true",
        help="also export games cut off by a server crash (marked 'aborted' at the next start)",
    )
    export.set_defaults(func=run_export)


def _add_access_arguments(parser: argparse.ArgumentParser) -> None:
    try:
        from overcooked_pz.web.guard import add_arguments
    except ImportError:  # no aiohttp: 'play' says so when run
        return
    add_arguments(parser)


def parse_params(pairs: list[str]) -> dict[str, Any]:
    """``KEY=VALUE`` pairs, values read as YAML (``noise=0.1`` is a float)."""
    out: dict[str, Any] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key.strip():
            raise UserError(f"--partner-param: expected KEY=VALUE, got {pair!r}")
        try:
            out[key.strip()] = yaml.safe_load(value)
        except yaml.YAMLError as exc:
            raise UserError(f"--partner-param {key}: cannot read value {value!r}: {exc}") from None
    return out


def run(args: argparse.Namespace) -> int:
    try:
        import aiohttp  # noqa: F401 - the server's dependency, checked before anything starts
    except ImportError:
        raise UserError("the play server needs aiohttp: pip install 'overcooked-pz[web]'") from None
    from overcooked_pz.web.games import GameConfig
    from overcooked_pz.web.guard import Access, banner_url
    from overcooked_pz.web.server import ServerConfig, make_app
    from overcooked_pz.web.serving import serve

    game = GameConfig(args.layout, args.partner, parse_params(args.partner_param), args.tick_hz, args.horizon)
    access = Access.for_host(args.host, args.allow_origin, args.token, args.allow_host)
    config = ServerConfig(
        game,
        args.db,
        grace_s=args.grace,
        max_sessions=args.max_sessions,
        max_sessions_per_client=args.max_sessions_per_client,
        access=access,
    )
    app = make_app(config)
    url, warning = banner_url(args.host, args.port, "/", access)
    if warning:
        print(f"overcooked-pz play: {warning}")
    print(
        f"overcooked-pz play: open {url} (layout {args.layout}, partner {args.partner}; games go to {args.db});"
        " Ctrl+C stops",
        flush=True,
    )
    stopped_by = serve(app, args.host, args.port)
    print(f"overcooked-pz play: stopped on {stopped_by}; {_games_note(args.db)}", flush=True)
    return 0


def _games_note(db: str) -> str:
    """What the database holds now, e.g. ``3 game(s) in games.sqlite (2 finished, 1 interrupted)``."""
    from overcooked_pz.web.recording import count_games

    try:
        counts = count_games(db)
    except UserError:
        return f"no games recorded in {db}"
    parts = ", ".join(f"{v} {k}" for k, v in sorted(counts.items()))
    return f"{sum(counts.values())} game(s) in {db}" + (f" ({parts})" if parts else "")


def run_export(args: argparse.Namespace) -> int:
    import sys

    from overcooked_pz.web.recording import count_games, export_jsonl

    statuses = tuple(args.status or ("finished",)) + (("aborted",) if args.include_aborted else ())
    skipped: list[str] = []
    n = export_jsonl(args.db, args.out, statuses, skipped=skipped)
    for line in skipped:
        print(f"overcooked-pz play export: skipped {line}", file=sys.stderr)
    left = {k: v for k, v in sorted(count_games(args.db).items()) if k not in statuses}
    note = (
        f" ({', '.join(f'{v} {k}' for k, v in left.items())} not exported; see --status, --include-aborted)"
        if left
        else ""
    )
    bad = f"; {len(skipped)} unreadable game(s) skipped" if skipped else ""
    print(f"wrote {n} game(s) to {args.out}{note}{bad}")
    return 0
