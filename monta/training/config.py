"""The ``train-monitor`` config: one YAML file, read into frozen dataclasses, checked field by field.

Every section rejects unknown keys and wrong types with a :class:`TrainConfigError` naming the
field, so a typo (``learning_rate`` for ``lr``) stops the command before a model is loaded instead
of silently training with a default. Nothing here imports torch: a config can be checked anywhere.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import UnionType
from typing import Any, Union, get_args, get_origin, get_type_hints

from overcooked_pz.errors import UserError
from overcooked_pz.yaml_io import read_yaml_mapping

TASKS = ("monitor", "subtask_adapter", "path_adapter")
"""What the model learns to choose: the monitor's class, or an adapter's option."""
DEFAULT_BASE = "smollm2-135m"


class TrainConfigError(UserError):
    """A training config (or its inputs) that cannot be used; raised before any training starts."""


@dataclass(frozen=True)
class DataConfig:
    """Where the labelled examples come from.

    ``frames``: a folder written by ``scenarios generate`` (train/val/test by layout); else
    ``generate`` (``{n, seed, layouts?}``) draws a fresh set into ``OUT/data``. ``teacher``: a backend
    spec whose answers replace the oracle's labels on the train split (distillation); val/test
    stay oracle-labelled, since that is what SR_m measures.
    """

    frames: str | None = None
    generate: Mapping[str, Any] | None = None
    teacher: Mapping[str, Any] | str | None = None
    train_per_class: int | None = None
    """Monitor: examples kept per class on the train split (balanced); None keeps the smallest class's count."""
    val_per_class: int | None = None
    test_per_class: int | None = None
    max_train: int | None = None
    """Adapters: at most this many examples per split (adapters have no classes to balance)."""
    max_val: int | None = None
    max_test: int | None = None


@dataclass(frozen=True)
class LoraSettings:
    """The adapter's shape. ``layers``: LoRA on the top N transformer layers only (None: all),
    which on a CPU cuts the backward pass to those layers."""

    r: int = 16
    alpha: int = 32
    dropout: float = 0.05
    target_modules: tuple[str, ...] = ("q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj")
    layers: int | None = None


@dataclass(frozen=True)
class OptimSettings:
    """The optimisation loop; ``save_every`` steps a checkpoint is written, so a rerun resumes."""

    epochs: int = 2
    batch_size: int = 4
    lr: float = 5e-4
    weight_decay: float = 0.0
    warmup_steps: int = 10
    max_steps: int | None = None
    save_every: int = 25
    eval_every: int | None = None
    """Also evaluate on the val split every this many steps (points of the learning curve:
    examples seen vs val SR; the best adapter is still chosen at epoch ends)."""
    eval_before: bool = True
    """Evaluate the untuned model first (epoch 0), so the gain is measured, not assumed."""
    test_after: bool = True
    """Evaluate the best adapter on the test split (held-out layouts) at the end."""
    init_adapter: str | None = None
    """Start from an earlier adapter of this base and template (its metadata is checked)."""


@dataclass(frozen=True)
class RuntimeSettings:
    device: str = "auto"
    dtype: str = "auto"
    threads: int | None = 1
    """torch intra-op threads (process-wide); 1 was fastest on a loaded 2-core machine."""


@dataclass(frozen=True)
class TrainConfig:
    """Everything one ``train-monitor`` run needs; ``out`` is the adapter directory it writes."""

    out: str
    task: str = "monitor"
    base_model: str = DEFAULT_BASE
    gguf_file: str | None = None
    seed: int = 0
    data: DataConfig = field(default_factory=DataConfig)
    lora: LoraSettings = field(default_factory=LoraSettings)
    train: OptimSettings = field(default_factory=OptimSettings)
    runtime: RuntimeSettings = field(default_factory=RuntimeSettings)

    def to_dict(self) -> dict[str, Any]:
        return _plain(dataclasses.asdict(self))

    def fingerprint(self) -> str:
        """What a checkpoint must match to be resumed: everything but the runtime settings."""
        data = self.to_dict()
        data.pop("runtime")
        return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:16]


_SECTIONS: dict[str, type] = {
    "data": DataConfig,
    "lora": LoraSettings,
    "train": OptimSettings,
    "runtime": RuntimeSettings,
}


def _plain(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _accepts(kind: Any, value: Any) -> tuple[bool, Any]:
    """Whether ``value`` fits one member of a field's type, and the value converted to it."""
    origin = get_origin(kind) or kind
    if origin is tuple:
        ok = isinstance(value, (list, tuple)) and bool(value) and all(isinstance(v, str) for v in value)
        return ok, tuple(value) if ok else value
    if origin is Mapping:
        return isinstance(value, Mapping), value
    if kind is bool:
        return isinstance(value, bool), value
    if kind in (int, float):
        ok = isinstance(value, (int, float) if kind is float else int) and not isinstance(value, bool)
        return ok, kind(value) if ok else value
    return isinstance(value, kind), value


def _type_name(kind: Any) -> str:
    origin = get_origin(kind) or kind
    names = {tuple: "a list of strings", Mapping: "a mapping"}
    return names.get(origin, getattr(kind, "__name__", str(kind)))


def _check_type(where: str, value: Any, hint: Any) -> Any:
    """``value`` converted to the field's type (tuples from lists), or a clear error."""
    members = [a for a in (get_args(hint) if get_origin(hint) in (Union, UnionType) else (hint,))]
    if value is None:
        if type(None) in members:
            return None
        raise TrainConfigError(f"{where}: must not be null")
    for kind in (m for m in members if m is not type(None)):
        ok, converted = _accepts(kind, value)
        if ok:
            return converted
    wanted = " or ".join(_type_name(m) for m in members if m is not type(None))
    raise TrainConfigError(f"{where}: expected {wanted}, got {value!r:.80}")


def _section(cls: type, data: Any, where: str) -> Any:
    if data is None:
        return cls()
    if not isinstance(data, Mapping):
        raise TrainConfigError(f"{where}: expected a mapping, got {data!r:.80}")
    hints = get_type_hints(cls)
    known = [f.name for f in dataclasses.fields(cls)]
    kwargs: dict[str, Any] = {}
    for key, value in data.items():
        name = f"{where}.{key}" if where else str(key)
        if key not in known:
            raise TrainConfigError(f"{name}: unknown field (known: {', '.join(known)})")
        if key in _SECTIONS and cls is TrainConfig:
            kwargs[key] = _section(_SECTIONS[key], value, name)
        else:
            kwargs[key] = _check_type(name, value, hints[key])
    return cls(**kwargs)


def _validate(config: TrainConfig) -> None:
    if config.task not in TASKS:
        raise TrainConfigError(f"task: {config.task!r} is not one of {', '.join(TASKS)}")
    if not config.base_model:
        raise TrainConfigError(f"base_model: must name a model (default {DEFAULT_BASE!r})")
    d, lo, t = config.data, config.lora, config.train
    if (d.frames is None) == (d.generate is None):
        raise TrainConfigError("data: give exactly one of 'frames' (a generated folder) or 'generate' ({n, seed})")
    positive = {
        "lora.r": lo.r,
        "lora.alpha": lo.alpha,
        "lora.layers": lo.layers,
        "train.epochs": t.epochs,
        "train.batch_size": t.batch_size,
        "train.save_every": t.save_every,
        "train.max_steps": t.max_steps,
        "runtime.threads": config.runtime.threads,
        **{f"data.{k}": getattr(d, k) for k in ("train_per_class", "val_per_class", "test_per_class")},
        **{f"data.{k}": getattr(d, k) for k in ("max_train", "max_val", "max_test")},
    }
    for name, value in positive.items():
        if value is not None and value < 1:
            raise TrainConfigError(f"{name}: expected a number >= 1, got {value!r}")
    if not 0 <= lo.dropout < 1:
        raise TrainConfigError(f"lora.dropout: expected 0 <= dropout < 1, got {lo.dropout!r}")
    if t.lr <= 0 or t.weight_decay < 0 or t.warmup_steps < 0:
        raise TrainConfigError("train: lr must be > 0, weight_decay and warmup_steps >= 0")


def config_from_dict(data: Any, where: str = "config") -> TrainConfig:
    """A checked :class:`TrainConfig` from parsed YAML (``out`` is required); errors read ``WHERE: field: why``."""
    try:
        if not isinstance(data, Mapping):
            raise TrainConfigError(f"expected a mapping of settings, got {data!r:.80}")
        if "out" not in data:
            raise TrainConfigError("out: missing (the adapter directory to write)")
        config = _section(TrainConfig, data, "")
        _validate(config)
    except TrainConfigError as exc:
        raise TrainConfigError(f"{where}: {exc}") from None
    return config


def load_config(path: str | Path, overrides: Mapping[str, Any] | None = None) -> TrainConfig:
    """Read a YAML config; ``overrides`` (e.g. ``{"out": ...}`` from the command line) win.

    A relative ``data.frames`` is tried from the working folder, then from the config's folder.
    """
    path = Path(path)
    data = read_yaml_mapping(path, TrainConfigError)
    data = {**data, **(overrides or {})}
    config = config_from_dict(data, str(path))
    frames = config.data.frames
    if frames is not None and not Path(frames).exists() and (path.parent / frames).exists():
        config = dataclasses.replace(config, data=dataclasses.replace(config.data, frames=str(path.parent / frames)))
    return config
