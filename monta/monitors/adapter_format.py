"""The format of a tuned adapter directory (``overcooked-pz train-monitor`` writes it, the LoRA
monitors read it): its metadata file, the checks that refuse a mismatched one, and loading the
base model with the adapter's weights.

A directory holds the peft adapter weights plus ``monta_adapter.json`` (:data:`METADATA`), with
``format`` :data:`FORMAT`, the ``task``, the ``base_model`` (and ``gguf_file``, ``dtype``) and
the prompt ``template_id`` (:data:`monta.prompts.choice.TEMPLATES`). Training imports this
module; nothing here imports training.
"""

from __future__ import annotations

import dataclasses
import json
import pickle
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from monta.backends.base import BackendError, ModelBackend
from monta.backends.local import (
    LoadedModel,
    LocalTransformersBackend,
    ModelSource,
    apply_threads,
    keep_layers,
    load_private,
    resolve_device,
    resolve_dtype,
    resolve_model,
)
from monta.prompts.choice import MONITOR_TEMPLATES, TEMPLATES
from overcooked_pz.errors import UserError
from overcooked_pz.progress import quiet_libraries

if TYPE_CHECKING:
    import torch

METADATA = "monta_adapter.json"
FORMAT = "monta-lora-adapter/1"


class AdapterError(UserError):
    """An adapter directory that cannot be used as asked (missing, other task, base or template)."""


def read_metadata(adapter: str | Path) -> dict[str, Any]:
    """The adapter's metadata; a folder without one is not an adapter of ours."""
    path = Path(adapter) / METADATA
    if not path.is_file():
        raise AdapterError(f"adapter: {adapter} has no {METADATA} (train one with: overcooked-pz train-monitor CONFIG)")
    try:
        meta = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise AdapterError(f"adapter: cannot read {path}: {exc}") from None
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise AdapterError(f"adapter: {path} is not a {FORMAT} metadata file")
    return meta


def check_metadata(meta: Mapping[str, Any], *, task: str, base: str | None = None, where: str = "adapter") -> None:
    """Refuse an adapter for another task, another base model or a prompt template this code lacks."""
    if meta.get("task") != task:
        raise AdapterError(f"{where}: trained for task {meta.get('task')!r}, not {task!r}")
    if base is not None and base != meta.get("base_model"):
        raise AdapterError(f"{where}: trained on base {meta.get('base_model')!r}, not {base!r}; use that base")
    expected = TEMPLATES[task].id
    if meta.get("template_id") != expected and not (task == "monitor" and meta.get("template_id") in MONITOR_TEMPLATES):
        raise AdapterError(
            f"{where}: trained with prompt template {meta.get('template_id')!r}, but this code has {expected!r}; "
            "retrain the adapter (a tuned model only knows the prompt it was tuned on)"
        )


# ------------------------------------------------------------------ loading


def require_llm() -> Any:
    """torch (and peft importable), or a clear error naming the extra to install."""
    try:
        import peft  # noqa: F401
        import torch
    except ImportError as exc:
        raise AdapterError(
            f"training needs torch, transformers and peft ({exc}); pip install 'overcooked-pz[llm]'"
        ) from None
    return torch


def resolve_base(name: str, gguf_file: str | None) -> ModelSource:
    """The base model's source, checked before anything is loaded: a clear error for a missing one."""
    try:
        source = resolve_model(name, gguf_file)
    except BackendError as exc:
        raise AdapterError(f"base_model: {str(exc).removeprefix('model: ')}") from None
    path = Path(source.path).expanduser()
    looks_local = source.path.startswith((".", "/", "~")) or path.exists()
    if looks_local and not path.is_dir():
        raise AdapterError(f"base_model: {source.path!r} is not a folder (give a model folder or a Hugging Face id)")
    if path.is_dir() and not (path / "config.json").is_file() and not source.gguf_file:
        raise AdapterError(f"base_model: {source.path} has no config.json (not a transformers model folder)")
    if source.gguf_file and not (path / source.gguf_file).is_file() and path.is_dir():
        raise AdapterError(f"gguf_file: no {source.gguf_file} in {source.path}")
    return source


def load_fresh(source: ModelSource, dtype: torch.dtype, device: str) -> LoadedModel:
    """A private copy of the base (never the process-wide shared one, which LoRA layers would alter)."""
    try:
        return load_private(source, dtype, device)
    except BackendError as exc:
        raise AdapterError(f"base_model: {exc}") from None


def cut_layers(model: Any, k: int) -> Any:
    """:func:`~monta.backends.local.keep_layers`, its refusal an :class:`AdapterError` (one line)."""
    try:
        return keep_layers(model, k)
    except BackendError as exc:
        raise AdapterError(str(exc)) from None


class AdapterBackend(LocalTransformersBackend):
    """The local backend around a model that already carries an adapter (prompt rendering, option
    scoring and timing are the local backend's own, so tuned and untuned models are scored alike)."""

    kind = "lora"

    def __init__(
        self, loaded: LoadedModel, *, name: str, device: str, threads: int | None, use_cache: bool = True
    ) -> None:
        ModelBackend.__init__(self, f"lora:{name}", use_cache=use_cache)
        self.source = None
        self.device = device
        self.dtype = loaded.model.dtype
        self.threads = threads
        self.model_name = name
        self._loaded = loaded


def load_adapter_backend(
    adapter: Path, meta: Mapping[str, Any], *, device: str = "cpu", dtype: str | None = None, threads: int | None = 1
) -> AdapterBackend:
    """Base model per the metadata, with the adapter's weights, ready to score (eval mode, cached)."""
    require_llm()
    from peft import PeftModel

    apply_threads(threads)
    source = resolve_base(meta["base_model"], meta.get("gguf_file"))
    where = resolve_device(device)
    chosen = resolve_dtype(dtype or meta.get("dtype", "auto"), where)
    loaded = load_fresh(source, chosen, where)
    if meta.get("base_layers"):  # trained on the base's first N layers: cut it the same way
        loaded = dataclasses.replace(loaded, model=cut_layers(loaded.model, meta["base_layers"]))
    try:
        with quiet_libraries(f"loading the adapter {adapter}"):  # peft: "Could not find a config file"
            model = PeftModel.from_pretrained(loaded.model, str(adapter)).to(where).eval()
    except (pickle.UnpicklingError, RuntimeError, ValueError, OSError, EOFError) as exc:  # peft reads weights_only
        first = str(exc).strip().splitlines()[0][:160] if str(exc).strip() else type(exc).__name__
        raise UserError(f"{adapter}: refused: not a LoRA adapter of tensors ({first})") from None
    name = f"{adapter.resolve()}@{meta.get('data_hash', '')}:{meta.get('best_epoch', '')}"
    return AdapterBackend(dataclasses.replace(loaded, model=model), name=name, device=where, threads=threads)


def fold_adapter(backend: AdapterBackend, quantize: str | None = None, prepack: bool = False) -> AdapterBackend:
    """The LoRA weights folded into the backend's (private) base, so a call runs no extra matmuls
    (and, with ``quantize: int8``, the merged decoder quantized; with ``prepack``, the remaining fp32
    linear layers on oneDNN-prepacked weights); for inference only, never training."""
    from monta.backends.local import cpu_variant

    merged = backend._loaded.model.merge_and_unload()  # the backend's private base, merged
    model = cpu_variant(merged, quantize, prepack, private=True)
    backend._loaded = dataclasses.replace(backend._loaded, model=model)
    return backend
