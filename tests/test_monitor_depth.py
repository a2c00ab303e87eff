"""The fast LoRA monitor's two levers: the base cut to its first K decoder layers (``base_layers``)
and the compact prompt ``lora_monitor_v4``; both through the one prefix scorer."""

from __future__ import annotations

import copy
import json
import re
from pathlib import Path

import pytest
from conftest import tiny_train_config

from monta.prompts.choice import MONITOR_PREFIX, MONITOR_TEMPLATES
from monta.training.config import TrainConfigError, config_from_dict, load_config
from overcooked_pz.adaptation.frame import load_frames
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.planning.collisions import first_collision

ROOT = Path(__file__).parent.parent
V4 = MONITOR_TEMPLATES["lora_monitor_v4"]


def _backend(model: object, tokenizer: object) -> object:
    import threading

    from monta.backends.local import LoadedModel
    from monta.monitors.adapter_format import AdapterBackend

    loaded = LoadedModel(model, tokenizer, threading.Lock(), 0.0)
    return AdapterBackend(loaded, name="test", device="cpu", threads=1, use_cache=False)


def test_a_cut_model_has_k_layers_and_scores_as_a_hand_built_one(tiny_model: Path, frames_dir: Path) -> None:
    """keep_layers(model, 1) on the 2-layer Llama equals a 1-layer Llama given the same first
    layer, embeddings, norm and head (the hand truncation), scored by the cached-prefix scorer."""
    import torch
    import transformers

    from monta.backends.local import keep_layers
    from monta.monitors.prefix_scorer import PrefixScorer

    full = transformers.AutoModelForCausalLM.from_pretrained(tiny_model, dtype=torch.float32).eval()
    tokenizer = transformers.AutoTokenizer.from_pretrained(tiny_model)
    cut = keep_layers(copy.deepcopy(full), 1)
    assert len(cut.model.layers) == 1
    assert cut.config.num_hidden_layers == 1
    by_hand = transformers.LlamaForCausalLM(transformers.LlamaConfig(**{**full.config.to_dict(), "num_hidden_layers": 1}))
    state = {k: v for k, v in full.state_dict().items() if not k.startswith("model.layers.1.")}
    by_hand.load_state_dict(state)
    by_hand.eval()
    prompts = [V4.build(f.situation) for f in load_frames(frames_dir / "val")[:3]]
    scored = [
        PrefixScorer(_backend(m, tokenizer), MONITOR_PREFIX).score([p.suffix for p in prompts], prompts[0].options)
        for m in (cut, by_hand, full)
    ]
    assert torch.allclose(scored[0], scored[1], atol=1e-5)
    assert not torch.allclose(scored[0], scored[2], atol=1e-3), "the cut must change the scores"


def test_a_depth_past_the_model_is_refused_in_one_line(tiny_model: Path) -> None:
    import torch
    import transformers

    from monta.backends.base import BackendError
    from monta.backends.local import keep_layers

    model = transformers.AutoModelForCausalLM.from_pretrained(tiny_model, dtype=torch.float32)
    with pytest.raises(BackendError, match=re.escape("base_layers: 3, but the model has 2 decoder layers")):
        keep_layers(model, 3)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"base_layers": 0}, "base_layers: expected a positive integer, got 0"),
        ({"base_layers": "ten"}, "base_layers: expected a positive integer, got 'ten'"),
    ],
)
def test_bad_base_layers_are_refused_by_the_validator(changes: dict, message: str) -> None:
    with pytest.raises(TrainConfigError, match=re.escape(message)):
        config_from_dict({"out": "x", "data": {"frames": "f"}, **changes})


def test_an_unknown_monitor_prompt_is_refused() -> None:
    from monta.training.adapter_data import template_for

    with pytest.raises(TrainConfigError, match=re.escape("prompt: 'lora_monitor_v9' is not a monitor prompt")):
        template_for("monitor", "options", "lora_monitor_v9")


def test_runs_without_base_layers_keep_their_fingerprint() -> None:
    """The long run (configs/monitor_lora_long_cpu.yaml) resumes: its checkpoint's fingerprint,
    recorded before base_layers existed, is still the config's; a cut base is another run."""
    config = load_config(ROOT / "configs" / "monitor_lora_long_cpu.yaml")
    assert config.fingerprint() == "acdc115d785588cc"
    fast = load_config(ROOT / "configs" / "monitor_lora_fast_cpu.yaml")
    assert fast.base_layers == 10
    assert fast.fingerprint() != config.fingerprint()


def test_v4_states_the_relations_of_each_frame(frames_dir: Path) -> None:
    """Each v4 line against the oracle's and the state's own facts: the clash of the expected
    paths (its kind), each goal and held item, same target / kind, every pot, no coordinates."""
    frames = load_frames(frames_dir / "val") + load_frames(frames_dir / "train")
    collided = 0
    for frame in frames:
        s = frame.situation
        prompted = V4.build(s)
        assert prompted.prefix == MONITOR_PREFIX
        lines = prompted.suffix.splitlines()
        hit = None if any(p is None for p in s.plans) else first_collision(*oracle.expected_paths(s))
        assert lines[0] == ("clash no" if hit is None else f"clash yes {hit.kind}")
        collided += hit is not None
        gr, gh = s.goals[s.robot], s.goals[s.human]
        assert lines[1].startswith(f"you {str(type(gr)(gr.kind))}")
        assert lines[2].startswith(f"human {str(type(gh)(gh.kind))}")
        held = s.state.players[s.human].held
        assert lines[2].endswith(f"holding {'nothing' if held is None else 'soup' if held.name == 'soup' else held.name}")
        same = gr.target is not None and gr.target == gh.target
        assert lines[3] == f"same target {'yes' if same else 'no'}, kind {'yes' if gr.kind == gh.kind else 'no'}"
        assert lines[4].count("pot") == len(s.layout.pots)
        assert lines[-1] == "Answer:"
        assert not re.search(r"\(\d+, ?\d+\)", prompted.suffix), prompted.suffix
    assert 0 < collided < len(frames), "the frames hold clashes and no clashes"


def test_v4_reads_a_known_frame_word_for_word() -> None:
    """One frame of the shipped live set (a path conflict), its suffix written out by hand from v3's."""
    frames = load_frames(ROOT / "scenarios" / "live")
    frame = next(f for f in frames if f.id == KNOWN_ID)
    assert V4.build(frame.situation).suffix == KNOWN_SUFFIX


KNOWN_ID = "live_monta_07_GA-GA_s0_t027"
KNOWN_SUFFIX = (  # v3 says: a vertex clash at step 1; you: pot ingredient into pot at (8, 3), holding an
    # onion; human: serve soup from pot at (8, 2), holding a dish; pot (8,2) onion x3 cooking, pot (8,3) empty
    "clash yes vertex\n"
    "you pot ingredient pot2, holding onion\n"
    "human serve soup pot1, holding dish\n"
    "same target no, kind no\n"
    "pot1 3 onion cooking; pot2 empty\n"
    "Answer:"
)


@pytest.mark.slow
def test_a_cut_v4_monitor_trains_loads_and_answers(tiny_model: Path, frames_dir: Path, tmp_path: Path) -> None:
    """train-monitor with base_layers and prompt: the adapter records both, and LoRAMonitor cuts its
    base and builds v4 prompts from that record alone."""
    from dataclasses import replace

    from monta.monitors.lora import LoRAMonitor
    from monta.training.lora import train

    config = replace(tiny_train_config(tiny_model, frames_dir, tmp_path / "a"), base_layers=1, prompt="lora_monitor_v4")
    config = replace(config, lora=replace(config.lora, layers=None))
    train(config)
    meta = json.loads((tmp_path / "a" / "monta_adapter.json").read_text())
    assert (meta["base_layers"], meta["template_id"]) == (1, "lora_monitor_v4")
    monitor = LoRAMonitor(tmp_path / "a")
    assert len(monitor.backend.model.model.layers) == 1
    assert monitor.template.id == "lora_monitor_v4"
    decision = monitor.assess(load_frames(frames_dir / "val")[0].situation)
    assert decision.failure is None
    assert decision.raw_text in V4.build(load_frames(frames_dir / "val")[0].situation).options
