"""``overcooked-pz``: one command with sub-commands, each in its own module of this package.

A sub-command module defines ``add_parser(subparsers)``, which registers its parser and sets
``func`` to a callable taking the parsed arguments and returning an exit status.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys
from collections.abc import Sequence

from overcooked_pz.errors import UserError

COMMANDS = (
    "demo",
    "render",
    "sweep",
    "report",
    "replay",
    "layouts",
    "play",
    "study",
    "scenarios",
    "evaluate-modules",
    "train-monitor",
    "calibrate-monitor",
    "train-ppo",
)
"""Sub-command modules, in the order ``--help`` lists them."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="overcooked-pz", description="Overcooked-AI's kitchen for human-robot teaming research."
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress details")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"overcooked_pz.cli.{name.replace('-', '_')}").add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(
        level=logging.INFO if args.verbose else logging.WARNING, format="%(levelname)s %(name)s: %(message)s"
    )
    try:
        return int(args.func(args) or 0)
    except UserError as exc:
        print(f"overcooked-pz {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"overcooked-pz {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
