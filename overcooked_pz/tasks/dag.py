"""The recipe DAG: what must happen before what, one soup per pot and every plated soup."""

from __future__ import annotations

from collections import Counter

import networkx as nx

from overcooked_pz.constants import DISH, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.recipes import Recipe
from overcooked_pz.state import OvercookedState, Soup
from overcooked_pz.tasks.needs import held_name, soup_at, target_recipe
from overcooked_pz.tasks.subtasks import (
    DELIVER_SOUP,
    PICKUP_DISH,
    PICKUP_OF,
    POT_INGREDIENT,
    SERVE_SOUP,
    START_COOKING,
    Subtask,
)


def recipe_dag(layout: Layout, state: OvercookedState, old_dynamics: bool = False) -> nx.DiGraph:
    """What must happen before what for one soup per pot (its :func:`target_recipe`) and for every
    soup already plated: ingredient pickups -> pottings -> start cooking -> (dish pickup ->) serve ->
    deliver. Nodes are ``(kind, pot, k)`` keys with attributes ``subtask`` (targets filled where the
    cell is fixed), ``done`` (already achieved in ``state``: potted ingredients, held ingredients and
    dishes allotted to pots, started pots) and ``recipe``."""
    dag = nx.DiGraph(orders=state.all_orders)
    held = Counter(n for p in state.players if (n := held_name(p)) is not None)
    for pot in layout.pots:
        soup = soup_at(state, pot) or Soup()
        contents = list(soup.ingredients)
        recipe = soup.recipe if not soup.is_idle else target_recipe(layout, state, contents)
        plan = (
            list(contents) + sorted((Counter(recipe.ingredients) - Counter(contents)).elements())
            if recipe
            else contents
        )
        if not plan:
            continue
        cook = ("start_cooking", pot, 0)
        if not old_dynamics:
            dag.add_node(cook, subtask=Subtask(START_COOKING, pot), done=not soup.is_idle, recipe=recipe)
        for k, ingredient in enumerate(plan):
            potted = k < len(contents)
            carried = not potted and held[ingredient] > 0
            if carried:
                held[ingredient] -= 1
            pick, put = (PICKUP_OF[ingredient], pot, k), (POT_INGREDIENT, pot, k)
            dag.add_node(pick, subtask=Subtask(PICKUP_OF[ingredient]), done=potted or carried, recipe=recipe)
            dag.add_node(put, subtask=Subtask(POT_INGREDIENT, pot), done=potted, recipe=recipe, ingredient=ingredient)
            dag.add_edge(pick, put)
            dag.add_edge(put, cook if not old_dynamics else (SERVE_SOUP, pot, 0))
        dish = (PICKUP_DISH, pot, 0)
        carried_dish = held[DISH] > 0 and not soup.is_idle
        if carried_dish:
            held[DISH] -= 1
        dag.add_node(dish, subtask=Subtask(PICKUP_DISH), done=carried_dish, recipe=recipe)
        dag.add_node((SERVE_SOUP, pot, 0), subtask=Subtask(SERVE_SOUP, pot), done=False, recipe=recipe)
        dag.add_node((DELIVER_SOUP, pot, 0), subtask=Subtask(DELIVER_SOUP), done=False, recipe=recipe)
        if not old_dynamics:
            dag.add_edge(cook, (SERVE_SOUP, pot, 0))
        dag.add_edge(dish, (SERVE_SOUP, pot, 0))
        dag.add_edge((SERVE_SOUP, pot, 0), (DELIVER_SOUP, pot, 0))
    plated = [p.position for p in state.players if isinstance(p.held, Soup)]
    plated += [pos for pos, obj in state.objects.items() if isinstance(obj, Soup) and layout.holds_object(pos)]
    for k, where in enumerate(plated):
        node = (DELIVER_SOUP, where, k)
        dag.add_node(node, subtask=Subtask(DELIVER_SOUP), done=False, recipe=state_soup_recipe(state, where))
    return dag


def state_soup_recipe(state: OvercookedState, where: Pos) -> Recipe | None:
    """The recipe of the plated soup held by the player at ``where`` or lying there."""
    for player in state.players:
        if player.position == where and isinstance(player.held, Soup):
            return player.held.recipe
    obj = state.objects.get(where)
    return obj.recipe if isinstance(obj, Soup) else None


def dag_frontier(dag: nx.DiGraph) -> list[Subtask]:
    """Subtasks not yet done whose prerequisites are all done: what can be worked on now."""
    out = []
    for node, data in dag.nodes(data=True):
        if not data["done"] and all(dag.nodes[p]["done"] for p in dag.predecessors(node)):
            out.append(data["subtask"])
    return sorted(set(out), key=lambda t: t.sort_key)
