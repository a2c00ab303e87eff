"""Pictures of a kitchen state: a compact text grid and a top-down RGB frame, without a display.

Both are pure functions of ``(layout, state)``. The RGB frame puts the grid at the image origin
(cell ``(x, y)`` covers :func:`cell_box`) with a status bar below it, so other modules can draw
their own marks with the small helpers here (:func:`draw_cross`, :func:`draw_arrow`,
:func:`draw_label`, :func:`draw_goal`, :func:`draw_path`) or pass :class:`Annotations`.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from types import MappingProxyType

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from overcooked_pz.constants import (
    COUNTER,
    DIRECTIONS,
    DISH,
    DISH_DISPENSER,
    FLOOR,
    ONION,
    ONION_DISPENSER,
    POT,
    SERVING,
    SOUP,
    TOMATO,
    TOMATO_DISPENSER,
    Pos,
)
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.recipes import Recipe
from overcooked_pz.state import Item, Obj, OvercookedState, Soup

RGB = tuple[int, int, int]
Box = tuple[int, int, int, int]
Font = ImageFont.FreeTypeFont | ImageFont.ImageFont

DEFAULT_COLORS: Mapping[str, RGB] = MappingProxyType(
    {
        "floor": (238, 230, 214),
        "floor_line": (222, 212, 192),
        "counter": (176, 132, 88),
        "counter_edge": (120, 86, 54),
        "onion": (226, 170, 52),
        "onion_dark": (160, 112, 24),
        "tomato": (214, 48, 38),
        "tomato_dark": (140, 24, 18),
        "leaf": (64, 150, 56),
        "dish": (250, 250, 250),
        "dish_rim": (150, 150, 160),
        "onion_box": (246, 222, 160),
        "tomato_box": (240, 176, 168),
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
INGREDIENT_LETTERS: Mapping[str, str] = MappingProxyType({ONION: "o", TOMATO: "t", DISH: "d", SOUP: "s"})
FACING_ARROWS: Mapping[Pos, str] = MappingProxyType(dict(zip(DIRECTIONS, "^v><", strict=True)))
FACING_NAMES: Mapping[Pos, str] = MappingProxyType(
    dict(zip(DIRECTIONS, ("north", "south", "east", "west"), strict=True))
)


class RenderError(UserError):
    """A picture that cannot be written (bad path, no frames, bad size)."""


@dataclass(frozen=True)
class Annotations:
    """Extra marks drawn over a frame: red crosses on cells, each agent's goal cell (a "G" in its
    colour), each agent's planned path (arrows in its colour), and a caption line in the bar."""

    crosses: tuple[Pos, ...] = ()
    goals: Mapping[int, Pos] = field(default_factory=dict)
    paths: Mapping[int, Sequence[Pos]] = field(default_factory=dict)
    caption: str = ""


# ---------------------------------------------------------------- ANSI


def object_letter(obj: Obj) -> str:
    """One lowercase letter for an object on a counter: o onion, t tomato, d dish, s soup."""
    return INGREDIENT_LETTERS.get(obj.name, "?")


def _pot_mark(soup: Obj | None) -> str:
    if soup is None or not isinstance(soup, Soup):
        return " "
    if soup.is_ready:
        return "!"
    if soup.is_cooking:
        return "*"
    return str(len(soup.ingredients))


def _ansi_cell(layout: Layout, state: OvercookedState, pos: Pos, players: Mapping[Pos, int]) -> str:
    if pos in players:
        i = players[pos]
        return f"{i % 10}{FACING_ARROWS[state.players[i].orientation]}"
    terrain = layout.terrain_at(pos)
    obj = state.objects.get(pos)
    if terrain == POT:
        return "P" + _pot_mark(obj)
    if terrain == FLOOR:
        return ". " if obj is None else object_letter(obj) + " "
    if obj is not None:
        return object_letter(obj) + " "
    return terrain + " "


def held_text(obj: Obj | None) -> str:
    """``nothing``, ``onion``, ``dish`` or ``soup(onion+onion+onion)``."""
    if obj is None:
        return "nothing"
    if isinstance(obj, Soup):
        return f"soup({'+'.join(obj.ingredients) or 'empty'})"
    return obj.name


def pot_text(soup: Obj | None) -> str:
    """A pot's contents and state in a few words, e.g. ``onion+onion cooking 7 left``."""
    if soup is None or not isinstance(soup, Soup) or not soup.ingredients:
        return "empty"
    contents = "+".join(soup.ingredients)
    if soup.is_ready:
        return f"{contents} ready"
    if soup.is_cooking:
        return f"{contents} cooking {soup.cook_time_remaining} left"
    return f"{contents} idle"


def render_ansi(layout: Layout, state: OvercookedState) -> str:
    """Two characters a cell (players ``0>``, counters ``X`` or the object's letter, pots ``P``
    plus ``1``-``3`` ingredients, ``*`` cooking or ``!`` ready), then one line per player and pot."""
    players = {p.position: i for i, p in enumerate(state.players)}
    rows = [
        "".join(_ansi_cell(layout, state, (x, y), players) for x in range(layout.width)).rstrip()
        for y in range(layout.height)
    ]
    lines = [*rows]
    for i, p in enumerate(state.players):
        x, y = p.position
        facing = FACING_NAMES[p.orientation]
        lines.append(f"agent_{i} ({i}) at ({x},{y}) facing {facing} holding {held_text(p.held)}")
    for x, y in layout.pots:
        lines.append(f"pot ({x},{y}): {pot_text(state.objects.get((x, y)))}")
    orders = ", ".join(str(r) for r in state.all_orders)
    bonus = ", ".join(str(r) for r in state.bonus_orders) or "none"
    lines.append(f"t={state.timestep} orders: {orders} bonus: {bonus}")
    return "\n".join(lines)


# ---------------------------------------------------------------- drawing primitives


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


def _palette(colors: Mapping[str, RGB] | None) -> Mapping[str, RGB]:
    return DEFAULT_COLORS if not colors else {**DEFAULT_COLORS, **colors}


def draw_ingredient(
    draw: ImageDraw.ImageDraw, name: str, center: tuple[float, float], radius: float, pal: Mapping[str, RGB]
) -> None:
    """An onion (golden bulb with a tip) or a tomato (red with a green leaf)."""
    cx, cy = center
    if name == TOMATO:
        draw.ellipse(circle_box(center, radius), fill=pal["tomato"], outline=pal["tomato_dark"])
        leaf = radius * 0.45
        draw.ellipse(circle_box((cx, cy - radius * 0.75), leaf), fill=pal["leaf"])
    else:
        draw.ellipse(circle_box(center, radius), fill=pal["onion"], outline=pal["onion_dark"])
        tip = radius * 0.5
        draw.polygon(
            [(cx, cy - radius * 1.35), (cx - tip, cy - radius * 0.7), (cx + tip, cy - radius * 0.7)],
            fill=pal["onion_dark"],
        )


def draw_dish(
    draw: ImageDraw.ImageDraw,
    center: tuple[float, float],
    radius: float,
    pal: Mapping[str, RGB],
    soup: Soup | None = None,
) -> None:
    """A white plate; with ``soup`` a filled bowl and a dot per ingredient."""
    draw.ellipse(circle_box(center, radius), fill=pal["dish"], outline=pal["dish_rim"], width=max(1, round(radius / 6)))
    if soup is not None and soup.ingredients:
        fill = _soup_color(soup.ingredients, pal)
        draw.ellipse(circle_box(center, radius * 0.68), fill=fill)
        _ingredient_dots(draw, soup.ingredients, center, radius * 0.62, pal)


def _soup_color(ingredients: Sequence[str], pal: Mapping[str, RGB]) -> RGB:
    """Soup colour: the mean of its ingredients' colours."""
    parts = [pal[TOMATO] if i == TOMATO else pal[ONION] for i in ingredients]
    return tuple(int(sum(c[k] for c in parts) / len(parts)) for k in range(3))  # type: ignore[return-value]


def _ingredient_dots(
    draw: ImageDraw.ImageDraw,
    ingredients: Sequence[str],
    center: tuple[float, float],
    span: float,
    pal: Mapping[str, RGB],
) -> None:
    """Up to three dots in a row, one per ingredient, in the ingredient's colour."""
    n = len(ingredients)
    r = max(1.5, span / 3.2)
    for k, name in enumerate(ingredients):
        dx = (k - (n - 1) / 2) * r * 2.2
        color, edge = (pal["tomato"], pal["tomato_dark"]) if name == TOMATO else (pal["onion"], pal["onion_dark"])
        draw.ellipse(circle_box((center[0] + dx, center[1]), r), fill=color, outline=edge)


def draw_object(
    draw: ImageDraw.ImageDraw, obj: Obj, center: tuple[float, float], radius: float, pal: Mapping[str, RGB]
) -> None:
    """Any object: ingredient, empty dish or plated soup."""
    if isinstance(obj, Soup):
        draw_dish(draw, center, radius, pal, obj)
    elif isinstance(obj, Item) and obj.name == DISH:
        draw_dish(draw, center, radius, pal)
    else:
        draw_ingredient(draw, obj.name, center, radius * 0.8, pal)


# ---------------------------------------------------------------- tiles


def _draw_counter(draw: ImageDraw.ImageDraw, box: Box, pal: Mapping[str, RGB], tile: int) -> None:
    draw.rectangle(box, fill=pal["counter"])
    draw.rectangle(box, outline=pal["counter_edge"], width=max(1, tile // 20))


def _draw_dispenser(draw: ImageDraw.ImageDraw, box: Box, symbol: str, pal: Mapping[str, RGB], tile: int) -> None:
    """A counter with a tinted crate holding the dispensed item, and its letter in a corner."""
    _draw_counter(draw, box, pal, tile)
    crate = inset(box, tile * 0.1)
    tint = {ONION_DISPENSER: "onion_box", TOMATO_DISPENSER: "tomato_box", DISH_DISPENSER: "dish_box"}[symbol]
    draw.rounded_rectangle(crate, radius=max(2, tile // 8), fill=pal[tint], outline=pal["counter_edge"])
    center = ((box[0] + box[2]) / 2, (box[1] + box[3]) / 2 + tile * 0.04)
    if symbol == DISH_DISPENSER:
        draw_dish(draw, (center[0], center[1] + tile * 0.06), tile * 0.24, pal)
        draw_dish(draw, (center[0], center[1] - tile * 0.04), tile * 0.24, pal)
    else:
        draw_ingredient(draw, ONION if symbol == ONION_DISPENSER else TOMATO, center, tile * 0.2, pal)
    draw_label(draw, (crate[0] + tile * 0.12, crate[1] + tile * 0.13), symbol, pal["outline"], size=max(8, tile // 5))


def _draw_serving(draw: ImageDraw.ImageDraw, box: Box, pal: Mapping[str, RGB], tile: int) -> None:
    """A green serving hatch with an outgoing arrow."""
    draw.rectangle(box, fill=pal["serving"])
    inner = inset(box, tile * 0.14)
    draw.rectangle(inner, fill=pal["serving_inner"], outline=pal["counter_edge"], width=max(1, tile // 20))
    cx, cy = (box[0] + box[2]) / 2, (box[1] + box[3]) / 2
    draw_label(draw, (cx, cy), "S", pal["counter_edge"], size=max(9, tile // 2 - 2))


def _draw_pot(draw: ImageDraw.ImageDraw, box: Box, soup: Obj | None, pal: Mapping[str, RGB], tile: int) -> None:
    """A dark pot: ingredient dots while idle, a soup fill, a countdown and a progress bar while
    cooking, a green tick when ready."""
    _draw_counter(draw, box, pal, tile)
    body = inset(box, tile * 0.08)
    draw.rounded_rectangle(
        body, radius=max(2, tile // 6), fill=pal["pot"], outline=pal["pot_rim"], width=max(1, tile // 20)
    )
    cx, cy = (body[0] + body[2]) / 2, (body[1] + body[3]) / 2
    if not isinstance(soup, Soup) or not soup.ingredients:
        return
    if soup.is_idle:
        _ingredient_dots(draw, soup.ingredients, (cx, cy), tile * 0.3, pal)
        return
    _ingredient_dots(draw, soup.ingredients, (cx, body[1] + tile * 0.17), tile * 0.26, pal)
    bar = (body[0] + 3, body[3] - max(4, tile // 8), body[2] - 3, body[3] - 3)
    draw.rectangle(bar, fill=pal["progress_bg"])
    frac = 1.0 if soup.is_ready else min(1.0, soup.cooking_tick / max(1, soup.cook_time))
    if frac > 0:
        done = (bar[0], bar[1], round(bar[0] + (bar[2] - bar[0]) * frac), bar[3])
        draw.rectangle(done, fill=pal["ready"] if soup.is_ready else pal["progress"])
    mark = (cx, cy + tile * 0.04)
    if soup.is_ready:
        draw_check(draw, circle_box(mark, tile * 0.15), pal["ready"], width=max(2, tile // 12))
    else:
        size = max(10, tile * 7 // 20)
        draw_label(draw, mark, str(soup.cook_time_remaining), pal["timer"], size=size, outline=pal["pot_rim"])


def _draw_cell(
    draw: ImageDraw.ImageDraw, layout: Layout, state: OvercookedState, pos: Pos, pal: Mapping[str, RGB], tile: int
) -> None:
    box = cell_box(*pos, tile)
    terrain = layout.terrain_at(pos)
    obj = state.objects.get(pos)
    if terrain == FLOOR:
        draw.rectangle(box, fill=pal["floor"], outline=pal["floor_line"])
    elif terrain == COUNTER:
        _draw_counter(draw, box, pal, tile)
    elif terrain == POT:
        _draw_pot(draw, box, obj, pal, tile)
        return
    elif terrain == SERVING:
        _draw_serving(draw, box, pal, tile)
    else:
        _draw_dispenser(draw, box, terrain, pal, tile)
    if obj is not None:
        draw_object(draw, obj, cell_center(*pos, tile), tile * 0.28, pal)


def _draw_player(
    draw: ImageDraw.ImageDraw,
    index: int,
    state: OvercookedState,
    pal: Mapping[str, RGB],
    colors: Mapping[str, RGB] | None,
    tile: int,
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
        draw_object(draw, player.held, hand, tile * 0.2, pal)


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
        _ingredient_dots(draw, recipe.ingredients, (x + pad + dots_w / 2 - r * 0.1, y + dy + h / 2), r * 3.2, pal)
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
    pal = _palette(colors)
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
            _draw_cell(draw, layout, state, (x, y), pal, tile)
    _draw_annotations(draw, notes, colors, pal, tile, players_drawn=False)
    for i in range(len(state.players)):
        _draw_player(draw, i, state, pal, colors, tile)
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


def _as_image(frame: np.ndarray | Image.Image) -> Image.Image:
    if isinstance(frame, Image.Image):
        return frame.convert("RGB")
    array = np.asarray(frame)
    if array.ndim != 3 or array.shape[2] != 3:
        raise RenderError(f"a frame must be an (H, W, 3) array, got shape {array.shape}")
    return Image.fromarray(array.astype(np.uint8), "RGB")


def _prepare(path: str | Path) -> Path:
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise RenderError(f"{path}: cannot create the folder: {exc.strerror}") from None
    return path


def _save(image: Image.Image, path: Path, **kwargs: object) -> Path:
    try:
        image.save(path, **kwargs)
    except (OSError, ValueError, KeyError) as exc:
        raise RenderError(f"{path}: cannot write the image: {exc}") from None
    return path


def _frames(frames: Iterable[np.ndarray | Image.Image]) -> list[Image.Image]:
    images = [_as_image(f) for f in frames]
    if not images:
        raise RenderError("no frames to write")
    return images


def _pad(images: list[Image.Image], background: RGB) -> list[Image.Image]:
    """Frames of one size (orders or a caption can change a frame's height)."""
    w = max(i.width for i in images)
    h = max(i.height for i in images)
    out = []
    for image in images:
        if image.size != (w, h):
            canvas = Image.new("RGB", (w, h), background)
            canvas.paste(image, (0, 0))
            image = canvas
        out.append(image)
    return out


def save_png(frame: np.ndarray | Image.Image, path: str | Path) -> Path:
    """Write one frame as a PNG (creating the folder)."""
    return _save(_as_image(frame), _prepare(path), format="PNG")


def save_gif(frames: Iterable[np.ndarray | Image.Image], path: str | Path, fps: float = 6) -> Path:
    """Write frames as a looping GIF at ``fps`` frames a second."""
    if fps <= 0:
        raise RenderError(f"fps: must be positive, got {fps}")
    images = _pad(_frames(frames), DEFAULT_COLORS["bar"])
    duration = max(20, int(round(1000 / fps)))
    return _save(
        images[0], _prepare(path), format="GIF", save_all=True, append_images=images[1:], duration=duration, loop=0
    )


def frame_strip(frames: Iterable[np.ndarray | Image.Image], columns: int = 4, gap: int = 6) -> Image.Image:
    """Frames side by side in rows of ``columns``, on a white sheet."""
    if columns < 1:
        raise RenderError(f"columns: must be at least 1, got {columns}")
    images = _pad(_frames(frames), (255, 255, 255))
    w, h = images[0].size
    cols = min(columns, len(images))
    rows = math.ceil(len(images) / cols)
    sheet = Image.new("RGB", (cols * w + (cols + 1) * gap, rows * h + (rows + 1) * gap), (255, 255, 255))
    for k, image in enumerate(images):
        r, c = divmod(k, cols)
        sheet.paste(image, (gap + c * (w + gap), gap + r * (h + gap)))
    return sheet


def save_strip(frames: Iterable[np.ndarray | Image.Image], path: str | Path, columns: int = 4) -> Path:
    """Write frames as one PNG contact sheet, ``columns`` to a row."""
    return _save(frame_strip(frames, columns), _prepare(path), format="PNG")
