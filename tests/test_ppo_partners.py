"""train-ppo beside a partner: the BC model samples from its softmax in its own seat, seats
alternate or are redrawn, greedy runs alongside, resume is exact and refuses a hostile pickle,
the progress line, ETA and diagnostics, and the batched kitchen stays the scalar one with the
BC partner stepping in it."""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

pytest.importorskip("torch")

from conftest import bc_stand_in  # noqa: E402

from baselines.ppo.config import parse_config  # noqa: E402
from baselines.ppo.partners import BCPartner, PolicyPartner, joint_actions, learner_slots, sample  # noqa: E402
from overcooked_pz.cli import main  # noqa: E402
from overcooked_pz.errors import UserError  # noqa: E402
from overcooked_pz.progress import Progress  # noqa: E402
from overcooked_pz.vector import BatchedKitchen  # noqa: E402

TINY = {"num_envs": 4, "rollout_steps": 16, "minibatches": 2, "epochs": 1, "eval_episodes": 2, "checkpoint_every": 1}
STEPS = 4 * 16


@pytest.fixture
def bc(tmp_path: Path) -> Path:
    pytest.importorskip("baselines.bc.model")
    return bc_stand_in(tmp_path / "bc")


def _vector(num_envs: int) -> tuple[BatchedKitchen, np.ndarray]:
    kitchens = BatchedKitchen("cramped_room", num_envs, obs_type="vector")
    return kitchens, kitchens.reset()


def test_bc_partner_samples_the_models_softmax_from_its_own_seat(bc: Path) -> None:
    from baselines.bc.model import load_model

    model = load_model(bc)
    kitchens, vector = _vector(6)
    partner = BCPartner(model, 6, "alternate", np.random.default_rng(7))
    got = partner.act(kitchens, vector)
    own_seat = vector[np.arange(6), np.arange(6) % 2]
    assert got.tolist() == sample(model.probabilities(own_seat), np.random.default_rng(7)).tolist()


def test_batched_bc_partner_has_the_scalar_policys_distribution_unstuck_included() -> None:
    """The shipped cramped_room BC model, batched, gives each kitchen the distribution the scalar
    ``bc`` policy gives that kitchen's state, through the stuck moments its unstuck rule handles."""
    from baselines.bc.policy import BCPolicy, _key, default_checkpoint

    folder = default_checkpoint("cramped_room", "bc")
    n = 16
    kitchens = BatchedKitchen("cramped_room", n, obs_type="vector", old_dynamics=True)
    vector = kitchens.reset()
    from baselines.bc.model import load_model

    partner = BCPartner(load_model(folder), n, "alternate", np.random.default_rng(0))
    scalar = [BCPolicy(checkpoint=str(folder)) for _ in range(n)]
    for i, policy in enumerate(scalar):
        policy.reset(kitchens.layout, i % 2, seed=i)
    for _ in range(120):
        states = [kitchens.kitchen.get_state(i) for i in range(n)]
        want = np.stack([policy.probabilities(state) for policy, state in zip(scalar, states)])
        np.testing.assert_allclose(partner.probabilities(kitchens, vector), want, atol=1e-6)
        actions = partner.act(kitchens, vector)
        for policy, state, action in zip(scalar, states, actions):
            policy._history.append((_key(state), int(action)))  # the scalar policy records what was played
        joint = np.full((n, 2), 4)
        joint[np.arange(n), partner.seats] = actions
        vector = kitchens.step(joint).obs
    assert sum(policy.stats.counters.get("unstuck", 0) for policy in scalar) > 0


def test_sample_follows_the_probabilities() -> None:
    probs = np.tile([0.0, 0.25, 0.0, 0.75, 0.0, 0.0], (20_000, 1))
    counts = np.bincount(sample(probs, np.random.default_rng(0)), minlength=6)
    assert counts[[0, 2, 4, 5]].sum() == 0
    assert abs(counts[3] / 20_000 - 0.75) < 0.01


def test_joint_actions_put_the_partner_in_its_seat_and_the_learner_in_the_other(tmp_path: Path) -> None:
    pytest.importorskip("baselines.bc.model")
    from baselines.bc.model import load_model

    partner = BCPartner(load_model(bc_stand_in(tmp_path, favour=5)), 4, "alternate", np.random.default_rng(0))
    kitchens, vector = _vector(4)
    slots = learner_slots(4, partner)
    joint = joint_actions(kitchens, partner, np.array([1, 2, 3, 0]), slots, vector)
    assert joint.tolist() == [[5, 1], [2, 5], [5, 3], [0, 5]]


def test_seats_alternate_or_are_redrawn_at_each_episode_start() -> None:
    alternate = PolicyPartner("stay", 4, "alternate", np.random.default_rng(0))
    assert alternate.seats.tolist() == [0, 1, 0, 1]
    rand = PolicyPartner("stay", 64, "random", np.random.default_rng(0))
    first = rand.seats.copy()
    kitchens, _ = _vector(64)
    rand.episode_start(np.ones(64, dtype=bool), kitchens)
    assert set(first.tolist()) == {0, 1}
    assert not np.array_equal(first, rand.seats)


def test_greedy_partner_runs_alongside_and_delivers(tmp_path: Path) -> None:
    """An untrained learner beside GA: GA's soups score (a stay partner would leave 0)."""
    from baselines.ppo.evaluate import evaluate
    from baselines.ppo.train import _Trainer

    config = parse_config({**TINY, "out": str(tmp_path), "partner": "greedy", "eval_episodes": 2})
    result = evaluate(_Trainer(config, None).model, config, 2)
    assert result["sparse_mean"] >= 40


def test_bc_training_records_partner_and_old_dynamics(bc: Path, tmp_path: Path) -> None:
    from baselines.ppo.train import train

    out = tmp_path / "run"
    config = {**TINY, "out": str(out), "total_env_steps": STEPS, "partner": "bc", "partner_checkpoint": str(bc)}
    result = train(parse_config({**config, "old_dynamics": True, "partner_seat": "random"}), None, restart=True)
    meta = json.loads((out / "meta.json").read_text())
    assert (meta["partner"], meta["partner_checkpoint"], meta["partner_seat"]) == ("bc", str(bc), "random")
    assert meta["old_dynamics"] is True
    assert [result.evaluation[f"learner_seat{s}"]["episodes"] for s in (0, 1)] == [1, 1]


def test_training_notes_a_bc_partner_learned_under_other_rules(bc: Path, tmp_path: Path) -> None:
    from baselines.ppo.train import train

    stream = io.StringIO()
    config = {**TINY, "out": str(tmp_path), "total_env_steps": STEPS, "partner": "bc", "partner_checkpoint": str(bc)}
    train(parse_config(config), stream, restart=True)
    assert (
        "note: the bc partner learned under old_dynamics True; the config has old_dynamics False" in stream.getvalue()
    )


def test_resume_with_a_partner_continues_exactly(bc: Path, tmp_path: Path) -> None:
    """Two updates, then a resumed third, log what three straight updates log (partner RNG,
    seats, kitchens and counters all come back from the weights_only checkpoint; lr constant,
    since its annealing follows the total)."""
    from baselines.ppo.train import read_curve, train

    def config(out: Path, updates: int) -> object:
        return parse_config({**TINY, "out": str(out), "total_env_steps": STEPS * updates, "horizon": 24, "anneal_lr": False,
                             "partner": "bc", "partner_checkpoint": str(bc), "partner_seat": "random"})  # fmt: skip

    train(config(tmp_path / "a", 2), None, restart=True)
    train(config(tmp_path / "a", 3), None)
    train(config(tmp_path / "b", 3), None, restart=True)
    keys = ("episodes", "sparse_mean", "shaped_mean", "policy_loss", "value_loss", "approx_kl")
    resumed, straight = ([[r[k] for k in keys] for r in read_curve(tmp_path / d)] for d in "ab")
    assert resumed == straight


class _Hostile:
    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self) -> tuple[object, tuple[str, str]]:
        return open, (str(self.marker), "w")


def test_resume_refuses_a_hostile_checkpoint_in_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import torch

    out, marker = tmp_path / "run", tmp_path / "pwned"
    out.mkdir()
    torch.save({"format": "overcooked_pz.ppo.checkpoint/2", "model": _Hostile(marker)}, out / "checkpoint.pt")
    path = tmp_path / "c.yaml"
    path.write_text(json.dumps({**TINY, "out": str(out), "total_env_steps": STEPS}))
    assert main(["train-ppo", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert "checkpoint.pt: refused: it holds more than tensors and plain data" in err
    assert len(err.splitlines()) == 1
    assert not marker.exists()


def test_progress_eta_follows_a_binding_time_limit() -> None:
    progress = Progress(1000, io.StringIO(), limit_s=60)
    progress.start -= 10  # one unit in 10 s: 9,990 s to go by count, 50 s by the limit
    progress.update(1)
    assert " eta 50s (time limit)" in progress.line()
    unlimited = Progress(1000, io.StringIO())
    unlimited.start -= 10
    unlimited.update(1)
    assert " eta 9990s" in unlimited.line()


def test_progress_shows_shaped_return_and_a_rerun_past_the_limit_says_so(tmp_path: Path) -> None:
    from baselines.ppo.train import train

    config = parse_config({**TINY, "out": str(tmp_path), "horizon": 16, "total_env_steps": STEPS * 50,
                           "time_limit_min": 1e-6})  # fmt: skip
    first = io.StringIO()
    train(config, first, restart=True)
    assert "time limit: stopped at update 1/50" in first.getvalue()
    assert "shaped " in first.getvalue().split("per episode: ")[-1]
    again = io.StringIO()
    result = train(config, again)
    assert result.updates == 1
    assert "nothing to train: the checkpoint has used its time limit" in again.getvalue()


def test_curve_logs_cleanrl_diagnostics(tmp_path: Path) -> None:
    from baselines.ppo.train import read_curve, train

    train(parse_config({**TINY, "out": str(tmp_path), "total_env_steps": STEPS}), None, restart=True)
    line = read_curve(tmp_path)[0]
    missing = {"approx_kl", "clipfrac", "explained_variance", "entropy", "value_loss", "policy_loss"} - set(line)
    assert missing == set()


def test_explained_variance_is_one_for_a_perfect_critic_and_zero_for_a_constant() -> None:
    import torch

    from baselines.ppo.train import explained_variance

    returns = torch.tensor([1.0, 2.0, 3.0, 6.0])
    assert explained_variance(returns.clone(), returns) == pytest.approx(1.0)
    assert explained_variance(torch.full((4,), 7.0), returns) == pytest.approx(0.0)


def test_tensorboard_missing_is_one_line(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from baselines.ppo.train import train

    monkeypatch.setitem(sys.modules, "torch.utils.tensorboard", None)
    with pytest.raises(UserError, match=r"--tensorboard: needs the tensorboard package .*pip install tensorboard"):
        train(parse_config({**TINY, "out": str(tmp_path), "total_env_steps": STEPS}), None, tensorboard=True)


def test_config_names_an_unknown_partner_and_a_misplaced_checkpoint() -> None:
    with pytest.raises(
        UserError, match=r"partner: 'bx' is not self or a policy; one of self, bc, greedy, human_proxy, "
    ):
        parse_config({"partner": "bx"})
    with pytest.raises(UserError, match="partner_checkpoint: only a bc partner reads one"):
        parse_config({"partner": "greedy", "partner_checkpoint": "x"})


def test_bc_checkpoint_of_another_layout_or_missing_is_refused(tmp_path: Path) -> None:
    pytest.importorskip("baselines.bc.model")
    from baselines.ppo.train import _Trainer

    other = bc_stand_in(tmp_path / "other", "asymmetric_advantages")
    with pytest.raises(UserError, match="a BC model of 'asymmetric_advantages', the config's layout is 'cramped_room'"):
        _Trainer(
            parse_config({**TINY, "out": str(tmp_path / "r"), "partner": "bc", "partner_checkpoint": str(other)}), None
        )
    with pytest.raises(UserError, match="no BC model there"):
        _Trainer(
            parse_config({**TINY, "out": str(tmp_path / "r"), "partner": "bc", "partner_checkpoint": str(tmp_path)}),
            None,
        )


def _differential_beside(model: Any, layout: str, steps: int, horizon: int, old_dynamics: bool, seed: int) -> Any:
    """The differential check with a BC partner of ``model`` choosing from the batched kitchen's own
    observations (as in training), random seats, and a random learner that interacts often."""
    from overcooked_pz.vector.differential import run_differential

    n = 8
    partner = BCPartner(model, n, "random", np.random.default_rng(seed))
    learner_rng = np.random.default_rng(seed + 1)

    def choose(t: int, obs: dict[str, np.ndarray], batch: BatchedKitchen) -> np.ndarray:
        if t and t % 100 == 0:
            partner.episode_start(np.ones(n, dtype=bool), batch)
        learner = np.where(learner_rng.random(n) < 0.3, 5, learner_rng.integers(0, 6, n))
        return joint_actions(batch, partner, learner, learner_slots(n, partner), obs["vector"])

    return run_differential(layout, n, steps, None, batch_actions=choose, old_dynamics=old_dynamics, horizon=horizon)


@pytest.mark.parametrize("old_dynamics", [True, False])
def test_batched_kitchen_equals_scalar_with_the_bc_partner_stepping_in_it(bc: Path, old_dynamics: bool) -> None:
    from baselines.bc.model import load_model

    result = _differential_beside(load_model(bc), "cramped_room", 400, 200, old_dynamics, seed=3)
    assert result.transitions == 8 * 400
    assert result.resets == 8 * 2


@pytest.mark.parametrize("layout", ["cramped_room", "forced_coordination"])
def test_batched_kitchen_equals_scalar_with_the_shipped_featurized_bc_partner_stepping_in_it(layout: str) -> None:
    """As training runs it beside the shipped BC model: its ``featurized`` observations built
    batched from the kitchen's arrays, old dynamics."""
    from baselines.bc.model import load_model
    from baselines.bc.policy import default_checkpoint

    model = load_model(default_checkpoint(layout, "bc"))
    assert model.obs_type == "featurized"
    result = _differential_beside(model, layout, 300, 150, True, seed=5)
    assert result.transitions == 8 * 300


@pytest.mark.parametrize("path", sorted((Path(__file__).resolve().parents[1] / "configs").glob("ppo_bc_*.yaml")))
def test_ppo_bc_configs_train_beside_the_layouts_bc_model_under_old_dynamics(path: Path) -> None:
    from baselines.ppo.config import load_config

    config = load_config(path)
    assert (config.layout, config.partner, config.old_dynamics) == (path.stem.removeprefix("ppo_bc_"), "bc", True)


def test_ppo_bc_configs_cover_the_five_classic_layouts() -> None:
    names = {p.stem for p in (Path(__file__).resolve().parents[1] / "configs").glob("ppo_bc_*.yaml")}
    classic = (
        "cramped_room",
        "asymmetric_advantages",
        "coordination_ring",
        "forced_coordination",
        "counter_circuit_o_1order",
    )
    assert names == {f"ppo_bc_{layout}" for layout in classic}


def test_ppo_with_proxy_without_anything_to_evaluate_says_so_in_one_line() -> None:
    script = Path(__file__).resolve().parents[1] / "scripts" / "ppo_with_proxy.py"
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert (done.returncode, done.stderr.strip()) == (2, "error: give a policy folder or --layout for the --agent rows")


def test_init_policy_starts_a_fresh_run_from_a_trained_policys_weights(bc: Path, tmp_path: Path) -> None:
    """With lr 0 the run ends with exactly the weights it started from: the given policy's."""
    import torch

    from baselines.ppo.model import load_policy
    from baselines.ppo.train import train

    train(parse_config({**TINY, "out": str(tmp_path / "sp"), "total_env_steps": STEPS}), None)
    config = parse_config({**TINY, "out": str(tmp_path / "ft"), "total_env_steps": STEPS, "lr": 0.0,
                           "init_policy": str(tmp_path / "sp"), "partner": "bc", "partner_checkpoint": str(bc)})  # fmt: skip
    train(config, None)
    start, _ = load_policy(tmp_path / "sp")
    end, _ = load_policy(tmp_path / "ft")
    for (name, a), b in zip(start.state_dict().items(), end.state_dict().values()):
        assert torch.equal(a, b), name


def test_init_policy_of_another_network_is_refused_in_one_line(tmp_path: Path) -> None:
    from baselines.ppo.train import train

    train(parse_config({**TINY, "out": str(tmp_path / "sp"), "total_env_steps": STEPS}), None)
    config = parse_config({**TINY, "out": str(tmp_path / "b"), "hidden": [32], "init_policy": str(tmp_path / "sp")})
    with pytest.raises(UserError, match=r"init_policy: .*sp: the policy has hidden \[64, 64\], the config \[32\]"):
        train(config, None)


def test_training_holds_numpys_blas_to_the_configs_threads() -> None:
    threadpoolctl = pytest.importorskip("threadpoolctl")
    from baselines.ppo.train import blas_threads

    with threadpoolctl.threadpool_limits(2, user_api="blas"), blas_threads(1):  # from 2, whatever the machine
        inside = {i["num_threads"] for i in threadpoolctl.threadpool_info() if i["user_api"] == "blas"}
    assert inside == {1}
