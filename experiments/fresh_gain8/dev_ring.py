"""DEVELOPMENT ONLY (the eighth stop): bc on a classic layout, 400 ticks, check8c with and without
``subtask_stall: 20`` (seeds 0 and 1, the players seeded as the runner seeds them): scores, picks,
stall checks.

    taskset -c 1 nice -n 10 python experiments/fresh_gain8/dev_ring.py coordination_ring
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml

from monta.agent import MonTA
from overcooked_pz.harness.runner import player_seed
from overcooked_pz.layout import load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state

CONFIG = Path(__file__).with_name("dev_bc.yaml")
KEPT = ("subtask_check_picks", "subtask_check_stalls")


def main(names: list[str]) -> None:
    teams = yaml.safe_load(CONFIG.read_text())["teams"]
    params = next(t["partners"][0]["params"] for t in teams if t["name"] == "MonTA-check8c+BC")
    for name in names:
        layout = load_layout(name)
        for seed in (0, 1):
            out = []
            for extra in ({}, {"subtask_stall": 20}):
                robot, bc = MonTA(**params, old_dynamics=True, **extra), make_policy("bc")
                robot.reset(layout, 0, player_seed(seed, 0))
                bc.reset(layout, 1, player_seed(seed, 1))
                game = rollout(layout, initial_state(layout), [robot, bc], 400, old_dynamics=True)
                out.append((game.score, {k: v for k, v in robot.stats.counters.items() if k in KEPT}))
            print(name, seed, "without / with subtask_stall: 20:", out, flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
