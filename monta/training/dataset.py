"""Labelled examples for fine-tuning: a prompt, the answer options, and which option is right.

Every task is a choice among options scored as continuations of the prompt (see
:mod:`monta.training.lora` for why). The prompts are versioned here (:data:`TEMPLATES`): an
adapter records the id it was trained with and :class:`~monta.monitors.lora.LoRAMonitor` refuses
another, because a tuned model only knows the exact wording it was tuned on.

* ``monitor``: one 3-way question, options ``" none" / " subtask" / " path"`` (the evaluator's
  classes), so a single forward pass answers both "adapt?" and "at which level?". The agents,
  pots and both greedy paths side by side, one line per step (v1 had the grid and two path
  lists, which SmolLM2-135M did not learn from in a CPU budget: a clash was two far-apart cells).
* ``subtask_adapter``: the valid subtasks of both agents (each agent's current goal excluded),
  lettered; the answer is the oracle's plan (who changes, and to what).
* ``path_adapter``: the candidate give-way plans of :func:`~overcooked_pz.scenarios.views.path_candidates`
  with their team steps, lettered. Both candidate lists are shuffled by a hash of the situation,
  because sorted by cost the oracle's answer is nearly always ``A`` and a model would learn the
  letter, not the kitchen.

Splits come from the generator, which splits BY LAYOUT, so val/test kitchens are never trained on.
"""

from __future__ import annotations

import hashlib
import json
import random
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from overcooked_pz.planning.collisions import cell_at
from overcooked_pz.scenarios import oracle, views
from overcooked_pz.scenarios.frame import Frame, Situation, load_frames
from overcooked_pz.tasks import Subtask

from .config import DataConfig, TrainConfigError

SPLITS = ("train", "val", "test")
MONITOR_CLASSES = ("none", "subtask", "path")
LETTERS = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
CONFLICT_RULES = (
    "Adapt at the subtask level when the two subtasks conflict (both fetch the last ingredient a pot needs, "
    "both fill its last slot, both plate or deliver one soup, both fetch a dish for one soup, or both use one "
    "counter cell); at the path level when the paths collide (same cell at the same step, or a swap); else none."
)


@dataclass(frozen=True)
class Choice:
    """One answer option: the text scored after the prompt and what it means to the caller."""

    text: str
    value: Any


@dataclass(frozen=True)
class Prompted:
    """A situation as the model sees it: the prompt and its options, in order."""

    prompt: str
    choices: tuple[Choice, ...]

    @property
    def options(self) -> tuple[str, ...]:
        return tuple(c.text for c in self.choices)


@dataclass(frozen=True)
class Template:
    """A task's versioned prompt builder."""

    id: str
    build: Callable[[Situation], Prompted]


@dataclass(frozen=True)
class Example:
    """One training or evaluation item: the frame, its prompt and the index of the right option."""

    frame: Frame
    prompted: Prompted
    target: int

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


# ------------------------------------------------------------------ templates


def _state_lines(situation: Situation) -> list[str]:
    """Pots and counter objects (subtask conflicts depend on them); dispensers are in the grid."""
    return views.item_lines(situation)[:-1]


def _shuffled(situation: Situation, items: Sequence[Any]) -> list[Any]:
    """A fixed order per situation: the same prompt at training and inference, no cost order to exploit."""
    seed = hashlib.sha256(views.monitor_view(situation).encode()).hexdigest()
    order = list(items)
    random.Random(seed).shuffle(order)
    return order


def _agent_lines(situation: Situation) -> list[str]:
    """Where each agent is, what it holds and its goal (the monitor view's own sentences)."""
    return [ln for ln in views.monitor_view(situation).splitlines() if ln.startswith(("You (", "Human ("))]


def step_lines(situation: Situation) -> list[str]:
    """Both greedy paths side by side, one line per step (an agent stays at its last cell).

    The same cells as the view's two path lists, laid out so that a clash is one line (same
    cell) or two adjacent lines (a swap) rather than two positions far apart in the prompt.
    """
    s = situation
    mine, theirs = s.paths[s.robot], s.paths[s.human]
    lines = []
    for t in range(max(len(mine), len(theirs))):
        a, b = cell_at(mine, t), cell_at(theirs, t)
        lines.append(f"{t}: ({a[0]},{a[1]}) ({b[0]},{b[1]})")
    return lines


def monitor_prompt(situation: Situation) -> Prompted:
    lines = [
        "Overcooked kitchen. You are the robot (a); the human is (b). Cells are (x,y).",
        *_agent_lines(situation),
        *_state_lines(situation),
        "Greedy paths, step: your cell, human cell",
        *step_lines(situation),
        CONFLICT_RULES,
        "Must someone adapt now, and at which level? Answer none, subtask or path.",
        "Answer:",
    ]
    return Prompted("\n".join(lines), tuple(Choice(f" {c}", c) for c in MONITOR_CLASSES))


def subtask_candidates(situation: Situation) -> list[tuple[str, Subtask]]:
    """``("robot" | "human", new subtask)`` for every valid subtask other than the agent's goal."""
    s = situation
    mine, theirs = views.subtask_options(s)
    out = [("robot", g) for g in mine if g != s.goals[s.robot]]
    out += [("human", g) for g in theirs if g != s.goals[s.human]]
    return _shuffled(s, out)[: len(LETTERS)]


def subtask_prompt(situation: Situation) -> Prompted:
    s = situation
    candidates = subtask_candidates(s)
    lines = [
        "You are the robot (a) in a two-player Overcooked kitchen; the human is (b).",
        views.monitor_view(s),
        *views.item_lines(s),
        *views.recipe_lines(s),
        f"Your subtask ({s.goals[s.robot]}) conflicts with the human's ({s.goals[s.human]}). One of you must change.",
        "Options:",
        *(f"{LETTERS[k]}. {'you' if who == 'robot' else 'human'}: {goal}" for k, (who, goal) in enumerate(candidates)),
        "Which option resolves the conflict at the lowest team cost? Answer with its letter.",
        "Answer:",
    ]
    return Prompted("\n".join(lines), tuple(Choice(f" {LETTERS[k]}", c) for k, c in enumerate(candidates)))


def path_prompt(situation: Situation) -> Prompted:
    s = situation
    candidates = _shuffled(s, views.path_candidates(s))[: len(LETTERS)]
    lines = [
        "You are the robot (a) in a two-player Overcooked kitchen; the human is (b).",
        views.monitor_view(s),
        "The two paths collide. One agent goes to a temporary cell, waits, then goes on. Options (team steps):",
        *(
            f"{LETTERS[k]}. {'you' if o.adapting == 'robot' else 'human'} to ({o.temp_cell[0]},{o.temp_cell[1]}) "
            f"wait {o.wait}, {o.cost:g} steps"
            for k, o in enumerate(candidates)
        ),
        "Which option resolves the collision in the fewest team steps? Answer with its letter.",
        "Answer:",
    ]
    return Prompted("\n".join(lines), tuple(Choice(f" {LETTERS[k]}", o) for k, o in enumerate(candidates)))


TEMPLATES: Mapping[str, Template] = {
    "monitor": Template("lora_monitor_v2", monitor_prompt),
    "subtask_adapter": Template("lora_subtask_adapter_v1", subtask_prompt),
    "path_adapter": Template("lora_path_adapter_v1", path_prompt),
}
"""Task -> versioned prompt. Change a prompt's wording only together with its id."""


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


def make_example(task: str, frame: Frame) -> Example | None:
    """The frame's example with the oracle's target, or None when the task has nothing to ask of it."""
    situation = frame.situation
    prompted = TEMPLATES[task].build(situation)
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


def build_dataset(task: str, data: DataConfig, frames_root: str | Path, seed: int) -> Dataset:
    """Examples per split from a generated folder: oracle targets, monitor classes balanced, layouts disjoint.

    Raises :class:`TrainConfigError` for an empty split, a train split with a single label, or
    splits that share a layout (training on a test kitchen would inflate every metric).
    """
    rng = random.Random(f"dataset:{seed}")
    splits: dict[str, tuple[Example, ...]] = {}
    info: dict[str, Any] = {"skipped": {}, "counts": {}, "layouts": {}}
    caps = {"train": (data.train_per_class, data.max_train), "val": (data.val_per_class, data.max_val)}
    caps["test"] = (data.test_per_class, data.max_test)
    for split, folder in split_folders(frames_root).items():
        examples, skipped = [], 0
        for frame in load_frames(folder):
            ex = make_example(task, frame)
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
    return Dataset(task, TEMPLATES[task].id, splits, info)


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
