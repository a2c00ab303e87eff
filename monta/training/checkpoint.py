"""Checkpoints of a LoRA run in its ``out`` folder, so an interrupted ``train-monitor`` resumes.

``out/checkpoint/`` holds the adapter weights, the optimizer, schedule and random state
(:data:`OPTIMIZER`) and the progress (:data:`STATE`); it is written to a temporary folder and
swapped in, so a kill mid-write leaves the previous checkpoint. A checkpoint continues only the
config (fingerprint) and data (hash) it was made with.

Nothing in a checkpoint runs code when read: the optimizer, schedule and random state are tensors
and plain values, read back with ``torch.load(..., weights_only=True)``; anything else (a planted
pickle) is refused with one line.
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .config import TrainConfig, TrainConfigError
from .dataset import Dataset

CHECKPOINT = "checkpoint"
STATE = "state.json"
OPTIMIZER = "optimizer.pt"


def save_checkpoint(out: Path, model: Any, optimizer: Any, scheduler: Any, state: Mapping[str, Any]) -> None:
    """Adapter weights, optimizer and progress, written to a temporary folder then swapped in."""
    import torch

    final, tmp = out / CHECKPOINT, out / f"{CHECKPOINT}.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    model.save_pretrained(str(tmp), save_embedding_layers=False)  # no vocabulary check (a hub call for an id)
    torch.save(
        {"optimizer": optimizer.state_dict(), "scheduler": scheduler.state_dict(), "rng": torch.get_rng_state()},
        tmp / OPTIMIZER,
    )
    (tmp / STATE).write_text(json.dumps(state, indent=1))
    old = out / f"{CHECKPOINT}.old"
    shutil.rmtree(old, ignore_errors=True)
    if final.exists():
        final.rename(old)
    tmp.rename(final)
    shutil.rmtree(old, ignore_errors=True)


def load_state(out: Path, fingerprint: str) -> dict[str, Any] | None:
    """The checkpoint's progress, None without one; a checkpoint of another config is refused."""
    path = out / CHECKPOINT / STATE
    if not path.is_file():
        return None
    state = json.loads(path.read_text())
    if state.get("fingerprint") != fingerprint:
        raise TrainConfigError(
            f"out: {out} holds a checkpoint of a different config; rerun with --restart to discard it, or pick another out"
        )
    return state


def check_resumable(out: Path, state: Mapping[str, Any], dataset: Dataset) -> None:
    """A checkpoint continues only on the data it was trained on (same frames, template and teacher)."""
    if state.get("data_hash") != dataset.data_hash():
        raise TrainConfigError(
            f"out: the checkpoint in {out} was trained on other data or another prompt template "
            f"({state.get('data_hash')} vs {dataset.data_hash()}); rerun with --restart, or pick another out"
        )


def read_training_state(path: Path) -> dict[str, Any]:
    """``optimizer.pt`` as tensors and plain values only (never unpickles code); one line otherwise."""
    import pickle

    import torch

    try:
        saved = torch.load(path, map_location="cpu", weights_only=True)
    except (pickle.UnpicklingError, RuntimeError, EOFError, ValueError, TypeError) as exc:
        first = str(exc).strip().splitlines()[0][:160] if str(exc).strip() else type(exc).__name__
        raise TrainConfigError(
            f"{path}: refused: not a checkpoint of tensors and plain values ({first}); rerun with --restart"
        ) from None
    except OSError as exc:
        raise TrainConfigError(f"{path}: cannot read: {exc.strerror or exc}") from None
    if not isinstance(saved, dict) or not {"optimizer", "scheduler", "rng"} <= set(saved):
        raise TrainConfigError(f"{path}: expected optimizer, scheduler and rng entries; rerun with --restart")
    return saved


def restore(out: Path, model: Any, optimizer: Any, scheduler: Any) -> None:
    """The checkpoint's adapter weights, optimizer, schedule and random state, back in place
    (the state file is checked before anything is changed)."""
    import torch

    folder = out / CHECKPOINT
    saved = read_training_state(folder / OPTIMIZER)
    from peft import set_peft_model_state_dict
    from safetensors.torch import load_file

    set_peft_model_state_dict(model, load_file(str(folder / "adapter_model.safetensors")))
    optimizer.load_state_dict(saved["optimizer"])
    scheduler.load_state_dict(saved["scheduler"])
    torch.set_rng_state(saved["rng"])


def load_init(model: Any, config: TrainConfig) -> Any:
    """Start from ``train.init_adapter``'s weights when given (already checked for base and template)."""
    path = config.train.init_adapter
    if path is None:
        return model
    from peft import set_peft_model_state_dict
    from safetensors.torch import load_file

    set_peft_model_state_dict(model, load_file(str(Path(path) / "adapter_model.safetensors")))
    return model
