"""train-monitor: config checks, datasets, a tiny LoRA run with resume, LoRAMonitor, calibration.

The training tests use a randomly initialised 2-layer Llama with a character tokenizer built here
(no download, a few seconds), saved as an ordinary Hugging Face folder, so the "any HF path as
base" route is what they exercise.
"""

from __future__ import annotations

import json
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from conftest import tiny_train_config

from monta.backends import make_backend
from monta.prompts.choice import MONITOR_CLASSES, TEMPLATES
from monta.training.config import TrainConfigError, config_from_dict, load_config
from monta.training.dataset import Example, build_dataset, check_dataset, make_example
from overcooked_pz.adaptation.frame import load_frames
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate, write_set
from overcooked_pz.errors import UserError

LAYOUTS = ("monta_15", "monta_17", "monta_18", "monta_19", "monta_20", "monta_26")


# ------------------------------------------------------------------ config


def _base(**changes: object) -> dict:
    data: dict = {"out": "x", "data": {"frames": "f"}}
    data.update(changes)
    return data


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"data": {"frames": "f"}}, "out: missing"),
        (_base(train={"learning_rate": 1e-3}), "train.learning_rate: unknown field"),
        (_base(extra=1), "config: extra: unknown field"),
        (_base(train={"epochs": "2"}), "train.epochs: expected a positive integer, got '2'"),
        (_base(train={"epochs": 0}), "train.epochs: expected a positive integer, got 0"),
        (_base(train={"epochs": 10**9}), "train.epochs: at most 10000 (more passes over the data only overfit)"),
        (_base(train={"epoch": 1}), "train.epoch: unknown field; did you mean 'epochs'?"),
        (_base(runtime={"threads": True}), "runtime.threads: expected a positive integer, got True"),
        (_base(data={"frames": "f", "teacher": 5}), "data.teacher: expected a mapping or a string, got 5"),
        (_base(task="critic"), "task: 'critic' is not one of"),
        (_base(data={}), "give exactly one of 'frames'"),
        (_base(data={"frames": "f", "generate": {"n": 10}}), "give exactly one of 'frames'"),
        (_base(lora={"target_modules": "q_proj"}), "lora.target_modules: expected a non-empty list, got 'q_proj'"),
        (_base(lora={"target_modules": ["q_proj", 3]}), "lora.target_modules[1]: expected a string, got 3"),
        (_base(lora={"dropout": 1.5}), "lora.dropout"),
    ],
)
def test_config_errors_name_the_field(data: dict, message: str) -> None:
    with pytest.raises(TrainConfigError, match=re.escape(message)):
        config_from_dict(data)


def test_shipped_configs_load() -> None:
    root = Path(__file__).parent.parent / "configs"
    for name in ("monitor_lora_cpu.yaml", "monitor_lora_full.yaml", "adapter_lora_cpu.yaml"):
        config = load_config(root / name)
        assert config.base_model == "smollm2-135m"
    assert load_config(root / "adapter_lora_cpu.yaml").task == "path_adapter"


def test_fingerprint_ignores_runtime_only() -> None:
    a = config_from_dict(_base())
    assert a.fingerprint() == config_from_dict(_base(runtime={"threads": 2})).fingerprint()
    assert a.fingerprint() != config_from_dict(_base(seed=3)).fingerprint()


# ------------------------------------------------------------------ datasets


def test_monitor_dataset_is_balanced_and_split_by_layout(frames_dir: Path) -> None:
    config = config_from_dict(_base()).data
    dataset = build_dataset("monitor", config, frames_dir, seed=0)
    train = dataset.splits["train"]
    counts = {c: sum(ex.label == c for ex in train) for c in MONITOR_CLASSES}
    assert len(set(counts.values())) == 1
    assert counts["none"] > 0
    layouts = {s: {ex.frame.layout_name for ex in exs} for s, exs in dataset.splits.items()}
    assert not layouts["train"] & layouts["val"]
    assert not layouts["train"] & layouts["test"]
    for ex in train:
        assert ex.prompted.prompt.endswith("Answer:")
        assert MONITOR_CLASSES[ex.target] == (oracle.assess(ex.frame.situation) or "none")
    assert dataset.data_hash() == build_dataset("monitor", config, frames_dir, seed=0).data_hash()


def test_adapter_examples_target_the_oracle_plan(frames_dir: Path) -> None:
    frames = load_frames(frames_dir / "train")
    for task in ("subtask_adapter", "path_adapter"):
        examples = [e for e in (make_example(task, f) for f in frames) if e is not None]
        assert examples, task
        for ex in examples:
            label = oracle.label(ex.frame.situation, with_cbs=False)
            assert label.conflict == task.removesuffix("_adapter")
            value = ex.prompted.choices[ex.target].value
            adapting = value[0] if task == "subtask_adapter" else value.adapting
            assert adapting == label.plan.adapting


def test_bad_datasets_stop_before_training(frames_dir: Path) -> None:
    dataset = build_dataset("monitor", config_from_dict(_base()).data, frames_dir, seed=0)
    train = list(dataset.splits["train"])
    one_label = [Example(ex.frame, ex.prompted, 0) for ex in train]
    with pytest.raises(TrainConfigError, match="same answer"):
        check_dataset("monitor", {**dataset.splits, "train": one_label})
    with pytest.raises(TrainConfigError, match="no usable examples"):
        check_dataset("monitor", {**dataset.splits, "train": ()})
    leaked = {**dataset.splits, "val": dataset.splits["val"] + (train[0],)}
    with pytest.raises(TrainConfigError, match="splits must be by layout"):
        check_dataset("monitor", leaked)


def test_teacher_labels_replace_the_train_split(frames_dir: Path) -> None:
    from monta.backends import BackendError, FakeBackend
    from monta.training.distill import distill, parse_option_word

    assert parse_option_word("I think: Path, because", (" none", " subtask", " path")) == 2
    assert parse_option_word("no idea", (" none", " subtask", " path")) is None
    dataset = build_dataset("monitor", config_from_dict(_base()).data, frames_dir, seed=0)
    with pytest.raises(TrainConfigError, match="same answer"):
        distill(dataset, {"kind": "fake", "scores": {"none": 0.0}})  # a teacher that never adapts teaches nothing

    class Talker(FakeBackend):
        """A teacher that only generates (as a chat API may): its text is parsed."""

        def _score_options(self, prompt: object, options: object) -> object:
            raise BackendError("fake: this backend does not score options")

    replies = {"holding nothing; goal": "subtask, I think", "holding a dish": "Path."}
    teacher = Talker("talker", replies=replies, default_reply="none", use_cache=False)
    taught, info = distill(dataset, teacher)
    train = taught.splits["train"]
    assert len(train) == len(dataset.splits["train"])
    assert info["teacher_unparsed"] == 0
    for ex in train:
        reply = teacher.generate(ex.prompted.prompt, max_new_tokens=8).text
        assert ex.target == parse_option_word(reply, ex.prompted.options)
    agree = [t.target == o.target for t, o in zip(train, dataset.splits["train"])]
    assert info["teacher_agreement"] == pytest.approx(sum(agree) / len(agree))
    assert taught.splits["val"] == dataset.splits["val"]  # held-out labels stay the oracle's


# ------------------------------------------------------------------ a tiny training run


class _Interrupt:
    """Progress that presses Ctrl-C after ``at`` steps."""

    def __init__(self, at: int) -> None:
        self.at = at

    def start(self, total: int, done: int) -> None:
        pass

    def step(self, step: int, loss: float, accuracy: float) -> None:
        assert np.isfinite(loss)
        if step == self.at:
            raise KeyboardInterrupt(f"test interrupt at step {step}")

    def evaluated(self, epoch: int, metrics: object) -> None:
        pass

    def message(self, text: str) -> None:
        pass


@pytest.fixture(scope="module")
def trained(tiny_model: Path, frames_dir: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    """An adapter trained in two sessions: interrupted after 2 steps, then resumed to the end."""
    from monta.training.lora import CHECKPOINT, train

    out = tmp_path_factory.mktemp("adapter")
    config = tiny_train_config(tiny_model, frames_dir, out, eval_every=1)
    with pytest.raises(KeyboardInterrupt, match="test interrupt at step"):
        train(config, _Interrupt(2))
    state = json.loads((out / CHECKPOINT / "state.json").read_text())
    assert state["step"] == 2
    result = train(config)
    assert not (out / CHECKPOINT).exists()
    return out, dict(result.metadata)


@pytest.mark.slow
def test_training_writes_adapter_and_metadata(trained: tuple[Path, dict]) -> None:
    out, meta = trained
    assert (out / "adapter_config.json").is_file()
    assert (out / "adapter_model.safetensors").is_file()
    saved = json.loads((out / "monta_adapter.json").read_text())
    peft_config = json.loads((out / "adapter_config.json").read_text())
    assert peft_config["base_model_name_or_path"] == saved["base_model"], "the model's id as configured"
    assert saved["complete"]
    assert saved["template_id"] == TEMPLATES["monitor"].id
    assert saved["options"] == sorted(f" {c}" for c in MONITOR_CLASSES)
    assert saved["resumed_from_steps"] == [2]
    assert saved["steps"] == 3  # 6 examples / batch 2
    assert [e["epoch"] for e in saved["epochs"]] == [0, 1]
    assert {"SR", "L", "accuracy"} <= set(saved["epochs"][1]["val"])
    # a curve point before training, after step 1 (eval_every 1) and at the epoch's end (step 3);
    # step 2's was cut by the interrupt
    assert [p["examples_seen"] for p in saved["learning_curve"]] == [0, 2, 6]
    assert saved["learning_curve"][-1]["SR"] == saved["epochs"][1]["val"]["SR"]
    assert set(saved["test"]) == {"untuned", "tuned"}
    for key in ("base_model", "data_hash", "seed", "train_time_s", "dtype"):
        assert saved[key] is not None, key


def test_prefix_scorer_gives_the_full_prompts_scores(tiny_model: Path, frames_dir: Path) -> None:
    """The cached prefix plus a batch of suffixes scores exactly what one pass over the whole
    prompt does (fp32), in inference and with gradients (training's loss)."""
    import torch

    from monta.backends.scoring import score_option_trees
    from monta.monitors.prefix_scorer import PrefixScorer, split_tree
    from monta.training.lora import Encoded, batch_loss

    backend = make_backend({"kind": "local", "model": str(tiny_model), "dtype": "float32", "use_cache": False})
    prompts = [TEMPLATES["monitor"].build(f.situation) for f in load_frames(frames_dir / "val")[:3]]
    assert len({len(p.suffix) for p in prompts}) > 1  # suffixes of different lengths pad in one batch
    scorer = PrefixScorer(backend, prompts[0].prefix)
    cached = scorer.score([p.suffix for p in prompts], prompts[0].options)
    trees = [split_tree(backend, p.prefix, p.suffix, p.options) for p in prompts]
    with torch.inference_mode():
        full = score_option_trees(backend.model, trees, "cpu")
    assert torch.allclose(cached, full, atol=1e-4)
    batch = [Encoded(t.prompt_ids, t.option_ids, 1) for t in trees]
    with_prefix, _ = batch_loss(backend.model, batch, "cpu", PrefixScorer(backend, prompts[0].prefix))
    without, _ = batch_loss(backend.model, batch, "cpu")
    assert with_prefix.requires_grad
    assert with_prefix.item() == pytest.approx(without.item(), abs=1e-4)


@pytest.mark.slow
def test_generated_data_can_name_each_splits_layouts(tmp_path: Path) -> None:
    from monta.training.data import prepare_data
    from monta.training.events import SilentProgress

    layouts = {"train": ["monta_15", "monta_17"], "val": ["monta_20", "monta_26"], "test": ["monta_18", "monta_24"]}
    config = config_from_dict(
        {"out": str(tmp_path), "data": {"generate": {"n": {"train": 14, "val": 7, "test": 7}, "layouts": layouts}}}
    )
    dataset, _ = prepare_data(config, SilentProgress())
    for split, names in layouts.items():
        assert {ex.frame.layout_name for ex in dataset.splits[split]} <= set(names)
    bad = config_from_dict(
        {"out": str(tmp_path / "b"), "data": {"generate": {"n": 7, "layouts": {"train": ["monta_15"]}}}}
    )
    with pytest.raises(TrainConfigError, match="data.generate.layouts"):
        prepare_data(bad, SilentProgress())


def test_adapter_config_names_the_model_id_not_the_files(tiny_model: Path, frames_dir: Path, tmp_path: Path) -> None:
    import transformers

    from monta.training.lora import _lora_model

    config = replace(tiny_train_config(tiny_model, frames_dir, tmp_path), base_model="smollm2-135m")
    model = _lora_model(transformers.AutoModelForCausalLM.from_pretrained(tiny_model), config)
    model.save_pretrained(str(tmp_path / "adapter"), save_embedding_layers=False)
    saved = json.loads((tmp_path / "adapter" / "adapter_config.json").read_text())
    assert saved["base_model_name_or_path"] == "smollm2-135m"


@pytest.mark.slow
def test_lora_monitor_loads_and_answers(trained: tuple[Path, dict], frames_dir: Path) -> None:
    from monta.monitors.lora import LoRAMonitor
    from overcooked_pz.adaptation.interfaces import Monitor, MonitorDecision

    out, _ = trained
    monitor = LoRAMonitor(adapter=str(out), device="cpu", threads=1)
    assert isinstance(monitor, Monitor)
    frame = load_frames(frames_dir / "test")[0]
    decision = monitor.assess(frame.situation)
    assert isinstance(decision, MonitorDecision)
    assert decision.failure is None
    assert decision.raw_text.strip() in MONITOR_CLASSES
    assert decision.adapt == (decision.raw_text.strip() != "none")
    frames = load_frames(frames_dir / "test")[:3]
    batched = monitor.assess_many([f.situation for f in frames])
    assert [d.raw_text for d in batched] == [monitor.assess(f.situation).raw_text for f in frames]


@pytest.mark.slow
def test_lora_monitor_folds_its_adapter_and_scores_as_the_unfolded_one(
    trained: tuple[Path, dict], frames_dir: Path
) -> None:
    """Inference runs the base with the LoRA weights merged in (no extra matmuls a call), with the
    scores of the adapter applied on the fly."""
    import torch

    from monta.monitors.adapter_format import load_adapter_backend, read_metadata
    from monta.monitors.lora import LoRAMonitor
    from monta.monitors.prefix_scorer import PrefixScorer

    out, _ = trained
    folded = LoRAMonitor(adapter=str(out), device="cpu", threads=1)
    assert not hasattr(folded.backend.model, "peft_config")
    unfolded = load_adapter_backend(out, read_metadata(out), device="cpu", threads=1)
    prompts = [TEMPLATES["monitor"].build(f.situation) for f in load_frames(frames_dir / "val")[:3]]
    suffixes, options = [p.suffix for p in prompts], prompts[0].options
    expected = PrefixScorer(unfolded, prompts[0].prefix).score(suffixes, options)
    got = folded.scorer(prompts[0].prefix).score(suffixes, options)
    assert torch.allclose(got, expected, atol=1e-4)
    with unfolded.model.disable_adapter():
        base = PrefixScorer(unfolded, prompts[0].prefix).score(suffixes, options)
    assert not torch.allclose(base, expected, atol=1e-4), "the adapter changes the scores, so folding is tested"


@pytest.mark.slow
def test_a_kept_monitor_is_measured_on_frames_and_cached(trained: tuple[Path, dict], frames_dir: Path) -> None:
    from monta.training.curve import RESULT, frames_hash, measure_point

    out, _ = trained
    frames = load_frames(frames_dir / "test")[:4]
    result = measure_point(out, frames)
    assert result["SR_n"] == len(frames)
    assert result["calls"] == len(frames), "every frame one timed assess call"
    assert json.loads((out / RESULT).read_text())["frames_hash"] == frames_hash(frames)


def test_mismatched_adapters_are_refused(
    trained: tuple[Path, dict], tmp_path: Path, frames_dir: Path, tiny_model: Path
) -> None:
    import shutil

    from monta.monitors.lora import LoRAMonitor, LoRAPathAdapter
    from monta.training.lora import train

    out, _ = trained
    with pytest.raises(UserError, match="trained on base"):
        LoRAMonitor(adapter=str(out), base="some/other-model")
    with pytest.raises(UserError, match="trained for task 'monitor'"):
        LoRAPathAdapter(adapter=str(out))
    stale = tmp_path / "stale"
    shutil.copytree(out, stale)
    meta = json.loads((stale / "monta_adapter.json").read_text())
    (stale / "monta_adapter.json").write_text(json.dumps({**meta, "template_id": "lora_monitor_v0"}))
    with pytest.raises(UserError, match="prompt template 'lora_monitor_v0'"):
        LoRAMonitor(adapter=str(stale))
    config = tiny_train_config(tiny_model, frames_dir, tmp_path / "next", init_adapter=str(stale))
    with pytest.raises(UserError, match="train.init_adapter"):
        train(config)
    assert not (tmp_path / "next").exists()  # refused before anything was written


@pytest.mark.slow
def test_adapters_train_and_propose(tmp_path: Path, frames_dir: Path, tiny_model: Path) -> None:
    from monta.monitors.lora import LoRAPathAdapter, LoRASubtaskAdapter
    from monta.training.lora import train
    from overcooked_pz.adaptation.evaluate.run import subtask_success

    modules = {"path_adapter": LoRAPathAdapter, "subtask_adapter": LoRASubtaskAdapter}
    for task, module in modules.items():
        out = tmp_path / task
        config = tiny_train_config(tiny_model, frames_dir, out, eval_before=False, test_after=False)
        data = {"frames": str(frames_dir), "max_train": 4, "max_val": 1}
        config = replace(config, task=task, data=replace(config.data, **data))
        meta = train(config).metadata
        adapter = module(adapter=str(out))
        # the reported accuracy is the kept adapter's agreement with the oracle's option on val
        val = build_dataset(task, config.data, frames_dir, config.seed).splits["val"]
        hits = [adapter.choose(ex.frame.situation)[1].best == ex.target for ex in val]
        assert meta["epochs"][-1]["val"]["option_accuracy"] == pytest.approx(sum(hits) / len(hits))
        frame = next(e.frame for e in (make_example(task, f) for f in load_frames(frames_dir / "test")) if e)
        prompted = TEMPLATES[task].build(frame.situation)
        proposal = adapter.propose(frame.situation)
        assert proposal.failure is None
        assert proposal.raw_text in prompted.options  # the answer is one of this prompt's lettered options
        chosen = prompted.choices[prompted.options.index(proposal.raw_text)].value
        if task == "path_adapter":
            assert proposal.adapting_agent == chosen.adapting
            assert proposal.temp_cell == chosen.temp_cell
            assert proposal.temp_cell in frame.layout.floor
        else:
            who, goal = chosen
            assert (proposal.robot_subtask if who == "robot" else proposal.human_subtask) == goal
            ok, why = subtask_success(frame.situation, proposal.robot_subtask, proposal.human_subtask)
            assert why, "subtask_success gives its reason"


def test_missing_base_model_stops_before_training(tmp_path: Path, frames_dir: Path, tiny_model: Path) -> None:
    from monta.training.lora import train

    config = tiny_train_config(tiny_model, frames_dir, tmp_path / "out")
    with pytest.raises(TrainConfigError, match="base_model"):
        train(replace(config, base_model=str(tmp_path / "no_such_model")))
    assert not (tmp_path / "out").exists()


def test_changed_config_does_not_resume_a_checkpoint(tmp_path: Path, frames_dir: Path, tiny_model: Path) -> None:
    from monta.training.lora import train

    out = tmp_path / "out"
    with pytest.raises(KeyboardInterrupt, match="test interrupt at step"):
        train(tiny_train_config(tiny_model, frames_dir, out, eval_before=False), _Interrupt(1))
    with pytest.raises(TrainConfigError, match="checkpoint of a different config"):
        train(tiny_train_config(tiny_model, frames_dir, out, eval_before=False, lr=1e-3))


@pytest.mark.slow
def test_changed_data_does_not_resume_a_checkpoint(tmp_path: Path, frames_dir: Path, tiny_model: Path) -> None:
    import shutil

    from monta.training.lora import train

    frames, out = tmp_path / "frames", tmp_path / "out"
    shutil.copytree(frames_dir, frames)
    config = tiny_train_config(tiny_model, frames, out, eval_before=False)
    with pytest.raises(KeyboardInterrupt, match="test interrupt at step"):
        train(config, _Interrupt(1))
    shutil.rmtree(frames)
    write_set(generate(GenerateConfig(n=42, seed=2, layouts=LAYOUTS)), frames)
    with pytest.raises(TrainConfigError, match="trained on other data"):
        train(config)


# ------------------------------------------------------------------ calibration


def test_threshold_maximises_balanced_accuracy() -> None:
    from monta.training.calibrate import calibrate_threshold, rates

    rng = np.random.default_rng(0)
    positive = np.r_[np.ones(12, bool), np.zeros(60, bool)]  # imbalanced on purpose
    margins = np.r_[rng.normal(0.3, 0.1, 12), rng.normal(0.0, 0.1, 60)]
    result = calibrate_threshold(list(margins), list(positive))
    brute = max(sum(rates(margins, positive, c)) / 2 for c in np.r_[margins - 1e-9, margins + 1e-9])
    assert result.balanced_accuracy == pytest.approx(brute)
    assert result.n_positive == 12
    assert result.n_negative == 60
    with pytest.raises(UserError, match="both adapt and no-adapt"):
        calibrate_threshold([0.1, 0.2], [True, True])


def test_calibrate_monitor_saves_a_loadable_monitor(frames_dir: Path, tmp_path: Path) -> None:
    from monta.backends import FakeBackend
    from monta.monitors.embedding import EmbeddingMonitor
    from monta.training.calibrate import calibrate_monitor

    backend = FakeBackend(dim=128)
    summary = calibrate_monitor(frames_dir / "val", frames_dir / "train", tmp_path / "mon", backend=backend)
    assert summary["shared_layouts"] == []
    assert summary["examples"] > 0
    loaded = EmbeddingMonitor(backend, path=str(tmp_path / "mon"))
    assert loaded.threshold == pytest.approx(summary["threshold"])
    assert loaded.assess(load_frames(frames_dir / "val")[0].situation).failure is None
