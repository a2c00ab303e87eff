"""The commands that rebuild committed experiment files: ``crossfit-chooser`` writes the chooser
folds of ``experiments/paper_fluency_chooser/folds`` and ``scenarios curate`` the curated frames
of ``scenarios/``, byte for byte (so the committed files are what the code makes)."""

from __future__ import annotations

from pathlib import Path

import pytest

from overcooked_pz.cli import main
from overcooked_pz.errors import UserError

ROOT = Path(__file__).resolve().parents[1]
FOLDS = ROOT / "experiments" / "paper_fluency_chooser" / "folds"


def test_crossfit_chooser_writes_the_committed_fold_files(tmp_path: Path) -> None:
    assert main(["crossfit-chooser", "--out", str(tmp_path)]) == 0
    written = {p.name: p.read_text() for p in sorted(tmp_path.glob("*.yaml"))}
    assert written == {p.name: p.read_text() for p in sorted(FOLDS.glob("*.yaml"))}


def test_crossfit_folds_cover_every_benchmark_layout_once(tmp_path: Path) -> None:
    from overcooked_pz.analysis import benchmark_layout_names
    from overcooked_pz.harness.config import load_config

    assert main(["crossfit-chooser", "--folds", "3", "--out", str(tmp_path)]) == 0
    layouts = [name for path in sorted(tmp_path.glob("fold*.yaml")) for name in load_config(path).layouts]
    assert sorted(layouts) == sorted(benchmark_layout_names())


def test_crossfit_chooser_refuses_one_fold(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["crossfit-chooser", "--folds", "1", "--out", str(tmp_path)]) == 2
    assert capsys.readouterr().err.strip() == "overcooked-pz crossfit-chooser: error: --folds: expected at least 2, got 1"


def test_scenarios_curate_rebuilds_committed_frames_byte_for_byte(tmp_path: Path) -> None:
    assert main(["scenarios", "curate", "--root", str(tmp_path), "--only", "path_00", "subtask_03"]) == 0
    for name in ("path_adaptation/path_00.yaml", "subtask_adaptation/subtask_03.yaml"):
        assert (tmp_path / name).read_bytes() == (ROOT / "scenarios" / name).read_bytes(), name


def test_scenarios_curate_names_an_unknown_frame_id(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["scenarios", "curate", "--root", str(tmp_path), "--only", "path_99"]) == 2
    assert capsys.readouterr().err.strip() == (
        "overcooked-pz scenarios: error: --only: no curated frame 'path_99' (ids path_00-path_20, subtask_00-subtask_19)"
    )


SWEEP = """
name: two_teams
teams:
  - {name: GA+GA, partners: [greedy, greedy]}
  - {name: stay+GA, partners: [stay, greedy]}
layouts: [cramped_room]
seeds: [0, 1]
horizon: 20
output: OUT
report: {ceiling: GA+GA}
"""


def _sweep_config(tmp_path: Path) -> Path:
    path = tmp_path / "two.yaml"
    path.write_text(SWEEP.replace("OUT", str(tmp_path / "results.jsonl")))
    return path


def test_sweep_teams_runs_only_those_teams_and_the_full_sweep_skips_them(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from overcooked_pz.harness.results import load_records

    config = _sweep_config(tmp_path)
    assert main(["sweep", str(config), "--teams", "stay+GA", "--quiet"]) == 0
    assert sorted({r["team"] for r in load_records(tmp_path / "results.jsonl")}) == ["stay+GA"]
    capsys.readouterr()
    assert main(["sweep", str(config), "--quiet", "--no-report"]) == 0
    assert "ran 2 episodes" in capsys.readouterr().out


def test_sweep_teams_names_an_unknown_team(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["sweep", str(_sweep_config(tmp_path)), "--teams", "MonTA+GA"]) == 2
    assert capsys.readouterr().err.strip() == (
        "overcooked-pz sweep: error: --teams: no team 'MonTA+GA' in two_teams (teams: GA+GA, stay+GA)"
    )


def test_sweep_teams_takes_a_population_base_team_for_all_its_members() -> None:
    from overcooked_pz.cli.sweep import select_teams
    from overcooked_pz.harness.config import parse_config
    from overcooked_pz.harness.population import POPULATIONS

    config = parse_config({"teams": [{"name": "GA+SW", "partners": ["greedy", {"population": "switching"}]},
                                     {"name": "park+SW", "partners": ["park", {"population": "switching"}]}],
                           "layouts": ["cramped_room"]})
    chosen = select_teams(config, ["park+SW"])
    assert [t.name for t in chosen.teams] == [f"park+SW@switching.{m}" for m in POPULATIONS["switching"]]


def test_sweep_teams_lists_population_teams_by_their_base_name() -> None:
    from overcooked_pz.cli.sweep import select_teams
    from overcooked_pz.harness.config import parse_config

    config = parse_config({"teams": [{"name": "GA+SW", "partners": ["greedy", {"population": "switching"}]}],
                           "layouts": ["cramped_room"]})
    with pytest.raises(UserError, match=r"^--teams: no team 'park\+SW' in sweep \(teams: GA\+SW\)$"):
        select_teams(config, ["park+SW"])
