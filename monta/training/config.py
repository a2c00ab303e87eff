"""The ``train-monitor`` config: one YAML file, read into frozen (pydantic) dataclasses.

The field types declare what each setting accepts and its bounds; the project's one validator
(:mod:`overcooked_pz.validation`) rejects unknown keys and wrong types with a
:class:`TrainConfigError` naming the field, so a typo (``learning_rate`` for ``lr``) stops the command before a model is loaded instead
of silently training with a default. Nothing here imports torch: a config can be checked anywhere.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from collections.abc import Mapping
from dataclasses import field
from pathlib import Path
from typing import Annotated, Any

from pydantic import BeforeValidator
from pydantic.dataclasses import dataclass

from overcooked_pz.errors import UserError
from overcooked_pz.paths import find_input
from overcooked_pz.validation import CONFIG, NON_EMPTY, Bool, Int, Name, Number, Str, validate
from overcooked_pz.yaml_io import read_yaml_mapping

TASKS = ("monitor", "subtask_adapter", "path_adapter")
"""What the model learns to choose: the monitor's class, or an adapter's option."""
DEFAULT_BASE = "smollm2-135m"
PROTOCOLS = ("options", "free_text")
"""How an adapter answers: a listed option's letter, or the free-text answer itself (see :mod:`monta.prompts.free_text`)."""

Count = Annotated[int, Int(1)]
"""A count of examples, steps or layers (at least 1)."""


def _section(value: Any) -> Any:
    """``lora: null`` (or an empty section) means the defaults."""
    return {} if value is None else value


class TrainConfigError(UserError):
    """A training config (or its inputs) that cannot be used; raised before any training starts."""


@dataclass(frozen=True, config=CONFIG)
class DataConfig:
    """Where the labelled examples come from.

    ``frames``: a folder written by ``scenarios generate`` (train/val/test by layout); else
    ``generate`` (``{n, seed, layouts?}``) draws a fresh set into ``OUT/data``. ``teacher``: a backend
    spec whose answers replace the oracle's labels on the train split (distillation); val/test
    stay oracle-labelled, since that is what SR_m measures.
    """

    frames: Name | None = None
    generate: Mapping[str, Any] | None = None
    teacher: Mapping[str, Any] | str | None = None
    train_per_class: Count | None = None
    """Monitor: examples kept per class on the train split (balanced); None keeps the smallest class's count."""
    val_per_class: Count | None = None
    test_per_class: Count | None = None
    max_train: Count | None = None
    """Adapters: at most this many examples per split (adapters have no classes to balance)."""
    max_val: Count | None = None
    max_test: Count | None = None
    heldout: Name | None = None
    """Adapters: an ``evaluate-modules`` config whose held-out frames become the test split and are
    excluded (near keys) from the generated train/val frames (:mod:`monta.training.adapter_data`)."""


@dataclass(frozen=True, config=CONFIG)
class LoraSettings:
    """The adapter's shape. ``layers``: LoRA on the top N transformer layers only (None: all),
    which on a CPU cuts the backward pass to those layers."""

    r: Annotated[int, Int(1, 4096, "a LoRA rank past the model's width adds nothing")] = 16
    alpha: Count = 32
    dropout: Annotated[float, Number(0, 0.99, "a dropout of 1 drops everything")] = 0.05
    target_modules: Annotated[tuple[Str, ...], NON_EMPTY] = (
        "q_proj",
        "k_proj",
        "v_proj",
        "o_proj",
        "gate_proj",
        "up_proj",
        "down_proj",
    )
    layers: Count | None = None


@dataclass(frozen=True, config=CONFIG)
class OptimSettings:
    """The optimisation loop; ``save_every`` steps a checkpoint is written, so a rerun resumes."""

    epochs: Annotated[int, Int(1, 10_000, "more passes over the data only overfit")] = 2
    batch_size: Annotated[int, Int(1, 65_536, "a batch that size does not fit in memory")] = 4
    lr: Annotated[float, Number(1e-12, 10.0, "a learning rate that large diverges")] = 5e-4
    weight_decay: Annotated[float, Number(0)] = 0.0
    warmup_steps: Annotated[int, Int(0)] = 10
    max_steps: Count | None = None
    save_every: Count = 25
    eval_every: Count | None = None
    """Also evaluate on the val split every this many steps (points of the learning curve:
    examples seen vs val SR; the best adapter is still chosen at epoch ends)."""
    keep_curve: Bool = False
    """Keep the adapter of every learning-curve point (``OUT/curve/step_NNNNNN``), to measure the
    curve on the test split afterwards (``scripts/adapter_curve.py``)."""
    eval_before: Bool = True
    """Evaluate the untuned model first (epoch 0), so the gain is measured, not assumed."""
    test_after: Bool = True
    """Evaluate the best adapter on the test split (held-out layouts) at the end."""
    init_adapter: Name | None = None
    """Start from an earlier adapter of this base and template (its metadata is checked)."""
    max_options: Count | None = None
    equal_targets: Bool = False
    """Path adapter: every answer the oracle rates exactly as good as its own (same side, same team
    cost) counts as right in the loss (the log of their summed probability), so training does not
    teach the oracle's tie-break among equal cells; evaluation is unchanged (SR_pa)."""
    """Train on the target plus at most ``max_options - 1`` seeded-random other answers per example
    (a sampled ranking loss; the free-text protocol has dozens of answers); evaluation scores all."""


@dataclass(frozen=True, config=CONFIG)
class RuntimeSettings:
    device: Name = "auto"
    dtype: Name = "auto"
    threads: Annotated[int, Int(1, 1024, "more threads than cores only slow torch down")] | None = 1
    """torch intra-op threads (process-wide); 1 was fastest on a loaded 2-core machine."""


@dataclass(frozen=True, config=CONFIG)
class TrainConfig:
    """Everything one ``train-monitor`` run needs; ``out`` is the adapter directory it writes."""

    out: Name
    task: Str = "monitor"
    protocol: Str = "options"
    """Adapters: ``options`` (the listed candidates) or ``free_text`` (the answer written, constrained)."""
    prompt: Name | None = None
    """Free-text adapters: the prompt id (``free_path_adapter_v3``...; None: the task's v1); the
    monitor: one of :data:`~monta.prompts.choice.MONITOR_TEMPLATES` (None: ``lora_monitor_v3``)."""
    base_model: Str = DEFAULT_BASE
    gguf_file: Name | None = None
    base_layers: Count | None = None
    """Keep only the base model's first N decoder layers (and its final norm and head): a smaller,
    faster model from the same weights, which LoRA then tunes (None: every layer)."""
    seed: Annotated[int, Int(0)] = 0
    data: Annotated[DataConfig, BeforeValidator(_section)] = field(default_factory=DataConfig)
    lora: Annotated[LoraSettings, BeforeValidator(_section)] = field(default_factory=LoraSettings)
    train: Annotated[OptimSettings, BeforeValidator(_section)] = field(default_factory=OptimSettings)
    runtime: Annotated[RuntimeSettings, BeforeValidator(_section)] = field(default_factory=RuntimeSettings)

    def to_dict(self) -> dict[str, Any]:
        return _plain(dataclasses.asdict(self))

    def fingerprint(self) -> str:
        """What a checkpoint must match to be resumed: everything but the runtime settings."""
        data = self.to_dict()
        data.pop("runtime")
        for key in ("prompt", "base_layers"):  # the runs made before these fields existed keep their fingerprint
            if data[key] is None:
                data.pop(key)
        if not data["train"]["keep_curve"]:
            data["train"].pop("keep_curve")
        if not data["train"]["equal_targets"]:
            data["train"].pop("equal_targets")
        return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:16]


def _plain(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _validate(config: TrainConfig) -> None:
    """The checks that span fields (the per-field ones are in the types)."""
    if config.task not in TASKS:
        raise TrainConfigError(f"task: {config.task!r} is not one of {', '.join(TASKS)}")
    if config.protocol not in PROTOCOLS:
        raise TrainConfigError(f"protocol: {config.protocol!r} is not one of {', '.join(PROTOCOLS)}")
    if config.protocol != "options" and config.task == "monitor":
        raise TrainConfigError("protocol: free_text is for the adapters; the monitor answers with its class")
    if not config.base_model:
        raise TrainConfigError(f"base_model: must name a model (default {DEFAULT_BASE!r})")
    d = config.data
    if (d.frames is None) == (d.generate is None):
        raise TrainConfigError("data: give exactly one of 'frames' (a generated folder) or 'generate' ({n, seed})")


def config_from_dict(data: Any, where: str = "config") -> TrainConfig:
    """A checked :class:`TrainConfig` from parsed YAML (``out`` is required); errors read ``WHERE: field: why``."""
    try:
        if not isinstance(data, Mapping):
            raise TrainConfigError(f"expected a mapping of settings, got {data!r:.80}")
        if "out" not in data:
            raise TrainConfigError("out: missing (the adapter directory to write)")
        config = validate(TrainConfig, data, error=TrainConfigError)
        _validate(config)
    except TrainConfigError as exc:
        raise TrainConfigError(f"{where}: {exc}") from None
    return config


def load_config(path: str | Path, overrides: Mapping[str, Any] | None = None) -> TrainConfig:
    """Read a YAML config; ``overrides`` (e.g. ``{"out": ...}`` from the command line) win.

    A relative ``data.frames`` or ``data.heldout`` is looked for beside the config, then in the
    working folder, then in the project root (:mod:`overcooked_pz.paths`); one found nowhere is
    left as written (and refused where it is read).
    """
    path = Path(path)
    data = read_yaml_mapping(path, TrainConfigError)
    data = {**data, **(overrides or {})}
    config = config_from_dict(data, str(path))
    found = {
        key: find_input(value, path)
        for key in ("frames", "heldout")
        if isinstance(value := getattr(config.data, key), str)
    }
    changes = {  # found from the working folder: kept as written (the run's hash stays that of earlier runs)
        key: str(place)
        for key, place in found.items()
        if place is not None and not (Path(getattr(config.data, key)).exists() and place.samefile(getattr(config.data, key)))
    }
    if changes:
        config = dataclasses.replace(config, data=dataclasses.replace(config.data, **changes))
    return config
