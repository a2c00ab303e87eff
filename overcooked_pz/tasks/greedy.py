"""The greedy rules (Overcooked-AI's GreedyHumanModel generalised to every order): which
subtask a scripted agent picks next, and the plan that executes it."""

from __future__ import annotations

import math
from collections.abc import Iterable

from overcooked_pz.constants import DISH, DISH_DISPENSER, INGREDIENTS, SERVING, SOUP, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import Plan, interact_cost, plan_to_interact
from overcooked_pz.state import OvercookedState, PlayerState, Soup
from overcooked_pz.tasks.completion import resolve_target
from overcooked_pz.tasks.needs import (
    counter_items,
    held_name,
    ingredient_needs,
    is_optimal_addition,
    missing_ingredients,
    others_of,
    should_start,
    soon_soups,
    soup_at,
)
from overcooked_pz.tasks.reach import reachable, region, stand_after
from overcooked_pz.tasks.subtasks import (
    DELIVER_SOUP,
    DROP_ITEM,
    PICKUP_DISH,
    PICKUP_ITEM,
    PICKUP_OF,
    POT_INGREDIENT,
    SERVE_SOUP,
    SOURCE_TERRAIN,
    START_COOKING,
    Subtask,
)


def greedy_plan(
    layout: Layout, state: OvercookedState, agent: int, subtask: Subtask, avoid_partner: bool = False
) -> Plan | None:
    """The shortest plan that executes ``subtask`` (ending in interact), with the other players'
    cells blocked when ``avoid_partner``; None when unreachable."""
    resolved = resolve_target(layout, state, agent, subtask)
    if resolved is None or resolved.target is None:
        return None
    player = state.players[agent]
    blocked = [p.position for p in others_of(state, agent)] if avoid_partner else ()
    return plan_to_interact(layout, player.position, player.orientation, resolved.target, blocked)


# ------------------------------------------------------------------ greedy rules


def _shared_counters(layout: Layout, state: OvercookedState, agent: int) -> list[Pos]:
    """Empty counters this agent and another player in a different floor region can both reach."""
    mine = reachable(layout, state.players[agent].position)
    own_region = region(layout, state.players[agent].position)
    out: set[Pos] = set()
    for other in others_of(state, agent):
        if other.position in own_region:
            continue
        out |= mine & reachable(layout, other.position)
    return sorted(c for c in out if layout.holds_object(c) and c not in state.objects)


def _others_reach(layout: Layout, state: OvercookedState, agent: int) -> frozenset[Pos]:
    out: frozenset[Pos] = frozenset()
    for other in others_of(state, agent):
        out |= reachable(layout, other.position)
    return out


def _nearest_cost(layout: Layout, player: PlayerState, targets: Iterable[Pos]) -> float:
    return min((interact_cost(layout, player, t) for t in targets), default=math.inf)


def _fetch_options(
    layout: Layout,
    state: OvercookedState,
    agent: int,
    sources: list[tuple[Subtask, Pos]],
    uses: list[Pos],
    partner_uses: list[Pos],
) -> list[tuple[Subtask, float]]:
    """Pickups scored by the cost to the source plus the cost on to the nearest use (or, when only a
    partner can use it, to the nearest shared counter)."""
    player = state.players[agent]
    reach = reachable(layout, player.position)
    mine = [u for u in uses if u in reach]
    onward = mine or (_shared_counters(layout, state, agent) if partner_uses else [])
    if not onward:
        return []
    out = []
    for subtask, cell in sources:
        first = interact_cost(layout, player, cell)
        if first == math.inf:
            continue
        out.append((subtask, first + _nearest_cost(layout, stand_after(layout, player, cell), onward)))
    return out


def _drop_options(layout: Layout, state: OvercookedState, agent: int, handoff: bool) -> list[tuple[Subtask, float]]:
    """Put the held object down: on a counter shared with the partner (``handoff``) or the nearest."""
    player = state.players[agent]
    if handoff:
        cells = _shared_counters(layout, state, agent)
        others = others_of(state, agent)
        return [
            (Subtask(DROP_ITEM, c), interact_cost(layout, player, c) + min(interact_cost(layout, o, c) for o in others))
            for c in cells
        ]
    reach = reachable(layout, player.position)
    cells = [c for c in layout.counters if c in reach and c not in state.objects]
    return [(Subtask(DROP_ITEM, c), interact_cost(layout, player, c)) for c in cells]


def greedy_choices(
    layout: Layout, state: OvercookedState, agent: int, old_dynamics: bool = False, handoffs: bool = True
) -> list[tuple[Subtask, float]]:
    """The candidate subtasks of the first rule that applies, with their estimated costs (ticks).

    Overcooked-AI's GreedyHumanModel generalised to every order through the recipe needs:
    empty hands -> a plated soup on a counter; else a dish while more pots cook than other players
    hold dishes; else start an idle pot worth starting; else the next needed ingredient (dispensers,
    or counters). An ingredient -> a pot where it is an optimal addition (those it completes first);
    a dish -> a cooking or ready pot; a soup -> a serving cell. With ``handoffs``, what this agent
    cannot use itself goes to a counter the partner reaches (forced-coordination kitchens); an
    object with no use now is put on the nearest counter, so it never blocks a pot.
    """
    player = state.players[agent]
    reach = reachable(layout, player.position)
    partner_reach = _others_reach(layout, state, agent) if handoffs else frozenset()
    held = player.held
    others = others_of(state, agent)
    serving = list(layout.locations(SERVING))
    if held is None:
        return _empty_hand_choices(layout, state, agent, old_dynamics, reach, partner_reach, others, serving)
    if held.name in INGREDIENTS:
        fits = []
        for pot in layout.pots:
            soup = soup_at(state, pot) or Soup()
            if soup.is_idle and is_optimal_addition(layout, state, soup.ingredients, held.name):
                fits.append((pot, soup))
        mine = [(p, s) for p, s in fits if p in reach]
        if mine:
            completes = [p for p, s in mine if should_start(layout, state, Soup(s.ingredients + (held.name,)))]
            pots = completes or [p for p, _ in mine]
            return [(Subtask(POT_INGREDIENT, p), interact_cost(layout, player, p)) for p in pots]
        if handoffs and any(p in partner_reach for p, _ in fits):
            return _drop_options(layout, state, agent, handoff=True)
        return _drop_options(layout, state, agent, handoff=False)
    if held.name == DISH:
        soon = soon_soups(layout, state)
        mine = [p for p in soon if p in reach]
        if mine:
            return [
                (Subtask(SERVE_SOUP, p), max(interact_cost(layout, player, p), _remaining(state, p) + 1)) for p in mine
            ]
        if handoffs and any(p in partner_reach for p in soon):
            return _drop_options(layout, state, agent, handoff=True)
        if any(soup_at(state, p) is not None and p in reach for p in layout.pots):
            return []  # a pot is filling: keep the dish and wait
        return _drop_options(layout, state, agent, handoff=False)
    mine = [c for c in serving if c in reach]
    if mine:
        return [(Subtask(DELIVER_SOUP, c), interact_cost(layout, player, c)) for c in mine]
    if handoffs and any(c in partner_reach for c in serving):
        return _drop_options(layout, state, agent, handoff=True)
    return _drop_options(layout, state, agent, handoff=False)


def _remaining(state: OvercookedState, pot: Pos) -> int:
    soup = soup_at(state, pot)
    return 0 if soup is None or soup.is_idle else soup.cook_time_remaining


def _empty_hand_choices(
    layout: Layout,
    state: OvercookedState,
    agent: int,
    old_dynamics: bool,
    reach: frozenset[Pos],
    partner_reach: frozenset[Pos],
    others: list[PlayerState],
    serving: list[Pos],
) -> list[tuple[Subtask, float]]:
    """:func:`greedy_choices` for empty hands."""
    player = state.players[agent]
    soups = [c for c in counter_items(layout, state, SOUP) if c in reach]
    if soups and any(c in reach for c in serving):
        return [(Subtask(PICKUP_ITEM, c), interact_cost(layout, player, c)) for c in soups]
    soon = soon_soups(layout, state)
    other_dishes = sum(1 for o in others if held_name(o) == DISH)
    counter_dishes = counter_items(layout, state, DISH)
    partner_soon = [p for p in soon if p in partner_reach]
    if len(soon) > other_dishes:
        sources = [(Subtask(PICKUP_ITEM, c), c) for c in counter_dishes if c in reach]
        if len(soon) > other_dishes + len(counter_dishes):
            sources += [(Subtask(PICKUP_DISH, c), c) for c in layout.locations(DISH_DISPENSER) if c in reach]
        if not any(p in reach for p in soon):
            sources = [s for s in sources if s[0].kind == PICKUP_DISH]
        options = _fetch_options(layout, state, agent, sources, soon, partner_soon)
        if options:
            return options
    if not old_dynamics:
        starts = [
            p
            for p in layout.pots
            if p in reach and (s := soup_at(state, p)) is not None and should_start(layout, state, s)
        ]
        if starts:
            return [(Subtask(START_COOKING, p), interact_cost(layout, player, p)) for p in starts]
    needs = ingredient_needs(layout, state, exclude=agent)
    options: list[tuple[Subtask, float]] = []
    for ingredient in INGREDIENTS:
        if needs[ingredient] <= 0:
            continue
        on_counters = counter_items(layout, state, ingredient)
        pots = [
            p
            for p in layout.pots
            if (s := soup_at(state, p)) is None
            or (s.is_idle and missing_ingredients(layout, state, s.ingredients)[ingredient] > 0)
        ]
        sources = (
            [(Subtask(PICKUP_ITEM, c), c) for c in on_counters if c in reach] if any(p in reach for p in pots) else []
        )
        if needs[ingredient] > len(on_counters):
            kind = PICKUP_OF[ingredient]
            sources += [(Subtask(kind, c), c) for c in layout.locations(SOURCE_TERRAIN[kind]) if c in reach]
        options += _fetch_options(layout, state, agent, sources, pots, [p for p in pots if p in partner_reach])
    return options


def choice_order(option: tuple[Subtask, float]) -> tuple[float, tuple[str, Pos]]:
    """The greedy rule's order of its options: lowest cost first, ties in cell order."""
    subtask, cost = option
    return cost, subtask.sort_key


def greedy_subtask(
    layout: Layout, state: OvercookedState, agent: int, old_dynamics: bool = False, handoffs: bool = True
) -> Subtask | None:
    """The lowest-cost subtask of :func:`greedy_choices` (ties: the first in cell order)."""
    options = greedy_choices(layout, state, agent, old_dynamics, handoffs)
    return min(options, key=choice_order)[0] if options else None
