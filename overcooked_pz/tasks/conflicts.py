"""Pairs of subtasks that cannot both succeed (or would waste one agent's work), and why."""

from __future__ import annotations

from dataclasses import dataclass

from overcooked_pz.constants import DISH, INGREDIENTS, MAX_INGREDIENTS, SOUP, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.state import OvercookedState, Soup
from overcooked_pz.tasks.needs import counter_items, held_name, ingredient_needs, reachable_value, soup_at
from overcooked_pz.tasks.subtasks import (
    DELIVER_SOUP,
    DROP_ITEM,
    INGREDIENT_PICKUPS,
    ITEMS_OF,
    PICKUP_DISH,
    PICKUP_ITEM,
    POT_INGREDIENT,
    SERVE_SOUP,
    START_COOKING,
    Subtask,
)


@dataclass(frozen=True)
class Conflict:
    """Two subtasks that cannot both succeed (or would waste one agent's work), and why."""

    kind: str
    reason: str
    goals: tuple[Subtask, Subtask]


def subtasks_conflict(
    layout: Layout,
    state: OvercookedState,
    goal_a: Subtask | None,
    goal_b: Subtask | None,
    agents: tuple[int, int] = (0, 1),
) -> Conflict | None:
    """Whether ``goal_a`` (of player ``agents[0]``) and ``goal_b`` (of ``agents[1]``) cannot both be
    useful: the same pot slot, the same last ingredient, the same soup to plate, two dishes for one
    soup, one soup delivered twice, one pot started twice or started while the other still fills it,
    the same counter cell."""
    if goal_a is None or goal_b is None:
        return None
    pair = (goal_a, goal_b)
    kinds = {goal_a.kind, goal_b.kind}
    same_target = goal_a.target is not None and goal_a.target == goal_b.target
    held = [state.players[i].held for i in agents]
    if goal_a.kind == goal_b.kind == POT_INGREDIENT and same_target:
        soup = soup_at(state, goal_a.target) or Soup()
        names = [h.name for h in held if h is not None and h.name in INGREDIENTS]
        slots = MAX_INGREDIENTS - len(soup.ingredients)
        if slots < 2:
            return Conflict("same_pot_slot", f"pot {goal_a.target} has {slots} free slot(s) for two ingredients", pair)
        if len(names) == 2 and reachable_value(layout, state, soup.ingredients + tuple(names)) <= 0:
            return Conflict(
                "same_pot_slot", f"pot {goal_a.target} cannot take both {names[0]} and {names[1]} for any order", pair
            )
    if goal_a.kind == goal_b.kind and goal_a.kind in INGREDIENT_PICKUPS:
        ingredient = goal_a.item
        need = ingredient_needs(layout, state)[ingredient]
        if need < 2:
            return Conflict("same_last_ingredient", f"the pots need {need} more {ingredient}, not two", pair)
    if goal_a.kind == goal_b.kind == SERVE_SOUP and same_target:
        return Conflict("same_soup", f"one soup in pot {goal_a.target} to plate, two dishes", pair)
    if goal_a.kind == goal_b.kind == PICKUP_DISH:
        soups = len([p for p in layout.pots if soup_at(state, p) is not None])
        dishes = sum(1 for h in held if h is not None and h.name == DISH) + len(counter_items(layout, state, DISH))
        if soups - dishes < 2:
            return Conflict(
                "two_dishes",
                f"{soups} soup(s) in the pots and {dishes} dish(es) already out: one more dish is enough",
                pair,
            )
    if goal_a.kind == goal_b.kind == DELIVER_SOUP:
        soups = sum(1 for h in held if isinstance(h, Soup)) + len(counter_items(layout, state, SOUP))
        if soups < 2:
            return Conflict("same_delivery", f"{soups} plated soup(s) for two deliveries", pair)
    if goal_a.kind == goal_b.kind == START_COOKING and same_target:
        return Conflict("same_start", f"both start pot {goal_a.target}", pair)
    if kinds == {START_COOKING, POT_INGREDIENT} and same_target:
        return Conflict(
            "pot_started", f"pot {goal_a.target} would start cooking while an ingredient is on its way", pair
        )
    if goal_a.kind == goal_b.kind and goal_a.kind in (DROP_ITEM, PICKUP_ITEM) and same_target:
        return Conflict("same_counter", f"both use counter {goal_a.target}", pair)
    supplies = [_supplied_ingredient(state, i, g) for i, g in zip(agents, pair)]
    if supplies[0] and supplies[1]:
        return _one_slot_conflict(layout, state, pair, supplies[0], supplies[1])
    return None


def _supplied_ingredient(state: OvercookedState, agent: int, goal: Subtask) -> tuple[str, Pos | None] | None:
    """The ingredient a goal brings to a pot, and the pot when the goal names one."""
    if goal.kind in INGREDIENT_PICKUPS:
        return ITEMS_OF[goal.kind], None
    held = held_name(state.players[agent])
    if goal.kind == POT_INGREDIENT and held in INGREDIENTS:
        return held, goal.target
    return None


def _pot_options(layout: Layout, state: OvercookedState, contents: dict[Pos, tuple[str, ...]], supply) -> list[Pos]:
    """Idle pots where the supplied ingredient still leads to a paid order."""
    name, pot = supply
    pots = [pot] if pot is not None else list(contents)
    return [
        p
        for p in pots
        if p in contents
        and len(contents[p]) < MAX_INGREDIENTS
        and reachable_value(layout, state, contents[p] + (name,)) > 0
    ]


def _one_slot_conflict(layout: Layout, state: OvercookedState, pair, supply_a, supply_b) -> Conflict | None:
    """Two ingredients on their way where the pots can use only one of them: each goal is useful
    alone, but not both (e.g. the last slot of the only pot, one wanting onion, the other tomato)."""
    contents = {p: s.ingredients if (s := soup_at(state, p)) else () for p in layout.pots}
    contents = {p: c for p, c in contents.items() if (s := soup_at(state, p)) is None or s.is_idle}
    options_a = _pot_options(layout, state, contents, supply_a)
    options_b = _pot_options(layout, state, contents, supply_b)
    if not options_a or not options_b:
        return None  # one of them is useless on its own: not a conflict of the pair
    for pa in options_a:
        for pb in options_b:
            if pa != pb:
                return None
            both = contents[pa] + (supply_a[0], supply_b[0])
            if len(both) <= MAX_INGREDIENTS and reachable_value(layout, state, both) > 0:
                return None
    names = f"{supply_a[0]} and {supply_b[0]}"
    return Conflict("one_slot_left", f"the pots can use the {names} on their way, but not both", pair)
