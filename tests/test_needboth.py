"""Kitchens that need both players (``generate_layouts(need_both=...)``) and the shipped set."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import run_cli

from baselines import make_policy
from overcooked_pz.analysis import region_can_finish, solo_solvable
from overcooked_pz.cli.layouts import shipped_layout_paths
from overcooked_pz.generator import NEED_BOTH_KINDS, canonical_terrain, generate_layouts, handover_counters
from overcooked_pz.layout import flood, read_layout_file
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state

REPO = Path(__file__).resolve().parents[1]
SHIPPED_SET = REPO / "configs" / "generated_kitchens_needboth"
SET_SEED = 2801


def _regions(layout):
    return [flood(layout.floor, start) for start in layout.start_positions]


@pytest.fixture(scope="module")
def drawn():
    return generate_layouts(9, size=(9, 7), seed=0, need_both=NEED_BOTH_KINDS)


def test_no_player_can_serve_alone(drawn) -> None:
    assert len(drawn) == 9
    assert not any(solo_solvable(layout) for layout in drawn)


def test_both_players_together_can_serve(drawn) -> None:
    assert all(region_can_finish(layout, layout.floor) for layout in drawn)


def test_each_player_has_its_own_region_joined_by_a_handover_counter(drawn) -> None:
    for layout in drawn:
        first, second = _regions(layout)
        assert not first & second, layout.name
        assert handover_counters(layout.width, layout.height, [first, second]), layout.name


def test_every_kind_is_drawn_and_named_in_the_notes(drawn) -> None:
    assert {kind for layout in drawn for kind in NEED_BOTH_KINDS if f"({kind})" in layout.notes} == set(NEED_BOTH_KINDS)


def test_the_shipped_set_is_what_its_seed_generates() -> None:
    files = sorted(SHIPPED_SET.glob("*.yaml"))
    again = generate_layouts(len(files), size=(9, 7), seed=SET_SEED, need_both=NEED_BOTH_KINDS, name_prefix="needboth")
    assert [read_layout_file(p).terrain for p in files] == [layout.terrain for layout in again]


def test_the_shipped_set_has_no_twin_of_a_shipped_or_generated_kitchen() -> None:
    others = [read_layout_file(p) for p in shipped_layout_paths().values()]
    others += [read_layout_file(p) for p in sorted((REPO / "configs" / "generated_kitchens").glob("*.yaml"))]
    known = {canonical_terrain(layout): layout.name for layout in others}
    mine = [read_layout_file(p) for p in sorted(SHIPPED_SET.glob("*.yaml"))]
    twins = [(layout.name, known[canonical_terrain(layout)]) for layout in mine if canonical_terrain(layout) in known]
    assert twins == []
    assert len({canonical_terrain(layout) for layout in mine}) == len(mine)


def test_parking_scores_nothing_where_two_greedy_players_deliver() -> None:
    layout = read_layout_file(SHIPPED_SET / "needboth_004.yaml")

    def score(robot: str) -> float:
        players = [make_policy(robot), make_policy("greedy")]
        for i, player in enumerate(players):
            player.reset(layout, i, i)
        return rollout(layout, initial_state(layout), players, 400).score

    assert score("park") == 0.0
    assert score("greedy") > 0.0


def test_too_small_a_grid_is_refused() -> None:
    with pytest.raises(ValueError, match="at least 7x5"):
        generate_layouts(1, size=(6, 6), need_both=("split",))


@pytest.mark.slow
def test_cli_bad_kind_is_one_line_naming_the_option() -> None:
    out = run_cli("layouts", "generate", "--need-both", "cheese")
    assert out.returncode == 2
    assert "--need-both: unknown kind 'cheese'" in out.stderr
    assert "Traceback" not in out.stderr


@pytest.mark.slow
def test_cli_writes_need_both_kitchens(tmp_path: Path) -> None:
    out = run_cli("layouts", "generate", "--need-both", "handover", "--n", "2", "--seed", "3", "--out", str(tmp_path))
    assert out.returncode == 0, out.stderr
    layouts = [read_layout_file(p) for p in sorted(tmp_path.glob("*.yaml"))]
    assert [solo_solvable(layout) for layout in layouts] == [False, False]


@pytest.mark.slow
def test_cli_too_small_a_grid_is_one_line_naming_the_option() -> None:
    out = run_cli("layouts", "generate", "--need-both", "all", "--size", "6x5")
    assert out.returncode == 2
    assert "--size: --need-both kitchens need at least 7x5, got 6x5" in out.stderr
    assert "Traceback" not in out.stderr
