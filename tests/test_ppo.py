"""PPO partner: config errors name file and field, training writes a resumable folder with a
learning curve, shaped rewards anneal, the ``ppo`` policy plays from its checkpoint, and the
core install does not import torch."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import play

pytest.importorskip("torch")

from baselines import make_policy  # noqa: E402
from baselines.ppo.config import load_config, parse_config  # noqa: E402
from baselines.ppo.policy import SHIPPED  # noqa: E402
from overcooked_pz.cli import main  # noqa: E402
from overcooked_pz.errors import UserError  # noqa: E402
from overcooked_pz.layout import load_layout  # noqa: E402
from overcooked_pz.rules import initial_state  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
PPO = "baselines.ppo.policy:PPOPolicy"
"""The ``ppo`` entry point's target (the name resolves once the package is installed)."""
TINY = {"num_envs": 4, "rollout_steps": 16, "minibatches": 2, "epochs": 1, "eval_episodes": 2, "checkpoint_every": 1}


def test_config_file_errors_name_the_file_and_field(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("layout: cramped_room\nlr: fast\n")
    with pytest.raises(UserError, match=r"bad\.yaml: lr: expected a non-negative number, got 'fast'"):
        load_config(path)
    path.write_text("layot: cramped_room\n")
    with pytest.raises(UserError, match=r"layot: unknown field; did you mean 'layout'\?"):
        load_config(path)


def test_config_rejects_non_dividing_minibatches_and_solo_layouts() -> None:
    with pytest.raises(UserError, match="minibatches: 3 does not divide"):
        parse_config({"num_envs": 4, "rollout_steps": 16, "minibatches": 3})
    with pytest.raises(UserError, match="needs a two-player layout"):
        parse_config({"layout": "cramped_room_single"})


def test_shipped_config_parses() -> None:
    config = load_config(ROOT / "configs" / "ppo_cramped.yaml")
    assert config.layout == "cramped_room"
    assert config.time_limit_min == 30


def test_shaped_reward_weight_anneals_linearly(tmp_path: Path) -> None:
    from baselines.ppo.train import _Trainer

    trainer = _Trainer(parse_config({**TINY, "out": str(tmp_path), "shaping_horizon": 1000}), None)
    weights = []
    for steps in (0, 500, 1000, 5000):
        trainer.env_steps = steps
        weights.append(trainer.shaped_coef())
    assert weights == [1.0, 0.5, 0.0, 0.0]


def test_training_writes_policy_curve_and_resumes(tmp_path: Path) -> None:
    from baselines.ppo.train import read_curve, train

    out = tmp_path / "run"
    first = train(parse_config({**TINY, "out": str(out), "total_env_steps": 4 * 16 * 2}), None, restart=True)
    assert first.updates == 2
    for name in ("policy.pt", "meta.json", "checkpoint.pt", "curve.jsonl"):
        assert (out / name).exists(), name
    resumed = train(parse_config({**TINY, "out": str(out), "total_env_steps": 4 * 16 * 3}), None)
    assert resumed.updates == 3
    assert [r["update"] for r in read_curve(out)] == [1, 2, 3]
    meta = json.loads((out / "meta.json").read_text())
    assert meta["evaluation"]["episodes"] == 2


def test_resume_refuses_an_incompatible_checkpoint(tmp_path: Path) -> None:
    from baselines.ppo.train import train

    train(parse_config({**TINY, "out": str(tmp_path), "total_env_steps": 64}), None, restart=True)
    with pytest.raises(UserError, match="the checkpoint has num_envs 4, the config 8"):
        train(parse_config({**TINY, "num_envs": 8, "out": str(tmp_path), "total_env_steps": 256}), None)


def test_ppo_partner_follows_its_network(tmp_path: Path) -> None:
    """``make_policy("ppo", checkpoint=...)`` loads the folder; with ``sample=False`` it takes
    the network's most likely action on its player's lossless grid."""
    import torch

    from baselines.ppo.model import ActorCritic, save_policy
    from overcooked_pz.observations import lossless_grid

    layout = load_layout("cramped_room")
    model = ActorCritic(5 * 4 * 26, [8])
    save_policy(tmp_path, model, {"obs": "grid", "obs_size": 520, "hidden": [8], "horizon": 400, "layout": layout.name})
    policy = make_policy(PPO, checkpoint=str(tmp_path), sample=False)
    policy.reset(layout, 1, seed=0)
    state = initial_state(layout)
    logits, _ = model(torch.as_tensor(lossless_grid(layout, state, 1, 400).reshape(1, -1), dtype=torch.float32))
    assert policy.act(state, None) == int(logits.argmax())


def test_ppo_is_declared_as_a_policy_entry_point() -> None:
    tomllib = pytest.importorskip("tomllib")

    data = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert data["project"]["entry-points"]["overcooked_pz.policies"]["ppo"] == PPO


def test_ppo_refuses_a_layout_of_another_shape() -> None:
    policy = make_policy(PPO, checkpoint=str(SHIPPED))
    with pytest.raises(UserError, match="was trained on cramped_room"):
        policy.reset(load_layout("counter_circuit"), 0, seed=0)


def test_shipped_policy_scores_in_self_play_through_the_scalar_game() -> None:
    """The shipped checkpoint, run as two scalar partners (obs from the scalar encoder, not the
    batched one it trained on), delivers soups: a stay pair scores 0, a random pair ~0."""
    layout = load_layout("cramped_room")
    agents = [make_policy(PPO, checkpoint=str(SHIPPED)) for _ in range(2)]
    assert play(layout, agents, 400).score >= 100


def test_cli_reports_a_bad_config_in_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "c.yaml"
    path.write_text("epochs: 0\n")
    assert main(["train-ppo", str(path)]) == 2
    assert "c.yaml: epochs: expected a positive integer, got 0" in capsys.readouterr().err


def test_core_and_vector_imports_do_not_load_torch() -> None:
    code = "import sys, overcooked_pz, overcooked_pz.vector, baselines, baselines.ppo; print('torch' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert out.stdout.strip() == "False"
