"""How each tile and object is drawn; what a tile is comes from the layout's tile table
(:mod:`overcooked_pz.tiles`), so a new ingredient or dispenser needs no code here."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from PIL import ImageDraw

from overcooked_pz.constants import DISH, POT, SERVING, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.render.draw import (
    DEFAULT_COLORS,
    RGB,
    Box,
    cell_box,
    cell_center,
    circle_box,
    draw_check,
    draw_label,
    inset,
)
from overcooked_pz.state import Item, Obj, OvercookedState, Soup
from overcooked_pz.tiles import STANDARD_TILES, TileSet


def palette(colors: Mapping[str, RGB] | None, tiles: TileSet = STANDARD_TILES) -> Mapping[str, RGB]:
    """The default colours, the tile table's ingredient colours, then the caller's overrides."""
    if tiles is STANDARD_TILES and not colors:
        return DEFAULT_COLORS
    return {**DEFAULT_COLORS, **tiles.palette, **(colors or {})}


def draw_ingredient(
    draw: ImageDraw.ImageDraw,
    name: str,
    center: tuple[float, float],
    radius: float,
    pal: Mapping[str, RGB],
    shape: str | None = None,
) -> None:
    """An ingredient in its colours: ``tip`` a bulb with a tip (onion), ``leaf`` with a green leaf
    (tomato), ``plain`` a disc (default: the standard tile table's shape for ``name``)."""
    shape = _shape(STANDARD_TILES, name) if shape is None else shape
    cx, cy = center
    draw.ellipse(circle_box(center, radius), fill=pal[name], outline=pal[f"{name}_dark"])
    if shape == "leaf":
        leaf = radius * 0.45
        draw.ellipse(circle_box((cx, cy - radius * 0.75), leaf), fill=pal["leaf"])
    elif shape == "tip":
        tip = radius * 0.5
        draw.polygon(
            [(cx, cy - radius * 1.35), (cx - tip, cy - radius * 0.7), (cx + tip, cy - radius * 0.7)],
            fill=pal[f"{name}_dark"],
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
        ingredient_dots(draw, soup.ingredients, center, radius * 0.62, pal)


def _soup_color(ingredients: Sequence[str], pal: Mapping[str, RGB]) -> RGB:
    """Soup colour: the mean of its ingredients' colours."""
    parts = [pal[i] for i in ingredients]
    return tuple(int(sum(c[k] for c in parts) / len(parts)) for k in range(3))  # type: ignore[return-value]


def ingredient_dots(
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
        draw.ellipse(circle_box((center[0] + dx, center[1]), r), fill=pal[name], outline=pal[f"{name}_dark"])


def draw_object(
    draw: ImageDraw.ImageDraw,
    obj: Obj,
    center: tuple[float, float],
    radius: float,
    pal: Mapping[str, RGB],
    tiles: TileSet = STANDARD_TILES,
) -> None:
    """Any object: ingredient, empty dish or plated soup."""
    if isinstance(obj, Soup):
        draw_dish(draw, center, radius, pal, obj)
    elif isinstance(obj, Item) and obj.name == DISH:
        draw_dish(draw, center, radius, pal)
    else:
        draw_ingredient(draw, obj.name, center, radius * 0.8, pal, _shape(tiles, obj.name))


def _shape(tiles: TileSet, name: str) -> str:
    return tiles.ingredient(name).shape if name in tiles.ingredient_names else "plain"


def _draw_counter(draw: ImageDraw.ImageDraw, box: Box, pal: Mapping[str, RGB], tile: int) -> None:
    draw.rectangle(box, fill=pal["counter"])
    draw.rectangle(box, outline=pal["counter_edge"], width=max(1, tile // 20))


def _draw_dispenser(
    draw: ImageDraw.ImageDraw, box: Box, symbol: str, pal: Mapping[str, RGB], tile: int, tiles: TileSet
) -> None:
    """A counter with a tinted crate holding the dispensed item, and its letter in a corner."""
    _draw_counter(draw, box, pal, tile)
    crate = inset(box, tile * 0.1)
    spec = tiles[symbol]
    draw.rounded_rectangle(crate, radius=max(2, tile // 8), fill=pal[spec.colour], outline=pal["counter_edge"])
    center = ((box[0] + box[2]) / 2, (box[1] + box[3]) / 2 + tile * 0.04)
    if spec.dispenses == DISH:
        draw_dish(draw, (center[0], center[1] + tile * 0.06), tile * 0.24, pal)
        draw_dish(draw, (center[0], center[1] - tile * 0.04), tile * 0.24, pal)
    elif spec.dispenses is not None:
        draw_ingredient(draw, spec.dispenses, center, tile * 0.2, pal, _shape(tiles, spec.dispenses))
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
        ingredient_dots(draw, soup.ingredients, (cx, cy), tile * 0.3, pal)
        return
    ingredient_dots(draw, soup.ingredients, (cx, body[1] + tile * 0.17), tile * 0.26, pal)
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


def draw_cell(
    draw: ImageDraw.ImageDraw, layout: Layout, state: OvercookedState, pos: Pos, pal: Mapping[str, RGB], tile: int
) -> None:
    """One grid cell as its tile table entry says, with the object lying on it."""
    box = cell_box(*pos, tile)
    terrain = layout.terrain_at(pos)
    spec = layout.tiles[terrain]
    obj = state.objects.get(pos)
    if spec.walkable:
        draw.rectangle(box, fill=pal[spec.colour], outline=pal["floor_line"])
    elif terrain == POT:
        _draw_pot(draw, box, obj, pal, tile)
        return
    elif spec.dispenses is not None:
        _draw_dispenser(draw, box, terrain, pal, tile, layout.tiles)
    elif terrain == SERVING:
        _draw_serving(draw, box, pal, tile)
    else:
        _draw_counter(draw, box, pal, tile)
    if obj is not None:
        draw_object(draw, obj, cell_center(*pos, tile), tile * 0.28, pal, layout.tiles)
