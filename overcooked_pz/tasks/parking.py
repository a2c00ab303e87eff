"""Where an agent parks for a whole game so that its partner can work alone.

Why: standing still where it starts is the trivial "stand aside" strategy, and on kitchens like
monta_27 the start cell is the one chokepoint the partner must cross (stay+GA scores 0 there,
while the robot parked in the unused upper corridor lets a greedy partner score 180). The parking
cell is chosen from the geometry alone, so a learned agent can use it as well as the oracle: the
cell that the fewest of the partner's shortest work routes pass through (from its position to
every stand cell, and between stand cells), never a stand cell where another is free, nearest
to the agent.
"""

from __future__ import annotations

from overcooked_pz.constants import Pos
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import distances
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks.reach import reachable, region, stand_cells

WORK_TERRAIN = frozenset("OTPDS")
"""Dispensers (onion, tomato, dish), pots and serving cells: where the partner's work is."""


def park_cell(layout: Layout, state: OvercookedState, agent: int) -> Pos:
    """The cell ``agent`` parks on (see the module docstring); its own cell when it can reach no
    other. Ties: nearer to the agent, then the smaller cell."""
    partner = 1 - agent
    start = state.players[partner].position
    walk = region(layout, start)
    work = [c for c in reachable(layout, start) if layout.terrain_at(c) in WORK_TERRAIN]
    stands = sorted({c for w in work for c in stand_cells(layout, w, walk)})
    points = [start, *stands]
    dist = {p: distances(layout, p) for p in points}
    pairs = [(a, b) for i, a in enumerate(points) for b in points[i + 1 :] if b in dist[a]]
    busy = set(stands)
    mine = distances(layout, state.players[agent].position)

    def on_routes(c: Pos) -> int:
        return sum(c in dist[a] and c in dist[b] and dist[a][c] + dist[b][c] == dist[a][b] for a, b in pairs)

    return min(mine, key=lambda c: (c in busy, on_routes(c), mine[c], c))


__all__ = ["park_cell"]
