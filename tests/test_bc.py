"""The bc and human_proxy partners: numpy inference of the shipped models, the unstuck rule, the
games each model learned from, and the held-out guard that keeps those games out of its scoring."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from baselines.bc.model import BCModel, load_model, observation_batch, save_model
from baselines.bc.policy import CHECKPOINTS, BCPolicy, HumanProxyPolicy
from overcooked_pz import human_data
from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.errors import UserError
from overcooked_pz.harness.heldout import HeldOutError, check_human_games_held_out, learned_layouts
from overcooked_pz.layout import load_layout
from overcooked_pz.observations import ENCODERS, feature_vectors
from overcooked_pz.plugins import make_policy
from overcooked_pz.rules import initial_state

SHIPPED = [(layout, role) for layout in human_data.LAYOUTS for role in ("bc", "human_proxy")]


def _obs(model: BCModel, layout: str) -> np.ndarray:
    game = human_data.load_games(layout, "test")[0]
    return model.observations([(game.kitchen, s, 0) for s in game.states[:50]])


def test_a_batch_of_logits_is_the_logits_of_each_observation():
    model = load_model(CHECKPOINTS / "cramped_room" / "bc")
    obs = _obs(model, "cramped_room")
    np.testing.assert_allclose(model.logits(obs), np.stack([model.logits(o) for o in obs]), rtol=1e-5, atol=1e-5)


def test_logits_refuse_observations_of_another_size():
    model = load_model(CHECKPOINTS / "cramped_room" / "bc")
    with pytest.raises(ValueError, match=f"expected observations of {model.obs_size} numbers, got shape \\(2, 3\\)"):
        model.logits(np.zeros((2, 3)))


@pytest.mark.parametrize(("layout", "role"), SHIPPED)
def test_every_shipped_model_fits_held_out_people_better_than_always_stay(layout, role):
    held = load_model(CHECKPOINTS / layout / role).meta["held_out"]
    assert held["model"]["nll_ci"][1] < held["always_stay"]["nll"]


@pytest.mark.parametrize(("layout", "role", "split"), [(la, r, "train" if r == "bc" else "test") for la, r in SHIPPED])
def test_each_model_learned_from_exactly_its_splits_games(layout, role, split):
    meta = load_model(CHECKPOINTS / layout / role).meta
    assert meta["trained_on"]["games"] == [g.game_id for g in human_data.load_games(layout, split)]


def test_the_models_record_that_they_learned_old_dynamics():
    assert {load_model(CHECKPOINTS / la / r).meta["old_dynamics"] for la, r in SHIPPED} == {True}


def test_a_weights_file_holding_pickled_objects_is_refused(tmp_path):
    model = load_model(CHECKPOINTS / "cramped_room" / "bc")
    save_model(model, tmp_path)
    arrays = dict(np.load(tmp_path / "weights.npz"))
    arrays["w0"] = np.array([object()], dtype=object)
    np.savez(tmp_path / "weights.npz", **arrays)
    with pytest.raises(UserError, match="weights.npz: not a weights file without pickles"):
        load_model(tmp_path)


def _stay_model(obs_size: int, meta: dict) -> BCModel:
    """A model that (almost) always stays: zero weights, a large stay bias."""
    bias = np.zeros(6, dtype=np.float32)
    bias[ACTION_STAY] = 20.0
    weights = (np.zeros((obs_size, 6), dtype=np.float32), bias)
    return BCModel(weights, np.zeros(obs_size, np.float32), np.ones(obs_size, np.float32), meta)


def test_the_shipped_models_declare_the_featurized_observation():
    assert {load_model(CHECKPOINTS / la / r).meta["obs_type"] for la, r in SHIPPED} == {"featurized"}


def test_a_model_saved_before_obs_type_existed_loads_and_sees_the_vector_observation(tmp_path):
    layout = load_layout("cramped_room")
    state = initial_state(layout)
    old_meta = {"kind": "bc", "layout": "cramped_room", "obs": "vector", "horizon": 400, "unstuck_ticks": 3}
    save_model(_stay_model(len(feature_vectors(layout, state, 400)[0]), old_meta), tmp_path)
    policy = BCPolicy(checkpoint=str(tmp_path))
    policy.reset(layout, 1, seed=0)
    np.testing.assert_array_equal(policy.model.observe(layout, state, 1), feature_vectors(layout, state, 400)[1])


def test_a_model_naming_an_unknown_observation_is_refused_in_one_line(tmp_path):
    save_model(_stay_model(4, {"obs_type": "grid"}), tmp_path)
    with pytest.raises(UserError, match="meta.json: obs_type: expected one of featurized, vector, got 'grid'"):
        load_model(tmp_path)


def test_the_observation_batch_of_states_and_seats_is_each_items_observation():
    games = human_data.load_games("forced_coordination", "test")[:2]
    items = [(g.kitchen, g.states[t], seat) for g in games for t in (0, 90) for seat in (1, 0)]
    expected = np.stack([ENCODERS["featurized"].encode(layout, s, seat, 400) for layout, s, seat in items])
    np.testing.assert_array_equal(observation_batch("featurized", items), expected)


def test_a_temperature_divides_the_logits_before_the_softmax():
    layout = load_layout("cramped_room")
    policy = BCPolicy(temperature=10.0)
    policy.reset(layout, 0, seed=0)
    policy.model = _stay_model(policy.model.obs_size, {"unstuck_ticks": 3, "obs_type": policy.model.obs_type})
    stay = policy.probabilities(initial_state(layout))[ACTION_STAY]
    assert stay == pytest.approx(np.exp(2.0) / (np.exp(2.0) + 5))


def test_a_temperature_that_is_not_positive_is_refused_in_one_line():
    with pytest.raises(UserError, match="bc: temperature: expected a positive number, got 0"):
        BCPolicy(temperature=0)


def test_the_unstuck_rule_rules_out_the_repeated_action_once_the_state_has_repeated():
    layout = load_layout("cramped_room")
    policy = BCPolicy(unstuck_ticks=3)
    policy.reset(layout, 0, seed=0)
    policy.model = _stay_model(policy.model.obs_size, {"unstuck_ticks": 3, "obs_type": policy.model.obs_type})
    state = initial_state(layout)
    first = [policy.act(state, None) for _ in range(3)]
    assert (first, policy.probabilities(state)[ACTION_STAY]) == ([ACTION_STAY] * 3, 0.0)


def test_the_partners_are_registered_and_pick_their_layouts_model():
    layout = load_layout("coordination_ring")
    bc, proxy = make_policy("bc"), make_policy("human_proxy")
    for i, p in enumerate((bc, proxy)):
        p.reset(layout, i, seed=0)
    ids = {split: {g.game_id for g in human_data.load_games("coordination_ring", split)} for split in ("train", "test")}
    assert (bc.trained_games, proxy.trained_games) == (ids["train"], ids["test"])


def test_a_layout_without_a_shipped_model_is_refused_in_one_line():
    with pytest.raises(UserError, match="human_proxy: no shipped model for layout large_room .*train-bc"):
        HumanProxyPolicy().reset(load_layout("large_room"), 0, seed=0)


def test_the_guard_allows_a_model_on_its_own_layout():
    assert learned_layouts({"checkpoint": str(CHECKPOINTS / "cramped_room" / "bc")}, "params") == []


def test_the_guard_refuses_scoring_a_model_on_the_games_it_learned_from():
    policy = BCPolicy()
    policy.reset(load_layout("cramped_room"), 0, seed=0)
    train = [g.game_id for g in human_data.load_games("cramped_room", "train")]
    with pytest.raises(HeldOutError, match="bc: trained on 8 of the human games this scores it on"):
        check_human_games_held_out(policy.trained_games, train, "bc")


def test_the_guard_lets_a_model_be_scored_on_the_other_splits_games():
    policy = HumanProxyPolicy()
    policy.reset(load_layout("cramped_room"), 1, seed=0)
    train = [g.game_id for g in human_data.load_games("cramped_room", "train")]
    assert check_human_games_held_out(policy.trained_games, train, "human_proxy") is None


def test_the_partner_plays_in_the_core_install_without_torch():
    code = (
        "import sys; sys.modules['torch'] = None\n"
        "from baselines.bc.policy import BCPolicy\n"
        "from overcooked_pz.layout import load_layout\n"
        "from overcooked_pz.rules import initial_state\n"
        "p = BCPolicy(); layout = load_layout('forced_coordination'); p.reset(layout, 0, seed=1)\n"
        "print(p.act(initial_state(layout), None) in range(6))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.stdout.strip() == "True", proc.stderr


@pytest.mark.slow
def test_train_bc_writes_a_model_the_partner_loads(tmp_path):
    pytest.importorskip("torch")
    from baselines.bc.train import TrainSettings, train_bc

    meta = train_bc("forced_coordination", "human_proxy", tmp_path, settings=TrainSettings(hidden=(8,), epochs=1))
    policy = HumanProxyPolicy(checkpoint=str(tmp_path))
    policy.reset(load_layout("forced_coordination"), 0, seed=0)
    assert policy.trained_games == frozenset(meta["trained_on"]["games"])


def test_a_stay_weight_scales_the_stay_actions_weight_before_normalising():
    layout = load_layout("cramped_room")
    policy = BCPolicy(stay_weight=0.5)
    policy.reset(layout, 0, seed=0)
    policy.model = _stay_model(policy.model.obs_size, {"unstuck_ticks": 3, "obs_type": policy.model.obs_type})
    stay = policy.probabilities(initial_state(layout))[ACTION_STAY]
    assert stay == pytest.approx(0.5 * np.exp(20.0) / (0.5 * np.exp(20.0) + 5))


def test_a_stay_weight_outside_zero_to_one_is_refused_in_one_line():
    with pytest.raises(UserError, match="human_proxy: stay_weight: expected a number from 0 to 1, got 2"):
        HumanProxyPolicy(stay_weight=2)
