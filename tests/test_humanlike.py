"""The human-paced greedy partner (baselines.humanlike), its fit, and partner populations."""

from __future__ import annotations

import math
from collections import Counter

import pytest

from baselines.greedy import GreedyAgent
from baselines.humanlike import HumanPacedGreedy, HumanPacedInstructable
from baselines.humanlike_fit import log_likelihood
from overcooked_pz import human_data
from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import parse_config
from overcooked_pz.harness.population import POPULATIONS, population_of, population_table


@pytest.fixture(scope="module")
def states():
    game = human_data.load_games("cramped_room", "train")[0]
    return game.kitchen, game.states[:200]


def _actions(policy, layout, states, seat=0):
    policy.reset(layout, seat, seed=3)
    return [policy.act(s) for s in states]


def test_at_zero_stay_and_noise_it_plays_exactly_like_greedy(states) -> None:
    layout, recorded = states
    paced = HumanPacedGreedy(stay_moving=0.0, stay_still=0.0, noise=0.0, tempo=1.0, reaction_delay=0, prefer="first")
    assert _actions(paced, layout, recorded) == _actions(GreedyAgent(), layout, recorded)


def test_stay_probability_one_always_stays(states) -> None:
    layout, recorded = states
    paced = HumanPacedGreedy(stay_moving=1.0, stay_still=1.0, noise=0.0)
    assert set(_actions(paced, layout, recorded)) == {ACTION_STAY}


def test_its_reported_distribution_sums_to_one(states) -> None:
    layout, recorded = states
    paced = HumanPacedGreedy(stay_moving=0.3, stay_still=0.6, noise=0.2)
    paced.reset(layout, 1, seed=0)
    paced.act(recorded[5])
    assert sum(paced.last_probs) == pytest.approx(1.0)


def test_it_stays_with_the_stay_probability_unless_greedy_planned_to_stay(states) -> None:
    layout, recorded = states
    paced = HumanPacedGreedy(stay_moving=0.3, stay_still=0.3, noise=0.0)
    paced.reset(layout, 0, seed=0)
    seen = set()
    for s in recorded:
        paced.act(s)
        seen.add(round(paced.last_probs[ACTION_STAY], 6))
    assert seen == {0.3, 1.0}


def test_switch_at_replaces_the_parameters_from_that_tick(states) -> None:
    layout, recorded = states
    paced = HumanPacedGreedy(stay_moving=1.0, stay_still=1.0, noise=0.0, switch_at=100,
                             then={"stay_moving": 0.0, "stay_still": 0.0})
    acts = _actions(paced, layout, recorded)
    assert set(acts[:100]) == {ACTION_STAY}


def test_after_switch_at_the_new_parameters_move_it(states) -> None:
    layout, recorded = states
    paced = HumanPacedGreedy(stay_moving=1.0, stay_still=1.0, noise=0.0, switch_at=100,
                             then={"stay_moving": 0.0, "stay_still": 0.0})
    assert set(_actions(paced, layout, recorded)[100:]) != {ACTION_STAY}


def test_unfitted_parameters_come_from_the_layout_fit(states) -> None:
    from baselines.humanlike import fitted_parameters

    layout, _ = states
    paced = HumanPacedGreedy()
    paced.reset(layout, 0, seed=0)
    assert paced.pace["stay_moving"] == fitted_parameters()["cramped_room"]["stay_moving"]


def test_a_stay_probability_above_one_is_refused() -> None:
    with pytest.raises(UserError, match="stay_still: 1.5 is not a probability"):
        HumanPacedGreedy(stay_still=1.5)


def test_an_unknown_switch_parameter_is_refused() -> None:
    with pytest.raises(UserError, match="then.compliance: unknown parameter"):
        HumanPacedGreedy(switch_at=10, then={"compliance": 0.5})


def test_the_instructable_variant_keeps_its_compliance() -> None:
    assert HumanPacedInstructable(compliance=0.25).compliance == 0.25


def test_fit_likelihood_matches_the_closed_form() -> None:
    # two ticks: the person stays and the agent planned stay; one tick: the person moved elsewhere
    counts = Counter({(False, True, True, True): 2, (False, False, False, False): 1})
    expected = (2 * math.log(0.9 + 0.1 / 6) + math.log(0.1 / 6)) / 3
    assert log_likelihood(counts, 0.5, 0.5, 0.1) == pytest.approx(expected)


def test_fit_likelihood_uses_stay_moving_after_a_pose_change() -> None:
    counts = Counter({(True, True, False, False): 1})  # pose changed, person stays, agent planned a move
    assert log_likelihood(counts, 0.25, 0.75, 0.0) == pytest.approx(math.log(0.25))


# ----------------------------------------------------------------------------- populations
def _sweep(partner) -> dict:
    return {"teams": [{"name": "GA", "partners": ["greedy", partner]}], "layouts": ["cramped_room"], "seeds": [0]}


def test_a_population_entry_expands_into_one_team_per_member() -> None:
    config = parse_config(_sweep({"population": "humanlike"}))
    assert [t.name for t in config.teams] == [f"GA@humanlike.{m}" for m in POPULATIONS["humanlike"]]


def test_a_member_team_carries_the_members_parameters() -> None:
    config = parse_config(_sweep({"population": "humanlike", "members": ["slow"]}))
    assert config.teams[0].partners[1].params == {"tempo": 0.5}


def test_an_unknown_population_is_refused_in_one_line() -> None:
    with pytest.raises(UserError, match=r"teams\[0\]\.partners\[1\]\.population: 'people' is not a population"):
        parse_config(_sweep({"population": "people"}))


def test_an_unknown_member_is_refused_in_one_line() -> None:
    with pytest.raises(UserError, match="'lazy' is not a member of humanlike"):
        parse_config(_sweep({"population": "humanlike", "members": ["lazy"]}))


def test_expanded_team_names_parse_back() -> None:
    assert population_of("MonTA+x@humanlike.noisy") == ("MonTA+x", "humanlike", "noisy")


def test_population_table_reports_the_mean_over_members() -> None:
    records = [
        {"team": "GA@humanlike.slow", "layout": "cramped_room", "clock": "paused", "score": 20.0, "seed": 0},
        {"team": "GA@humanlike.slow", "layout": "cramped_room", "clock": "paused", "score": 40.0, "seed": 1},
        {"team": "GA@humanlike.fast", "layout": "cramped_room", "clock": "paused", "score": 90.0, "seed": 0},
    ]
    table = population_table(records)
    assert "60.0 [30.0, 90.0] (2)" in table  # members' means 30 and 90


def test_a_fit_file_of_your_own_sets_the_unset_parameters(states, tmp_path) -> None:
    layout, _ = states
    fit = tmp_path / "fit.json"
    fit.write_text('{"layouts": {"global": {"stay_still": 0.25}}}')
    paced = HumanPacedGreedy(fit=str(fit))
    paced.reset(layout, 0, seed=0)
    assert paced.pace["stay_still"] == 0.25


def test_a_fit_file_that_is_not_json_is_refused_in_one_line(tmp_path) -> None:
    fit = tmp_path / "fit.json"
    fit.write_text("stay_still = 0.25")
    with pytest.raises(UserError, match="fit.json: not JSON"):
        HumanPacedGreedy(fit=str(fit))


def test_the_report_carries_the_population_table(tmp_path) -> None:
    from overcooked_pz.harness.report import write_report

    records = [
        {"team": f"GA@humanlike.{m}", "layout": "cramped_room", "clock": "paused", "score": s, "seed": 0,
         "fluency": None, "deliveries": 0, "collisions": 0, "blocked_steps": 0, "stuck_steps": 0, "adaptations": 0,
         "instructions": 0, "partners": []}
        for m, s in (("slow", 20.0), ("fast", 60.0))
    ]
    report = write_report(records, tmp_path / "report")
    assert "| GA | cramped_room | 20.0 (1) | 60.0 (1) | 40.0 [20.0, 60.0] (2) |" in report.table
