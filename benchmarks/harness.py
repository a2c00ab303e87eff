"""Episodes per minute of the sweep harness with greedy teams (400 steps): serial vs a pool.

    python -m benchmarks harness [--episodes 48] [--workers 2] [--layouts cramped_room ...]

Prints both rates and their ratio (the pool's speed-up). Worker start-up is included, as a user
would see it; on 2 cores expect a ratio a little under 2.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run from a checkout, installed or not

from overcooked_pz.harness.config import parse_config  # noqa: E402
from overcooked_pz.harness.executors import run_sweep  # noqa: E402
from overcooked_pz.harness.results import load_records  # noqa: E402

DEFAULT_LAYOUTS = ["cramped_room", "asymmetric_advantages", "coordination_ring", "counter_circuit"]


def bench(config_data: dict, executor: str, workers: int, out_dir: Path) -> tuple[int, float, float]:
    """(episodes, seconds, episode-seconds) of one fresh sweep into its own results file; the
    last is the sum of the episodes' own wall times (busy time inside the workers)."""
    config = parse_config(config_data)
    output = out_dir / f"{executor}-{workers}.jsonl"
    start = time.perf_counter()
    summary = run_sweep(config, output=str(output), executor=executor, workers=workers)
    elapsed = time.perf_counter() - start
    return summary.ran, elapsed, sum(r["wall_time"] for r in load_records(output))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=48, help="episodes per run (default 48)")
    parser.add_argument("--workers", type=int, default=2, help="pool size to compare with serial (default 2)")
    parser.add_argument("--horizon", type=int, default=400)
    parser.add_argument("--layouts", nargs="+", default=DEFAULT_LAYOUTS)
    args = parser.parse_args(argv)
    seeds = math.ceil(args.episodes / len(args.layouts))
    data = {
        "name": "bench",
        "teams": [{"name": "GA+GA", "partners": [{"name": "greedy"}, {"name": "greedy"}]}],
        "layouts": args.layouts,
        "seeds": {"n": seeds},
        "horizon": args.horizon,
    }
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    with tempfile.TemporaryDirectory() as tmp:
        n, serial_s, serial_busy = bench(data, "serial", 1, Path(tmp))
        _, pool_s, pool_busy = bench(data, "process", args.workers, Path(tmp))
    serial_rate, pool_rate = n / serial_s * 60, n / pool_s * 60
    print(f"{n} GA+GA episodes of {args.horizon} steps on {', '.join(args.layouts)}")
    print(f"{os.cpu_count()} CPUs, load average {load:.1f} at start (a busy machine skews the ratio)")
    print(
        f"serial:      {serial_s:7.2f} s  {serial_rate:8.1f} episodes/min  (episodes busy {serial_busy / serial_s:.2f} of the time)"
    )
    print(
        f"process x{args.workers}:  {pool_s:7.2f} s  {pool_rate:8.1f} episodes/min  (episodes busy {pool_busy / pool_s:.2f} at once)"
    )
    print(f"ratio (pool/serial): {pool_rate / serial_rate:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
