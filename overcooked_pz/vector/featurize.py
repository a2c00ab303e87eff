"""Carroll et al.'s ``featurized`` observation of every kitchen of a batch at once.

Values equal :func:`overcooked_pz.observations.featurized_observations` of each batch entry (the
layout of the vector is documented there; ``tests/test_vector_featurize.py`` compares them on
recorded and random states). Everything that depends only on a player's cell and facing (the
interact cost to every cell from the project's BFS, the two nearest pots and their offsets, the
terrain around) is a table built once per layout; a tick only masks those tables with where the
objects are. A BC partner stepping in the batched kitchen reads this (:mod:`baselines.ppo.partners`)
instead of converting every kitchen to a scalar state and featurising it in Python.
"""

from __future__ import annotations

import numpy as np

from overcooked_pz.constants import (
    COUNTER,
    DIRECTIONS,
    DISH_DISPENSER,
    FLOOR,
    MAX_INGREDIENTS,
    ONION_DISPENSER,
    SERVING,
    TOMATO_DISPENSER,
)
from overcooked_pz.layout import Layout
from overcooked_pz.observations import (
    FEATURE_KINDS,
    FEATURIZED_POTS,
    HELD_NAMES,
    ego_order,
    featurized_size,
)
from overcooked_pz.planning.bfs import interact_costs
from overcooked_pz.vector.kitchen import VectorKitchen
from overcooked_pz.vector.lookup import (
    DISH_CODE,
    NOTHING,
    OBJECT_CODES,
    ONION_CODE,
    SOUP_CODE,
    TOMATO_CODE,
    LayoutTables,
)

_KIND_LOOSE = (ONION_CODE, TOMATO_CODE, DISH_CODE, SOUP_CODE, None, None)
"""The loose object that counts as each :data:`FEATURE_KINDS` entry (None: none does)."""
assert len(_KIND_LOOSE) == len(FEATURE_KINDS)


class BatchFeaturizer:
    """``featurized`` ``[N, players, 64 * players]`` (float32) of a :class:`VectorKitchen`."""

    def __init__(self, kitchen: VectorKitchen) -> None:
        self.kitchen = kitchen
        t, lay = kitchen.tables, kitchen.layout
        self.size = featurized_size(kitchen.num_players)
        c = t.num_cells
        self._xy = np.array([t.pos(i) for i in range(c)], dtype=np.float32)  # [C, 2]
        # interact cost from (cell, facing) to every cell; inf: unreachable (or not a player's cell)
        self._cost = np.full((c, len(DIRECTIONS), c), np.inf)
        for pos in lay.floor:
            for d, facing in enumerate(DIRECTIONS):
                for target, cost in interact_costs(lay.floor, pos, facing).items():
                    if 0 <= target[0] < lay.width and 0 <= target[1] < lay.height:
                        self._cost[t.cell(pos), d, t.cell(target)] = cost
        static = {
            "onion": lay.locations(ONION_DISPENSER), "tomato": lay.locations(TOMATO_DISPENSER),
            "dish": lay.locations(DISH_DISPENSER), "serving": lay.locations(SERVING),
        }  # fmt: skip
        self._static = np.zeros((len(FEATURE_KINDS), c), dtype=bool)
        for k, kind in enumerate(FEATURE_KINDS):
            for pos in static.get(kind, ()):
                self._static[k, t.cell(pos)] = True
        self._counter = np.zeros(c, dtype=bool)
        self._counter[[t.cell(p) for p in lay.counters]] = True
        self._loose_cell = ~t.is_pot  # an object on a pot cell is that pot's soup, not a loose one
        self._pots = self._pot_tables(lay, t)
        around = np.full((c, len(DIRECTIONS)), -1, dtype=np.intp)
        blocked = np.ones((c, len(DIRECTIONS)), dtype=np.float32)
        for i in range(c):
            x, y = t.pos(i)
            for d, (dx, dy) in enumerate(DIRECTIONS):
                nxt = (x + dx, y + dy)
                blocked[i, d] = float(lay.terrain_by_pos.get(nxt, COUNTER) != FLOOR)
                if 0 <= nxt[0] < lay.width and 0 <= nxt[1] < lay.height:
                    around[i, d] = t.cell(nxt)
        self._around, self._blocked = around, blocked
        self._facing = np.eye(len(DIRECTIONS), dtype=np.float32)
        self._held = np.zeros((len(OBJECT_CODES) + 1, len(HELD_NAMES)), dtype=np.float32)
        for name, code in OBJECT_CODES.items():
            self._held[code, HELD_NAMES.index(name)] = 1.0

    def _pot_tables(self, lay: Layout, t: LayoutTables) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per (cell, facing): the two nearest pots' cells (-1: no pot in that slot), reachable
        flags and ``(dx, dy)``, in the scalar order (reachable first by cost, then layout order)."""
        c, slots = t.num_cells, FEATURIZED_POTS
        cell = np.full((c, len(DIRECTIONS), slots), -1, dtype=np.intp)
        reach = np.zeros((c, len(DIRECTIONS), slots), dtype=np.float32)
        offset = np.zeros((c, len(DIRECTIONS), slots, 2), dtype=np.float32)
        for pos in lay.floor:
            for d in range(len(DIRECTIONS)):
                costs = [(self._cost[t.cell(pos), d, t.cell(p)], k, p) for k, p in enumerate(lay.pots)]
                costs.sort(key=lambda v: (not np.isfinite(v[0]), v[0] if np.isfinite(v[0]) else 0, v[1]))
                for s, (cost, _, p) in enumerate(costs[:slots]):
                    cell[t.cell(pos), d, s] = t.cell(p)
                    reach[t.cell(pos), d, s] = float(np.isfinite(cost))
                    offset[t.cell(pos), d, s] = (p[0] - pos[0], p[1] - pos[1])
        return cell, reach, offset

    def _kind_masks(self) -> np.ndarray:
        """``[N, kinds, C]`` where each kind is this tick (the scalar ``_kind_cells``)."""
        obj = self.kitchen.obj
        masks = np.repeat(self._static[None], len(obj), axis=0)
        for k, code in enumerate(_KIND_LOOSE):
            if code is not None:
                masks[:, k] |= (obj == code) & self._loose_cell
        masks[:, FEATURE_KINDS.index("empty_counter")] = self._counter & (obj == NOTHING)
        return masks

    def _pot_values(self, pots: np.ndarray) -> np.ndarray:
        """``[N, S, 9]`` the scalar ``_pot_values`` of the pots at cells ``pots`` ``[N, S]`` (>= 0)."""
        k, t = self.kitchen, self.kitchen.tables
        rows = np.arange(len(pots))[:, None]
        code, tick, time = k.soup_code[rows, pots], k.soup_tick[rows, pots], k.soup_time[rows, pots]
        soup = (k.obj[rows, pots] == SOUP_CODE) & (t.soup_length[code] > 0)
        started = tick >= 0
        out = np.zeros((*pots.shape, 9), dtype=np.float32)
        out[..., 0] = 1.0
        out[..., 2] = ~soup
        out[..., 3] = soup & (started | (t.soup_length[code] >= MAX_INGREDIENTS))
        out[..., 4] = soup & started & (tick < time)
        out[..., 5] = soup & started & (tick >= time)
        out[..., 6] = np.where(soup, t.soup_onions[code], 0)
        out[..., 7] = np.where(soup, t.soup_tomatoes[code], 0)
        out[..., 8] = np.where(soup & started, np.maximum(time - tick, 0), 0)
        return out

    def _blocks(self) -> np.ndarray:
        """``[N, players, FEATURIZED_PLAYER_BLOCK]`` every player's block (ego-independent), all
        players and kinds in one pass of array operations (a Python loop per kind costs more
        than the arithmetic at training batch sizes)."""
        k = self.kitchen
        n, p = k.pos.shape
        cell, ori = k.pos, k.ori
        masked = np.where(self._kind_masks()[:, None], self._cost[cell, ori][:, :, None], np.inf)  # [N, P, K, C]
        best = masked.argmin(axis=3)  # the first of equal costs: the smallest (x, y), as min() on tuples
        cost = np.take_along_axis(masked, best[..., None], axis=3)[..., 0]
        found = np.isfinite(cost)
        delta = self._xy[best] - self._xy[cell][:, :, None]
        kinds = np.where(found[..., None], np.concatenate([delta, found[..., None], cost[..., None]], axis=3), 0.0)
        pots = self._pots[0][cell, ori]  # [N, P, S]
        values = self._pot_values(np.maximum(pots, 0).reshape(n, -1)).reshape(*pots.shape, -1)
        values[..., 1] = self._pots[1][cell, ori]
        slots = np.concatenate([values, self._pots[2][cell, ori]], axis=3) * (pots >= 0)[..., None]
        around = self._around[cell]  # [N, P, 4]
        near = (around[:, :, None, :] == k.pos[:, None, :, None]) & ~np.eye(p, dtype=bool)[None, :, :, None]
        parts = [
            self._facing[ori], self._held[k.held], kinds.reshape(n, p, -1), slots.reshape(n, p, -1),
            self._blocked[cell], near.any(axis=2),
        ]  # fmt: skip
        return np.concatenate(parts, axis=2, dtype=np.float32)

    def observe(self) -> np.ndarray:
        """``[N, players, size]``: every agent's ``featurized`` observation (ego first)."""
        k = self.kitchen
        n, p = k.pos.shape
        blocks = self._blocks()
        xy = self._xy[k.pos]  # [N, players, 2]
        out = np.empty((n, p, self.size), dtype=np.float32)
        for agent in range(p):
            order = ego_order(p, agent)
            parts = [blocks[:, order].reshape(n, -1)]
            parts += [xy[:, j] - xy[:, agent] for j in order[1:]]
            parts.append(xy[:, agent])
            out[:, agent] = np.concatenate(parts, axis=1)
        return out
