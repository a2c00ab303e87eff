"""Write the cross-fitted chooser sweeps: every benchmark layout evaluated by a chooser that never saw it.

    python scripts/crossfit_configs.py --folds 4 --out configs
    for k in 0 1 2 3; do overcooked-pz sweep experiments/paper_fluency_chooser/folds/fold$k.yaml; done

The 22 benchmark layouts, sorted by teaming fluency, are dealt round-robin into ``--folds`` folds
(so every fold spans the fluency range). Fold k's sweep evaluates the team ``chooser-xfit+GA`` (the
learned chooser, no monitor, a greedy partner) on fold k's layouts only, with a chooser built on the
other benchmark layouts and the 5 classic ones (``build: {exclude: FOLD}``; the sweep's held-out
check refuses anything else). All folds write to ``runs/paper_fluency/results.jsonl`` under the
same team name, so ``overcooked-pz report`` shows one held-out row over all 22 layouts beside GA,
SAA, MonTA, MonTA-oracle and the joint planner.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

from monta.chooser import DEFAULT_VAL
from overcooked_pz.analysis import benchmark_layout_names
from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import layout_fluency

HEADER = """# Cross-fitted chooser, fold {k} of {n} (written by scripts/crossfit_configs.py; rerun it rather than edit):
# the learned chooser evaluated on this fold's benchmark layouts, built on every other benchmark
# layout and the 5 classic ones. About 8 minutes to build the chooser on first use, then 1 s an episode.
"""


def folds(n: int) -> list[list[str]]:
    """The benchmark layouts dealt round-robin by fluency into ``n`` folds."""
    names = sorted(benchmark_layout_names(), key=lambda name: (layout_fluency(name) or 0.0, name))
    return [names[k::n] for k in range(n)]


def fold_config(k: int, n: int, layouts: list[str], seeds: int) -> dict:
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--folds", type=int, default=4)
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--out", default="configs")
    args = parser.parse_args(argv)
    try:
        if args.folds < 2:
            raise UserError(f"--folds: expected at least 2, got {args.folds}")
        out = Path(args.out)
        if not out.is_dir():
            raise UserError(f"--out: {out} is not a folder")
        for k, layouts in enumerate(folds(args.folds)):
            path = out / f"paper_fluency_chooser_fold{k}.yaml"
            body = yaml.safe_dump(fold_config(k, args.folds, layouts, args.seeds), sort_keys=False, width=100)
            path.write_text(HEADER.format(k=k, n=args.folds) + body)
            print(f"wrote {path} ({len(layouts)} layouts: {', '.join(layouts)})")
    except UserError as exc:
        print(f"crossfit_configs: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
