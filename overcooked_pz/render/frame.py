"""The top-down RGB frame: the grid at the image origin (cell ``(x, y)`` covers
:func:`~overcooked_pz.render.draw.cell_box`), the players, optional :class:`Annotations`, and a
status bar with the clock and the orders."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from PIL import Image, ImageDraw

from overcooked_pz.constants import Pos
from overcooked_pz.layout import Layout
from overcooked_pz.recipes import Recipe
from overcooked_pz.render.draw import (
    RGB,
    RenderError,
    agent_color,
    cell_box,
    cell_center,
    circle_box,
    draw_cross,
    draw_goal,
    draw_label,
    draw_path,
    get_font,
    inset,
    text_size,
)
from overcooked_pz.render.tiles import draw_cell, draw_object, ingredient_dots, palette
from overcooked_pz.state import OvercookedState
from overcooked_pz.tiles import TileSet


@dataclass(frozen=True)
class Annotations:
    """Extra marks drawn over a frame: red crosses on cells, each agent's goal cell (a "G" in its
    colour), each agent's planned path (arrows in its colour), and a caption line in the bar."""

    crosses: tuple[Pos, ...] = ()
    goals: Mapping[int, Pos] = field(default_factory=dict)
    paths: Mapping[int, Sequence[Pos]] = field(default_factory=dict)
    caption: str = ""


def _draw_player(
    draw: ImageDraw.ImageDraw,
    index: int,
    state: OvercookedState,
    pal: Mapping[str, RGB],
    colors: Mapping[str, RGB] | None,
    tile: int,
    tiles: TileSet,
) -> None:
    """A coloured disc with a pointed nose toward its facing and its held item in front."""
    player = state.players[index]
    color = agent_color(index, colors)
    center = cell_center(*player.position, tile)
    cx, cy = center
    dx, dy = player.orientation
    radius = tile * 0.3
    # Nose: a triangle from the body edge toward the facing cell.
    tip = (cx + dx * tile * 0.48, cy + dy * tile * 0.48)
    base = (cx + dx * radius * 0.6, cy + dy * radius * 0.6)
    half = radius * 0.6
    draw.polygon(
        [tip, (base[0] - dy * half, base[1] + dx * half), (base[0] + dy * half, base[1] - dx * half)],
        fill=pal["outline"],
    )
    draw.ellipse(circle_box(center, radius), fill=color, outline=pal["outline"], width=max(1, tile // 20))
    if player.held is not None:
        hand = (cx + dx * tile * 0.27, cy + dy * tile * 0.27)
        draw_object(draw, player.held, hand, tile * 0.2, pal, tiles)


def _draw_annotations(
    draw: ImageDraw.ImageDraw,
    notes: Annotations,
    colors: Mapping[str, RGB] | None,
    pal: Mapping[str, RGB],
    tile: int,
    *,
    players_drawn: bool,
) -> None:
    """Paths go under the players, goals and crosses over them."""
    if not players_drawn:
        for agent, cells in notes.paths.items():
            draw_path(draw, list(cells), tile, agent_color(agent, colors))
        return
    for agent, cell in notes.goals.items():
        draw_goal(draw, cell, tile, agent_color(agent, colors))
    for cell in notes.crosses:
        draw_cross(draw, inset(cell_box(*cell, tile), tile * 0.12), pal["cross"], width=max(2, tile // 10))


# ---------------------------------------------------------------- status bar


def _order_chips(layout: Layout, state: OvercookedState, font_size: int) -> list[tuple[Recipe, str, int]]:
    """Each order with its value text and chip width (dots, then the value)."""
    book, pad = layout.recipe_book, max(4, font_size // 2)
    chips = []
    for recipe in state.all_orders:
        value = f"{book.order_value(recipe, state.all_orders, state.bonus_orders):g}"
        dots = len(recipe.ingredients) * 2.2 * _chip_dot(font_size)
        chips.append((recipe, value, int(pad + dots + pad / 2 + text_size(value, get_font(font_size - 1))[0] + pad)))
    return chips


def _chip_dot(font_size: int) -> float:
    return font_size * 0.3


def _chip_spots(widths: Sequence[int], font_size: int, width: int) -> list[tuple[int, int]]:
    """Top-left corners (relative to the order rows) of each chip, wrapping at ``width``."""
    pad = max(4, font_size // 2)
    h = _chip_height(font_size)
    spots, x, y = [], pad, 0
    for w in widths:
        if x + w > width - pad and x > pad:
            x, y = pad, y + h + pad // 2
        spots.append((x, y))
        x += w + pad // 2
    return spots


def _chip_height(font_size: int) -> int:
    return int(font_size * 1.6)


def _bar_lines(state: OvercookedState, horizon: int | None, caption: str, width: int, font_size: int) -> list[str]:
    """The clock line, then the caption's lines, each wrapped at spaces to the bar's width (never cut off)."""
    clock = f"t {state.timestep}"
    if horizon is not None:
        clock += f"/{horizon}   {max(0, horizon - state.timestep)} left"
    room, font, lines = width - 2 * max(4, font_size // 2), get_font(font_size), [clock]
    for part in caption.splitlines():
        first = len(lines)
        for word in part.split():
            if len(lines) > first and text_size(f"{lines[-1]} {word}", font)[0] <= room:
                lines[-1] += f" {word}"
            else:
                lines.append(word)
    return lines


def _bar_height(chips: Sequence[tuple[Recipe, str, int]], width: int, font_size: int, lines: int) -> int:
    pad = max(4, font_size // 2)
    spots = _chip_spots([c[2] for c in chips], font_size, width)
    rows_h = spots[-1][1] + _chip_height(font_size) if spots else 0
    return pad + lines * (font_size + pad // 2) + rows_h + pad


def _draw_bar(
    draw: ImageDraw.ImageDraw,
    state: OvercookedState,
    chips: Sequence[tuple[Recipe, str, int]],
    top: int,
    size: tuple[int, int],
    lines: list[str],
    pal: Mapping[str, RGB],
    font_size: int,
) -> None:
    """Clock (and time left), optional caption, then one chip per order: ingredient dots and value,
    with a gold border on bonus orders."""
    width, height = size
    pad = max(4, font_size // 2)
    draw.rectangle((0, top, width - 1, top + height - 1), fill=pal["bar"])
    y = top + pad
    for line in lines:
        draw_label(draw, (pad, y), line, pal["bar_text"], size=font_size, anchor="la")
        y += font_size + pad // 2
    h = _chip_height(font_size)
    r = _chip_dot(font_size)
    for (recipe, value, w), (x, dy) in zip(chips, _chip_spots([c[2] for c in chips], font_size, width), strict=True):
        box = (x, y + dy, x + w, y + dy + h)
        bonus = recipe in state.bonus_orders
        outline = pal["bonus"] if bonus else pal["outline"]
        draw.rounded_rectangle(box, radius=h // 3, fill=(250, 246, 236), outline=outline, width=2 if bonus else 1)
        dots_w = len(recipe.ingredients) * 2.2 * r
        ingredient_dots(draw, recipe.ingredients, (x + pad + dots_w / 2 - r * 0.1, y + dy + h / 2), r * 3.2, pal)
        draw_label(draw, (x + w - pad, y + dy + h / 2), value, pal["outline"], size=font_size - 1, anchor="rm")


# ---------------------------------------------------------------- frames


def render_image(
    layout: Layout,
    state: OvercookedState,
    *,
    horizon: int | None = None,
    tile: int = 40,
    colors: Mapping[str, RGB] | None = None,
    annotations: Annotations | None = None,
) -> Image.Image:
    """The frame as a Pillow image, for callers that draw more on it (see :func:`cell_box`)."""
    if tile < 8:
        raise RenderError(f"tile: {tile} pixels is too small to draw (need at least 8)")
    pal = palette(colors, layout.tiles)
    notes = annotations or Annotations()
    width, grid_h = layout.width * tile, layout.height * tile
    font_size = max(10, min(18, tile * 3 // 10))
    lines = _bar_lines(state, horizon, notes.caption, width, font_size)
    chips = _order_chips(layout, state, font_size)
    bar_h = _bar_height(chips, width, font_size, len(lines))
    image = Image.new("RGB", (width, grid_h + bar_h), pal["floor"])
    draw = ImageDraw.Draw(image)
    for y in range(layout.height):
        for x in range(layout.width):
            draw_cell(draw, layout, state, (x, y), pal, tile)
    _draw_annotations(draw, notes, colors, pal, tile, players_drawn=False)
    for i in range(len(state.players)):
        _draw_player(draw, i, state, pal, colors, tile, layout.tiles)
    _draw_annotations(draw, notes, colors, pal, tile, players_drawn=True)
    _draw_bar(draw, state, chips, grid_h, (width, bar_h), lines, pal, font_size)
    return image


def render_rgb(
    layout: Layout,
    state: OvercookedState,
    *,
    horizon: int | None = None,
    tile: int = 40,
    colors: Mapping[str, RGB] | None = None,
    annotations: Annotations | None = None,
) -> np.ndarray:
    """A top-down ``(H, W, 3)`` uint8 frame: the grid (cell ``(x, y)`` at :func:`cell_box`) above
    a status bar with the clock and the orders."""
    image = render_image(layout, state, horizon=horizon, tile=tile, colors=colors, annotations=annotations)
    return np.asarray(image, dtype=np.uint8).copy()


# ---------------------------------------------------------------- files
