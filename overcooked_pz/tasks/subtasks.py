"""Subtasks: one interaction with one target cell, named in the paper's vocabulary so that
language-model outputs parse back with :meth:`Subtask.parse`."""

from __future__ import annotations

import re
from dataclasses import dataclass

from overcooked_pz.constants import COUNTER, DISH, POT, SERVING, Pos
from overcooked_pz.tiles import STANDARD_TILES

PICKUP_OF: dict[str, str] = {item: f"pickup_{item}" for item in STANDARD_TILES.dispenser_of}
"""The one item <-> pickup table: the dispenser pickup subtask of each dispensed item
(``pickup_onion``, ``pickup_tomato``, ``pickup_dish``)."""
ITEMS_OF: dict[str, str] = {kind: item for item, kind in PICKUP_OF.items()}
"""Its inverse: the item each pickup subtask yields."""
SOURCE_TERRAIN: dict[str, str] = {kind: STANDARD_TILES.dispenser_of[item] for kind, item in ITEMS_OF.items()}
"""The dispenser symbol of each pickup subtask."""
INGREDIENT_PICKUPS: tuple[str, ...] = tuple(PICKUP_OF[i] for i in STANDARD_TILES.ingredient_names)
PICKUP_ONION, PICKUP_TOMATO = INGREDIENT_PICKUPS
PICKUP_DISH = PICKUP_OF[DISH]
POT_INGREDIENT, START_COOKING, SERVE_SOUP = "pot_ingredient", "start_cooking", "serve_soup"
DELIVER_SOUP, DROP_ITEM, PICKUP_ITEM = "deliver_soup", "drop_item", "pickup_item"
SUBTASK_KINDS: tuple[str, ...] = (
    *INGREDIENT_PICKUPS,
    PICKUP_DISH,
    POT_INGREDIENT,
    START_COOKING,
    SERVE_SOUP,
    DELIVER_SOUP,
    DROP_ITEM,
    PICKUP_ITEM,
)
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
    **{kind: (f"pickup {item}", f"pickup {item} from") for item, kind in PICKUP_OF.items()},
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
        return ITEMS_OF.get(self.kind)
