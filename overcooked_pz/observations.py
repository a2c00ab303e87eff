"""Observation encoders. Each declares its space and turns a state into one agent's view.

The environment picks one by name (``obs_type``); a new observation is a new encoder here and
never touches the rules.

* ``grid``: Overcooked-AI's lossless encoding, shape ``(W, H, 5n + 16)`` (26 channels for two
  players), as ``uint8`` with per-channel bounds (1 for flags, 3 for ingredient counts, the layout's
  longest cook time for time remaining; a layout cooking longer than 255 ticks gets ``int32``). Channels: player locations (ego first), player facings (4 per player, N S E W), pot,
  counter, onion dispenser, tomato dispenser, dish dispenser, serving cells, onions in an idle
  pot, tomatoes in an idle pot, onions in a soup, tomatoes in a soup, cook time remaining, soup
  done, dishes, onions, tomatoes, urgency (all ones in the last 40 steps of the horizon).
* ``vector``: a planner-free flat vector (ego first): per player x, y, facing one-hot, held
  one-hot (onion, tomato, dish, soup); per pot onions, tomatoes, idle, cooking, ready, time
  remaining; counts of loose onions, tomatoes, dishes, soups; remaining-time fraction.
* ``vector_padded``: ``vector`` padded to a size that depends only on the number of players, so one
  policy spans kitchens: the player blocks, then ``MAX_POTS`` (8) pot slots of 7 values (a
  "present" flag, then the 6 pot values; absent pots are all zeros), then the 5 tail values; size
  ``10n + 61`` (81 for two players), bounds 0 to 255. Layouts with more than 8 pots, a side over
  255 or a cook time over 255 are refused when the environment is made.
* ``featurized``: Carroll et al.'s ``featurize_state`` (Overcooked-AI's ``human_aware_rl``), the
  encoding its behaviour-cloned people learn from, with path costs from the project's BFS. Per
  player (ego first, then the others from their own cells): facing one-hot (4), held one-hot
  (onion, tomato, dish, soup); for each kind (onion source = dispenser or loose onion, tomato
  source, dish source, loose soup, serving spot, empty counter) the ``(dx, dy)`` to the nearest
  one by :func:`~overcooked_pz.planning.bfs.interact_cost` (other players ignored), a found flag
  and that cost (all 0 when none is reachable); the two nearest pots (reachable ones first, by
  cost, then unreachable ones in layout order), each: present, reachable, empty, full, cooking,
  ready, onions, tomatoes, cook time left, dx, dy; non-floor flags in the four directions (N S E
  W), and another-player flags there. Then each other player's ``(dx, dy)`` from the ego and the
  ego's ``(x, y)``. Size ``64n`` (128 for two players); no clock.
* ``dict``: ``{"observation": grid, "vector": vector, "action_mask": ones(6)}``, so generic
  testers sample legal actions (every action is always legal in Overcooked).
* ``text``: :func:`overcooked_pz.text_view.describe_state`, for language models.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from gymnasium import spaces

from overcooked_pz.constants import (
    COUNTER,
    DIRECTIONS,
    DISH,
    DISH_DISPENSER,
    FLOOR,
    MAX_INGREDIENTS,
    NUM_ACTIONS,
    OBJECT_NAMES,
    ONION,
    ONION_DISPENSER,
    POT,
    SERVING,
    SOUP,
    TOMATO,
    TOMATO_DISPENSER,
    URGENCY_STEPS,
    Pos,
)
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import interact_costs
from overcooked_pz.state import Item, OvercookedState, PlayerState, Soup
from overcooked_pz.tiles import STANDARD_TILES

HELD_NAMES = OBJECT_NAMES
MAP_SYMBOLS = (POT, COUNTER, *STANDARD_TILES.ingredient_dispensers, DISH_DISPENSER, SERVING)
"""The lossless encoding's six terrain layers, in Overcooked-AI's order (its channels are fixed to
the standard tiles and two ingredients)."""
TEXT_MAX_LENGTH = 8192


def ego_order(num_players: int, agent: int) -> list[int]:
    return [agent] + [i for i in range(num_players) if i != agent]


def lossless_grid(layout: Layout, state: OvercookedState, agent: int, horizon: int) -> np.ndarray:
    """Overcooked-AI's ``lossless_state_encoding`` for ``agent`` (int array, ``[x, y, channel]``)."""
    return lossless_grids(layout, state, horizon)[agent]


def max_cook_time(layout: Layout) -> int:
    """The longest cook time of any recipe in the layout's book: the bound of the time-left channel
    (computed once per book, :attr:`~overcooked_pz.recipes.RecipeBook.max_time`)."""
    return layout.recipe_book.max_time


_UINT8, _INT32 = np.dtype(np.uint8), np.dtype(np.int32)


def grid_dtype(layout: Layout) -> np.dtype:
    """``uint8`` unless the layout cooks for more than 255 ticks (then ``int32``)."""
    return _UINT8 if layout.recipe_book.max_time <= 255 else _INT32


def grid_high(layout: Layout, n: int) -> np.ndarray:
    """Per-channel upper bounds of the lossless grid (see the module docstring)."""
    high = np.ones(5 * n + 16, dtype=np.int64)
    var = 5 * n + 6
    high[var : var + 4] = MAX_INGREDIENTS  # ingredients in an idle pot / in a soup
    high[var + 4] = max_cook_time(layout)
    return np.broadcast_to(high, (layout.width, layout.height, 5 * n + 16)).astype(grid_dtype(layout))


@dataclass(frozen=True)
class _GridTemplate:
    """The lossless grid's per-layout constants, built once (:meth:`Layout.derived`): the terrain
    layers already in place, the flat offset of each cell, and the dtype."""

    shape: tuple[int, int, int]
    dtype: np.dtype
    calm: bytearray | np.ndarray
    """Flat zeros with the terrain layers set (``bytearray`` for ``uint8``, else a numpy array)."""
    urgent: bytearray | np.ndarray
    """The same with the urgency layer all ones (the last 40 steps)."""
    cell: Mapping[Pos, int]
    """``(x, y) -> `` the flat index of channel 0 of that cell."""
    pots: frozenset[Pos]
    ego: tuple[tuple[int, ...], ...]
    """Each agent's player order (:func:`ego_order`)."""


def _grid_template(layout: Layout, n: int) -> _GridTemplate:
    shape = (layout.width, layout.height, 5 * n + 16)
    dtype = grid_dtype(layout)
    grid = np.zeros(shape, dtype=dtype)
    base = 5 * n
    for k, symbol in enumerate(MAP_SYMBOLS):
        for x, y in layout.locations(symbol):
            grid[x, y, base + k] = 1
    urgent = grid.copy()
    urgent[:, :, base + 15] = 1
    cell = {(x, y): (x * shape[1] + y) * shape[2] for x in range(shape[0]) for y in range(shape[1])}
    flat = (bytearray(grid.tobytes()), bytearray(urgent.tobytes())) if dtype == _UINT8 else (grid.ravel(), urgent.ravel())
    ego = tuple(tuple(ego_order(n, agent)) for agent in range(n))
    return _GridTemplate(shape, dtype, flat[0], flat[1], cell, frozenset(layout.pots), ego)


def lossless_grids(layout: Layout, state: OvercookedState, horizon: int) -> list[np.ndarray]:
    """The lossless encoding for every agent: the shared layers are built once, in a flat buffer
    (a ``bytearray`` for ``uint8``: item writes there cost a tenth of numpy's)."""
    players = state.players
    n = len(players)
    t = layout.derived(("lossless_grid", n), lambda lay: _grid_template(lay, n))
    source = t.urgent if horizon - state.timestep < URGENCY_STEPS else t.calm
    uint8 = t.dtype == _UINT8
    shared = bytearray(source) if uint8 else source.copy()
    _object_layers(t, state, shared, 5 * n + 6)
    cell = t.cell
    at = [cell[p.position] for p in players]
    facing = [n + _FACING_INDEX[p.orientation] for p in players]
    out = []
    last = n - 1
    for agent, order in enumerate(t.ego):
        grid = (bytearray(shared) if uint8 else shared.copy()) if agent < last else shared
        for slot, i in enumerate(order):
            grid[at[i] + slot] = 1
            grid[at[i] + facing[i] + 4 * slot] = 1
        out.append(np.ndarray(t.shape, _UINT8, grid) if uint8 else grid.reshape(t.shape))
    return out


def _object_layers(t: _GridTemplate, state: OvercookedState, out: bytearray | np.ndarray, var: int) -> None:
    """The object channels, from ``var``: a write per nonzero count, items by a table lookup (the
    step's hottest loop: a kitchen in play holds 5-8 objects)."""
    pots, cell, items = t.pots, t.cell, _ITEM_CHANNEL
    for pos, obj in state.objects.items():
        at = cell[pos] + var
        if type(obj) is Soup:
            _soup_layers(obj, pos in pots, out, at)
        elif (k := items.get(obj.name)) is not None:
            out[at + k] += 1
    for p in state.players:
        held = p.held
        if held is None:
            continue
        at = cell[p.position] + var
        if type(held) is Soup:
            _soup_layers(held, False, out, at)
        elif (k := items.get(held.name)) is not None:
            out[at + k] += 1


def _soup_layers(soup: Soup, in_pot: bool, out: bytearray | np.ndarray, at: int) -> None:
    onions, tomatoes = _ingredient_counts(soup.ingredients)
    tick = soup.cooking_tick
    if in_pot and tick < 0:  # an idle pot
        out[at + 0] += onions
        out[at + 1] += tomatoes
        return
    out[at + 2] += onions
    if tomatoes:
        out[at + 3] += tomatoes
    if in_pot:  # cooking or ready
        out[at + 4] += soup.cook_time - tick
        if tick >= soup.cook_time:
            out[at + 5] += 1
    else:  # a plated soup counts as cooked, with no time left
        out[at + 5] += 1


@lru_cache(maxsize=256)
def _ingredient_counts(ingredients: tuple[str, ...]) -> tuple[int, int]:
    return ingredients.count(ONION), ingredients.count(TOMATO)


_ITEM_CHANNEL = {DISH: 6, ONION: 7, TOMATO: 8}
"""A loose item's channel, after the six soup channels."""


_FACING_INDEX = {d: k for k, d in enumerate(DIRECTIONS)}


def feature_vector(layout: Layout, state: OvercookedState, agent: int, horizon: int) -> np.ndarray:
    """A flat, planner-free description (see the module docstring for the order)."""
    return feature_vectors(layout, state, horizon)[agent]


_FACING = {d: [float(d == e) for e in DIRECTIONS] for d in DIRECTIONS}
_HELD: dict[str | None, list[float]] = {None: [0.0] * len(HELD_NAMES)} | {
    name: [float(name == other) for other in HELD_NAMES] for name in HELD_NAMES
}


def feature_vectors(layout: Layout, state: OvercookedState, horizon: int) -> list[np.ndarray]:
    """The feature vector of every agent: built once in player order, then permuted."""
    values: list[float] = []
    for p in state.players:
        values += p.position
        values += _FACING[p.orientation]
        values += _HELD[None if p.held is None else p.held.name]
    pots = layout.pots
    for pos in pots:
        soup = state.objects.get(pos)
        if soup is None:
            values += _NO_POT
        else:
            values += (
                soup.ingredients.count(ONION),
                soup.ingredients.count(TOMATO),
                soup.is_idle,
                soup.is_cooking,
                soup.is_ready,
                max(soup.cook_time_remaining, 0),
            )
    loose = [o.name for pos, o in state.objects.items() if pos not in pots] if state.objects else ()
    values += [loose.count(name) for name in HELD_NAMES]
    values.append(max(0.0, (horizon - state.timestep) / max(horizon, 1)))
    flat = np.array(values, dtype=np.float32)
    return [flat] + [flat[perm] for perm in _ego_permutations(len(state.players), len(values))[1:]]


_NO_POT = (0, 0, 0, 0, 0, 0)
_PLAYER_BLOCK = 10


@lru_cache(maxsize=64)
def _ego_permutations(n: int, size: int) -> list[np.ndarray]:
    """Index arrays that move each agent's block of the vector to the front."""
    perms = []
    for agent in range(n):
        order = [k for i in ego_order(n, agent) for k in range(i * _PLAYER_BLOCK, (i + 1) * _PLAYER_BLOCK)]
        perms.append(np.array(order + list(range(n * _PLAYER_BLOCK, size)), dtype=np.intp))
    return perms


@dataclass(frozen=True)
class Encoder:
    """One observation type: its space for a layout and its encoding function."""

    name: str
    space: Callable[[Layout, int], spaces.Space]
    encode_all: Callable[[Layout, OvercookedState, int], list]
    """``(layout, state, horizon) -> one observation per agent``, sharing work between agents."""

    def encode(self, layout: Layout, state: OvercookedState, agent: int, horizon: int) -> object:
        return self.encode_all(layout, state, horizon)[agent]


def _grid_space(layout: Layout, n: int) -> spaces.Space:
    high = grid_high(layout, n)
    return spaces.Box(np.zeros_like(high), high, high.shape, high.dtype)


def _vector_space(layout: Layout, n: int) -> spaces.Space:
    size = n * 10 + 6 * len(layout.pots) + len(HELD_NAMES) + 1
    return spaces.Box(0.0, float(max(layout.width, layout.height, 100)), (size,), np.float32)


MAX_POTS = 8
"""Pot slots in ``vector_padded`` (the most any shipped layout has is 4)."""
PADDED_HIGH = 255
"""``vector_padded``'s upper bound for every value: layout sides and cook times must stay within it."""
_POT_SLOT = 7  # present flag + the 6 pot values
_TAIL = len(HELD_NAMES) + 1  # loose item counts + remaining-time fraction


def padded_size(n: int) -> int:
    """``vector_padded``'s length for ``n`` players (81 for two): the same on every layout."""
    return n * _PLAYER_BLOCK + MAX_POTS * _POT_SLOT + _TAIL


def _check_paddable(layout: Layout) -> None:
    pots, side, cook = len(layout.pots), max(layout.width, layout.height), max_cook_time(layout)
    if pots > MAX_POTS or side > PADDED_HIGH or cook > PADDED_HIGH:
        raise ValueError(
            f"obs_type 'vector_padded': layout {layout.name!r} has {pots} pots, side {side}, cook time {cook}; "
            f"the padded vector holds at most {MAX_POTS} pots, sides and cook times up to {PADDED_HIGH} (use 'vector')"
        )


def _padded_space(layout: Layout, n: int) -> spaces.Space:
    _check_paddable(layout)
    return spaces.Box(0.0, float(PADDED_HIGH), (padded_size(n),), np.float32)


def padded_vectors(layout: Layout, state: OvercookedState, horizon: int) -> list[np.ndarray]:
    """:func:`feature_vectors` with the pot values moved into ``MAX_POTS`` flagged slots (see the docstring)."""
    n, pots = len(state.players), len(layout.pots)
    head = n * _PLAYER_BLOCK
    out = []
    for flat in feature_vectors(layout, state, horizon):
        padded = np.zeros(padded_size(n), dtype=np.float32)
        padded[:head] = flat[:head]
        slots = padded[head : head + MAX_POTS * _POT_SLOT].reshape(MAX_POTS, _POT_SLOT)
        slots[:pots, 0] = 1.0
        slots[:pots, 1:] = flat[head : head + 6 * pots].reshape(pots, 6)
        padded[-_TAIL:] = flat[-_TAIL:]
        out.append(padded)
    return out


# ---------------------------------------------------------------- featurized (Carroll et al.)
FEATURE_KINDS = ("onion", "tomato", "dish", "soup", "serving", "empty_counter")
"""The kinds whose nearest instance ``featurized`` locates, in order."""
FEATURIZED_POTS = 2
_KIND_VALUES = 4  # dx, dy, found, cost
_POT_VALUES = 11
FEATURIZED_PLAYER_BLOCK = 4 + len(HELD_NAMES) + _KIND_VALUES * len(FEATURE_KINDS) + FEATURIZED_POTS * _POT_VALUES + 8
_NO_POT_SLOT = (0.0,) * _POT_VALUES


def featurized_size(n: int) -> int:
    """``featurized``'s length for ``n`` players (128 for two)."""
    return n * FEATURIZED_PLAYER_BLOCK + 2 * (n - 1) + 2


def _kind_cells(layout: Layout, state: OvercookedState) -> list[list[Pos]]:
    """The cells of every :data:`FEATURE_KINDS` entry in this state."""
    loose: dict[str, list[Pos]] = {name: [] for name in HELD_NAMES}
    pots = set(layout.pots)
    for pos, obj in state.objects.items():
        if pos not in pots:
            loose[obj.name].append(pos)
    return [
        [*layout.locations(ONION_DISPENSER), *loose[ONION]],
        [*layout.locations(TOMATO_DISPENSER), *loose[TOMATO]],
        [*layout.locations(DISH_DISPENSER), *loose[DISH]],
        loose[SOUP],
        list(layout.locations(SERVING)),
        [c for c in layout.counters if c not in state.objects],
    ]


def _pot_values(soup: Item | Soup | None) -> tuple[float, ...]:
    """present, reachable (filled in by the caller), empty, full, cooking, ready, onions, tomatoes, time left."""
    if not isinstance(soup, Soup) or not soup.ingredients:
        return (1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    return (
        1.0,
        0.0,
        0.0,
        float(soup.is_full),
        float(soup.is_cooking),
        float(soup.is_ready),
        float(soup.ingredients.count(ONION)),
        float(soup.ingredients.count(TOMATO)),
        float(max(soup.cook_time_remaining, 0)),
    )


def _player_block(layout: Layout, state: OvercookedState, i: int, kinds: list[list[Pos]]) -> list[float]:
    """One player's ``featurized`` block (see the module docstring)."""
    p: PlayerState = state.players[i]
    (x, y) = p.position
    values: list[float] = [*_FACING[p.orientation], *_HELD[None if p.held is None else p.held.name]]
    table = interact_costs(layout.floor, p.position, p.orientation)
    for cells in kinds:
        best = min(((table.get(c, math.inf), c) for c in cells), default=(math.inf, p.position))
        if math.isfinite(best[0]):
            values += (best[1][0] - x, best[1][1] - y, 1.0, best[0])
        else:
            values += (0.0, 0.0, 0.0, 0.0)
    costs = [(table.get(pot, math.inf), k, pot) for k, pot in enumerate(layout.pots)]
    costs.sort(key=lambda t: (not math.isfinite(t[0]), t[0] if math.isfinite(t[0]) else 0, t[1]))
    for slot in range(FEATURIZED_POTS):
        if slot < len(costs):
            cost, _, pot = costs[slot]
            pot_values = list(_pot_values(state.objects.get(pot)))
            pot_values[1] = float(math.isfinite(cost))
            values += (*pot_values, pot[0] - x, pot[1] - y)
        else:
            values += _NO_POT_SLOT
    others = {q.position for j, q in enumerate(state.players) if j != i}
    around = [(x + dx, y + dy) for dx, dy in DIRECTIONS]
    values += [float(layout.terrain_by_pos.get(c, COUNTER) != FLOOR) for c in around]
    values += [float(c in others) for c in around]
    return values


def featurized_observations(layout: Layout, state: OvercookedState, horizon: int) -> list[np.ndarray]:
    """The ``featurized`` observation of every agent (each player's block is built once)."""
    kinds = _kind_cells(layout, state)
    n = len(state.players)
    blocks = [_player_block(layout, state, i, kinds) for i in range(n)]
    out = []
    for agent in range(n):
        ax, ay = state.players[agent].position
        values = [v for i in ego_order(n, agent) for v in blocks[i]]
        for i in ego_order(n, agent)[1:]:
            values += (state.players[i].position[0] - ax, state.players[i].position[1] - ay)
        values += (ax, ay)
        out.append(np.array(values, dtype=np.float32))
    return out


def _featurized_space(layout: Layout, n: int) -> spaces.Space:
    side = float(max(layout.width, layout.height))
    high = float(max(side, 4 * len(layout.floor) + 1, max_cook_time(layout)))
    return spaces.Box(-side, high, (featurized_size(n),), np.float32)


def _dict_space(layout: Layout, n: int) -> spaces.Space:
    return spaces.Dict(
        {
            "observation": _grid_space(layout, n),
            "vector": _vector_space(layout, n),
            "action_mask": spaces.Box(0, 1, (NUM_ACTIONS,), np.int8),
        }
    )


_MASK = np.ones(NUM_ACTIONS, dtype=np.int8)


def _dict_encode_all(layout: Layout, state: OvercookedState, horizon: int) -> list[dict]:
    grids = lossless_grids(layout, state, horizon)
    vectors = feature_vectors(layout, state, horizon)
    return [{"observation": g, "vector": v, "action_mask": _MASK.copy()} for g, v in zip(grids, vectors)]


def _text_space(layout: Layout, n: int) -> spaces.Space:
    import string

    return spaces.Text(max_length=TEXT_MAX_LENGTH, min_length=0, charset=string.printable)


def _text_encode_all(layout: Layout, state: OvercookedState, horizon: int) -> list[str]:
    from overcooked_pz.text_view import describe_state

    return [
        describe_state(layout, state, agent=i, horizon=horizon)[:TEXT_MAX_LENGTH] for i in range(len(state.players))
    ]


ENCODERS: dict[str, Encoder] = {
    "grid": Encoder("grid", _grid_space, lossless_grids),
    "vector": Encoder("vector", _vector_space, feature_vectors),
    "vector_padded": Encoder("vector_padded", _padded_space, padded_vectors),
    "featurized": Encoder("featurized", _featurized_space, featurized_observations),
    "dict": Encoder("dict", _dict_space, _dict_encode_all),
    "text": Encoder("text", _text_space, _text_encode_all),
}


# ---------------------------------------------------------------- the centralized state
def state_dtype(layout: Layout, horizon: int) -> np.dtype:
    """The grid's dtype, widened so the time channel holds every tick up to ``horizon``."""
    return np.result_type(grid_dtype(layout), np.min_scalar_type(horizon))


def state_space(layout: Layout, n: int, horizon: int) -> spaces.Box:
    """The space of :func:`central_state`: the lossless grid's bounds, then the clock's (0..horizon)."""
    grid = grid_high(layout, n)
    high = np.empty((*grid.shape[:2], grid.shape[2] + 1), dtype=state_dtype(layout, horizon))
    high[:, :, :-1] = grid
    high[:, :, -1] = horizon
    return spaces.Box(np.zeros_like(high), high, high.shape, high.dtype)


def central_state(layout: Layout, state: OvercookedState, horizon: int, dtype: np.dtype | None = None) -> np.ndarray:
    """The whole kitchen for a centralized critic (PettingZoo's ``state()``), shape ``(W, H, 5n + 17)``.

    Channels ``0 .. 5n + 15`` are the lossless grid in player order (``agent_0``'s observation, so a
    critic can share the actors' encoder); the last holds the timestep in every cell, which the
    grid alone gives only as the urgency flag. Players, objects, soups and clock can all be read
    back from it; the orders, fixed for the whole game, are not in it. ``dtype`` (the space's, which
    the env keeps) saves working it out again."""
    grid = lossless_grids(layout, state, horizon)[0]
    out = np.empty((*grid.shape[:2], grid.shape[2] + 1), dtype=state_dtype(layout, horizon) if dtype is None else dtype)
    out[:, :, :-1] = grid
    out[:, :, -1] = state.timestep
    return out
