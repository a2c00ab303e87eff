"""Immutable game state, readable from and writable to Overcooked-AI's state JSON.

Objects carry no position of their own: a held object is where its player is, a placed one is
where the ``objects`` mapping puts it. The JSON adds positions back, as Overcooked-AI writes them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

from overcooked_pz.constants import (
    DIRECTIONS,
    DISH,
    INGREDIENTS,
    MAX_INGREDIENTS,
    OBJECT_NAMES,
    ONION,
    SOUP,
    TOMATO,
    Pos,
)
from overcooked_pz.errors import StateError
from overcooked_pz.recipes import ALL_RECIPES, Recipe

if TYPE_CHECKING:
    from overcooked_pz.layout import Layout


@dataclass(frozen=True, slots=True)
class Item:
    """An onion, a tomato or a dish."""

    name: str


@dataclass(frozen=True, slots=True)
class Soup:
    """A soup in a pot or on a plate. ``cooking_tick`` is -1 while idle (not yet cooking)."""

    ingredients: tuple[str, ...] = ()
    cooking_tick: int = -1
    cook_time: int = -1

    name = SOUP

    @property
    def is_idle(self) -> bool:
        return self.cooking_tick < 0

    @property
    def is_ready(self) -> bool:
        return self.cooking_tick >= 0 and self.cooking_tick >= self.cook_time

    @property
    def is_cooking(self) -> bool:
        return self.cooking_tick >= 0 and self.cooking_tick < self.cook_time

    @property
    def is_full(self) -> bool:
        return self.cooking_tick >= 0 or len(self.ingredients) >= MAX_INGREDIENTS

    @property
    def recipe(self) -> Recipe | None:
        return Recipe(self.ingredients) if self.ingredients else None

    @property
    def cook_time_remaining(self) -> int:
        return max(0, self.cook_time - self.cooking_tick) if not self.is_idle else -1


Obj = Item | Soup
ITEMS: dict[str, Item] = {name: Item(name) for name in INGREDIENTS + (DISH,)}
"""The shared item values of the standard kitchen (equal to any ``Item`` of the same name)."""
ONION_ITEM, TOMATO_ITEM, DISH_ITEM = ITEMS[ONION], ITEMS[TOMATO], ITEMS[DISH]


@dataclass(frozen=True, slots=True)
class PlayerState:
    position: Pos
    orientation: Pos
    held: Obj | None = None


_new = object.__new__
_SET_PLAYER = tuple(PlayerState.__dict__[k].__set__ for k in ("position", "orientation", "held"))


def make_player(position: Pos, orientation: Pos, held: Obj | None = None) -> PlayerState:
    """``PlayerState(position, orientation, held)``, equal in every respect, built through its
    slots instead of the frozen dataclass's guarded ``__init__`` (half the cost: the step builds
    one for every player that moves or interacts)."""
    player = _new(PlayerState)
    set_position, set_orientation, set_held = _SET_PLAYER
    set_position(player, position)
    set_orientation(player, orientation)
    set_held(player, held)
    return player


@dataclass(frozen=True)
class OvercookedState:
    """Everything that changes during a game. Treat ``objects`` as read-only."""

    players: tuple[PlayerState, ...]
    objects: Mapping[Pos, Obj]
    timestep: int = 0
    all_orders: tuple[Recipe, ...] = ALL_RECIPES
    bonus_orders: tuple[Recipe, ...] = ()

    def __hash__(self) -> int:
        return hash((self.players, tuple(sorted(self.objects.items())), self.timestep))

    def __deepcopy__(self, memo: dict[int, Any]) -> OvercookedState:
        """A state is a value (nothing in it changes in place), so a copy of a policy that
        remembers states shares them, as it shares a tuple (its ``objects`` proxy cannot be copied)."""
        return self

    def with_players(self, players: tuple[PlayerState, ...]) -> OvercookedState:
        return replace(self, players=players)

    def next_tick(self, players: tuple[PlayerState, ...], objects: Mapping[Pos, Obj]) -> OvercookedState:
        """The state one tick later with ``players`` and ``objects`` (orders unchanged), equal to
        ``OvercookedState(players, objects, timestep + 1, ...)`` but built without the frozen
        dataclass's five guarded ``setattr`` calls: they were half the cost of a quiet step."""
        state = _new(OvercookedState)
        fields = state.__dict__
        fields["players"] = players
        fields["objects"] = objects
        fields["timestep"] = self.timestep + 1
        fields["all_orders"] = self.all_orders
        fields["bonus_orders"] = self.bonus_orders
        return state

    # ------------------------------------------------------------------ JSON
    def to_dict(self) -> dict[str, Any]:
        """Overcooked-AI's state JSON (``OvercookedState.to_dict``)."""
        return {
            "players": [
                {
                    "position": list(p.position),
                    "orientation": list(p.orientation),
                    "held_object": None if p.held is None else object_to_dict(p.held, p.position),
                }
                for p in self.players
            ],
            "objects": [object_to_dict(obj, pos) for pos, obj in self.objects.items()],
            "bonus_orders": [r.to_dict() for r in self.bonus_orders],
            "all_orders": [r.to_dict() for r in self.all_orders],
            "timestep": self.timestep,
        }

    @classmethod
    def from_dict(
        cls, data: Mapping[str, Any], recipe_time: Any = None, layout: Layout | None = None
    ) -> OvercookedState:
        """Read Overcooked-AI's state JSON; raises :class:`StateError` naming the bad field.

        ``recipe_time`` (a ``Recipe -> int`` callable) fills the cook time of a cooking soup that
        does not carry one (the layout's recipe book when ``layout`` is given). With ``layout`` the
        state is also checked to be possible in that kitchen (:func:`check_state`).
        """
        if layout is not None and recipe_time is None:
            recipe_time = layout.recipe_book.time
        if not isinstance(data, Mapping):
            raise StateError(f"a state is a mapping with players and objects, got {type(data).__name__}")
        try:
            if "players" not in data:
                raise StateError("missing (a list of players)", "players")
            raw_players = _list(data["players"], "players")
            players = tuple(
                _player_from_dict(_mapping(p, f"players[{i}]"), i, recipe_time) for i, p in enumerate(raw_players)
            )
            objects: dict[Pos, Obj] = {}
            for k, o in enumerate(_list(data.get("objects", []), "objects")):
                o = _mapping(o, f"objects[{k}]")
                pos = _pos(o.get("position"), f"objects[{k}].position")
                if pos in objects:
                    raise StateError(f"objects[{k}]: two objects at {pos}")
                objects[pos] = object_from_dict(o, f"objects[{k}]", recipe_time)
            orders = _recipes(data.get("all_orders"), "all_orders") or ALL_RECIPES
            bonus = _recipes(data.get("bonus_orders"), "bonus_orders")
            timestep = _int(data.get("timestep", 0), "timestep")
        except StateError:
            raise
        except (KeyError, TypeError, ValueError, AttributeError, OverflowError) as exc:
            raise StateError(f"malformed state: {type(exc).__name__}: {exc}") from None
        positions = [p.position for p in players]
        if len(set(positions)) != len(positions):
            raise StateError(f"two players share a cell: {positions}")
        state = cls(players, MappingProxyType(objects), timestep, orders, bonus)
        return state if layout is None else check_state(state, layout)


MAX_TICK = 2**31 - 1
"""Timesteps and cook times above this are refused: no game lasts that long, and observations
keep ticks in fixed-size integer arrays."""


def check_state(state: OvercookedState, layout: Layout, horizon: int | None = None) -> OvercookedState:
    """``state`` if it is possible in ``layout``, else :class:`StateError` naming the field.

    The one check of a state against a kitchen, used by ``env.reset(options={"state": ...})``, by
    the batched kitchen's ``set_state``, by frames and replays (through ``from_dict(...,
    layout=...)``): what the rules could never produce would crash or silently wrap later (numpy
    reads ``(-3, 0)`` as a cell from the far edge). With ``horizon``, a game that would already be
    over (``timestep >= horizon``) is refused too, instead of truncating on its first step unseen.
    """
    if not 0 <= state.timestep <= MAX_TICK:
        raise StateError(f"{state.timestep} is not in 0..{MAX_TICK}", "timestep")
    if horizon is not None and state.timestep >= horizon:
        raise StateError(
            f"{state.timestep} is at or past the horizon {horizon} (the game would be over before its first step; "
            "make the environment with a longer horizon)",
            "timestep",
        )
    if len(state.players) != layout.num_players:
        raise StateError(
            f"the state has {len(state.players)}, layout {layout.name} has {layout.num_players}", "players"
        )
    for i, p in enumerate(state.players):
        where = f"players[{i}]"
        if p.position not in layout.floor:
            raise StateError(
                f"{list(p.position)} is not a floor cell ({_where(layout, p.position)})", f"{where}.position"
            )
        if isinstance(p.held, Soup):
            _check_soup(p.held, f"{where}.held_object")
            if not p.held.is_ready:
                raise StateError(
                    f"a player only ever holds a ready soup, this one is {_stage(p.held)}", f"{where}.held_object"
                )
    for k, (pos, obj) in enumerate(state.objects.items()):
        where = f"objects[{k}]"
        in_pot, on_counter = pos in layout.pots, layout.holds_object(pos)
        if not (in_pot or on_counter):
            raise StateError(
                f"{obj.name} at {list(pos)} is not on a counter or pot ({_where(layout, pos)})", f"{where}.position"
            )
        if in_pot and not isinstance(obj, Soup):
            raise StateError(f"a pot holds a soup, not {obj.name!r} (at {list(pos)})", f"{where}.name")
        if isinstance(obj, Soup):
            _check_soup(obj, where)
            if on_counter and not obj.is_ready:
                raise StateError(f"a soup on a counter is a plated, ready soup; this one is {_stage(obj)}", where)
    return state


def _inside(layout: Layout, pos: Pos) -> bool:
    return 0 <= pos[0] < layout.width and 0 <= pos[1] < layout.height


def _where(layout: Layout, pos: Pos) -> str:
    if not _inside(layout, pos):
        return f"outside the {layout.width}x{layout.height} grid"
    return layout.tiles.describe(layout.terrain_at(pos))


def _stage(soup: Soup) -> str:
    if soup.is_idle:
        return "not cooking yet"
    return f"cooking (tick {soup.cooking_tick} of {soup.cook_time})"


def _check_soup(soup: Soup, where: str) -> None:
    if not soup.ingredients:
        raise StateError("a soup with no ingredients (an empty pot holds no object)", f"{where}._ingredients")
    if soup.cooking_tick < -1:
        raise StateError(f"{soup.cooking_tick} (-1 is idle, 0 and up cooking)", f"{where}.cooking_tick")
    if not soup.is_idle and not 0 < soup.cook_time <= MAX_TICK:
        raise StateError(f"{soup.cook_time} is not in 1..{MAX_TICK} (ticks a cooking soup takes)", f"{where}.cook_time")
    if soup.cooking_tick > soup.cook_time:
        raise StateError(
            f"{soup.cooking_tick} is past the cook time {soup.cook_time} (a soup stops counting when ready)",
            f"{where}.cooking_tick",
        )


def _list(value: Any, where: str) -> list[Any]:
    if not isinstance(value, list | tuple):
        raise StateError(f"expected a list, got {value!r:.60}", where)
    return list(value)


def _mapping(value: Any, where: str) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise StateError(f"expected a mapping, got {value!r:.60}", where)
    return value


def _recipes(value: Any, where: str) -> tuple[Recipe, ...]:
    out = []
    for k, raw in enumerate(_list(value or [], where)):
        try:
            out.append(Recipe.from_dict(_mapping(raw, f"{where}[{k}]")))
        except StateError:
            raise
        except (KeyError, TypeError, ValueError) as exc:
            raise StateError(f"not a recipe ({exc})", f"{where}[{k}]") from None
    return tuple(out)


def _int(value: Any, where: str) -> int:
    """An integer field (a whole float such as ``3.0`` too); infinity, NaN and text are refused
    naming the field, not with ``int()``'s OverflowError."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise StateError(f"expected an integer, got {value!r}", where)
    if isinstance(value, float) and not (value.is_integer() and abs(value) <= MAX_TICK):
        raise StateError(f"expected an integer, got {value!r}", where)
    return int(value)


def _pos(value: Any, where: str) -> Pos:
    if (
        not isinstance(value, (list, tuple))
        or len(value) != 2
        or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)
    ):
        raise StateError(f"{where}: expected [x, y] integers, got {value!r}")
    return (int(value[0]), int(value[1]))


def _player_from_dict(data: Mapping[str, Any], index: int, recipe_time: Any) -> PlayerState:
    where = f"players[{index}]"
    pos = _pos(data.get("position"), f"{where}.position")
    orientation = _pos(data.get("orientation"), f"{where}.orientation")
    if orientation not in DIRECTIONS:
        raise StateError(f"{where}.orientation: {list(orientation)} is not one of {[list(d) for d in DIRECTIONS]}")
    held = data.get("held_object")
    obj = (
        None
        if held is None
        else object_from_dict(_mapping(held, f"{where}.held_object"), f"{where}.held_object", recipe_time)
    )
    return PlayerState(pos, orientation, obj)


def object_from_dict(data: Mapping[str, Any], where: str = "object", recipe_time: Any = None) -> Obj:
    name = data.get("name")
    if name not in OBJECT_NAMES:
        raise StateError(f"{where}.name: unknown object {name!r} (known: {', '.join(OBJECT_NAMES)})")
    if name != SOUP:
        return ITEMS[name]
    if "state" in data:  # legacy soup representation: [ingredient, count, cook time]
        legacy = _list(data["state"], f"{where}.state")
        ingredient, count, time = legacy if len(legacy) == 3 else (None, 0, 0)
        if ingredient not in INGREDIENTS or isinstance(count, bool) or count not in range(1, MAX_INGREDIENTS + 1):
            raise StateError(
                f"{where}.state: expected [ingredient, 1..{MAX_INGREDIENTS}, cook time], got {data['state']!r}"
            )
        tick = -1 if time == 0 else _int(time, f"{where}.state")
        return Soup((ingredient,) * int(count), tick, 20 if tick >= 0 else -1)
    raw = _list(data.get("_ingredients", []), f"{where}._ingredients")
    ingredients = tuple(i.get("name") if isinstance(i, Mapping) else i for i in raw)
    for i in ingredients:
        if not isinstance(i, str) or i not in INGREDIENTS:
            raise StateError(f"{where}._ingredients: unknown ingredient {i!r:.40} (known: {', '.join(INGREDIENTS)})")
    if len(ingredients) > MAX_INGREDIENTS:
        raise StateError(f"{where}._ingredients: more than {MAX_INGREDIENTS} ingredients")
    tick = _int(data.get("cooking_tick", data.get("_cooking_tick", -1)), f"{where}.cooking_tick")
    cook_time = _int(data.get("cook_time", -1) or -1, f"{where}.cook_time")
    if tick >= 0 and cook_time < 0:
        if not ingredients:
            raise StateError(f"{where}: a cooking soup without ingredients")
        cook_time = recipe_time(Recipe(ingredients)) if recipe_time else 20
    return Soup(ingredients, tick, cook_time if tick >= 0 else -1)


def object_to_dict(obj: Obj, pos: Pos) -> dict[str, Any]:
    if isinstance(obj, Item):
        return {"name": obj.name, "position": list(pos)}
    return {
        "name": SOUP,
        "position": list(pos),
        "_ingredients": [{"name": i, "position": list(pos)} for i in obj.ingredients],
        "cooking_tick": obj.cooking_tick,
        "is_cooking": obj.is_cooking,
        "is_ready": obj.is_ready,
        "is_idle": obj.is_idle,
        "cook_time": -1 if obj.is_idle else obj.cook_time,
        "_cooking_tick": obj.cooking_tick,
    }
