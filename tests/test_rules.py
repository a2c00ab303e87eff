"""One tiny inline kitchen per rule of Overcooked-AI's step."""

from __future__ import annotations

from types import MappingProxyType

import pytest

import overcooked_pz
from overcooked_pz.constants import ACTION_EAST as E
from overcooked_pz.constants import ACTION_INTERACT as I
from overcooked_pz.constants import ACTION_NORTH as N
from overcooked_pz.constants import ACTION_STAY as STAY
from overcooked_pz.constants import ACTION_WEST as W
from overcooked_pz.constants import Pos
from overcooked_pz.layout import Layout, LayoutError, parse_grid
from overcooked_pz.planning.bfs import plan_to_interact
from overcooked_pz.recipes import Recipe, RecipeBook
from overcooked_pz.rules import StepInfo, initial_state, step
from overcooked_pz.state import DISH_ITEM, ONION_ITEM, TOMATO_ITEM, Item, OvercookedState, PlayerState, Soup
from overcooked_pz.tiles import STANDARD_TILES, Ingredient

UP, DOWN, RIGHT, LEFT = (0, -1), (0, 1), (1, 0), (-1, 0)


def kitchen(rows: list[str], **kwargs):
    return parse_grid(rows, **kwargs)


def with_players(state: OvercookedState, *players: PlayerState, objects: dict | None = None) -> OvercookedState:
    return OvercookedState(
        tuple(players), MappingProxyType(objects or {}), state.timestep, state.all_orders, state.bonus_orders
    )


CRAMPED = kitchen(["XXPXX", "O  2O", "X1  X", "XDXSX"], orders=[Recipe(("onion",) * 3)])


def test_blocked_move_turns_without_moving() -> None:
    state = initial_state(CRAMPED)
    state, _ = step(CRAMPED, state, [W, STAY])  # (0, 2) is a counter
    assert state.players[0].position == (1, 2)
    assert state.players[0].orientation == LEFT


def test_same_cell_collision_keeps_both_but_applies_facings() -> None:
    state = with_players(initial_state(CRAMPED), PlayerState((1, 2), UP), PlayerState((3, 2), UP))
    state, _ = step(CRAMPED, state, [E, W])  # both want (2, 2)
    assert [p.position for p in state.players] == [(1, 2), (3, 2)]
    assert [p.orientation for p in state.players] == [RIGHT, LEFT]


def test_swap_is_a_collision() -> None:
    state = with_players(initial_state(CRAMPED), PlayerState((1, 2), UP), PlayerState((2, 2), UP))
    state, _ = step(CRAMPED, state, [E, W])
    assert [p.position for p in state.players] == [(1, 2), (2, 2)]


def test_following_into_a_vacated_cell_is_allowed_but_not_into_a_staying_partner() -> None:
    state = with_players(initial_state(CRAMPED), PlayerState((1, 2), UP), PlayerState((2, 2), UP))
    moved, _ = step(CRAMPED, state, [E, E])
    assert [p.position for p in moved.players] == [(2, 2), (3, 2)]
    blocked, _ = step(CRAMPED, state, [E, STAY])
    assert [p.position for p in blocked.players] == [(1, 2), (2, 2)]


# A counter (2, 1) between the two players: both face it and press interact in one step.
FACING = kitchen(["XXXPX", "O1X2O", "X   X", "XDXSX"])


def test_interacts_resolve_in_player_order_in_one_step() -> None:
    # Player 0 drops first, so player 1 picks the onion up in the same step.
    state = with_players(initial_state(FACING), PlayerState((1, 1), RIGHT, ONION_ITEM), PlayerState((3, 1), LEFT))
    state, info = step(FACING, state, [I, I])
    assert state.players[0].held is None
    assert state.players[1].held == ONION_ITEM
    assert (2, 1) not in state.objects
    assert info.fired == (("onion_drop", 0), ("onion_pickup", 1), ("useful_onion_pickup", 1))


def test_interacts_in_reverse_roles_show_the_order_matters() -> None:
    # Player 0 is empty-handed and goes first: it finds an empty counter, then player 1 drops.
    state = with_players(initial_state(FACING), PlayerState((1, 1), RIGHT), PlayerState((3, 1), LEFT, ONION_ITEM))
    state, _ = step(FACING, state, [I, I])
    assert state.players[0].held is None
    assert state.players[1].held is None
    assert state.objects[(2, 1)] == ONION_ITEM


def test_interacts_use_positions_before_the_move() -> None:
    # Player 1 walks away from (1, 2) while player 0 interacts: player 0 still faces the counter
    # from where it stood, and player 1's move lands in the same step.
    state = with_players(initial_state(FACING), PlayerState((1, 1), RIGHT, ONION_ITEM), PlayerState((1, 2), UP))
    state, _ = step(FACING, state, [I, E])
    assert state.objects[(2, 1)] == ONION_ITEM
    assert state.players[0].position == (1, 1)
    assert state.players[1].position == (2, 2)


def test_pot_fills_to_three_then_refuses() -> None:
    state = with_players(initial_state(CRAMPED), PlayerState((2, 1), UP, ONION_ITEM), PlayerState((3, 2), UP))
    for k in range(3):
        state, info = step(CRAMPED, state, [I, STAY])
        assert state.objects[(2, 0)].ingredients == ("onion",) * (k + 1)
        assert info.shaped_by_agent[0] == 3
        state = with_players(state, PlayerState((2, 1), UP, ONION_ITEM), state.players[1], objects=dict(state.objects))
    state, info = step(CRAMPED, state, [I, STAY])
    assert state.players[0].held == ONION_ITEM
    assert info.shaped_by_agent[0] == 0


def test_new_dynamics_cooking_starts_on_empty_hand_interact_and_takes_cook_time() -> None:
    soup = Soup(("onion",), -1, -1)
    state = with_players(
        initial_state(CRAMPED), PlayerState((2, 1), UP), PlayerState((3, 2), UP), objects={(2, 0): soup}
    )
    state, _ = step(CRAMPED, state, [I, STAY])
    assert state.objects[(2, 0)].cooking_tick == 1
    assert state.objects[(2, 0)].cook_time == 20
    for _ in range(18):
        state, _ = step(CRAMPED, state, [STAY, STAY])
    assert not state.objects[(2, 0)].is_ready
    state, _ = step(CRAMPED, state, [STAY, STAY])  # the 20th step counting the one that started it
    assert state.objects[(2, 0)].is_ready


def test_old_dynamics_start_by_themselves_and_ignore_empty_hands() -> None:
    state = with_players(
        initial_state(CRAMPED), PlayerState((2, 1), UP), PlayerState((3, 2), UP), objects={(2, 0): Soup(("onion",) * 2)}
    )
    state, _ = step(CRAMPED, state, [I, STAY], old_dynamics=True)
    assert state.objects[(2, 0)].is_idle
    state = with_players(state, PlayerState((2, 1), UP, ONION_ITEM), state.players[1], objects=dict(state.objects))
    state, _ = step(CRAMPED, state, [I, STAY], old_dynamics=True)
    assert state.objects[(2, 0)].cooking_tick == 1


def test_plating_consumes_the_dish_and_delivery_pays_the_order_value() -> None:
    ready = Soup(("onion",) * 3, 20, 20)
    state = with_players(
        initial_state(CRAMPED), PlayerState((2, 1), UP, DISH_ITEM), PlayerState((1, 1), UP), objects={(2, 0): ready}
    )
    state, info = step(CRAMPED, state, [I, STAY])
    assert state.players[0].held == ready
    assert (2, 0) not in state.objects
    assert info.shaped_by_agent[0] == 5
    state = with_players(state, PlayerState((3, 2), DOWN, ready), state.players[1])
    state, info = step(CRAMPED, state, [I, STAY])
    assert info.sparse_by_agent == (20, 0)
    assert state.players[0].held is None


def test_unordered_soup_pays_zero_and_bonus_pays_double() -> None:
    book = RecipeBook(onion_value=3, tomato_value=2)
    room = kitchen(
        ["XXPXX", "O  2T", "X1  X", "XDXSX"],
        orders=[Recipe(("onion", "tomato"))],
        bonus_orders=[Recipe(("onion", "tomato"))],
        recipe_book=book,
    )
    for soup, paid in [(Soup(("tomato", "onion"), 5, 5), 10), (Soup(("onion",), 5, 5), 0)]:
        state = with_players(initial_state(room), PlayerState((3, 2), DOWN, soup), PlayerState((1, 1), UP))
        _, info = step(room, state, [I, STAY])
        assert info.sparse == paid


def test_dish_pickup_is_useful_only_when_a_pot_needs_it_and_no_dish_is_on_a_counter() -> None:
    base = initial_state(CRAMPED)
    at_dishes = PlayerState((1, 2), DOWN)
    partner = PlayerState((3, 1), UP)
    _, info = step(CRAMPED, with_players(base, at_dishes, partner), [I, STAY])
    assert info.shaped == 0  # no pot in use
    cooking = {(2, 0): Soup(("onion",) * 3, 3, 20)}
    _, info = step(CRAMPED, with_players(base, at_dishes, partner, objects=cooking), [I, STAY])
    assert info.shaped == 3
    assert ("useful_dish_pickup", 0) in info.fired
    full_idle = {(2, 0): Soup(("onion",) * 3)}
    _, info = step(CRAMPED, with_players(base, at_dishes, partner, objects=full_idle), [I, STAY])
    assert info.shaped == 0  # an idle 3-item pot does not count
    dish_on_counter = {(2, 0): Soup(("onion",) * 3, 3, 20), (0, 2): DISH_ITEM}
    _, info = step(CRAMPED, with_players(base, at_dishes, partner, objects=dish_on_counter), [I, STAY])
    assert info.shaped == 0
    partner_has_dish = PlayerState((3, 1), UP, DISH_ITEM)
    _, info = step(CRAMPED, with_players(base, at_dishes, partner_has_dish, objects=cooking), [I, STAY])
    assert info.shaped == 0


def test_dispensers_give_only_to_empty_hands() -> None:
    room = kitchen(["XXPXX", "O  2T", "X1  X", "XDXSX"])
    state = with_players(initial_state(room), PlayerState((3, 1), RIGHT), PlayerState((1, 1), LEFT))
    state, info = step(room, state, [I, I])
    assert state.players[0].held == TOMATO_ITEM
    assert state.players[1].held == ONION_ITEM
    assert ("tomato_pickup", 0) in info.fired
    assert ("onion_pickup", 1) in info.fired
    again, _ = step(room, state, [I, I])
    assert again.players == state.players


def test_step_is_pure() -> None:
    state = with_players(initial_state(CRAMPED), PlayerState((2, 1), UP, ONION_ITEM), PlayerState((3, 2), UP))
    snapshot = state.to_dict()
    step(CRAMPED, state, [I, N])
    assert state.to_dict() == snapshot


def _play_to(layout: Layout, state: OvercookedState, target: Pos) -> tuple[OvercookedState, StepInfo]:
    """Walk player 0 to ``target`` and interact once (player 1 stays); the last step's info."""
    player = state.players[0]
    plan = plan_to_interact(layout, player.position, player.orientation, target, [state.players[1].position])
    assert plan is not None, f"no way to {target}"
    for action in plan.actions:
        state, info = overcooked_pz.step(layout, state, [action, STAY])
    return state, info


def test_a_third_ingredient_is_one_tile_table_entry_and_cooks_into_a_delivery() -> None:
    # A test-only ingredient with its own dispenser symbol, carried by this layout's tile table:
    # the standard table (and every other layout) stays as it is.
    tiles = STANDARD_TILES.with_ingredient(Ingredient("lettuce", "L", (90, 200, 60), (40, 120, 30), (200, 240, 180)))
    room = parse_grid(["XXPXX", "L1  X", "X 2 X", "XDXSX"], orders=[Recipe(("lettuce",) * 3)], tiles=tiles)
    assert "L" not in STANDARD_TILES
    assert "L" not in CRAMPED.tiles
    state = initial_state(room)
    for k in range(3):
        state, info = _play_to(room, state, (0, 1))
        assert state.players[0].held == Item("lettuce")
        assert ("lettuce_pickup", 0) in info.fired
        state, info = _play_to(room, state, (2, 0))
        assert state.objects[(2, 0)].ingredients == ("lettuce",) * (k + 1)
        assert info.shaped_by_agent == (3, 0)
    state, _ = _play_to(room, state, (2, 0))  # empty hands: start cooking
    assert state.objects[(2, 0)].is_cooking
    state, _ = _play_to(room, state, (1, 3))
    assert state.players[0].held == DISH_ITEM
    while not state.objects[(2, 0)].is_ready:
        state, _ = overcooked_pz.step(room, state, [STAY, STAY])
    state, _ = _play_to(room, state, (2, 0))
    assert state.players[0].held == Soup(("lettuce",) * 3, 20, 20)
    state, info = _play_to(room, state, (3, 3))
    assert state.players[0].held is None
    assert info.sparse_by_agent == (20, 0)
    assert info.events["soup_delivery"] == [True, False]


def test_an_unknown_symbol_of_another_tile_table_is_refused_by_the_standard_one() -> None:
    known = r"X counter, O onion, T tomato, D dish, P pot, S serving, space floor"
    with pytest.raises(LayoutError, match=rf"unknown symbol 'L' \(known: {known}"):
        parse_grid(["XXPXX", "L1  X", "X  2X", "XDXSX"])


def test_best_reachable_value_is_remembered_per_order_list() -> None:
    book = RecipeBook(onion_value=3, tomato_value=2)
    onion_tomato, three_onions = Recipe(("onion", "tomato")), Recipe(("onion",) * 3)
    assert book.best_reachable_value(Recipe(("onion",)), (onion_tomato,), (onion_tomato,)) == 10
    assert book.best_reachable_value(Recipe(("onion",)), (onion_tomato,), ()) == 5
    assert book.best_reachable_value(Recipe(("onion",)), (three_onions,), ()) == 9
    assert book.best_reachable_value(Recipe(("tomato",)), (three_onions,), ()) == 0


def test_target_recipe_is_remembered_per_order_list_whatever_the_order_of_the_contents() -> None:
    book = RecipeBook(onion_value=3, tomato_value=2)
    onion_tomato, three_onions = Recipe(("onion", "tomato")), Recipe(("onion",) * 3)
    assert book.target(("onion",), (onion_tomato, three_onions), ()) == three_onions
    assert book.target(("tomato", "onion"), (onion_tomato, three_onions), ()) == onion_tomato
    assert book.target(("onion", "tomato"), (three_onions,), ()) is None
    assert book.target(("onion",), (onion_tomato,), ()) == onion_tomato


def test_missing_ingredients_are_remembered_per_order_list() -> None:
    book = RecipeBook(onion_value=3, tomato_value=2)
    onion_tomato, three_onions = Recipe(("onion", "tomato")), Recipe(("onion",) * 3)
    assert book.missing(("onion",), (three_onions,), ()) == {"onion": 2}
    assert book.missing(("onion",), (onion_tomato,), ()) == {"tomato": 1}
    assert book.missing(("tomato",), (three_onions,), ()) == {}
