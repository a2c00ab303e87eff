"""``overcooked-pz calibrate-monitor``: the embedding monitor's threshold, picked on a validation split."""

from __future__ import annotations

import argparse
import json


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "calibrate-monitor",
        help="pick the embedding monitor's threshold on validation frames and save it with its examples",
        description=(
            "Embed the labelled example frames (oracle labels), choose the similarity-margin threshold "
            "with the best balanced accuracy on the validation frames, and save the monitor (examples and "
            "threshold) to OUT, loadable as monitor: {kind: embedding, path: OUT}."
        ),
    )
    parser.add_argument("--frames", required=True, metavar="VAL_DIR", help="validation frames (e.g. DIR/val)")
    parser.add_argument("--examples", required=True, metavar="TRAIN_DIR", help="example frames (e.g. DIR/train)")
    parser.add_argument("--out", required=True, metavar="DIR", help="where the calibrated monitor goes")
    parser.add_argument(
        "--backend", default=None, help="embedding backend spec, e.g. embedding or embedding:PATH (default MiniLM)"
    )
    parser.add_argument("--limit", type=int, default=None, help="use at most N frames of each folder")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from monta.training.calibrate import calibrate_monitor

    summary = calibrate_monitor(args.frames, args.examples, args.out, backend=args.backend, limit=args.limit)
    print(json.dumps(summary, indent=1))
    return 0
