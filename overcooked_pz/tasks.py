"""The recipe-DAG task model: subtasks, what is valid now, what conflicts, and who should do what.

One implementation shared by the scripted agents (:mod:`baselines.greedy`), the scenario labels
and the analysis. A :class:`Subtask` is one interaction with one target cell (executing it is a
:func:`~overcooked_pz.planning.bfs.plan_to_interact` to that cell), named in the paper's
vocabulary so that language-model outputs can be parsed back with :meth:`Subtask.parse`.
"""

from __future__ import annotations

import math
import re
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from functools import lru_cache
from types import MappingProxyType

import networkx as nx

from overcooked_pz.constants import (
    COUNTER,
    DIRECTIONS,
    DISH,
    DISH_DISPENSER,
    INGREDIENTS,
    MAX_INGREDIENTS,
    ONION,
    ONION_DISPENSER,
    POT,
    SERVING,
    SOUP,
    TOMATO,
    TOMATO_DISPENSER,
    Pos,
)
from overcooked_pz.layout import Layout, flood
from overcooked_pz.planning.bfs import Plan, plan_to_interact, search
from overcooked_pz.recipes import Recipe
from overcooked_pz.state import ITEMS, Obj, OvercookedState, PlayerState, Soup

# ------------------------------------------------------------------ subtasks

PICKUP_ONION, PICKUP_TOMATO, PICKUP_DISH = "pickup_onion", "pickup_tomato", "pickup_dish"
POT_INGREDIENT, START_COOKING, SERVE_SOUP = "pot_ingredient", "start_cooking", "serve_soup"
DELIVER_SOUP, DROP_ITEM, PICKUP_ITEM = "deliver_soup", "drop_item", "pickup_item"
SUBTASK_KINDS: tuple[str, ...] = (
    PICKUP_ONION,
    PICKUP_TOMATO,
    PICKUP_DISH,
    POT_INGREDIENT,
    START_COOKING,
    SERVE_SOUP,
    DELIVER_SOUP,
    DROP_ITEM,
    PICKUP_ITEM,
)
PICKUP_OF: dict[str, str] = {ONION: PICKUP_ONION, TOMATO: PICKUP_TOMATO, DISH: PICKUP_DISH}
"""The dispenser pickup subtask of each item."""
SOURCE_TERRAIN: dict[str, str] = {
    PICKUP_ONION: ONION_DISPENSER,
    PICKUP_TOMATO: TOMATO_DISPENSER,
    PICKUP_DISH: DISH_DISPENSER,
}
TARGET_TERRAIN: dict[str, str] = {
    POT_INGREDIENT: POT,
    START_COOKING: POT,
    SERVE_SOUP: POT,
    DELIVER_SOUP: SERVING,
    DROP_ITEM: COUNTER,
    PICKUP_ITEM: COUNTER,
}
_PHRASES: dict[str, tuple[str, str]] = {
    # kind: (text without a target, text before the target cell)
    PICKUP_ONION: ("pickup onion", "pickup onion from"),
    PICKUP_TOMATO: ("pickup tomato", "pickup tomato from"),
    PICKUP_DISH: ("pickup dish", "pickup dish from"),
    POT_INGREDIENT: ("pot ingredient", "pot ingredient into pot at"),
    START_COOKING: ("start cooking", "start cooking pot at"),
    SERVE_SOUP: ("serve soup", "serve soup from pot at"),
    DELIVER_SOUP: ("deliver soup", "deliver soup at"),
    DROP_ITEM: ("drop item", "drop item on counter at"),
    PICKUP_ITEM: ("pickup item", "pickup item from counter at"),
}
_CELL = re.compile(r"[(\[]?\s*(-?\d+)\s*,\s*(-?\d+)\s*[)\]]?\s*$")


@dataclass(frozen=True, slots=True)
class Subtask:
    """One interaction: ``kind`` (see :data:`SUBTASK_KINDS`) with ``target`` (None: the nearest
    matching cell, resolved by :func:`resolve_target`)."""

    kind: str
    target: Pos | None = None

    def __post_init__(self) -> None:
        if self.kind not in SUBTASK_KINDS:
            raise ValueError(f"unknown subtask kind {self.kind!r} (known: {', '.join(SUBTASK_KINDS)})")

    def __str__(self) -> str:
        bare, with_target = _PHRASES[self.kind]
        return bare if self.target is None else f"{with_target} ({self.target[0]}, {self.target[1]})"

    @classmethod
    def parse(cls, text: str) -> Subtask:
        """Read back :meth:`__str__`, leniently (model outputs): any case, ``pickup_onion``, any
        words between the phrase and a final ``(x, y)`` or ``[x, y]`` cell, a trailing period.
        Raises ValueError naming the text."""
        clean = " ".join(text.strip().lower().replace("_", " ").rstrip(".").split())
        for kind in sorted(_PHRASES, key=lambda k: -len(_PHRASES[k][0])):
            bare = _PHRASES[kind][0]
            if clean == bare:
                return cls(kind)
            if clean.startswith(bare + " "):
                match = _CELL.search(clean[len(bare) :])
                return cls(kind, (int(match.group(1)), int(match.group(2))) if match else None)
        raise ValueError(f"not a subtask: {text!r} (e.g. {', '.join(repr(b) for b, _ in _PHRASES.values())})")

    @property
    def sort_key(self) -> tuple[str, Pos]:
        """Orders subtasks (a missing target sorts first)."""
        return (self.kind, self.target if self.target is not None else (-1, -1))

    def __lt__(self, other: Subtask) -> bool:
        return self.sort_key < other.sort_key

    @property
    def item(self) -> str | None:
        """The item a pickup subtask yields from a dispenser."""
        return {PICKUP_ONION: ONION, PICKUP_TOMATO: TOMATO, PICKUP_DISH: DISH}.get(self.kind)


@dataclass(frozen=True)
class Conflict:
    """Two subtasks that cannot both succeed (or would waste one agent's work), and why."""

    kind: str
    reason: str
    goals: tuple[Subtask, Subtask]


@dataclass(frozen=True)
class Assignment:
    """The best pair (player 0's subtask, player 1's subtask), its estimated ticks to the next
    delivery, and every non-conflicting pair's estimate, best first."""

    goals: tuple[Subtask | None, Subtask | None]
    cost: float
    alternatives: tuple[tuple[tuple[Subtask | None, Subtask | None], float], ...]


# ------------------------------------------------------------------ geometry


def front(player: PlayerState) -> Pos:
    """The cell a player interacts with."""
    return (player.position[0] + player.orientation[0], player.position[1] + player.orientation[1])


@lru_cache(maxsize=1024)
def _reach(terrain: tuple[str, ...], floor: frozenset[Pos], pos: Pos) -> tuple[frozenset[Pos], frozenset[Pos]]:
    region = frozenset(flood(floor, pos))
    height, width = len(terrain), len(terrain[0])
    features = {
        (x + dx, y + dy)
        for x, y in region
        for dx, dy in DIRECTIONS
        if 0 <= x + dx < width and 0 <= y + dy < height and (x + dx, y + dy) not in floor
    }
    return region, frozenset(features)


def region(layout: Layout, pos: Pos) -> frozenset[Pos]:
    """The floor cells a player at ``pos`` can walk to (ignoring other players)."""
    return _reach(layout.terrain, layout.floor, pos)[0]


def reachable(layout: Layout, pos: Pos) -> frozenset[Pos]:
    """The non-floor cells a player at ``pos`` can interact with (ignoring other players)."""
    return _reach(layout.terrain, layout.floor, pos)[1]


def interact_cost(layout: Layout, player: PlayerState, target: Pos, blocked: frozenset[Pos] = frozenset()) -> float:
    """Actions to interact with ``target`` (moves, turn, interact) from the cached BFS tree, without
    rebuilding the plan; ``inf`` when unreachable."""
    dist = search(layout.floor, player.position, player.orientation, blocked - {player.position}).dist
    best = math.inf
    for dx, dy in DIRECTIONS:
        d = dist.get(((target[0] - dx, target[1] - dy), (dx, dy)))
        if d is not None and d < best:
            best = d
    return best + 1


def _stand(layout: Layout, player: PlayerState, target: Pos) -> PlayerState:
    """Where a player ends after interacting with ``target`` (the nearest stand cell, facing it)."""
    dist = search(layout.floor, player.position, player.orientation, frozenset()).dist
    options = [
        (d, (target[0] - dx, target[1] - dy), (dx, dy))
        for dx, dy in DIRECTIONS
        if (d := dist.get(((target[0] - dx, target[1] - dy), (dx, dy)))) is not None
    ]
    if not options:
        return player
    _, cell, facing = min(options)
    return PlayerState(cell, facing, player.held)


# ------------------------------------------------------------------ recipes


def _orders(state: OvercookedState) -> tuple[tuple[Recipe, ...], tuple[Recipe, ...]]:
    return state.all_orders, state.bonus_orders


def recipe_value(layout: Layout, state: OvercookedState, ingredients: Sequence[str]) -> float:
    """What a soup of these ingredients pays now (0 when not ordered)."""
    if not ingredients:
        return 0
    return layout.recipe_book.order_value(Recipe(tuple(ingredients)), *_orders(state))


def reachable_value(layout: Layout, state: OvercookedState, ingredients: Sequence[str]) -> float:
    """The best value reachable by adding ingredients to a pot holding ``ingredients``."""
    recipe = Recipe(tuple(ingredients)) if ingredients else None
    return layout.recipe_book.best_reachable_value(recipe, *_orders(state))


def target_recipe(layout: Layout, state: OvercookedState, ingredients: Sequence[str]) -> Recipe | None:
    """The order a pot holding ``ingredients`` should become: highest value, then fewest missing."""
    have = Counter(ingredients)
    best: tuple[float, int, Recipe] | None = None
    for recipe in state.all_orders:
        need = Counter(recipe.ingredients)
        if any(have[i] > need[i] for i in have):
            continue
        value = layout.recipe_book.order_value(recipe, *_orders(state))
        key = (value, -(len(recipe.ingredients) - len(ingredients)), recipe)
        if value > 0 and (best is None or key[:2] > best[:2]):
            best = key
    return None if best is None else best[2]


def missing_ingredients(layout: Layout, state: OvercookedState, ingredients: Sequence[str]) -> Counter[str]:
    """Ingredients still to add to reach :func:`target_recipe` (empty when none is reachable)."""
    recipe = target_recipe(layout, state, ingredients)
    return Counter() if recipe is None else Counter(recipe.ingredients) - Counter(ingredients)


def is_optimal_addition(layout: Layout, state: OvercookedState, ingredients: Sequence[str], ingredient: str) -> bool:
    """Adding ``ingredient`` keeps the best reachable value (Overcooked-AI's "optimal potting")."""
    if len(ingredients) >= MAX_INGREDIENTS:
        return False
    before = reachable_value(layout, state, ingredients)
    return before > 0 and reachable_value(layout, state, tuple(ingredients) + (ingredient,)) == before


def should_start(layout: Layout, state: OvercookedState, soup: Soup) -> bool:
    """An idle pot is worth starting when full, or when its soup is ordered and no addition pays more."""
    if not soup.is_idle or not soup.ingredients:
        return False
    if len(soup.ingredients) >= MAX_INGREDIENTS:
        return True
    value = recipe_value(layout, state, soup.ingredients)
    return value > 0 and value >= reachable_value(layout, state, soup.ingredients)


# ------------------------------------------------------------------ state queries


def soup_at(state: OvercookedState, pot: Pos) -> Soup | None:
    obj = state.objects.get(pot)
    return obj if isinstance(obj, Soup) else None


def _held_name(player: PlayerState) -> str | None:
    return None if player.held is None else player.held.name


def _counter_items(layout: Layout, state: OvercookedState, name: str) -> list[Pos]:
    return [pos for pos, obj in state.objects.items() if obj.name == name and layout.terrain_at(pos) == COUNTER]


def _soon_soups(layout: Layout, state: OvercookedState) -> list[Pos]:
    """Pots cooking or ready: the ones a dish is for (Overcooked-AI's rule)."""
    return [p for p in layout.pots if (s := soup_at(state, p)) is not None and not s.is_idle]


def _others(state: OvercookedState, agent: int) -> list[PlayerState]:
    return [p for i, p in enumerate(state.players) if i != agent]


def ingredient_needs(layout: Layout, state: OvercookedState, exclude: int | None = None) -> Counter[str]:
    """Ingredients the idle pots still need, after the ones held by players other than ``exclude``
    are (virtually) put into the pot where they fit best."""
    pots = {p: list(s.ingredients) if (s := soup_at(state, p)) else [] for p in layout.pots}
    pots = {p: c for p, c in pots.items() if soup_at(state, p) is None or soup_at(state, p).is_idle}
    for i, player in enumerate(state.players):
        name = _held_name(player)
        if i == exclude or name not in INGREDIENTS:
            continue
        fits = [p for p, c in pots.items() if missing_ingredients(layout, state, c)[name] > 0]
        if fits:
            pots[max(fits, key=lambda p: len(pots[p]))].append(name)
    total: Counter[str] = Counter()
    for contents in pots.values():
        total += missing_ingredients(layout, state, contents)
    return total


# ------------------------------------------------------------------ the recipe DAG


def recipe_dag(layout: Layout, state: OvercookedState, old_dynamics: bool = False) -> nx.DiGraph:
    """What must happen before what for one soup per pot (its :func:`target_recipe`) and for every
    soup already plated: ingredient pickups -> pottings -> start cooking -> (dish pickup ->) serve ->
    deliver. Nodes are ``(kind, pot, k)`` keys with attributes ``subtask`` (targets filled where the
    cell is fixed), ``done`` (already achieved in ``state``: potted ingredients, held ingredients and
    dishes allotted to pots, started pots) and ``recipe``."""
    dag = nx.DiGraph(orders=state.all_orders)
    held = Counter(n for p in state.players if (n := _held_name(p)) is not None)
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
    plated += [pos for pos, obj in state.objects.items() if isinstance(obj, Soup) and layout.terrain_at(pos) == COUNTER]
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


# ------------------------------------------------------------------ valid subtasks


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
        for kind in (PICKUP_ONION, PICKUP_TOMATO):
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
            Subtask(PICKUP_ITEM, c) for c in sorted(state.objects) if c in reach and layout.terrain_at(c) == COUNTER
        ]
        return out
    if held.name in INGREDIENTS:
        for pot in layout.pots:
            soup = soup_at(state, pot) or Soup()
            if pot in reach and soup.is_idle and is_optimal_addition(layout, state, soup.ingredients, held.name):
                out.append(Subtask(POT_INGREDIENT, pot))
    elif held.name == DISH:
        out += [Subtask(SERVE_SOUP, p) for p in _soon_soups(layout, state) if p in reach]
    elif held.name == SOUP:
        out += [Subtask(DELIVER_SOUP, c) for c in layout.locations(SERVING) if c in reach]
    out += [Subtask(DROP_ITEM, c) for c in layout.counters if c in reach and c not in state.objects]
    return out


ITEMS_OF: dict[str, str] = {PICKUP_ONION: ONION, PICKUP_TOMATO: TOMATO, PICKUP_DISH: DISH}


# ------------------------------------------------------------------ conflicts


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
    if goal_a.kind == goal_b.kind and goal_a.kind in (PICKUP_ONION, PICKUP_TOMATO):
        ingredient = goal_a.item
        need = ingredient_needs(layout, state)[ingredient]
        if need < 2:
            return Conflict("same_last_ingredient", f"the pots need {need} more {ingredient}, not two", pair)
    if goal_a.kind == goal_b.kind == SERVE_SOUP and same_target:
        return Conflict("same_soup", f"one soup in pot {goal_a.target} to plate, two dishes", pair)
    if goal_a.kind == goal_b.kind == PICKUP_DISH:
        soups = len([p for p in layout.pots if soup_at(state, p) is not None])
        dishes = sum(1 for h in held if h is not None and h.name == DISH) + len(_counter_items(layout, state, DISH))
        if soups - dishes < 2:
            return Conflict(
                "two_dishes",
                f"{soups} soup(s) in the pots and {dishes} dish(es) already out: one more dish is enough",
                pair,
            )
    if goal_a.kind == goal_b.kind == DELIVER_SOUP:
        soups = sum(1 for h in held if isinstance(h, Soup)) + len(_counter_items(layout, state, SOUP))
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
    if goal.kind in (PICKUP_ONION, PICKUP_TOMATO):
        return ITEMS_OF[goal.kind], None
    held = _held_name(state.players[agent])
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


# ------------------------------------------------------------------ completion and plans


def subtask_done(layout: Layout, before: OvercookedState, after: OvercookedState, agent: int, subtask: Subtask) -> bool:
    """Whether the step from ``before`` to ``after`` completed ``subtask`` for ``agent``: the held
    object changed as the subtask does, facing its target (any matching cell when it has none)."""
    p0, p1 = before.players[agent], after.players[agent]
    cell = front(p0)
    if subtask.target is not None and cell != subtask.target:
        return False
    terrain = layout.terrain_by_pos.get(cell)
    h0, h1 = _held_name(p0), _held_name(p1)
    kind = subtask.kind
    if kind in SOURCE_TERRAIN:
        item = ITEMS_OF[kind]
        return h0 is None and h1 == item and (terrain == SOURCE_TERRAIN[kind] or terrain == COUNTER)
    if kind == PICKUP_ITEM:
        return h0 is None and h1 is not None and terrain == COUNTER and cell not in after.objects
    if kind == DROP_ITEM:
        return h0 is not None and h1 is None and terrain == COUNTER and cell in after.objects
    if kind == POT_INGREDIENT:
        s0, s1 = soup_at(before, cell), soup_at(after, cell)
        n0 = len(s0.ingredients) if s0 else 0
        return terrain == POT and h0 in INGREDIENTS and h1 is None and s1 is not None and len(s1.ingredients) == n0 + 1
    if kind == START_COOKING:
        s0, s1 = soup_at(before, cell), soup_at(after, cell)
        return terrain == POT and s0 is not None and s0.is_idle and s1 is not None and not s1.is_idle
    if kind == SERVE_SOUP:
        return terrain == POT and h0 == DISH and h1 == SOUP
    if kind == DELIVER_SOUP:
        return terrain == SERVING and h0 == SOUP and h1 is None
    return False


def _matches(layout: Layout, state: OvercookedState, subtask: Subtask) -> list[Pos]:
    """Cells a target-less subtask could use."""
    kind = subtask.kind
    if kind in SOURCE_TERRAIN:
        return list(layout.locations(SOURCE_TERRAIN[kind])) + _counter_items(layout, state, ITEMS_OF[kind])
    if kind == PICKUP_ITEM:
        return [c for c in layout.counters if c in state.objects]
    if kind == DROP_ITEM:
        return [c for c in layout.counters if c not in state.objects]
    if kind == START_COOKING:
        return [p for p in layout.pots if (s := soup_at(state, p)) is not None and s.is_idle]
    if kind == SERVE_SOUP:
        return _soon_soups(layout, state)
    if kind == POT_INGREDIENT:
        return [p for p in layout.pots if (s := soup_at(state, p)) is None or not s.is_full]
    return list(layout.locations(TARGET_TERRAIN[kind]))


def resolve_target(layout: Layout, state: OvercookedState, agent: int, subtask: Subtask) -> Subtask | None:
    """``subtask`` with its target filled in: the cheapest matching cell for ``agent``."""
    if subtask.target is not None:
        return subtask
    player = state.players[agent]
    options = [(interact_cost(layout, player, c), c) for c in _matches(layout, state, subtask)]
    options = [o for o in options if o[0] < math.inf]
    return replace(subtask, target=min(options)[1]) if options else None


def greedy_plan(
    layout: Layout, state: OvercookedState, agent: int, subtask: Subtask, avoid_partner: bool = False
) -> Plan | None:
    """The shortest plan that executes ``subtask`` (ending in interact), with the other players'
    cells blocked when ``avoid_partner``; None when unreachable."""
    resolved = resolve_target(layout, state, agent, subtask)
    if resolved is None or resolved.target is None:
        return None
    player = state.players[agent]
    blocked = [p.position for p in _others(state, agent)] if avoid_partner else ()
    return plan_to_interact(layout, player.position, player.orientation, resolved.target, blocked)


# ------------------------------------------------------------------ greedy rules


def _shared_counters(layout: Layout, state: OvercookedState, agent: int) -> list[Pos]:
    """Empty counters this agent and another player in a different floor region can both reach."""
    mine = reachable(layout, state.players[agent].position)
    own_region = region(layout, state.players[agent].position)
    out: set[Pos] = set()
    for other in _others(state, agent):
        if other.position in own_region:
            continue
        out |= mine & reachable(layout, other.position)
    return sorted(c for c in out if layout.terrain_at(c) == COUNTER and c not in state.objects)


def _others_reach(layout: Layout, state: OvercookedState, agent: int) -> frozenset[Pos]:
    out: frozenset[Pos] = frozenset()
    for other in _others(state, agent):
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
        out.append((subtask, first + _nearest_cost(layout, _stand(layout, player, cell), onward)))
    return out


def _drop_options(layout: Layout, state: OvercookedState, agent: int, handoff: bool) -> list[tuple[Subtask, float]]:
    """Put the held object down: on a counter shared with the partner (``handoff``) or the nearest."""
    player = state.players[agent]
    if handoff:
        cells = _shared_counters(layout, state, agent)
        others = _others(state, agent)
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
    others = _others(state, agent)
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
        soon = _soon_soups(layout, state)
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
    soups = [c for c in _counter_items(layout, state, SOUP) if c in reach]
    if soups and any(c in reach for c in serving):
        return [(Subtask(PICKUP_ITEM, c), interact_cost(layout, player, c)) for c in soups]
    soon = _soon_soups(layout, state)
    other_dishes = sum(1 for o in others if _held_name(o) == DISH)
    counter_dishes = _counter_items(layout, state, DISH)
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
        on_counters = _counter_items(layout, state, ingredient)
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


def greedy_subtask(
    layout: Layout, state: OvercookedState, agent: int, old_dynamics: bool = False, handoffs: bool = True
) -> Subtask | None:
    """The lowest-cost subtask of :func:`greedy_choices` (ties: the first in cell order)."""
    options = greedy_choices(layout, state, agent, old_dynamics, handoffs)
    return min(options, key=lambda o: (o[1], o[0].sort_key))[0] if options else None


# ------------------------------------------------------------------ optimal assignment


def _apply(
    layout: Layout, state: OvercookedState, agent: int, subtask: Subtask, old_dynamics: bool
) -> OvercookedState | None:
    """The abstract effect of completing ``subtask`` (None when its precondition fails now)."""
    player = state.players[agent]
    target = subtask.target
    assert target is not None
    stand = _stand(layout, player, target)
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
