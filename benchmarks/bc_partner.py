"""Kitchen-steps/s of the batched kitchen with the shipped ``featurized`` BC model stepping in it
(as a PPO_BC learner trains beside it), three ways measured in this one run: ``before`` (each
kitchen's scalar state featurised in Python, numpy's BLAS on its default threads: what training
did), ``per kitchen`` (the same on one BLAS thread) and ``batched`` (the batched featuriser, one
BLAS thread: what training does now).

Each kitchen-step is a full partner tick: the partner's observation of every kitchen, the model's
forward pass, one sampled action per kitchen, and the batched step with a random learner in the
other seat (grid observations, as training builds them). Each figure is the best of ``--repeats``
rounds, every round timing each way in turn (the machine is shared). Target: batched >= 3x
before at 64 kitchens on every classic layout.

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

TARGET = 3.0
WAYS = ("before", "per_kitchen", "batched")


def _rate_of(way: str, layout: str, kitchens: int, steps: int) -> float:
    """Kitchen-steps/s one way (see the module docstring)."""
    from threadpoolctl import threadpool_limits

    if way == "before":
        return _rate(layout, kitchens, steps, batched=False)
    with threadpool_limits(1, user_api="blas"):
        return _rate(layout, kitchens, steps, batched=way == "batched")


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
    print(f"{'layout':<26} {'before':>9} {'per kitchen':>12} {'batched':>9} {'batched/before':>15}"
          f"  (kitchen-steps/s, {args.kitchens} kitchens)")  # fmt: skip
    for layout in args.layouts:
        best = dict.fromkeys(WAYS, 0.0)
        for _ in range(args.repeats):
            for way in WAYS:
                best[way] = max(best[way], _rate_of(way, layout, args.kitchens, args.steps))
        ratio = best["batched"] / best["before"]
        out[layout] = {**best, "ratio": ratio}
        missed += [layout] if ratio < TARGET else []
        print(f"{layout:<26} {best['before']:>9,.0f} {best['per_kitchen']:>12,.0f} {best['batched']:>9,.0f} "
              f"{ratio:>14.1f}x", flush=True)  # fmt: skip
    print(f"target batched >= {TARGET:g}x before: {'met' if not missed else 'missed on ' + ', '.join(missed)}")
    if args.json:
        Path(args.json).write_text(json.dumps({"kitchens": args.kitchens, "steps": args.steps, "rates": out}, indent=1))
    return 0
