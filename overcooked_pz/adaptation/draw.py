"""A frame drawn like the paper's scenario figures: both agents, their goal cells marked "G" in
their colours (robot blue, human green), their greedy paths as arrows, and the oracle's
instruction as the caption."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.render import AGENT_COLORS, Annotations, render_rgb, save_png


def frame_annotations(situation: Situation, caption: str | None = None) -> Annotations:
    """Goals, paths and caption (default: the oracle's instruction and label type)."""
    s = situation
    if caption is None:
        label = oracle.label(s, with_cbs=False)
        caption = f"{label.instruction}  [{label.type}]"
    goals = {i: g.target for i, g in enumerate(s.goals) if g.target is not None}
    paths = {i: s.paths[i] for i in range(2) if len(s.paths[i]) > 1}
    return Annotations(goals=goals, paths=paths, caption=caption)


def draw_situation(situation: Situation, *, caption: str | None = None, tile: int = 60) -> np.ndarray:
    """The picture as an ``(H, W, 3)`` array; the robot is always blue, the human green."""
    colors = {f"agent_{situation.robot}": AGENT_COLORS[0], f"agent_{situation.human}": AGENT_COLORS[1]}
    annotations = frame_annotations(situation, caption)
    return render_rgb(situation.layout, situation.state, tile=tile, colors=colors, annotations=annotations)


def save_situation_png(situation: Situation, path: str | Path, *, caption: str | None = None, tile: int = 60) -> Path:
    return save_png(draw_situation(situation, caption=caption, tile=tile), path)
