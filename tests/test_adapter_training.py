"""The free-text adapters: well-formed answers by constrained decoding, their training data (held-out
test split, de-duplication, sampled answers), a tiny LoRA run in that protocol, and the scorer's
cached prompt prefix giving the scores of a full pass."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest
from conftest import tiny_train_config

from monta.adapters import LLMPathAdapter, LLMSubtaskAdapter
from monta.backends.base import FakeBackend
from monta.prompts.free_text import CellAnswer, free_prompt, path_answers, subtask_answers
from monta.training.adapter_data import check_disjoint, heldout_frames, sample_answers, template_for
from monta.training.config import TrainConfigError, config_from_dict
from monta.training.dataset import make_example
from overcooked_pz.adaptation.frame import Frame, load_frames
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.sets.dedup import near_key
from overcooked_pz.errors import UserError
from overcooked_pz.tasks import region

ROOT = Path(__file__).resolve().parents[1]


def _frames(kind: str) -> list[Frame]:
    return load_frames(ROOT / "scenarios" / f"{kind}_adaptation")


def _labelled(kind: str) -> list[tuple[Frame, oracle.Label]]:
    out = []
    for f in _frames(kind):
        label = oracle.label(f.situation, with_cbs=False)
        if label.conflict == kind and label.plan is not None:
            out.append((f, label))
    return out


def test_path_answers_are_every_walkable_cell_of_each_side() -> None:
    frame, label = _labelled("path")[0]
    s = frame.situation
    answers = path_answers(s)
    robot_cells = {a.value.temp_cell for a in answers if a.value.adapting == "robot"}
    assert robot_cells == set(region(s.layout, s.state.players[s.robot].position))
    assert CellAnswer(label.plan.adapting, label.plan.temp_cell) in {a.value for a in answers}


def test_subtask_answers_leave_out_the_current_goals() -> None:
    frame, _ = _labelled("subtask")[0]
    s = frame.situation
    mine = [a.value[1] for a in subtask_answers(s) if a.value[0] == "robot"]
    assert s.goals[s.robot] not in mine


def test_free_text_prompt_lists_no_candidates() -> None:
    frame, _ = _labelled("path")[0]
    prompted = free_prompt("path_adapter", frame.situation)
    assert "Options" not in prompted.prompt
    assert prompted.prompt.endswith("Answer:")


def test_constrained_path_adapter_answers_the_likeliest_cell() -> None:
    frame, _ = _labelled("path")[0]
    s = frame.situation
    cell = sorted(region(s.layout, s.state.players[s.human].position))[-1]
    text = f" human ({cell[0]},{cell[1]})"
    adapter = LLMPathAdapter(FakeBackend(scores={text: 0.0}), protocol="free_text", mode="score")
    proposal = adapter.propose(s)
    assert (proposal.adapting_agent, proposal.temp_cell) == ("human", cell)


def test_constrained_subtask_adapter_answers_the_likeliest_subtask() -> None:
    frame, _ = _labelled("subtask")[0]
    s = frame.situation
    choice = subtask_answers(s)[-1]
    adapter = LLMSubtaskAdapter(FakeBackend(scores={choice.text: 0.0}), protocol="free_text", mode="score")
    proposal = adapter.propose(s)
    side, goal = choice.value
    assert (proposal.human_subtask if side == "human" else proposal.robot_subtask) == goal


def test_free_text_examples_target_the_oracle_plan() -> None:
    frame, label = _labelled("path")[0]
    ex = make_example("path_adapter", frame, template_for("path_adapter", "free_text"))
    assert ex is not None
    chosen = ex.prompted.choices[ex.target].value
    assert (chosen.adapting, chosen.temp_cell) == (label.plan.adapting, label.plan.temp_cell)


def test_sampled_answers_keep_the_target_and_the_cap() -> None:
    frame, _ = _labelled("path")[0]
    ex = make_example("path_adapter", frame, template_for("path_adapter", "free_text"))
    assert ex is not None
    small = sample_answers(ex, 5, seed=0)
    assert len(small.prompted.choices) == 5
    assert small.prompted.choices[small.target] == ex.prompted.choices[ex.target]


@pytest.mark.slow
def test_near_duplicates_of_evaluation_frames_are_refused() -> None:
    frame, _ = _labelled("path")[0]
    ex = make_example("path_adapter", frame, template_for("path_adapter", "free_text"))
    assert ex is not None
    with pytest.raises(TrainConfigError, match="near duplicate of an evaluation frame"):
        check_disjoint([ex], frozenset({near_key(frame.situation)}), "train")


@pytest.mark.slow
def test_training_frames_on_a_held_out_layout_are_refused() -> None:
    frame, _ = _labelled("path")[0]
    ex = make_example("path_adapter", frame, template_for("path_adapter", "free_text"))
    assert ex is not None
    with pytest.raises(TrainConfigError, match="is on the held-out layout"):
        check_disjoint([ex], frozenset(), "val", frozenset({frame.layout_name}))


@pytest.mark.slow
def test_heldout_frames_are_the_held_out_layouts_only(tmp_path: Path) -> None:
    config = tmp_path / "eval.yaml"
    sets = f"[{{name: p, path: {ROOT / 'scenarios' / 'path_adaptation'}}}]"
    config.write_text(f"held_out_layouts: [monta_18]\nsets: {sets}\nmodels: [{{name: o}}]\n")
    test, keys = heldout_frames(config)
    assert {f.layout_name for f in test} == {"monta_18"}
    assert {near_key(f.situation) for f in _frames("path")} <= keys


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"protocol": "essay"}, "protocol: 'essay' is not one of"),
        ({"protocol": "free_text", "task": "monitor"}, "free_text is for the adapters"),
        ({"train": {"max_options": 0}}, "train.max_options: expected a positive integer, got 0"),
    ],
)
def test_protocol_fields_are_checked(changes: dict, message: str) -> None:
    with pytest.raises(TrainConfigError, match=message):
        config_from_dict({"out": "x", "data": {"frames": "f"}, **changes})


@pytest.mark.slow
def test_free_text_adapter_trains_and_loads(tmp_path: Path, frames_dir: Path, tiny_model: Path) -> None:
    from monta.training.lora import train

    out = tmp_path / "path"
    config = tiny_train_config(tiny_model, frames_dir, out, eval_before=False, test_after=False, max_options=3)
    data = {"frames": str(frames_dir), "max_train": 4, "max_val": 1}
    config = replace(config, task="path_adapter", protocol="free_text", data=replace(config.data, **data))
    meta = train(config).metadata
    assert meta["template_id"] == "free_path_adapter_v1"
    adapter = LLMPathAdapter(protocol="free_text", mode="score", adapter=str(out), backend={"threads": 1})
    frame = next(f for f in load_frames(frames_dir / "test") if oracle.label(f.situation, with_cbs=False).conflict)
    proposal = adapter.propose(frame.situation)
    assert proposal.raw_text in {a.text.strip() for a in path_answers(frame.situation)}


def test_options_adapters_refuse_a_free_text_adapter_dir(tmp_path: Path) -> None:
    (tmp_path / "monta_adapter.json").write_text(
        '{"format": "monta-lora-adapter/1", "task": "path_adapter", "template_id": "lora_path_adapter_v1"}'
    )
    with pytest.raises(UserError, match="not the free-text prompt"):
        LLMPathAdapter(protocol="free_text", mode="score", adapter=str(tmp_path))


def test_an_options_llm_adapter_refuses_a_lora_directory(tmp_path: Path) -> None:
    with pytest.raises(UserError, match="free-text protocol only"):
        LLMSubtaskAdapter(adapter=str(tmp_path))


def test_cached_prefix_scores_as_a_full_pass(tiny_model: Path) -> None:
    torch = pytest.importorskip("torch")
    transformers = pytest.importorskip("transformers")
    from monta.backends.scoring import OptionTree, prefix_cache, score_option_trees

    model = transformers.AutoModelForCausalLM.from_pretrained(tiny_model, torch_dtype=torch.float32).eval()
    tree = OptionTree(tuple(range(3, 40)), ((5, 6), (7,), (8, 9, 10)))
    with torch.inference_mode():
        full = score_option_trees(model, [tree], "cpu")
        cached = prefix_cache(model, tree.prompt_ids[:20], "cpu")
        first = score_option_trees(model, [tree], "cpu", cached)
        again = score_option_trees(model, [tree], "cpu", cached)  # the cache is left as it was
    assert torch.allclose(full, first, atol=1e-4)
    assert torch.allclose(full, again, atol=1e-4)


def test_a_served_teacher_written_answer_is_matched_to_its_option() -> None:
    from monta.training.distill import parse_written_answer

    options = (" you (3,2)", " human (3,2)", " human (3,4)")
    assert parse_written_answer("Human (3, 2) should wait there.", options) == 1


def test_an_unreadable_teacher_answer_is_no_label() -> None:
    from monta.training.distill import parse_written_answer

    assert parse_written_answer("nobody moves", (" you (3,2)", " human (3,2)")) is None


def test_shipped_free_text_configs_hold_out_the_evaluation_kitchens() -> None:
    from monta.training.config import load_config

    for name, task in (("subtask", "subtask_adapter"), ("path", "path_adapter")):
        config = load_config(ROOT / "configs" / f"adapter_lora_{name}_free_cpu.yaml")
        assert (config.task, config.protocol, config.data.heldout) == (
            task,
            "free_text",
            "configs/modules_smollm2.yaml",
        )
    assert load_config(ROOT / "configs" / "adapter_lora_free_gpu.yaml").runtime.device == "auto"


def test_v3_path_answers_are_the_v1_cells_without_a_closing_bracket() -> None:
    frame, label = _labelled("path")[0]
    s = frame.situation
    v3 = free_prompt("path_adapter", s, "free_path_adapter_v3").choices
    assert [a.value for a in v3] == [a.value for a in path_answers(s)]
    cell = label.plan.temp_cell
    who = "you" if label.plan.adapting == "robot" else "human"
    assert f" {who} {cell[0]},{cell[1]}" in {a.text for a in v3}


def test_v3_path_prompt_keeps_the_kitchen_in_its_cached_prefix() -> None:
    s = _labelled("path")[0][0].situation
    swapped = replace(s, robot=s.human)  # the same kitchen seen by the other player: another moment
    a = free_prompt("path_adapter", s, "free_path_adapter_v3")
    b = free_prompt("path_adapter", swapped, "free_path_adapter_v3")
    assert a.prefix == b.prefix
    assert a.suffix != b.suffix


def test_v3_path_prompt_names_the_collision_cells() -> None:
    from overcooked_pz.planning import first_collision

    frame, _ = _labelled("path")[0]
    s = frame.situation
    hit = first_collision(*s.paths)
    suffix = free_prompt("path_adapter", s, "free_path_adapter_v3").suffix
    x, y = hit.cells[0]
    assert f"at step {hit.time}: {hit.kind} at {x},{y}/" in suffix


def test_free_text_training_takes_a_named_prompt() -> None:
    assert template_for("path_adapter", "free_text", "free_path_adapter_v3").id == "free_path_adapter_v3"


def test_an_unknown_training_prompt_is_one_config_error() -> None:
    with pytest.raises(TrainConfigError, match="prompt: path_adapter.prompt: free-text prompts are"):
        template_for("path_adapter", "free_text", "free_path_adapter_v9")


def test_a_prompt_for_the_options_protocol_is_refused() -> None:
    with pytest.raises(TrainConfigError, match="is for protocol: free_text"):
        template_for("path_adapter", "options", "free_path_adapter_v3")


def test_keep_curve_changes_the_fingerprint_but_its_default_does_not() -> None:
    base = {"out": "x", "data": {"frames": "f"}}
    plain = config_from_dict(base).fingerprint()
    assert config_from_dict({**base, "train": {"keep_curve": False}}).fingerprint() == plain
    assert config_from_dict({**base, "train": {"keep_curve": True}}).fingerprint() != plain


@pytest.mark.slow
def test_kept_curve_adapters_load_with_the_run_prompt(tmp_path: Path, frames_dir: Path, tiny_model: Path) -> None:
    from monta.training.curve import kept_adapters
    from monta.training.lora import train

    out = tmp_path / "path"
    config = tiny_train_config(
        tiny_model, frames_dir, out, eval_before=True, test_after=False, max_options=3, eval_every=1, keep_curve=True
    )
    data = {"frames": str(frames_dir), "max_train": 4, "max_val": 1}
    config = replace(
        config,
        task="path_adapter",
        protocol="free_text",
        prompt="free_path_adapter_v3",
        data=replace(config.data, **data),
    )
    meta = train(config).metadata
    kept = kept_adapters(out)
    assert [p.name for p in kept] == ["step_000000", "step_000001", "step_000002"]
    assert meta["template_id"] == "free_path_adapter_v3"
    adapter = LLMPathAdapter(protocol="free_text", mode="score", adapter=str(kept[1]), backend={"threads": 1})
    frame = next(f for f in load_frames(frames_dir / "test") if oracle.label(f.situation, with_cbs=False).conflict)
    proposal = adapter.propose(frame.situation)
    assert proposal.raw_text in {
        a.text.strip() for a in free_prompt("path_adapter", frame.situation, "free_path_adapter_v3").choices
    }


@pytest.mark.parametrize("name", ["adapter_lora_path_free_long_cpu", "adapter_lora_path_free_long_gpu"])
def test_long_path_configs_train_v3_on_training_kitchens_and_keep_the_curve(name: str) -> None:
    from monta.training.config import load_config

    config = load_config(ROOT / "configs" / f"{name}.yaml")
    assert (config.task, config.prompt, config.data.heldout, config.train.keep_curve) == (
        "path_adapter",
        "free_path_adapter_v3",
        "configs/modules_smollm2.yaml",
        True,
    )
    assert not {"monta_18", "monta_24", "monta_19", "monta_27"} & set(config.data.generate["layouts"])
