"""Trained PPO policies beside the held-out human proxy, in both seats (Carroll et al. 2019's
evaluation): the sparse reward per 400-tick game, mean over seeds with 95% intervals, per learner
seat, and the paired difference (per seed) of each policy against the first.

    python scripts/ppo_with_proxy.py runs/ppo_bc_cramped_room baselines/ppo/checkpoints/cramped_room \
        [--partner human_proxy] [--seeds 10] [--episodes 32] [--new-dynamics] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from baselines.ppo.evaluate import evaluate_folder, mean_ci  # noqa: E402
from overcooked_pz.errors import UserError  # noqa: E402
from overcooked_pz.progress import Progress  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("policies", nargs="+", help="trained PPO policy folders (policy.pt + meta.json)")
    parser.add_argument("--partner", default="human_proxy", help="partner (default: the layout's human proxy)")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--episodes", type=int, default=32, help="games per seed, half in each seat")
    parser.add_argument("--new-dynamics", action="store_true", help="today's rules (default: the data's, old)")
    parser.add_argument("--json", default=None, help="also write the results here")
    args = parser.parse_args()
    progress = Progress.on_stderr(len(args.policies), unit="policies")
    results = []
    try:
        for folder in args.policies:
            results.append(
                evaluate_folder(
                    folder, args.partner, seeds=args.seeds, episodes=args.episodes, old_dynamics=not args.new_dynamics
                )  # fmt: skip
            )
            progress.update(1)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    progress.close()
    dyn = "new" if args.new_dynamics else "old"
    print(
        f"{args.partner} partner, {dyn} dynamics, {args.seeds} seeds x {args.episodes} games (mean ± 95% CI over seeds)"
    )
    print(f"{'policy':48} {'trained with':12} {'both seats':>14} {'learner seat 0':>16} {'learner seat 1':>16}")
    for r in results:
        cells = [
            f"{r[k]['sparse_mean']:.1f} ± {r[k]['sparse_ci95']:.1f}" for k in ("all", "learner_seat0", "learner_seat1")
        ]
        print(f"{r['policy'][-48:]:48} {r['trained_with']:12} {cells[0]:>14} {cells[1]:>16} {cells[2]:>16}")
    first = np.array(results[0]["all"]["per_seed"])
    for r in results[1:]:
        mean, half = mean_ci(first - np.array(r["all"]["per_seed"]))
        print(
            f"paired difference {results[0]['policy']} - {r['policy']}: {mean:.1f} ± {half:.1f} (n {args.seeds} seeds)"
        )
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
