"""The held-out rule: a sweep refuses a learned module trained on a layout it evaluates."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from overcooked_pz.harness.config import parse_config
from overcooked_pz.harness.heldout import HeldOutError, Provenance, learned_layouts, read_provenance, write_provenance

EXPERIMENTS = Path(__file__).resolve().parents[1] / "experiments"


def _sweep(monitor: dict, layouts: list[str]) -> dict:
    return {
        "name": "t",
        "teams": [{"name": "MonTA+GA", "partners": [{"name": "monta", "params": {"monitor": monitor}}, "greedy"]}],
        "layouts": layouts,
    }


def _saved_monitor(folder: Path, layouts: list[str] | None) -> str:
    folder.mkdir(parents=True)
    (folder / "monitor.json").write_text(json.dumps({"kind": "embedding", "train_layouts": layouts}))
    return str(folder)


def test_sweep_refuses_monitor_trained_on_an_evaluated_layout(tmp_path: Path) -> None:
    path = _saved_monitor(tmp_path / "m", ["monta_19", "monta_21"])
    with pytest.raises(HeldOutError, match=r"params\.monitor: trained on monta_19, which this sweep evaluates"):
        parse_config(_sweep({"kind": "embedding", "path": path}, ["monta_07", "monta_19"]))


def test_sweep_accepts_monitor_trained_on_other_layouts(tmp_path: Path) -> None:
    path = _saved_monitor(tmp_path / "m", ["monta_21", "monta_22"])
    config = parse_config(_sweep({"kind": "embedding", "path": path}, ["monta_07", "monta_19"]))
    assert config.layouts == ("monta_07", "monta_19")


def test_monitor_without_recorded_layouts_is_refused(tmp_path: Path) -> None:
    path = _saved_monitor(tmp_path / "m", None)
    with pytest.raises(HeldOutError, match="records no training layouts"):
        parse_config(_sweep({"kind": "embedding", "path": path, "build": {"n": 420}}, ["monta_07"]))


def test_sweep_refuses_lora_adapter_trained_on_an_evaluated_layout(tmp_path: Path) -> None:
    adapter = tmp_path / "a"
    adapter.mkdir()
    meta = {"data": {"layouts": {"train": ["monta_27"], "val": ["monta_20"], "test": ["monta_07"]}}}
    (adapter / "monta_adapter.json").write_text(json.dumps(meta))
    with pytest.raises(HeldOutError, match=r"path_adapter\.adapter: trained on monta_27"):
        parse_config(
            {
                "teams": [{"partners": [{"name": "monta", "params": {"monitor": "oracle", "allow_oracle": True, "path_adapter": {"kind": "lora", "adapter": str(adapter)}}}, "greedy"]}],
                "layouts": ["monta_27"],
            }
        )


def test_lora_adapter_test_split_layouts_do_not_count(tmp_path: Path) -> None:
    adapter = tmp_path / "a"
    adapter.mkdir()
    (adapter / "monta_adapter.json").write_text(json.dumps({"data": {"layouts": {"train": ["monta_21"], "test": ["monta_07"]}}}))
    found = learned_layouts({"path_adapter": {"kind": "lora", "adapter": str(adapter)}}, "p")
    assert found == [("p.path_adapter.adapter", ("monta_21",))]


@pytest.mark.slow
def test_build_on_first_use_is_checked_against_its_planned_split() -> None:
    with pytest.raises(HeldOutError, match="build it with exclude_layouts"):
        parse_config(_sweep({"kind": "embedding", "build": {"n": 420, "seed": 0}}, ["monta_19", "monta_27"]))
    held_out = {"kind": "embedding", "build": {"n": 420, "seed": 0, "exclude_layouts": ["monta_19", "monta_27"]}}
    assert parse_config(_sweep(held_out, ["monta_19", "monta_27"])).layouts == ("monta_19", "monta_27")


@pytest.mark.slow
def test_shipped_paper_overall_configs_pass_the_check() -> None:
    from overcooked_pz.harness.config import load_config

    for name in ("paper_overall", "paper_overall_heldout", "paper_overall_heldout_n3"):
        assert load_config(EXPERIMENTS / name / "config.yaml").layouts == ("monta_07", "monta_19", "monta_27")


@pytest.mark.slow
def test_fluency_plot_models_config_evaluates_all_benchmark_layouts_held_out() -> None:
    from overcooked_pz.analysis import benchmark_layout_names
    from overcooked_pz.harness.config import load_config

    assert set(load_config(EXPERIMENTS / "paper_fluency_models" / "config.yaml").layouts) == set(benchmark_layout_names())


def test_a_refusal_over_many_layouts_names_a_few_and_counts_the_rest(tmp_path: Path) -> None:
    names = [f"monta_{n:02d}" for n in (1, 2, 5, 6, 8, 10)]
    folder = _saved_monitor(tmp_path / "m", names)
    with pytest.raises(HeldOutError, match=r"trained on monta_01, monta_02, monta_05 and 3 more, which .*\(6 of them\)$"):
        parse_config(_sweep({"kind": "embedding", "path": folder}, names))


def test_provenance_file_decides_over_a_legacy_file(tmp_path: Path) -> None:
    # the legacy monitor.json says monta_21, the provenance file says monta_19: the check reads provenance
    path = _saved_monitor(tmp_path / "m", ["monta_21"])
    write_provenance(path, Provenance({"train": ("monta_19",)}))
    with pytest.raises(HeldOutError, match=r"trained on monta_19, which this sweep evaluates"):
        parse_config(_sweep({"kind": "embedding", "path": path}, ["monta_07", "monta_19"]))


def test_provenance_names_the_layouts_of_any_learned_folder(tmp_path: Path) -> None:
    # a folder with only provenance.json: no trainer-specific file is needed
    adapter = tmp_path / "a"
    write_provenance(adapter, Provenance({"train": ("monta_21",), "val": ("monta_22",), "test": ("monta_07",)}))
    found = learned_layouts({"monitor": {"kind": "lora", "adapter": str(adapter)}}, "params")
    assert found == [("params.monitor.adapter", ("monta_21", "monta_22"))]


def test_provenance_round_trips_games_and_frames(tmp_path: Path) -> None:
    record = Provenance({"train": ("monta_21",)}, games=("g1",), frames=("path_00", "path_01"))
    write_provenance(tmp_path, record)
    assert read_provenance(tmp_path, "x") == record


def test_a_bad_provenance_field_is_one_line_naming_it(tmp_path: Path) -> None:
    (tmp_path / "provenance.json").write_text(json.dumps({"format": "overcooked_pz.provenance", "layouts": {"train": "monta_21"}}))
    with pytest.raises(HeldOutError, match=r"provenance.json field layouts.train: expected a list of names, got 'monta_21'"):
        read_provenance(tmp_path, "params.monitor.path")


def test_a_monta_left_to_its_default_monitor_is_refused_on_that_monitors_training_kitchen() -> None:
    from monta.monitors.combined import SHIPPED

    kitchen = str(SHIPPED / "kitchens" / "train_a_001.yaml")
    sweep = {"name": "t", "teams": [{"name": "MonTA+GA", "partners": ["monta", "greedy"]}], "layouts": [kitchen]}
    with pytest.raises(HeldOutError, match=r"params\.monitor\.path: trained on .*train_a_001\.yaml, which this sweep evaluates"):
        parse_config(sweep)


MODES = Path(__file__).resolve().parents[1] / "monta" / "models" / "modes"


def _modes_sweep(kitchen: str, development: bool = True) -> dict:
    """A MonTA with the shipped mode model beside greedy on one of that model's own kitchens."""
    params = {"strategy": "modes", "mode_model": {"kind": "modes", "path": str(MODES)}, "mode_switch": False}
    return {
        "name": "dev",
        "teams": [{"name": "MonTA+GA", "partners": [{"name": "monta", "params": params}, "greedy"]}],
        "layouts": [str(MODES / "kitchens" / kitchen)],
        "horizon": 3,
        "development": development,
    }


def test_development_sweep_still_refuses_a_training_kitchen() -> None:
    with pytest.raises(HeldOutError, match=r"development: true: layout .*modes_low_001\.yaml is in the train split"):
        parse_config(_modes_sweep("modes_low_001.yaml"))


def test_development_sweep_allows_a_val_kitchen() -> None:
    config = parse_config(_modes_sweep("modes_low_004.yaml"))
    assert config.layouts == (str(MODES / "kitchens" / "modes_low_004.yaml"),)


def test_without_development_the_val_kitchen_is_refused_as_held_out() -> None:
    with pytest.raises(HeldOutError, match=r"trained on .*modes_low_004\.yaml, which this sweep evaluates"):
        parse_config(_modes_sweep("modes_low_004.yaml", development=False))


def test_development_sweep_refuses_a_kitchen_outside_the_val_split() -> None:
    sweep = {**_modes_sweep("modes_low_004.yaml"), "layouts": ["cramped_room"]}
    with pytest.raises(HeldOutError, match=r"layout cramped_room is not in the val split of .*mode_model\.path"):
        parse_config(sweep)


def test_development_sweep_without_a_learned_module_is_refused() -> None:
    sweep = {"teams": [{"partners": ["greedy", "greedy"]}], "layouts": ["cramped_room"], "development": True}
    with pytest.raises(HeldOutError, match="no learned module in this sweep has a val split"):
        parse_config(sweep)


def test_development_records_are_stamped_and_reported_as_development(tmp_path: Path) -> None:
    from overcooked_pz.harness.report import write_report
    from overcooked_pz.harness.runner import episodes, run_episode

    record = run_episode(episodes(parse_config(_modes_sweep("modes_low_004.yaml")))[0])
    assert record["settings"]["development"] == "true"
    write_report([record], tmp_path)
    assert (tmp_path / "report.md").read_text().startswith("# DEVELOPMENT (not held out): Results")


def test_a_held_out_sweep_records_no_development_stamp() -> None:
    from overcooked_pz.harness.runner import episodes

    sweep = {"teams": [{"partners": ["greedy", "greedy"]}], "layouts": ["cramped_room"]}
    assert "development" not in dict(episodes(parse_config(sweep))[0].settings)
