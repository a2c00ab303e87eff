"""Copy finished episodes from one results file into another sweep's, so shared teams run once.

    python scripts/copy_episodes.py runs/upper_bounds/results.jsonl runs/paper_fluency/results.jsonl \\
        --config experiments/paper_fluency/config.yaml

A record is copied only when its key (team, layout, seed, clock and the hash of every setting
that changes its results: :mod:`overcooked_pz.harness.keys`) is an episode of ``--config`` and is
not in the target yet, so the target's sweep then skips exactly those episodes and reports them
as its own. Prints how many were copied; a bad path or config is one line, exit 2.
"""

from __future__ import annotations

import argparse
import sys

from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import load_config
from overcooked_pz.harness.keys import record_key
from overcooked_pz.harness.results import ResultsFile, load_records
from overcooked_pz.harness.runner import episodes


def copy_episodes(source: str, target: str, config_path: str) -> int:
    """Copy the matching records; returns how many."""
    config = load_config(config_path)
    wanted = {spec.key for spec in episodes(config)}
    out = ResultsFile(target)
    out.path.parent.mkdir(parents=True, exist_ok=True)
    copied = 0
    with out.lock():
        have = out.finished_keys()
        for record in load_records(source):
            key = record_key(record)
            if key in wanted and key not in have:
                out.append(record)
                have.add(key)
                copied += 1
    return copied


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("source", help="a results .jsonl file to copy from")
    parser.add_argument("target", help="the results .jsonl file of --config's sweep")
    parser.add_argument("--config", required=True, help="the sweep config whose episodes to copy")
    args = parser.parse_args(argv)
    try:
        n = copy_episodes(args.source, args.target, args.config)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"copied {n} episode(s) from {args.source} into {args.target}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
