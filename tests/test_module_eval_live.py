"""evaluate-modules keeps live (harvested) frame sets apart from the synthetic ones."""

from __future__ import annotations

from pathlib import Path

import pytest

from overcooked_pz.adaptation.evaluate.config import EvalConfigError, load_eval_config
from overcooked_pz.adaptation.evaluate.report import report_markdown
from overcooked_pz.adaptation.evaluate.run import run_evaluation

ROOT = Path(__file__).resolve().parents[1]
CONFIG = f"""
held_out_layouts: [monta_24, monta_26]
sets:
  - {{name: subtask_adaptation, path: {ROOT}/scenarios/subtask_adaptation, limit: 4}}
  - {{name: live, path: {ROOT}/scenarios/live/test, limit: 8}}
models:
  - {{name: oracle, monitor: {{kind: oracle}}}}
"""


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory):
    path = tmp_path_factory.mktemp("live_eval") / "eval.yaml"
    path.write_text(CONFIG)
    return run_evaluation(load_eval_config(path))


def test_harvested_folder_is_a_live_set_by_its_manifest(results) -> None:
    assert [results["sets"][n]["kind"] for n in ("subtask_adaptation", "live")] == ["synthetic", "live"]


def test_live_frames_are_counted_only_in_the_live_parts(results) -> None:
    oracle = results["models"]["oracle"]
    synthetic = oracle["held_out"]["monitor"]["n"] + oracle["training_layouts"]["monitor"]["n"]
    live = oracle["live_held_out"]["monitor"]["n"] + oracle["live_training_layouts"]["monitor"]["n"]
    assert (synthetic, live) == (4, 8)


def test_report_has_a_live_table(results) -> None:
    assert "### Modules on live frames (harvested from games)" in report_markdown(results)


def test_unknown_set_kind_is_named(tmp_path: Path) -> None:
    path = tmp_path / "eval.yaml"
    path.write_text(CONFIG.replace("limit: 8}", "limit: 8, kind: replayed}"))
    with pytest.raises(EvalConfigError, match=r"sets\[1\]\.kind: expected one of synthetic, live, human, got 'replayed'"):
        load_eval_config(path)
