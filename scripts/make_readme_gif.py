"""Draw the README's picture: two greedy agents in a kitchen, as a small looping GIF.

The frames come from the project's own renderer (:func:`overcooked_pz.render.render_rgb`) over a
short game played through the pure rules (:func:`overcooked_pz.step`); Pillow writes the GIF with
one shared palette so the file stays small (well under 1 MB). Same arguments, same file.

    python scripts/make_readme_gif.py                       # docs/assets/kitchen.gif
    python scripts/make_readme_gif.py --layout monta_19 --ticks 40 --out runs/kitchen.gif
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

import numpy as np
from PIL import Image

import overcooked_pz
from baselines.greedy import GreedyAgent
from overcooked_pz.layout import LayoutError
from overcooked_pz.render import render_rgb

log = logging.getLogger("make_readme_gif")
MAX_BYTES = 1_000_000  # the README's picture must stay small


def greedy_frames(layout_name: str, ticks: int, seed: int, tile: int) -> list[np.ndarray]:
    """The start frame and one frame per tick of a greedy+greedy game (no clock: greedy is instant)."""
    layout = overcooked_pz.load_layout(layout_name)
    agents = [GreedyAgent() for _ in range(layout.num_players)]
    for index, agent in enumerate(agents):
        agent.reset(layout, index, seed=seed + index)
    state = overcooked_pz.initial_state(layout)
    frames = [render_rgb(layout, state, horizon=ticks, tile=tile)]
    for _ in range(ticks):
        joint = [agent.act(state, None) for agent in agents]
        state, _ = overcooked_pz.step(layout, state, joint)
        frames.append(render_rgb(layout, state, horizon=ticks, tile=tile))
    return frames


def save_small_gif(frames: list[np.ndarray], path: Path, fps: float) -> int:
    """One adaptive palette for every frame (the kitchen has few colours), so frames compress well."""
    images = [Image.fromarray(frame) for frame in frames]
    palette = images[0].quantize(colors=64, method=Image.Quantize.MEDIANCUT)
    paletted = [image.quantize(palette=palette, dither=Image.Dither.NONE) for image in images]
    path.parent.mkdir(parents=True, exist_ok=True)
    paletted[0].save(
        path,
        format="GIF",
        save_all=True,
        append_images=paletted[1:],
        duration=max(20, round(1000 / fps)),
        loop=0,
        optimize=True,
    )
    return path.stat().st_size


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layout", default="cramped_room", help="a shipped layout name or a layout file")
    parser.add_argument("--ticks", type=int, default=80, help="ticks of play (one frame each)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--tile", type=int, default=64, help="pixels per cell")
    parser.add_argument("--fps", type=float, default=6.0)
    parser.add_argument("--out", type=Path, default=Path("docs/assets/kitchen.gif"))
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    if args.ticks < 1 or args.fps <= 0:
        parser.error(f"--ticks and --fps must be positive, got {args.ticks} and {args.fps}")
    try:
        frames = greedy_frames(args.layout, args.ticks, args.seed, args.tile)
    except LayoutError as exc:
        parser.error(f"--layout: {exc}")
    size = save_small_gif(frames, args.out, args.fps)
    log.info("wrote %s: %d frames, %.0f KB", args.out, len(frames), size / 1000)
    if size > MAX_BYTES:
        log.error(
            "%s is %d bytes, over the %d-byte limit: use fewer --ticks or a smaller --tile", args.out, size, MAX_BYTES
        )
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
