"""Colours and drawing primitives shared by the tiles, the frame and other modules' marks
(:func:`draw_cross`, :func:`draw_arrow`, :func:`draw_label`, :func:`draw_goal`, :func:`draw_path`)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from functools import lru_cache
from types import MappingProxyType

from PIL import ImageDraw, ImageFont

from overcooked_pz.constants import Pos
from overcooked_pz.errors import UserError
from overcooked_pz.tiles import STANDARD_TILES

RGB = tuple[int, int, int]
Box = tuple[int, int, int, int]
Font = ImageFont.FreeTypeFont | ImageFont.ImageFont

DEFAULT_COLORS: Mapping[str, RGB] = MappingProxyType(
    {
        "floor": (238, 230, 214),
        "floor_line": (222, 212, 192),
        "counter": (176, 132, 88),
        "counter_edge": (120, 86, 54),
        **STANDARD_TILES.palette,  # each ingredient's name, name_dark and name_box
        "leaf": (64, 150, 56),
        "dish": (250, 250, 250),
        "dish_rim": (150, 150, 160),
        "dish_box": (206, 214, 226),
        "pot": (64, 66, 72),
        "pot_rim": (30, 30, 34),
        "serving": (118, 186, 128),
        "serving_inner": (188, 228, 190),
        "timer": (255, 255, 255),
        "ready": (70, 210, 90),
        "progress_bg": (40, 40, 40),
        "progress": (245, 160, 40),
        "bar": (44, 46, 54),
        "bar_text": (240, 240, 240),
        "bonus": (240, 196, 40),
        "cross": (220, 30, 30),
        "outline": (24, 24, 28),
    }
)
"""Named colours; ``render_rgb(colors=...)`` overrides any of them (and ``agent_0``, ``agent_1``...)."""

AGENT_COLORS: tuple[RGB, ...] = (
    (44, 104, 224),  # agent 0: blue (the robot in the paper)
    (46, 170, 72),  # agent 1: green (the human)
    (236, 120, 30),
    (150, 70, 190),
    (220, 60, 140),
    (40, 170, 180),
)


class RenderError(UserError):
    """A picture that cannot be written (bad path, no frames, bad size)."""


@lru_cache(maxsize=32)
def get_font(size: int) -> Font:
    """Pillow's bundled font at ``size`` pixels (Pillow >= 10.1), else its small bitmap font."""
    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1 has no sized default font
        return ImageFont.load_default()


def cell_box(x: int, y: int, tile: int) -> Box:
    """Pixel box ``(left, top, right, bottom)`` of grid cell ``(x, y)`` (inclusive corners)."""
    return (x * tile, y * tile, (x + 1) * tile - 1, (y + 1) * tile - 1)


def cell_center(x: int, y: int, tile: int) -> tuple[float, float]:
    """Pixel centre of grid cell ``(x, y)``."""
    return (x * tile + (tile - 1) / 2, y * tile + (tile - 1) / 2)


def inset(box: Box, margin: float) -> Box:
    """``box`` shrunk by ``margin`` pixels on every side."""
    m = int(round(margin))
    return (box[0] + m, box[1] + m, box[2] - m, box[3] - m)


def circle_box(center: tuple[float, float], radius: float) -> Box:
    cx, cy = center
    return (round(cx - radius), round(cy - radius), round(cx + radius), round(cy + radius))


def text_size(text: str, font: Font) -> tuple[int, int]:
    left, top, right, bottom = font.getbbox(text)
    return (int(right - left), int(bottom - top))


def draw_label(
    draw: ImageDraw.ImageDraw,
    xy: tuple[float, float],
    text: str,
    color: RGB,
    *,
    size: int = 12,
    anchor: str = "mm",
    outline: RGB | None = None,
) -> None:
    """Text at ``xy`` (``anchor`` as in Pillow: ``mm`` centred, ``la`` top-left), with an optional
    one-pixel outline so it reads on any background."""
    font = get_font(size)
    try:
        kwargs = {"anchor": anchor, "stroke_width": 1 if outline else 0, "stroke_fill": outline}
        draw.text(xy, text, fill=color, font=font, **kwargs)
    except (ValueError, TypeError):  # bitmap fonts take no anchor or stroke
        w, h = text_size(text, font)
        x = xy[0] - (w / 2 if anchor[0] == "m" else 0)
        y = xy[1] - (h / 2 if anchor[1] == "m" else 0)
        draw.text((x, y), text, fill=color, font=font)


def draw_cross(draw: ImageDraw.ImageDraw, box: Box, color: RGB = DEFAULT_COLORS["cross"], width: int = 3) -> None:
    """A cross from corner to corner of ``box`` (e.g. a cell ruled out)."""
    left, top, right, bottom = box
    draw.line((left, top, right, bottom), fill=color, width=width)
    draw.line((left, bottom, right, top), fill=color, width=width)


def draw_arrow(
    draw: ImageDraw.ImageDraw,
    start: tuple[float, float],
    end: tuple[float, float],
    color: RGB,
    width: int = 3,
    head: float | None = None,
) -> None:
    """A straight arrow from ``start`` to ``end`` with a filled head at ``end``."""
    (x0, y0), (x1, y1) = start, end
    length = math.hypot(x1 - x0, y1 - y0)
    if length < 1:
        return
    head = head if head is not None else max(4.0, width * 2.5)
    ux, uy = (x1 - x0) / length, (y1 - y0) / length
    bx, by = x1 - ux * head, y1 - uy * head
    draw.line((x0, y0, bx, by), fill=color, width=width)
    half = head * 0.6
    draw.polygon([(x1, y1), (bx - uy * half, by + ux * half), (bx + uy * half, by - ux * half)], fill=color)


def draw_check(draw: ImageDraw.ImageDraw, box: Box, color: RGB, width: int = 3) -> None:
    """A tick mark filling ``box`` (a ready soup)."""
    left, top, right, bottom = box
    w, h = right - left, bottom - top
    points = [(left, top + h * 0.55), (left + w * 0.38, bottom), (right, top)]
    draw.line(points, fill=color, width=width, joint="curve")


def draw_goal(draw: ImageDraw.ImageDraw, cell: Pos, tile: int, color: RGB) -> None:
    """An agent's goal cell: a frame and a "G" in the agent's colour."""
    box = inset(cell_box(*cell, tile), max(1, tile // 20))
    draw.rectangle(box, outline=color, width=max(2, tile // 14))
    corner = (box[0] + tile * 0.2, box[1] + tile * 0.2)
    draw_label(draw, corner, "G", color, size=max(9, tile // 3), outline=(255, 255, 255))


def draw_path(draw: ImageDraw.ImageDraw, cells: Sequence[Pos], tile: int, color: RGB) -> None:
    """Arrows from cell centre to cell centre along ``cells`` (an agent's planned route)."""
    width = max(2, tile // 14)
    for a, b in zip(cells, cells[1:], strict=False):
        ca, cb = cell_center(*a, tile), cell_center(*b, tile)
        # Stop short of the centre so consecutive arrows read as separate steps.
        end = (cb[0] - (cb[0] - ca[0]) * 0.25, cb[1] - (cb[1] - ca[1]) * 0.25)
        draw_arrow(draw, ca, end, color, width=width)


def agent_color(index: int, colors: Mapping[str, RGB] | None = None) -> RGB:
    """Agent ``index``'s colour: blue, green, then more; ``colors["agent_<i>"]`` overrides it."""
    key = f"agent_{index}"
    if colors and key in colors:
        return tuple(colors[key])  # type: ignore[return-value]
    return AGENT_COLORS[index % len(AGENT_COLORS)]


# ---------------------------------------------------------------- icons
