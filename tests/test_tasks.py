"""The recipe-DAG task model on tiny inline kitchens and hand-built states."""

from __future__ import annotations

from types import MappingProxyType

import networkx as nx
import pytest

from overcooked_pz.constants import ACTION_INTERACT, ACTION_STAY, NORTH, SOUTH, WEST, Pos
from overcooked_pz.layout import Layout, parse_grid
from overcooked_pz.recipes import Recipe
from overcooked_pz.rules import initial_state, step
from overcooked_pz.state import ONION_ITEM, Item, Obj, OvercookedState, PlayerState, Soup
from overcooked_pz.tasks import (
    SUBTASK_KINDS,
    Subtask,
    dag_frontier,
    greedy_plan,
    greedy_subtask,
    ingredient_needs,
    optimal_assignment,
    recipe_dag,
    subtask_done,
    subtasks_conflict,
    valid_subtasks,
)

ONION3 = Recipe(("onion",) * 3)
# (0,0)X (1,0)X (2,0)P (3,0)X (4,0)X / (0,1)O floor (1,1)-(3,1) (4,1)O / (1,3)D (3,3)S
KITCHEN = parse_grid(["XXPXX", "O  2O", "X1  X", "XDXSX"], orders=[ONION3])
POT: Pos = (2, 0)
ONION, TOMATO, DISH = Item("onion"), Item("tomato"), Item("dish")
READY = Soup(("onion",) * 3, 20, 20)
COOKING = Soup(("onion",) * 3, 5, 20)


def make_state(
    layout: Layout,
    p0: Pos = (1, 2),
    p1: Pos = (3, 1),
    held: tuple[Obj | None, Obj | None] = (None, None),
    objects: dict[Pos, Obj] | None = None,
    facing: tuple[Pos, Pos] = (NORTH, NORTH),
) -> OvercookedState:
    players = (PlayerState(p0, facing[0], held[0]), PlayerState(p1, facing[1], held[1]))
    return OvercookedState(players, MappingProxyType(objects or {}), 0, layout.orders, layout.bonus_orders)


def kinds(subtasks: list[Subtask]) -> set[str]:
    return {s.kind for s in subtasks}


# ------------------------------------------------------------------ Subtask text


@pytest.mark.parametrize("kind", SUBTASK_KINDS)
def test_subtask_text_round_trips(kind: str) -> None:
    for subtask in (Subtask(kind), Subtask(kind, (2, 0))):
        assert Subtask.parse(str(subtask)) == subtask


def test_subtask_text_is_readable_and_parse_is_lenient() -> None:
    assert str(Subtask("pickup_onion")) == "pickup onion"
    assert str(Subtask("pot_ingredient", (2, 0))) == "pot ingredient into pot at (2, 0)"
    assert Subtask.parse("  Pot_Ingredient into pot at [2, 0]. ") == Subtask("pot_ingredient", (2, 0))
    assert Subtask.parse("start cooking the pot at (2,0)") == Subtask("start_cooking", (2, 0))
    assert Subtask.parse("pickup onion") == Subtask("pickup_onion")
    with pytest.raises(ValueError, match="not a subtask"):
        Subtask.parse("juggle onions")
    with pytest.raises(ValueError, match=r"unknown subtask kind 'juggle' \(known: pickup_onion, pickup_tomato, "):
        Subtask("juggle")


# ------------------------------------------------------------------ valid subtasks


def test_valid_empty_hands_empty_kitchen_is_ingredient_pickups() -> None:
    valid = valid_subtasks(KITCHEN, make_state(KITCHEN), 0)
    assert set(valid) == {Subtask("pickup_onion", (0, 1)), Subtask("pickup_onion", (4, 1))}


def test_valid_empty_hands_adds_dish_start_and_counter_items() -> None:
    state = make_state(KITCHEN, objects={POT: Soup(("onion",) * 3), (0, 2): DISH})
    valid = valid_subtasks(KITCHEN, state, 0)
    assert Subtask("pickup_dish", (1, 3)) in valid
    assert Subtask("start_cooking", POT) in valid
    assert Subtask("pickup_item", (0, 2)) in valid
    assert "start_cooking" not in kinds(valid_subtasks(KITCHEN, state, 0, old_dynamics=True))


def test_valid_start_cooking_needs_an_ordered_soup() -> None:
    one_onion = make_state(KITCHEN, objects={POT: Soup(("onion",))})
    assert "start_cooking" not in kinds(valid_subtasks(KITCHEN, one_onion, 0))
    anything = parse_grid(["XXPXX", "O  2O", "X1  X", "XDXSX"])  # every recipe ordered
    state = make_state(anything, objects={POT: Soup(("onion",))})
    assert Subtask("start_cooking", POT) in valid_subtasks(anything, state, 0)


def test_valid_holding_ingredient() -> None:
    state = make_state(KITCHEN, held=(ONION, None), objects={(0, 2): DISH})
    valid = valid_subtasks(KITCHEN, state, 0)
    assert Subtask("pot_ingredient", POT) in valid
    assert Subtask("drop_item", (4, 2)) in valid
    assert Subtask("drop_item", (0, 2)) not in valid
    assert kinds(valid) == {"pot_ingredient", "drop_item"}
    full = make_state(KITCHEN, held=(ONION, None), objects={POT: COOKING})
    assert kinds(valid_subtasks(KITCHEN, full, 0)) == {"drop_item"}
    tomato = make_state(KITCHEN, held=(TOMATO, None))  # onion soup only: a tomato ruins it
    assert kinds(valid_subtasks(KITCHEN, tomato, 0)) == {"drop_item"}


def test_valid_holding_dish_and_soup() -> None:
    idle = make_state(KITCHEN, held=(DISH, None), objects={POT: Soup(("onion",))})
    assert kinds(valid_subtasks(KITCHEN, idle, 0)) == {"drop_item"}
    for soup in (COOKING, READY):
        state = make_state(KITCHEN, held=(DISH, None), objects={POT: soup})
        assert Subtask("serve_soup", POT) in valid_subtasks(KITCHEN, state, 0)
    plated = make_state(KITCHEN, held=(READY, None))
    assert kinds(valid_subtasks(KITCHEN, plated, 0)) == {"deliver_soup", "drop_item"}
    assert Subtask("deliver_soup", (3, 3)) in valid_subtasks(KITCHEN, plated, 0)


def test_valid_respects_reach_in_split_kitchens() -> None:
    split = parse_grid(["XXXPX", "O X1P", "O2X X", "D X X", "XXXSX"], orders=[ONION3])
    state = make_state(split, p0=(3, 1), p1=(1, 2))
    assert valid_subtasks(split, state, 0) == []  # the pot side has no dispenser
    assert kinds(valid_subtasks(split, state, 1)) == {"pickup_onion"}


# ------------------------------------------------------------------ conflicts


def conflict_kind(state: OvercookedState, a: Subtask, b: Subtask) -> str | None:
    c = subtasks_conflict(KITCHEN, state, a, b)
    if c is not None:
        assert c.reason
        assert c.goals == (a, b)
    return None if c is None else c.kind


def test_conflict_same_pot_slot() -> None:
    put = Subtask("pot_ingredient", POT)
    two_in = make_state(KITCHEN, held=(ONION, ONION), objects={POT: Soup(("onion", "onion"))})
    assert conflict_kind(two_in, put, put) == "same_pot_slot"
    one_in = make_state(KITCHEN, held=(ONION, ONION), objects={POT: Soup(("onion",))})
    assert conflict_kind(one_in, put, put) is None


def test_conflict_same_last_ingredient() -> None:
    a, b = Subtask("pickup_onion", (0, 1)), Subtask("pickup_onion", (4, 1))
    assert conflict_kind(make_state(KITCHEN, objects={POT: Soup(("onion", "onion"))}), a, b) == "same_last_ingredient"
    assert conflict_kind(make_state(KITCHEN, objects={POT: Soup(("onion",))}), a, b) is None


def test_conflict_same_soup_and_two_dishes() -> None:
    serve = Subtask("serve_soup", POT)
    assert conflict_kind(make_state(KITCHEN, held=(DISH, DISH), objects={POT: READY}), serve, serve) == "same_soup"
    dish = Subtask("pickup_dish", (1, 3))
    assert conflict_kind(make_state(KITCHEN, objects={POT: COOKING}), dish, dish) == "two_dishes"
    two_pots = parse_grid(["XPPXX", "O  2O", "X1  X", "XDXSX"], orders=[ONION3])
    state = make_state(two_pots, objects={(1, 0): COOKING, (2, 0): READY})
    assert subtasks_conflict(two_pots, state, dish, dish) is None


def test_conflict_same_delivery_and_others() -> None:
    deliver = Subtask("deliver_soup", (3, 3))
    assert conflict_kind(make_state(KITCHEN, held=(READY, None)), deliver, deliver) == "same_delivery"
    assert conflict_kind(make_state(KITCHEN, held=(READY, READY)), deliver, deliver) is None
    start, put = Subtask("start_cooking", POT), Subtask("pot_ingredient", POT)
    state = make_state(KITCHEN, held=(None, ONION), objects={POT: Soup(("onion", "onion"))})
    assert conflict_kind(state, start, start) == "same_start"
    assert conflict_kind(state, start, put) == "pot_started"
    drop = Subtask("drop_item", (0, 2))
    assert conflict_kind(state, drop, drop) == "same_counter"
    assert conflict_kind(state, Subtask("pickup_dish", (1, 3)), put) is None
    assert subtasks_conflict(KITCHEN, state, None, put) is None


# ------------------------------------------------------------------ the DAG


def test_dag_order_and_done_flags() -> None:
    state = make_state(KITCHEN, held=(ONION, None), objects={POT: Soup(("onion",))})
    dag = recipe_dag(KITCHEN, state)
    assert nx.is_directed_acyclic_graph(dag)
    order = [dag.nodes[n]["subtask"].kind for n in nx.topological_sort(dag)]
    assert order.index("start_cooking") < order.index("serve_soup") < order.index("deliver_soup")
    for n in dag.nodes:
        if n[0] == "pot_ingredient":
            assert nx.has_path(dag, ("pickup_onion", POT, n[2]), n)
            assert nx.has_path(dag, n, ("start_cooking", POT, 0))
    assert nx.has_path(dag, ("pickup_dish", POT, 0), ("serve_soup", POT, 0))
    done = {n for n, d in dag.nodes(data=True) if d["done"]}
    assert done == {("pickup_onion", POT, 0), ("pot_ingredient", POT, 0), ("pickup_onion", POT, 1)}
    assert set(dag_frontier(dag)) == {Subtask("pickup_onion"), Subtask("pot_ingredient", POT), Subtask("pickup_dish")}


def test_dag_cooking_pot_and_plated_soup() -> None:
    dag = recipe_dag(KITCHEN, make_state(KITCHEN, held=(READY, DISH), objects={POT: COOKING}))
    assert dag.nodes[("start_cooking", POT, 0)]["done"]
    assert dag.nodes[("pickup_dish", POT, 0)]["done"]
    assert set(dag_frontier(dag)) == {Subtask("serve_soup", POT), Subtask("deliver_soup")}
    assert "start_cooking" not in {n[0] for n in recipe_dag(KITCHEN, make_state(KITCHEN), old_dynamics=True)}


def test_ingredient_needs_count_what_partners_carry() -> None:
    state = make_state(KITCHEN, held=(None, ONION), objects={POT: Soup(("onion",))})
    assert ingredient_needs(KITCHEN, state, exclude=0)["onion"] == 1
    assert ingredient_needs(KITCHEN, state, exclude=1)["onion"] == 2


def test_ingredient_needs_answers_are_the_callers_to_change() -> None:
    state = make_state(KITCHEN, objects={POT: Soup(("onion",))})
    ingredient_needs(KITCHEN, state)["onion"] += 5  # the layout remembers the answer; the caller's copy is its own
    assert ingredient_needs(KITCHEN, state)["onion"] == 2


def test_ingredient_needs_remembered_for_one_hand_are_not_given_for_another() -> None:
    empty = make_state(KITCHEN, objects={POT: Soup(("onion",))})
    holding = make_state(KITCHEN, held=(None, ONION), objects={POT: Soup(("onion",))})
    assert (ingredient_needs(KITCHEN, empty)["onion"], ingredient_needs(KITCHEN, holding)["onion"]) == (2, 1)


# ------------------------------------------------------------------ assignment


def test_optimal_assignment_sends_the_nearer_agent_for_the_dish() -> None:
    # player 0 stands next to the dish dispenser (1, 3), player 1 across the kitchen
    near0 = make_state(KITCHEN, p0=(1, 2), p1=(3, 1), objects={POT: READY})
    best = optimal_assignment(KITCHEN, near0)
    assert best.goals[0] == Subtask("pickup_dish", (1, 3))
    assert best.goals[1] != Subtask("pickup_dish", (1, 3))
    assert best.cost == min(c for _, c in best.alternatives)
    far0 = make_state(KITCHEN, p0=(3, 1), p1=(1, 2), objects={POT: READY})
    assert optimal_assignment(KITCHEN, far0).goals[1] == Subtask("pickup_dish", (1, 3))


def test_optimal_assignment_skips_conflicting_pairs() -> None:
    state = make_state(KITCHEN, objects={POT: READY})
    for pair, _ in optimal_assignment(KITCHEN, state).alternatives:
        assert subtasks_conflict(KITCHEN, state, *pair) is None
    full = optimal_assignment(KITCHEN, make_state(KITCHEN))
    assert full.cost < 200
    assert len(full.alternatives) >= 2


# ------------------------------------------------------------------ completion and plans


def run_plan(layout: Layout, state: OvercookedState, agent: int, subtask: Subtask) -> tuple[OvercookedState, bool]:
    plan = greedy_plan(layout, state, agent, subtask)
    assert plan is not None
    assert plan.actions[-1] == ACTION_INTERACT
    done = False
    for action in plan.actions:
        joint = [ACTION_STAY, ACTION_STAY]
        joint[agent] = action
        after, _ = step(layout, state, joint)
        assert not done
        done = subtask_done(layout, state, after, agent, subtask)
        state = after
    return state, done


def test_subtask_done_along_a_whole_soup() -> None:
    state = make_state(KITCHEN, objects={POT: Soup(("onion", "onion"))})
    for subtask in (
        Subtask("pickup_onion", (0, 1)),
        Subtask("pot_ingredient", POT),
        Subtask("start_cooking", POT),
        Subtask("pickup_dish"),
    ):
        state, done = run_plan(KITCHEN, state, 0, subtask)
        assert done, subtask
    for _ in range(20):
        state, _ = step(KITCHEN, state, [ACTION_STAY, ACTION_STAY])
    for subtask in (
        Subtask("serve_soup", POT),
        Subtask("drop_item", (0, 2)),
        Subtask("pickup_item", (0, 2)),
        Subtask("deliver_soup"),
    ):
        state, done = run_plan(KITCHEN, state, 0, subtask)
        assert done, subtask


def test_subtask_done_is_false_for_other_changes() -> None:
    before = make_state(KITCHEN, p0=(1, 1), facing=(WEST, NORTH))
    after, _ = step(KITCHEN, before, [ACTION_INTERACT, ACTION_STAY])
    assert subtask_done(KITCHEN, before, after, 0, Subtask("pickup_onion", (0, 1)))
    assert not subtask_done(KITCHEN, before, after, 0, Subtask("pickup_onion", (4, 1)))
    assert not subtask_done(KITCHEN, before, after, 0, Subtask("pickup_dish"))
    assert not subtask_done(KITCHEN, before, after, 1, Subtask("pickup_onion"))


def test_greedy_plan_avoids_the_partner_when_asked() -> None:
    corridor = parse_grid(["XXXXXX", "O1  2P", "X    X", "XXDXSX"], orders=[ONION3])
    state = make_state(corridor, p0=(1, 1), p1=(3, 1), held=(ONION, None), facing=(SOUTH, NORTH))
    through = greedy_plan(corridor, state, 0, Subtask("pot_ingredient"))
    around = greedy_plan(corridor, state, 0, Subtask("pot_ingredient"), avoid_partner=True)
    assert through is not None
    assert around is not None
    assert (3, 1) in through.cells
    assert (3, 1) not in around.cells
    assert around.cost > through.cost


def test_greedy_subtask_rules() -> None:
    assert greedy_subtask(KITCHEN, make_state(KITCHEN), 0).kind == "pickup_onion"
    cooking = make_state(KITCHEN, objects={POT: COOKING})
    assert greedy_subtask(KITCHEN, cooking, 0) == Subtask("pickup_dish", (1, 3))
    partner_dish = make_state(KITCHEN, held=(None, DISH), objects={POT: COOKING})
    assert greedy_subtask(KITCHEN, partner_dish, 0) is None  # nothing useful left to do
    full = make_state(KITCHEN, objects={POT: Soup(("onion",) * 3)})
    assert greedy_subtask(KITCHEN, full, 0) == Subtask("start_cooking", POT)
    holding = make_state(KITCHEN, held=(READY, None))
    assert greedy_subtask(KITCHEN, holding, 0) == Subtask("deliver_soup", (3, 3))


def test_one_slot_left_conflicts_when_two_ingredients_head_for_the_last_useful_slot() -> None:
    """The paper's subtask frames: "pickup tomato" vs "pickup onion", "pickup onion" vs "pot ingredient"."""
    room = parse_grid(
        ["XXPXX", "O  2T", "X1  X", "XDXSX"], orders=[Recipe(("onion",) * 3), Recipe(("onion", "onion", "tomato"))]
    )
    start = initial_state(room)

    def with_pot(*ingredients: str, partner_holds=None) -> OvercookedState:
        players = (start.players[0], PlayerState(start.players[1].position, (0, -1), partner_holds))
        return OvercookedState(
            players, MappingProxyType({(2, 0): Soup(ingredients)}), 0, start.all_orders, start.bonus_orders
        )

    onion, tomato = Subtask("pickup_onion", (0, 1)), Subtask("pickup_tomato", (4, 1))
    conflict = subtasks_conflict(room, with_pot("onion", "onion"), tomato, onion)
    assert conflict is not None
    assert conflict.kind == "one_slot_left"
    carried = subtasks_conflict(
        room, with_pot("onion", "onion", partner_holds=ONION_ITEM), onion, Subtask("pot_ingredient", (2, 0))
    )
    assert carried is not None
    assert carried.kind == "one_slot_left"
    assert subtasks_conflict(room, with_pot("onion"), tomato, onion) is None  # two slots: both fit
