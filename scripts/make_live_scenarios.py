"""Rewrite the curated live frame set ``scenarios/live/`` from ``configs/harvest_live.yaml``.

Deterministic: the games are seeded, moments are taken in game order, de-duplicated first come
first kept, and balanced round-robin over layouts, so rerunning gives the same files.

    python scripts/make_live_scenarios.py [--config configs/harvest_live.yaml] [--out scenarios/live]
"""

from __future__ import annotations

import argparse
import shutil
import sys
from dataclasses import replace
from pathlib import Path

from overcooked_pz.harness.runner import episodes
from overcooked_pz.progress import Progress
from overcooked_pz.scenarios.generate import write_set
from overcooked_pz.scenarios.harvest import harvest, load_harvest_config

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=str(ROOT / "configs" / "harvest_live.yaml"))
    parser.add_argument("--out", default=None, help="output folder (default: the config's harvest.out)")
    args = parser.parse_args()
    config = load_harvest_config(args.config)
    out = Path(args.out or config.settings.out)
    config = replace(config, settings=replace(config.settings, out=str(out)))
    progress = Progress.on_stderr(len(episodes(config.sweep)), unit="games")
    try:
        result = harvest(config, progress=progress)
    finally:
        progress.close()
    shutil.rmtree(out, ignore_errors=True)
    write_set(result, out)
    m = result.manifest
    print(f"wrote {sum(m['totals'].values())} frames to {out}: {m['totals']}")
    for split, counts in m["counts"].items():
        print(f"  {split:<5} {dict((t, c) for t, c in counts.items() if c)}  layouts: {m['layouts'][split]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
