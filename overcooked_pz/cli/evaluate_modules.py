"""``overcooked-pz evaluate-modules CONFIG.yaml``: the paper's module table for every model.

The config lists frame sets (paths, or ``{generate: {...}}``) and models, each with up to a
monitor, a subtask adapter and a path adapter given by ``kind`` (built-in ``oracle``/``never`` or
``package.module:factory``). Prints the held-out table (and the training-layout frames apart)
and writes ``metrics.json``, ``table.md`` and ``radar.png``.
"""

from __future__ import annotations

import argparse
import sys

from overcooked_pz.adaptation.evaluate.report import report_markdown, write_outputs
from overcooked_pz.adaptation.evaluate.run import load_eval_config, run_evaluation
from overcooked_pz.progress import Progress


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "evaluate-modules",
        help="score monitors and adapters on frame sets (SR and latency per module)",
        description=(
            "Score each model's monitor (SR_m, L_m), subtask adapter (SR_sa, L_sa) and path adapter "
            "(closed loop: SR_pa, L_pa) against the oracle on the config's frame sets; write metrics.json, "
            "table.md and radar.png."
        ),
    )
    parser.add_argument("config", metavar="CONFIG", help="YAML with sets and models (e.g. configs/modules_oracle.yaml)")
    parser.add_argument("--out", default=None, help="output folder (default: the config's out, else runs/CONFIG-NAME)")
    parser.add_argument(
        "--kitchen-seeds",
        type=int,
        nargs="+",
        default=None,
        metavar="SEED",
        help="draw the config's generated kitchens from these seeds, one per kitchen group (results in OUT/kitchen_seeds_...)",
    )
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    config = load_eval_config(args.config, out=args.out, progress=sys.stderr, kitchen_seeds=args.kitchen_seeds)
    sizes = ", ".join(f"{s.name} ({len(s.frames)})" for s in config.sets)
    held = ", ".join(config.held_out_layouts)
    print(f"evaluating {len(config.models)} model(s) on {sizes}; headline: layouts {held}", file=sys.stderr)
    bar = Progress.on_stderr(len(config.models) * sum(len(s.frames) for s in config.sets), unit="frames")
    bar.write("labelling the frames with the oracle ...")
    results = run_evaluation(config, progress=bar.write, tick=bar.update, ready=bar.restart)
    bar.close()
    files = write_outputs(results, config.out)
    print(report_markdown(results))
    print("wrote " + ", ".join(str(f) for f in files))
    return 0
