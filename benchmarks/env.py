"""Steps per second of the raw transition and of ``env.step`` per observation type, against
Overcooked-AI on the same joint-action streams, measured in one run.

Overcooked-AI is timed when ``overcooked_ai_py`` is importable here, or in another interpreter
given with ``--reference-python`` (e.g. a venv with ``pip install overcooked-ai scipy 'numpy<2'``).
Rates are steps per second of this process's CPU time (``time.process_time``), the best of
``--repeats`` loops: on a shared, loaded machine wall-clock rates of the reference and ours,
timed minutes apart, swing 2-3x with the other processes, CPU time far less.
Targets: >= 10x the reference's transition rate, >= 10x its env step with the lossless grid
(``env.step`` then ``lossless_state_encoding``, what its gym wrapper does per step, against our
``env.step`` with ``obs_type="grid"``), and >= 5x its bare env step (ours with ``vector``).

    python -m benchmarks env [--steps 20000] [--repeats 3] [--reference-python /tmp/ocai/bin/python]
"""

from __future__ import annotations

import argparse
import json
import random
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any

from overcooked_pz.layout import CLASSIC_LAYOUTS

LAYOUTS = CLASSIC_LAYOUTS

REFERENCE = r"""
import json, random, sys, time, logging, io, contextlib
with contextlib.redirect_stdout(io.StringIO()):
    from overcooked_ai_py.mdp.overcooked_mdp import OvercookedGridworld
    from overcooked_ai_py.mdp.overcooked_env import OvercookedEnv
    from overcooked_ai_py.mdp.actions import Action
layouts, steps, seed, repeats = json.loads(sys.argv[1])


def best(loop, n):
    rates = []
    for _ in range(repeats):
        t = time.process_time()
        loop()
        rates.append(n / (time.process_time() - t))
    return max(rates)


out = {}
for name in layouts:
    with contextlib.redirect_stdout(io.StringIO()):
        mdp = OvercookedGridworld.from_layout_name(name)
        rng = random.Random(seed)
        joint = [(Action.INDEX_TO_ACTION[rng.randrange(6)], Action.INDEX_TO_ACTION[rng.randrange(6)]) for _ in range(steps)]

        def transitions():
            state = mdp.get_standard_start_state()
            for a in joint:
                state, _ = mdp.get_state_transition(state, a)

        env = OvercookedEnv.from_mdp(mdp, horizon=10**9)
        env.reset()
        env.step(joint[0])  # the first step builds a motion planner: not timed

        def env_steps():
            for a in joint:
                env.step(a)

        def encodings():
            for a in joint[: steps // 4]:
                mdp.lossless_state_encoding(env.state)

        def env_steps_lossless():
            for a in joint[: steps // 4]:
                state, _, _, _ = env.step(a)
                mdp.lossless_state_encoding(state)

        transition = best(transitions, steps)
        env_step = best(env_steps, steps)
        lossless = best(encodings, steps // 4)
        env_step_lossless = best(env_steps_lossless, steps // 4)
    out[name] = {
        "transition": transition,
        "env_step": env_step,
        "lossless_encoding": lossless,
        "env_step_lossless": env_step_lossless,
    }
print(json.dumps(out))
"""


def joint_actions(steps: int, seed: int) -> list[tuple[int, int]]:
    """The same stream the reference uses: two seeded draws per step from one generator."""
    rng = random.Random(seed)
    return [(rng.randrange(6), rng.randrange(6)) for _ in range(steps)]


def best_rate(loop: Callable[..., None], args: tuple, n: int, repeats: int) -> float:
    """Steps per second of the least disturbed of ``repeats`` timed runs of ``loop(*args)``."""
    rates = []
    for _ in range(repeats):
        t = time.process_time()
        loop(*args)
        rates.append(n / (time.process_time() - t))
    return max(rates)


def _transitions(layout: Any, joint: list[tuple[int, int]]) -> None:
    from overcooked_pz.rules import initial_state, step

    state = initial_state(layout)
    for a in joint:
        state, _ = step(layout, state, a)


def _env_steps(env: Any, joint: list[tuple[int, int]]) -> None:
    for a0, a1 in joint:
        env.step({"agent_0": a0, "agent_1": a1})


def ours(layouts: tuple[str, ...], steps: int, seed: int, repeats: int = 1) -> dict[str, dict[str, float]]:
    import overcooked_pz

    out: dict[str, dict[str, float]] = {}
    for name in layouts:
        layout = overcooked_pz.load_layout(name)
        joint = joint_actions(steps, seed)
        row = {"transition": best_rate(_transitions, (layout, joint), steps, repeats)}
        for obs_type in ("grid", "vector", "dict", "text"):
            env = overcooked_pz.parallel_env(layout=layout, horizon=10**9, obs_type=obs_type)
            env.reset()
            n = steps if obs_type == "vector" else steps // 4
            row[f"env_step_{obs_type}"] = best_rate(_env_steps, (env, joint[:n]), n, repeats)
        out[name] = row
    return out


def reference(python: str | None, layouts: tuple[str, ...], steps: int, seed: int, repeats: int = 1) -> dict | None:
    cmd = [python or sys.executable, "-c", REFERENCE, json.dumps([list(layouts), steps, seed, repeats])]
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    except (OSError, subprocess.TimeoutExpired) as exc:
        print(f"reference not timed: {exc}", file=sys.stderr)
        return None
    if done.returncode != 0:
        print(
            "reference not timed (overcooked_ai_py not importable): " + done.stderr.strip().splitlines()[-1],
            file=sys.stderr,
        )
        return None
    return json.loads(done.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--repeats", type=int, default=3, help="timed loops per rate; the best counts")
    parser.add_argument("--layouts", nargs="*", default=list(LAYOUTS))
    parser.add_argument("--reference-python", default=None, help="interpreter with overcooked_ai_py installed")
    args = parser.parse_args(argv)
    layouts = tuple(args.layouts)
    ref = reference(args.reference_python, layouts, args.steps, args.seed, args.repeats)
    mine = ours(layouts, args.steps, args.seed, args.repeats)
    cols = ["transition", "env_step_vector", "env_step_grid", "env_step_dict", "env_step_text"]
    print(
        "steps/s"
        + "".join(f" | {c:>16}" for c in cols)
        + (
            " | ref transition | ref env.step | ref lossless | ref step+lossless"
            " | x transition | x env.step(vector) | x grid obs | x env.step(grid)"
            if ref
            else ""
        )
    )
    for name in layouts:
        row = mine[name]
        line = f"{name:<26}" + "".join(f" | {row[c]:>16,.0f}" for c in cols)
        if ref:
            r = ref[name]
            line += f" | {r['transition']:>14,.0f} | {r['env_step']:>12,.0f} | {r['lossless_encoding']:>12,.0f}"
            line += f" | {r['env_step_lossless']:>17,.0f}"
            line += (
                f" | {row['transition'] / r['transition']:>11.1f}x | {row['env_step_vector'] / r['env_step']:>17.1f}x"
            )
            line += f" | {row['env_step_grid'] / r['lossless_encoding']:>9.1f}x"
            line += f" | {row['env_step_grid'] / r['env_step_lossless']:>15.1f}x"
        print(line)
    if ref:
        tx = min(mine[n]["transition"] / ref[n]["transition"] for n in layouts)
        gx = min(mine[n]["env_step_grid"] / ref[n]["env_step_lossless"] for n in layouts)
        ex = min(mine[n]["env_step_vector"] / ref[n]["env_step"] for n in layouts)
        print(
            f"worst ratio: transition {tx:.1f}x (target 10x), env.step with the lossless grid {gx:.1f}x (target 10x),"
            f" bare env.step {ex:.1f}x (target 5x)"
        )


if __name__ == "__main__":
    main()
