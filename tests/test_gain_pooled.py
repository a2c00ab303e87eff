"""The adaptation gain with a partner population pooled per kitchen (``report --gain --pool-population``)."""

from __future__ import annotations

import argparse
from typing import Any

import pytest

from overcooked_pz.cli.report import comparison_sections, gain_settings
from overcooked_pz.errors import UserError
from overcooked_pz.harness.gain import episode_scores, paired
from overcooked_pz.harness.population import POOLED_SEED, pooled_records


def _record(team: str, layout: str, seed: int, score: float) -> dict[str, Any]:
    return {"team": team, "clock": "paused", "layout": layout, "seed": seed, "score": score, "fluency": 0.3,
            "partners": [{"name": "monta", "params": {}}, {"name": "humanlike", "params": {}}]}


def _records() -> list[dict[str, Any]]:
    """Two kitchens, two members (paced, switching), one seed: M wins 40 with paced, 0 with switching."""
    out = []
    for layout in ("a", "b"):
        for member, gain in (("paced", 40.0), ("switching", 0.0)):
            out.append(_record(f"M@humanlike.{member}", layout, 0, 100.0 + gain))
            out.append(_record(f"A@humanlike.{member}", layout, 0, 100.0))
    return out


def test_pooled_records_name_each_member_team_by_its_base() -> None:
    assert sorted({r["team"] for r in pooled_records(_records())}) == ["A", "M"]


def test_pooled_records_keep_one_episode_key_per_member_and_seed() -> None:
    seeds = sorted({r["seed"] for r in pooled_records(_records()) if r["team"] == "M" and r["layout"] == "a"})
    assert seeds == [0, list(("paced", "slow", "fast", "noisy", "stubborn", "compliant", "switching")).index("switching") * POOLED_SEED]


def test_the_pooled_gain_is_the_mean_over_members_per_kitchen() -> None:
    scores = episode_scores(pooled_records(_records()))
    gain = paired(scores[("M", "paused")], scores[("A", "paused")])
    assert (gain.difference, gain.kitchens, gain.episodes) == (20.0, 2, 4)


def test_records_of_other_teams_pass_unchanged() -> None:
    plain = _record("GA+GA", "a", 3, 50.0)
    assert pooled_records([plain]) == [plain]


def test_a_fluency_rule_without_two_teams_is_one_line() -> None:
    with pytest.raises(UserError, match=r"--fluency-rule: expected BELOW,OTHERWISE \(two team names\), got 'park'"):
        gain_settings(_records(), [], "park")


def test_the_fluency_rule_option_names_the_rules_teams() -> None:
    rule = gain_settings(_records(), [], "park+HL,GA+HL").rule
    assert (rule.below, rule.otherwise) == ("park+HL", "GA+HL")


def _comparison_args(**given: Any) -> argparse.Namespace:
    defaults = {"share_of": None, "paired_over_layouts": [], "upper_bounds": False, "bound": [], "gain": False,
                "ablation": [], "fluency_rule": None, "seed": 0, "pool_population": True}
    return argparse.Namespace(**{**defaults, **given})


def test_paired_over_layouts_names_population_base_teams_when_pooled() -> None:
    (text,) = comparison_sections(_records(), _comparison_args(paired_over_layouts=[("M", "A")]))
    assert "- paused, n=2 layouts: +20.0 [+20.0, +20.0]; M 120.0" in text


def test_paired_over_layouts_without_pooling_refuses_a_base_team() -> None:
    with pytest.raises(UserError, match=r"--paired-over-layouts: no team 'M' in the results"):
        comparison_sections(_records(), _comparison_args(paired_over_layouts=[("M", "A")], pool_population=False))
