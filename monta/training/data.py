"""The data of a LoRA run: labelled examples from a frames folder, or frames generated into
``OUT/data`` (kept and reused while the ``data.generate`` settings stay the same), optionally
relabelled by a teacher model.
"""

from __future__ import annotations

import dataclasses
import json
import shutil
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

from monta.monitors.adapter_format import check_metadata, read_metadata
from overcooked_pz.adaptation.frame import FrameError

from .adapter_data import check_disjoint, heldout_frames, sample_answers, template_for
from .config import TrainConfig, TrainConfigError
from .dataset import Dataset, build_dataset, equal_options
from .events import TrainEvents
from .kitchens import FOLDER as KITCHENS
from .kitchens import draw_training_kitchens, kitchen_files


def prepare_data(config: TrainConfig, progress: TrainEvents) -> tuple[Dataset, dict[str, Any]]:
    """The dataset (frames folder or freshly generated into OUT/data), with the teacher's labels if any."""
    template = template_for(config.task, config.protocol, config.prompt)
    test, exclude = None, None
    if config.data.heldout is not None:
        progress.message(f"loading the held-out evaluation frames of {config.data.heldout}")
        test, exclude = heldout_frames(config.data.heldout)

    def build(root: Path | str) -> Dataset:
        return build_dataset(config.task, config.data, root, config.seed, template, test)

    if config.data.frames is not None:
        dataset = build(config.data.frames)
        root = Path(config.data.frames)
    else:
        try:
            dataset = build(_generated(config, progress, exclude=exclude))
        except FrameError as exc:  # frames of an older layout or generator: draw them again
            progress.message(f"regenerating the data ({exc})")
            dataset = build(_generated(config, progress, fresh=True, exclude=exclude))
        root = Path(config.out) / "data"
    files = kitchen_files(root / KITCHENS)
    if files:  # generated kitchens: the adapter ships the ones it learned from (provenance)
        dataset = replace(dataset, info={**dataset.info, "kitchen_files": files})
    if exclude is not None and test is not None:
        held = frozenset(f.layout_name for f in test)
        for split in ("train", "val"):
            check_disjoint(dataset.splits[split], exclude, split, held)
    teacher_info: dict[str, Any] = {"teacher": "oracle"}
    if config.data.teacher is not None:
        from .distill import distill

        dataset, teacher_info = distill(dataset, config.data.teacher, progress.message)
    if config.train.equal_targets and config.task == "path_adapter":  # the oracle's equally good cells
        train = tuple(
            replace(ex, equivalent=equal_options(ex.frame.situation, ex.prompted, ex.target))
            for ex in dataset.splits["train"]
        )
        dataset = replace(dataset, splits={**dataset.splits, "train": train})
    if config.train.max_options is not None:  # after the teacher, which answers among all the answers
        train = tuple(sample_answers(ex, config.train.max_options, config.seed) for ex in dataset.splits["train"])
        dataset = replace(dataset, splits={**dataset.splits, "train": train})
    return dataset, teacher_info


def _generated(
    config: TrainConfig, progress: TrainEvents, *, fresh: bool = False, exclude: frozenset[str] | None = None
) -> Path:
    from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate, write_set

    spec = dict(config.data.generate or {})
    known = ("n", "seed", "layouts", "kitchens", "jobs", "split", "exclude_layouts")
    unknown = set(spec) - set(known)
    if unknown:
        raise TrainConfigError(f"data.generate.{sorted(unknown)[0]}: unknown field (known: {', '.join(known)})")
    if "kitchens" in spec and "layouts" in spec:
        raise TrainConfigError("data.generate: give either layouts (shipped kitchens) or kitchens (generated ones)")
    target = Path(config.out) / "data"
    stamp = target / "generate.json"
    if exclude is not None:
        spec["heldout"] = config.data.heldout
    if stamp.is_file() and json.loads(stamp.read_text()) == spec and not fresh:
        return target
    shutil.rmtree(target, ignore_errors=True)
    gen = GenerateConfig(
        n=700 if isinstance(spec.get("n"), Mapping) else int(spec.get("n", 700)),
        seed=int(spec.get("seed", config.seed)),
        layouts=() if isinstance(spec.get("layouts"), Mapping) else tuple(spec.get("layouts") or ()),
        jobs=int(spec.get("jobs", 1)),
        exclude_layouts=tuple(spec.get("exclude_layouts") or ()),
        exclude=exclude,
        **({"split": tuple(spec["split"])} if "split" in spec else {}),
    )
    if "kitchens" in spec:  # many generated kitchens, few frames each (monta.training.kitchens)
        progress.message(f"drawing the training and validation kitchens into {target / KITCHENS}")
        drawn = draw_training_kitchens(spec["kitchens"], target / KITCHENS)
        progress.message(f"{len(drawn['train'])} train and {len(drawn['val'])} val kitchens, none a twin of a shipped one")
        write_set(_by_split({**spec, "layouts": drawn}, gen, progress), target)
        stamp.write_text(json.dumps(spec))
        return target
    if isinstance(spec.get("layouts"), Mapping):
        write_set(_by_split(spec, gen, progress), target)
        stamp.write_text(json.dumps(spec))
        return target
    progress.message(f"generating {gen.n} frames (seed {gen.seed}) into {target}")
    write_set(generate(gen, progress=getattr(progress, "stream", None)), target)
    stamp.write_text(json.dumps(spec))
    return target


def _by_split(spec: Mapping[str, Any], base: Any, progress: TrainEvents) -> Any:
    """``layouts: {train: [...], val: [...], test: [...]}`` (and ``n`` per split, or one ``n``
    for each): every split generated on exactly its own kitchens, so the groups are the config's
    (e.g. :mod:`monta.training.monitor_data`'s), not a random split of one list."""
    from overcooked_pz.adaptation.sets.generate import GeneratedSet, generate

    layouts, sizes = spec["layouts"], spec.get("n", 700)
    unknown = sorted(set(layouts) - {"train", "val", "test"})
    if unknown or not {"train", "val"} <= set(layouts):
        raise TrainConfigError(f"data.generate.layouts: expected train, val (and test) lists, got {sorted(layouts)}")
    frames: dict[str, list[dict[str, Any]]] = {}
    manifest: dict[str, Any] = {"by_split": {}}
    for split, names in layouts.items():
        n = int(sizes[split] if isinstance(sizes, Mapping) else sizes)
        config = dataclasses.replace(base, n=n, split=(1.0, 0.0, 0.0), layouts=tuple(names))
        shown = ", ".join(names) if len(names) <= 8 else f"{len(names)} kitchens"
        progress.message(f"generating {n} {split} frames on {shown}")
        made = generate(config, progress=getattr(progress, "stream", None)).frames["train"]
        frames[split] = [{**d, "id": f"{split}_{k:06d}"} for k, d in enumerate(made)]
        manifest["by_split"][split] = {"n": len(made), "layouts": list(names)}
    return GeneratedSet(frames, manifest)


def check_init_adapter(config: TrainConfig) -> None:
    """Refuse ``train.init_adapter`` trained for another task, base or prompt template."""
    path = config.train.init_adapter
    if path is None:
        return
    meta = read_metadata(path)
    if config.protocol == "options":
        check_metadata(meta, task=config.task, base=config.base_model, where="train.init_adapter")
        return
    expected = template_for(config.task, config.protocol, config.prompt).id
    found = (meta.get("task"), meta.get("base_model"), meta.get("template_id"))
    if found != (config.task, config.base_model, expected):
        raise TrainConfigError(
            f"train.init_adapter: {path} is (task, base, prompt) {found}, not {(config.task, config.base_model, expected)}"
        )
