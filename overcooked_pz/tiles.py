"""The tile table: what each terrain symbol does and how it is drawn (MiniGrid's idea).

One :class:`Tile` per symbol says what it dispenses, which objects a player can hand it, whether an
object can lie on it, whether players walk on it, and its colours. The rules, the renderers, the
layout reader, the text view and the task model read this table instead of branching on symbols,
so a new tile or ingredient is one entry here (and its name in :mod:`overcooked_pz.constants`).

A :class:`TileSet` is a frozen value carried by each :class:`~overcooked_pz.layout.Layout`
(:data:`STANDARD_TILES` unless a layout brings its own, e.g. a test kitchen with a third
ingredient built by :meth:`TileSet.with_ingredient`), so nothing global is ever changed.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace
from functools import cached_property
from types import MappingProxyType

from overcooked_pz.constants import (
    COUNTER,
    DISH,
    DISH_DISPENSER,
    FLOOR,
    OBJECT_NAMES,
    ONION,
    ONION_DISPENSER,
    POT,
    SERVING,
    SOUP,
    TOMATO,
    TOMATO_DISPENSER,
)

Colour = tuple[int, int, int]


@dataclass(frozen=True)
class Tile:
    """One terrain symbol's behaviour and look."""

    symbol: str
    name: str
    dispenses: str | None = None
    """The item an empty-handed interact takes from it (dispensers only)."""
    accepts: frozenset[str] = frozenset()
    """Names of the held objects an interact can put into or onto it."""
    holds_object: bool = False
    """Whether an object can lie on it (counters: drop and pick up again)."""
    walkable: bool = False
    colour: str = "floor"
    """The palette name of the cell's base colour in the drawn frame (see ``render.DEFAULT_COLORS``)."""
    legend: str = ""
    """Plural heading of the text view's feature list ("" for floor and counters)."""


@dataclass(frozen=True)
class Ingredient:
    """An ingredient: its dispenser symbol, its letter on a counter, its drawn colours (body,
    outline, dispenser box; the palette names are ``name``, ``name_dark``, ``name_box``)."""

    name: str
    dispenser: str
    colour: Colour
    dark: Colour
    box: Colour
    shape: str = "plain"
    """How the frame draws it: ``tip`` (a bulb with a tip), ``leaf`` (a green leaf), ``plain``."""
    letter: str = ""

    @property
    def mark(self) -> str:
        """The one letter that stands for it on a counter in the text grids."""
        return self.letter or self.name[0]

    @property
    def palette(self) -> dict[str, Colour]:
        return {self.name: self.colour, f"{self.name}_dark": self.dark, f"{self.name}_box": self.box}


@dataclass(frozen=True)
class TileSet:
    """Tiles by symbol plus the ingredients, in Overcooked-AI's order (the lossless encoding's)."""

    tiles: Mapping[str, Tile]
    ingredients: tuple[Ingredient, ...]

    def __getitem__(self, symbol: str) -> Tile:
        return self.tiles[symbol]

    def __contains__(self, symbol: object) -> bool:
        return symbol in self.tiles

    @cached_property
    def ingredient_names(self) -> tuple[str, ...]:
        return tuple(i.name for i in self.ingredients)

    @cached_property
    def dispenser_of(self) -> Mapping[str, str]:
        """Item name -> the symbol of the dispenser that hands it out."""
        return MappingProxyType({t.dispenses: s for s, t in self.tiles.items() if t.dispenses is not None})

    @cached_property
    def ingredient_dispensers(self) -> tuple[str, ...]:
        return tuple(self.dispenser_of[i] for i in self.ingredient_names)

    @cached_property
    def letters(self) -> Mapping[str, str]:
        """Object name -> its letter on a counter in the text grids (o onion, t tomato, d dish, s soup)."""
        return MappingProxyType({**{i.name: i.mark for i in self.ingredients}, DISH: "d", SOUP: "s"})

    @cached_property
    def palette(self) -> Mapping[str, Colour]:
        """The ingredients' named colours (see :attr:`Ingredient.palette`)."""
        out: dict[str, Colour] = {}
        for i in self.ingredients:
            out.update(i.palette)
        return MappingProxyType(out)

    def describe(self, symbol: str) -> str:
        """The tile's name, e.g. ``onion dispenser``."""
        return self.tiles[symbol].name

    def ingredient(self, name: str) -> Ingredient:
        return next(i for i in self.ingredients if i.name == name)

    def with_ingredient(self, ingredient: Ingredient) -> TileSet:
        """A new table with one more ingredient and its dispenser (this one is unchanged)."""
        if ingredient.dispenser in self.tiles:
            raise ValueError(f"symbol {ingredient.dispenser!r} is already the {self.tiles[ingredient.dispenser].name}")
        ingredients = self.ingredients + (ingredient,)
        names = tuple(i.name for i in ingredients)
        tiles: dict[str, Tile] = {}
        for symbol, tile in self.tiles.items():  # the new dispenser goes after the other ingredients'
            if symbol == self.ingredient_dispensers[-1]:
                tiles[symbol] = tile
                tiles[ingredient.dispenser] = _dispenser(ingredient)
            elif symbol == POT:
                tiles[symbol] = replace(tile, accepts=frozenset(names + (DISH,)))
            elif tile.holds_object:
                tiles[symbol] = replace(tile, accepts=frozenset(names + (DISH, SOUP)))
            else:
                tiles[symbol] = tile
        return TileSet(MappingProxyType(tiles), ingredients)


def _dispenser(ingredient: Ingredient) -> Tile:
    name = ingredient.name
    return Tile(
        ingredient.dispenser,
        f"{name} dispenser",
        dispenses=name,
        colour=f"{name}_box",
        legend=f"{name.capitalize()} dispensers",
    )


STANDARD_INGREDIENTS: tuple[Ingredient, ...] = (
    Ingredient(ONION, ONION_DISPENSER, (226, 170, 52), (160, 112, 24), (246, 222, 160), shape="tip"),
    Ingredient(TOMATO, TOMATO_DISPENSER, (214, 48, 38), (140, 24, 18), (240, 176, 168), shape="leaf"),
)
"""Overcooked-AI's two ingredients, in its order."""


def _standard() -> TileSet:
    names = tuple(i.name for i in STANDARD_INGREDIENTS)
    tiles = [
        Tile(FLOOR, "floor", walkable=True, colour="floor"),
        Tile(COUNTER, "counter", accepts=frozenset(OBJECT_NAMES), holds_object=True, colour="counter"),
        *(_dispenser(i) for i in STANDARD_INGREDIENTS),
        Tile(DISH_DISPENSER, "dish dispenser", dispenses=DISH, colour="dish_box", legend="Dish dispensers"),
        Tile(POT, "pot", accepts=frozenset(names + (DISH,)), colour="pot", legend="Pots"),
        Tile(SERVING, "serving cell", accepts=frozenset({SOUP}), colour="serving", legend="Serving cells"),
    ]
    return TileSet(MappingProxyType({t.symbol: t for t in tiles}), STANDARD_INGREDIENTS)


STANDARD_TILES: TileSet = _standard()
"""Overcooked-AI's seven tiles: floor, counter, onion/tomato/dish dispensers, pot, serving cell."""
