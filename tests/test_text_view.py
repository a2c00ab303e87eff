"""The text view names everything in the state, for the right agent, in printable ASCII."""

from __future__ import annotations

import string
from types import MappingProxyType

import pytest

import overcooked_pz
from overcooked_pz.layout import load_layout
from overcooked_pz.recipes import Recipe
from overcooked_pz.rules import initial_state
from overcooked_pz.state import Item, OvercookedState, PlayerState, Soup
from overcooked_pz.text_view import describe_layout, describe_state, grid_rows
from overcooked_pz.tiles import STANDARD_TILES, Ingredient


@pytest.fixture(scope="module")
def layout():
    return load_layout("cramped_room")


@pytest.fixture()
def busy(layout) -> OvercookedState:
    """Both players holding something, three objects on counters, a cooking pot."""
    players = (
        PlayerState((1, 2), (1, 0), Item("onion")),
        PlayerState((3, 1), (0, -1), Soup(("onion",) * 3, 20, 20)),
    )
    objects = {
        (2, 0): Soup(("onion", "onion", "onion"), 7, 20),
        (0, 2): Item("dish"),
        (4, 2): Item("tomato"),
        (2, 3): Soup(("onion", "tomato"), 20, 20),
    }
    return OvercookedState(players, MappingProxyType(objects), 12, layout.orders, ())


def test_names_every_object_pot_and_timer(layout, busy):
    text = describe_state(layout, busy, agent=0, horizon=400)
    assert "(x, y): x column from the left, y row from the top" in text
    assert "You (agent_0, digit 0) at (1, 2), facing east (right), holding an onion." in text
    assert "Partner (agent_1, digit 1) at (3, 1), facing north (up), holding a dish of onion+onion+onion soup." in text
    assert "a dish at (0, 2)" in text
    assert "a tomato at (4, 2)" in text
    assert "a dish of onion+tomato soup at (2, 3)" in text
    assert "Pot at (2, 0): onion+onion+onion, cooking, 13 of 20 ticks left." in text
    assert "Orders (value): onion+onion+onion (20)." in text
    assert "Timestep 12 of 400; 388 steps left." in text


def test_grid_rows_show_players_and_objects(layout, busy):
    assert grid_rows(layout, busy) == ["y=0 XXPXX", "y=1 O..1O", "y=2 d0..t", "y=3 XDsSX"]
    assert grid_rows(layout) == ["y=0 XXPXX", "y=1 O...O", "y=2 X...X", "y=3 XDXSX"]


def test_you_and_partner_swap_with_agent(layout, busy):
    text = describe_state(layout, busy, agent=1)
    lines = text.splitlines()
    you = next(i for i, line in enumerate(lines) if line.startswith("You"))
    partner = next(i for i, line in enumerate(lines) if line.startswith("Partner"))
    assert you < partner
    assert lines[you].startswith("You (agent_1, digit 1) at (3, 1)")
    assert lines[partner].startswith("Partner (agent_0, digit 0) at (1, 2)")
    assert "Timestep 12." in text  # no horizon, no time left
    with pytest.raises(ValueError, match="agent 2"):
        describe_state(layout, busy, agent=2)


@pytest.mark.parametrize(
    ("soup", "words"),
    [
        (None, "Pot at (2, 0): empty."),
        (Soup(("onion", "tomato")), "Pot at (2, 0): onion+tomato, idle, not cooking (1 more fit)."),
        (Soup(("onion",) * 3, 0, 20), "Pot at (2, 0): onion+onion+onion, cooking, 20 of 20 ticks left."),
        (Soup(("onion",) * 3, 20, 20), "Pot at (2, 0): onion+onion+onion, ready (pick up with a dish)."),
    ],
)
def test_pot_states(layout, soup, words):
    objects = {} if soup is None else {(2, 0): soup}
    state = OvercookedState(initial_state(layout).players, MappingProxyType(objects), 0, layout.orders, ())
    assert words in describe_state(layout, state)


def test_timer_text_follows_the_state(layout):
    def text(tick: int) -> str:
        soup = Soup(("onion",) * 3, tick, 20)
        state = OvercookedState(initial_state(layout).players, MappingProxyType({(2, 0): soup}), tick, layout.orders)
        return describe_state(layout, state, horizon=50)

    assert "17 of 20 ticks left" in text(3)
    assert "Timestep 3 of 50; 47 steps left." in text(3)
    assert "12 of 20 ticks left" in text(8)


def test_bonus_orders_and_values():
    layout = load_layout("counter_circuit")
    state = initial_state(layout)
    text = describe_state(layout, state)
    assert "onion+tomato (68, bonus)" in text  # (21 + 13) x 2
    assert "onion+onion+tomato (55)" in text
    assert "Bonus orders pay x2: onion+tomato." in text
    assert "Tomato dispensers: (5, 4)." in text


def test_printable_and_compact(layout, busy):
    text = describe_state(layout, busy, agent=0, horizon=400)
    assert set(text) <= set(string.printable)
    assert len(text.split()) < 250  # a few hundred tokens


def test_pure_function(layout, busy):
    assert describe_state(layout, busy, agent=1, horizon=9) == describe_state(layout, busy, agent=1, horizon=9)


def test_env_text_observation(layout):
    env = overcooked_pz.parallel_env(obs_type="text", horizon=40)
    obs, _ = env.reset()
    assert obs["agent_0"] == describe_state(env.layout, env.game_state, agent=0, horizon=40)
    assert obs["agent_1"].count("You (agent_1") == 1
    assert env.observation_space("agent_0").contains(obs["agent_0"])


def test_describe_layout():
    layout = load_layout("counter_circuit")
    text = describe_layout(layout)
    assert "Pots: (3, 0) (use from (3, 1) facing north); (5, 0) (use from (5, 1) facing north)." in text
    assert "Onion dispensers: (3, 4) (use from (3, 3) facing south)." in text
    assert "Serving cells: (4, 4)" in text
    assert "Dish dispensers: (4, 0)" in text
    assert "(2, 2)" in text.split("Counters: ")[1]
    assert "Starts: agent_0 (4, 3), agent_1 (4, 1)." in text
    assert f"{Recipe(('onion', 'tomato'))} (value 34, cooks 22 ticks)" in text
    assert set(text) <= set(string.printable)


def test_a_third_ingredient_is_described_from_its_tile_table_entry() -> None:
    tiles = STANDARD_TILES.with_ingredient(Ingredient("lettuce", "L", (90, 200, 60), (40, 120, 30), (200, 240, 180)))
    room = overcooked_pz.layout.parse_grid(
        ["XXPXX", "L1  X", "X 2 X", "XDXSX"], orders=[Recipe(("lettuce",) * 3)], tiles=tiles
    )
    state = initial_state(room)
    state = OvercookedState(state.players, MappingProxyType({(4, 1): Item("lettuce")}), 0, room.orders)
    text = describe_state(room, state)
    assert "L lettuce dispenser" in text
    assert "Lettuce dispensers: (0, 1)." in text
    assert "o/t/l/d/s onion/tomato/lettuce/dish/soup on a counter" in text
    assert "y=1 L0..l" in text
