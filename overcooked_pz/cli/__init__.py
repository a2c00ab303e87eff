"""``overcooked-pz``: one command with sub-commands, each in its own module of this package.

A sub-command module defines ``add_parser(subparsers)``, which registers its parser and sets
``func`` to a callable taking the parsed arguments and returning an exit status.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.metadata
import logging
import os
import sys
from collections.abc import Callable, Sequence

from overcooked_pz.errors import UserError

COMMANDS = (
    "demo",
    "render",
    "sweep",
    "report",
    "copy-episodes",
    "replay",
    "layouts",
    "play",
    "study",
    "scenarios",
    "evaluate-modules",
    "train-monitor",
    "calibrate-monitor",
    "train-chooser",
    "train-modes",
    "crossfit-chooser",
    "train-ppo",
    "human-data",
    "train-bc",
    "partners",
)
"""Sub-command modules, in the order ``--help`` lists them."""


def _version() -> str:
    """The installed distribution's version (the package's own when run from a checkout)."""
    try:
        return importlib.metadata.version("overcooked-pz")
    except importlib.metadata.PackageNotFoundError:
        from overcooked_pz import __version__

        return __version__


def _print_help(parser: argparse.ArgumentParser) -> Callable[[argparse.Namespace], int]:
    def show(args: argparse.Namespace) -> int:
        parser.print_help()
        return 0

    return show


def _finish(parser: argparse.ArgumentParser) -> None:
    """Every (sub-)sub-command gets a description (its help line when it has none), and a command
    whose action is missing prints its help instead of a usage error."""
    for action in parser._actions:
        if not isinstance(action, argparse._SubParsersAction):
            continue
        helps = {choice.dest: choice.help for choice in action._choices_actions}
        for name, child in action.choices.items():
            if child.description is None and helps.get(name):
                text = str(helps[name])
                child.description = text[0].upper() + text[1:] + ("" if text.endswith(".") else ".")
            _finish(child)
        if action.required and parser.get_default("func") is None:
            action.required = False
            parser.set_defaults(func=_print_help(parser))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="overcooked-pz",
        description="Overcooked-AI's kitchen for human-robot teaming research.",
        epilog="'overcooked-pz COMMAND -h' shows a command's options.",
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress details")
    parser.add_argument("--version", action="version", version=f"overcooked-pz {_version()}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"overcooked_pz.cli.{name.replace('-', '_')}").add_parser(sub)
    _finish(parser)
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
    except BrokenPipeError:  # e.g. piped into head: the reader has all it wants
        sys.stderr = sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - keep the exit quiet
        return 0
    except KeyboardInterrupt:
        print(f"overcooked-pz {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
