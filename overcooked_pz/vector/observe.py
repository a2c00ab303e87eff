"""Observations of a whole batch at once: the lossless grid and the feature vector of every agent.

Values equal :func:`overcooked_pz.observations.lossless_grids` and
:func:`~overcooked_pz.observations.feature_vectors` of each batch entry (the channel layout is
documented there). The grid is written into one preallocated buffer, and only the cells that
changed since the last call are touched (the static layers are written once): writing the whole
buffer each step would cost more than the step itself. So the returned arrays are views that the
next call overwrites; copy them to keep them.
"""

from __future__ import annotations

import numpy as np

from overcooked_pz.constants import URGENCY_STEPS
from overcooked_pz.observations import HELD_NAMES, MAP_SYMBOLS, _ego_permutations, ego_order
from overcooked_pz.vector.kitchen import VectorKitchen
from overcooked_pz.vector.tables import DISH_CODE, ONION_CODE, SOUP_CODE, TOMATO_CODE

_PLAYER_BLOCK = 10
_POT_BLOCK = 6


class BatchObserver:
    """Builds ``grid`` ``[N, players, W, H, 5 * players + 16]`` and ``vector`` ``[N, players, F]``
    for a :class:`VectorKitchen` (ego player first in each agent's view)."""

    def __init__(self, kitchen: VectorKitchen, horizon: int) -> None:
        self.kitchen = kitchen
        self.horizon = horizon
        t = kitchen.tables
        n, p, c = kitchen.num_envs, kitchen.num_players, t.num_cells
        self.channels = 5 * p + 16
        self.grid_dtype = np.int8 if t.max_cook_time <= 127 else np.int16
        self._grid = np.zeros((n, p, c, self.channels), dtype=self.grid_dtype)
        base = 5 * p
        for k, symbol in enumerate(MAP_SYMBOLS):
            for pos in kitchen.layout.locations(symbol):
                self._grid[:, :, t.cell(pos), base + k] = 1
        self._flat = self._grid.reshape(-1)
        self._dirty = np.zeros(0, dtype=np.intp)
        self._urgent = np.zeros(0, dtype=np.intp)
        self._var = base + 6
        self._urgency_channel = base + 15
        self._agent_stride = c * self.channels
        self._env_stride = p * self._agent_stride
        ego = np.array([ego_order(p, a) for a in range(p)], dtype=np.intp)  # [agent, slot] -> player
        self._ego = ego
        slots = np.arange(p, dtype=np.intp)
        self._player_offsets = (np.arange(p)[:, None] * self._agent_stride + slots[None, :]).astype(np.intp)
        self._facing_offsets = self._player_offsets + p + 3 * slots[None, :]  # channel p + 4 * slot
        self._agent_offsets = np.arange(p, dtype=np.intp) * self._agent_stride
        self._item_channel = np.zeros(5, dtype=np.intp)
        self._item_channel[[DISH_CODE, ONION_CODE, TOMATO_CODE]] = self._var + np.array([6, 7, 8])
        self.vector_size = p * _PLAYER_BLOCK + _POT_BLOCK * len(t.pots) + len(HELD_NAMES) + 1
        self._perms = _ego_permutations(p, self.vector_size)
        self._not_pot = np.flatnonzero(~t.is_pot)
        self._slot_is_pot = np.concatenate([t.is_pot, np.zeros(p, dtype=bool)])
        self._soup_channels = (self._var + np.arange(6, dtype=np.intp))[None, :]
        # [soup code, in an idle pot] -> channels var+0..3 (onions, tomatoes idle; in a soup)
        self._soup_layers = np.zeros((len(t.soup_onions), 2, 4), dtype=np.int32)
        self._soup_layers[:, 1, 0], self._soup_layers[:, 1, 1] = t.soup_onions, t.soup_tomatoes
        self._soup_layers[:, 0, 2], self._soup_layers[:, 0, 3] = t.soup_onions, t.soup_tomatoes

    # ------------------------------------------------------------------ grid
    def grid(self) -> np.ndarray:
        """The lossless encoding of every agent of every kitchen (a view; see the module doc)."""
        k = self.kitchen
        t = k.tables
        ch = self.channels
        self._flat[self._dirty] = 0
        n_env = k.num_envs
        env_base = np.arange(n_env, dtype=np.intp) * self._env_stride
        # players: [env, agent, slot] -> flat index of the location and facing channels
        cell_of = k.pos[:, self._ego]  # [env, agent, slot]
        ori_of = k.ori[:, self._ego]
        at = env_base[:, None, None] + cell_of * ch
        players = (at + self._player_offsets[None]).ravel()
        facings = (at + self._facing_offsets[None] + ori_of).ravel()
        # objects on cells and in hands (one scan of the slots), shared by every agent
        width = t.num_cells + k.num_players
        found = np.flatnonzero(k.slots_kind)
        envs, cols = np.divmod(found, width)
        kinds = k.slots_kind.ravel().take(found)
        hand = cols >= t.num_cells
        cells = cols
        if hand.any():
            cells = cols.copy()
            cells[hand] = k.pos.ravel().take(envs[hand] * k.num_players + (cols[hand] - t.num_cells))
        shared_at = envs * self._env_stride + cells * ch
        item = kinds != SOUP_CODE
        item_idx = shared_at[item] + self._item_channel.take(kinds[item])
        soup = ~item
        if soup.any():
            where = found[soup]
            code = k.slots_code.ravel().take(where)
            tick = k.slots_tick.ravel().take(where)
            time = k.slots_time.ravel().take(where)
            pot = self._slot_is_pot.take(cols[soup])
            idle_pot = pot & (tick < 0)
            cooking_pot = pot & (tick >= 0)
            soup_values = np.empty((where.size, 6), dtype=np.int32)
            soup_values[:, :4] = self._soup_layers[code, idle_pot.view(np.int8)]
            soup_values[:, 4] = (time - tick) * cooking_pot
            soup_values[:, 5] = ~pot | (cooking_pot & (tick >= time))
            soup_idx = shared_at[soup][:, None] + self._soup_channels
            shared_idx = np.concatenate([item_idx, soup_idx.ravel()])
            shared_val = np.concatenate([np.ones(item_idx.size, dtype=np.int32), soup_values.ravel()])
        else:
            shared_idx, shared_val = item_idx, np.ones(item_idx.size, dtype=np.int32)
        obj_idx = (shared_idx[:, None] + self._agent_offsets[None, :]).ravel()
        obj_val = np.repeat(shared_val, k.num_players)
        flat = self._flat
        flat[players] = 1
        flat[facings] = 1
        flat[obj_idx] = obj_val
        self._dirty = np.concatenate([players, facings, obj_idx])
        # urgency: all ones in the last URGENCY_STEPS steps
        grid = self._grid
        if self._urgent.size:
            grid[self._urgent, :, :, self._urgency_channel] = 0
        self._urgent = np.flatnonzero(self.horizon - k.timestep < URGENCY_STEPS)
        if self._urgent.size:
            grid[self._urgent, :, :, self._urgency_channel] = 1
        return grid.reshape(n_env, k.num_players, t.width, t.height, ch)

    # ------------------------------------------------------------------ vector
    def vector(self) -> np.ndarray:
        """The feature vector of every agent of every kitchen, ``[N, players, F]`` float32."""
        k = self.kitchen
        t = k.tables
        n, p = k.num_envs, k.num_players
        out = np.zeros((n, self.vector_size), dtype=np.float32)
        rows = np.arange(n)
        for i in range(p):
            b = i * _PLAYER_BLOCK
            out[:, b] = k.pos[:, i] // t.height
            out[:, b + 1] = k.pos[:, i] % t.height
            out[rows, b + 2 + k.ori[:, i]] = 1
            holding = np.flatnonzero(k.held[:, i])
            out[holding, b + 5 + k.held[holding, i]] = 1
        pots = t.pots
        if pots.size:
            soup = k.obj[:, pots] == SOUP_CODE
            code, tick, time = k.soup_code[:, pots], k.soup_tick[:, pots], k.soup_time[:, pots]
            idle = tick < 0
            block = out[:, p * _PLAYER_BLOCK : p * _PLAYER_BLOCK + _POT_BLOCK * len(pots)].reshape(n, len(pots), 6)
            block[..., 0] = t.soup_onions[code] * soup
            block[..., 1] = t.soup_tomatoes[code] * soup
            block[..., 2] = idle & soup
            block[..., 3] = ~idle & (tick < time) & soup
            block[..., 4] = ~idle & (tick >= time) & soup
            block[..., 5] = np.where(idle | ~soup, 0, np.maximum(time - tick, 0))
        loose = k.obj[:, self._not_pot]
        off = p * _PLAYER_BLOCK + _POT_BLOCK * len(pots)
        for j, code_ in enumerate((ONION_CODE, TOMATO_CODE, DISH_CODE, SOUP_CODE)):
            out[:, off + j] = (loose == code_).sum(axis=1)
        out[:, -1] = np.maximum(0.0, (self.horizon - k.timestep) / max(self.horizon, 1))
        return np.stack([out[:, perm] for perm in self._perms], axis=1)
