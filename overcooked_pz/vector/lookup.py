"""A layout as lookup tables for the batched kitchen: cell codes, moves, facings and soup codes.

Cells are numbered ``x * height + y`` so that a ``(cells, channels)`` block reshapes to the
lossless encoding's ``(width, height, channels)``. A soup's contents are one small integer,
``length * 8 + bits`` (bit k set: the k-th ingredient put in was a tomato), which keeps the order
ingredients went in (the scalar :class:`~overcooked_pz.state.Soup` keeps it too) and lets values,
cook times and "add an onion" be table look-ups. Nothing here is a rule: the tables only answer
what :mod:`overcooked_pz.recipes` and :mod:`overcooked_pz.layout` already say.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from overcooked_pz.constants import (
    COUNTER,
    DIRECTIONS,
    DISH_DISPENSER,
    INGREDIENTS,
    MAX_INGREDIENTS,
    ONION_DISPENSER,
    POT,
    SERVING,
    TOMATO_DISPENSER,
    Pos,
)
from overcooked_pz.layout import Layout
from overcooked_pz.recipes import Recipe
from overcooked_pz.rules import initial_state

# Object codes of the batched arrays (0: nothing).
NOTHING, ONION_CODE, TOMATO_CODE, DISH_CODE, SOUP_CODE = range(5)
OBJECT_CODES = {"onion": ONION_CODE, "tomato": TOMATO_CODE, "dish": DISH_CODE, "soup": SOUP_CODE}
ITEM_NAMES = {ONION_CODE: "onion", TOMATO_CODE: "tomato", DISH_CODE: "dish"}

# Terrain codes.
T_FLOOR, T_COUNTER, T_ONION, T_TOMATO, T_POT, T_DISH, T_SERVING = range(7)
TERRAIN_CODES = {
    " ": T_FLOOR,
    COUNTER: T_COUNTER,
    ONION_DISPENSER: T_ONION,
    TOMATO_DISPENSER: T_TOMATO,
    POT: T_POT,
    DISH_DISPENSER: T_DISH,
    SERVING: T_SERVING,
}
NUM_SOUP_CODES = (MAX_INGREDIENTS + 1) * 8


def soup_code(ingredients: tuple[str, ...]) -> int:
    """The code of a soup holding ``ingredients`` in the order they were put in."""
    bits = sum(1 << k for k, name in enumerate(ingredients) if name == INGREDIENTS[1])
    return len(ingredients) * 8 + bits


def soup_ingredients(code: int) -> tuple[str, ...]:
    """The inverse of :func:`soup_code`."""
    length, bits = divmod(int(code), 8)
    return tuple(INGREDIENTS[(bits >> k) & 1] for k in range(length))


@dataclass(frozen=True, eq=False)
class LayoutTables:
    """Everything the batched step looks up, built once per (layout, dynamics)."""

    layout: Layout

    @property
    def width(self) -> int:
        return self.layout.width

    @property
    def height(self) -> int:
        return self.layout.height

    @property
    def num_cells(self) -> int:
        return self.layout.width * self.layout.height

    @property
    def num_players(self) -> int:
        return self.layout.num_players

    def cell(self, pos: Pos) -> int:
        return pos[0] * self.layout.height + pos[1]

    def pos(self, cell: int) -> Pos:
        return divmod(cell, self.layout.height)

    @cached_property
    def terrain(self) -> np.ndarray:
        out = np.zeros(self.num_cells, dtype=np.int8)
        for pos, symbol in self.layout.terrain_by_pos.items():
            out[self.cell(pos)] = TERRAIN_CODES[symbol]
        return out

    @cached_property
    def is_floor(self) -> np.ndarray:
        return self.terrain == T_FLOOR

    @cached_property
    def pots(self) -> np.ndarray:
        """Cell of every pot, in the layout's pot order (the vector observation's order)."""
        return np.array([self.cell(p) for p in self.layout.pots], dtype=np.intp)

    @cached_property
    def is_pot(self) -> np.ndarray:
        return self.terrain == T_POT

    @cached_property
    def move(self) -> np.ndarray:
        """``[cell, action] -> cell`` for all six actions: :attr:`Layout.action_moves` for the
        four directions on floor cells, the cell itself otherwise (stay, interact, blocked)."""
        table = np.repeat(np.arange(self.num_cells, dtype=np.intp)[:, None], 6, axis=1)
        for (pos, action), target in self.layout.action_moves.items():
            table[self.cell(pos), action] = self.cell(target)
        return table

    @cached_property
    def front(self) -> np.ndarray:
        """``[cell, facing] -> the cell faced`` (clipped to the grid; players stand inside it)."""
        table = np.zeros((self.num_cells, len(DIRECTIONS)), dtype=np.intp)
        for c in range(self.num_cells):
            x, y = self.pos(c)
            for d, (dx, dy) in enumerate(DIRECTIONS):
                nx = min(max(x + dx, 0), self.width - 1)
                ny = min(max(y + dy, 0), self.height - 1)
                table[c, d] = nx * self.height + ny
        return table

    @cached_property
    def start(self):
        """The layout's initial :class:`~overcooked_pz.state.OvercookedState`."""
        return initial_state(self.layout)

    # ------------------------------------------------------------------ soups
    @cached_property
    def soup_length(self) -> np.ndarray:
        return np.array([c // 8 for c in range(NUM_SOUP_CODES)], dtype=np.int8)

    @cached_property
    def soup_onions(self) -> np.ndarray:
        return np.array([soup_ingredients(c).count(INGREDIENTS[0]) for c in range(NUM_SOUP_CODES)], dtype=np.int8)

    @cached_property
    def soup_tomatoes(self) -> np.ndarray:
        return np.array([soup_ingredients(c).count(INGREDIENTS[1]) for c in range(NUM_SOUP_CODES)], dtype=np.int8)

    @cached_property
    def soup_time(self) -> np.ndarray:
        """Cook time of each soup code (the recipe book's; 0 for the empty soup)."""
        book = self.layout.recipe_book
        return np.array(
            [book.time(Recipe(ing)) if (ing := soup_ingredients(c)) else 0 for c in range(NUM_SOUP_CODES)],
            dtype=np.int32,
        )

    @cached_property
    def soup_value(self) -> np.ndarray:
        """What delivering each soup code pays under the starting orders."""
        book, start = self.layout.recipe_book, self.start
        return np.array(
            [
                book.order_value(Recipe(ing), start.all_orders, start.bonus_orders)
                if (ing := soup_ingredients(c))
                else 0
                for c in range(NUM_SOUP_CODES)
            ],
            dtype=np.float32,
        )

    @cached_property
    def soup_add(self) -> np.ndarray:
        """``[code, ingredient code - 1] -> code`` after putting one more in (codes of full soups
        map to themselves; the step never adds to those)."""
        table = np.zeros((NUM_SOUP_CODES, 2), dtype=np.int8)
        for c in range(NUM_SOUP_CODES):
            ing = soup_ingredients(c)
            for k, name in enumerate(INGREDIENTS):
                table[c, k] = soup_code(ing + (name,)) if len(ing) < MAX_INGREDIENTS else c
        return table

    @cached_property
    def shaping(self) -> tuple[float, float, float]:
        """Placement in pot, useful dish pickup, soup pickup."""
        s = self.layout.shaping
        return (float(s["PLACEMENT_IN_POT_REW"]), float(s["DISH_PICKUP_REWARD"]), float(s["SOUP_PICKUP_REWARD"]))
