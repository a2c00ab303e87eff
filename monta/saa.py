"""SAA, the paper's single-agent adaptation baseline: a language model picks the next subtask.

Whenever its current subtask completes (or stops being valid), SAA asks the model which of its
:func:`~overcooked_pz.tasks.valid_subtasks` to do next, through ``clock.think`` (so under a
real-time clock the answer lands after the time it took, while the game goes on and SAA stays or
keeps walking greedily: ``while_thinking``), and executes the answer with the BFS planner. It
never adapts in between and never talks. An answer that cannot be used counts as a failure and
falls back to the greedy subtask, so a bad model slows SAA down but never ends an episode.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from baselines.greedy import GreedyAgent
from monta.backends import ModelBackend
from monta.monitors.prompted import backend_from
from monta.parsing import parse_choice
from monta.prompts import load_template, parse_template_id
from overcooked_pz.clock import PausedClock, check_while_thinking
from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import DROP_ITEM, Subtask, greedy_subtask, interact_cost, subtask_done, valid_subtasks
from overcooked_pz.text_view import describe_state

DEFAULT_BACKEND: Mapping[str, Any] = {"kind": "local", "model": "smollm2-135m", "threads": 1}
MAX_DROPS = 3
"""Counters offered to drop on (the nearest), as in the scenario views."""


def saa_options(layout: Layout, state: OvercookedState, agent: int) -> list[Subtask]:
    """The numbered choices: every valid subtask, drops limited to the nearest counters."""
    valid = valid_subtasks(layout, state, agent)
    player = state.players[agent]
    drops = sorted(
        (g for g in valid if g.kind == DROP_ITEM), key=lambda g: (interact_cost(layout, player, g.target), g)
    )
    keep = set(drops[:MAX_DROPS])
    return [g for g in valid if g.kind != DROP_ITEM or g in keep]


def saa_prompt(layout: Layout, state: OvercookedState, agent: int, options: list[Subtask], template: str) -> str:
    name, version = parse_template_id(template)
    listed = "\n".join(f"{k}. {g}" for k, g in enumerate(options, 1))
    return load_template(name, version).render(
        agent=agent, view=describe_state(layout, state, agent=agent), options=listed
    )


class SAA(GreedyAgent):
    """Model-chosen subtasks, executed greedily (see the module docstring).

    ``backend``: a model backend or its config (default SmolLM2 in this process). ``mode``:
    ``score`` (option numbers scored in one forward pass) or ``generate`` (a reply parsed for a
    number). ``while_thinking``: ``stay`` (the paper's SAA waits) or ``continue`` (walk toward the
    greedy subtask meanwhile). Other keywords go to :class:`~baselines.greedy.GreedyAgent`.
    """

    name = "saa"

    def __init__(
        self,
        backend: ModelBackend | Mapping[str, Any] | str | None = None,
        *,
        mode: str = "score",
        prompt: str = "saa_subtask_v1",
        while_thinking: str = "stay",
        max_new_tokens: int = 8,
        **greedy: Any,
    ) -> None:
        super().__init__(**greedy)
        if mode not in ("score", "generate"):
            raise UserError(f"saa.mode: expected score or generate, got {mode!r}")
        self.backend_spec = backend
        self.mode = mode
        self.prompt = prompt
        self.while_thinking = check_while_thinking(while_thinking)
        self.max_new_tokens = max_new_tokens
        load_template(*parse_template_id(prompt))
        self._backend: ModelBackend | None = None
        self._init_saa()

    def _init_saa(self) -> None:
        self.current: Subtask | None = None
        self._thought: Any = None
        self._prev: OvercookedState | None = None

    @property
    def backend(self) -> ModelBackend:
        if self._backend is None:
            self._backend = backend_from(self.backend_spec, DEFAULT_BACKEND, "saa.backend")
        return self._backend

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        self._init_saa()
        _ = self.backend
        for key in ("decisions", "failures"):
            self.stats.counters.setdefault(key, 0)

    # -------------------------------------------------------------- deciding

    def decide(self, state: OvercookedState) -> tuple[Subtask | None, str, str | None]:
        """The model's subtask for ``state``, the raw answer and a failure reason (else None)."""
        assert self.layout is not None
        options = saa_options(self.layout, state, self.index)
        if not options:
            return None, "", None
        try:
            prompt = saa_prompt(self.layout, state, self.index, options, self.prompt)
            if self.mode == "score":
                scores = self.backend.score_options(prompt, [f" {k}" for k in range(1, len(options) + 1)])
                return options[scores.best], str(scores.best + 1), None
            reply = self.backend.generate(prompt, max_new_tokens=self.max_new_tokens, stop=["\n"])
        except UserError as exc:
            return None, "", f"backend: {exc}"
        choice = parse_choice(reply.text, len(options))
        if not choice.ok or choice.value is None:
            return None, reply.text, choice.failure or "no option"
        return options[choice.value], reply.text, None

    def _needs_decision(self, state: OvercookedState) -> bool:
        assert self.layout is not None
        prev, self._prev = self._prev, state
        if self.current is None:
            return True
        if prev is not None and subtask_done(self.layout, prev, state, self.index, self.current):
            return True
        return self.current not in valid_subtasks(self.layout, state, self.index)

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        clock = clock if clock is not None and hasattr(clock, "think") else PausedClock(self.stats)
        if self._thought is None and self._needs_decision(state):
            self.current = None
            self._thought = clock.think("subtask_planner", self.decide, state)
        if self._thought is not None and self._thought.ready:
            self._land(state)
        return super().act(state, clock)

    def _land(self, state: OvercookedState) -> None:
        assert self.layout is not None
        thought, self._thought = self._thought, None
        self.stats.count("decisions")
        try:
            subtask, raw, failure = thought.result()
        except Exception as exc:  # a model must never end the episode
            subtask, raw, failure = None, "", f"{type(exc).__name__}: {exc}"
        if failure is not None:
            self.stats.count("failures")
            self.stats.failures.append(
                {"module": "subtask_planner", "tick": state.timestep, "raw_text": raw[:500], "failure": failure}
            )
            subtask = greedy_subtask(self.layout, state, self.index)
        if subtask is not None and subtask not in valid_subtasks(self.layout, state, self.index):
            self.stats.count("stale_decisions")
            subtask = None  # the state moved on while it thought: ask again next tick
        self.current = subtask

    def _act(self, state: OvercookedState) -> int:
        if self.current is not None and self.current.target is not None:
            self.subtask = self.current
            return self.action_towards(state, self.current.target)
        if self._thought is not None and self.while_thinking == "stay":
            self.stats.count("ticks_thinking")
            return ACTION_STAY
        return super()._act(state)


__all__ = ["SAA", "saa_options", "saa_prompt"]
