"""Time one decision of the learned chooser against MonTA-oracle's simulation on the same moments.

Plays two greedy agents on each layout and, every 16 ticks, times (a) the counterfactual
simulation of every candidate (:func:`~overcooked_pz.adaptation.labels.counterfactual.counterfactual_label`,
horizon 100, instructable partner: what MonTA-oracle runs) and (b) the learned chooser scoring the
same candidates (:meth:`~monta.training.chooser.LearnedChooser.choose`: features, then the classifier).
Prints per layout the median and 90th percentile in milliseconds and the ratio of the medians,
both measured in this run, on this machine.

    python -m benchmarks chooser [--chooser runs/choosers/heldout_7_19_27] [--layouts monta_07 monta_19 monta_27]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

from monta.features.candidate_rows import Context
from monta.training.chooser import LearnedChooser
from overcooked_pz.adaptation.candidates import CounterfactualConfig, candidates
from overcooked_pz.adaptation.labels.counterfactual import counterfactual_label
from overcooked_pz.errors import UserError
from overcooked_pz.layout import load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state

EVERY = 16


def moments(layout_name: str, ticks: int) -> list:
    """States of a GA+GA game, one every :data:`EVERY` ticks."""
    layout = load_layout(layout_name)
    players = [make_policy("greedy"), make_policy("greedy")]
    for i, p in enumerate(players):
        p.reset(layout, i, i)
    game = rollout(layout, initial_state(layout), players, ticks, deliver=None, record=True)
    return list(game.states[::EVERY])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--chooser", default="runs/choosers/heldout_7_19_27", help="a train-chooser folder")
    parser.add_argument("--layouts", nargs="+", default=["monta_07", "monta_19", "monta_27", "cramped_room"])
    parser.add_argument("--ticks", type=int, default=400)
    args = parser.parse_args(argv)
    try:
        chooser = LearnedChooser.load(args.chooser, "--chooser")
        config = CounterfactualConfig.parse({"horizon": 100, "partner": "instructable"})
        print("layout | n | simulation ms (median / p90) | chooser ms (median / p90) | ratio of medians")
        for name in args.layouts:
            layout = load_layout(name)
            sim, learned = [], []
            for state in moments(name, args.ticks):
                start = time.perf_counter()
                counterfactual_label(layout, state, 0, config)
                sim.append((time.perf_counter() - start) * 1000)
                start = time.perf_counter()
                chooser.choose(layout, state, 0, candidates(layout, state, 0, config), Context())
                learned.append((time.perf_counter() - start) * 1000)
            p90 = [sorted(xs)[int(0.9 * (len(xs) - 1))] for xs in (sim, learned)]
            med = [statistics.median(xs) for xs in (sim, learned)]
            print(
                f"{name} | {len(sim)} | {med[0]:.1f} / {p90[0]:.1f} | {med[1]:.2f} / {p90[1]:.2f} | "
                f"{med[0] / max(med[1], 1e-9):.0f}x"
            )
    except UserError as exc:
        print(f"bench_chooser: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
