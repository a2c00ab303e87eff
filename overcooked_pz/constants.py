"""Name-to-index tables and fixed numbers of the Overcooked-AI kitchen, in one place.

Everything here mirrors Overcooked-AI (see ``OVERCOOKED_AI_FACTS.md`` in the shared reference);
a new tile or ingredient gets its symbol or name here and its behaviour and look in the tile table
(:mod:`overcooked_pz.tiles`), nowhere else.
"""

from __future__ import annotations

from typing import Final

Pos = tuple[int, int]
"""A grid cell ``(x, y)``: x is the column, y the row, y grows downward."""

NORTH: Final[Pos] = (0, -1)
SOUTH: Final[Pos] = (0, 1)
EAST: Final[Pos] = (1, 0)
WEST: Final[Pos] = (-1, 0)
DIRECTIONS: Final[tuple[Pos, ...]] = (NORTH, SOUTH, EAST, WEST)
"""The four facings, in Overcooked-AI's index order (used by the lossless encoding)."""

ACTION_NORTH, ACTION_SOUTH, ACTION_EAST, ACTION_WEST, ACTION_STAY, ACTION_INTERACT = range(6)
NUM_ACTIONS: Final[int] = 6
ACTION_NAMES: Final[tuple[str, ...]] = ("north", "south", "east", "west", "stay", "interact")
ACTION_DIRECTION: Final[dict[int, Pos]] = {
    ACTION_NORTH: NORTH,
    ACTION_SOUTH: SOUTH,
    ACTION_EAST: EAST,
    ACTION_WEST: WEST,
}
DIRECTION_ACTION: Final[dict[Pos, int]] = {d: a for a, d in ACTION_DIRECTION.items()}

# Terrain symbols of the layout grid.
FLOOR, COUNTER, ONION_DISPENSER, TOMATO_DISPENSER = " ", "X", "O", "T"
POT, DISH_DISPENSER, SERVING = "P", "D", "S"

ONION, TOMATO, DISH, SOUP = "onion", "tomato", "dish", "soup"
INGREDIENTS: Final[tuple[str, ...]] = (ONION, TOMATO)
"""Ingredients in Overcooked-AI's order; recipes sort theirs alphabetically."""
OBJECT_NAMES: Final[tuple[str, ...]] = (ONION, TOMATO, DISH, SOUP)
MAX_INGREDIENTS: Final[int] = 3

DEFAULT_COOK_TIME: Final[int] = 20
DEFAULT_RECIPE_VALUE: Final[int] = 20
DEFAULT_ORDER_BONUS: Final[float] = 2
URGENCY_STEPS: Final[int] = 40
"""The lossless encoding's urgency layer lights up in the last this-many steps."""

DEFAULT_SHAPING: Final[dict[str, float]] = {
    "PLACEMENT_IN_POT_REW": 3,
    "DISH_PICKUP_REWARD": 3,
    "SOUP_PICKUP_REWARD": 5,
    "DISH_DISP_DISTANCE_REW": 0,
    "POT_DISTANCE_REW": 0,
    "SOUP_DISTANCE_REW": 0,
}

EVENT_TYPES: Final[tuple[str, ...]] = (
    "tomato_pickup",
    "useful_tomato_pickup",
    "tomato_drop",
    "useful_tomato_drop",
    "potting_tomato",
    "onion_pickup",
    "useful_onion_pickup",
    "onion_drop",
    "useful_onion_drop",
    "potting_onion",
    "dish_pickup",
    "useful_dish_pickup",
    "dish_drop",
    "useful_dish_drop",
    "soup_pickup",
    "soup_delivery",
    "soup_drop",
    "optimal_onion_potting",
    "optimal_tomato_potting",
    "viable_onion_potting",
    "viable_tomato_potting",
    "catastrophic_onion_potting",
    "catastrophic_tomato_potting",
    "useless_onion_potting",
    "useless_tomato_potting",
)
"""Overcooked-AI's named events, reported per player in every step's info."""
