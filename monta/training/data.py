"""The data of a LoRA run: labelled examples from a frames folder, or frames generated into
``OUT/data`` (kept and reused while the ``data.generate`` settings stay the same), optionally
relabelled by a teacher model.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

from monta.monitors.adapter_format import check_metadata, read_metadata
from overcooked_pz.scenarios.frame import FrameError

from .config import TrainConfig, TrainConfigError
from .dataset import Dataset, build_dataset
from .events import TrainEvents


def prepare_data(config: TrainConfig, progress: TrainEvents) -> tuple[Dataset, dict[str, Any]]:
    """The dataset (frames folder or freshly generated into OUT/data), with the teacher's labels if any."""
    if config.data.frames is not None:
        dataset = build_dataset(config.task, config.data, config.data.frames, config.seed)
    else:
        try:
            dataset = build_dataset(config.task, config.data, _generated(config, progress), config.seed)
        except FrameError as exc:  # frames of an older layout or generator: draw them again
            progress.message(f"regenerating the data ({exc})")
            dataset = build_dataset(config.task, config.data, _generated(config, progress, fresh=True), config.seed)
    teacher_info: dict[str, Any] = {"teacher": "oracle"}
    if config.data.teacher is not None:
        from .distill import distill

        dataset, teacher_info = distill(dataset, config.data.teacher, progress.message)
    return dataset, teacher_info


def _generated(config: TrainConfig, progress: TrainEvents, *, fresh: bool = False) -> Path:
    from overcooked_pz.scenarios.generate import GenerateConfig, generate, write_set

    spec = dict(config.data.generate or {})
    unknown = set(spec) - {"n", "seed", "layouts", "jobs", "split"}
    if unknown:
        raise TrainConfigError(
            f"data.generate.{sorted(unknown)[0]}: unknown field (known: n, seed, layouts, jobs, split)"
        )
    target = Path(config.out) / "data"
    stamp = target / "generate.json"
    if stamp.is_file() and json.loads(stamp.read_text()) == spec and not fresh:
        return target
    shutil.rmtree(target, ignore_errors=True)
    gen = GenerateConfig(
        n=int(spec.get("n", 700)),
        seed=int(spec.get("seed", config.seed)),
        layouts=tuple(spec.get("layouts") or ()),
        jobs=int(spec.get("jobs", 1)),
        **({"split": tuple(spec["split"])} if "split" in spec else {}),
    )
    progress.message(f"generating {gen.n} frames (seed {gen.seed}) into {target}")
    write_set(generate(gen, progress=progress.message), target)
    stamp.write_text(json.dumps(spec))
    return target


def check_init_adapter(config: TrainConfig) -> None:
    """Refuse ``train.init_adapter`` trained for another task, base or prompt template."""
    path = config.train.init_adapter
    if path is not None:
        check_metadata(read_metadata(path), task=config.task, base=config.base_model, where="train.init_adapter")
