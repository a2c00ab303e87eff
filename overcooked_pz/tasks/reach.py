"""Where a player can walk and what it can interact with (other players ignored)."""

from __future__ import annotations

from functools import lru_cache

from overcooked_pz.constants import DIRECTIONS, Pos
from overcooked_pz.layout import Layout, flood
from overcooked_pz.planning.bfs import search
from overcooked_pz.state import PlayerState


def front(player: PlayerState) -> Pos:
    """The cell a player interacts with."""
    return (player.position[0] + player.orientation[0], player.position[1] + player.orientation[1])


@lru_cache(maxsize=1024)
def _reach(terrain: tuple[str, ...], floor: frozenset[Pos], pos: Pos) -> tuple[frozenset[Pos], frozenset[Pos]]:
    region = frozenset(flood(floor, pos))
    height, width = len(terrain), len(terrain[0])
    features = {
        (x + dx, y + dy)
        for x, y in region
        for dx, dy in DIRECTIONS
        if 0 <= x + dx < width and 0 <= y + dy < height and (x + dx, y + dy) not in floor
    }
    return region, frozenset(features)


def region(layout: Layout, pos: Pos) -> frozenset[Pos]:
    """The floor cells a player at ``pos`` can walk to (ignoring other players)."""
    return _reach(layout.terrain, layout.floor, pos)[0]


def reachable(layout: Layout, pos: Pos) -> frozenset[Pos]:
    """The non-floor cells a player at ``pos`` can interact with (ignoring other players)."""
    return _reach(layout.terrain, layout.floor, pos)[1]


def stand_cells(layout: Layout, target: Pos, reach: frozenset[Pos] | None = None) -> tuple[Pos, ...]:
    """The floor cells (of ``reach``, when given) an agent can interact with ``target`` from, in
    :data:`~overcooked_pz.constants.DIRECTIONS` order."""
    cells = layout.floor if reach is None else reach
    return tuple(c for dx, dy in DIRECTIONS if (c := (target[0] + dx, target[1] + dy)) in cells)


def stand_after(layout: Layout, player: PlayerState, target: Pos) -> PlayerState:
    """Where a player ends after interacting with ``target`` (the nearest stand cell, facing it)."""
    dist = search(layout.floor, player.position, player.orientation, frozenset()).dist
    options = [
        (d, (target[0] - dx, target[1] - dy), (dx, dy))
        for dx, dy in DIRECTIONS
        if (d := dist.get(((target[0] - dx, target[1] - dy), (dx, dy)))) is not None
    ]
    if not options:
        return player
    _, cell, facing = min(options)
    return PlayerState(cell, facing, player.held)
