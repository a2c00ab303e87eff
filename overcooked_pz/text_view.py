"""The kitchen in words, for language models: read off the layout and the state, nothing else.

Every sentence is derived from :class:`~overcooked_pz.layout.Layout` and
:class:`~overcooked_pz.state.OvercookedState`; there is no separate model of the game here, so
the text cannot disagree with the rules. Output is plain printable ASCII (the ``text``
observation space's charset), and compact: a few hundred tokens for ``cramped_room``.
"""

from __future__ import annotations

from collections.abc import Iterable

from overcooked_pz.constants import DIRECTIONS, POT, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.recipes import Recipe
from overcooked_pz.state import Obj, OvercookedState, Soup
from overcooked_pz.tiles import STANDARD_TILES, TileSet

COORDINATES = "Coordinates (x, y): x column from the left, y row from the top (north is y-1, south y+1)."
FACING = dict(zip(DIRECTIONS, ("north (up)", "south (down)", "east (right)", "west (left)"), strict=True))
LETTERS = STANDARD_TILES.letters


def symbol_legend(tiles: TileSet) -> tuple[tuple[str, str], ...]:
    """``(symbol, "X counter")`` for every tile but the floor, in the tile table's order."""
    return tuple((s, f"{s} {t.name}") for s, t in tiles.tiles.items() if not t.walkable)


def features(tiles: TileSet) -> tuple[tuple[str, str], ...]:
    """``(symbol, "Onion dispensers")`` for the tiles listed by cell in the description."""
    return tuple((s, t.legend) for s, t in tiles.tiles.items() if t.legend)


SYMBOL_LEGEND = symbol_legend(STANDARD_TILES)
FEATURES = features(STANDARD_TILES)


def fmt_pos(pos: Pos) -> str:
    return f"({pos[0]}, {pos[1]})"


def fmt_cells(cells: Iterable[Pos]) -> str:
    return ", ".join(fmt_pos(c) for c in cells) or "none"


def object_words(obj: Obj | None) -> str:
    """``nothing``, ``an onion``, ``a dish``, ``a dish of onion+onion+onion soup``."""
    if obj is None:
        return "nothing"
    if isinstance(obj, Soup):
        return f"a dish of {'+'.join(obj.ingredients) or 'empty'} soup"
    return f"an {obj.name}" if obj.name[0] in "aeiou" else f"a {obj.name}"


def pot_words(soup: Obj | None) -> str:
    """A pot's contents and cooking state, with ticks left while cooking."""
    if not isinstance(soup, Soup) or not soup.ingredients:
        return "empty"
    contents = "+".join(soup.ingredients)
    if soup.is_ready:
        return f"{contents}, ready (pick up with a dish)"
    if soup.is_cooking:
        return f"{contents}, cooking, {soup.cook_time_remaining} of {soup.cook_time} ticks left"
    room = 3 - len(soup.ingredients)
    return f"{contents}, idle, not cooking ({room} more fit)"


def grid_rows(layout: Layout, state: OvercookedState | None = None) -> list[str]:
    """The terrain, one ``y=N`` row each, with players as digits and counter objects as letters."""
    players = {} if state is None else {p.position: i for i, p in enumerate(state.players)}
    width = len(str(layout.height - 1))
    rows = []
    for y, row in enumerate(layout.terrain):
        cells = []
        for x, symbol in enumerate(row):
            obj = None if state is None else state.objects.get((x, y))
            if (x, y) in players:
                cells.append(str(players[(x, y)] % 10))
            elif obj is not None and symbol != POT:
                cells.append(layout.tiles.letters.get(obj.name, "?"))
            else:
                cells.append("." if layout.tiles[symbol].walkable else symbol)
        rows.append(f"y={y:<{width}} {''.join(cells)}")
    return rows


def _legend(layout: Layout) -> str:
    present = set("".join(layout.terrain))
    parts = [text for symbol, text in symbol_legend(layout.tiles) if symbol in present]
    letters = layout.tiles.letters
    objects = f"{'/'.join(letters.values())} {'/'.join(letters)}"
    return "Legend: " + ", ".join(parts) + f", . floor, digits players, {objects} on a counter."


def _player_lines(state: OvercookedState, agent: int) -> list[str]:
    lines = []
    order = [agent, *(i for i in range(len(state.players)) if i != agent)]
    for i in order:
        p = state.players[i]
        who = "You" if i == agent else ("Partner" if len(state.players) == 2 else f"Player {i}")
        lines.append(
            f"{who} (agent_{i}, digit {i % 10}) at {fmt_pos(p.position)}, facing {FACING[p.orientation]}, "
            f"holding {object_words(p.held)}."
        )
    return lines


def _order_lines(layout: Layout, state: OvercookedState) -> list[str]:
    book = layout.recipe_book

    def one(r: Recipe) -> str:
        value = book.order_value(r, state.all_orders, state.bonus_orders)
        return f"{r} ({value:g}{', bonus' if r in state.bonus_orders else ''})"

    lines = ["Orders (value): " + "; ".join(one(r) for r in state.all_orders) + "."]
    if state.bonus_orders:
        lines.append(f"Bonus orders pay x{book.order_bonus:g}: " + "; ".join(str(r) for r in state.bonus_orders) + ".")
    return lines


def _time_line(state: OvercookedState, horizon: int | None) -> str:
    if horizon is None:
        return f"Timestep {state.timestep}."
    return f"Timestep {state.timestep} of {horizon}; {max(0, horizon - state.timestep)} steps left."


def describe_state(layout: Layout, state: OvercookedState, *, agent: int = 0, horizon: int | None = None) -> str:
    """The whole situation from ``agent``'s side: grid, players, counter objects, pots, orders, time."""
    if not 0 <= agent < len(state.players):
        raise ValueError(f"agent {agent} out of range: the state has {len(state.players)} players")
    placed = sorted(
        ((pos, obj) for pos, obj in state.objects.items() if layout.terrain_at(pos) != POT), key=lambda po: po[0][::-1]
    )
    lines = [
        f"Kitchen {layout.name}, {layout.width} wide x {layout.height} tall. {COORDINATES}",
        _legend(layout),
        *grid_rows(layout, state),
        *_player_lines(state, agent),
        "On counters: " + ("; ".join(f"{object_words(o)} at {fmt_pos(p)}" for p, o in placed) or "nothing") + ".",
    ]
    lines += [f"Pot at {fmt_pos(p)}: {pot_words(state.objects.get(p))}." for p in layout.pots]
    lines += [f"{name}: {fmt_cells(layout.locations(s))}." for s, name in features(layout.tiles) if s != POT and layout.locations(s)]
    lines += _order_lines(layout, state)
    lines.append(_time_line(state, horizon))
    return "\n".join(lines)


def _access(layout: Layout, cell: Pos) -> str:
    """Where a player stands, and which way it faces, to use ``cell``."""
    spots = []
    for (dx, dy), name in zip(DIRECTIONS, ("south", "north", "west", "east"), strict=True):
        stand = (cell[0] + dx, cell[1] + dy)
        if stand in layout.floor:
            spots.append(f"{fmt_pos(stand)} facing {name}")
    return " or ".join(spots) or "nowhere"


def describe_layout(layout: Layout) -> str:
    """The kitchen's fixed features by type with coordinates, and where to stand to use each."""
    lines = [
        f"Kitchen {layout.name}, {layout.width} wide x {layout.height} tall, {layout.num_players} players.",
        COORDINATES,
    ]
    lines.append(_legend(layout))
    lines += grid_rows(layout)
    for symbol, name in FEATURES:
        cells = layout.locations(symbol)
        if cells:
            lines.append(f"{name}: " + "; ".join(f"{fmt_pos(c)} (use from {_access(layout, c)})" for c in cells) + ".")
    lines.append(f"Counters: {fmt_cells(layout.counters)}.")
    starts = ", ".join(f"agent_{i} {fmt_pos(p)}" for i, p in enumerate(layout.start_positions))
    lines.append(f"Starts: {starts}.")
    book = layout.recipe_book
    orders = "; ".join(f"{r} (value {book.value(r):g}, cooks {book.time(r)} ticks)" for r in layout.orders)
    lines.append(f"Orders: {orders}.")
    if layout.bonus_orders:
        lines.append(f"Bonus orders pay x{book.order_bonus:g}: " + "; ".join(str(r) for r in layout.bonus_orders) + ".")
    return "\n".join(lines)
