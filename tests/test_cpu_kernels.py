"""The oneDNN-prepacked linear layers (``prepack: true``): same scores, the loaded model untouched."""

from __future__ import annotations

from pathlib import Path

import pytest

from overcooked_pz.errors import UserError

ROOT = Path(__file__).resolve().parents[1]


def _model(tiny_model: Path):
    torch = pytest.importorskip("torch")
    transformers = pytest.importorskip("transformers")
    return transformers.AutoModelForCausalLM.from_pretrained(tiny_model, torch_dtype=torch.float32).eval()


def _packed(model):
    from monta.backends.cpu_kernels import can_prepack, prepack_linears

    if not can_prepack():
        pytest.skip("this torch has no oneDNN kernels")
    return prepack_linears(model)


def test_prepacked_model_scores_the_options_as_the_plain_one(tiny_model: Path) -> None:
    import torch

    from monta.backends.scoring import OptionTree, score_option_trie

    model = _model(tiny_model)
    tree = OptionTree(tuple(range(3, 40)), ((5, 6, 7), (5, 6, 8), (9, 10)))
    with torch.inference_mode():
        plain = score_option_trie(model, tree, "cpu")
        packed = score_option_trie(_packed(model), tree, "cpu")
    assert torch.allclose(plain, packed, atol=1e-4)


def test_prepack_replaces_every_linear_layer_the_head_included(tiny_model: Path) -> None:
    from monta.backends.cpu_kernels import PackedLinear

    packed = _packed(_model(tiny_model))
    assert isinstance(packed.lm_head, PackedLinear)
    assert isinstance(packed.model.layers[0].mlp.down_proj, PackedLinear)


def test_prepack_leaves_the_given_model_unchanged(tiny_model: Path) -> None:
    import torch

    model = _model(tiny_model)
    _packed(model)
    assert type(model.lm_head) is torch.nn.Linear


def test_prepack_after_int8_packs_only_the_full_precision_head(tiny_model: Path) -> None:
    from monta.backends.cpu_kernels import PackedLinear, packed_count
    from monta.backends.local import int8_decoder

    packed = _packed(int8_decoder(_model(tiny_model)))
    assert isinstance(packed.lm_head, PackedLinear)
    assert packed_count(packed) == 1


def test_a_prepacked_model_refuses_to_be_copied_in_one_line(tiny_model: Path) -> None:
    import copy

    packed = _packed(_model(tiny_model))
    with pytest.raises(UserError, match="prepack: a prepacked model cannot be copied; prepack the copy instead"):
        copy.deepcopy(packed)


def test_local_backend_prepack_must_be_a_bool() -> None:
    from monta.backends import make_backend

    with pytest.raises(UserError, match=r"adapter.backend.prepack: expected true or false, got 'yes'"):
        make_backend({"kind": "local", "model": "smollm2-135m", "prepack": "yes"}, where="adapter.backend")


def test_tuned_adapter_prepack_must_be_a_bool() -> None:
    from monta.adapters import LLMSubtaskAdapter

    with pytest.raises(UserError, match=r"^subtask_adapter.backend.prepack: expected true or false, got 1$"):
        LLMSubtaskAdapter(
            {"prepack": 1},
            protocol="free_text",
            mode="score",
            adapter=str(ROOT / "monta" / "models" / "subtask_adapter_v3"),
        )


def test_tuned_adapter_quantize_off_the_cpu_is_one_line() -> None:
    from monta.adapters import LLMSubtaskAdapter

    with pytest.raises(UserError, match=r"^subtask_adapter.backend.quantize: int8 runs on the CPU only, not device 'cuda'$"):
        LLMSubtaskAdapter(
            {"quantize": "int8", "device": "cuda"},
            protocol="free_text",
            mode="score",
            adapter=str(ROOT / "monta" / "models" / "subtask_adapter_v3"),
        )
