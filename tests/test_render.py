"""The renderers draw what the state holds: players, held items, pots, timers, annotations, files."""

from __future__ import annotations

from pathlib import Path
from types import MappingProxyType

import numpy as np
import pytest
from conftest import run_cli
from PIL import Image

import overcooked_pz
from overcooked_pz.layout import load_layout
from overcooked_pz.recipes import ALL_RECIPES
from overcooked_pz.render import (
    AGENT_COLORS,
    Annotations,
    RenderError,
    cell_box,
    cell_center,
    frame_strip,
    render_ansi,
    render_image,
    render_rgb,
    save_gif,
    save_png,
    save_strip,
)
from overcooked_pz.rules import initial_state, step
from overcooked_pz.state import Item, OvercookedState, PlayerState, Soup
from overcooked_pz.tiles import STANDARD_TILES, Ingredient

ROOT = Path(__file__).resolve().parents[1]
TILE = 40


@pytest.fixture(scope="module")
def layout():
    return load_layout("cramped_room")


def make_state(layout, *, held=None, pot=None, counter=None, timestep=0, facing=(0, -1)) -> OvercookedState:
    """cramped_room with agent 0 at (1, 2), agent 1 at (3, 1), the pot at (2, 0)."""
    objects = {}
    if pot is not None:
        objects[(2, 0)] = pot
    if counter is not None:
        objects[(0, 2)] = counter
    players = (PlayerState((1, 2), facing, held), PlayerState((3, 1), (0, -1)))
    return OvercookedState(players, MappingProxyType(objects), timestep, layout.orders, layout.bonus_orders)


def pixel(frame: np.ndarray, x: float, y: float) -> tuple[int, ...]:
    return tuple(int(v) for v in frame[int(round(y)), int(round(x))])


def crop(frame: np.ndarray, cell: tuple[int, int]) -> np.ndarray:
    left, top, right, bottom = cell_box(*cell, TILE)
    return frame[top : bottom + 1, left : right + 1]


# ---------------------------------------------------------------- rgb


def test_frame_shape_and_grid_origin(layout):
    frame = render_rgb(layout, initial_state(layout), horizon=400)
    assert frame.dtype == np.uint8
    assert frame.ndim == 3
    assert frame.shape[2] == 3
    assert frame.shape[1] == layout.width * TILE
    assert frame.shape[0] > layout.height * TILE  # the status bar sits below the grid
    assert cell_box(1, 2, TILE) == (40, 80, 79, 119)


def test_player_colours_at_cell_centres(layout):
    state = initial_state(layout)
    frame = render_rgb(layout, state)
    for i, player in enumerate(state.players):
        assert pixel(frame, *cell_center(*player.position, TILE)) == AGENT_COLORS[i]
    assert AGENT_COLORS[0][2] > AGENT_COLORS[0][1]  # agent 0 is blue
    assert AGENT_COLORS[1][1] > AGENT_COLORS[1][0]  # agent 1 is green


def test_colour_overrides(layout):
    state = initial_state(layout)
    frame = render_rgb(layout, state, colors={"agent_0": (255, 0, 255), "floor": (1, 2, 3)})
    assert pixel(frame, *cell_center(*state.players[0].position, TILE)) == (255, 0, 255)
    assert pixel(frame, *cell_center(2, 2, TILE)) == (1, 2, 3)


def test_held_onion_changes_the_player_cell(layout):
    empty = render_rgb(layout, make_state(layout))
    holding = render_rgb(layout, make_state(layout, held=Item("onion")))
    diff = np.any(empty != holding, axis=2)
    assert diff.any()
    left, top, right, bottom = cell_box(1, 2, TILE)
    assert diff[top : bottom + 1, left : right + 1].sum() == diff.sum()  # only the player's cell changed


def test_counter_object_is_drawn(layout):
    bare = crop(render_rgb(layout, make_state(layout)), (0, 2))
    with_dish = crop(render_rgb(layout, make_state(layout, counter=Item("dish"))), (0, 2))
    assert not np.array_equal(bare, with_dish)


def test_pot_timer_changes_while_cooking(layout):
    onions = ("onion",) * 3
    early = render_rgb(layout, make_state(layout, pot=Soup(onions, 2, 20)))
    later = render_rgb(layout, make_state(layout, pot=Soup(onions, 9, 20)))
    ready = render_rgb(layout, make_state(layout, pot=Soup(onions, 20, 20)))
    idle = render_rgb(layout, make_state(layout, pot=Soup(onions)))
    pots = [crop(f, (2, 0)) for f in (early, later, ready, idle)]
    for a in range(len(pots)):
        for b in range(a + 1, len(pots)):
            assert not np.array_equal(pots[a], pots[b])


def test_ready_pot_shows_green(layout):
    ready = crop(render_rgb(layout, make_state(layout, pot=Soup(("onion",) * 3, 20, 20))), (2, 0))
    green = np.all(ready == np.array((70, 210, 90), dtype=np.uint8), axis=2)
    assert green.sum() > 20


def test_status_bar_changes_with_time_and_horizon(layout):
    a = render_rgb(layout, make_state(layout, timestep=3), horizon=400)
    b = render_rgb(layout, make_state(layout, timestep=4), horizon=400)
    c = render_rgb(layout, make_state(layout, timestep=3))
    grid = layout.height * TILE
    assert np.array_equal(a[:grid], b[:grid])
    assert not np.array_equal(a[grid:], b[grid:])
    assert not np.array_equal(a[grid:], c[grid:])


def test_many_orders_wrap_into_more_rows(layout):
    one = make_state(layout)
    nine = OvercookedState(one.players, one.objects, 0, ALL_RECIPES, (ALL_RECIPES[0],))
    short, tall = render_rgb(layout, one), render_rgb(layout, nine)
    assert tall.shape[1] == short.shape[1]
    assert tall.shape[0] > short.shape[0] + 20


def test_annotations_draw_goals_paths_crosses(layout):
    state = make_state(layout)
    plain = render_rgb(layout, state)
    notes = Annotations(crosses=((2, 2),), goals={1: (3, 2)}, paths={0: [(1, 2), (1, 1), (2, 1)]}, caption="hello")
    marked = render_rgb(layout, state, annotations=notes)
    assert marked.shape[0] > plain.shape[0]  # the caption line
    cross = crop(marked, (2, 2))
    assert np.all(cross == np.array((220, 30, 30), dtype=np.uint8), axis=2).sum() > 30
    goal = crop(marked, (3, 2))
    assert np.all(goal == np.array(AGENT_COLORS[1], dtype=np.uint8), axis=2).sum() > 30
    path = crop(marked, (1, 1))
    assert np.all(path == np.array(AGENT_COLORS[0], dtype=np.uint8), axis=2).sum() > 10


def test_render_is_pure(layout):
    state = make_state(layout, pot=Soup(("onion",), -1, -1), held=Item("dish"))
    assert np.array_equal(render_rgb(layout, state), render_rgb(layout, state))
    assert render_ansi(layout, state) == render_ansi(layout, state)


def test_tile_size_and_image(layout):
    image = render_image(layout, initial_state(layout), tile=20)
    assert image.width == layout.width * 20
    with pytest.raises(RenderError, match="tile"):
        render_rgb(layout, initial_state(layout), tile=3)


def test_every_shipped_layout_renders():
    for name in ("counter_circuit", "forced_coordination", "multiplayer_schelling", "bonus_order_test"):
        layout = load_layout(name)
        frame = render_rgb(layout, initial_state(layout), horizon=100, tile=16)
        assert frame.shape[1] == layout.width * 16


# ---------------------------------------------------------------- ansi


def test_ansi_grid_players_and_lines(layout):
    text = render_ansi(layout, initial_state(layout))
    rows = text.splitlines()
    assert rows[0].replace(" ", "") == "XXPXX"
    assert "0^" in rows[2]
    assert "1^" in rows[1]
    assert "agent_0 (0) at (1,2) facing north holding nothing" in text
    assert "pot (2,0): empty" in text


def test_ansi_shows_held_item_objects_and_pot(layout):
    state = make_state(layout, held=Item("onion"), pot=Soup(("onion", "onion", "onion"), 7, 20), counter=Item("dish"))
    text = render_ansi(layout, state)
    assert "agent_0 (0) at (1,2) facing north holding onion" in text
    assert "pot (2,0): onion+onion+onion cooking 13 left" in text
    assert "P*" in text.splitlines()[0]
    assert text.splitlines()[2].startswith("d ")
    idle = render_ansi(layout, make_state(layout, pot=Soup(("onion", "tomato"))))
    assert "P2" in idle
    assert "onion+tomato idle" in idle
    ready = render_ansi(layout, make_state(layout, pot=Soup(("onion",) * 3, 20, 20)))
    assert "P!" in ready
    assert "ready" in ready


def test_ansi_facing_arrows(layout):
    for facing, arrow in (((0, -1), "^"), ((0, 1), "v"), ((1, 0), ">"), ((-1, 0), "<")):
        assert f"0{arrow}" in render_ansi(layout, make_state(layout, facing=facing)).splitlines()[2]


# ---------------------------------------------------------------- files


def test_save_png_gif_strip(tmp_path, layout):
    state = initial_state(layout)
    frames = [render_rgb(layout, state)]
    for a in ((1, 0), (5, 5), (2, 3)):
        state, _ = step(layout, state, a)
        frames.append(render_rgb(layout, state, horizon=10))
    png = save_png(frames[0], tmp_path / "sub" / "one.png")
    with Image.open(png) as im:
        assert im.size == (frames[0].shape[1], frames[0].shape[0])
    gif = save_gif(frames, tmp_path / "a.gif", fps=5)
    with Image.open(gif) as im:
        assert im.n_frames == len(frames)
    strip = save_strip(frames, tmp_path / "s.png", columns=2)
    with Image.open(strip) as im:
        assert im.width > 2 * frames[0].shape[1]
        assert im.height > 2 * frames[0].shape[0]
    assert frame_strip(frames, columns=10).width < 5 * frames[0].shape[1]


def test_save_errors(tmp_path):
    with pytest.raises(RenderError, match="no frames"):
        save_gif([], tmp_path / "x.gif")
    with pytest.raises(RenderError, match="shape"):
        save_png(np.zeros((4, 4), dtype=np.uint8), tmp_path / "x.png")
    with pytest.raises(RenderError, match="columns"):
        save_strip([np.zeros((4, 4, 3), dtype=np.uint8)], tmp_path / "x.png", columns=0)


# ---------------------------------------------------------------- environment


def _env_fn(render_mode=None):
    """PettingZoo's render test also asks for ``human`` (a pygame window); without pygame test the
    two offscreen modes only."""
    env = overcooked_pz.env(
        layout="cramped_room", horizon=20, render_mode=None if render_mode == "human" else render_mode
    )
    env.metadata = {**env.metadata, "render_modes": ["ansi", "rgb_array"]}
    return env


def test_pettingzoo_render_test():
    from pettingzoo.test import render_test

    render_test(_env_fn)


def test_env_render_modes_match_renderers():
    env = overcooked_pz.parallel_env(render_mode="rgb_array", horizon=30)
    env.reset()
    frame = env.render()
    assert np.array_equal(frame, render_rgb(env.layout, env.game_state, horizon=30))
    env = overcooked_pz.parallel_env(render_mode="ansi")
    env.reset()
    assert env.render() == render_ansi(env.layout, env.game_state)


# ---------------------------------------------------------------- CLI


def test_cli_render_writes_png(tmp_path):
    out = tmp_path / "kitchen.png"
    result = run_cli("render", "cramped_room", "--out", str(out), "--tile", "30", "--ansi", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "XXPXX" in result.stdout.replace(" ", "")
    assert out.stat().st_size > 0
    with Image.open(out) as im:
        assert im.width == 5 * 30
        assert im.height > 4 * 30


def test_cli_render_unknown_layout(tmp_path):
    result = run_cli("render", "no_such_kitchen", "--out", str(tmp_path / "k.png"), cwd=tmp_path)
    assert result.returncode == 2
    assert "unknown layout 'no_such_kitchen'" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "k.png").exists()


def test_cli_demo_writes_strip_and_gif(tmp_path):
    out, gif = tmp_path / "demo.png", tmp_path / "demo.gif"
    result = run_cli("demo", "--steps", "12", "--seed", "3", "--out", str(out), "--gif", str(gif), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "score" in result.stdout
    assert out.stat().st_size > 0
    assert gif.stat().st_size > 0
    with Image.open(out) as im:
        assert im.width > 4 * 5 * 40
        assert im.height > 2 * 4 * 40  # 8 frames, 4 to a row
    with Image.open(gif) as im:
        assert im.n_frames == 13


def test_cli_demo_bad_steps(tmp_path):
    result = run_cli("demo", "--steps", "0", cwd=tmp_path)
    assert result.returncode == 2
    assert "--steps" in result.stderr


LETTUCE = Ingredient("lettuce", "L", (90, 200, 60), (40, 120, 30), (200, 240, 180))


def test_a_third_ingredient_is_drawn_from_its_tile_table_entry() -> None:
    tiles = STANDARD_TILES.with_ingredient(LETTUCE)
    room = overcooked_pz.layout.parse_grid(
        ["XXPXX", "L1  X", "X 2 X", "XDXSX"], orders=[overcooked_pz.Recipe(("lettuce",) * 3)], tiles=tiles
    )
    state = initial_state(room)
    lettuce = Item("lettuce")
    state = OvercookedState(
        (PlayerState((1, 1), (0, -1), lettuce), state.players[1]), MappingProxyType({(4, 1): lettuce}), 0, room.orders
    )
    frame = render_rgb(room, state, tile=40)
    crate = frame[40 + 8, 0 + 20]  # the dispenser's crate, left of the pot row
    assert tuple(crate) == LETTUCE.box
    body = frame[40 + 20, 4 * 40 + 20]  # the lettuce on the counter at (4, 1)
    assert tuple(body) == LETTUCE.colour
    assert render_ansi(room, state).splitlines()[1].startswith("L 0^")
    assert render_ansi(room, state).splitlines()[1].rstrip().endswith("l")
