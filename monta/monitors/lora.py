"""Monitors and adapters fine-tuned by ``overcooked-pz train-monitor``: a base model plus a LoRA adapter.

Point a MonTA config at the adapter directory (``monitor: {kind: lora, adapter: DIR}``): the base
model, dtype and prompt template are read from its ``monta_adapter.json``, and a template id this
code no longer has (or a ``base`` other than the one it was trained on) is refused, since a tuned
model only knows the wording and the weights it was tuned with. Each decision is one forward pass
scoring the answer options (``score_options`` of the local backend, with the adapter applied).
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

from monta.backends.base import BackendError, OptionScores
from monta.training.dataset import TEMPLATES, Prompted
from overcooked_pz.errors import UserError
from overcooked_pz.scenarios import oracle
from overcooked_pz.scenarios.frame import Situation
from overcooked_pz.scenarios.modules import MonitorDecision, PathProposal, SubtaskProposal

METADATA = "monta_adapter.json"
FORMAT = "monta-lora-adapter/1"

__all__ = ["METADATA", "LoRAMonitor", "LoRAPathAdapter", "LoRASubtaskAdapter", "check_metadata", "read_metadata"]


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


def check_metadata(meta: dict[str, Any], *, task: str, base: str | None = None, where: str = "adapter") -> None:
    """Refuse an adapter for another task, another base model or a prompt template this code lacks."""
    if meta.get("task") != task:
        raise AdapterError(f"{where}: trained for task {meta.get('task')!r}, not {task!r}")
    if base is not None and base != meta.get("base_model"):
        raise AdapterError(f"{where}: trained on base {meta.get('base_model')!r}, not {base!r}; use that base")
    expected = TEMPLATES[task].id
    if meta.get("template_id") != expected:
        raise AdapterError(
            f"{where}: trained with prompt template {meta.get('template_id')!r}, but this code has {expected!r}; "
            "retrain the adapter (a tuned model only knows the prompt it was tuned on)"
        )


class _LoRAChooser:
    """Shared by the three modules: load the adapter (or take a live backend) and score a prompt's options."""

    task = "monitor"

    def __init__(
        self,
        adapter: str | Path | None = None,
        *,
        device: str = "cpu",
        threads: int | None = 1,
        dtype: str | None = None,
        base: str | None = None,
        backend: Any = None,
    ) -> None:
        if backend is None:
            if adapter is None:
                raise AdapterError("adapter: give the directory written by train-monitor")
            from monta.training.lora import load_adapter_backend

            meta = read_metadata(adapter)
            check_metadata(meta, task=self.task, base=base)
            backend = load_adapter_backend(Path(adapter), meta, device=device, dtype=dtype, threads=threads)
        self.backend = backend
        self.template = TEMPLATES[self.task]

    def choose(self, situation: Situation) -> tuple[Prompted, OptionScores]:
        prompted = self.template.build(situation)
        return prompted, self.backend.score_options(prompted.prompt, prompted.options)


class LoRAMonitor(_LoRAChooser):
    """The Monitor protocol: the likeliest of ``none`` / ``subtask`` / ``path`` after the prompt."""

    task = "monitor"

    def assess(self, situation: Situation) -> MonitorDecision:
        start = time.perf_counter()
        try:
            prompted, scores = self.choose(situation)
        except BackendError as exc:
            return MonitorDecision(False, None, time.perf_counter() - start, "", str(exc))
        kind = prompted.choices[scores.best].value
        adapt = kind != "none"
        return MonitorDecision(adapt, kind if adapt else None, time.perf_counter() - start, scores.best_option)


class LoRASubtaskAdapter(_LoRAChooser):
    """The SubtaskAdapter protocol: the likeliest (who changes, new subtask) among the valid ones."""

    task = "subtask_adapter"

    def propose(self, situation: Situation) -> SubtaskProposal:
        start = time.perf_counter()
        s = situation
        try:
            prompted, scores = self.choose(s)
        except BackendError as exc:
            return SubtaskProposal(
                s.goals[s.robot], None, oracle.NO_ADAPTATION, oracle.NONE_INTENT, _since(start), "", str(exc)
            )
        if not prompted.choices:
            return SubtaskProposal(
                s.goals[s.robot], None, oracle.NO_ADAPTATION, oracle.NONE_INTENT, _since(start), "", "no options"
            )
        who, goal = prompted.choices[scores.best].value
        agent = s.robot if who == "robot" else s.human
        held = s.state.players[agent].held
        instruction = oracle.subtask_instruction(who, goal, held)
        intent = oracle.subtask_intent(who, goal)
        robot_goal, human_goal = (goal, None) if who == "robot" else (s.goals[s.robot], goal)
        return SubtaskProposal(robot_goal, human_goal, instruction, intent, _since(start), scores.best_option)


class LoRAPathAdapter(_LoRAChooser):
    """The PathAdapter protocol: the likeliest give-way plan among the candidates."""

    task = "path_adapter"

    def propose(self, situation: Situation) -> PathProposal:
        start = time.perf_counter()
        try:
            prompted, scores = self.choose(situation)
        except BackendError as exc:
            return PathProposal(None, None, oracle.NO_ADAPTATION, oracle.NONE_INTENT, _since(start), "", str(exc))
        option = prompted.choices[scores.best].value
        cell = option.temp_cell
        instruction = oracle.path_instruction(option.adapting, cell)
        intent = oracle.path_intent(option.adapting, cell)
        return PathProposal(option.adapting, cell, instruction, intent, _since(start), scores.best_option)


def _since(start: float) -> float:
    return time.perf_counter() - start
