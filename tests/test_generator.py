"""The layout generator: reproducible, filtered by fluency, solvable, de-duplicated; its YAML
round-trips; and the ``layouts generate`` command with its argument errors."""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from conftest import run_cli

from overcooked_pz.analysis import solo_solvable, teaming_fluency
from overcooked_pz.cli.layouts import LayoutsArgumentError, parse_orders, parse_size
from overcooked_pz.errors import UserError
from overcooked_pz.generator import (
    canonical_terrain,
    carve_floor,
    generate_layouts,
    layout_yaml,
    random_layout,
)
from overcooked_pz.harness.config import parse_fluency_range
from overcooked_pz.layout import flood, load_layout, parse_grid, read_layout_file
from overcooked_pz.recipes import Recipe


def _grids(layouts: list) -> list[str]:
    return [layout.grid_string() for layout in layouts]


def test_same_arguments_give_the_same_layouts() -> None:
    first = generate_layouts(8, fluency=(0.1, 0.5), seed=3)
    again = generate_layouts(8, fluency=(0.1, 0.5), seed=3)
    assert _grids(first) == _grids(again)
    assert [layout.orders for layout in first] == [layout.orders for layout in again]


def test_other_seed_gives_other_layouts() -> None:
    assert _grids(generate_layouts(5, seed=0)) != _grids(generate_layouts(5, seed=1))


def test_does_not_touch_the_global_random_state() -> None:
    random.seed(123)
    expected = random.random()
    random.seed(123)
    generate_layouts(3, seed=0)
    assert random.random() == expected


@pytest.mark.parametrize("band", [(0.0, 0.25), (0.1, 0.3), (0.5, 0.7), (0.8, 1.0)])
def test_fluency_range_is_respected(band: tuple[float, float]) -> None:
    layouts = generate_layouts(6, size=(9, 7), fluency=band, seed=0)
    assert len(layouts) == 6
    for layout in layouts:
        assert band[0] - 1e-9 <= teaming_fluency(layout).fluency <= band[1] + 1e-9


def test_layouts_are_valid_solvable_and_distinct_up_to_mirrors() -> None:
    layouts = generate_layouts(30, size=(8, 6), seed=7)
    assert len(layouts) == 30
    assert len({canonical_terrain(layout) for layout in layouts}) == 30
    for layout in layouts:
        assert (layout.width, layout.height) == (8, 6)
        assert layout.num_players == 2
        assert len(set(layout.start_positions)) == 2
        assert solo_solvable(layout)
        assert len(flood(layout.floor, next(iter(layout.floor)))) == len(layout.floor)  # one region


def test_canonical_terrain_ignores_mirroring() -> None:
    layout = generate_layouts(1, seed=0)[0]
    rows = [r[::-1] for r in layout.grid_string().split("\n")[::-1]]
    flipped = parse_grid(rows, orders=layout.orders)
    assert canonical_terrain(flipped) == canonical_terrain(layout)


def test_free_cells_and_orders_are_honoured() -> None:
    orders = (("onion", "tomato"),)
    layouts = generate_layouts(5, size=(9, 7), free_cells=(20, 22), orders=orders, seed=2)
    assert layouts
    for layout in layouts:
        assert 20 <= len(layout.floor) <= 22
        assert layout.orders == (Recipe(("onion", "tomato")),)
        assert layout.locations("T")
        assert layout.locations("O")


def test_carved_floor_is_connected_and_inside_the_border() -> None:
    floor = carve_floor(random.Random(0), 9, 7, 25, openness=0.1)
    assert len(floor) == 25
    assert {x for x, _ in floor} <= set(range(1, 8))
    assert {y for _, y in floor} <= set(range(1, 6))
    assert flood(frozenset(floor), min(floor)) == floor


def test_low_and_high_openness_give_corridors_and_rooms() -> None:
    def mean_fluency(openness: float) -> float:
        rng = random.Random(0)
        values = []
        while len(values) < 20:
            layout = random_layout(
                rng, size=(9, 7), num_free=22, orders=(Recipe(("onion",) * 3),), name="t", openness=openness, pillars=0
            )
            if layout is not None:
                values.append(teaming_fluency(layout).fluency)
        return sum(values) / len(values)

    assert mean_fluency(0.03) < mean_fluency(30.0)


def test_yaml_round_trip(tmp_path: Path) -> None:
    layout = generate_layouts(1, orders=(("onion", "onion", "tomato"),), seed=4)[0]
    path = tmp_path / f"{layout.name}.yaml"
    path.write_text(layout_yaml(layout), encoding="utf-8")
    back = read_layout_file(path)
    assert back.terrain == layout.terrain
    assert back.start_positions == layout.start_positions
    assert back.orders == layout.orders
    assert back.notes == layout.notes


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"size": (3, 7)}, r"size must be at least 4x4, got 3x7"),
        ({"fluency": (0.5, 0.2)}, r"fluency range must satisfy 0 <= lo <= hi <= 1, got 0.5:0.2"),
        ({"fluency": (-0.1, 0.5)}, r"fluency range must satisfy 0 <= lo <= hi <= 1, got -0.1:0.5"),
        ({"free_cells": (1, 5)}, r"free_cells must lie in 2..35 for 9x7, got 1:5"),
        ({"orders": ()}, r"orders must name at least one recipe"),
    ],
)
def test_bad_generator_arguments(kwargs: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        generate_layouts(1, **kwargs)


# ------------------------------------------------------------ CLI arguments


def test_option_parsers() -> None:
    assert parse_fluency_range("0.1:0.3", "--fluency") == (0.1, 0.3)
    assert parse_size("9x7") == (9, 7)
    assert parse_size("11X9") == (11, 9)
    assert parse_orders("onion,onion,onion;onion,tomato") == (("onion", "onion", "onion"), ("onion", "tomato"))


@pytest.mark.parametrize("text", ["0.3", "0.3:0.1", "a:b", "0:2", ""])
def test_bad_fluency_names_option_and_value(text: str) -> None:
    with pytest.raises(LayoutsArgumentError, match="--fluency") as info:
        parse_fluency_range(text, "--fluency", LayoutsArgumentError)
    assert repr(text) in str(info.value)


@pytest.mark.parametrize("text", ["9", "9x", "axb", "3x7", "9x7x2", "30x9"])
def test_bad_size_names_option_and_value(text: str) -> None:
    with pytest.raises(LayoutsArgumentError, match=r"--size") as info:
        parse_size(text)
    assert repr(text) in str(info.value)
    assert isinstance(info.value, UserError)


@pytest.mark.parametrize("text", ["cheese", "onion,onion,onion,onion", ";"])
def test_bad_orders(text: str) -> None:
    with pytest.raises(LayoutsArgumentError, match="--orders"):
        parse_orders(text)


def test_cli_generate_writes_loadable_yaml(tmp_path: Path) -> None:
    options = ["--fluency", "0.1:0.3", "--size", "9x7", "--n", "4", "--seed", "0", "--out", str(tmp_path)]
    out = run_cli("layouts", "generate", *options)
    assert out.returncode == 0, out.stderr
    files = sorted(tmp_path.glob("*.yaml"))
    assert len(files) == 4
    for path in files:
        fluency = teaming_fluency(load_layout(str(path))).fluency
        assert 0.1 - 1e-9 <= fluency <= 0.3 + 1e-9
        assert path.stem in out.stdout


@pytest.mark.parametrize(("option", "value"), [("--fluency", "0.3"), ("--size", "9by7")])
def test_cli_generate_bad_option_is_a_user_error(option: str, value: str) -> None:
    out = run_cli("layouts", "generate", option, value)
    assert out.returncode == 2
    assert option in out.stderr
    assert value in out.stderr
    assert "Traceback" not in out.stderr
