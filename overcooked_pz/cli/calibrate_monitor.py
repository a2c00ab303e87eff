"""``overcooked-pz calibrate-monitor``: the embedding monitor's threshold, picked on a validation split."""

from __future__ import annotations

import argparse
import json
from typing import Any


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
    parser.add_argument("--json", action="store_true", help="print the summary as JSON instead of lines")
    parser.set_defaults(func=run)


def summary_lines(summary: dict[str, Any]) -> list[str]:
    """The calibration summary for a reader: rates as percentages of their n, the threshold to 4 digits."""
    val = summary["validation"]
    shared = summary["shared_layouts"]
    return [
        f"saved the monitor to {summary['out']} (threshold {summary['threshold']:.4g} on the similarity margin)",
        f"validation ({val['adapt']} adapt, {val['none']} none frames): balanced accuracy "
        f"{summary['balanced_accuracy']:.1%}, adapt recall {summary['adapt_recall']:.1%} of {val['adapt']}, "
        f"no-adapt recall {summary['no_adapt_recall']:.1%} of {val['none']}",
        f"examples: {summary['examples']} frames; layouts in both examples and validation: "
        + (", ".join(shared) if shared else "none"),
        f"oracle types on validation: {', '.join(summary['oracle_types'])}",
    ]


def run(args: argparse.Namespace) -> int:
    from monta.training.calibrate import calibrate_monitor

    summary = calibrate_monitor(args.frames, args.examples, args.out, backend=args.backend, limit=args.limit)
    print(json.dumps(summary, indent=1) if args.json else "\n".join(summary_lines(summary)))
    return 0
