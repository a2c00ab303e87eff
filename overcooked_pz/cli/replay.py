"""``overcooked-pz replay RESULTS --episode K --out episode.gif``: draw a recorded episode."""

from __future__ import annotations

import argparse
import sys

from overcooked_pz.harness.replay import load_episode, write_replay


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "replay",
        help="draw a recorded episode as a GIF or a PNG strip",
        description=(
            "Render an episode recorded by a sweep with 'record: true': every tick as a GIF, or "
            "every --every-th tick as one PNG strip."
        ),
    )
    parser.add_argument(
        "source",
        metavar="RESULTS_OR_EPISODE",
        help="a results .jsonl file, or a .json file of one record or trajectory",
    )
    parser.add_argument(
        "--episode", type=int, default=0, help="which record of a results file, counting from 0 (default 0)"
    )
    parser.add_argument("--out", default="episode.gif", help="a .gif or .png path (default episode.gif)")
    parser.add_argument("--fps", type=float, default=6.0, help="GIF frames a second (default 6)")
    parser.add_argument("--every", type=int, default=None, help="draw every N-th tick (default 1 for GIF, 25 for PNG)")
    parser.add_argument("--start", type=int, default=0, help="first tick (default 0)")
    parser.add_argument("--stop", type=int, default=None, help="tick to stop before (default: the end)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    trajectory, about = load_episode(args.source, args.episode)
    every = args.every or (25 if args.out.endswith(".png") else 1)
    path = write_replay(
        trajectory, args.out, fps=args.fps, every=every, start=args.start, stop=args.stop, about=about, progress=sys.stderr
    )
    ticks = len(trajectory["states"][args.start : args.stop : every])
    print(f"wrote {path} ({ticks} frames of {trajectory['layout']})")
    return 0
