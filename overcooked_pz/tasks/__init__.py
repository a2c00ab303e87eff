"""The recipe-DAG task model: subtasks, what is valid now, what conflicts, and who should do what.

One implementation shared by the scripted agents (:mod:`baselines.greedy`), the scenario labels
and the analysis. A :class:`Subtask` is one interaction with one target cell (executing it is a
:func:`~overcooked_pz.planning.bfs.plan_to_interact` to that cell), named in the paper's
vocabulary so that language-model outputs can be parsed back with :meth:`Subtask.parse`.

Modules: :mod:`.subtasks` (kinds, the item <-> pickup table, :class:`Subtask`), :mod:`.reach`
(where a player can go and stand), :mod:`.parking` (where it parks out of its partner's work),
:mod:`.needs` (recipe values and what the pots still need), :mod:`.dag`
(the recipe DAG), :mod:`.valid` (valid subtasks), :mod:`.conflicts`, :mod:`.progress` (completion
and target resolution), :mod:`.greedy` (the greedy rules) and :mod:`.assignment` (the optimal pair).
"""

from overcooked_pz.planning.bfs import interact_cost
from overcooked_pz.tasks.assignment import Assignment, estimate_delivery_time, optimal_assignment
from overcooked_pz.tasks.completion import resolve_target, subtask_done
from overcooked_pz.tasks.conflicts import Conflict, subtasks_conflict
from overcooked_pz.tasks.dag import dag_frontier, recipe_dag, state_soup_recipe
from overcooked_pz.tasks.greedy import choice_order, greedy_choices, greedy_plan, greedy_subtask
from overcooked_pz.tasks.needs import (
    ingredient_needs,
    is_optimal_addition,
    missing_ingredients,
    reachable_value,
    recipe_value,
    should_start,
    soup_at,
    target_recipe,
)
from overcooked_pz.tasks.parking import park_cell
from overcooked_pz.tasks.reach import front, reachable, region, stand_cells
from overcooked_pz.tasks.subtasks import (
    DELIVER_SOUP,
    DROP_ITEM,
    INGREDIENT_PICKUPS,
    ITEMS_OF,
    PICKUP_DISH,
    PICKUP_ITEM,
    PICKUP_OF,
    PICKUP_ONION,
    PICKUP_TOMATO,
    POT_INGREDIENT,
    SERVE_SOUP,
    SOURCE_TERRAIN,
    START_COOKING,
    SUBTASK_KINDS,
    TARGET_TERRAIN,
    Subtask,
)
from overcooked_pz.tasks.valid import valid_subtasks

__all__ = [
    "DELIVER_SOUP",
    "DROP_ITEM",
    "INGREDIENT_PICKUPS",
    "ITEMS_OF",
    "PICKUP_DISH",
    "PICKUP_ITEM",
    "PICKUP_OF",
    "PICKUP_ONION",
    "PICKUP_TOMATO",
    "POT_INGREDIENT",
    "SERVE_SOUP",
    "SOURCE_TERRAIN",
    "START_COOKING",
    "SUBTASK_KINDS",
    "TARGET_TERRAIN",
    "Assignment",
    "Conflict",
    "Subtask",
    "dag_frontier",
    "estimate_delivery_time",
    "front",
    "choice_order",
    "greedy_choices",
    "greedy_plan",
    "greedy_subtask",
    "ingredient_needs",
    "interact_cost",
    "is_optimal_addition",
    "missing_ingredients",
    "optimal_assignment",
    "park_cell",
    "reachable",
    "reachable_value",
    "recipe_dag",
    "recipe_value",
    "region",
    "resolve_target",
    "should_start",
    "soup_at",
    "stand_cells",
    "state_soup_recipe",
    "subtask_done",
    "subtasks_conflict",
    "target_recipe",
    "valid_subtasks",
]
