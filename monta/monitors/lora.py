"""Monitors and adapters fine-tuned by ``overcooked-pz train-monitor``: a base model plus a LoRA adapter.

Point a MonTA config at the adapter directory (``monitor: {kind: lora, adapter: DIR}``): the base
model, dtype and prompt template are read from its ``monta_adapter.json``, and a template id this
code no longer has (or a ``base`` other than the one it was trained on) is refused, since a tuned
model only knows the wording and the weights it was tuned with. Each decision is one forward pass
scoring the answer options (``score_options`` of the local backend, with the adapter applied).

The monitor's prompt has a static prefix (the rules): :class:`LoRAMonitor` runs it through the
model once (:class:`~monta.monitors.prefix_scorer.PrefixScorer`) and per tick only the situation
lines and the options; :meth:`LoRAMonitor.assess_many` scores several situations in one batch.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from monta.backends.base import BackendError, OptionScores
from monta.monitors.adapter_format import (
    METADATA,
    AdapterError,
    check_metadata,
    fold_adapter,
    load_adapter_backend,
    read_metadata,
)
from monta.monitors.prefix_scorer import PrefixScorer
from monta.prompts.choice import MONITOR_TEMPLATES, TEMPLATES, Prompted, Template
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.interfaces import MonitorDecision, PathProposal, SubtaskProposal
from overcooked_pz.adaptation.labels import oracle

__all__ = [
    "METADATA",
    "AdapterError",
    "LoRAMonitor",
    "LoRAPathAdapter",
    "LoRASubtaskAdapter",
    "check_metadata",
    "read_metadata",
]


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
        template: Template | None = None,
    ) -> None:
        """``template``: the prompt (None: the adapter's ``template_id``, else the task's default)."""
        if backend is None:
            if adapter is None:
                raise AdapterError("adapter: give the directory written by train-monitor")
            meta = read_metadata(adapter)
            check_metadata(meta, task=self.task, base=base)
            backend = load_adapter_backend(Path(adapter), meta, device=device, dtype=dtype, threads=threads)
            if self.task == "monitor":  # inference only: the LoRA weights folded in, no extra matmuls a call
                backend = fold_adapter(backend)
                template = template or MONITOR_TEMPLATES.get(meta.get("template_id"))
        self.backend = backend
        self.template = template or TEMPLATES[self.task]

    def choose(self, situation: Situation) -> tuple[Prompted, OptionScores]:
        prompted = self.template.build(situation)
        return prompted, self.backend.score_options(prompted.prompt, prompted.options)


class LoRAMonitor(_LoRAChooser):
    """The Monitor protocol: the likeliest of ``none`` / ``subtask`` / ``path`` after the prompt,
    the prompt's static prefix computed once."""

    task = "monitor"
    _scorer: PrefixScorer | None = None

    def scorer(self, prefix: str) -> PrefixScorer | None:
        """The cached-prefix scorer (None: no prefix, or a backend without a local model)."""
        if not prefix or not hasattr(self.backend, "tokenizer"):
            return None
        if self._scorer is None or self._scorer.prefix != prefix:
            self._scorer = PrefixScorer(self.backend, prefix)
        return self._scorer

    def assess(self, situation: Situation) -> MonitorDecision:
        return self.assess_many([situation])[0]

    def assess_many(self, situations: Sequence[Situation]) -> list[MonitorDecision]:
        """Decisions for several situations, scored in one batch (latency: the batch's time / n)."""
        start = time.perf_counter()
        prompts = [self.template.build(s) for s in situations]
        try:
            scorer = self.scorer(prompts[0].prefix) if prompts else None
            if scorer is not None and all(p.prefix == scorer.prefix for p in prompts):
                rows = scorer.score([p.suffix for p in prompts], prompts[0].options).tolist()
            else:
                rows = [list(self.backend.score_options(p.prompt, p.options).scores) for p in prompts]
        except BackendError as exc:
            took = (time.perf_counter() - start) / max(1, len(situations))
            return [MonitorDecision(False, None, took, "", str(exc)) for _ in situations]
        took = (time.perf_counter() - start) / max(1, len(situations))
        out = []
        for prompted, row in zip(prompts, rows):
            best = max(range(len(row)), key=row.__getitem__)
            kind = prompted.choices[best].value
            adapt = kind != "none"
            out.append(MonitorDecision(adapt, kind if adapt else None, took, prompted.options[best]))
        return out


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
