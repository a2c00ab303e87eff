"""Time one ``act`` of the scripted policies against one step of the kitchen, in the same run.

Two copies of each policy play ``--ticks`` ticks of each layout (after a warm-up of 50 ticks that
fills their caches); each tick's two ``act`` calls and the kitchen's ``step`` are timed apart, so
the ratio says how many kitchen steps one decision costs on this machine. GreedyAgent once had a
test budget of 1 ms per ``act`` (now here: the budget column).

    python -m benchmarks policies [--ticks 400] [--layouts cramped_room ...] [--policies greedy ...]
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Sequence

from baselines import make_policy
from overcooked_pz.layout import CLASSIC_LAYOUTS, load_layout
from overcooked_pz.rules import initial_state, step

LAYOUTS = CLASSIC_LAYOUTS
BUDGET_MS = {"greedy": 1.0}
"""Per-``act`` budgets that used to be test assertions."""


def time_policy(name: str, layout_name: str, ticks: int) -> tuple[float, float]:
    """Median microseconds of one ``act`` and of one kitchen ``step`` over ``ticks`` ticks."""
    layout = load_layout(layout_name)
    seats = [make_policy(name), make_policy(name)]
    for i, seat in enumerate(seats):
        seat.reset(layout, i, i)
    state = initial_state(layout)
    acts, steps = [], []
    for t in range(50 + ticks):
        began = time.perf_counter()
        joint = [seat.act(state, None) for seat in seats]
        acted = time.perf_counter()
        state, _ = step(layout, state, joint, with_events=False)
        done = time.perf_counter()
        if t >= 50:
            acts.append((acted - began) / 2)
            steps.append(done - acted)
    return 1e6 * statistics.median(acts), 1e6 * statistics.median(steps)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ticks", type=int, default=400)
    parser.add_argument("--layouts", nargs="+", default=list(LAYOUTS))
    parser.add_argument("--policies", nargs="+", default=["greedy", "instructable", "park", "random", "stay"])
    args = parser.parse_args(argv)
    print(f"{'policy':<13} {'layout':<26} {'act us':>8} {'step us':>8} {'act/step':>9}  budget")
    for name in args.policies:
        for layout in args.layouts:
            act, stepped = time_policy(name, layout, args.ticks)
            budget = BUDGET_MS.get(name)
            verdict = "" if budget is None else f"{budget:g} ms: {'ok' if act < 1e3 * budget else 'OVER'}"
            print(f"{name:<13} {layout:<26} {act:>8.1f} {stepped:>8.1f} {act / stepped:>8.1f}x  {verdict}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
