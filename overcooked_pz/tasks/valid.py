"""The subtasks an agent can usefully do now, with concrete reachable targets."""

from __future__ import annotations

from overcooked_pz.constants import DISH, DISH_DISPENSER, INGREDIENTS, MAX_INGREDIENTS, SERVING, SOUP
from overcooked_pz.layout import Layout
from overcooked_pz.state import OvercookedState, Soup
from overcooked_pz.tasks.needs import is_optimal_addition, recipe_value, soon_soups, soup_at
from overcooked_pz.tasks.reach import reachable
from overcooked_pz.tasks.subtasks import (
    DELIVER_SOUP,
    DROP_ITEM,
    INGREDIENT_PICKUPS,
    ITEMS_OF,
    PICKUP_DISH,
    PICKUP_ITEM,
    POT_INGREDIENT,
    SERVE_SOUP,
    SOURCE_TERRAIN,
    START_COOKING,
    Subtask,
)


def valid_subtasks(layout: Layout, state: OvercookedState, agent: int, old_dynamics: bool = False) -> list[Subtask]:
    """What this agent can usefully do now, with concrete reachable targets.

    Empty hands: ingredient pickups (dispensers) for ingredients in some order, dish pickups while a
    pot holds anything, start cooking an idle pot whose soup is ordered (new dynamics), pick up any
    counter object. An ingredient: pot it where it is an optimal addition; a dish: serve a cooking or
    ready pot; a soup: deliver. Anything held can also be dropped on an empty counter.
    """
    player = state.players[agent]
    reach = reachable(layout, player.position)
    out: list[Subtask] = []
    held = player.held
    if held is None:
        wanted = {i for r in state.all_orders for i in r.ingredients}
        for kind in INGREDIENT_PICKUPS:
            if ITEMS_OF[kind] in wanted:
                out += [Subtask(kind, c) for c in layout.locations(SOURCE_TERRAIN[kind]) if c in reach]
        if any(soup_at(state, p) is not None for p in layout.pots):
            out += [Subtask(PICKUP_DISH, c) for c in layout.locations(DISH_DISPENSER) if c in reach]
        if not old_dynamics:
            for pot in layout.pots:
                soup = soup_at(state, pot)
                if pot in reach and soup is not None and soup.is_idle and soup.ingredients:
                    if recipe_value(layout, state, soup.ingredients) > 0 or len(soup.ingredients) >= MAX_INGREDIENTS:
                        out.append(Subtask(START_COOKING, pot))
        out += [
            Subtask(PICKUP_ITEM, c) for c in sorted(state.objects) if c in reach and layout.holds_object(c)
        ]
        return out
    if held.name in INGREDIENTS:
        for pot in layout.pots:
            soup = soup_at(state, pot) or Soup()
            if pot in reach and soup.is_idle and is_optimal_addition(layout, state, soup.ingredients, held.name):
                out.append(Subtask(POT_INGREDIENT, pot))
    elif held.name == DISH:
        out += [Subtask(SERVE_SOUP, p) for p in soon_soups(layout, state) if p in reach]
    elif held.name == SOUP:
        out += [Subtask(DELIVER_SOUP, c) for c in layout.locations(SERVING) if c in reach]
    out += [Subtask(DROP_ITEM, c) for c in layout.counters if c in reach and c not in state.objects]
    return out
