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
        "--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1, this machine only)"
    )
    parser.add_argument("--port", type=int, default=8000, help="port (default 8000)")
    parser.add_argument("--tick-hz", type=float, default=6.0, help="game ticks a second (default 6)")
    parser.add_argument("--horizon", type=int, default=400, help="ticks per game (default 400)")
    parser.add_argument("--db", default="games.sqlite", help="SQLite file recording every game (default games.sqlite)")
    parser.add_argument(
        "--grace", type=float, default=60.0, help="seconds a game waits for a dropped page to come back (default 60)"
    )
    parser.add_argument("--max-sessions", type=int, default=64, help="most games at once (default 64)")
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
    export.set_defaults(func=run_export)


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
        from aiohttp import web
    except ImportError:
        raise UserError("the play server needs aiohttp: pip install 'overcooked-pz[web]'") from None
    from overcooked_pz.web.games import GameConfig
    from overcooked_pz.web.server import ServerConfig, make_app

    game = GameConfig(args.layout, args.partner, parse_params(args.partner_param), args.tick_hz, args.horizon)
    config = ServerConfig(game, args.db, grace_s=args.grace, max_sessions=args.max_sessions)
    app = make_app(config)
    shown = "127.0.0.1" if args.host in ("0.0.0.0", "::") else args.host
    print(
        f"overcooked-pz play: open http://{shown}:{args.port}/ (layout {args.layout}, partner {args.partner}; games go to {args.db})"
    )
    web.run_app(app, host=args.host, port=args.port, print=None)
    return 0


def run_export(args: argparse.Namespace) -> int:
    from overcooked_pz.web.recording import export_jsonl

    statuses = tuple(args.status or ("finished",))
    n = export_jsonl(args.db, args.out, statuses)
    print(f"wrote {n} game(s) to {args.out} (status {', '.join(statuses)})")
    others = _other_games(args.db, statuses)
    if others:
        counts = ", ".join(f"{count} {status}" for status, count in others.items())
        print(f"not exported: {counts} (add e.g. --status {next(iter(others))} to include them)")
    return 0


def _other_games(db_path: str, statuses: tuple[str, ...]) -> dict[str, int]:
    """Games left out of the export, counted by status (abandoned, interrupted, running)."""
    from overcooked_pz.web.recording import GAME_STATUSES, game_ids, open_existing

    db = open_existing(db_path)
    try:
        counts = {s: len(game_ids(db, (s,))) for s in GAME_STATUSES if s not in statuses}
    finally:
        db.close()
    return {s: n for s, n in counts.items() if n}
