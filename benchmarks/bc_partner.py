"""Kitchen-steps/s of the batched kitchen with the shipped ``featurized`` BC model stepping in it
(as a PPO_BC learner trains beside it): the batched featuriser against featurising each kitchen's
scalar state, both measured in this one run.

Each kitchen-step is a full partner tick: the partner's observation of every kitchen, the model's
forward pass, one sampled action per kitchen, and the batched step with a random learner in the
other seat (grid observations, as training builds them). Each figure is the best of ``--repeats``
rounds, every round timing both ways in turn (the machine is shared). Target: the batched
featuriser >= 5x the per-kitchen one at 64 kitchens on every classic layout.

    python -m benchmarks bc_partner [--kitchens 64] [--steps 200] [--repeats 3] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from baselines.bc.model import load_model  # noqa: E402
from baselines.bc.policy import default_checkpoint  # noqa: E402
from baselines.ppo.partners import sample  # noqa: E402
from overcooked_pz.layout import CLASSIC_LAYOUTS  # noqa: E402
from overcooked_pz.vector import BatchedKitchen  # noqa: E402
from overcooked_pz.vector.featurize import BatchFeaturizer  # noqa: E402

TARGET = 5.0


def _rate(layout: str, kitchens: int, steps: int, batched: bool) -> float:
    """Kitchen-steps/s of ``steps`` partner ticks, the features built batched or per kitchen."""
    model = load_model(default_checkpoint(layout, "bc"))
    batch = BatchedKitchen(layout, kitchens, old_dynamics=True, obs_type="grid")
    batch.reset()
    rng = np.random.default_rng(0)
    seats = np.arange(kitchens) % 2
    rows = np.arange(kitchens)
    featurizer = BatchFeaturizer(batch.kitchen)
    began = time.perf_counter()
    for _ in range(steps):
        if batched:
            obs = featurizer.observe()[rows, seats]
        else:
            k = batch.kitchen
            obs = model.observations([(batch.layout, k.get_state(i), int(s)) for i, s in zip(rows, seats)])
        joint = rng.integers(0, 6, (kitchens, 2))
        joint[rows, seats] = sample(model.probabilities(obs).astype(np.float64), rng)
        batch.step(joint)
    return kitchens * steps / (time.perf_counter() - began)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--layouts", nargs="+", default=list(CLASSIC_LAYOUTS))
    parser.add_argument("--kitchens", type=int, default=64)
    parser.add_argument("--steps", type=int, default=200, help="partner ticks per measurement")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", help="also write the figures here")
    args = parser.parse_args(argv)
    out: dict[str, dict[str, float]] = {}
    missed = []
    print(f"{'layout':<26} {'per kitchen':>12} {'batched':>12} {'ratio':>7}  (kitchen-steps/s, {args.kitchens} kitchens)")
    for layout in args.layouts:
        best = {"per_kitchen": 0.0, "batched": 0.0}
        for _ in range(args.repeats):
            for name in best:
                best[name] = max(best[name], _rate(layout, args.kitchens, args.steps, name == "batched"))
        ratio = best["batched"] / best["per_kitchen"]
        out[layout] = {**best, "ratio": ratio}
        missed += [layout] if ratio < TARGET else []
        print(f"{layout:<26} {best['per_kitchen']:>12,.0f} {best['batched']:>12,.0f} {ratio:>6.1f}x", flush=True)
    print(f"target batched >= {TARGET:g}x per kitchen: {'met' if not missed else 'missed on ' + ', '.join(missed)}")
    if args.json:
        Path(args.json).write_text(json.dumps({"kitchens": args.kitchens, "steps": args.steps, "rates": out}, indent=1))
    return 0
