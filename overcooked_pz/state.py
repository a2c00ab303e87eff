"""Immutable game state, readable from and writable to Overcooked-AI's state JSON.

Objects carry no position of their own: a held object is where its player is, a placed one is
where the ``objects`` mapping puts it. The JSON adds positions back, as Overcooked-AI writes them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace
from types import MappingProxyType
from typing import Any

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
from overcooked_pz.errors import UserError
from overcooked_pz.recipes import ALL_RECIPES, Recipe


class StateError(UserError):
    """A state dictionary that does not describe a valid kitchen state."""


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

    def with_players(self, players: tuple[PlayerState, ...]) -> OvercookedState:
        return replace(self, players=players)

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
    def from_dict(cls, data: Mapping[str, Any], recipe_time: Any = None) -> OvercookedState:
        """Read Overcooked-AI's state JSON; raises :class:`StateError` naming the bad field.

        ``recipe_time`` (a ``Recipe -> int`` callable) fills the cook time of a cooking soup that
        does not carry one.
        """
        try:
            players = tuple(_player_from_dict(p, i, recipe_time) for i, p in enumerate(data["players"]))
            objects: dict[Pos, Obj] = {}
            for k, o in enumerate(data.get("objects", [])):
                pos = _pos(o.get("position"), f"objects[{k}].position")
                if pos in objects:
                    raise StateError(f"objects[{k}]: two objects at {pos}")
                objects[pos] = object_from_dict(o, f"objects[{k}]", recipe_time)
            orders = tuple(Recipe.from_dict(r) for r in data.get("all_orders") or []) or ALL_RECIPES
            bonus = tuple(Recipe.from_dict(r) for r in data.get("bonus_orders") or [])
            timestep = int(data.get("timestep", 0))
        except StateError:
            raise
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise StateError(f"malformed state: {type(exc).__name__}: {exc}") from None
        positions = [p.position for p in players]
        if len(set(positions)) != len(positions):
            raise StateError(f"two players share a cell: {positions}")
        return cls(players, MappingProxyType(objects), timestep, orders, bonus)


def _pos(value: Any, where: str) -> Pos:
    if not isinstance(value, (list, tuple)) or len(value) != 2 or not all(isinstance(v, int) for v in value):
        raise StateError(f"{where}: expected [x, y] integers, got {value!r}")
    return (int(value[0]), int(value[1]))


def _player_from_dict(data: Mapping[str, Any], index: int, recipe_time: Any) -> PlayerState:
    where = f"players[{index}]"
    pos = _pos(data.get("position"), f"{where}.position")
    orientation = _pos(data.get("orientation"), f"{where}.orientation")
    if orientation not in DIRECTIONS:
        raise StateError(f"{where}.orientation: {list(orientation)} is not one of {[list(d) for d in DIRECTIONS]}")
    held = data.get("held_object")
    obj = None if held is None else object_from_dict(held, f"{where}.held_object", recipe_time)
    return PlayerState(pos, orientation, obj)


def object_from_dict(data: Mapping[str, Any], where: str = "object", recipe_time: Any = None) -> Obj:
    name = data.get("name")
    if name not in OBJECT_NAMES:
        raise StateError(f"{where}.name: unknown object {name!r} (known: {', '.join(OBJECT_NAMES)})")
    if name != SOUP:
        return ITEMS[name]
    if "state" in data:  # legacy soup representation: [ingredient, count, cook time]
        ingredient, count, time = data["state"]
        tick = -1 if time == 0 else int(time)
        return Soup((ingredient,) * int(count), tick, 20 if tick >= 0 else -1)
    ingredients = tuple(i["name"] if isinstance(i, Mapping) else i for i in data.get("_ingredients", []))
    for i in ingredients:
        if i not in INGREDIENTS:
            raise StateError(f"{where}._ingredients: unknown ingredient {i!r}")
    if len(ingredients) > MAX_INGREDIENTS:
        raise StateError(f"{where}._ingredients: more than {MAX_INGREDIENTS} ingredients")
    tick = int(data.get("cooking_tick", data.get("_cooking_tick", -1)))
    cook_time = int(data.get("cook_time", -1) or -1)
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
