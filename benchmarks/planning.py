"""Time CBS and the BFS planner on random start/goal pairs of the shipped layouts.

Prefers the ``monta_*`` benchmark layouts, else a set of classic Overcooked-AI ones. Prints, per
layout, the median / 90th / 99th percentile and max in milliseconds of CBS, of one BFS plan
(cold: search cache cleared; cached: the same query again) and of ``best_adaptation``, and the
ratio of CBS's median to the cold BFS plan's (a joint search against one agent's plan, same
pairs, same run). Last, how long CBS with a 1 ms ``time_limit`` takes to give up on corridor's
hard pair beside the unbounded search (a test budget of 500 ms, now here).

    python -m benchmarks planning [--pairs 200] [--seed 0] [--layouts a b ...]
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time
from collections.abc import Callable, Sequence

from overcooked_pz.constants import DIRECTIONS, Pos
from overcooked_pz.layout import CLASSIC_LAYOUTS, Layout, flood, layout_names, load_layout
from overcooked_pz.planning import NoPlanError, best_adaptation, cbs, plan_to_cell
from overcooked_pz.planning.bfs import search

CLASSIC = CLASSIC_LAYOUTS


def default_layouts() -> list[str]:
    names = layout_names()
    benchmark = [n for n in names if n.startswith("monta_")]
    return benchmark or [n for n in CLASSIC if n in names]


def random_pairs(layout: Layout, count: int, rng: random.Random) -> list[tuple[tuple[Pos, Pos], tuple[Pos, Pos]]]:
    """Two distinct starts and two distinct goals, each goal in its agent's connected region."""
    cells = sorted(layout.floor)
    pairs = []
    while len(pairs) < count:
        starts = tuple(rng.sample(cells, 2))
        regions = [sorted(flood(layout.floor, s)) for s in starts]
        goals = (rng.choice(regions[0]), rng.choice(regions[1]))
        if goals[0] != goals[1]:
            pairs.append((starts, goals))
    return pairs


def timed(fn: Callable[[], object]) -> float:
    start = time.perf_counter()
    fn()
    return (time.perf_counter() - start) * 1000


def percentiles(ms: Sequence[float]) -> str:
    if not ms:
        return "n/a"
    q = statistics.quantiles(ms, n=100, method="inclusive") if len(ms) > 1 else [ms[0]] * 99
    return f"median {statistics.median(ms):7.3f}  p90 {q[89]:7.3f}  p99 {q[98]:7.3f}  max {max(ms):7.3f}"


def bench_layout(name: str, count: int, rng: random.Random) -> list[str]:
    layout = load_layout(name)
    pairs = random_pairs(layout, count, rng)
    cbs_ms, nodes, failures = [], [], 0
    for starts, goals in pairs:
        start = time.perf_counter()
        try:
            result = cbs(layout, starts, goals)
        except NoPlanError:
            failures += 1
            continue
        cbs_ms.append((time.perf_counter() - start) * 1000)
        nodes.append(result.nodes_expanded)
    bfs_cold, bfs_warm, adapt_ms = [], [], []
    for (start, _), (goal, _) in pairs:
        search.cache_clear()
        bfs_cold.append(timed(lambda s=start, g=goal: plan_to_cell(layout, s, DIRECTIONS[0], g)))
        bfs_warm.append(timed(lambda s=start, g=goal: plan_to_cell(layout, s, DIRECTIONS[0], g)))
    for starts, goals in pairs:
        greedy = [plan_to_cell(layout, s, DIRECTIONS[0], g) for s, g in zip(starts, goals)]
        if all(p is not None for p in greedy):
            paths = [p.cells for p in greedy if p is not None]
            adapt_ms.append(timed(lambda p=paths: best_adaptation(layout, p)))
    return [
        f"{name}  ({len(layout.floor)} floor cells, {count} pairs, {failures} without a plan)",
        f"  CBS        ms  {percentiles(cbs_ms)}   nodes median {statistics.median(nodes) if nodes else 0}, max {max(nodes, default=0)}",
        f"  BFS cold   ms  {percentiles(bfs_cold)}",
        f"  BFS cached ms  {percentiles(bfs_warm)}",
        f"  adaptation ms  {percentiles(adapt_ms)}   (best_adaptation on the two greedy paths, BFS cached)",
        f"  CBS / BFS cold median  {ratio(cbs_ms, bfs_cold)}",
    ]


def ratio(ms: Sequence[float], baseline: Sequence[float]) -> str:
    if not ms or not baseline:
        return "n/a"
    return f"{statistics.median(ms) / statistics.median(baseline):.1f}x"


HARD = ("corridor", ((5, 7), (12, 2)), ((8, 6), (6, 4)))
"""A corridor pair whose joint search takes long enough for a time limit to bind."""


def time_limit_row(limit: float = 0.001, budget_ms: float = 500.0) -> str:
    """Wall time of a time-limited CBS giving up, beside the unbounded search, same pair."""
    name, starts, goals = HARD
    layout = load_layout(name)
    full = timed(lambda: cbs(layout, starts, goals))
    began = time.perf_counter()
    try:
        cbs(layout, starts, goals, time_limit=limit)
        outcome = "found a plan within the limit"
    except NoPlanError:
        outcome = "gave up"
    stopped = (time.perf_counter() - began) * 1000
    verdict = "ok" if stopped < budget_ms else "OVER"
    return (
        f"CBS time_limit={limit * 1e3:g} ms on {name} {starts}->{goals}: {outcome} after {stopped:.1f} ms "
        f"({stopped / full:.2f}x the unbounded search's {full:.1f} ms; budget {budget_ms:g} ms: {verdict})"
    )


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--layouts", nargs="*", default=None)
    args = parser.parse_args(argv)
    rng = random.Random(args.seed)
    for name in args.layouts or default_layouts():
        print("\n".join(bench_layout(name, args.pairs, rng)), flush=True)
    print(time_limit_row())
    return 0


if __name__ == "__main__":
    sys.exit(main())
