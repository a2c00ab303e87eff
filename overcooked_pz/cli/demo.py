"""``overcooked-pz demo``: a short episode of two seeded random agents, drawn as a PNG strip.

The quickest check that the install works end to end (environment, rules, renderer).
"""

from __future__ import annotations

import argparse

import numpy as np

import overcooked_pz
from overcooked_pz.errors import UserError
from overcooked_pz.render import render_rgb, save_gif, save_strip


class DemoArgumentError(UserError):
    """A demo option out of range."""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "demo",
        help="play a short random episode and draw it",
        description="Play a short episode with seeded random agents; write a PNG strip (and a GIF) and print the score.",
    )
    parser.add_argument("--layout", default="cramped_room", help="a shipped layout name or a layout file")
    parser.add_argument("--steps", type=int, default=60, help="episode length in steps (default 60)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the random agents (default 0)")
    parser.add_argument("--out", default="demo.png", help="PNG strip to write (default demo.png)")
    parser.add_argument("--gif", default=None, help="also write every frame to this GIF")
    parser.add_argument("--frames", type=int, default=8, help="frames in the strip (default 8)")
    parser.add_argument("--columns", type=int, default=4, help="frames per strip row (default 4)")
    parser.add_argument("--tile", type=int, default=40, help="pixels per grid cell (default 40)")
    parser.set_defaults(func=run)


def _check(args: argparse.Namespace) -> None:
    for name, low, high in (("steps", 1, 100_000), ("frames", 1, 64), ("columns", 1, 64), ("tile", 8, 400)):
        value = getattr(args, name)
        if not low <= value <= high:
            raise DemoArgumentError(f"--{name}: {value} is out of range ({low} to {high})")


def play(layout: str, steps: int, seed: int, tile: int) -> tuple[list[np.ndarray], float, float]:
    """Frames (the start and after every step), and the team's sparse and shaped totals."""
    env = overcooked_pz.parallel_env(layout=layout, horizon=steps, render_mode="rgb_array")
    env.reset(seed=seed)
    rngs = {a: np.random.default_rng([seed, i]) for i, a in enumerate(env.possible_agents)}
    frames = [_frame(env, tile)]
    sparse = shaped = 0.0
    while env.agents:
        actions = {a: int(rngs[a].integers(env.action_space(a).n)) for a in env.agents}
        _, _, _, _, infos = env.step(actions)
        sparse += sum(info["sparse_reward"] for info in infos.values())
        shaped += sum(info["shaped_reward"] for info in infos.values())
        frames.append(_frame(env, tile))
    env.close()
    return frames, sparse, shaped


def _frame(env: overcooked_pz.KitchenEnv, tile: int) -> np.ndarray:
    """The environment's own frame at the default tile size, else the same drawing at ``tile``."""
    if tile == 40:
        return env.render()
    return render_rgb(env.layout, env.game_state, horizon=env.horizon, tile=tile)


def pick(frames: list[np.ndarray], count: int) -> list[np.ndarray]:
    """``count`` frames evenly spread from the first to the last."""
    if count >= len(frames):
        return frames
    idx = np.linspace(0, len(frames) - 1, count).round().astype(int)
    return [frames[i] for i in idx]


def run(args: argparse.Namespace) -> int:
    _check(args)
    frames, sparse, shaped = play(args.layout, args.steps, args.seed, args.tile)
    strip = save_strip(pick(frames, args.frames), args.out, columns=args.columns)
    print(f"layout {args.layout}, {args.steps} steps, seed {args.seed}: score {sparse:g} (shaped {shaped:g})")
    print(f"wrote {strip}")
    if args.gif:
        gif = save_gif(frames, args.gif, fps=overcooked_pz.KitchenEnv.metadata["render_fps"])
        print(f"wrote {gif} ({len(frames)} frames)")
    return 0
