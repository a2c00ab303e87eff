"""N kitchens of one layout as numpy arrays, stepped together: Overcooked-AI's rules in batch.

The scalar :func:`overcooked_pz.rules.step` is the definition of the rules; this module is an
array transcription of it, proven equal by ``tests/test_vector.py`` and
``scripts/check_vector.py`` (every state, reward and observation of every batch entry), never
trusted on its own. The phases are the scalar step's: interacts in player order from the
pre-move positions, then movement with the collision rule, then cooking and the clock.

Any batch entry converts to and from :class:`~overcooked_pz.state.OvercookedState`
(:meth:`VectorKitchen.get_state`, :meth:`VectorKitchen.set_state`), so the harness, the renderer
and the replay read a batched episode like any other.
"""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from overcooked_pz.constants import ACTION_INTERACT, DIRECTIONS, NUM_ACTIONS
from overcooked_pz.layout import Layout, load_layout
from overcooked_pz.state import ITEMS, Obj, OvercookedState, PlayerState, Soup, check_state
from overcooked_pz.vector.lookup import (
    DISH_CODE,
    ITEM_NAMES,
    NOTHING,
    OBJECT_CODES,
    ONION_CODE,
    SOUP_CODE,
    T_COUNTER,
    T_DISH,
    T_ONION,
    T_POT,
    T_SERVING,
    T_TOMATO,
    TOMATO_CODE,
    LayoutTables,
    soup_code,
    soup_ingredients,
)


class VectorKitchen:
    """``num_envs`` kitchens of ``layout``. Arrays (all public, batch first):

    * players ``pos`` (cell), ``ori`` (facing index, N S E W), ``held`` (object code) and the
      held soup's ``held_code`` / ``held_tick`` / ``held_time``, each ``[N, players]``;
    * cells ``obj`` (object code) and the soup there, ``soup_code`` / ``soup_tick`` /
      ``soup_time``, each ``[N, cells]`` (a soup's tick is -1 while idle, its time -1 too);
    * ``timestep`` ``[N]``.

    :meth:`transition` applies one joint action per kitchen and returns sparse and shaped rewards
    by player; :meth:`reset` puts chosen kitchens back to the layout's start.
    """

    def __init__(self, layout: str | Layout, num_envs: int, *, old_dynamics: bool = False) -> None:
        check_num_envs(num_envs)
        self.layout = load_layout(layout)
        if old_dynamics:
            bad = [str(r) for r in self.layout.orders if len(r.ingredients) != 3]
            if bad:
                raise ValueError(f"old_dynamics needs 3-ingredient orders; {self.layout.name} has {bad}")
        self.tables = LayoutTables(self.layout)
        self.num_envs = int(num_envs)
        self.num_players = self.layout.num_players
        self.old_dynamics = old_dynamics
        n, p, c = self.num_envs, self.num_players, self.tables.num_cells
        self.pos = np.zeros((n, p), dtype=np.intp)
        self.ori = np.zeros((n, p), dtype=np.intp)
        # Objects on cells and in hands share one array per field, cells first then one slot per
        # player's hand, so that the observation finds every object with one scan.
        self.slots_kind = np.zeros((n, c + p), dtype=np.int8)
        self.slots_code = np.zeros((n, c + p), dtype=np.int8)
        self.slots_tick = np.full((n, c + p), -1, dtype=np.int32)
        self.slots_time = np.full((n, c + p), -1, dtype=np.int32)
        self.obj, self.held = self.slots_kind[:, :c], self.slots_kind[:, c:]
        self.soup_code, self.held_code = self.slots_code[:, :c], self.slots_code[:, c:]
        self.soup_tick, self.held_tick = self.slots_tick[:, :c], self.slots_tick[:, c:]
        self.soup_time, self.held_time = self.slots_time[:, :c], self.slots_time[:, c:]
        self.timestep = np.zeros(n, dtype=np.int64)
        self._start = VectorKitchen._arrays_of(self, self.tables.start)
        self.reset()

    # ------------------------------------------------------------------ arrays
    _FIELDS = (
        "pos", "ori", "held", "held_code", "held_tick", "held_time",
        "obj", "soup_code", "soup_tick", "soup_time", "timestep",
    )  # fmt: skip

    def _arrays_of(self, state: OvercookedState) -> dict[str, np.ndarray]:
        """One kitchen's arrays for ``state``, checked as ``env.reset`` checks it
        (:func:`~overcooked_pz.state.check_state`) and against the batch's orders."""
        t = self.tables
        check_state(state, self.layout)
        start = t.start
        if state.all_orders != start.all_orders or state.bonus_orders != start.bonus_orders:
            raise ValueError("the state's orders differ from the layout's: a batch shares one set of orders")
        out = {
            "pos": np.zeros(self.num_players, np.intp),
            "ori": np.zeros(self.num_players, np.intp),
            "held": np.zeros(self.num_players, np.int8),
            "held_code": np.zeros(self.num_players, np.int8),
            "held_tick": np.full(self.num_players, -1, np.int32),
            "held_time": np.full(self.num_players, -1, np.int32),
            "obj": np.zeros(t.num_cells, np.int8),
            "soup_code": np.zeros(t.num_cells, np.int8),
            "soup_tick": np.full(t.num_cells, -1, np.int32),
            "soup_time": np.full(t.num_cells, -1, np.int32),
            "timestep": np.array(state.timestep, np.int64),
        }
        for i, player in enumerate(state.players):
            out["pos"][i] = t.cell(player.position)
            out["ori"][i] = DIRECTIONS.index(player.orientation)
            if player.held is not None:
                _encode_object(player.held, i, out["held"], out["held_code"], out["held_tick"], out["held_time"])
        for pos, obj in state.objects.items():
            cell = t.cell(pos)
            _encode_object(obj, cell, out["obj"], out["soup_code"], out["soup_tick"], out["soup_time"])
        return out

    def reset(self, mask: np.ndarray | None = None) -> None:
        """Put every kitchen (or those where ``mask`` is true) back to the layout's start."""
        for name in self._FIELDS:
            array = getattr(self, name)
            if mask is None:
                array[...] = self._start[name]
            else:
                array[mask] = self._start[name]

    def get_state(self, index: int) -> OvercookedState:
        """Batch entry ``index`` as an :class:`OvercookedState` (equal to the scalar game's)."""
        t = self.tables
        held = zip(
            self.held[index].tolist(),
            self.held_code[index].tolist(),
            self.held_tick[index].tolist(),
            self.held_time[index].tolist(),
        )
        players = tuple(
            PlayerState(t.pos(cell), DIRECTIONS[facing], _decode_object(*h))
            for cell, facing, h in zip(self.pos[index].tolist(), self.ori[index].tolist(), held)
        )
        cells = np.flatnonzero(self.obj[index])
        objects = {
            t.pos(cell): _decode_object(*o)
            for cell, *o in zip(
                cells.tolist(),
                self.obj[index, cells].tolist(),
                self.soup_code[index, cells].tolist(),
                self.soup_tick[index, cells].tolist(),
                self.soup_time[index, cells].tolist(),
            )
        }
        start = t.start
        return OvercookedState(
            players, MappingProxyType(objects), int(self.timestep[index]), start.all_orders, start.bonus_orders
        )

    def set_state(self, index: int, state: OvercookedState) -> None:
        """Overwrite batch entry ``index`` with ``state`` (same layout, players and orders); a state
        ``env.reset`` would refuse raises the same :class:`~overcooked_pz.errors.StateError`."""
        if isinstance(index, bool) or not isinstance(index, (int, np.integer)) or not 0 <= index < self.num_envs:
            raise ValueError(f"index must be an integer in 0..{self.num_envs - 1}, got {index!r}")
        for name, value in self._arrays_of(state).items():
            getattr(self, name)[index] = value

    # ------------------------------------------------------------------ the step
    def transition(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Advance every kitchen one tick; ``actions`` is ``[N, players]`` of 0..5.

        Returns ``(sparse, shaped)``, each ``[N, players]`` float32: the rewards each player
        earned (the scalar :class:`~overcooked_pz.rules.StepInfo`'s ``*_by_agent``)."""
        actions = np.asarray(actions)
        n, p = self.num_envs, self.num_players
        if actions.shape != (n, p):
            raise ValueError(f"actions must have shape ({n}, {p}), got {actions.shape}")
        if actions.dtype.kind not in "iu":
            raise ValueError(f"actions must be integers 0..{NUM_ACTIONS - 1}, got dtype {actions.dtype}")
        if actions.size and (actions.min() < 0 or actions.max() >= NUM_ACTIONS):
            raise ValueError(f"actions must lie in 0..{NUM_ACTIONS - 1}, got {actions.min()}..{actions.max()}")
        sparse = np.zeros((n, p), dtype=np.float32)
        shaped = np.zeros((n, p), dtype=np.float32)
        interacting = actions == ACTION_INTERACT
        if interacting.any():
            useful_budget = self._dish_budget() if p == 2 else None
            for i in range(p):
                envs = np.flatnonzero(interacting[:, i])
                if envs.size:
                    self._interact(i, envs, sparse, shaped, useful_budget)
        self._move(actions)
        self._cook()
        self.timestep += 1
        return sparse, shaped

    def _dish_budget(self) -> np.ndarray:
        """Pots that are ready, cooking or idle with 1-2 items, before the interacts
        (:func:`overcooked_pz.rules.pot_states`; a dish pickup is useful below this many dishes)."""
        pots = self.tables.pots
        if not pots.size:
            return np.zeros(self.num_envs, dtype=np.int64)
        soup = self.obj[:, pots] == SOUP_CODE
        tick = self.soup_tick[:, pots]
        length = self.tables.soup_length[self.soup_code[:, pots]]
        counted = soup & ((tick >= 0) | ((length > 0) & (length < 3)))
        return counted.sum(axis=1)

    def _interact(self, i: int, e: np.ndarray, sparse, shaped, budget) -> None:
        """Player ``i``'s interact in kitchens ``e`` (the scalar ``_resolve_interacts`` body)."""
        t = self.tables
        target = t.front[self.pos[e, i], self.ori[e, i]]
        terrain = t.terrain[target]
        held = self.held[e, i]
        here = self.obj[e, target]
        empty_hand = held == NOTHING
        place_rew, dish_rew, soup_rew = t.shaping

        counter = terrain == T_COUNTER
        put = counter & ~empty_hand & (here == NOTHING)
        take = counter & empty_hand & (here != NOTHING)
        onion = (terrain == T_ONION) & empty_hand
        tomato = (terrain == T_TOMATO) & empty_hand
        dish = (terrain == T_DISH) & empty_hand
        pot = terrain == T_POT
        serve = (terrain == T_SERVING) & (held == SOUP_CODE)
        soup_here = here == SOUP_CODE
        tick = self.soup_tick[e, target]
        code = self.soup_code[e, target]
        start_cooking = (
            pot & empty_hand & soup_here & (tick < 0) & (t.soup_length[code] > 0)
            if not self.old_dynamics
            else np.zeros_like(pot)
        )
        ready = soup_here & (tick >= 0) & (tick >= self.soup_time[e, target])
        pick_soup = pot & (held == DISH_CODE) & ready
        ingredient = (held == ONION_CODE) | (held == TOMATO_CODE)
        not_full = ((here == NOTHING) | soup_here) & (tick < 0) & (t.soup_length[code] < 3)
        add = pot & ingredient & not_full

        if put.any():
            k, c = e[put], target[put]
            self.obj[k, c] = self.held[k, i]
            self.soup_code[k, c] = self.held_code[k, i]
            self.soup_tick[k, c] = self.held_tick[k, i]
            self.soup_time[k, c] = self.held_time[k, i]
            self._clear_hand(k, i)
        if take.any():
            k, c = e[take], target[take]
            self._take(k, i, c)
        if onion.any():
            self.held[e[onion], i] = ONION_CODE
        if tomato.any():
            self.held[e[tomato], i] = TOMATO_CODE
        if dish.any():
            k = e[dish]
            if budget is not None:
                in_hand = (self.held[k] == DISH_CODE).sum(axis=1)
                no_loose_dish = ~(self.obj[k] == DISH_CODE).any(axis=1)
                useful = no_loose_dish & (in_hand < budget[k])
                shaped[k[useful], i] += dish_rew
            self.held[k, i] = DISH_CODE
        if start_cooking.any():
            k, c = e[start_cooking], target[start_cooking]
            self.soup_tick[k, c] = 0
            self.soup_time[k, c] = t.soup_time[self.soup_code[k, c]]
        if pick_soup.any():
            k, c = e[pick_soup], target[pick_soup]
            self._take(k, i, c)
            shaped[k, i] += soup_rew
        if add.any():
            k, c = e[add], target[add]
            self.soup_code[k, c] = t.soup_add[self.soup_code[k, c], self.held[k, i] - ONION_CODE]
            self.obj[k, c] = SOUP_CODE
            self.soup_tick[k, c] = -1
            self.soup_time[k, c] = -1
            self._clear_hand(k, i)
            shaped[k, i] += place_rew
        if serve.any():
            k = e[serve]
            sparse[k, i] += t.soup_value[self.held_code[k, i]]
            self._clear_hand(k, i)

    def _take(self, k: np.ndarray, i: int, c: np.ndarray) -> None:
        self.held[k, i] = self.obj[k, c]
        self.held_code[k, i] = self.soup_code[k, c]
        self.held_tick[k, i] = self.soup_tick[k, c]
        self.held_time[k, i] = self.soup_time[k, c]
        self.obj[k, c] = NOTHING
        self.soup_code[k, c] = 0
        self.soup_tick[k, c] = -1
        self.soup_time[k, c] = -1

    def _clear_hand(self, k: np.ndarray, i: int) -> None:
        self.held[k, i] = NOTHING
        self.held_code[k, i] = 0
        self.held_tick[k, i] = -1
        self.held_time[k, i] = -1

    def _move(self, actions: np.ndarray) -> None:
        """:func:`overcooked_pz.rules.move_players` in batch: a direction turns the player and
        moves it onto floor; any two players ending on one cell or swapping keep all in place."""
        old = self.pos
        target = self.tables.move[old, actions]
        p = self.num_players
        if p == 2:
            collide = (target[:, 0] == target[:, 1]) | ((target[:, 0] == old[:, 1]) & (target[:, 1] == old[:, 0]))
        else:
            collide = np.zeros(self.num_envs, dtype=bool)
            for a in range(p):
                for b in range(a + 1, p):
                    collide |= target[:, a] == target[:, b]
                    collide |= (target[:, a] == old[:, b]) & (target[:, b] == old[:, a])
        if collide.any():
            target[collide] = old[collide]
        self.pos = target
        turning = actions < len(DIRECTIONS)
        np.copyto(self.ori, actions, where=turning, casting="unsafe")

    def _cook(self) -> None:
        """Cooking soups advance one tick; under old dynamics a full idle pot starts first."""
        pots = self.tables.pots
        if not pots.size:
            return
        soup = self.obj[:, pots] == SOUP_CODE
        tick = self.soup_tick[:, pots]
        time = self.soup_time[:, pots]
        if self.old_dynamics:
            code = self.soup_code[:, pots]
            start = soup & (tick < 0) & (self.tables.soup_length[code] == 3)
            if start.any():
                tick = np.where(start, 0, tick)
                time = np.where(start, self.tables.soup_time[code], time)
                self.soup_time[:, pots] = time
        advance = soup & (tick >= 0) & (tick < time)
        self.soup_tick[:, pots] = tick + advance


def check_num_envs(num_envs: object, multiple_of: int = 1) -> int:
    """``num_envs`` as an int, or ValueError: a positive integer (a multiple of ``multiple_of``),
    never a bool (``True`` would count as one kitchen)."""
    is_count = isinstance(num_envs, (int, np.integer)) and not isinstance(num_envs, bool)
    if not is_count or num_envs < multiple_of or num_envs % multiple_of:
        what = (
            "a positive integer" if multiple_of == 1 else f"a positive multiple of {multiple_of} (the layout's players)"
        )
        raise ValueError(f"num_envs must be {what}, got {num_envs!r}")
    return int(num_envs)


def _encode_object(obj: Obj, k: int, kind: np.ndarray, code: np.ndarray, tick: np.ndarray, time: np.ndarray) -> None:
    kind[k] = OBJECT_CODES[obj.name]
    if isinstance(obj, Soup):
        code[k] = soup_code(obj.ingredients)
        tick[k] = obj.cooking_tick
        time[k] = obj.cook_time


def _decode_object(kind: int, code: int, tick: int, time: int) -> Obj | None:
    if kind == NOTHING:
        return None
    if kind == SOUP_CODE:
        return Soup(soup_ingredients(code), tick, time)
    return ITEMS[ITEM_NAMES[kind]]
