"""Distillation: the train split relabelled by a teacher model (the paper's ``-dist`` models).

Any backend spec can teach (``{kind: openai, model: gpt-4o, ...}``, ``local:...``, a fake one in
tests). The teacher answers the same prompt the student will see; a teacher that scores options
picks the likeliest, one that only generates is parsed for the first option word it names. Only
the train split is relabelled: val and test keep the oracle's labels, because SR_m measures
agreement with the planning tools, and the teacher's own agreement is recorded beside it.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import replace
from typing import Any

from monta.backends import BackendError, ModelBackend, make_backend
from monta.prompts.choice import Prompted

from .dataset import Dataset, Example, check_dataset, with_targets

TEACHER_TOKENS = 16


def parse_option_word(text: str, options: tuple[str, ...]) -> int | None:
    """The option whose word comes first in ``text`` (case-insensitive), else None."""
    words = {o.strip().lower(): k for k, o in enumerate(options)}
    for word in re.findall(r"[A-Za-z0-9_]+", text):
        if word.lower() in words:
            return words[word.lower()]
    return None


def parse_written_answer(text: str, options: tuple[str, ...]) -> int | None:
    """The longest option written out in ``text``, spaces and case ignored (free-text answers
    such as ``human (3, 2)`` for the option ``" human (3,2)"``), else None."""
    reply = re.sub(r"\s+", "", text).lower()
    found = [(len(o), k) for k, o in enumerate(options) if re.sub(r"\s+", "", o).lower() in reply]
    return max(found)[1] if found else None


def teacher_choice(teacher: ModelBackend, prompted: Prompted) -> int | None:
    """The teacher's answer index: scored when it can, else generated and parsed (an option's
    word, as in the monitor's and the options protocol's prompts, else a written-out answer)."""
    try:
        return teacher.score_options(prompted.prompt, prompted.options).best
    except BackendError as exc:
        if "does not score" not in str(exc):
            raise
    reply = teacher.generate(prompted.prompt, max_new_tokens=TEACHER_TOKENS)
    word = parse_option_word(reply.text, prompted.options)
    return word if word is not None else parse_written_answer(reply.text, prompted.options)


def distill(
    dataset: Dataset, spec: Mapping[str, Any] | str | ModelBackend, message: Callable[[str], None] | None = None
) -> tuple[Dataset, dict[str, Any]]:
    """The dataset with the train split's targets replaced by the teacher's (unparsed answers dropped).

    ``spec`` is a backend config (as in ``data.teacher``) or a backend object.
    """
    teacher = spec if isinstance(spec, ModelBackend) else make_backend(spec, where="data.teacher")
    kept: list[Example] = []
    targets: list[int] = []
    agree = unparsed = 0
    train = dataset.splits["train"]
    for k, ex in enumerate(train):
        choice = teacher_choice(teacher, ex.prompted)
        if choice is None:
            unparsed += 1
            continue
        kept.append(ex)
        targets.append(choice)
        agree += choice == ex.target
        if message and (k + 1) % 50 == 0:
            message(f"teacher: {k + 1}/{len(train)} labelled")
    splits = {**dataset.splits, "train": with_targets(kept, targets)}
    check_dataset(dataset.task, splits)
    info = {
        "teacher": teacher.backend_id
        if isinstance(spec, ModelBackend)
        else spec
        if isinstance(spec, str)
        else dict(spec),
        "teacher_agreement": agree / len(kept) if kept else None,
        "teacher_unparsed": unparsed,
    }
    return replace(dataset, splits=splits), info
