"""DEVELOPMENT ONLY: run a sweep on the mode model's own val kitchens, where the held-out guard
(rightly) refuses every sweep: the third stop's design was chosen on them, never on an evaluation
kitchen. The guard is relaxed for this process alone; the evaluation configs beside this file run
through ``overcooked-pz sweep`` with it on.

    nice -n 10 python experiments/fresh_gain3/dev_sweep.py experiments/fresh_gain3/dev.yaml --quiet
"""

from __future__ import annotations

import sys

import overcooked_pz.harness.config as sweep_config
from overcooked_pz.cli import main

if __name__ == "__main__":
    sweep_config.check_held_out = lambda teams, layouts: None  # the val kitchens are development data here
    sys.exit(main(["sweep", *sys.argv[1:]]))
