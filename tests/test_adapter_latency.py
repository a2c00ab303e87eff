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
    with pytest.raises(UserError, match="quantize: expected null or int8, int8-mlp-in, got 'int4'"):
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


def test_each_way_of_running_a_kept_adapter_has_its_own_result_file(tmp_path: Path) -> None:
    from monta.training.curve import result_file

    names = [
        result_file(tmp_path, q, p).name for q, p in ((None, False), ("int8", False), (None, True), ("int8", True))
    ]
    assert names == ["heldout.json", "heldout_int8.json", "heldout_prepack.json", "heldout_int8_prepack.json"]


def test_int8_decoder_leaves_the_output_head_in_full_precision(tiny_model: Path) -> None:
    torch = pytest.importorskip("torch")
    transformers = pytest.importorskip("transformers")
    from monta.backends.local import int8_decoder

    model = transformers.AutoModelForCausalLM.from_pretrained(tiny_model, torch_dtype=torch.float32).eval()
    quantized = int8_decoder(model)
    assert type(quantized.lm_head) is torch.nn.Linear
    assert "quantized" in type(quantized.model.layers[0].self_attn.q_proj).__module__


def test_int8_mlp_in_quantises_only_the_mlps_input_products(tiny_model: Path) -> None:
    torch = pytest.importorskip("torch")
    transformers = pytest.importorskip("transformers")
    from monta.backends.local import int8_decoder

    model = transformers.AutoModelForCausalLM.from_pretrained(tiny_model, torch_dtype=torch.float32).eval()
    layer = int8_decoder(model, "int8-mlp-in").model.layers[0]
    kinds = {
        name: "quantized" in type(getattr(layer.mlp, name)).__module__ for name in ("gate_proj", "up_proj", "down_proj")
    }
    assert kinds == {"gate_proj": True, "up_proj": True, "down_proj": False}


def test_int8_mlp_in_leaves_attention_in_full_precision(tiny_model: Path) -> None:
    torch = pytest.importorskip("torch")
    transformers = pytest.importorskip("transformers")
    from monta.backends.local import int8_decoder

    model = transformers.AutoModelForCausalLM.from_pretrained(tiny_model, torch_dtype=torch.float32).eval()
    assert type(int8_decoder(model, "int8-mlp-in").model.layers[0].self_attn.q_proj) is torch.nn.Linear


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


# ------------------------------------------------------------------ python -m benchmarks adapters: its refusals


def _bench(argv: list[str], capsys: pytest.CaptureFixture[str]) -> str:
    from benchmarks.adapters import main

    with pytest.raises(SystemExit) as stop:
        main(argv)
    assert stop.value.code == 2
    return capsys.readouterr().err.strip().splitlines()[-1]


def test_bench_refuses_a_tuned_folder_that_is_no_adapter(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    line = _bench(["--subtask", str(tmp_path)], capsys)
    assert line.endswith(f"error: --subtask: {tmp_path} is not an adapter folder (no monta_adapter.json)")


def test_bench_refuses_an_unknown_variant_in_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    line = _bench(["--variants", "trie+cached/v9"], capsys)
    assert "error: --variants: unknown trie+cached/v9 (known: plain, cached," in line


def test_bench_refuses_an_unknown_tuned_backend_in_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    line = _bench(["--tuned", "fp32,int4"], capsys)
    assert "error: --tuned: unknown int4 (known: fp32, int8, prepack, int8+prepack, int8-mlp-in+prepack)" in line


def test_bench_refuses_zero_frames(capsys: pytest.CaptureFixture[str]) -> None:
    assert _bench(["--frames", "0"], capsys).endswith("error: --frames: expected an int >= 1, got 0")


def test_bench_summary_ranks_by_wall_time_and_says_by_how_much_a_target_is_missed() -> None:
    from benchmarks.adapters import _summary

    results = {
        "subtask/slow": {"wall_s": 0.9, "cpu_s": 0.6, "n": 10},
        "subtask/fast": {"wall_s": 0.4, "cpu_s": 0.3, "n": 10},
        "load_average_before": (1.0, 1.0, 1.0),
    }
    lines = _summary(results)
    assert [ln.split()[0] for ln in lines[1:]] == ["subtask/fast", "subtask/slow"]
    assert lines[1].endswith("met")
    assert lines[2].endswith("missed by 0.40 s")


# ------------------------------------------------------------------ the LLM adapters' evaluation configs


BOTH_V3 = {"free_subtask_adapter_v3", "free_path_adapter_v3"}
TUNED_V3 = "monta/models/subtask_adapter_v3"


@pytest.mark.parametrize(
    ("name", "prompts", "adapters"),
    [
        ("modules_fresh_llm", BOTH_V3, set()),
        ("modules_fresh_llm_tuned", set(), {TUNED_V3}),
        ("modules_human_llm", BOTH_V3, {TUNED_V3}),
    ],
)
def test_llm_module_configs_ask_the_v3_prompts_or_the_v3_adapter(name: str, prompts: set, adapters: set) -> None:
    llm = _llm_specs(name)
    assert {spec["prompt"] for spec in llm if "adapter" not in spec} == prompts
    assert {spec["adapter"] for spec in llm if "adapter" in spec} == adapters


@pytest.mark.parametrize(
    "name", ["modules_fresh_llm", "modules_fresh_llm_tuned", "modules_fresh_llm_fast", "modules_human_llm"]
)
def test_llm_module_configs_time_real_work_without_the_result_cache(name: str) -> None:
    assert {spec["backend"]["use_cache"] for spec in _llm_specs(name)} == {False}


def _llm_specs(name: str) -> list[dict]:
    from overcooked_pz.adaptation.evaluate.config import EvalSchema
    from overcooked_pz.validation import validate
    from overcooked_pz.yaml_io import read_yaml_mapping

    path = ROOT / "configs" / f"{name}.yaml"
    raw = validate(EvalSchema, read_yaml_mapping(path, UserError, "sets and models"), error=UserError, where=str(path))
    specs = [getattr(m, role) for m in raw.models for role in ("subtask_adapter", "path_adapter")]
    return [spec for spec in specs if spec and spec["kind"] == "llm"]


def test_eval_sets_are_drawn_without_loading_the_models(tmp_path: Path) -> None:
    from overcooked_pz.adaptation.evaluate.config import load_eval_sets

    config = tmp_path / "c.yaml"
    config.write_text(
        f"sets:\n  - {{path: {ROOT / 'scenarios' / 'subtask_adaptation'}, layouts: [monta_18]}}\n"
        "models:\n  - {name: unloadable, subtask_adapter: {kind: llm, backend: {kind: local, model: /nowhere}}}\n"
    )
    drawn = load_eval_sets(config)
    assert {f.layout_name for f in drawn.sets[0].frames} == {"monta_18"}
