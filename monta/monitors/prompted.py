"""An LLM as the monitor: two yes/no questions, scored rather than generated.

First the subtask-level prompt (do the two goals conflict?), then, if not, the path-level prompt
(do the greedy paths collide?). Each answer is ``logp(" yes") - logp(" no")`` from one forward
pass (:meth:`~monta.backends.ModelBackend.score_options`), compared with a bias per level, so the
monitor never waits for text to be generated and cannot answer out of format. A backend that
fails (a prompt over the context, a server down) gives a no-adapt decision with ``failure`` set.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from typing import Any

from monta.backends import ModelBackend, make_backend
from monta.prompts import load_template, parse_template_id
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.interfaces import MonitorDecision
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.views import monitor_view
from overcooked_pz.errors import UserError

DEFAULT_BACKEND: Mapping[str, Any] = {"kind": "local", "model": "smollm2-135m", "threads": 1}
ANSWERS = (" yes", " no")


def backend_from(
    spec: ModelBackend | Mapping[str, Any] | str | None, default: Mapping[str, Any], where: str
) -> ModelBackend:
    """A backend object as given, or built from its config spec (``default`` when None)."""
    if isinstance(spec, ModelBackend):
        return spec
    return make_backend(dict(default) if spec is None else spec, where=where)


def monitor_prompt(level: str, situation: Situation, template: str | None = None) -> str:
    """The filled yes/no prompt of one level (``subtask`` or ``path``)."""
    name, version = parse_template_id(template or f"monitor_{level}")
    s = situation
    return load_template(name, version).render(
        view=monitor_view(s), robot_goal=str(s.goals[s.robot]), human_goal=str(s.goals[s.human])
    )


class PromptedMonitor:
    """Yes/no LLM monitor (see the module docstring). ``bias``: per-level cut on the yes-minus-no
    log-probability (a float for both levels, or ``{subtask: b, path: b}``); ``levels`` orders
    the questions."""

    def __init__(
        self,
        backend: ModelBackend | Mapping[str, Any] | str | None = None,
        *,
        bias: float | Mapping[str, float] = 0.0,
        levels: Sequence[str] = ("subtask", "path"),
        subtask_prompt: str = "monitor_subtask_v1",
        path_prompt: str = "monitor_path_v1",
    ) -> None:
        bad = [lv for lv in levels if lv not in ("subtask", "path")]
        if bad or not levels:
            raise UserError(f"monitor.levels: expected subtask and/or path, got {list(levels)!r}")
        self.backend = backend_from(backend, DEFAULT_BACKEND, "monitor.backend")
        self.levels = tuple(levels)
        self.bias = dict(bias) if isinstance(bias, Mapping) else {lv: float(bias) for lv in self.levels}
        self.templates = {"subtask": subtask_prompt, "path": path_prompt}
        for level in self.levels:
            load_template(*parse_template_id(self.templates[level]))

    def margin(self, level: str, situation: Situation) -> float:
        """``logp(yes) - logp(no)`` for the level's question."""
        scores = self.backend.score_options(monitor_prompt(level, situation, self.templates[level]), ANSWERS)
        return scores.logprobs[0] - scores.logprobs[1]

    def assess(self, situation: Situation) -> MonitorDecision:
        start = time.perf_counter()
        notes = []
        try:
            for level in self.levels:
                margin = self.margin(level, situation)
                notes.append(f"{level}={margin:.3f}")
                if margin > self.bias.get(level, 0.0):
                    return MonitorDecision(True, level, time.perf_counter() - start, " ".join(notes))  # type: ignore[arg-type]
        except UserError as exc:
            return MonitorDecision(False, None, time.perf_counter() - start, " ".join(notes), f"backend: {exc}")
        return MonitorDecision(False, None, time.perf_counter() - start, " ".join(notes))

    def calibrate(self, situations: Sequence[Situation]) -> dict[str, float]:
        """Per-level biases with the best balanced accuracy on oracle-labelled situations."""
        import numpy as np

        from monta.monitors.embedding import best_threshold

        for level in self.levels:
            margins = np.array([self.margin(level, s) for s in situations])
            truth = [oracle.assess(s) == level for s in situations]
            self.bias[level] = best_threshold(margins, truth)
        return dict(self.bias)


__all__ = ["ANSWERS", "DEFAULT_BACKEND", "PromptedMonitor", "backend_from", "monitor_prompt"]
