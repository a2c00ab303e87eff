"""Recipes and the per-layout recipe book (values, cook times, bonus).

Overcooked-AI keeps these settings as class-level globals, so building one layout changes the
rewards of another. Here a :class:`RecipeBook` is a frozen value owned by its layout.
"""

from __future__ import annotations

import itertools
from collections import Counter
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

from overcooked_pz.constants import (
    DEFAULT_COOK_TIME,
    DEFAULT_ORDER_BONUS,
    DEFAULT_RECIPE_VALUE,
    INGREDIENTS,
    MAX_INGREDIENTS,
    ONION,
    TOMATO,
)


@dataclass(frozen=True, slots=True, order=True)
class Recipe:
    """A multiset of 1..3 ingredients, kept sorted so equal recipes compare equal.

    The constructor checks the count only, so a kitchen with its own ingredients (its layout's
    tile table) can cook them; readers of user input use :meth:`checked`, which also checks the
    names."""

    ingredients: tuple[str, ...]

    def __post_init__(self) -> None:
        if not 1 <= len(self.ingredients) <= MAX_INGREDIENTS:
            raise ValueError(f"a recipe has 1..{MAX_INGREDIENTS} ingredients, got {self.ingredients}")
        object.__setattr__(self, "ingredients", tuple(sorted(self.ingredients)))

    @classmethod
    def checked(cls, ingredients: Iterable[str], known: tuple[str, ...] = INGREDIENTS) -> Recipe:
        """A recipe of ``ingredients``, each one of ``known``; ValueError naming the first unknown one."""
        out = tuple(ingredients)
        for ingredient in out:
            if ingredient not in known:
                raise ValueError(f"unknown ingredient {ingredient!r} (known: {', '.join(known)})")
        return cls(out)

    @classmethod
    def of(cls, ingredients: Iterable[str]) -> Recipe:
        return cls.checked(ingredients)

    @classmethod
    def from_dict(cls, data: Mapping) -> Recipe:
        return cls.checked(data["ingredients"])

    def to_dict(self) -> dict:
        return {"ingredients": list(self.ingredients)}

    def count(self, ingredient: str) -> int:
        return self.ingredients.count(ingredient)

    def neighbors(self, ingredients: tuple[str, ...] = INGREDIENTS) -> list[Recipe]:
        """Recipes reachable by adding one more of ``ingredients``."""
        if len(self.ingredients) >= MAX_INGREDIENTS:
            return []
        return [Recipe(self.ingredients + (i,)) for i in ingredients]

    def __str__(self) -> str:
        return "+".join(self.ingredients)


ALL_RECIPES: tuple[Recipe, ...] = tuple(
    sorted(
        {
            Recipe(combo)
            for n in range(1, MAX_INGREDIENTS + 1)
            for combo in itertools.combinations_with_replacement(INGREDIENTS, n)
        }
    )
)
"""Every recipe of 1..3 onions/tomatoes: the orders when a layout lists none."""


@dataclass(frozen=True)
class RecipeBook:
    """Values and cook times of recipes, resolved in Overcooked-AI's order of precedence.

    Value: ``delivery_reward``, else ``recipe_values``, else ``onion_value * #onions +
    tomato_value * #tomatoes`` (both must be set), else 20. Cook time likewise.
    """

    delivery_reward: float | None = None
    recipe_values: Mapping[Recipe, float] = field(default_factory=dict)
    onion_value: float | None = None
    tomato_value: float | None = None
    cook_time: int | None = None
    recipe_times: Mapping[Recipe, int] = field(default_factory=dict)
    onion_time: int | None = None
    tomato_time: int | None = None
    order_bonus: float = DEFAULT_ORDER_BONUS

    def value(self, recipe: Recipe) -> float:
        value = self._values.get(recipe)  # precomputed for the standard recipes
        return self._compute_value(recipe) if value is None else value

    def time(self, recipe: Recipe) -> int:
        time = self._times.get(recipe)
        return self._compute_time(recipe) if time is None else time

    @cached_property
    def _values(self) -> dict[Recipe, float]:
        return {r: self._compute_value(r) for r in ALL_RECIPES}

    @cached_property
    def _times(self) -> dict[Recipe, int]:
        return {r: self._compute_time(r) for r in ALL_RECIPES}

    @cached_property
    def max_time(self) -> int:
        """The longest cook time of any recipe: computed once, as the lossless grid bounds a channel
        by it on every step (recomputing it cost a quarter of ``env.step`` on cramped_room)."""
        return max(self._times.values())

    def _compute_value(self, recipe: Recipe) -> float:
        if self.delivery_reward is not None:
            return self.delivery_reward
        if recipe in self.recipe_values:
            return self.recipe_values[recipe]
        if self.onion_value and self.tomato_value:
            return self.onion_value * recipe.count(ONION) + self.tomato_value * recipe.count(TOMATO)
        return DEFAULT_RECIPE_VALUE

    def _compute_time(self, recipe: Recipe) -> int:
        if self.cook_time is not None:
            return self.cook_time
        if recipe in self.recipe_times:
            return self.recipe_times[recipe]
        if self.onion_time and self.tomato_time:
            return self.onion_time * recipe.count(ONION) + self.tomato_time * recipe.count(TOMATO)
        return DEFAULT_COOK_TIME

    def order_value(self, recipe: Recipe | None, orders: Iterable[Recipe], bonus: Iterable[Recipe]) -> float:
        """What delivering ``recipe`` pays given the current and bonus orders (0 if not ordered)."""
        if recipe is None or recipe not in tuple(orders):
            return 0
        if recipe in tuple(bonus):
            return self.order_bonus * self.value(recipe)
        return self.value(recipe)

    @cached_property
    def _memo(self) -> dict[tuple, Any]:
        return {}

    def _remembered(self, key: tuple, compute: Callable[[], Any]) -> Any:
        """``compute()``, remembered per book under ``key``: the greedy rules ask the same few
        questions (a kitchen has a handful of pot contents and order lists) for every pot on every
        tick of every forward game; walking the recipe graph again was a tenth of a mode check."""
        memo = self._memo
        if key not in memo:
            memo[key] = compute()
        return memo[key]

    def best_reachable_value(
        self,
        recipe: Recipe | None,
        orders: tuple[Recipe, ...],
        bonus: tuple[Recipe, ...],
        ingredients: tuple[str, ...] = INGREDIENTS,
    ) -> float:
        """Highest order value reachable by adding ``ingredients`` to ``recipe`` (None: empty pot)."""
        return self._remembered(("reachable", recipe, orders, bonus, ingredients),
                                lambda: self._search_reachable(recipe, orders, bonus, ingredients))

    def _search_reachable(
        self, recipe: Recipe | None, orders: tuple[Recipe, ...], bonus: tuple[Recipe, ...], ingredients: tuple[str, ...]
    ) -> float:
        start = list(Recipe((i,)) for i in ingredients) if recipe is None else [recipe]
        best, seen, stack = 0.0, set(), start
        while stack:
            current = stack.pop()
            if current in seen:
                continue
            seen.add(current)
            best = max(best, self.order_value(current, orders, bonus))
            stack.extend(current.neighbors(ingredients))
        return best

    def missing(self, contents: tuple[str, ...], orders: tuple[Recipe, ...], bonus: tuple[Recipe, ...]) -> Mapping[str, int]:
        """Ingredients still to add to ``contents`` to reach its :meth:`target` (empty when none is
        reachable); remembered, so copy it before changing it."""

        def compute() -> Counter[str]:
            recipe = self.target(contents, orders, bonus)
            return Counter() if recipe is None else Counter(recipe.ingredients) - Counter(contents)

        return self._remembered(("missing", tuple(sorted(contents)), orders, bonus), compute)

    def target(self, contents: tuple[str, ...], orders: tuple[Recipe, ...], bonus: tuple[Recipe, ...]) -> Recipe | None:
        """The order a pot holding ``contents`` should become: the highest value, then the fewest
        ingredients missing (None when no order is reachable); remembered."""
        return self._remembered(("target", tuple(sorted(contents)), orders, bonus),
                                lambda: self._best_target(contents, orders, bonus))

    def _best_target(self, contents: tuple[str, ...], orders: tuple[Recipe, ...], bonus: tuple[Recipe, ...]) -> Recipe | None:
        have = Counter(contents)
        best: tuple[float, int, Recipe] | None = None
        for recipe in orders:
            need = Counter(recipe.ingredients)
            if any(have[i] > need[i] for i in have):
                continue
            value = self.order_value(recipe, orders, bonus)
            candidate = (value, -(len(recipe.ingredients) - len(contents)), recipe)
            if value > 0 and (best is None or candidate[:2] > best[:2]):
                best = candidate
        return None if best is None else best[2]
