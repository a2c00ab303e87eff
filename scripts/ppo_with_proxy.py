"""Any trained PPO policy (or other agent) beside the layout's held-out human proxy, in both seats
(Carroll et al. 2019's evaluation): the sparse reward per 400-tick game, mean over seeds with 95%
intervals, per agent seat, and the paired difference (per seed) of each agent against the first.
The same evaluation as `scripts/carroll_reproduction.py evaluate` (`baselines.ppo.proxy_eval`),
for folders of your own runs.

    python scripts/ppo_with_proxy.py runs/ppo_bc_cramped_room baselines/ppo/checkpoints/cramped_room_sp \
        [--agent greedy] [--seeds 10] [--games 16] [--new-dynamics] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from baselines.ppo.model import load_policy  # noqa: E402
from baselines.ppo.proxy_eval import evaluate_agent, paired_difference, policy_folder  # noqa: E402
from overcooked_pz.errors import UserError  # noqa: E402
from overcooked_pz.progress import Progress  # noqa: E402

HORIZON = 400


def _cell(summary: dict) -> str:
    low, high = summary["ci95"]
    return f"{summary['mean']:.1f} [{low:.1f}, {high:.1f}]"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("policies", nargs="*", help="trained PPO policy folders (weights + meta.json)")
    parser.add_argument("--agent", action="append", default=[], help="also a registered policy (greedy, bc, ...)")
    parser.add_argument("--layout", default=None, help="layout of --agent rows (default: the first policy's)")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--games", type=int, default=16, help="games per seed, half in each seat (even)")
    parser.add_argument("--new-dynamics", action="store_true", help="today's rules (default: the data's, old)")
    parser.add_argument("--json", default=None, help="also write the results here")
    args = parser.parse_args()
    try:
        rows = [(policy_folder(folder), load_policy(folder)[1]["layout"]) for folder in args.policies]
        layout = args.layout or (rows[0][1] if rows else None)
        if layout is None:
            raise UserError("give a policy folder or --layout for the --agent rows")
        rows += [(agent, layout) for agent in args.agent]
        if not rows:
            raise UserError("nothing to evaluate: give policy folders or --agent")
        progress = Progress.on_stderr(len(rows) * args.seeds * HORIZON, unit="ticks")
        results = [
            evaluate_agent(spec, lay, list(range(args.seeds)), args.games, horizon=HORIZON,
                           old_dynamics=not args.new_dynamics, on_tick=lambda: progress.update(1))  # fmt: skip
            for spec, lay in rows
        ]
        progress.close()
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    dyn = "new" if args.new_dynamics else "old"
    print(f"human proxy, {dyn} dynamics, {args.seeds} seeds x {args.games} games (mean [95% interval] over seeds)")
    print(f"{'agent':52} {'layout':24} {'both seats':>20} {'agent seat 0':>20} {'agent seat 1':>20}")
    for r in results:
        cells = [_cell(r[k]) for k in ("both", "agent_seat0", "agent_seat1")]
        print(f"{r['agent'][-52:]:52} {r['layout']:24} {cells[0]:>20} {cells[1]:>20} {cells[2]:>20}")
    for r in results[1:]:
        if r["layout"] == results[0]["layout"]:
            d = paired_difference(results[0], r)
            print(f"paired difference {d['a']} - {d['b']}: {d['mean']:+.1f} [{d['ci95'][0]:+.1f}, {d['ci95'][1]:+.1f}], "
                  f"p {d['p_value']} (n {d['n']} seeds)")  # fmt: skip
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
