"""What the orders ask of the pots: recipe values, target recipes, missing ingredients, and
the small state queries the other task modules share."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence

from overcooked_pz.constants import INGREDIENTS, MAX_INGREDIENTS, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.recipes import Recipe
from overcooked_pz.state import OvercookedState, PlayerState, Soup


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
    return layout.recipe_book.target(tuple(ingredients), *_orders(state))


def missing_ingredients(layout: Layout, state: OvercookedState, ingredients: Sequence[str]) -> Counter[str]:
    """Ingredients still to add to reach :func:`target_recipe` (empty when none is reachable)."""
    return Counter(layout.recipe_book.missing(tuple(ingredients), *_orders(state)))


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


def held_name(player: PlayerState) -> str | None:
    return None if player.held is None else player.held.name


def counter_items(layout: Layout, state: OvercookedState, name: str) -> list[Pos]:
    return [pos for pos, obj in state.objects.items() if obj.name == name and layout.holds_object(pos)]


def soon_soups(layout: Layout, state: OvercookedState) -> list[Pos]:
    """Pots cooking or ready: the ones a dish is for (Overcooked-AI's rule)."""
    return [p for p in layout.pots if (s := soup_at(state, p)) is not None and not s.is_idle]


def others_of(state: OvercookedState, agent: int) -> list[PlayerState]:
    return [p for i, p in enumerate(state.players) if i != agent]


def ingredient_needs(layout: Layout, state: OvercookedState, exclude: int | None = None) -> Counter[str]:
    """Ingredients the idle pots still need, after the ones held by players other than ``exclude``
    are (virtually) put into the pot where they fit best.

    A function of the idle pots' contents, those held ingredients and the orders only, remembered
    per layout (a kitchen has a few hundred such combinations; the greedy rules ask on every tick)."""
    idle = tuple(
        (p, soup.ingredients if soup is not None else ())
        for p in layout.pots
        if (soup := soup_at(state, p)) is None or soup.is_idle
    )
    held = tuple(name for i, player in enumerate(state.players) if i != exclude and (name := held_name(player)) in INGREDIENTS)
    key = (idle, held, state.all_orders, state.bonus_orders)
    memo: dict = layout.derived("ingredient_needs", lambda _: {})
    found = memo.get(key)
    if found is None:
        found = memo[key] = _needs(layout, state, dict(idle), held)
    return Counter(found)


def _needs(layout: Layout, state: OvercookedState, idle: dict[Pos, tuple[str, ...]], held: tuple[str, ...]) -> Counter[str]:
    pots = {p: list(contents) for p, contents in idle.items()}
    for name in held:
        fits = [p for p, c in pots.items() if missing_ingredients(layout, state, c)[name] > 0]
        if fits:
            pots[max(fits, key=lambda p: len(pots[p]))].append(name)
    total: Counter[str] = Counter()
    for contents in pots.values():
        total += missing_ingredients(layout, state, contents)
    return total
