"""``overcooked-pz crossfit-chooser``: the cross-fitted chooser sweeps, every benchmark layout
evaluated by a chooser that never saw it.

The 22 benchmark layouts, sorted by teaming fluency, are dealt round-robin into ``--folds`` folds
(so every fold spans the fluency range). Fold k's sweep evaluates the team ``chooser-xfit+GA`` (the
learned chooser, no monitor, a greedy partner) on fold k's layouts only, with a chooser built on
the other benchmark layouts and the 5 classic ones (``build: {exclude: FOLD}``; the sweep's
held-out check refuses anything else). All folds write to ``runs/paper_fluency/results.jsonl``
under the same team name, so ``overcooked-pz report`` shows one held-out row over all 22 layouts.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import yaml

from overcooked_pz.errors import UserError

DEFAULT_OUT = "experiments/paper_fluency_chooser/folds"
HEADER = """# Cross-fitted chooser, fold {k} of {n} (written by overcooked-pz crossfit-chooser; rerun it rather than edit):
# the learned chooser evaluated on this fold's benchmark layouts, built on every other benchmark
# layout and the 5 classic ones. About 8 minutes to build the chooser on first use, then 1 s an episode.
"""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "crossfit-chooser",
        help="write one sweep config per fold: the learned chooser on benchmark layouts it never learned from",
        description=(
            "Deal the 22 benchmark layouts round-robin by teaming fluency into --folds folds and write OUT/fold<k>.yaml: "
            "a sweep of the learned chooser (no monitor, a greedy partner) on fold k, built on every other "
            "benchmark layout and the 5 classic ones. Run each with 'overcooked-pz sweep OUT/fold<k>.yaml'."
        ),
    )
    parser.add_argument("--folds", type=int, default=4, help="number of folds (default 4)")
    parser.add_argument("--seeds", type=int, default=10, help="seeds per layout (default 10)")
    parser.add_argument("--out", default=DEFAULT_OUT, metavar="DIR", help=f"folder of the fold files (default {DEFAULT_OUT})")
    parser.set_defaults(func=run)


def folds(n: int) -> list[list[str]]:
    """The benchmark layouts dealt round-robin by fluency into ``n`` folds."""
    from overcooked_pz.analysis import benchmark_layout_names
    from overcooked_pz.harness.config import layout_fluency

    names = sorted(benchmark_layout_names(), key=lambda name: (layout_fluency(name) or 0.0, name))
    return [names[k::n] for k in range(n)]


def fold_config(k: int, n: int, layouts: list[str], seeds: int) -> dict[str, Any]:
    """Fold ``k`` of ``n``'s sweep: the chooser built on everything but ``layouts``."""
    from monta.training.chooser import DEFAULT_VAL

    val = [name for name in DEFAULT_VAL if name not in layouts]
    chooser = {
        "kind": "learned",
        "path": f"runs/choosers/xfit{n}_fold{k}",
        "build": {"exclude": list(layouts), "val": val},
    }
    return {
        "name": f"paper_fluency_chooser_fold{k}",
        "teams": [
            {
                "name": "chooser-xfit+GA",
                "partners": [{"name": "monta", "params": {"monitor": "never", "chooser": chooser}}, {"name": "greedy"}],
            }
        ],
        "layouts": layouts,
        "seeds": {"n": seeds},
        "clocks": [{"mode": "paused"}],
        "horizon": 400,
        "output": "runs/paper_fluency/results.jsonl",
    }


def run(args: argparse.Namespace) -> int:
    if args.folds < 2:
        raise UserError(f"--folds: expected at least 2, got {args.folds}")
    if args.seeds < 1:
        raise UserError(f"--seeds: expected at least 1, got {args.seeds}")
    out = Path(args.out)
    if not out.is_dir():
        raise UserError(f"--out: {out} is not a folder")
    for k, layouts in enumerate(folds(args.folds)):
        path = out / f"fold{k}.yaml"
        body = yaml.safe_dump(fold_config(k, args.folds, layouts, args.seeds), sort_keys=False, width=100)
        try:
            path.write_text(HEADER.format(k=k, n=args.folds) + body, encoding="utf-8")
        except OSError as exc:
            raise UserError(f"--out: cannot write {path}: {exc.strerror or exc}") from None
        print(f"wrote {path} ({len(layouts)} layouts: {', '.join(layouts)})")
    return 0
