"""The compact text grid of a state (``render_mode="ansi"``) and its words for objects and pots."""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from overcooked_pz.constants import DIRECTIONS, POT, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.state import Obj, OvercookedState, Soup
from overcooked_pz.tiles import STANDARD_TILES

INGREDIENT_LETTERS: Mapping[str, str] = STANDARD_TILES.letters
"""The standard kitchen's object letters (o onion, t tomato, d dish, s soup)."""
FACING_ARROWS: Mapping[Pos, str] = MappingProxyType(dict(zip(DIRECTIONS, "^v><", strict=True)))
FACING_NAMES: Mapping[Pos, str] = MappingProxyType(
    dict(zip(DIRECTIONS, ("north", "south", "east", "west"), strict=True))
)


def object_letter(obj: Obj, letters: Mapping[str, str] = INGREDIENT_LETTERS) -> str:
    """One lowercase letter for an object on a counter: o onion, t tomato, d dish, s soup (from
    the tile table's ``letters``)."""
    return letters.get(obj.name, "?")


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
    letters = layout.tiles.letters
    if terrain == POT:
        return "P" + _pot_mark(obj)
    if layout.tiles[terrain].walkable:
        return ". " if obj is None else object_letter(obj, letters) + " "
    if obj is not None:
        return object_letter(obj, letters) + " "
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
