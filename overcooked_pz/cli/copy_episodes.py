"""``overcooked-pz copy-episodes SOURCE --config CONFIG``: episodes two sweeps share are played once.

A record of SOURCE is copied into CONFIG's results (or ``--into``) only when its key (team,
layout, seed, clock and the hash of every setting that changes its results:
:mod:`overcooked_pz.harness.keys`) is an episode of CONFIG and is not there yet, so CONFIG's sweep
then skips exactly those episodes and reports them as its own.

A generated kitchen is written under each sweep's own output folder (``runs/NAME/kitchens/``), so
two sweeps drawing it from the same seed name it by two paths: a record whose kitchen file has the
name and the content hash (its ``settings.layout``) of one of CONFIG's is copied with CONFIG's path.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from overcooked_pz.harness.config import load_config
from overcooked_pz.harness.keys import record_key
from overcooked_pz.harness.results import ResultsFile, load_records
from overcooked_pz.harness.runner import episodes


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "copy-episodes",
        help="copy finished episodes a sweep shares with another sweep's results, so they run once",
        description=(
            "Copy the records of SOURCE whose episode (team, layout, seed, clock and every setting that changes "
            "the result) is one of CONFIG's and not yet in its results; CONFIG's sweep then skips them."
        ),
    )
    parser.add_argument("source", metavar="SOURCE", help="a results .jsonl file to copy from")
    parser.add_argument("--config", required=True, help="the sweep config whose episodes to copy")
    parser.add_argument(
        "--into", default=None, metavar="RESULTS", help="the results file to copy into (default: CONFIG's output)"
    )
    parser.set_defaults(func=run)


def copy_episodes(source: str | Path, config_path: str | Path, target: str | Path | None = None) -> int:
    """Copy the records of ``source`` that are episodes of the config and not yet in ``target``
    (default: the config's output); returns how many."""
    config = load_config(config_path)
    specs = episodes(config)
    wanted = {spec.key for spec in specs}
    same_kitchen = {(Path(s.layout).name, dict(s.settings)["layout"]): s.layout for s in specs}
    records = [_as_configs(r, same_kitchen) for r in load_records(source)]  # a bad source changes nothing
    out = ResultsFile(target if target is not None else config.output)
    out.prepare()
    copied = 0
    with out.lock():
        have = out.finished_keys()
        for record in records:
            key = record_key(record)
            if key in wanted and key not in have:
                out.append(record)
                have.add(key)
                copied += 1
    return copied


def _as_configs(record: dict, same_kitchen: dict[tuple[str, str], str]) -> dict:
    """The record with its kitchen path replaced by the config's path of the same kitchen file."""
    settings = record.get("settings")
    if not isinstance(settings, dict):
        return record
    layout = same_kitchen.get((Path(str(record.get("layout", ""))).name, settings.get("layout")))
    return record if layout is None else {**record, "layout": layout}


def run(args: argparse.Namespace) -> int:
    target = args.into or load_config(args.config).output
    n = copy_episodes(args.source, args.config, target)
    print(f"copied {n} episode(s) from {args.source} into {target}")
    return 0
