"""Counterfactual labels on hand-made moments: the simulated best candidate, the partner model
deciding which candidates exist, the planner comparison, and the config's one-line errors."""

from __future__ import annotations

import pytest
from conftest import LIVE_ROW as KITCHEN
from conftest import live_row_state as state_with

from overcooked_pz.adaptation.candidates import Candidate, CounterfactualConfig, PartnerModel, candidates
from overcooked_pz.adaptation.labels.counterfactual import counterfactual_label, simulate
from overcooked_pz.errors import UserError
from overcooked_pz.layout import load_layout
from overcooked_pz.rules import initial_state

GREEDY = CounterfactualConfig(40, PartnerModel("greedy"))
INSTRUCTABLE = CounterfactualConfig(40, PartnerModel("instructable"))


def test_robot_blocking_the_humans_only_pot_cell_gives_way_into_the_pocket() -> None:
    label = counterfactual_label(KITCHEN, state_with((3, 1), (1, 1), "onion"), 0, GREEDY)
    assert str(label.best) == "robot_give_way((3, 2))"
    assert label.who == "self"


def test_the_chosen_candidate_earns_more_than_doing_nothing() -> None:
    label = counterfactual_label(KITCHEN, state_with((3, 1), (1, 1)), 0, INSTRUCTABLE)
    by_kind = {str(o.candidate): o for o in label.outcomes}
    assert by_kind[str(label.best)].reward > by_kind["nothing"].reward


def test_a_greedy_partner_is_never_asked_anything() -> None:
    kinds = {c.kind for c in candidates(KITCHEN, state_with((3, 1), (1, 1)), 0, GREEDY)}
    assert kinds.isdisjoint({"human_wait", "human_give_way"})


def test_an_instructable_partner_can_be_asked_to_wait_or_give_way() -> None:
    kinds = {c.kind for c in candidates(KITCHEN, state_with((3, 1), (1, 1), "onion"), 0, INSTRUCTABLE)}
    assert {"human_wait", "human_give_way"} <= kinds


def test_monta_27_asks_the_instructable_human_to_wait() -> None:
    layout = load_layout("monta_27")
    label = counterfactual_label(
        layout, initial_state(layout), 0, CounterfactualConfig(100, PartnerModel("instructable"))
    )
    assert label.best.kind == "human_wait"
    assert label.best.instruction == "Could you wait where you are for a moment?"


def test_monta_19_robot_stands_aside_for_a_greedy_human() -> None:
    layout = load_layout("monta_19")
    label = counterfactual_label(layout, initial_state(layout), 0, CounterfactualConfig(100, PartnerModel("greedy")))
    assert label.best.kind == "robot_stay"


def test_a_small_saving_keeps_doing_nothing() -> None:
    s = state_with((3, 1), (1, 1))
    stay = Candidate("robot_stay", (3, 1))
    outcome, nothing = simulate(KITCHEN, s, 0, stay, GREEDY), simulate(KITCHEN, s, 0, Candidate("nothing"), GREEDY)
    config = CounterfactualConfig(40, PartnerModel("greedy"), margin=1000.0)
    label = counterfactual_label(KITCHEN, s, 0, config, only=[Candidate("nothing"), stay])
    assert outcome.reward == nothing.reward
    assert label.best.kind == "nothing"


def test_config_errors_name_the_field() -> None:
    with pytest.raises(UserError, match=r"counterfactual\.horizon: expected a whole number >= 1, got 0"):
        CounterfactualConfig.parse({"horizon": 0})
    with pytest.raises(UserError, match=r"counterfactual: unknown field\(s\) horizn"):
        CounterfactualConfig.parse({"horizn": 40})
    with pytest.raises(UserError, match=r"counterfactual\.partner: expected a policy name"):
        CounterfactualConfig.parse({"partner": 3})


def test_a_parked_robot_the_path_planner_misses_is_labelled_by_the_simulation() -> None:
    """The robot stands on the only stand cell of the human's pot: the path planner sees no
    collision of the two greedy paths (no_adapt), the simulation sees the robot must give way."""
    from overcooked_pz.adaptation.frame import Situation
    from overcooked_pz.adaptation.labels.counterfactual import compare_with_planner
    from overcooked_pz.tasks import PICKUP_DISH, POT_INGREDIENT, Subtask

    s = state_with((3, 1), (1, 1), "onion")
    situation = Situation(KITCHEN, s, (Subtask(PICKUP_DISH, (5, 2)), Subtask(POT_INGREDIENT, (3, 0))), 0)
    agreement = compare_with_planner(situation, GREEDY)
    assert (agreement.planner, agreement.agree) == ("no_adapt", False)
    assert agreement.to_dict()["type"] == "counterfactual_self"
