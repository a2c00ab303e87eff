"""Share of a reference team (paired ratio of means), teams paired over layouts, the upper-bound
check, and their ``overcooked-pz report`` options; the bootstrap is cross-checked against scipy."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from overcooked_pz.cli import main
from overcooked_pz.errors import UserError
from overcooked_pz.harness.bounds import UPPER_BOUNDS, Bound, bound_report, parse_bound
from overcooked_pz.harness.comparisons import paired_over_layouts, share, share_of_table
from overcooked_pz.harness.intervals import bootstrap_interval, ratio_interval

# Ten seeds of two teams whose scores move together (the seed fixes the partner): the robot team
# scores about 20 below the reference on each seed.
REFERENCE = [180.0, 200.0, 140.0, 220.0, 160.0, 190.0, 130.0, 210.0, 170.0, 150.0]
TEAM = [158.0, 184.0, 118.0, 196.0, 142.0, 172.0, 108.0, 194.0, 146.0, 132.0]


def _records(team: str, layout: str, scores: list[float], clock: str = "paused", fluency: float = 0.5) -> list[dict]:
    return [
        {"team": team, "clock": clock, "layout": layout, "seed": s, "score": x, "fluency": fluency}
        for s, x in enumerate(scores)
    ]


def _scipy_interval(samples: tuple[list[float], ...], statistic, seed: int, paired: bool = False) -> tuple[float, float]:
    np = pytest.importorskip("numpy")
    stats = pytest.importorskip("scipy.stats")
    result = stats.bootstrap(
        samples,
        statistic,
        paired=paired,
        vectorized=False,
        method="percentile",
        n_resamples=10_000,
        random_state=np.random.default_rng(seed),
    )
    return float(result.confidence_interval.low), float(result.confidence_interval.high)


def test_paired_ratio_interval_matches_scipy_paired_bootstrap() -> None:
    ours = ratio_interval(TEAM, REFERENCE, seed=0)
    theirs = _scipy_interval((TEAM, REFERENCE), lambda a, b: sum(a) / sum(b), seed=0, paired=True)
    width = theirs[1] - theirs[0]
    assert ours == pytest.approx(theirs, abs=0.1 * width)


def test_paired_ratio_interval_is_narrower_than_resampling_the_teams_apart() -> None:
    """Pairing is what makes the interval tight: scipy's unpaired bootstrap of the same ratio is
    several times wider (a bootstrap that forgot the pairs would match that one instead)."""
    lo, hi = ratio_interval(TEAM, REFERENCE, seed=0)
    unpaired = _scipy_interval((TEAM, REFERENCE), lambda a, b: sum(a) / len(a) / (sum(b) / len(b)), seed=0)
    assert 3 * (hi - lo) < unpaired[1] - unpaired[0]


def test_mean_interval_matches_scipy_percentile_bootstrap() -> None:
    ours = bootstrap_interval(REFERENCE, seed=0)
    theirs = _scipy_interval((REFERENCE,), lambda a: sum(a) / len(a), seed=0)
    assert ours == pytest.approx(theirs, abs=0.1 * (theirs[1] - theirs[0]))


def test_ratio_interval_of_a_reference_scoring_zero_is_none() -> None:
    assert ratio_interval([10.0, 20.0], [0.0, 0.0]) is None


def test_ratio_interval_refuses_unpaired_lengths() -> None:
    with pytest.raises(ValueError, match="equal length"):
        ratio_interval([1.0, 2.0], [1.0])


def test_share_pairs_on_the_seeds_both_played() -> None:
    result = share({0: 50.0, 1: 100.0, 2: 999.0}, {0: 100.0, 1: 100.0})
    assert (result.value, result.n) == (0.75, 2)


def test_share_of_table_gives_the_ratio_of_means_with_its_interval() -> None:
    records = _records("oracle", "a", REFERENCE) + _records("robot", "a", TEAM)
    lo, hi = ratio_interval(TEAM, REFERENCE, seed=0)
    row = next(line for line in share_of_table(records, "oracle").splitlines() if line.startswith("| robot"))
    value = f"{100 * sum(TEAM) / sum(REFERENCE):.0f}% [{100 * lo:.0f}, {100 * hi:.0f}] (10)"
    assert row == f"| robot | {value} | {value} |"


def test_share_over_all_layouts_sums_each_seed_over_layouts() -> None:
    records = (
        _records("oracle", "a", [100.0, 100.0])
        + _records("oracle", "b", [0.0, 0.0])
        + _records("robot", "a", [50.0, 50.0])
        + _records("robot", "b", [50.0, 50.0])
    )
    row = next(line for line in share_of_table(records, "oracle").splitlines() if line.startswith("| robot"))
    # a: 50% of the oracle; b: the oracle scores 0 (no share); both: 100 of 100 summed per seed
    assert row.replace(" ", "") == "|robot|50%(2)|-|100%(2)|"


def test_share_of_a_missing_team_is_one_line_naming_the_teams() -> None:
    with pytest.raises(UserError, match=r"^--share-of: no team 'MonTA' in the results \(teams: GA\+GA\)$"):
        share_of_table(_records("GA+GA", "a", [1.0]), "MonTA")


def test_paired_over_layouts_resamples_the_per_layout_differences() -> None:
    means_a, means_b = [100.0, 140.0, 60.0, 200.0], [90.0, 100.0, 70.0, 150.0]
    records = []
    for k, (a, b) in enumerate(zip(means_a, means_b)):
        # team a played 3 seeds, team b one: each layout's value is the team's own mean
        records += _records("A", f"L{k}", [a - 10, a, a + 10]) + _records("B", f"L{k}", [b])
    (result,) = paired_over_layouts(records, "A", "B", seed=4)
    diffs = [a - b for a, b in zip(means_a, means_b)]
    assert (result.difference, result.difference_interval) == (sum(diffs) / 4, bootstrap_interval(diffs, seed=4))


def test_paired_over_layouts_keeps_only_layouts_both_played() -> None:
    records = _records("A", "x", [1.0]) + _records("A", "y", [2.0]) + _records("B", "y", [1.0])
    (result,) = paired_over_layouts(records, "A", "B")
    assert result.layouts == ("y",)


def test_paired_over_layouts_of_teams_that_never_meet_is_one_line() -> None:
    records = _records("A", "x", [1.0]) + _records("B", "y", [1.0])
    with pytest.raises(UserError, match=r"^--paired-over-layouts: 'A' and 'B' share no layout and clock$"):
        paired_over_layouts(records, "A", "B")


def test_parse_bound_reads_team_and_rivals() -> None:
    assert parse_bound("MonTA+GA>=GA+GA, stay+GA") == Bound("MonTA+GA", ("GA+GA", "stay+GA"))


def test_parse_bound_refuses_a_spec_without_rivals() -> None:
    with pytest.raises(UserError, match=r"^--bound: expected TEAM>=RIVAL\[,RIVAL\.\.\.\], got 'MonTA\+GA'$"):
        parse_bound("MonTA+GA")


def test_bound_holds_within_ten_points_and_fails_beyond() -> None:
    records = (
        _records("M", "close", [91.0, 91.0])
        + _records("R", "close", [100.0, 100.0])
        + _records("M", "far", [80.0, 80.0])
        + _records("R", "far", [100.0, 100.0])
    )
    text = bound_report(records, [Bound("M", ("R",))])
    verdicts = {line.split("|")[1].strip(): line.split("|")[-2].strip() for line in text.splitlines() if "|" in line}
    assert (verdicts["close"], verdicts["far"]) == ("yes", "no")


def test_bound_report_counts_the_layouts_where_each_bound_holds() -> None:
    records = _records("M", "a", [100.0]) + _records("R", "a", [50.0]) + _records("M", "b", [0.0])
    records += _records("R", "b", [50.0])
    assert "M >= best of R: 1 of 2 layouts" in bound_report(records, [Bound("M", ("R",))]).splitlines()


def test_upper_bounds_name_the_teams_of_the_upper_bounds_experiment() -> None:
    import yaml

    config = yaml.safe_load((Path(__file__).parents[1] / "experiments/upper_bounds/config.yaml").read_text())
    teams = {team["name"] for team in config["teams"]}
    assert {t for b in UPPER_BOUNDS for t in (b.team, *b.rivals)} <= teams


def _results(tmp_path: Path) -> Path:
    path = tmp_path / "results.jsonl"
    records = _records("oracle", "a", REFERENCE) + _records("robot", "a", TEAM)
    records += _records("oracle", "b", REFERENCE, fluency=0.2) + _records("robot", "b", REFERENCE, fluency=0.2)
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    return path


def test_report_options_add_their_sections_to_report_md(tmp_path: Path) -> None:
    path = _results(tmp_path)
    argv = ["report", str(path), "--share-of", "oracle", "--paired-over-layouts", "robot", "oracle"]
    assert main([*argv, "--bound", "oracle>=robot"]) == 0
    text = (tmp_path / "report" / "report.md").read_text()
    starts = ("Share of oracle's score", "robot minus oracle, paired over layouts", "Upper-bound check")
    assert [any(line.startswith(s) for line in text.splitlines()) for s in starts] == [True, True, True]


def test_report_first_seeds_keeps_only_the_seeds_below(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["report", str(_results(tmp_path)), "--first-seeds", "2", "--share-of", "oracle"]) == 0
    row = next(line for line in capsys.readouterr().out.splitlines() if line.startswith("| robot |"))
    assert row.endswith("(2) |")


def test_report_without_an_unknown_layout_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["report", str(_results(tmp_path)), "--without-layouts", "nowhere"]) == 2
    assert capsys.readouterr().err.strip() == (
        "overcooked-pz report: error: --without-layouts: no layout 'nowhere' in the results"
    )


def test_report_upper_bounds_on_results_without_those_teams_names_the_option(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["report", str(_results(tmp_path)), "--upper-bounds"]) == 2
    assert capsys.readouterr().err.startswith("overcooked-pz report: error: --upper-bounds: no team 'MonTA-oracle+GA'")


def test_report_fluency_band_keeps_only_those_layouts(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # layout a has fluency 0.5, layout b 0.2: the band 0:0.3 keeps b alone
    assert main(["report", str(_results(tmp_path)), "--fluency", "0:0.3", "--paired-over-layouts", "robot", "oracle"]) == 0
    line = next(line for line in capsys.readouterr().out.splitlines() if line.startswith("- paused"))
    assert line.startswith("- paused, n=1 layouts: +0.0 [+0.0, +0.0]")


def test_report_bad_fluency_band_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["report", str(_results(tmp_path)), "--fluency", "0.5"]) == 2
    assert capsys.readouterr().err.strip() == (
        "overcooked-pz report: error: --fluency: expected LO:HI with 0 <= LO <= HI <= 1 (e.g. 0.1:0.3), got '0.5'"
    )
