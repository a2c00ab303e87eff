"""The "share of <ceiling>" table: every team's mean score as a percentage of the ceiling team's,
named by the sweep config (``report: {ceiling: TEAM}``) or ``report --ceiling``."""

from __future__ import annotations

from typing import Any

import pytest

from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import parse_config
from overcooked_pz.harness.report import share_table, summarize_scores


def rec(team: str, layout: str, score: float, seed: int = 0) -> dict[str, Any]:
    return {"team": team, "clock": "paused", "layout": layout, "score": score, "seed": seed, "fluency": 0.5}


RECORDS = [
    rec("joint", "a", 200),
    rec("joint", "a", 200, 1),
    rec("GA+GA", "a", 100),
    rec("GA+GA", "a", 50, 1),
    rec("joint", "b", 0),
    rec("GA+GA", "b", 40),
]


def test_share_is_the_mean_over_the_ceilings_mean() -> None:
    table = share_table(summarize_scores(RECORDS), "joint")
    row_a = next(line for line in table.splitlines() if line.startswith("| a "))
    assert [c.strip() for c in row_a.strip("|").split("|")] == ["a", "100%", "38%"]


def test_a_ceiling_of_zero_has_no_share() -> None:
    table = share_table(summarize_scores(RECORDS), "joint")
    row_b = next(line for line in table.splitlines() if line.startswith("| b "))
    assert [c.strip() for c in row_b.strip("|").split("|")] == ["b", "-", "-"]


def test_unknown_ceiling_team_is_one_clear_line() -> None:
    with pytest.raises(UserError, match="ceiling: no team named 'jiont'"):
        share_table(summarize_scores(RECORDS), "jiont")


def test_sweep_config_names_its_ceiling_team() -> None:
    teams = [{"name": "GA+GA", "partners": ["greedy", "greedy"]}, {"name": "joint", "partners": ["joint", "joint"]}]
    assert parse_config({"teams": teams, "report": {"ceiling": "joint"}}).ceiling == "joint"
    with pytest.raises(UserError, match=r"report.ceiling: 'jont' is not a team of this sweep"):
        parse_config({"teams": teams, "report": {"ceiling": "jont"}})
