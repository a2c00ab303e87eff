"""``overcooked-pz render LAYOUT``: a layout's start as a PNG (and as text with ``--ansi``)."""

from __future__ import annotations

import argparse

from overcooked_pz.errors import UserError
from overcooked_pz.layout import load_layout
from overcooked_pz.render import render_ansi, render_rgb, save_png
from overcooked_pz.rules import initial_state


class RenderArgumentError(UserError):
    """A render option out of range."""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "render",
        help="draw a layout's starting state",
        description="Draw a layout's starting state as a PNG; --ansi also prints it as text.",
    )
    parser.add_argument("layout", metavar="LAYOUT", help="a shipped layout name or a .layout/.yaml file")
    parser.add_argument("--out", default=None, help="PNG to write (default kitchen.png; with --ansi alone, none)")
    parser.add_argument("--tile", type=int, default=40, help="pixels per grid cell (default 40)")
    parser.add_argument("--ansi", action="store_true", help="print the text rendering to stdout")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    if args.tile < 8 or args.tile > 400:
        raise RenderArgumentError(f"--tile: {args.tile} is out of range (8 to 400 pixels)")
    layout = load_layout(args.layout)
    state = initial_state(layout)
    if args.ansi:
        print(render_ansi(layout, state))
    out = args.out if args.out is not None or args.ansi else "kitchen.png"
    if out is not None:
        frame = render_rgb(layout, state, tile=args.tile)
        path = save_png(frame, out)
        print(f"wrote {path} ({frame.shape[1]}x{frame.shape[0]} pixels, layout {layout.name})")
    return 0
