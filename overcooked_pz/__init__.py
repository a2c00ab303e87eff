"""overcooked-pz: Overcooked-AI's kitchen as a PettingZoo environment, for human-robot teaming."""

from overcooked_pz.env import KitchenEnv, env, parallel_env, register_envs
from overcooked_pz.layout import Layout, LayoutError, layout_names, load_layout
from overcooked_pz.recipes import Recipe, RecipeBook
from overcooked_pz.rules import StepInfo, initial_state, step
from overcooked_pz.state import Item, OvercookedState, PlayerState, Soup, StateError

__version__ = "0.1.0"

register_envs()

__all__ = [
    "Item",
    "KitchenEnv",
    "env",
    "parallel_env",
    "Layout",
    "LayoutError",
    "OvercookedState",
    "PlayerState",
    "Recipe",
    "RecipeBook",
    "Soup",
    "StateError",
    "StepInfo",
    "initial_state",
    "layout_names",
    "load_layout",
    "step",
]
