"""Bootstrap intervals and significance marks on synthetic per-seed records."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from overcooked_pz.errors import UserError
from overcooked_pz.harness.intervals import bootstrap_interval, compare
from overcooked_pz.harness.report import interval_table, write_report


def _records(team: str, layout: str, scores: list[float], fluency: float = 0.5) -> list[dict]:
    return [
        {"team": team, "clock": "paused", "layout": layout, "seed": s, "score": x, "fluency": fluency}
        for s, x in enumerate(scores)
    ]


def test_bootstrap_interval_brackets_the_mean_and_is_seeded() -> None:
    xs = [0.0, 20.0, 20.0, 40.0, 60.0, 60.0, 80.0, 100.0, 100.0, 120.0]
    lo, hi = bootstrap_interval(xs, seed=3)
    assert lo < 60.0 < hi
    assert bootstrap_interval(xs, seed=3) == (lo, hi)


def test_bootstrap_interval_width_matches_the_normal_approximation() -> None:
    xs = [float(v) for v in range(0, 200, 10)]  # mean 95, sd 59.2, n 20: se 13.2
    lo, hi = bootstrap_interval(xs, seed=0)
    assert hi - lo == pytest.approx(2 * 1.96 * 13.2 * (19 / 20) ** 0.5, rel=0.15)


def test_bootstrap_interval_of_identical_scores_is_that_score() -> None:
    assert bootstrap_interval([40.0, 40.0, 40.0]) == (40.0, 40.0)


def test_compare_marks_a_clear_paired_difference() -> None:
    base = {s: 20.0 * (s % 3) for s in range(10)}
    better = {s: v + 40.0 for s, v in base.items()}
    result = compare(better, base)
    assert result.mark == "▲"
    assert result.p_value == pytest.approx(2 / 1024)


def test_compare_does_not_mark_seed_noise() -> None:
    base = {s: [0.0, 20.0, 40.0][s % 3] for s in range(9)}
    noisy = {s: base[s] + (20.0 if s % 2 else -20.0) for s in range(9)}
    assert compare(noisy, base).mark == ""


def test_compare_unpaired_when_seeds_differ_marks_worse_team() -> None:
    base = {s: 100.0 + s for s in range(8)}
    worse = {s + 100: float(s) for s in range(8)}
    result = compare(worse, base)
    assert (result.paired, result.mark) == (False, "▼")


def test_interval_table_marks_only_the_significant_team() -> None:
    records = (
        _records("GA+GA", "L0", [0, 20, 40, 0, 20, 40, 0, 20, 40, 0])
        + _records("MonTA+GA", "L0", [60, 80, 100, 60, 80, 100, 60, 80, 100, 60])
        + _records("SAA+GA", "L0", [20, 0, 40, 20, 0, 40, 0, 20, 40, 20])
    )
    table = interval_table(records, baseline="GA+GA")
    rows = {line.split("|")[1].strip(): line for line in table.splitlines() if line.startswith("|")}
    assert re.search(r"\| 78\.0 \[\d+\.\d, \d+\.\d\] \(10\)▲ \|", rows["MonTA+GA"])
    assert "▲" not in rows["SAA+GA"] + rows["GA+GA"]


def test_interval_table_names_a_missing_baseline() -> None:
    with pytest.raises(UserError, match=r"--baseline: no team 'joint' in the results \(teams: GA\+GA\)"):
        interval_table(_records("GA+GA", "L0", [1, 2]), baseline="joint")


def test_report_writes_the_fluency_scatter_for_four_layouts(tmp_path: Path) -> None:
    records = [r for k in range(4) for r in _records("GA+GA", f"L{k}", [10.0 * k, 10.0 * k + 5], fluency=0.2 * k)]
    report = write_report(records, tmp_path)
    assert (tmp_path / "score_against_fluency.png") in report.files
