"""Time teaming fluency over every shipped layout: total, and per layout (best of several runs).

Usage: ``python scripts/bench_fluency.py [--repeat N]``. Layout loading is not timed.
"""

from __future__ import annotations

import argparse
import time

from overcooked_pz.analysis import teaming_fluency
from overcooked_pz.layout import Layout, load_layout, shipped_layout_paths


def time_one(layout: Layout, repeat: int) -> float:
    """Best wall time of ``repeat`` fluency computations, in seconds (best resists noise)."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        teaming_fluency(layout)
        best = min(best, time.perf_counter() - start)
    return best


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs per layout (default 5)")
    args = parser.parse_args()
    layouts = [load_layout(name) for name in sorted(shipped_layout_paths())]
    start = time.perf_counter()
    for layout in layouts:
        teaming_fluency(layout)
    total = time.perf_counter() - start
    rows = [(layout, time_one(layout, args.repeat), teaming_fluency(layout)) for layout in layouts]
    width = max(len(layout.name) for layout in layouts)
    print(f"{'layout':<{width}}  {'size':>5}  {'free':>4}  {'CP':>3}  {'ms':>7}")
    for layout, seconds, report in sorted(rows, key=lambda r: -r[1]):
        size = f"{layout.width}x{layout.height}"
        print(
            f"{layout.name:<{width}}  {size:>5}  {report.num_free:>4}  {report.num_collision:>3}  {1e3 * seconds:>7.3f}"
        )
    per_layout = sum(seconds for _, seconds, _ in rows)
    print(f"\n{len(layouts)} layouts: one pass {1e3 * total:.1f} ms; sum of per-layout bests {1e3 * per_layout:.1f} ms")
    print(f"mean {1e3 * per_layout / len(layouts):.3f} ms per layout; slowest {1e3 * max(r[1] for r in rows):.3f} ms")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
