"""Hostile files: a planted pickle that would run a command when unpickled is refused in one
line by every loader (the LoRA checkpoint, the PPO policy, a saved embedding monitor), and the
command never runs (its marker file is not created)."""

from __future__ import annotations

import json
import os
import pickle
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from overcooked_pz.errors import UserError


class _Plant:
    """Unpickling this runs ``touch MARKER`` (what an attacker's checkpoint would do)."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self) -> tuple[Any, tuple[str]]:
        return os.system, (f"touch {self.marker}",)


def plant_torch_file(path: Path, marker: Path) -> Path:
    """A torch checkpoint (zip format) whose unpickling runs a command."""
    torch = pytest.importorskip("torch")
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save({"optimizer": _Plant(marker), "scheduler": {}, "rng": torch.zeros(1)}, path)
    return path


def plant_pickle_file(path: Path, marker: Path) -> Path:
    """A plain pickle (what ``np.load(allow_pickle=True)`` would execute)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(pickle.dumps(_Plant(marker)))
    return path


def test_the_plant_really_runs_a_command_when_unpickled(tmp_path: Path) -> None:
    """The fixture is dangerous for real, so the refusals below mean something."""
    marker = tmp_path / "ran"
    pickle.loads(plant_pickle_file(tmp_path / "p.pkl", marker).read_bytes())  # noqa: S301 - the point
    assert marker.exists()


def test_lora_checkpoint_with_a_planted_pickle_is_refused_in_one_line(tmp_path: Path) -> None:
    from monta.training.checkpoint import CHECKPOINT, OPTIMIZER, restore
    from monta.training.config import TrainConfigError

    marker = tmp_path / "ran"
    plant_torch_file(tmp_path / CHECKPOINT / OPTIMIZER, marker)
    with pytest.raises(TrainConfigError, match=r"optimizer\.pt: refused: not a checkpoint of tensors") as info:
        restore(tmp_path, model=None, optimizer=None, scheduler=None)  # refused before any part is touched
    assert "\n" not in str(info.value)
    assert not marker.exists()


def test_lora_checkpoint_of_tensors_and_plain_values_still_reads(tmp_path: Path) -> None:
    """Resume keeps working: AdamW's and LambdaLR's state and the RNG state load with weights_only."""
    torch = pytest.importorskip("torch")
    from monta.training.checkpoint import read_training_state

    params = [torch.nn.Parameter(torch.ones(3))]
    optimizer = torch.optim.AdamW(params, lr=0.1)
    scheduler = torch.optim.lr_scheduler.LambdaLR(optimizer, lambda s: 0.5)
    params[0].sum().backward()
    optimizer.step()
    scheduler.step()
    path = tmp_path / "optimizer.pt"
    torch.save(
        {"optimizer": optimizer.state_dict(), "scheduler": scheduler.state_dict(), "rng": torch.get_rng_state()}, path
    )
    saved = read_training_state(path)
    fresh = torch.optim.AdamW([torch.nn.Parameter(torch.ones(3))], lr=0.1)
    fresh.load_state_dict(saved["optimizer"])
    assert fresh.state_dict()["state"][0]["step"] == optimizer.state_dict()["state"][0]["step"]


def test_ppo_policy_with_a_planted_pickle_is_refused_in_one_line(tmp_path: Path) -> None:
    pytest.importorskip("torch")
    from baselines.ppo.model import META_FILE, POLICY_FILE, load_policy

    marker = tmp_path / "ran"
    (tmp_path / META_FILE).write_text(json.dumps({"obs_size": 4, "hidden": [8]}))
    plant_torch_file(tmp_path / POLICY_FILE, marker)
    with pytest.raises(UserError, match=r"policy\.pt: refused: not a file of tensors") as info:
        load_policy(tmp_path)
    assert "\n" not in str(info.value)
    assert not marker.exists()


def test_ppo_policy_that_is_a_plain_pickle_is_refused_in_one_line(tmp_path: Path) -> None:
    pytest.importorskip("torch")
    from baselines.ppo.model import META_FILE, POLICY_FILE, load_policy

    marker = tmp_path / "ran"
    (tmp_path / META_FILE).write_text(json.dumps({"obs_size": 4, "hidden": [8]}))
    plant_pickle_file(tmp_path / POLICY_FILE, marker)  # protocol 4: torch warns, then refuses
    with pytest.raises(UserError, match=r"policy\.pt: refused") as info:
        load_policy(tmp_path)
    assert "\n" not in str(info.value)
    assert not marker.exists()


def test_ppo_cli_prints_one_line_for_a_planted_policy(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("torch")
    from baselines.ppo.model import META_FILE, POLICY_FILE
    from overcooked_pz.cli import main

    marker = tmp_path / "ran"
    (tmp_path / META_FILE).write_text(json.dumps({"obs_size": 4, "hidden": [8]}))
    plant_torch_file(tmp_path / POLICY_FILE, marker)
    config = tmp_path / "sweep.yaml"
    config.write_text(
        "name: hostile\nlayouts: [cramped_room]\nteams:\n  - name: GA+ppo\n    partners: [{name: greedy}, "
        + "{name: ppo, params: {checkpoint: "
        + json.dumps(str(tmp_path))
        + "}}]\nhorizon: 5\n"
    )
    code = main(["sweep", str(config), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert "policy.pt: refused" in err
    assert "Traceback" not in err
    assert not marker.exists()


def test_embedding_monitor_with_pickled_examples_is_refused(tmp_path: Path) -> None:
    from monta.backends import FakeBackend, ResultCache
    from monta.monitors.embedding import EmbeddingMonitor

    marker = tmp_path / "ran"
    (tmp_path / "monitor.json").write_text(json.dumps({"classifier": "nearest", "classes": ["none"]}))
    plant_pickle_file(tmp_path / "examples.npy", marker)
    with pytest.raises(UserError, match=r"cannot read a saved embedding monitor .This file contains pickled"):
        EmbeddingMonitor(FakeBackend("emb", dim=8, cache=ResultCache()), path=str(tmp_path))
    assert not marker.exists()


def test_embedding_monitor_with_an_object_array_is_refused(tmp_path: Path) -> None:
    from monta.backends import FakeBackend, ResultCache
    from monta.monitors.embedding import EmbeddingMonitor

    marker = tmp_path / "ran"
    (tmp_path / "monitor.json").write_text(json.dumps({"classifier": "nearest", "classes": ["none"]}))
    np.save(tmp_path / "examples.npy", np.array([_Plant(marker)], dtype=object), allow_pickle=True)
    with pytest.raises(UserError, match=r"Object arrays cannot be loaded when allow_pickle=False"):
        EmbeddingMonitor(FakeBackend("emb", dim=8, cache=ResultCache()), path=str(tmp_path))
    assert not marker.exists()


# -- replay: bounded reads, paths kept inside the results folder, one line for bad trajectories --


def _replay(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str]:
    from overcooked_pz.cli import main

    code = main(["replay", *args])
    return code, capsys.readouterr().err.strip()


def _results_with(tmp_path: Path, record: dict[str, Any]) -> Path:
    path = tmp_path / "run" / "results.jsonl"
    path.parent.mkdir(parents=True, exist_ok=True)
    base = {"team": "GA+GA", "layout": "cramped_room", "seed": 0, "clock": "paused", "score": 0.0}
    path.write_text(json.dumps({**base, **record}) + "\n")
    return path


def _short_trajectory() -> dict[str, Any]:
    from overcooked_pz.layout import load_layout
    from overcooked_pz.rules import initial_state

    state = initial_state(load_layout("cramped_room")).to_dict()
    return {"layout": "cramped_room", "horizon": 2, "states": [state, state], "actions": [[4, 4]]}


def test_replay_refuses_a_gzip_bomb_without_expanding_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """A 3 MB .json.gz that would expand to about 3 GB stops at the cap, read in chunks."""
    import gzip

    from overcooked_pz.harness import replay

    member = gzip.compress(b" " * (10 * 1024 * 1024), compresslevel=9)  # 10 MB of JSON whitespace
    bomb = tmp_path / "bomb.json.gz"
    bomb.write_bytes(member * (3 * 1024 * 1024 // len(member)))  # ~3 MB of members, ~3 GB inflated
    monkeypatch.setattr(replay, "MAX_JSON_BYTES", 16 * 1024 * 1024)
    code, err = _replay([str(bomb), "--out", str(tmp_path / "x.gif")], capsys)
    assert code == 2
    assert err.endswith(
        f"bomb.json.gz: decompresses to more than {16 * 1024 * 1024} bytes; refused (the limit for one trajectory)"
    )
    assert "\n" not in err


@pytest.mark.parametrize(
    ("name", "match"),
    [
        ("/etc/hostname", r"trajectory_file: '/etc/hostname' leaves the results folder; refused"),
        ("../outside.json.gz", r"trajectory_file: '../outside.json.gz' leaves the results folder; refused"),
        ("trajectories/../../outside.json.gz", r"leaves the results folder"),
        (5, r"trajectory_file: expected a relative file path, got 5"),
    ],
)
def test_replay_keeps_trajectory_file_inside_the_results_folder(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], name: Any, match: str
) -> None:
    (tmp_path / "outside.json.gz").write_bytes(b"")  # would be read if the path escaped
    results = _results_with(tmp_path, {"trajectory_file": name})
    code, err = _replay([str(results), "--out", str(tmp_path / "x.gif")], capsys)
    assert code == 2
    assert re.search(match, err), err
    assert "\n" not in err


def test_replay_reads_a_trajectory_file_inside_the_results_folder(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import gzip

    results = _results_with(tmp_path, {"trajectory_file": "trajectories/ep.json.gz"})
    (results.parent / "trajectories").mkdir()
    (results.parent / "trajectories" / "ep.json.gz").write_bytes(
        gzip.compress(json.dumps(_short_trajectory()).encode())
    )
    code, _ = _replay([str(results), "--out", str(tmp_path / "x.png"), "--every", "1"], capsys)
    assert code == 0
    assert (tmp_path / "x.png").stat().st_size > 0


@pytest.mark.parametrize(
    ("change", "match"),
    [
        ({"actions": [[7, 4]]}, r"trajectory\.actions\[0\]: player 0: action 7 out of range 0\.\.5"),
        ({"actions": [["north", 4]]}, r"trajectory\.actions\[0\]: player 0: action must be an integer"),
        ({"actions": [4]}, r"trajectory\.actions\[0\]: expected a list of actions, got 4"),
        ({"actions": [[4, 4]] * 5}, r"trajectory\.actions: expected at most 2 joint actions, got 5"),
        ({"states": "many"}, r"trajectory\.states: expected a non-empty list of states"),
        ({"states": [5, 5]}, r"trajectory state 0: "),
        ({"layout": 5}, r"trajectory\.layout: expected a layout name, got 5"),
        ({"horizon": "long"}, r"trajectory\.horizon: expected a tick count >= 0, got 'long'"),
    ],
)
def test_replay_bad_trajectory_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], change: dict[str, Any], match: str
) -> None:
    path = tmp_path / "episode.json"
    path.write_text(json.dumps({**_short_trajectory(), **change}))
    code, err = _replay([str(path), "--out", str(tmp_path / "x.gif")], capsys)
    assert code == 2
    assert re.search(match, err), err
    assert "Traceback" not in err


def test_replay_deeply_nested_json_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "deep.json"
    path.write_text("[" * 100_000 + "]" * 100_000)
    code, err = _replay([str(path), "--out", str(tmp_path / "x.gif")], capsys)
    assert code == 2
    assert err.endswith("deep.json: invalid JSON: nested too deeply")


def test_lora_adapter_with_a_planted_pickle_is_refused_in_one_line(tmp_path: Path) -> None:
    """A LoRA monitor folder whose weights are a pickle (``adapter_model.bin``) is refused; peft
    reads it with ``weights_only=True`` and the loader says so in one line."""
    pytest.importorskip("torch")
    pytest.importorskip("peft")
    transformers = pytest.importorskip("transformers")
    from monta.monitors.adapter_format import load_adapter_backend

    base = tmp_path / "base"
    config = transformers.LlamaConfig(
        vocab_size=32, hidden_size=16, intermediate_size=32, num_hidden_layers=1, num_attention_heads=2
    )
    transformers.LlamaForCausalLM(config).save_pretrained(base)
    from tokenizers import Tokenizer, models

    vocab = {"<unk>": 0, "<pad>": 1, "</s>": 2, "a": 3}
    tokenizer = Tokenizer(models.WordLevel(vocab, unk_token="<unk>"))
    transformers.PreTrainedTokenizerFast(
        tokenizer_object=tokenizer, unk_token="<unk>", pad_token="<pad>", eos_token="</s>"
    ).save_pretrained(base)
    adapter = tmp_path / "adapter"
    adapter.mkdir()
    (adapter / "adapter_config.json").write_text(
        json.dumps({"peft_type": "LORA", "task_type": "CAUSAL_LM", "r": 2, "target_modules": ["q_proj"]})
    )
    marker = tmp_path / "ran"
    plant_torch_file(adapter / "adapter_model.bin", marker)
    with pytest.raises(
        UserError, match=r"adapter: refused: not a LoRA adapter of tensors \(Weights only load failed"
    ) as info:
        load_adapter_backend(adapter, {"base_model": str(base)})
    assert "\n" not in str(info.value)
    assert not marker.exists()
