"""Fine-tuning MonTA's modules: ``overcooked-pz train-monitor`` and ``calibrate-monitor``.

:mod:`.config` (the YAML, checked), :mod:`.dataset` (oracle-labelled prompts and options, split by
layout), :mod:`.distill` (a teacher's labels instead), :mod:`.lora` (the LoRA trainer, resumable)
and :mod:`.calibrate` (the embedding monitor's threshold). Importing this package loads no torch.
"""

from __future__ import annotations

from .config import TrainConfig, TrainConfigError, config_from_dict, load_config

__all__ = ["TrainConfig", "TrainConfigError", "config_from_dict", "load_config"]
