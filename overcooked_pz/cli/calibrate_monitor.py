"""``overcooked-pz calibrate-monitor``: the embedding monitor's threshold, picked on a validation split."""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from typing import Any

from overcooked_pz.progress import Progress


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


EMBED_BATCH = 32
"""Texts embedded per call while the progress display counts them."""


def counted(backend: Any, bar: Progress) -> Any:
    """``backend`` with its ``embed`` split into batches that advance ``bar`` (this object only:
    the command made it, and nothing else embeds with it)."""
    import numpy as np

    embed = backend.embed

    def embed_counted(texts: Sequence[str]) -> Any:
        rows = []
        for start in range(0, len(texts), EMBED_BATCH):
            rows.append(embed(list(texts[start : start + EMBED_BATCH])))
            bar.update(len(rows[-1]))
        return np.concatenate(rows)

    backend.embed = embed_counted
    return backend


def run(args: argparse.Namespace) -> int:
    from monta.backends import make_backend
    from monta.monitors.embedding import DEFAULT_BACKEND
    from monta.training.calibrate import calibrate_monitor
    from overcooked_pz.adaptation.frame import load_frames

    total = sum(len(load_frames(folder)[: args.limit]) for folder in (args.examples, args.frames))
    bar = Progress.on_stderr(total, unit="frames embedded")
    bar.write("loading the embedding model ...")
    try:
        spec = dict(DEFAULT_BACKEND) if args.backend is None else args.backend
        backend = counted(make_backend(spec, where="--backend"), bar)
        bar.restart()
        summary = calibrate_monitor(args.frames, args.examples, args.out, backend=backend, limit=args.limit)
    finally:
        bar.close()
    print(json.dumps(summary, indent=1) if args.json else "\n".join(summary_lines(summary)))
    return 0
