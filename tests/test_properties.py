"""Invariants of the rules on random kitchens and random action streams (hypothesis)."""

from __future__ import annotations

from collections import Counter

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from overcooked_pz import LayoutError
from overcooked_pz.constants import ACTION_INTERACT
from overcooked_pz.layout import Layout, parse_grid
from overcooked_pz.rules import initial_state, step
from overcooked_pz.state import OvercookedState, Soup

FEATURES = "XXXXOTPDS"


@st.composite
def kitchens(draw: st.DrawFn) -> Layout:
    """A closed rectangle with random interior walls, features on the border and two starts."""
    w, h = draw(st.integers(4, 7)), draw(st.integers(4, 6))
    rows = [
        [
            draw(st.sampled_from(FEATURES)) if (x in (0, w - 1) or y in (0, h - 1)) else draw(st.sampled_from("   X"))
            for x in range(w)
        ]
        for y in range(h)
    ]
    floor = [(x, y) for y in range(h) for x in range(w) if rows[y][x] == " "]
    assume(len(floor) >= 2)
    a, b = draw(st.lists(st.sampled_from(floor), min_size=2, max_size=2, unique=True))
    rows[a[1]][a[0]], rows[b[1]][b[0]] = "1", "2"
    try:
        return parse_grid(["".join(r) for r in rows], name="random")
    except LayoutError:
        assume(False)
        raise


def inventory(state: OvercookedState) -> Counter:
    """Every object in the world, with soups broken into their ingredients."""
    things: Counter = Counter()
    held = [p.held for p in state.players if p.held is not None]
    for obj in list(state.objects.values()) + held:
        if isinstance(obj, Soup):
            things["soup"] += 1
            things.update(obj.ingredients)
        else:
            things[obj.name] += 1
    return things


@pytest.mark.slow
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(layout=kitchens(), actions=st.lists(st.tuples(st.integers(0, 5), st.integers(0, 5)), min_size=50, max_size=300))
def test_invariants_hold_for_random_play(layout: Layout, actions: list[tuple[int, int]]) -> None:
    state = initial_state(layout)
    score = 0.0
    deliveries_value = 0.0
    for joint in actions:
        before = state
        state, info = step(layout, state, joint)
        positions = [p.position for p in state.players]
        assert len(set(positions)) == len(positions), "two players on one cell"
        assert all(p in layout.floor for p in positions), "a player left the floor"
        old_positions = [p.position for p in before.players]
        swapped = [
            (i, j)
            for i in range(len(positions))
            for j in range(i + 1, len(positions))
            if positions[i] == old_positions[j] and positions[j] == old_positions[i]
        ]
        assert not swapped, f"players {swapped} swapped cells"
        moved = [a != b for a, b in zip(old_positions, positions)]
        assert all(not m or joint[i] < 4 for i, m in enumerate(moved)), "a player moved without a move action"
        old, new = inventory(before), inventory(state)
        interacting = sum(1 for a in joint if a == ACTION_INTERACT)
        if interacting == 0:
            assert old == new, "objects appeared or vanished without an interact"
        gained = sum((new - old).values())
        delivered = [i for event, i in info.fired if event == "soup_delivery"]
        assert gained <= interacting, "more objects created than players interacting"
        lost = old - new
        if not delivered:
            # Without a delivery only a dish can vanish: consumed when plating a soup (soup + 1).
            assert set(lost) <= {"dish"}
            assert lost["dish"] <= new["soup"] - old["soup"] + lost["dish"]
        for i in delivered:
            soup = before.players[i].held
            assert isinstance(soup, Soup)
            assert soup.is_ready
            deliveries_value += layout.recipe_book.order_value(soup.recipe, before.all_orders, before.bonus_orders)
        assert info.sparse == 0 or delivered, "sparse reward without a delivery"
        score += info.sparse
    assert score == deliveries_value
    assert state.timestep == len(actions)
