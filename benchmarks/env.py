"""Steps per second of the raw transition and of ``env.step`` per observation type, against
Overcooked-AI on the same joint-action streams, measured in one run.

Overcooked-AI is timed when ``overcooked_ai_py`` is importable here, or in another interpreter
given with ``--reference-python`` (e.g. a venv with ``pip install overcooked-ai scipy 'numpy<2'``).
Targets: >= 10x the reference's transition rate and >= 5x its env step.

    python -m benchmarks env [--steps 20000] [--reference-python /tmp/ocai/bin/python]
"""

from __future__ import annotations

import argparse
import json
import random
import subprocess
import sys
import time

LAYOUTS = (
    "cramped_room",
    "asymmetric_advantages",
    "coordination_ring",
    "forced_coordination",
    "counter_circuit_o_1order",
)

REFERENCE = r"""
import json, random, sys, time, logging, io, contextlib
with contextlib.redirect_stdout(io.StringIO()):
    from overcooked_ai_py.mdp.overcooked_mdp import OvercookedGridworld
    from overcooked_ai_py.mdp.overcooked_env import OvercookedEnv
    from overcooked_ai_py.mdp.actions import Action
layouts, steps, seed = json.loads(sys.argv[1])
out = {}
for name in layouts:
    with contextlib.redirect_stdout(io.StringIO()):
        mdp = OvercookedGridworld.from_layout_name(name)
        rng = random.Random(seed)
        joint = [(Action.INDEX_TO_ACTION[rng.randrange(6)], Action.INDEX_TO_ACTION[rng.randrange(6)]) for _ in range(steps)]
        state = mdp.get_standard_start_state()
        t = time.perf_counter()
        for a in joint:
            state, _ = mdp.get_state_transition(state, a)
        transition = steps / (time.perf_counter() - t)
        env = OvercookedEnv.from_mdp(mdp, horizon=10**9)
        env.reset()
        env.step(joint[0])  # the first step builds a motion planner: not timed
        t = time.perf_counter()
        for a in joint:
            env.step(a)
        env_step = steps / (time.perf_counter() - t)
        t = time.perf_counter()
        for a in joint[: steps // 4]:
            mdp.lossless_state_encoding(env.state)
        lossless = (steps // 4) / (time.perf_counter() - t)
    out[name] = {"transition": transition, "env_step": env_step, "lossless_encoding": lossless}
print(json.dumps(out))
"""


def joint_actions(steps: int, seed: int) -> list[tuple[int, int]]:
    """The same stream the reference uses: two seeded draws per step from one generator."""
    rng = random.Random(seed)
    return [(rng.randrange(6), rng.randrange(6)) for _ in range(steps)]


def ours(layouts: tuple[str, ...], steps: int, seed: int) -> dict[str, dict[str, float]]:
    import overcooked_pz
    from overcooked_pz.rules import initial_state, step

    out: dict[str, dict[str, float]] = {}
    for name in layouts:
        layout = overcooked_pz.load_layout(name)
        joint = joint_actions(steps, seed)
        state = initial_state(layout)
        t = time.perf_counter()
        for a in joint:
            state, _ = step(layout, state, a)
        row = {"transition": steps / (time.perf_counter() - t)}
        for obs_type in ("grid", "vector", "dict", "text"):
            env = overcooked_pz.parallel_env(layout=layout, horizon=10**9, obs_type=obs_type)
            env.reset()
            n = steps if obs_type == "vector" else steps // 4
            t = time.perf_counter()
            for a0, a1 in joint[:n]:
                env.step({"agent_0": a0, "agent_1": a1})
            row[f"env_step_{obs_type}"] = n / (time.perf_counter() - t)
        out[name] = row
    return out


def reference(python: str | None, layouts: tuple[str, ...], steps: int, seed: int) -> dict | None:
    cmd = [python or sys.executable, "-c", REFERENCE, json.dumps([list(layouts), steps, seed])]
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
    parser.add_argument("--layouts", nargs="*", default=list(LAYOUTS))
    parser.add_argument("--reference-python", default=None, help="interpreter with overcooked_ai_py installed")
    args = parser.parse_args(argv)
    layouts = tuple(args.layouts)
    ref = reference(args.reference_python, layouts, args.steps, args.seed)
    mine = ours(layouts, args.steps, args.seed)
    cols = ["transition", "env_step_vector", "env_step_grid", "env_step_dict", "env_step_text"]
    print(
        "steps/s"
        + "".join(f" | {c:>16}" for c in cols)
        + (
            " | ref transition | ref env.step | ref lossless | x transition | x env.step(vector) | x grid obs"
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
            line += (
                f" | {row['transition'] / r['transition']:>11.1f}x | {row['env_step_vector'] / r['env_step']:>17.1f}x"
            )
            line += f" | {row['env_step_grid'] / r['lossless_encoding']:>9.1f}x"
        print(line)
    if ref:
        tx = min(mine[n]["transition"] / ref[n]["transition"] for n in layouts)
        ex = min(mine[n]["env_step_vector"] / ref[n]["env_step"] for n in layouts)
        print(f"worst ratio: transition {tx:.1f}x (target 10x), env.step {ex:.1f}x (target 5x)")


if __name__ == "__main__":
    main()
