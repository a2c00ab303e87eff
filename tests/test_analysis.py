"""Teaming fluency: the paper's table from the 22 shipped benchmark files, hand-checked tiny
kitchens, a brute-force cross-check of the definition, and an engine-played solo delivery that
proves every benchmark kitchen solvable."""

from __future__ import annotations

import dataclasses
import random
from collections.abc import Sequence

import pytest
from conftest import run_cli

from overcooked_pz.analysis import (
    BENCHMARK_IDS,
    FluencyReport,
    _collision_points_reference,
    benchmark_layout_names,
    collision_points,
    is_collision_point,
    region_can_finish,
    solo_solvable,
    teaming_fluency,
)
from overcooked_pz.constants import ACTION_STAY, DISH_DISPENSER, POT, SERVING, Pos
from overcooked_pz.generator import random_layout
from overcooked_pz.layout import (
    Layout,
    LayoutError,
    adjacent_floor,
    flood,
    load_layout,
    parse_grid,
    shipped_layout_paths,
)
from overcooked_pz.planning import plan_to_interact
from overcooked_pz.recipes import ALL_RECIPES, Recipe
from overcooked_pz.rules import initial_state, step
from overcooked_pz.state import OvercookedState, Soup
from overcooked_pz.tiles import STANDARD_TILES

ONIONS = (Recipe(("onion", "onion", "onion")),)

PAPER_TABLE: dict[int, tuple[int, str]] = {
    1: (5, "88.37"),
    2: (5, "85.29"),
    5: (6, "80.00"),
    6: (5, "85.71"),
    7: (4, "82.61"),
    8: (5, "77.27"),
    10: (5, "61.5"),
    11: (5, "68.75"),
    14: (7, "68.18"),
    15: (7, "22.22"),
    16: (5, "73.68"),
    17: (9, "40.00"),
    18: (7, "41.67"),
    19: (12, "40.00"),
    20: (9, "18.18"),
    21: (8, "33.33"),
    22: (13, "7.14"),
    23: (12, "40.00"),
    24: (12, "42.86"),
    25: (14, "26.32"),
    26: (15, "16.67"),
    27: (15, "16.67"),
}
"""Paper id -> (collision points, fluency in percent as printed in the paper)."""


# ------------------------------------------------------------ the paper's table


def test_benchmark_ids_are_the_papers_22() -> None:
    assert BENCHMARK_IDS == tuple(sorted(PAPER_TABLE))
    assert len(BENCHMARK_IDS) == 22
    assert benchmark_layout_names()[0] == "monta_01"
    assert benchmark_layout_names()[-1] == "monta_27"


@pytest.mark.parametrize("paper_id", sorted(PAPER_TABLE))
def test_benchmark_layout_matches_paper(paper_id: int) -> None:
    layout = load_layout(f"monta_{paper_id:02d}")
    report = teaming_fluency(layout)
    collisions, printed = PAPER_TABLE[paper_id]
    decimals = len(printed.split(".")[1])
    assert report.num_collision == collisions
    assert f"{100 * report.fluency:.{decimals}f}" == printed
    assert f"{100 * report.fluency:.2f}" == f"{100 * (report.num_free - collisions) / report.num_free:.2f}"


def test_benchmark_free_cell_examples() -> None:
    assert teaming_fluency(load_layout("monta_01")).num_free == 43
    assert teaming_fluency(load_layout("monta_22")).num_free == 14


@pytest.mark.parametrize("name", benchmark_layout_names())
def test_benchmark_layout_is_a_sound_kitchen(name: str) -> None:
    layout = load_layout(name)
    assert 5 <= layout.width <= 11
    assert 5 <= layout.height <= 9
    assert layout.num_players == 2
    assert len(set(layout.start_positions)) == 2
    assert set(layout.start_positions) <= layout.floor
    assert layout.notes
    assert "\n" not in layout.notes
    assert layout.orders != ALL_RECIPES
    assert solo_solvable(layout)


def test_benchmark_set_uses_onions_and_tomatoes() -> None:
    layouts = [load_layout(n) for n in benchmark_layout_names()]
    ingredients = [layout.required_ingredients for layout in layouts]
    assert frozenset({"onion"}) in ingredients
    assert any("tomato" in i for i in ingredients)
    assert any(i == frozenset({"onion", "tomato"}) for i in ingredients)


# ------------------------------------------------------------ hand-checked kitchens


def test_one_wide_corridor_every_cell_is_a_collision_point() -> None:
    layout = parse_grid(["XXXXXXX", "O1   2P", "XXDXSXX"], orders=ONIONS)
    report = teaming_fluency(layout)
    assert report.collision_points == ((1, 1), (2, 1), (3, 1), (4, 1), (5, 1))
    assert report.fluency == 0.0


def test_open_room_with_duplicated_features_has_none() -> None:
    layout = parse_grid(["XOPDSX", "O    S", "D 12 P", "XSDPOX"], orders=ONIONS)
    report = teaming_fluency(layout)
    assert report.num_free == 8
    assert report.num_collision == 0
    assert report.fluency == 1.0


def test_doorway_to_empty_spur_is_a_collision_point_but_the_spur_end_is_not() -> None:
    # The spur (4,2)-(4,3) holds no feature: whoever waits in (4,2) shuts a partner in (4,3) off.
    layout = parse_grid(["XXPSXX", "O1  2X", "XDXX X", "XXXX X", "XXXXXX"], orders=ONIONS)
    report = teaming_fluency(layout)
    assert (4, 2) in report.collision_points
    assert (4, 3) not in report.collision_points
    assert (4, 1) in report.collision_points  # cuts the spur off too


def test_sole_access_cell_of_a_feature_is_a_collision_point() -> None:
    # onions only from (1,1), pot only from (3,1), dishes only from (1,2), serving only from (3,2)
    layout = parse_grid(["XXXXX", "O1 2P", "X   X", "XDXSX"], orders=ONIONS)
    report = teaming_fluency(layout)
    assert report.collision_points == ((1, 1), (3, 1), (1, 2), (3, 2))


def test_second_order_makes_a_tomato_only_cell_harmless() -> None:
    grid = ["XXXXXXX", "O1   2P", "X     X", "XTXDXSX"]
    both = teaming_fluency(parse_grid(grid, orders=(Recipe(("onion", "tomato")),)))
    either = teaming_fluency(parse_grid(grid, orders=(Recipe(("onion", "tomato")), Recipe(("onion",)))))
    assert (1, 2) in both.collision_points
    assert (1, 2) not in either.collision_points


def test_split_floor_makes_every_cell_a_collision_point() -> None:
    report = teaming_fluency(load_layout("forced_coordination"))
    assert report.num_collision == report.num_free
    assert report.fluency == 0.0


def test_report_is_frozen_and_counts() -> None:
    report = teaming_fluency(load_layout("cramped_room"))
    assert isinstance(report, FluencyReport)
    assert (report.num_free, report.num_collision) == (6, 3)
    assert report.fluency == 0.5
    with pytest.raises(dataclasses.FrozenInstanceError, match="cannot assign to field"):
        report.fluency = 1.0  # type: ignore[misc]


# ------------------------------------------------------------ the definition, brute force


def _naive_collision_points(layout: Layout) -> tuple[Pos, ...]:
    """Straight from the paper: for every blocked cell, try every partner cell's region."""
    out = []
    for cell in sorted(layout.floor, key=lambda p: (p[1], p[0])):
        rest = layout.floor - {cell}
        if any(not region_can_finish(layout, flood(rest, partner)) for partner in rest):
            out.append(cell)
    return tuple(out)


@pytest.mark.parametrize("name", sorted(shipped_layout_paths()))
def test_matches_brute_force_definition(name: str) -> None:
    layout = load_layout(name)
    report = teaming_fluency(layout)
    assert report.collision_points == _naive_collision_points(layout)
    assert all(is_collision_point(layout, c) for c in report.collision_points)


@pytest.mark.parametrize("name", sorted(shipped_layout_paths()))
def test_linear_pass_equals_the_reference_on_shipped_layouts(name: str) -> None:
    layout = load_layout(name)
    assert collision_points(layout) == _collision_points_reference(layout)


def _random_grid(rng: random.Random, width: int, height: int) -> Layout | None:
    """A random kitchen, floor often split into pockets, features anywhere on counters, 1-2 orders."""
    rows = [["X"] * width for _ in range(height)]
    floor = [(x, y) for y in range(1, height - 1) for x in range(1, width - 1) if rng.random() < rng.uniform(0.4, 0.9)]
    for x, y in floor:
        rows[y][x] = " "
    cells = set(floor)
    counters = [
        (x, y)
        for y in range(height)
        for x in range(width)
        if rows[y][x] == "X" and {(x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)} & cells
    ]
    if len(floor) < 2 or len(counters) < 8:
        return None
    for (x, y), symbol in zip(rng.sample(counters, rng.randint(5, 8)), "PODSTPOD"):
        rows[y][x] = symbol
    for k, (x, y) in enumerate(rng.sample(floor, 2)):
        rows[y][x] = str(k + 1)
    try:
        return parse_grid(["".join(r) for r in rows], orders=rng.sample(ALL_RECIPES, rng.randint(1, 2)))
    except LayoutError:
        return None


def test_linear_pass_equals_the_reference_on_random_grids() -> None:
    rng = random.Random(13)
    layouts = [g for _ in range(400) if (g := _random_grid(rng, rng.randint(4, 11), rng.randint(4, 9)))]
    assert len(layouts) > 100
    for layout in layouts:
        assert collision_points(layout) == _collision_points_reference(layout), layout.grid_string()


def test_linear_pass_equals_the_reference_on_generated_kitchens() -> None:
    rng = random.Random(5)
    layouts = []
    while len(layouts) < 15:
        size = (rng.randint(6, 10), rng.randint(5, 8))
        layout = random_layout(rng, size=size, num_free=rng.randint(8, 20), orders=ONIONS, name="g")
        if layout is not None:
            layouts.append(layout)
    for layout in layouts:
        assert collision_points(layout) == _collision_points_reference(layout), layout.grid_string()


def test_linear_pass_handles_a_30x30_kitchen_like_the_reference() -> None:
    rng = random.Random(2)
    rows = [["X"] * 30 for _ in range(30)]
    for y in range(1, 29):
        for x in range(1, 29):
            if y == 1 or rng.random() > 0.3:
                rows[y][x] = " "
    rows[0][3], rows[0][6], rows[0][9], rows[0][12] = "P", "O", "D", "S"
    rows[1][1], rows[1][28] = "1", "2"
    layout = parse_grid(["".join(r) for r in rows], orders=ONIONS)
    found = collision_points(layout)
    assert found == _collision_points_reference(layout)
    assert len(found) > 20  # the pocketed floor makes many cells collision points: the case is not trivial


# ------------------------------------------------------------ solvable, in the engine


def _act(layout: Layout, state: OvercookedState, worker: int, action: int) -> tuple[OvercookedState, float]:
    joint = [ACTION_STAY] * layout.num_players
    joint[worker] = action
    new, info = step(layout, state, joint)
    return new, info.sparse


def _go_interact(
    layout: Layout, state: OvercookedState, worker: int, targets: Sequence[Pos]
) -> tuple[OvercookedState, float]:
    """Walk to the nearest reachable target (the partner blocks its cell), face it and interact."""
    me = state.players[worker]
    blocked = [p.position for i, p in enumerate(state.players) if i != worker]
    plans = [plan_to_interact(layout, me.position, me.orientation, t, blocked) for t in targets]
    plan = min((p for p in plans if p is not None), key=lambda p: p.cost)
    reward = 0.0
    for action in plan.actions:
        state, r = _act(layout, state, worker, action)
        reward += r
    return state, reward


def _solo_region(layout: Layout, worker: int) -> set[Pos]:
    partners = {p for i, p in enumerate(layout.start_positions) if i != worker}
    return flood(layout.floor - partners, layout.start_positions[worker])


def _reachable(layout: Layout, region: set[Pos], symbol: str) -> list[Pos]:
    return [c for c in layout.locations(symbol) if adjacent_floor(layout, c) & region]


def _solo_delivery(layout: Layout, worker: int) -> float:
    """One player cooks and serves an order alone, through the engine, while the partner stays."""
    region = _solo_region(layout, worker)
    recipe = next(
        r for r in layout.orders if all(_reachable(layout, region, STANDARD_TILES.dispenser_of[i]) for i in r.ingredients)
    )
    pot = _reachable(layout, region, POT)[:1]
    state = initial_state(layout)
    for ingredient in recipe.ingredients:
        state, _ = _go_interact(layout, state, worker, _reachable(layout, region, STANDARD_TILES.dispenser_of[ingredient]))
        state, _ = _go_interact(layout, state, worker, pot)
    state, _ = _go_interact(layout, state, worker, pot)  # empty-handed interact starts the cooking
    state, _ = _go_interact(layout, state, worker, _reachable(layout, region, DISH_DISPENSER))
    for _ in range(200):
        soup = state.objects.get(pot[0])
        if isinstance(soup, Soup) and soup.is_ready:
            break
        state, _ = _act(layout, state, worker, ACTION_STAY)
    state, _ = _go_interact(layout, state, worker, pot)
    state, reward = _go_interact(layout, state, worker, _reachable(layout, region, SERVING))
    return reward


@pytest.mark.parametrize("name", benchmark_layout_names())
def test_benchmark_layout_delivers_in_the_engine(name: str) -> None:
    layout = load_layout(name)
    workers = [i for i in range(layout.num_players) if region_can_finish(layout, _solo_region(layout, i))]
    assert workers
    for worker in workers:
        assert _solo_delivery(layout, worker) > 0


# ------------------------------------------------------------ CLI


def test_cli_analyze_smoke() -> None:
    out = run_cli("layouts", "analyze", "monta_07")
    assert out.returncode == 0, out.stderr
    assert "monta_07" in out.stdout
    assert "9x6" in out.stdout
    assert "82.61%" in out.stdout


def test_cli_analyze_default_is_the_benchmark_sorted_by_fluency(tmp_path) -> None:
    out = run_cli("layouts", "analyze", "--png-dir", str(tmp_path))
    assert out.returncode == 0, out.stderr
    rows = [line.split()[0] for line in out.stdout.splitlines()[1:] if line.startswith("monta_")]
    assert rows[0] == "monta_01"
    assert rows[-1] == "monta_22"
    assert len(rows) == 22
    assert len(list(tmp_path.glob("monta_*.png"))) == 22


def test_cli_analyze_unknown_layout_is_a_user_error() -> None:
    out = run_cli("layouts", "analyze", "no_such_kitchen")
    assert out.returncode == 2
    assert "no_such_kitchen" in out.stderr
    assert "Traceback" not in out.stderr


def test_cli_list_names_sources() -> None:
    out = run_cli("layouts", "list")
    assert out.returncode == 0
    lines = dict(line.split() for line in out.stdout.splitlines())
    assert lines["monta_19"] == "benchmark"
    assert lines["cramped_room"] == "overcooked_ai"
