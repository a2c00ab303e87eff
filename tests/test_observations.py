"""Observation spaces an RL library accepts as is: tight bounds, a small dtype, one size across kitchens."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest

import overcooked_pz
from overcooked_pz.layout import load_layout
from overcooked_pz.observations import MAX_POTS, feature_vectors, lossless_grids, padded_size, padded_vectors
from overcooked_pz.rules import initial_state
from overcooked_pz.state import OvercookedState


def _rollout(layout: str, obs_type: str, steps: int = 60, seed: int = 0) -> tuple[list, gymnasium.spaces.Space]:
    env = overcooked_pz.parallel_env(layout=layout, obs_type=obs_type, horizon=steps)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    seen = [obs]
    while env.agents:
        obs, *_ = env.step({a: int(rng.integers(6)) for a in env.agents})
        seen.append(obs)
    return seen, env.observation_space("agent_0")


def test_grid_space_is_uint8_with_channel_bounds() -> None:
    space = overcooked_pz.parallel_env(layout="cramped_room", obs_type="grid").observation_space("agent_0")
    assert (space.dtype, int(space.high[0, 0, 10]), int(space.high[0, 0, 16]), int(space.high[0, 0, 20])) == (
        np.uint8,
        1,
        3,
        20,
    )


@pytest.mark.parametrize("layout", ["cramped_room", "monta_07", "counter_circuit"])
def test_grid_observations_stay_inside_the_tight_space(layout: str) -> None:
    seen, space = _rollout(layout, "grid")
    assert all(space.contains(o) for obs in seen for o in obs.values())


def test_grid_counts_a_cooking_soup_as_overcooked_ai_does() -> None:
    layout = load_layout("cramped_room")
    raw = initial_state(layout).to_dict()
    onion = {"name": "onion", "position": [2, 0]}
    raw["objects"] = [
        {"name": "soup", "position": [2, 0], "_ingredients": [onion] * 3, "cooking_tick": 5, "is_cooking": True,
         "is_ready": False, "is_idle": False, "cook_time": 20}
    ]
    grid = lossless_grids(layout, OvercookedState.from_dict(raw, layout.recipe_book.time), 400)[0]
    # idle onions, idle tomatoes, soup onions, soup tomatoes, cook time left, done
    assert grid[2, 0, 16:22].tolist() == [0, 0, 3, 0, 15, 0]


@pytest.mark.parametrize("layout", ["cramped_room", "monta_07", "large_room", "counter_circuit"])
def test_vector_padded_has_one_size_on_every_kitchen(layout: str) -> None:
    seen, space = _rollout(layout, "vector_padded", steps=30)
    assert (space.shape, seen[-1]["agent_0"].shape) == ((padded_size(2),), (81,))


@pytest.mark.parametrize("layout", ["cramped_room", "monta_07", "counter_circuit"])
def test_vector_padded_observations_stay_inside_the_space(layout: str) -> None:
    seen, space = _rollout(layout, "vector_padded")
    assert all(space.contains(o) for obs in seen for o in obs.values())


def test_vector_padded_holds_the_vector_values_with_pot_flags() -> None:
    layout = load_layout("monta_07")
    state = initial_state(layout)
    flat, padded = feature_vectors(layout, state, 400)[1], padded_vectors(layout, state, 400)[1]
    pots = len(layout.pots)
    slots = padded[20 : 20 + MAX_POTS * 7].reshape(MAX_POTS, 7)
    rebuilt = np.concatenate([padded[:20], slots[:pots, 1:].ravel(), padded[-5:]])
    assert np.array_equal(rebuilt, flat)
    assert slots[:, 0].tolist() == [1.0] * pots + [0.0] * (MAX_POTS - pots)


def test_gymnasium_episode_ends_at_the_horizon_without_a_registry_limit() -> None:
    env = gymnasium.make("overcooked_pz/Kitchen-v0", layout="cramped_room", partner="stay", horizon=7)
    env.reset(seed=0)
    truncated_at = next(t for t in range(1, 50) if env.step(4)[3])
    assert (truncated_at, env.spec.max_episode_steps) == (7, None)


# ---------------------------------------------------------------- featurized (Carroll et al.)
def _tiny_featurized() -> list[np.ndarray]:
    """A 5x3 kitchen: pot (1,0), onions (0,1), dishes (4,1), serving (2,2), a dish on the counter (3,0)."""
    from overcooked_pz.layout import parse_grid
    from overcooked_pz.observations import featurized_observations
    from overcooked_pz.state import DISH_ITEM, ONION_ITEM, PlayerState, Soup

    layout = parse_grid(["XPXXX", "O12 D", "XXSXX"])
    players = (PlayerState((1, 1), (0, -1), ONION_ITEM), PlayerState((2, 1), (1, 0), None))
    state = OvercookedState(players, {(1, 0): Soup(("onion",)), (3, 0): DISH_ITEM})
    return featurized_observations(layout, state, 400)


_POT_ONE_ONION = [1, 1, 0, 0, 0, 0, 1, 0, 0]  # present, reachable, empty, full, cooking, ready, onions, tomatoes, left
_BLOCK_0 = (
    [1, 0, 0, 0]  # facing north
    + [1, 0, 0, 0]  # holding an onion
    + [-1, 0, 1, 2]  # onion dispenser: turn west, interact
    + [0, 0, 0, 0]  # no tomato source
    + [3, 0, 1, 3]  # dish dispenser (4,1) beats the dish on (3,0): east, east, interact
    + [0, 0, 0, 0]  # no loose soup
    + [1, 1, 1, 3]  # serving (2,2): east, turn south, interact
    + [0, 1, 1, 2]  # empty counter (1,2): turn south, interact ((0,0) and (4,0) are unreachable)
    + _POT_ONE_ONION  # the pot, already faced: interact
    + [0, -1]
    + [0] * 11  # no second pot
    + [1, 1, 0, 1]  # non-floor north, south and west
    + [0, 0, 1, 0]  # the partner east
)
_BLOCK_1 = (
    [0, 0, 1, 0]  # facing east
    + [0, 0, 0, 0]  # empty-handed
    + [-2, 0, 1, 2]  # onion dispenser: west (onto the ego's cell: players ignored), interact
    + [0, 0, 0, 0]
    + [2, 0, 1, 2]  # dish dispenser: east, interact
    + [0, 0, 0, 0]
    + [0, 1, 1, 2]  # serving: turn south, interact
    + [0, -1, 1, 2]  # empty counter (2,0): turn north, interact
    + _POT_ONE_ONION  # west, turn north, interact
    + [-1, -1]
    + [0] * 11
    + [1, 1, 0, 0]
    + [0, 0, 0, 1]  # the ego west
)


def test_featurized_gives_carroll_style_nearest_features_from_the_ego_seat() -> None:
    np.testing.assert_array_equal(_tiny_featurized()[0], np.array(_BLOCK_0 + _BLOCK_1 + [1, 0] + [1, 1], np.float32))


def test_featurized_puts_the_partners_block_first_in_the_partners_view() -> None:
    np.testing.assert_array_equal(_tiny_featurized()[1], np.array(_BLOCK_1 + _BLOCK_0 + [-1, 0] + [2, 1], np.float32))


@pytest.mark.parametrize("layout", ["cramped_room", "forced_coordination", "counter_circuit_o_1order"])
def test_featurized_observations_stay_inside_the_space(layout: str) -> None:
    observations, space = _rollout(layout, "featurized", steps=40)
    assert all(space.contains(o[a]) for o in observations for a in o)


def test_the_interact_cost_table_gives_interact_cost_for_every_cell() -> None:
    import math

    from overcooked_pz.constants import DIRECTIONS
    from overcooked_pz.planning.bfs import interact_cost, interact_costs
    from overcooked_pz.state import PlayerState

    layout = load_layout("counter_circuit_o_1order")
    cells = list(layout.terrain_by_pos)
    mismatches = []
    for position in sorted(layout.floor)[:6]:
        for facing in DIRECTIONS:
            table = interact_costs(layout.floor, position, facing)
            player = PlayerState(position, facing)
            mismatches += [c for c in cells if table.get(c, math.inf) != interact_cost(layout, player, c)]
    assert mismatches == []
