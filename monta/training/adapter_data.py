"""The adapters' training data: the prompt template of each protocol, the held-out test split, and
the sampled answers of the ranking loss.

* :func:`template_for`: the options protocol's lettered prompts (:data:`monta.prompts.choice.TEMPLATES`)
  or the free-text protocol's (:mod:`monta.prompts.free_text`: no list, every well-formed answer scored).
* :func:`heldout_frames`: the frames of an ``evaluate-modules`` config on its held-out layouts,
  the test split (so the run's final figures are the module table's own frames) and the near keys
  (:mod:`~overcooked_pz.adaptation.sets.dedup`) that no generated train/val frame may have.
* :func:`sample_answers`: the target plus a seeded sample of the other answers, so one example
  of the free-text protocol (dozens of cells) stays cheap to train on; evaluation scores all.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from monta.prompts.choice import MONITOR_TEMPLATES, TEMPLATES, Template
from monta.prompts.free_text import PROMPTS, TEMPLATE_IDS, VERSIONS, check_prompt_id, free_prompt
from overcooked_pz.adaptation.evaluate.metrics import (
    evaluate_path_adapter,
    evaluate_subtask_adapter,
    path_judgement,
    subtask_judgement,
)
from overcooked_pz.adaptation.frame import Frame, Situation
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.sets.dedup import curated_keys, near_key
from overcooked_pz.errors import UserError

from .config import TrainConfigError
from .dataset import Example


def template_for(task: str, protocol: str = "options", prompt: str | None = None) -> Template:
    """The versioned prompt an adapter of this task and protocol is trained and asked with
    (``prompt``: a free-text prompt id of :data:`~monta.prompts.free_text.VERSIONS`; None: v1)."""
    if protocol == "free_text":
        if task not in PROMPTS:
            raise TrainConfigError(f"protocol: free_text has no prompt for task {task!r}")
        if prompt is None:
            return Template(TEMPLATE_IDS[task], PROMPTS[task])
        try:
            return Template(check_prompt_id(task, prompt), VERSIONS[prompt])
        except UserError as exc:
            raise TrainConfigError(f"prompt: {exc}") from None
    if prompt is not None and task == "monitor":
        if prompt not in MONITOR_TEMPLATES:
            raise TrainConfigError(f"prompt: {prompt!r} is not a monitor prompt (known: {', '.join(MONITOR_TEMPLATES)})")
        return MONITOR_TEMPLATES[prompt]
    if prompt is not None:
        raise TrainConfigError(f"prompt: {prompt!r} is for protocol: free_text; the options protocol has one prompt")
    return TEMPLATES[task]


def heldout_frames(config_path: str | Path) -> tuple[list[Frame], frozenset[str]]:
    """(frames on the config's held-out layouts, near keys of EVERY frame it evaluates)."""
    from overcooked_pz.adaptation.evaluate.config import EvalConfigError, EvalSchema, _frame_set
    from overcooked_pz.validation import validate
    from overcooked_pz.yaml_io import read_yaml_mapping

    path = Path(config_path)
    try:  # the frame sets only: the config's models are not loaded
        data = read_yaml_mapping(path, EvalConfigError, "sets and models")
        raw = validate(EvalSchema, data, error=EvalConfigError, where=str(path))
        sets = [_frame_set(s, path.parent, f"{path}: sets[{k}]") for k, s in enumerate(raw.sets)]
    except UserError as exc:
        raise TrainConfigError(f"data.heldout: {exc}") from None
    held = set(raw.held_out_layouts)
    frames = [f for fs in sets for f in fs.frames]
    test = [f for f in frames if f.layout_name in held]
    if not test:
        raise TrainConfigError(f"data.heldout: {config_path} has no frames on its held-out layouts {sorted(held)}")
    return test, frozenset(near_key(f.situation) for f in frames) | curated_keys()


def check_disjoint(
    examples: Sequence[Example], exclude: frozenset[str], split: str, layouts: frozenset[str] = frozenset()
) -> None:
    """Refuse a train/val example on a held-out layout or a near duplicate of an evaluation frame."""
    for ex in examples:
        if ex.frame.layout_name in layouts:
            raise TrainConfigError(
                f"data: {split} frame {ex.frame.id} is on the held-out layout {ex.frame.layout_name}"
            )
        if near_key(ex.frame.situation) in exclude:
            raise TrainConfigError(f"data: {split} frame {ex.frame.id} is a near duplicate of an evaluation frame")


def sample_answers(example: Example, limit: int | None, seed: int) -> Example:
    """The example with the target, its equally good answers, and other answers up to ``limit`` in
    all (at least one wrong one; seeded by the frame)."""
    choices = example.prompted.choices
    if limit is None or len(choices) <= limit:
        return example
    good = [example.target, *example.equivalent]
    others = [k for k in range(len(choices)) if k not in set(good)]
    wrong = random.Random(f"{seed}:{example.frame.id}").sample(others, min(len(others), max(1, limit - len(good))))
    keep = sorted(wrong + good)
    prompted = replace(example.prompted, choices=tuple(choices[k] for k in keep))
    return Example(example.frame, prompted, keep.index(example.target), tuple(keep.index(k) for k in example.equivalent))


def free_text_chance(task: str, situation: Situation, label: oracle.Label, margin: float = 0.0) -> float:
    """The success rate of a uniformly random well-formed free-text answer (the metrics module's
    judgement of each; for paths the first give-way's side and cost, before any closed loop)."""
    s = situation
    verdicts = []
    for answer in free_prompt(task, s).choices:
        if task == "subtask_adapter":
            side, goal = answer.value
            robot, human = (goal, None) if side == "robot" else (None, goal)
            verdicts.append(subtask_judgement(s, label, robot, human, margin)["ok"])
        else:
            verdicts.append(path_judgement(s, label, (answer.value.adapting, answer.value.temp_cell), margin)["ok"])
    return sum(verdicts) / len(verdicts) if verdicts else 0.0


def evaluate_free_text(
    task: str, backend: Any, examples: Sequence[Example], prompt: str | None = None
) -> dict[str, Any]:
    """SR_sa / SR_pa of the free-text protocol (constrained decoding, prompt id ``prompt``, default
    v1) on these examples' frames, by the metrics module's own functions (per-frame rows dropped),
    with the chance level."""
    from monta.adapters import LLMPathAdapter, LLMSubtaskAdapter

    frames = [ex.frame for ex in examples]
    labels = [oracle.label(f.situation, with_cbs=False) for f in frames]
    asked = {} if prompt is None else {"prompt": prompt}
    if task == "subtask_adapter":
        metrics = evaluate_subtask_adapter(
            LLMSubtaskAdapter(backend, protocol="free_text", mode="score", **asked), frames, labels
        )
    else:
        metrics = evaluate_path_adapter(
            LLMPathAdapter(backend, protocol="free_text", mode="score", **asked), None, frames, labels
        )
    kind = task.removesuffix("_adapter")
    chance = [
        free_text_chance(task, f.situation, lab)
        for f, lab in zip(frames, labels)
        if lab.conflict == kind and lab.resolvable
    ]
    metrics["chance"] = sum(chance) / len(chance) if chance else None
    return {k: v for k, v in metrics.items() if k != "frames"}


__all__ = [
    "check_disjoint",
    "evaluate_free_text",
    "free_text_chance",
    "heldout_frames",
    "sample_answers",
    "template_for",
]
