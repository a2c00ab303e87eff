"""Fresh kitchens: a sweep generates its layouts at load time and refuses any that is not fresh."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from overcooked_pz.errors import UserError
from overcooked_pz.generator import generate_layouts, layout_yaml
from overcooked_pz.harness.config import parse_config
from overcooked_pz.harness.heldout import HeldOutError
from overcooked_pz.layout import load_layout, parse_grid

GROUP = {"seed": 2026, "count": 2, "fluency": "0.2:0.4", "size": [9, 7], "prefix": "fresh_low"}


def _sweep(tmp_path: Path, monitor: dict | None = None, group: dict = GROUP) -> dict:
    first = {"name": "monta", "params": {"monitor": monitor}} if monitor else "greedy"
    return {
        "name": "t",
        "teams": [{"name": "X+GA", "partners": [first, "greedy"]}],
        "layouts": {"generate": [group]},
        "output": str(tmp_path / "run" / "results.jsonl"),
    }


def _expected() -> list:
    return generate_layouts(2, size=(9, 7), fluency=(0.2, 0.4), seed=2026, name_prefix="fresh_low")


def _mirrored_copy(tmp_path: Path) -> str:
    """The first kitchen seed 2026 draws, mirrored left-right, saved as a layout file."""
    layout = _expected()[0]
    rows = [row[::-1] for row in layout.grid_string().splitlines()]
    mirror = parse_grid(rows, name="mirror", orders=layout.orders)
    path = tmp_path / "train" / "mirror.yaml"
    path.parent.mkdir()
    path.write_text(layout_yaml(mirror))
    return str(path)


def _monitor_trained_on(tmp_path: Path, layouts: list[str]) -> dict:
    folder = tmp_path / "monitor"
    folder.mkdir()
    (folder / "monitor.json").write_text(json.dumps({"kind": "embedding", "train_layouts": layouts}))
    return {"kind": "embedding", "path": str(folder)}


def test_generated_kitchens_are_the_generators_written_beside_the_results(tmp_path: Path) -> None:
    config = parse_config(_sweep(tmp_path))
    assert [load_layout(p).terrain for p in config.layouts] == [k.terrain for k in _expected()]


def test_generated_kitchen_files_live_in_the_kitchens_folder_beside_results(tmp_path: Path) -> None:
    config = parse_config(_sweep(tmp_path))
    assert [Path(k.path).parent for k in config.kitchens] == [tmp_path / "run" / "kitchens"] * 2


def test_a_mirrored_twin_of_a_training_kitchen_is_refused(tmp_path: Path) -> None:
    monitor = _monitor_trained_on(tmp_path, [_mirrored_copy(tmp_path)])
    with pytest.raises(HeldOutError, match=r"fresh_low_001 \(seed 2026\) is the kitchen .*mirror\.yaml that "
                       r"teams\[0\]\.partners\[0\]\.params\.monitor .*learned from .*pick another seed$"):
        parse_config(_sweep(tmp_path, monitor))


def test_a_refused_sweep_writes_no_kitchen(tmp_path: Path) -> None:
    monitor = _monitor_trained_on(tmp_path, [_mirrored_copy(tmp_path)])
    with pytest.raises(HeldOutError, match="not fresh"):
        parse_config(_sweep(tmp_path, monitor))
    assert not (tmp_path / "run" / "kitchens").exists()


def test_a_module_trained_on_other_kitchens_passes(tmp_path: Path) -> None:
    monitor = _monitor_trained_on(tmp_path, ["monta_07"])
    assert len(parse_config(_sweep(tmp_path, monitor)).layouts) == 2


def test_a_kitchen_file_from_another_draw_is_never_overwritten(tmp_path: Path) -> None:
    folder = tmp_path / "run" / "kitchens"
    folder.mkdir(parents=True)
    (folder / "fresh_low_001.yaml").write_text(layout_yaml(load_layout("cramped_room")))
    with pytest.raises(UserError, match=r"fresh_low_001\.yaml: holds another kitchen than seed 2026 draws"):
        parse_config(_sweep(tmp_path))


def test_a_group_short_of_its_count_is_refused_in_one_line(tmp_path: Path) -> None:
    group = {**GROUP, "count": 5, "max_tries": 3}
    with pytest.raises(UserError, match=r"layouts\.generate\[0\]: seed 2026 gave \d of 5 kitchens .* raise max_tries$"):
        parse_config(_sweep(tmp_path, group=group))


def test_a_bad_size_names_the_field(tmp_path: Path) -> None:
    with pytest.raises(UserError, match=r"layouts\.generate\[0\]\.size"):
        parse_config(_sweep(tmp_path, group={**GROUP, "size": "nine"}))


def test_kitchen_seeds_from_the_command_line_redraw_the_kitchens_elsewhere(tmp_path: Path) -> None:
    from overcooked_pz.harness.fresh import with_kitchen_seeds

    config = parse_config(with_kitchen_seeds(_sweep(tmp_path), [77]))
    expected = generate_layouts(2, size=(9, 7), fluency=(0.2, 0.4), seed=77, name_prefix="fresh_low")
    assert [load_layout(p).terrain for p in config.layouts] == [k.terrain for k in expected]


def test_kitchen_seeds_results_go_to_their_own_folder(tmp_path: Path) -> None:
    from overcooked_pz.harness.fresh import with_kitchen_seeds

    config = parse_config(with_kitchen_seeds(_sweep(tmp_path), [77]))
    assert Path(config.output) == tmp_path / "run" / "kitchen_seeds_77" / "results.jsonl"


def test_sweep_refuses_kitchen_seeds_for_a_config_without_generated_kitchens(tmp_path: Path, capsys) -> None:
    from overcooked_pz.cli import main

    config = tmp_path / "c.yaml"
    config.write_text("teams: [{partners: [greedy, greedy]}]\nlayouts: [cramped_room]\n")
    main(["sweep", str(config), "--kitchen-seeds", "3", "--dry-run"])
    assert capsys.readouterr().err.strip() == (
        "overcooked-pz sweep: error: --kitchen-seeds: the config generates no kitchens (layouts: {generate: [...]})"
    )


def test_kitchens_table_lists_every_generated_kitchen_with_its_seed(tmp_path: Path) -> None:
    from overcooked_pz.harness.fresh import kitchens_table

    rows = [line for line in kitchens_table(parse_config(_sweep(tmp_path)).kitchens).splitlines() if "| fresh_low" in line]
    assert [r.split("|")[1:3] for r in rows] == [[" fresh_low_001 ", " 2026 "], [" fresh_low_002 ", " 2026 "]]
