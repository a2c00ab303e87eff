"""Layout loading: every Overcooked-AI layout loads, and each malformed one says where and why."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
import yaml

from overcooked_pz import LayoutError, load_layout
from overcooked_pz.layout import LAYOUT_DIR, layout_from_yaml_dict, parse_grid, read_layout_file
from overcooked_pz.recipes import Recipe
from overcooked_pz.tiles import STANDARD_TILES, Ingredient

REFERENCE_DIR = LAYOUT_DIR / "overcooked_ai"
CLASSIC = [
    "cramped_room",
    "asymmetric_advantages",
    "coordination_ring",
    "forced_coordination",
    "counter_circuit_o_1order",
    "cramped_room_tomato",
    "asymmetric_advantages_tomato",
    "forced_coordination_tomato",
]


def test_all_49_overcooked_ai_layouts_load() -> None:
    files = sorted(REFERENCE_DIR.glob("*.layout"))
    assert len(files) == 49
    for path in files:
        layout = read_layout_file(path)
        assert layout.name == path.stem
        assert layout.num_players >= 1
    assert (REFERENCE_DIR / "LICENSE").read_text().startswith("MIT License")


def test_classic_layouts_are_shipped_by_name() -> None:
    for name in CLASSIC:
        assert load_layout(name).name == name


def test_infinite_order_bonus_is_parsed_without_eval() -> None:
    layout = load_layout("tutorial_3")
    assert math.isinf(layout.recipe_book.order_bonus)


def test_layout_file_with_code_is_refused(tmp_path: Path) -> None:
    bad = tmp_path / "evil.layout"
    bad.write_text('{"grid": __import__("os").system("echo hacked")}')
    with pytest.raises(LayoutError, match="only literals"):
        read_layout_file(bad)


def test_recipe_values_come_from_the_layout() -> None:
    layout = load_layout("bonus_order_test")
    book = layout.recipe_book
    assert book.value(Recipe(("onion",) * 3)) == 10
    assert book.value(Recipe(("tomato", "onion"))) == 15
    assert book.time(Recipe(("tomato",) * 3)) == 15
    # A layout with no settings keeps the defaults: configuring one never changes another.
    assert load_layout("cramped_room").recipe_book.value(Recipe(("onion",) * 3)) == 20


def test_unknown_name_lists_the_three_closest_first() -> None:
    with pytest.raises(LayoutError, match="unknown layout 'cramped_rom'") as info:
        load_layout("cramped_rom")
    message = str(info.value)
    assert message.startswith("<layout>: unknown layout 'cramped_rom'; did you mean 'cramped_room', ")
    assert message.count("'cramped_") == 4, "the name and its 3 closest"


@pytest.mark.parametrize(
    ("rows", "where", "reason"),
    [
        (["XXPXX", "O1 2O", "X  X", "XDXSX"], "row 2", "ragged"),
        (["XXPXX", "O1 2O", "X Q X", "XDXSX"], "row 2, column 2", "unknown symbol 'Q'"),
        (["XXPXX", "O   O", "X   X", "XDXSX"], "", "no player start"),
        (["XXXXX", "O1 2O", "X   X", "XDXSX"], "", "no pot"),
        (["XXPXX", " 1 2O", "X   X", "XDXSX"], "row 1, column 0", "floor on the border"),
        (["XXPXX", "O1 2O", "XXXXX", "XDXSX"], "row 3, column 1", "unreachable dish dispenser"),
        (["XXPXX", "O1 3O", "X   X", "XDXSX"], "", "numbered 1..n"),
    ],
)
def test_malformed_layouts_name_row_column_and_reason(rows: list[str], where: str, reason: str) -> None:
    with pytest.raises(LayoutError, match=f"^bad.yaml.*{re.escape(reason)}") as info:
        parse_grid(rows, source="bad.yaml")
    message = str(info.value)
    assert message.startswith("bad.yaml")
    assert where in message
    assert reason in message


def test_tomato_order_needs_a_tomato_dispenser() -> None:
    with pytest.raises(LayoutError, match="tomato dispenser"):
        parse_grid(["XXPXX", "O1 2O", "X   X", "XDXSX"], orders=[Recipe(("tomato",))])


def test_yaml_format_round_trips(tmp_path: Path) -> None:
    original = load_layout("bonus_order_test")
    path = tmp_path / "copy.yaml"
    path.write_text(yaml.safe_dump(original.to_yaml_dict()))
    copy = read_layout_file(path)
    assert copy.terrain == original.terrain
    assert copy.start_positions == original.start_positions
    assert copy.orders == original.orders
    assert copy.bonus_orders == original.bonus_orders
    for recipe in original.orders:
        assert copy.recipe_book.value(recipe) == original.recipe_book.value(recipe)
        assert copy.recipe_book.time(recipe) == original.recipe_book.time(recipe)


def test_yaml_errors_name_the_field() -> None:
    with pytest.raises(LayoutError, match=r"k.yaml: colour: unknown field \(known: bonus_orders, "):
        layout_from_yaml_dict({"grid": "XXPXX\nO1 2O\nXDXSX", "colour": "red"}, "k.yaml")
    with pytest.raises(LayoutError, match=r"values.onion: expected a number, got 'lots'"):
        layout_from_yaml_dict({"grid": "XXPXX\nO1 2O\nXDXSX", "values": {"onion": "lots"}}, "k.yaml")
    with pytest.raises(LayoutError, match=r"orders\[0\]: unknown ingredient 'beef'"):
        layout_from_yaml_dict({"grid": "XXPXX\nO1 2O\nXDXSX", "orders": [["beef"]]}, "k.yaml")


def test_a_tile_table_refuses_a_second_tile_on_a_taken_symbol() -> None:
    clash = Ingredient("okra", "O", (1, 1, 1), (0, 0, 0), (2, 2, 2))
    with pytest.raises(ValueError, match="symbol 'O' is already the onion dispenser"):
        STANDARD_TILES.with_ingredient(clash)


def test_an_order_for_an_ingredient_no_tile_dispenses_is_refused() -> None:
    with pytest.raises(LayoutError, match="the orders need 'okra', which no tile dispenses"):
        parse_grid(["XXPXX", "O1 2O", "X   X", "XDXSX"], orders=[Recipe(("okra",))])
