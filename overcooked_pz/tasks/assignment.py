"""Who should do what: the pair of first subtasks that brings the next delivery soonest."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from types import MappingProxyType

from overcooked_pz.constants import DISH, INGREDIENTS, MAX_INGREDIENTS
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import interact_cost
from overcooked_pz.recipes import Recipe
from overcooked_pz.state import ITEMS, Obj, OvercookedState, PlayerState, Soup
from overcooked_pz.tasks.completion import resolve_target
from overcooked_pz.tasks.conflicts import subtasks_conflict
from overcooked_pz.tasks.dag import dag_frontier, recipe_dag
from overcooked_pz.tasks.greedy import greedy_subtask
from overcooked_pz.tasks.needs import soup_at
from overcooked_pz.tasks.reach import stand_after
from overcooked_pz.tasks.subtasks import (
    DELIVER_SOUP,
    DROP_ITEM,
    ITEMS_OF,
    PICKUP_ITEM,
    POT_INGREDIENT,
    SERVE_SOUP,
    SOURCE_TERRAIN,
    START_COOKING,
    Subtask,
)
from overcooked_pz.tasks.valid import valid_subtasks


@dataclass(frozen=True)
class Assignment:
    """The best pair (player 0's subtask, player 1's subtask), its estimated ticks to the next
    delivery, and every non-conflicting pair's estimate, best first."""

    goals: tuple[Subtask | None, Subtask | None]
    cost: float
    alternatives: tuple[tuple[tuple[Subtask | None, Subtask | None], float], ...]


def _apply(
    layout: Layout, state: OvercookedState, agent: int, subtask: Subtask, old_dynamics: bool
) -> OvercookedState | None:
    """The abstract effect of completing ``subtask`` (None when its precondition fails now)."""
    player = state.players[agent]
    target = subtask.target
    assert target is not None
    stand = stand_after(layout, player, target)
    objects = dict(state.objects)
    held: Obj | None = player.held
    kind = subtask.kind
    if kind in SOURCE_TERRAIN:
        if held is not None:
            return None
        held = ITEMS[ITEMS_OF[kind]]
    elif kind == PICKUP_ITEM:
        if held is not None or target not in objects:
            return None
        held = objects.pop(target)
    elif kind == DROP_ITEM:
        if held is None or target in objects:
            return None
        objects[target], held = held, None
    elif kind == POT_INGREDIENT:
        soup = soup_at(state, target) or Soup()
        if held is None or held.name not in INGREDIENTS or soup.is_full:
            return None
        ingredients = soup.ingredients + (held.name,)
        full = old_dynamics and len(ingredients) == MAX_INGREDIENTS
        time = layout.recipe_book.time(Recipe(ingredients))
        objects[target] = Soup(ingredients, 0 if full else -1, time if full else -1)
        held = None
    elif kind == START_COOKING:
        soup = soup_at(state, target)
        if held is not None or soup is None or not soup.is_idle or not soup.ingredients:
            return None
        objects[target] = Soup(soup.ingredients, 0, layout.recipe_book.time(Recipe(soup.ingredients)))
    elif kind == SERVE_SOUP:
        soup = soup_at(state, target)
        if held is None or held.name != DISH or soup is None or not soup.is_ready:
            return None
        held = objects.pop(target)
    elif kind == DELIVER_SOUP:
        if not isinstance(held, Soup):
            return None
        held = None
    players = list(state.players)
    players[agent] = PlayerState(stand.position, stand.orientation, held)
    return replace(state, players=tuple(players), objects=MappingProxyType(objects))


def _age(state: OvercookedState, ticks: float) -> OvercookedState:
    """Cooking soups advance ``ticks``."""
    if ticks <= 0:
        return state
    objects = dict(state.objects)
    for pos, obj in state.objects.items():
        if isinstance(obj, Soup) and obj.is_cooking:
            objects[pos] = Soup(obj.ingredients, int(min(obj.cook_time, obj.cooking_tick + ticks)), obj.cook_time)
    return replace(state, objects=MappingProxyType(objects))


def estimate_delivery_time(
    layout: Layout,
    state: OvercookedState,
    first: Sequence[Subtask | None],
    old_dynamics: bool = False,
    horizon: int = 200,
) -> float:
    """Ticks until the next delivery if each player starts with ``first[i]`` and then follows
    :func:`greedy_subtask`: an event simulation over subtasks, each costing its BFS interact cost
    from where the previous one ended (other players ignored), a serve waiting for its soup to be
    ready. ``horizon`` plus the work left when no delivery happens within ``horizon``."""
    n = len(state.players)
    tasks: list[Subtask | None] = [resolve_target(layout, state, i, t) if t else None for i, t in enumerate(first)]
    finish = [math.inf] * n
    for i, t in enumerate(tasks):
        if t is not None:
            finish[i] = interact_cost(layout, state.players[i], t.target)
    clock = 0.0
    for _ in range(60):
        i = min(range(n), key=lambda k: finish[k])
        if finish[i] == math.inf or finish[i] > horizon:
            break
        state = _age(state, finish[i] - clock)
        clock = finish[i]
        task = tasks[i]
        assert task is not None and task.target is not None
        if task.kind == SERVE_SOUP and (s := soup_at(state, task.target)) is not None and s.is_cooking:
            finish[i] = clock + s.cook_time_remaining + 1
            continue
        after = _apply(layout, state, i, task, old_dynamics)
        if after is not None and task.kind == DELIVER_SOUP:
            return clock
        state = after if after is not None else state
        for k in range(n):
            if k == i or finish[k] == math.inf:
                nxt = greedy_subtask(layout, state, k, old_dynamics)
                tasks[k] = nxt
                cost = interact_cost(layout, state.players[k], nxt.target) if nxt and nxt.target else math.inf
                finish[k] = clock + cost
    return horizon + len(dag_frontier(recipe_dag(layout, state, old_dynamics)))


def optimal_assignment(
    layout: Layout, state: OvercookedState, old_dynamics: bool = False, horizon: int = 200
) -> Assignment:
    """The pair of first subtasks for players 0 and 1 that minimises :func:`estimate_delivery_time`
    over every non-conflicting pair of :func:`valid_subtasks` (drops limited to each player's two
    nearest counters); ties go to the pair with the smaller summed first-step cost."""
    options: list[list[Subtask | None]] = []
    for agent in (0, 1):
        valid = valid_subtasks(layout, state, agent, old_dynamics)
        player = state.players[agent]
        drops = sorted((s for s in valid if s.kind == DROP_ITEM), key=lambda s: interact_cost(layout, player, s.target))
        chosen: list[Subtask | None] = [s for s in valid if s.kind != DROP_ITEM] + drops[:2]
        options.append(chosen or [None])
    scored = []
    for a in options[0]:
        for b in options[1]:
            if subtasks_conflict(layout, state, a, b) is not None:
                continue
            cost = estimate_delivery_time(layout, state, (a, b), old_dynamics, horizon)
            first = sum(
                interact_cost(layout, state.players[k], g.target) for k, g in enumerate((a, b)) if g is not None
            )
            scored.append((cost, first, (a, b)))
    if not scored:
        return Assignment((None, None), math.inf, ())
    scored.sort(key=lambda s: (s[0], s[1], str(s[2])))
    return Assignment(scored[0][2], scored[0][0], tuple((pair, cost) for cost, _, pair in scored))
