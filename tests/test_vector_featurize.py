"""The batched ``featurized`` observation (overcooked_pz.vector.featurize) is the scalar
featuriser's, value for value, on recorded human states and on states a BC partner and a random
player reach in the batched kitchen, on the five classic layouts."""

from __future__ import annotations

import numpy as np
import pytest

from overcooked_pz.layout import CLASSIC_LAYOUTS
from overcooked_pz.observations import featurized_observations
from overcooked_pz.vector import BatchedKitchen, VectorKitchen
from overcooked_pz.vector.featurize import BatchFeaturizer


def _scalar(kitchen: VectorKitchen) -> np.ndarray:
    states = [kitchen.get_state(i) for i in range(kitchen.num_envs)]
    return np.stack([np.stack(featurized_observations(kitchen.layout, s, 400)) for s in states])


@pytest.mark.parametrize("layout", CLASSIC_LAYOUTS)
def test_batched_featurized_equals_the_scalar_one_on_recorded_human_states(layout: str) -> None:
    from overcooked_pz.human_data import load_games

    states = [s for game in load_games(layout, "test")[:2] for s in game.states[::7]]
    kitchen = VectorKitchen(layout, len(states), old_dynamics=True)
    for i, state in enumerate(states):
        kitchen.set_state(i, state)
    np.testing.assert_array_equal(BatchFeaturizer(kitchen).observe(), _scalar(kitchen))


@pytest.mark.parametrize("layout", CLASSIC_LAYOUTS)
def test_batched_featurized_equals_the_scalar_one_where_the_bc_model_and_a_random_player_go(layout: str) -> None:
    """The shipped BC model in seat 0 (reading the batched features) and a random player who
    interacts half the time, so that counters fill with onions, dishes and soups."""
    from baselines.bc.model import load_model
    from baselines.bc.policy import default_checkpoint

    model = load_model(default_checkpoint(layout, "bc"))
    batch = BatchedKitchen(layout, 16, old_dynamics=True, obs_type="vector")
    batch.reset()
    featurizer = BatchFeaturizer(batch.kitchen)
    rng = np.random.default_rng(1)
    loose = 0
    for t in range(240):
        features = featurizer.observe()
        if t % 40 == 0:
            np.testing.assert_array_equal(features, _scalar(batch.kitchen))
        joint = np.where(rng.random((16, 2)) < 0.5, 5, rng.integers(0, 6, (16, 2)))
        joint[:, 0] = model.probabilities(features[:, 0]).argmax(axis=1)
        batch.step(joint)
        loose = max(loose, int((batch.kitchen.obj[:, ~batch.kitchen.tables.is_pot] > 0).sum()))
    np.testing.assert_array_equal(featurizer.observe(), _scalar(batch.kitchen))
    assert loose > 0, "no object was ever put on a counter: the loose-object features went untested"
