"""The 2019 human games' schema (Carroll et al. 2019, shipped with ``overcooked-ai`` 1.1.0) read
into ours: states, joint actions and rewards, checked by replaying every game.

No pandas here: :mod:`overcooked_pz.human_data.importer` turns the package's DataFrames into
plain row dicts once; this module only reads those rows. The 2019 schema, and what becomes of it:

- ``state`` / ``next_state``: Python-literal strings (read with :func:`ast.literal_eval`, never
  ``eval``); ``objects`` is a dict keyed ``"x,y"``; a soup is ``{"state": [ingredient, count,
  ticks]}``, ``ticks`` 0 while fewer than 3 ingredients wait and counting from 1 once the third
  is in, on past ready (up to 239 in the data). Ours: an idle soup below 3 ingredients, or a
  cooking soup whose tick stops at the cook time (20): past ready is ready, the rules never
  read further. ``order_list: ['onion']`` is the layout's one 3-onion order; ``pot_explosion``
  is always false.
- ``joint_action``: ``[dx, dy]`` per player (``[0, 0]`` stay) or ``'INTERACT'``.
- ``reward``: a quarter of ours (5 a soup); ``reward * 4`` is the kitchen's sparse reward.
- Layout names: ``random0`` is ``forced_coordination``, ``random3`` is
  ``counter_circuit_o_1order``; random3's recorded starts ((6, 3), (1, 3)) differ from the
  shipped file's, so a game starts from its recorded first state, never the layout's.
"""

from __future__ import annotations

import ast
from collections.abc import Mapping, Sequence
from types import MappingProxyType
from typing import Any

from overcooked_pz.constants import DIRECTION_ACTION, INGREDIENTS, MAX_INGREDIENTS, SOUP
from overcooked_pz.errors import UserError
from overcooked_pz.human_data.format import HumanGame, first_mismatch, state_json
from overcooked_pz.layout import Layout, load_layout
from overcooked_pz.state import ITEMS, OvercookedState, PlayerState, Soup, check_state

LAYOUT_NAMES: dict[str, str] = {
    "cramped_room": "cramped_room",
    "asymmetric_advantages": "asymmetric_advantages",
    "coordination_ring": "coordination_ring",
    "random0": "forced_coordination",
    "random3": "counter_circuit_o_1order",
}
"""The 2019 layout names and the shipped layouts they are (grids equal up to the start digits)."""

REWARD_SCALE = 4
"""The 2019 ``reward`` column is a quarter of the kitchen's sparse reward (5 a soup, not 20)."""

MAX_LITERAL_CHARS = 20_000
"""A 2019 state string is about 200-700 characters; anything far longer is not one."""

ROW_FIELDS = ("cur_gameloop", "state", "next_state", "joint_action", "reward", "time_elapsed")
"""The columns of a 2019 row the conversion reads, besides the game's identifying ones."""


class ConversionError(UserError):
    """A 2019 row or game that the conversion cannot read or does not reproduce."""


def literal(text: Any, where: str) -> Any:
    """A 2019 Python-literal string as a value (``ast.literal_eval``: data only, no code)."""
    if not isinstance(text, str) or len(text) > MAX_LITERAL_CHARS:
        raise ConversionError(f"{where}: expected a Python-literal string, got {str(text)[:60]!r}")
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError, MemoryError, RecursionError) as exc:
        raise ConversionError(f"{where}: not a Python literal ({type(exc).__name__})") from None


def action_index(raw: Any, where: str) -> int:
    """One 2019 action (``[dx, dy]``, ``[0, 0]`` for stay, or ``'INTERACT'``) as our index."""
    if raw == "INTERACT":
        return 5
    if isinstance(raw, list | tuple) and len(raw) == 2 and tuple(raw) == (0, 0):
        return 4
    if isinstance(raw, list | tuple) and len(raw) == 2 and tuple(raw) in DIRECTION_ACTION:
        return DIRECTION_ACTION[tuple(raw)]
    raise ConversionError(f"{where}: unknown 2019 action {raw!r:.40}")


def joint_action(text: Any, where: str) -> tuple[int, int]:
    raw = literal(text, where)
    if not isinstance(raw, list | tuple) or len(raw) != 2:
        raise ConversionError(f"{where}: expected two actions, got {raw!r:.60}")
    return action_index(raw[0], f"{where}[0]"), action_index(raw[1], f"{where}[1]")


def _object(raw: Any, layout: Layout, where: str) -> Any:
    if not isinstance(raw, Mapping) or raw.get("name") not in ("onion", "tomato", "dish", SOUP):
        raise ConversionError(f"{where}: not a 2019 object: {raw!r:.60}")
    if raw["name"] != SOUP:
        return ITEMS[raw["name"]]
    legacy = raw.get("state")
    if not (isinstance(legacy, list | tuple) and len(legacy) == 3):
        raise ConversionError(f"{where}.state: expected [ingredient, count, ticks], got {legacy!r:.60}")
    ingredient, count, ticks = legacy
    if ingredient not in INGREDIENTS or count not in range(1, MAX_INGREDIENTS + 1) or not isinstance(ticks, int):
        raise ConversionError(f"{where}.state: expected [ingredient, 1..3, ticks], got {legacy!r:.60}")
    ingredients = (ingredient,) * count
    if count < MAX_INGREDIENTS:
        if ticks != 0:
            raise ConversionError(f"{where}.state: {count} ingredients cannot cook (ticks {ticks})")
        return Soup(ingredients)
    cook_time = layout.recipe_book.time(Soup(ingredients).recipe)
    if ticks < 1:
        return Soup(ingredients)  # full and idle: the rules start it on the next step
    return Soup(ingredients, min(ticks, cook_time), cook_time)


def _position(raw: Any, where: str) -> tuple[int, int]:
    if not (isinstance(raw, list | tuple) and len(raw) == 2 and all(isinstance(v, int) for v in raw)):
        raise ConversionError(f"{where}: expected [x, y], got {raw!r:.40}")
    return int(raw[0]), int(raw[1])


def state_from_2019(raw: Any, layout: Layout, timestep: int, where: str) -> OvercookedState:
    """A 2019 state dict (already a Python value) as our state at ``timestep`` in ``layout``,
    checked to be possible there."""
    if not isinstance(raw, Mapping) or not isinstance(raw.get("players"), list):
        raise ConversionError(f"{where}: not a 2019 state (no players list)")
    players = []
    for i, p in enumerate(raw["players"]):
        w = f"{where}.players[{i}]"
        if not isinstance(p, Mapping):
            raise ConversionError(f"{w}: not a player: {p!r:.60}")
        held = p.get("held_object")
        players.append(
            PlayerState(
                _position(p.get("position"), f"{w}.position"),
                _position(p.get("orientation"), f"{w}.orientation"),
                None if held is None else _object(held, layout, f"{w}.held_object"),
            )
        )
    objects_raw = raw.get("objects", {})
    if not isinstance(objects_raw, Mapping):
        raise ConversionError(f"{where}.objects: expected a dict keyed 'x,y', got {type(objects_raw).__name__}")
    objects = {}
    for key, obj in objects_raw.items():
        w = f"{where}.objects[{key!r}]"
        pos = _position(obj.get("position") if isinstance(obj, Mapping) else None, f"{w}.position")
        if key != f"{pos[0]},{pos[1]}":
            raise ConversionError(f"{w}: key and position {list(pos)} disagree")
        objects[pos] = _object(obj, layout, w)
    orders = raw.get("order_list")
    if orders not in (None, ["onion"]):
        raise ConversionError(f"{where}.order_list: only ['onion'] (the 3-onion order) is known, got {orders!r:.60}")
    state = OvercookedState(tuple(players), MappingProxyType(objects), timestep, layout.orders, layout.bonus_orders)
    try:
        return check_state(state, layout)
    except UserError as exc:
        raise ConversionError(f"{where}: {exc}") from None


def layout_for(source_name: Any, grid: Any, where: str) -> Layout:
    """Our layout for a 2019 layout name, refused unless the recorded grid is the same kitchen
    (start digits aside: random3's differ)."""
    name = LAYOUT_NAMES.get(source_name) if isinstance(source_name, str) else None
    if name is None:
        raise ConversionError(f"{where}: unknown 2019 layout {source_name!r:.40} (known: {', '.join(LAYOUT_NAMES)})")
    layout = load_layout(name)
    rows = literal(grid, f"{where}.layout") if isinstance(grid, str) else grid
    if rows is not None:
        recorded = tuple("".join(" " if c.isdigit() else c for c in row) for row in rows)
        if recorded != tuple(layout.terrain):
            raise ConversionError(f"{where}.layout: the recorded grid {list(rows)} is not {name}'s")
    return layout


def convert_game(rows: Sequence[Mapping[str, Any]], split: str, where: str) -> HumanGame:
    """One game's 2019 rows (any order) as our game (see :mod:`overcooked_pz.human_data.format`).

    Every row's state is converted and chained (``next_state`` of tick t is ``state`` of t+1),
    then the whole game is replayed with ``old_dynamics=True`` from its first state: a game the
    kitchen does not reproduce, tick for tick and reward for reward, is refused."""
    if not rows:
        raise ConversionError(f"{where}: no rows")
    rows = sorted(rows, key=lambda r: r["cur_gameloop"])
    head = rows[0]
    layout = layout_for(head.get("layout_name"), head.get("layout"), where)
    ticks = [int(r["cur_gameloop"]) for r in rows]
    if ticks != list(range(len(rows))):
        gap = next(t for k, t in enumerate(ticks) if t != k)
        raise ConversionError(f"{where}: ticks are not 0..{len(rows) - 1} (tick {gap} out of place)")
    states, actions, rewards, seconds = [], [], [], []
    for t, r in enumerate(rows):
        w = f"{where}: tick {t}"
        states.append(state_from_2019(literal(r["state"], f"{w}.state"), layout, t, f"{w}.state"))
        if t > 0 and r["state"] != rows[t - 1]["next_state"]:
            raise ConversionError(f"{w}: state is not the previous tick's next_state")
        actions.append(joint_action(r["joint_action"], f"{w}.joint_action"))
        reward = float(r["reward"]) * REWARD_SCALE
        if not reward.is_integer():
            raise ConversionError(f"{w}.reward: {r['reward']!r} is not a whole multiple of 1/{REWARD_SCALE}")
        rewards.append(int(reward))
        seconds.append(round(float(r["time_elapsed"]), 3))
    last = rows[-1]
    end = f"{where}: tick {len(rows) - 1}.next_state"
    states.append(state_from_2019(literal(last["next_state"], end), layout, len(rows), end))
    game = HumanGame(
        game_id=f"{split}/{head['layout_name']}/{head['run']}/w{int(head['workerid_num'])}",
        layout=layout.name,
        source_layout=str(head["layout_name"]),
        split=split,
        run=str(head["run"]),
        worker=int(head["workerid_num"]),
        round=int(head["round_num"]),
        actions=tuple(actions),
        rewards=tuple(rewards),
        seconds=tuple(seconds),
        state_dicts=tuple(state_json(s) for s in states),
    )
    if game.states != tuple(states):  # what the file keeps reads back as what was converted
        raise ConversionError(f"{where}: a converted state does not read back (a bug in state_json)")
    mismatch = first_mismatch(game)
    if mismatch:
        raise ConversionError(f"{where}: the kitchen does not reproduce the game (old dynamics): {mismatch}")
    return game
