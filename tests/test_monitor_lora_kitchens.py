"""The long LoRA monitor run on generated kitchens (configs/monitor_lora_long_*.yaml), its data
and its learning-curve command (scripts/monitor_curve.py)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import load_script

from monta.training.config import config_from_dict, load_config

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ["monitor_lora_long_cpu", "monitor_lora_long_gpu"]
GROUP = {"seed": 76001, "count": 3, "fluency": "0:0.5", "size": [9, 7], "prefix": "t_train"}
VAL_GROUP = {"seed": 77001, "count": 2, "fluency": "0:0.5", "size": [9, 7], "prefix": "t_val"}


@pytest.mark.parametrize("name", CONFIGS)
def test_long_monitor_configs_learn_from_generated_kitchens_only(name: str) -> None:
    config = load_config(ROOT / "configs" / f"{name}.yaml")
    assert "layouts" not in config.data.generate, "no shipped (benchmark) kitchen in training or selection"
    assert sorted(config.data.generate["kitchens"]) == ["train", "val"]


@pytest.mark.parametrize("name", CONFIGS)
def test_long_monitor_configs_keep_every_curve_point_and_test_nothing_themselves(name: str) -> None:
    config = load_config(ROOT / "configs" / f"{name}.yaml")
    assert (config.task, config.train.keep_curve, config.train.test_after) == ("monitor", True, False)


def test_gpu_monitor_config_draws_the_cpu_runs_data() -> None:
    """Same generate section, so the CPU run's data folder is reused as it is on a lent device."""
    cpu, gpu = (load_config(ROOT / "configs" / f"{name}.yaml") for name in CONFIGS)
    assert dict(gpu.data.generate) == dict(cpu.data.generate)


def test_long_monitor_kitchen_seeds_are_not_the_fresh_evaluations() -> None:
    from overcooked_pz.yaml_io import read_yaml_mapping

    config = load_config(ROOT / "configs" / "monitor_lora_long_cpu.yaml")
    learned = {g["seed"] for split in ("train", "val") for g in config.data.generate["kitchens"][split]}
    fresh = read_yaml_mapping(ROOT / "configs" / "modules_fresh.yaml", ValueError)
    evaluated = {g["seed"] for s in fresh["sets"] for g in s["generate"]["kitchens"]}
    assert not learned & evaluated


@pytest.mark.slow
def test_monitor_data_from_generated_kitchens_is_balanced_and_on_them_only(tmp_path: Path) -> None:
    from monta.training.data import prepare_data
    from monta.training.events import SilentProgress

    spec = {"seed": 5, "n": {"train": 42, "val": 21}, "kitchens": {"train": [GROUP], "val": [VAL_GROUP]}}
    config = config_from_dict({"out": str(tmp_path), "data": {"generate": spec, "val_per_class": 2}})
    dataset, _ = prepare_data(config, SilentProgress())
    drawn = sorted(p.stem for p in (tmp_path / "data" / "kitchens").glob("*.yaml"))
    train, val = dataset.splits["train"], dataset.splits["val"]
    assert sorted({ex.frame.layout_name for ex in train}) == [n for n in drawn if n.startswith("t_train")]
    assert {ex.frame.layout_name for ex in val} <= {"t_val_001", "t_val_002"}
    counts = [ex.label for ex in train]
    assert len({counts.count(c) for c in set(counts)}) == 1, "none / subtask / path balanced"
    assert sorted(dataset.info["kitchen_files"]) == drawn, "the kitchens the adapter will ship in its provenance"


def test_monitor_curve_prints_the_val_points_and_cost_of_a_running_job(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run = tmp_path / "run"
    (run / "checkpoint").mkdir(parents=True)
    curve = [
        {"step": 0, "examples_seen": 0, "SR": 1 / 3, "SR_n": 120, "SR_ci": [0.25, 0.42], "class_recall": {}},
        {"step": 25, "examples_seen": 200, "SR": 0.6, "SR_n": 120, "SR_ci": [0.51, 0.68], "class_recall": {}},
    ]
    state = {"step": 30, "train_s": 600.0, "eval_s": 90.0, "curve": curve[:1]}
    (run / "checkpoint" / "state.json").write_text(json.dumps(state))
    kept = run / "curve" / "step_000025"  # kept after the last checkpoint: its point is shown too
    kept.mkdir(parents=True)
    meta = {"format": "monta-lora-adapter/1", "task": "monitor", "learning_curve": curve}
    (kept / "monta_adapter.json").write_text(json.dumps(meta))
    assert load_script("monitor_curve").main([str(run)]) == 0
    out = capsys.readouterr().out
    assert "| 200 | 25 | 60.0 [51.0, 68.0] | 120 |" in out
    assert "(20.0 s a step)" in out


def test_monitor_curve_of_a_folder_without_a_run_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert load_script("monitor_curve").main([str(tmp_path)]) == 2
    assert capsys.readouterr().err.startswith("error: ")


def test_monitor_curve_refuses_an_evaluation_kitchen_the_run_learned_from(tmp_path: Path) -> None:
    from monta.training.kitchens import draw_training_kitchens, kitchen_files, ship_kitchens
    from overcooked_pz.errors import UserError
    from overcooked_pz.harness.heldout import write_provenance

    group = {"seed": 76001, "count": 1, "fluency": "0:0.5", "size": [9, 7], "prefix": "learned"}
    drawn = draw_training_kitchens({"train": [group], "val": [VAL_GROUP]}, tmp_path / "data" / "kitchens")
    kept = tmp_path / "run" / "curve" / "step_000000"
    kept.mkdir(parents=True)
    (kept / "monta_adapter.json").write_text(json.dumps({"format": "monta-lora-adapter/1", "task": "monitor"}))
    names = {split: [Path(p).stem for p in paths] for split, paths in drawn.items()}
    write_provenance(kept, ship_kitchens(kept, names, kitchen_files(tmp_path / "data" / "kitchens")))
    config = tmp_path / "eval.yaml"
    fresh = {**group, "prefix": "fresh"}  # the same seed: the same kitchen
    sets = [{"name": "fresh", "generate": {"n": 7, "seed": 1, "kitchens": [fresh]}}]
    config.write_text(
        json.dumps({"held_out_layouts": [], "sets": sets, "models": [{"name": "never", "monitor": {"kind": "never"}}]})
    )
    with pytest.raises(
        UserError, match="is the kitchen .*learned_001.yaml that .* learned from; pick other --kitchen-seeds"
    ):
        load_script("monitor_curve").fresh_frames(str(config), tmp_path / "run", None)
