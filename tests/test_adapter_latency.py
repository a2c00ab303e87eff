"""The adapters' latency options (the backend's int8 decoder) and the kept learning-curve adapters
measured on held-out frames (monta/training/curve.py)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from monta.backends import make_backend
from monta.training.curve import RESULT, frames_hash, kept_adapters, measure_point
from overcooked_pz.adaptation.frame import load_frames
from overcooked_pz.errors import UserError

ROOT = Path(__file__).resolve().parents[1]


def _kept(run: Path, steps: list[int]) -> None:
    for step in steps:
        folder = run / "curve" / f"step_{step:06d}"
        folder.mkdir(parents=True)
        (folder / "monta_adapter.json").write_text('{"format": "monta-lora-adapter/1", "task": "path_adapter"}')


def test_an_unknown_quantize_value_is_one_backend_error() -> None:
    with pytest.raises(UserError, match="quantize: expected null or int8, got 'int4'"):
        make_backend({"kind": "local", "quantize": "int4"})


def test_kept_adapters_picks_evenly_spaced_points_with_the_first_and_last(tmp_path: Path) -> None:
    _kept(tmp_path, [0, 40, 80, 120, 160])
    assert [p.name for p in kept_adapters(tmp_path, points=3)] == ["step_000000", "step_000080", "step_000160"]


def test_kept_adapters_refuses_a_step_the_run_did_not_keep(tmp_path: Path) -> None:
    _kept(tmp_path, [0, 40])
    with pytest.raises(UserError, match="kept no adapter at step 80"):
        kept_adapters(tmp_path, steps=[0, 80])


def test_a_run_without_kept_adapters_is_one_error(tmp_path: Path) -> None:
    with pytest.raises(UserError, match="train with train.keep_curve: true"):
        kept_adapters(tmp_path)


def test_a_measured_point_is_read_back_for_the_same_frames(tmp_path: Path) -> None:
    _kept(tmp_path, [40])
    frames = load_frames(ROOT / "scenarios" / "path_adaptation")[:3]
    folder = tmp_path / "curve" / "step_000040"
    (folder / RESULT).write_text(json.dumps({"frames_hash": frames_hash(frames), "step": 40, "SR": 0.5}))
    assert measure_point(folder, frames)["SR"] == 0.5


def test_int8_decoder_leaves_the_output_head_in_full_precision(tiny_model: Path) -> None:
    torch = pytest.importorskip("torch")
    transformers = pytest.importorskip("transformers")
    from monta.backends.local import int8_decoder

    model = transformers.AutoModelForCausalLM.from_pretrained(tiny_model, torch_dtype=torch.float32).eval()
    quantized = int8_decoder(model)
    assert type(quantized.lm_head) is torch.nn.Linear
    assert "quantized" in type(quantized.model.layers[0].self_attn.q_proj).__module__


def test_int8_decoder_scores_close_to_full_precision(tiny_model: Path) -> None:
    torch = pytest.importorskip("torch")
    transformers = pytest.importorskip("transformers")
    from monta.backends.local import int8_decoder
    from monta.backends.scoring import OptionTree, score_option_trie

    model = transformers.AutoModelForCausalLM.from_pretrained(tiny_model, torch_dtype=torch.float32).eval()
    tree = OptionTree(tuple(range(3, 40)), ((5, 6, 7), (5, 6, 8), (9, 10)))
    with torch.inference_mode():
        full = score_option_trie(model, tree, "cpu")
        int8 = score_option_trie(int8_decoder(model), tree, "cpu")
    assert torch.allclose(full, int8, atol=0.05)
