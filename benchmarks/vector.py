"""Env-steps/s of the batched kitchen (with lossless grid observations of both agents) at 1, 64,
1,024 and 4,096 kitchens on the classic layouts, against our single ``env.step`` and JaxMARL's
Overcooked on the CPU, all measured in this one run.

JaxMARL runs in a side interpreter (``--jax-python``, default ``/opt/venv-jax/bin/python``; make
one with ``python3 -m venv /opt/venv-jax && /opt/venv-jax/bin/pip install jax jaxlib jaxmarl``);
without it that column is skipped with a note. JaxMARL is timed as it is meant to run: one jitted
``lax.scan`` of ``vmap(env.step)`` with random actions drawn inside, observations kept alive, after
a compile call. Each figure is the best of ``--repeats`` rounds, every round timing each of our measurements
in turn (the machine is shared).
Targets: ours >= JaxMARL at 4,096 kitchens on every classic layout (aim 2x), and ours at 1,024
>= 20x our single ``env.step``.

    python -m benchmarks vector [--sizes 1 64 1024 4096] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from overcooked_pz.env import KitchenEnv  # noqa: E402
from overcooked_pz.layout import CLASSIC_LAYOUTS  # noqa: E402
from overcooked_pz.vector import BatchedKitchen  # noqa: E402

CLASSIC = dict(
    zip(CLASSIC_LAYOUTS, ("cramped_room", "asymm_advantages", "coord_ring", "forced_coord", "counter_circuit"))
)
"""Our layout -> JaxMARL's name for it."""

JAX_SCRIPT = r"""
import json, sys, time, io, contextlib
with contextlib.redirect_stdout(io.StringIO()):
    import jax, jax.numpy as jnp
    from jaxmarl import make
    from jaxmarl.environments.overcooked import overcooked_layouts
jobs, repeats, budget = json.loads(sys.argv[1])
out = {}
for name, sizes in jobs.items():
    env = make("overcooked", layout=overcooked_layouts[name])
    agents = list(env.agents)
    out[name] = {}
    for n in sizes:
        steps = max(20, min(2000, budget // n))
        def run(key, n=n, steps=steps):
            obs, state = jax.vmap(env.reset)(jax.random.split(key, n))
            def body(carry, _):
                state, key = carry
                key, ka, ks = jax.random.split(key, 3)
                acts = {a: jax.random.randint(jax.random.fold_in(ka, i), (n,), 0, 6) for i, a in enumerate(agents)}
                obs, state, rew, done, info = jax.vmap(env.step)(jax.random.split(ks, n), state, acts)
                return (state, key), sum(obs[a].sum() for a in agents)
            (_, _), kept = jax.lax.scan(body, (state, key), None, steps)
            return kept
        fn = jax.jit(run)
        fn(jax.random.PRNGKey(0)).block_until_ready()  # compile
        best = float("inf")
        for r in range(repeats):
            t = time.perf_counter()
            fn(jax.random.PRNGKey(r + 1)).block_until_ready()
            best = min(best, time.perf_counter() - t)
        out[name][n] = n * steps / best
print(json.dumps({"rates": out, "jax": jax.__version__, "devices": [str(d) for d in jax.devices()]}))
"""


def _steps(n: int, budget: int) -> int:
    return max(20, min(2000, budget // n))


def _time_ours(kitchens: BatchedKitchen, actions: np.ndarray, copy: bool) -> float:
    t = time.perf_counter()
    for a in actions:
        out = kitchens.step(a)
        if copy:
            out.obs.copy()
    return time.perf_counter() - t


def _time_single(env: KitchenEnv, joint: list) -> float:
    env.reset()
    agents = env.possible_agents
    t = time.perf_counter()
    for a in joint:
        if not env.agents:
            env.reset()
        env.step(dict(zip(agents, a)))
    return time.perf_counter() - t


def bench_layout(layout: str, sizes: list[int], repeats: int, budget: int, single_steps: int = 2000) -> dict:
    """Our rates on one layout; the repeats go round every measurement in turn, so that a burst
    of load elsewhere on the machine hits all of them alike (each figure: its best round)."""
    env = KitchenEnv(layout, horizon=400, obs_type="grid")
    joint = np.random.default_rng(0).integers(0, 6, size=(single_steps, len(env.possible_agents))).tolist()
    setups = {}
    for n in sizes:
        kitchens = BatchedKitchen(layout, n, obs_type="grid")
        actions = np.random.default_rng(0).integers(0, 6, size=(_steps(n, budget), n, kitchens.num_players))
        kitchens.reset()
        for a in actions[:5]:  # warm up the buffers
            kitchens.step(a)
        setups[n] = (kitchens, actions)
    best = {"single": float("inf")} | {(n, c): float("inf") for n in sizes for c in (False, True)}
    for _ in range(repeats):
        best["single"] = min(best["single"], _time_single(env, joint))
        for n, (kitchens, actions) in setups.items():
            for c in (False, True):
                best[(n, c)] = min(best[(n, c)], _time_ours(kitchens, actions, c))
    return {
        "single_env_step": single_steps / best["single"],
        "ours": {n: n * len(setups[n][1]) / best[(n, False)] for n in sizes},
        "ours_copied": {n: n * len(setups[n][1]) / best[(n, True)] for n in sizes},
    }


def bench_jax(python: str, layouts: list[str], sizes: list[int], repeats: int, budget: int) -> tuple[dict | None, str]:
    if not Path(python).exists():
        return None, f"JaxMARL skipped: no interpreter at {python} (see the module docstring)"
    jobs = {CLASSIC[name]: sizes for name in layouts}
    env = dict(os.environ, JAX_PLATFORMS="cpu")
    try:
        proc = subprocess.run(
            [python, "-c", JAX_SCRIPT, json.dumps([jobs, repeats, budget])],
            capture_output=True, text=True, timeout=3600, env=env,
        )  # fmt: skip
    except (OSError, subprocess.TimeoutExpired) as exc:
        return None, f"JaxMARL skipped: {exc}"
    if proc.returncode != 0:
        return None, f"JaxMARL skipped: it failed: {proc.stderr.strip().splitlines()[-1:]}"
    data = json.loads(proc.stdout.strip().splitlines()[-1])
    note = f"JaxMARL {data['jax']} on {', '.join(data['devices'])}"
    rates = {ours: {int(k): v for k, v in data["rates"][CLASSIC[ours]].items()} for ours in layouts}
    return rates, note


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1, 64, 1024, 4096])
    parser.add_argument("--layouts", nargs="+", default=list(CLASSIC), choices=list(CLASSIC))
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--budget", type=int, default=200_000, help="kitchen-steps per timing (at most 2,000 steps)")
    parser.add_argument("--jax-python", default="/opt/venv-jax/bin/python")
    parser.add_argument("--json", default=None, help="also write the figures here")
    args = parser.parse_args(argv)
    print(f"load average before: {os.getloadavg()[0]:.2f} on {os.cpu_count()} CPUs", file=sys.stderr)
    rows, note = [], ""
    for layout in args.layouts:  # JaxMARL and ours back to back per layout: under the same load
        print(f"{layout}: JaxMARL ...", file=sys.stderr)
        jax_rates, note = bench_jax(args.jax_python, [layout], args.sizes, args.repeats, args.budget)
        print(f"{layout}: ours ...", file=sys.stderr)
        row = {"layout": layout, **bench_layout(layout, args.sizes, args.repeats, args.budget), "jaxmarl": {}}
        for n in args.sizes:
            if jax_rates is not None:
                row["jaxmarl"][n] = jax_rates[layout].get(n)
        rows.append(row)
    big, mid = max(args.sizes), 1024 if 1024 in args.sizes else max(args.sizes)
    head = " | ".join(f"{n}: ours / copied / JaxMARL" for n in args.sizes)
    print(f"\nenv-steps/s with grid observations (best of {args.repeats}); {note}")
    print(f"| layout | single env.step | {head} | ours/JaxMARL @{big} | ours@{mid} / env.step |")
    print("|---|---|" + "---|" * len(args.sizes) + "---|---|")
    for row in rows:
        cells = []
        for n in args.sizes:
            j = row["jaxmarl"].get(n)
            cells.append(f"{_fmt(row['ours'][n])} / {_fmt(row['ours_copied'][n])} / {_fmt(j) if j else '-'}")
        j = row["jaxmarl"].get(big)
        vs_jax = f"{row['ours'][big] / j:.2f}x" if j else "-"
        print(
            f"| {row['layout']} | {_fmt(row['single_env_step'])} | {' | '.join(cells)} | {vs_jax} | {row['ours'][mid] / row['single_env_step']:.1f}x |"
        )
    print(f"load average after: {os.getloadavg()[0]:.2f}", file=sys.stderr)
    if args.json:
        Path(args.json).write_text(json.dumps({"note": note, "rows": rows, "load_after": os.getloadavg()[0]}, indent=1))
    return 0


def _fmt(rate: float) -> str:
    return f"{rate / 1e6:.2f}M" if rate >= 1e6 else f"{rate / 1e3:.0f}k" if rate >= 1e3 else f"{rate:.0f}"


if __name__ == "__main__":
    sys.exit(main())
