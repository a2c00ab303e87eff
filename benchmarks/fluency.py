"""Time teaming fluency: every shipped layout, then square kitchens of growing size, each beside
today's one-flood-per-cell implementation (the reference) measured in the same run.

Usage: ``python -m benchmarks fluency [--repeat N] [--sizes 25 50 100 200] [--reference-up-to 50]``.
Layout loading is not timed. The reference is quadratic in the free cells (about 4 s at 50x50,
100 s at 100x100), so it is run only up to ``--reference-up-to`` and the bigger rows say "-".
"""

from __future__ import annotations

import argparse
import random
import time
from collections.abc import Callable
from typing import Any

from overcooked_pz.analysis import _collision_points_reference, collision_points, teaming_fluency
from overcooked_pz.constants import COUNTER, DISH_DISPENSER, FLOOR, ONION_DISPENSER, POT, SERVING, TOMATO_DISPENSER
from overcooked_pz.layout import Layout, flood, load_layout, parse_grid, shipped_layout_paths
from overcooked_pz.recipes import Recipe


def time_one(fn: Callable[[Any], object], arg: Any, repeat: int) -> float:
    """Best wall time of ``repeat`` calls ``fn(arg)``, in seconds (best resists noise)."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        fn(arg)
        best = min(best, time.perf_counter() - start)
    return best


def square_kitchen(size: int, seed: int = 0, pillars: float = 0.25) -> Layout:
    """A ``size`` x ``size`` kitchen: a floor with random pillars (dead ends, corridors and pockets
    appear), a free top corridor that reaches every column, features on the top wall; pockets cut
    off from the corridor are filled with counters, so the floor is one region."""
    rng = random.Random(seed)
    rows = [[COUNTER] * size for _ in range(size)]
    free = {(x, y) for y in range(1, size - 1) for x in range(1, size - 1) if y == 1 or rng.random() > pillars}
    for x, y in flood(frozenset(free), (1, 1)):
        rows[y][x] = FLOOR
    for x, symbol in zip(range(2, size - 1, 3), (POT, ONION_DISPENSER, DISH_DISPENSER, SERVING, TOMATO_DISPENSER, POT)):
        rows[0][x] = symbol
    rows[1][1], rows[1][size - 2] = "1", "2"
    orders = (Recipe(("onion", "onion", "onion")), Recipe(("onion", "tomato")))
    return parse_grid(["".join(r) for r in rows], name=f"square_{size}", orders=orders)


SHIPPED_BUDGET_S = 1.0
"""One pass over every shipped layout (a test budget once, now here)."""


def shipped(repeat: int) -> None:
    layouts = [load_layout(name) for name in sorted(shipped_layout_paths())]
    start = time.perf_counter()
    for layout in layouts:
        teaming_fluency(layout)
    total = time.perf_counter() - start
    rows = [(layout, time_one(teaming_fluency, layout, repeat), teaming_fluency(layout)) for layout in layouts]
    width = max(len(layout.name) for layout in layouts)
    print(f"{'layout':<{width}}  {'size':>5}  {'free':>4}  {'CP':>3}  {'ms':>7}")
    for layout, seconds, report in sorted(rows, key=lambda r: -r[1])[:10]:
        size = f"{layout.width}x{layout.height}"
        print(
            f"{layout.name:<{width}}  {size:>5}  {report.num_free:>4}  {report.num_collision:>3}  {1e3 * seconds:>7.3f}"
        )
    per_layout = sum(seconds for _, seconds, _ in rows)
    print(f"(10 slowest of {len(layouts)} shown)")
    verdict = "ok" if total < SHIPPED_BUDGET_S else "OVER"
    print(f"{len(layouts)} layouts: one pass {1e3 * total:.1f} ms (budget {SHIPPED_BUDGET_S:g} s: {verdict}); sum of per-layout bests {1e3 * per_layout:.1f} ms")
    print(f"mean {1e3 * per_layout / len(layouts):.3f} ms per layout; slowest {1e3 * max(r[1] for r in rows):.3f} ms")


def series(sizes: list[int], reference_up_to: int, repeat: int) -> None:
    print(f"\n{'size':>7}  {'free':>6}  {'CP':>5}  {'linear s':>9}  {'reference s':>11}  {'ratio':>7}")
    for size in sizes:
        layout = square_kitchen(size)
        new = time_one(collision_points, layout, repeat)
        found = collision_points(layout)
        ref_text, ratio_text = "-", "-"
        if size <= reference_up_to:
            ref = time_one(_collision_points_reference, layout, 1)
            if _collision_points_reference(layout) != found:
                raise SystemExit(f"{layout.name}: the linear pass and the reference disagree")
            ref_text, ratio_text = f"{ref:.3f}", f"{ref / new:.0f}x"
        print(
            f"{size:>3}x{size:<3}  {len(layout.floor):>6}  {len(found):>5}  {new:>9.4f}  {ref_text:>11}  {ratio_text:>7}"
        )
    print(f"(reference run only up to {reference_up_to}x{reference_up_to}: it is quadratic in the free cells)")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs per layout (default 5)")
    parser.add_argument("--sizes", type=int, nargs="+", default=[25, 50, 100, 200], help="kitchen sides")
    parser.add_argument("--reference-up-to", type=int, default=50, help="largest side timed with the reference")
    args = parser.parse_args(argv)
    shipped(args.repeat)
    series(args.sizes, args.reference_up_to, max(1, min(args.repeat, 3)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
