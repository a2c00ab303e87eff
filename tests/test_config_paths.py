"""Relative input paths in configs resolve beside the config, then in the working folder, then in
the project root, so shipped configs run from any folder; a missing one names every place tried."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from overcooked_pz.adaptation.evaluate.config import EvalConfigError, load_eval_config
from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import load_config
from overcooked_pz.paths import PROJECT_ROOT, resolve_input

FRAME = PROJECT_ROOT / "scenarios" / "path_adaptation" / "path_00.yaml"
NEVER = {"name": "never", "monitor": {"kind": "never"}}


def eval_config(folder: Path, path: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    config = folder / "modules.yaml"
    config.write_text(yaml.safe_dump({"sets": [{"name": "s", "path": path}], "models": [NEVER]}))
    return config


def test_a_shipped_config_finds_the_repository_scenarios_from_another_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    config = load_eval_config(PROJECT_ROOT / "configs" / "modules_oracle.yaml")
    assert [s.name for s in config.sets[:2]] == ["path_adaptation", "subtask_adaptation"]
    assert len(config.sets[0].frames) == len(list((PROJECT_ROOT / "scenarios" / "path_adaptation").glob("*.yaml")))


def test_a_path_beside_the_config_wins_over_the_working_folder(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "cfg" / "frames").mkdir(parents=True)
    shutil.copy(FRAME, tmp_path / "cfg" / "frames" / "one.yaml")
    (tmp_path / "elsewhere" / "frames").mkdir(parents=True)  # an empty folder of the same name in the cwd
    monkeypatch.chdir(tmp_path / "elsewhere")
    config = load_eval_config(eval_config(tmp_path / "cfg", "frames"))
    assert len(config.sets[0].frames) == 1


def test_a_missing_path_names_every_place_tried(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    config = eval_config(tmp_path / "cfg", "nowhere/frames")
    tried = [tmp_path / "cfg" / "nowhere/frames", tmp_path / "nowhere/frames", PROJECT_ROOT / "nowhere/frames"]
    with pytest.raises(EvalConfigError) as err:
        load_eval_config(config)
    assert str(err.value) == (
        f"{config}: sets[0].path: nowhere/frames: no such file or folder; tried {', '.join(map(str, tried))}"
    )


def test_an_absolute_missing_path_is_tried_once(tmp_path: Path) -> None:
    with pytest.raises(UserError, match=r"^x: /no/such/file.yaml: no such file or folder; tried /no/such/file.yaml$"):
        resolve_input("/no/such/file.yaml", tmp_path / "c.yaml", "x")


def sweep_config(folder: Path, layout: str) -> Path:
    config = folder / "sweep.yaml"
    teams = [{"name": "GA+GA", "partners": ["greedy", "greedy"]}]
    config.write_text(yaml.safe_dump({"teams": teams, "layouts": [layout], "seeds": [0], "horizon": 5}))
    return config


KITCHEN = "name: tiny kitchen\ngrid: |\n  XXPXX\n  O1 2D\n  XXSXX\n"


def test_a_sweep_layout_file_beside_the_config_loads_from_another_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "cfg").mkdir()
    (tmp_path / "cfg" / "kitchen.yaml").write_text(KITCHEN)
    monkeypatch.chdir(tmp_path)
    config = load_config(sweep_config(tmp_path / "cfg", "kitchen.yaml"))
    assert config.layouts == (str(tmp_path / "cfg" / "kitchen.yaml"),)


def test_a_sweep_layout_found_from_the_working_folder_keeps_its_written_name(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "kitchens").mkdir()
    (tmp_path / "kitchens" / "k.yaml").write_text(KITCHEN)
    (tmp_path / "cfg").mkdir()
    monkeypatch.chdir(tmp_path)
    config = load_config(sweep_config(tmp_path / "cfg", "kitchens/k.yaml"))
    assert config.layouts == ("kitchens/k.yaml",)  # the episodes' keys of earlier runs still match


def test_a_missing_sweep_layout_file_names_every_place_tried(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    config = sweep_config(tmp_path, "gone.yaml")
    with pytest.raises(UserError, match=r"layouts\[0\]: gone.yaml: no such file or folder; tried ") as err:
        load_config(config)
    assert str(PROJECT_ROOT / "gone.yaml") in str(err.value)


def test_a_training_configs_frames_beside_it_are_found_from_another_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from monta.training.config import load_config as load_train_config

    (tmp_path / "cfg" / "frames").mkdir(parents=True)
    (tmp_path / "cfg" / "train.yaml").write_text(yaml.safe_dump({"out": "x", "data": {"frames": "frames"}}))
    (tmp_path / "elsewhere").mkdir()
    monkeypatch.chdir(tmp_path / "elsewhere")
    assert load_train_config(tmp_path / "cfg" / "train.yaml").data.frames == str(tmp_path / "cfg" / "frames")


def test_a_training_configs_frames_in_the_working_folder_keep_their_written_name(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from monta.training.config import load_config as load_train_config

    (tmp_path / "runs" / "frames").mkdir(parents=True)
    (tmp_path / "cfg").mkdir()
    (tmp_path / "cfg" / "train.yaml").write_text(yaml.safe_dump({"out": "x", "data": {"frames": "runs/frames"}}))
    monkeypatch.chdir(tmp_path)
    assert load_train_config(tmp_path / "cfg" / "train.yaml").data.frames == "runs/frames"  # the run's hash unchanged
