"""Live situations: each kind in a tiny inline kitchen, with its oracle label and instruction."""

from __future__ import annotations

from conftest import LIVE_ROW, live_row_state

from overcooked_pz.adaptation.labels.live import live_situations, standin_goal
from overcooked_pz.tasks import DROP_ITEM, PICKUP_DISH, PICKUP_ONION, POT_INGREDIENT, Subtask

KITCHEN = LIVE_ROW
POT = Subtask(POT_INGREDIENT, (3, 0))
DISH = Subtask(PICKUP_DISH, (5, 2))
ONION = Subtask(PICKUP_ONION, (1, 2))


state_with = live_row_state


def kinds(labels: list) -> list[str]:
    return [lab.kind for lab in labels]


def test_robot_on_the_only_stand_cell_of_the_humans_pot_steps_aside() -> None:
    s = state_with((3, 1), (1, 1), "onion")
    labels = live_situations(KITCHEN, s, 0, (DISH, POT))
    lab = next(lab for lab in labels if lab.kind == "blocks_stand")
    assert (lab.adapting, lab.cell, lab.instruction) == ("robot", (3, 2), "I will adapt to location [3, 2]")


def test_robot_inside_the_corridor_the_human_must_cross_steps_into_the_pocket() -> None:
    s = state_with((3, 1), (1, 1))
    labels = live_situations(KITCHEN, s, 0, (Subtask(PICKUP_DISH, (5, 2)), DISH))
    assert kinds(labels) == ["corridor"]
    assert (labels[0].adapting, labels[0].cell) == ("robot", (3, 2))


def test_human_in_front_of_the_robots_pot_is_asked_to_adapt() -> None:
    s = state_with((2, 1), (3, 1))
    labels = live_situations(KITCHEN, s, 0, (POT, DISH))
    lab = next(lab for lab in labels if lab.kind == "interact_blocked")
    assert (lab.adapting, lab.instruction) == ("human", f"Could you adapt to location [{lab.cell[0]}, {lab.cell[1]}]?")


def test_a_stall_with_both_goals_is_a_deadlock_the_robot_resolves() -> None:
    s = state_with((3, 2), (1, 1))
    labels = live_situations(KITCHEN, s, 0, (DISH, ONION), stalled=10)
    assert [(lab.kind, lab.adapting, lab.cell) for lab in labels] == [("deadlock", "robot", (3, 1))]


def test_no_stall_no_deadlock() -> None:
    s = state_with((3, 2), (1, 1))
    assert live_situations(KITCHEN, s, 0, (DISH, ONION), stalled=2) == []


def test_idle_robot_on_the_humans_way_steps_into_a_pocket() -> None:
    s = state_with((3, 1), (1, 1))
    labels = live_situations(KITCHEN, s, 0, (None, DISH))
    assert [(lab.kind, lab.cell) for lab in labels if lab.kind == "idle_robot"] == [("idle_robot", (3, 2))]


def test_idle_robot_off_the_way_takes_its_cheapest_job() -> None:
    s = state_with((4, 1), (1, 1))
    labels = live_situations(KITCHEN, s, 0, (None, Subtask(POT_INGREDIENT, (3, 0))))
    idle = [lab for lab in labels if lab.kind == "idle_robot"]
    assert idle[0].subtask == standin_goal(KITCHEN, s, 0)


def test_standin_goal_of_a_player_holding_an_item_is_a_real_subtask() -> None:
    s = state_with((4, 1), (1, 1), "onion")
    goal = standin_goal(KITCHEN, s, 1)
    assert getattr(goal, "kind", None) in {POT_INGREDIENT, DROP_ITEM}
