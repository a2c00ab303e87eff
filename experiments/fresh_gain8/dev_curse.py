"""DEVELOPMENT ONLY (the eighth stop): the subtask check's winner's curse beside bc.

A GA+bc game (300 ticks, seed 0, 2019 rules) per layout; every 20 ticks the check (3 candidates, the
bc member known, 2 draws, HORIZON-tick games) picks its best candidate, which is then played again with
greedy play on 8 fresh draws. Prints per layout the mean estimated gain of the best candidate, its
re-scored gain, and the same for the picks (estimated gain > 5).

    taskset -c 1 nice -n 10 python experiments/fresh_gain8/dev_curse.py 60 cramped_room coordination_ring counter_circuit_o_1order
"""

from __future__ import annotations

import statistics
import sys

from monta.execute import Executor
from monta.memory import Memory
from monta.partner_inference import ForwardPartners, PartnerTracker
from monta.subtask_check import SubtaskCheckConfig, SubtaskVerdict, check_subtasks
from overcooked_pz.layout import Layout, load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state
from overcooked_pz.state import OvercookedState


def robot(memory: Memory) -> Executor:
    return Executor(memory, old_dynamics=True)


def verdict(layout: Layout, states: list[OvercookedState], config: SubtaskCheckConfig, seed: int) -> SubtaskVerdict:
    tracker = PartnerTracker(layout, 1, ("bc",), 40, 0, True)
    return check_subtasks(layout, states, 0, config, tracker, ForwardPartners(layout, 1, True), robot, seed, True)


def mean(xs: list[float]) -> str:
    return f"{statistics.mean(xs):+.1f}" if xs else "-"


def main(horizon: int, names: list[str]) -> None:
    pick = SubtaskCheckConfig(candidates=3, horizon=horizon, draws=2, margin=0.0)
    again = SubtaskCheckConfig(candidates=3, horizon=horizon, draws=8, margin=0.0)
    for name in names:
        layout = load_layout(name)
        ga, bc = make_policy("greedy", old_dynamics=True), make_policy("bc")
        ga.reset(layout, 0, 0)
        bc.reset(layout, 1, 0)
        states = list(rollout(layout, initial_state(layout), [ga, bc], 300, record=True, old_dynamics=True).states)
        estimated, rescored = [], []
        for t in range(20, 300, 20):
            first = verdict(layout, states[: t + 1], pick, 0)
            if first.best is None:
                continue
            fresh = verdict(layout, states[: t + 1], again, 1000)
            estimated.append(first.gain)
            rescored.append(fresh.scores[first.best] - fresh.greedy)
        picks = [(e, r) for e, r in zip(estimated, rescored) if e > 5]
        print(f"{name}: {len(estimated)} of 14 states with candidates; best candidate estimated {mean(estimated)}, "
              f"re-scored {mean(rescored)}; {len(picks)} picks estimated {mean([e for e, _ in picks])}, "
              f"re-scored {mean([r for _, r in picks])}", flush=True)


if __name__ == "__main__":
    main(int(sys.argv[1]), sys.argv[2:])
