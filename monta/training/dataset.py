"""Labelled examples for fine-tuning: a prompt, the answer options, and which option is right.

The prompts themselves are the monitors' (:mod:`monta.prompts.choice`, versioned there in
:data:`TEMPLATES`), so training depends on the monitors and never the reverse.

Splits come from the generator, which splits BY LAYOUT, so val/test kitchens are never trained on.
"""

from __future__ import annotations

import hashlib
import json
import random
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from monta.prompts.choice import MONITOR_CLASSES, TEMPLATES, Prompted, Template
from overcooked_pz.adaptation.frame import Frame, Situation, load_frames
from overcooked_pz.adaptation.labels import oracle

from .config import DataConfig, TrainConfigError

SPLITS = ("train", "val", "test")


@dataclass(frozen=True)
class Example:
    """One training or evaluation item: the frame, its prompt and the index of the right option."""

    frame: Frame
    prompted: Prompted
    target: int
    equivalent: tuple[int, ...] = ()
    """Other options the oracle rates exactly as good as ``target`` (``train.equal_targets``: the
    loss then rewards the whole set, not the oracle's tie-break among equal plans)."""

    @property
    def label(self) -> str:
        return self.prompted.options[self.target].strip()


@dataclass(frozen=True)
class Dataset:
    """Examples per split and how they were made (counts, skips, hash) for the metadata file."""

    task: str
    template_id: str
    splits: Mapping[str, tuple[Example, ...]]
    info: Mapping[str, Any]

    def data_hash(self) -> str:
        """A hash of every split's prompts, options and targets: two runs on one hash saw the same data."""
        digest = hashlib.sha256()
        for split in SPLITS:
            for ex in self.splits.get(split, ()):
                digest.update(json.dumps([split, ex.prompted.prompt, ex.prompted.options, ex.target]).encode())
        return digest.hexdigest()[:16]


# ------------------------------------------------------------------ oracle targets


def oracle_target(task: str, situation: Situation, prompted: Prompted) -> int | None:
    """The index of the oracle's answer among the options (None: the frame is not material for the task)."""
    if task == "monitor":
        return MONITOR_CLASSES.index(oracle.assess(situation) or "none")
    label = oracle.label(situation, with_cbs=False)
    if label.plan is None or label.conflict != task.removesuffix("_adapter"):
        return None
    plan = label.plan
    for k, choice in enumerate(prompted.choices):
        if task == "subtask_adapter":
            who, goal = choice.value
            agent = situation.robot if who == "robot" else situation.human
            if who == plan.adapting and plan.goals is not None and plan.goals[agent] == goal:
                return k
        elif choice.value.adapting == plan.adapting and choice.value.temp_cell == plan.temp_cell:
            return k
    return None


def equal_options(situation: Situation, prompted: Prompted, target: int) -> tuple[int, ...]:
    """Path answers (other than ``target``) whose give-way plan the oracle rates as good as its own:
    the right side (either, when the oracle says both) and the same team cost."""
    label = oracle.label(situation, with_cbs=False)
    if label.plan is None or label.conflict != "path":
        return ()
    s, best = situation, label.plan.cost
    good = set()
    for agent in (s.robot, s.human):
        for option in oracle.path_options(s, agent):
            side = "self" if option.adapting == "robot" else "other"
            if option.cost == best and (label.who == "both" or side == label.who):
                good.add((option.adapting, option.temp_cell))
    return tuple(
        k
        for k, choice in enumerate(prompted.choices)
        if k != target and (choice.value.adapting, choice.value.temp_cell) in good
    )


def make_example(task: str, frame: Frame, template: Template | None = None) -> Example | None:
    """The frame's example with the oracle's target, or None when the task has nothing to ask of it."""
    situation = frame.situation
    prompted = (template or TEMPLATES[task]).build(situation)
    if len(prompted.choices) < 2:
        return None
    target = oracle_target(task, situation, prompted)
    return None if target is None else Example(frame, prompted, target)


# ------------------------------------------------------------------ building the splits


def _balanced(examples: list[Example], per_class: int | None, rng: random.Random) -> list[Example]:
    """Equal counts per monitor class (the smallest class's, or ``per_class`` if smaller), shuffled."""
    by_class: dict[int, list[Example]] = {}
    for ex in examples:
        by_class.setdefault(ex.target, []).append(ex)
    if not by_class:
        return []
    smallest = min(len(v) for v in by_class.values())
    keep = smallest if per_class is None else min(per_class, smallest)
    out = []
    for target in sorted(by_class):
        group = list(by_class[target])
        rng.shuffle(group)
        out += group[:keep]
    rng.shuffle(out)
    return out


def _capped(examples: list[Example], cap: int | None, rng: random.Random) -> list[Example]:
    out = list(examples)
    rng.shuffle(out)
    return out if cap is None else out[:cap]


def split_folders(root: str | Path) -> dict[str, Path]:
    """A generated set's split folders; a missing ``train`` or ``val`` is an error."""
    root = Path(root)
    if not root.is_dir():
        raise TrainConfigError(f"data.frames: {root} is not a folder (make one with: overcooked-pz scenarios generate)")
    found = {s: root / s for s in SPLITS if (root / s).is_dir()}
    for needed in ("train", "val"):
        if needed not in found:
            raise TrainConfigError(f"data.frames: {root} has no {needed}/ folder (expected train/, val/, test/)")
    return found


def build_dataset(
    task: str,
    data: DataConfig,
    frames_root: str | Path,
    seed: int,
    template: Template | None = None,
    test_frames: Sequence[Frame] | None = None,
) -> Dataset:
    """Examples per split from a generated folder: oracle targets, monitor classes balanced, layouts disjoint.

    ``template``: the prompt (default the task's options prompt); ``test_frames``: the test split's
    frames instead of the folder's ``test/`` (the held-out evaluation frames).

    Raises :class:`TrainConfigError` for an empty split, a train split with a single label, or
    splits that share a layout (training on a test kitchen would inflate every metric).
    """
    rng = random.Random(f"dataset:{seed}")
    splits: dict[str, tuple[Example, ...]] = {}
    info: dict[str, Any] = {"skipped": {}, "counts": {}, "layouts": {}}
    caps = {"train": (data.train_per_class, data.max_train), "val": (data.val_per_class, data.max_val)}
    caps["test"] = (data.test_per_class, data.max_test)
    template = template or TEMPLATES[task]
    folders = split_folders(frames_root)
    if test_frames is not None:
        folders.pop("test", None)
    sources: dict[str, Sequence[Frame]] = {s: load_frames(f) for s, f in folders.items()}
    if test_frames is not None:
        sources["test"] = test_frames
    for split, frames in sources.items():
        examples, skipped = [], 0
        for frame in frames:
            ex = make_example(task, frame, template)
            if ex is None:
                skipped += 1
            else:
                examples.append(ex)
        per_class, cap = caps[split]
        chosen = _balanced(examples, per_class, rng) if task == "monitor" else _capped(examples, cap, rng)
        splits[split] = tuple(chosen)
        info["skipped"][split] = skipped
        info["counts"][split] = dict(sorted(Counter(ex.label for ex in chosen).items()))
        info["layouts"][split] = sorted({ex.frame.layout_name for ex in chosen})
    check_dataset(task, splits)
    return Dataset(task, template.id, splits, info)


def check_dataset(task: str, splits: Mapping[str, Sequence[Example]]) -> None:
    """Stop before training on data that cannot teach anything or would leak the held-out kitchens."""
    for split in ("train", "val"):
        if not splits.get(split):
            raise TrainConfigError(f"data: the {split} split has no usable examples for task {task!r}")
    labels = {ex.target for ex in splits["train"]} if task == "monitor" else {ex.label for ex in splits["train"]}
    if len(labels) < 2:
        raise TrainConfigError(f"data: every train example has the same answer ({sorted(labels)}); nothing to learn")
    seen: dict[str, str] = {}
    for split, examples in splits.items():
        for ex in examples:
            other = seen.setdefault(ex.frame.layout_name, split)
            if other != split:
                raise TrainConfigError(
                    f"data: layout {ex.frame.layout_name!r} is in both {other} and {split}; splits must be by layout"
                )


def with_targets(examples: Sequence[Example], targets: Sequence[int]) -> tuple[Example, ...]:
    """The same examples with new targets (a teacher's answers)."""
    return tuple(Example(ex.frame, ex.prompted, t) for ex, t in zip(examples, targets, strict=True))
