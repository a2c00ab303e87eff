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
from overcooked_pz.observations import HELD_NAMES, MAP_SYMBOLS, _ego_permutations, ego_order, grid_dtype
from overcooked_pz.vector.kitchen import VectorKitchen
from overcooked_pz.vector.lookup import DISH_CODE, ONION_CODE, SOUP_CODE, TOMATO_CODE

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
        self.grid_dtype = grid_dtype(kitchen.layout)
        self._grid = np.zeros((n, p, c, self.channels), dtype=self.grid_dtype)
        base = 5 * p
        for k, symbol in enumerate(MAP_SYMBOLS):
            for pos in kitchen.layout.locations(symbol):
                self._grid[:, :, t.cell(pos), base + k] = 1
        self._flat = self._grid.reshape(-1)
        self._prev: tuple[np.ndarray, ...] | None = None
        self._urgent = np.zeros(0, dtype=np.intp)
        self._var = base + 6
        self._urgency_channel = base + 15
        self._agent_stride = c * self.channels
        self._env_stride = p * self._agent_stride
        self._slot_of = np.zeros((p, p), dtype=np.intp)  # [agent, player] -> slot in its view
        for agent in range(p):
            for slot, player in enumerate(ego_order(p, agent)):
                self._slot_of[agent, player] = slot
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
        """The lossless encoding of every agent of every kitchen (a view; see the module doc).

        Only what changed since the last call is rewritten: the slots (cells and hands) whose
        object changed and the players that moved or turned are erased at their old place and
        drawn at the new one."""
        k = self.kitchen
        t = k.tables
        flat = self._flat
        kind, code, tick, time = k.slots_kind, k.slots_code, k.slots_tick, k.slots_time
        prev = self._prev
        if prev is None:
            changed_slots = np.flatnonzero(kind)
            changed_players = np.arange(k.num_envs * k.num_players, dtype=np.intp)
        else:
            pkind, pcode, ptick, ptime, ppos, pori = prev
            diff = (kind != pkind) | (code != pcode) | (tick != ptick) | (time != ptime)
            moved = k.pos != ppos
            diff[:, t.num_cells :] |= moved
            changed_slots = np.flatnonzero(diff)
            changed_players = np.flatnonzero(moved | (k.ori != pori))
            old = changed_slots[pkind.ravel().take(changed_slots) != 0]
            if old.size:
                flat[self._object_writes(old, pkind, pcode, ptick, ptime, ppos)[0]] = 0
            if changed_players.size:
                flat[self._player_writes(changed_players, ppos, pori)] = 0
            changed_slots = changed_slots[kind.ravel().take(changed_slots) != 0]
        if changed_slots.size:
            idx, val = self._object_writes(changed_slots, kind, code, tick, time, k.pos)
            flat[idx] = val
        if changed_players.size:
            flat[self._player_writes(changed_players, k.pos, k.ori)] = 1
        self._remember()
        # urgency: all ones in the last URGENCY_STEPS steps
        grid = self._grid
        if self._urgent.size:
            grid[self._urgent, :, :, self._urgency_channel] = 0
        self._urgent = np.flatnonzero(self.horizon - k.timestep < URGENCY_STEPS)
        if self._urgent.size:
            grid[self._urgent, :, :, self._urgency_channel] = 1
        return grid.reshape(k.num_envs, k.num_players, t.width, t.height, self.channels)

    def _remember(self) -> None:
        k = self.kitchen
        if self._prev is None:
            self._prev = tuple(
                np.array(a, copy=True) for a in (k.slots_kind, k.slots_code, k.slots_tick, k.slots_time, k.pos, k.ori)
            )
            return
        for mine, now in zip(self._prev, (k.slots_kind, k.slots_code, k.slots_tick, k.slots_time, k.pos, k.ori)):
            np.copyto(mine, now)

    def _player_writes(self, players: np.ndarray, pos: np.ndarray, ori: np.ndarray) -> np.ndarray:
        """Flat indices of the location and facing channels of ``players`` (flat ``env * P +
        player`` indices) in every agent's view, for the given positions and facings."""
        p, ch = self.kitchen.num_players, self.channels
        envs, who = np.divmod(players, p)
        slot = self._slot_of[:, who]  # [agent, k]
        at = envs * self._env_stride + pos.ravel().take(players) * ch
        base = at[None, :] + self._agent_offsets[:, None]
        located = base + slot
        facing = base + p + 4 * slot + ori.ravel().take(players)[None, :]
        return np.concatenate([located.ravel(), facing.ravel()])

    def _object_writes(self, slots, kind, code, tick, time, pos) -> tuple[np.ndarray, np.ndarray]:
        """Flat indices and values of the object channels of the given (flat, non-empty) slots
        in every agent's view, for the given slot arrays and player positions."""
        k, t, ch = self.kitchen, self.kitchen.tables, self.channels
        width = t.num_cells + k.num_players
        envs, cols = np.divmod(slots, width)
        kinds = kind.ravel().take(slots)
        cells = cols
        hand = cols >= t.num_cells
        if hand.any():
            cells = cols.copy()
            cells[hand] = pos.ravel().take(envs[hand] * k.num_players + (cols[hand] - t.num_cells))
        shared_at = envs * self._env_stride + cells * ch
        item = kinds != SOUP_CODE
        shared_idx = shared_at[item] + self._item_channel.take(kinds[item])
        shared_val = np.ones(shared_idx.size, dtype=np.int32)
        soup = ~item
        if soup.any():
            where = slots[soup]
            s_code = code.ravel().take(where)
            s_tick = tick.ravel().take(where)
            s_time = time.ravel().take(where)
            pot = self._slot_is_pot.take(cols[soup])
            idle_pot = pot & (s_tick < 0)
            cooking_pot = pot & (s_tick >= 0)
            values = np.empty((where.size, 6), dtype=np.int32)
            values[:, :4] = self._soup_layers[s_code, idle_pot.view(np.int8)]
            values[:, 4] = (s_time - s_tick) * cooking_pot
            values[:, 5] = ~pot | (cooking_pot & (s_tick >= s_time))
            soup_idx = shared_at[soup][:, None] + self._soup_channels
            nonzero = values != 0
            shared_idx = np.concatenate([shared_idx, soup_idx[nonzero]])
            shared_val = np.concatenate([shared_val, values[nonzero]])
        idx = (shared_idx[:, None] + self._agent_offsets[None, :]).ravel()
        return idx, np.repeat(shared_val, k.num_players)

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
