"""MonTA's System-2 adapters: a language model picks among options the planning tools list.

* :class:`LLMSubtaskAdapter`: given both agents' numbered valid subtasks
  (:func:`~overcooked_pz.adaptation.views.subtask_options`), says who changes and to which one:
  itself ("I will pick up the dish") or the human ("Please drop the onion onto the counter at
  (x, y)", with the machine-readable intent a simulated partner follows).
* :class:`LLMPathAdapter`: given both greedy paths and the candidate give-way plans with their
  team costs (:func:`~overcooked_pz.adaptation.views.path_candidates`), says who adapts and
  where: "I will adapt to location [x, y]" or "Could you adapt to location [x, y]?".

``mode="score"`` scores the option labels as continuations in one forward pass (local models);
``mode="generate"`` asks for a JSON answer and repairs it (served models, see
:mod:`monta.parsing`). ``protocol="free_text"`` is the paper's own protocol: no list at all, the
model writes who adapts and the cell (``human (3, 2)``) or the subtask (``you: pickup dish``)
itself. With ``mode="score"`` (asked for; free text defaults to ``generate``) the writing is constrained decoding (:mod:`monta.prompts.free_text`: every
well-formed answer scored as a continuation in one batched pass, so the answer is always
well-formed); with ``mode="generate"`` it is greedily generated and read with :mod:`monta.parsing`
(a subtask is matched to the nearest valid one of that agent; a cell is taken as written). Either
way it is judged by the same rule as a listed choice. ``adapter=DIR`` runs a LoRA adapter trained
by ``overcooked-pz train-monitor`` for this task and protocol (its metadata is checked). An
answer that cannot be used is a proposal with ``failure`` set and the raw text kept; the adapters
never raise on model output.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from monta.backends import ModelBackend
from monta.backends.base import OptionScores
from monta.monitors.adapter_format import AdapterError, fold_adapter, load_adapter_backend, read_metadata
from monta.monitors.prompted import backend_from
from monta.parsing import (
    Parsed,
    nearest_cell,
    parse_cell,
    parse_choice,
    parse_side,
    parse_subtask,
    parse_subtask_answer,
)
from monta.prompts import JSON_HINTS, load_template, parse_template_id
from monta.prompts.choice import Prompted
from monta.prompts.free_text import TEMPLATE_IDS, CellAnswer, check_prompt_id, free_prompt
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.interfaces import PathProposal, SubtaskProposal
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.proposals import path_proposal, subtask_proposal
from overcooked_pz.adaptation.views import (
    MAX_PATH_OPTIONS,
    monitor_view,
    path_candidates,
    path_view,
    subtask_context,
    subtask_options,
    subtask_view,
)
from overcooked_pz.errors import UserError
from overcooked_pz.planning import first_collision
from overcooked_pz.tasks import Subtask, subtasks_conflict, valid_subtasks

DEFAULT_BACKEND: Mapping[str, Any] = {"kind": "local", "model": "smollm2-135m", "threads": 1}
MODES = ("score", "generate")
PROTOCOLS = ("options", "free_text")
FREE_TEXT_TOKENS = 16
FREE_PATH_PROMPT = (
    "You are the robot (a) in a two-player Overcooked kitchen, working with a human partner (b). Your greedy "
    "path and the human's collide: {conflict}\n{view}\nOne agent must give way: it walks to a temporary cell, "
    "waits there until the other has passed, then goes on to its goal, costing the team the fewest steps. "
    "Who gives way, and to which cell? Answer like: human (3, 2)\nAnswer:"
)
FREE_SUBTASK_PROMPT = (
    "You are the robot (a) in a two-player Overcooked kitchen, working with a human partner (b). Your subtasks "
    "conflict: {conflict}\n{view}\nOne of you must change to another subtask so the team delivers soonest. "
    "Who changes, and to which subtask? Answer like: human: pickup dish\nAnswer:"
)
"""The free-text prompts: the adapter views without any candidate list."""


def _check_mode(mode: str | None, protocol: str) -> str:
    """The mode asked for; by default ``score``, except free text, which is generated and parsed
    unless ``mode: score`` asks for constrained decoding (the protocol's original interface)."""
    if mode is None:
        return "generate" if protocol == "free_text" else "score"
    if mode not in MODES:
        raise UserError(f"adapter.mode: expected one of {', '.join(MODES)}, got {mode!r}")
    return mode


def _check_protocol(protocol: str) -> str:
    if protocol not in PROTOCOLS:
        raise UserError(f"adapter.protocol: expected one of {', '.join(PROTOCOLS)}, got {protocol!r}")
    return protocol


def _since(start: float) -> float:
    return time.perf_counter() - start


def _free_prompt_id(task: str, protocol: str, prompt: str, adapter: str | Path | None = None) -> str | None:
    """The free-text prompt asked for (``prompt`` when it names one, ``free_<task>_v2``; else the
    prompt a LoRA ``adapter`` was trained with, else v1), None in the options protocol."""
    if protocol != "free_text":
        return None
    if prompt.startswith("free_"):
        return check_prompt_id(task, prompt)
    if adapter is not None:
        trained = read_metadata(adapter).get("template_id")
        if isinstance(trained, str) and trained.startswith(f"free_{task}_v"):
            return check_prompt_id(task, trained)
    return TEMPLATE_IDS[task]


def _backend(
    backend: ModelBackend | Mapping[str, Any] | str | None,
    adapter: str | Path | None,
    task: str,
    protocol: str,
    free_id: str | None = None,
) -> ModelBackend:
    """The backend to ask: a LoRA adapter directory (checked for task and prompt), else ``backend``."""
    if adapter is None:
        return backend_from(backend, DEFAULT_BACKEND, f"{task}.backend")
    if protocol != "free_text":
        raise AdapterError(
            f"{task}.adapter: an llm adapter runs a LoRA directory in the free-text protocol only; for one "
            f"trained on listed options use kind: monta.monitors.lora:LoRA{'Subtask' if task.startswith('sub') else 'Path'}Adapter"
        )
    meta = read_metadata(adapter)
    expected = free_id or TEMPLATE_IDS[task]
    if meta.get("task") != task:
        raise AdapterError(f"{task}.adapter: {adapter} was trained for task {meta.get('task')!r}, not {task!r}")
    if meta.get("template_id") != expected:
        raise AdapterError(
            f"{task}.adapter: {adapter} was trained with prompt {meta.get('template_id')!r}, not the free-text "
            f"prompt {expected!r}; train it with protocol: free_text"
        )
    spec = backend if isinstance(backend, Mapping) else {}  # device, threads, use_cache; the base is the adapter's
    if spec.get("model") not in (None, meta.get("base_model")):
        raise AdapterError(
            f"{task}.backend.model: {spec.get('model')!r}, but {adapter} was trained on {meta.get('base_model')!r}"
        )
    from monta.backends.base import BackendError
    from monta.backends.cpu_kernels import check_prepack
    from monta.backends.local import check_quantize

    device, threads = str(spec.get("device", "cpu")), spec.get("threads", 1)
    try:
        quantize = check_quantize(spec.get("quantize"), device)
        prepack = check_prepack(spec.get("prepack", False), device)
    except BackendError as exc:
        raise AdapterError(f"{task}.backend.{exc}") from None
    loaded = fold_adapter(load_adapter_backend(Path(adapter), meta, device=device, threads=threads), quantize, prepack)
    if spec.get("use_cache") is False:  # measure real work: no result cache (the prefix KV cache stays)
        loaded._cache = None
    return loaded


def constrained(
    backend: ModelBackend, task: str, situation: Situation, prompt_id: str | None = None
) -> tuple[Prompted, OptionScores]:
    """The free-text prompt (``prompt_id``, default v1) and every well-formed answer's score (constrained decoding)."""
    prompted = free_prompt(task, situation, prompt_id)
    return prompted, backend.score_options(prompted.prompt, prompted.options)


def subtask_conflict_text(situation: Situation) -> str:
    """The recipe-DAG reason the goals conflict (the monitor's level says one is there)."""
    s = situation
    conflict = subtasks_conflict(s.layout, s.state, s.goals[0], s.goals[1])
    return "they may conflict." if conflict is None else f"{conflict.reason}."


def path_conflict_text(situation: Situation) -> str:
    """Where and when the greedy paths first collide."""
    hit = first_collision(*situation.paths)
    if hit is None:
        return "they may collide."
    return f"at step {hit.time} ({hit.kind} at {list(hit.cells[0])}/{list(hit.cells[1])})."


# ------------------------------------------------------------------ subtask adapter


def subtask_prompt(situation: Situation, template: str = "subtask_adapter_v1", json_answer: bool = False) -> str:
    name, version = parse_template_id(template)
    hint = JSON_HINTS["subtask_adapter"] if json_answer else ""
    return load_template(name, version).render(
        conflict=subtask_conflict_text(situation), view=subtask_view(situation), json_hint=hint
    )


def subtask_choice_labels(mine: list[Subtask], theirs: list[Subtask]) -> list[tuple[str, str, Subtask]]:
    """(option text scored, side, subtask): ``" you 1"`` ... then ``" human 1"`` ..."""
    return [(f" you {k}", "robot", g) for k, g in enumerate(mine, 1)] + [
        (f" human {k}", "human", g) for k, g in enumerate(theirs, 1)
    ]


def subtask_failure(situation: Situation, raw: str, reason: str, latency: float) -> SubtaskProposal:
    s = situation
    return SubtaskProposal(s.goals[s.robot], None, oracle.NO_ADAPTATION, oracle.NONE_INTENT, latency, raw, reason)


class LLMSubtaskAdapter:
    """Chooses who changes subtask and to which valid one (see the module docstring)."""

    def __init__(
        self,
        backend: ModelBackend | Mapping[str, Any] | str | None = None,
        *,
        mode: str | None = None,
        prompt: str = "subtask_adapter_v1",
        max_new_tokens: int = 48,
        length_normalize: bool = False,
        protocol: str = "options",
        adapter: str | Path | None = None,
    ) -> None:
        self.protocol = _check_protocol(protocol).replace("_", " ")
        self.mode = _check_mode(mode, protocol)
        self.free_prompt = _free_prompt_id("subtask_adapter", protocol, prompt, adapter)
        self.backend = _backend(backend, adapter, "subtask_adapter", protocol, self.free_prompt)
        self.prompt = prompt
        self.max_new_tokens = max_new_tokens
        self.length_normalize = length_normalize
        if self.free_prompt is None or not prompt.startswith("free_"):
            load_template(*parse_template_id(prompt))

    def propose(self, situation: Situation) -> SubtaskProposal:
        start = time.perf_counter()
        mine, theirs = subtask_options(situation)
        if not mine and not theirs:
            return subtask_failure(situation, "", "no valid subtask for either agent", _since(start))
        try:
            if self.protocol == "free text":
                return self._free_text(situation, start)
            if self.mode == "score":
                return self._score(situation, mine, theirs, start)
            return self._generate(situation, mine, theirs, start)
        except UserError as exc:
            return subtask_failure(situation, "", f"backend: {exc}", _since(start))

    def _score(self, situation: Situation, mine: list[Subtask], theirs: list[Subtask], start: float) -> SubtaskProposal:
        labels = subtask_choice_labels(mine, theirs)
        prompt = subtask_prompt(situation, self.prompt)
        scores = self.backend.score_options(prompt, [t for t, _, _ in labels], length_normalize=self.length_normalize)
        text, side, goal = labels[scores.best]
        return subtask_proposal(situation, side, goal, latency_s=_since(start), raw_text=text.strip())

    def _free_text(self, situation: Situation, start: float) -> SubtaskProposal:
        """No list: the model names the side and the subtask itself (constrained, or generated)."""
        s = situation
        if self.mode == "score":
            prompted, scores = constrained(self.backend, "subtask_adapter", s, self.free_prompt)
            if not prompted.choices:
                return subtask_failure(s, "", "no other valid subtask for either agent", _since(start))
            side, goal = prompted.choices[scores.best].value
            return subtask_proposal(s, side, goal, latency_s=_since(start), raw_text=scores.best_option.strip())
        view = "\n".join(subtask_context(s))
        prompt = FREE_SUBTASK_PROMPT.format(conflict=subtask_conflict_text(s), view=view)
        reply = self.backend.generate(prompt, max_new_tokens=FREE_TEXT_TOKENS, stop=["\n"])
        side = parse_side(reply.text)
        if side is None:
            return subtask_failure(s, reply.text, "no side (you/human) in the answer", _since(start))
        agent = s.robot if side == "robot" else s.human
        named = parse_subtask(reply.text.split(":", 1)[-1], valid_subtasks(s.layout, s.state, agent))
        if not named.ok or named.value is None:
            return subtask_failure(s, reply.text, named.failure or "no subtask in the answer", _since(start))
        return subtask_proposal(s, side, named.value, latency_s=_since(start), raw_text=reply.text)

    def _generate(
        self, situation: Situation, mine: list[Subtask], theirs: list[Subtask], start: float
    ) -> SubtaskProposal:
        prompt = subtask_prompt(situation, self.prompt, json_answer=True)
        reply = self.backend.generate(prompt, max_new_tokens=self.max_new_tokens, stop=["\n\n"])
        parsed: Parsed[tuple[str, Subtask]] = parse_subtask_answer(reply.text, mine, theirs)
        if not parsed.ok or parsed.value is None:
            return subtask_failure(situation, reply.text, parsed.failure or "unusable answer", _since(start))
        side, goal = parsed.value
        return subtask_proposal(situation, side, goal, latency_s=_since(start), raw_text=reply.text)


# ------------------------------------------------------------------ path adapter


def path_prompt(situation: Situation, template: str = "path_adapter_v1", json_answer: bool = False) -> str:
    name, version = parse_template_id(template)
    hint = JSON_HINTS["path_adapter"] if json_answer else ""
    return load_template(name, version).render(
        conflict=path_conflict_text(situation), view=path_view(situation), json_hint=hint
    )


def path_failure(raw: str, reason: str, latency: float) -> PathProposal:
    return PathProposal(None, None, oracle.NO_ADAPTATION, oracle.NONE_INTENT, latency, raw, reason)


def match_path_answer(text: str, options: list[oracle.Option]) -> Parsed[oracle.Option]:
    """A plan from ``{"option": N}``/``"2"``, else from ``{"adapting", "cell"}`` matched to the
    nearest listed cell of that side (any side when not named)."""
    from monta.parsing import extract_json, parse_cell

    choice = parse_choice(text, len(options))
    data = extract_json(text)
    fields = data.value if data.ok and data.value is not None else {}
    cell = parse_cell(fields.get("cell")) if fields else parse_cell(text)
    if cell is not None:
        side = parse_side(str(fields.get("adapting", "")) if fields else text)
        pool = [o for o in options if side is None or o.adapting == side] or options
        near, moved = nearest_cell(cell, [o.temp_cell for o in pool if o.temp_cell is not None])
        found = next((o for o in pool if o.temp_cell == near), None)
        if found is not None and (not choice.ok or not moved):
            return Parsed(found, text, moved)
    if choice.ok and choice.value is not None:
        return Parsed(options[choice.value], text, choice.repaired)
    return Parsed(None, text, False, choice.failure or "no plan in the output")


class LLMPathAdapter:
    """Chooses who gives way and to which temporary cell (see the module docstring)."""

    def __init__(
        self,
        backend: ModelBackend | Mapping[str, Any] | str | None = None,
        *,
        mode: str | None = None,
        prompt: str = "path_adapter_v1",
        per_agent: int = MAX_PATH_OPTIONS,
        max_new_tokens: int = 40,
        protocol: str = "options",
        adapter: str | Path | None = None,
    ) -> None:
        self.protocol = _check_protocol(protocol).replace("_", " ")
        self.mode = _check_mode(mode, protocol)
        self.free_prompt = _free_prompt_id("path_adapter", protocol, prompt, adapter)
        self.backend = _backend(backend, adapter, "path_adapter", protocol, self.free_prompt)
        self.prompt = prompt
        self.per_agent = per_agent
        self.max_new_tokens = max_new_tokens
        if self.free_prompt is None or not prompt.startswith("free_"):
            load_template(*parse_template_id(prompt))

    def propose(self, situation: Situation) -> PathProposal:
        start = time.perf_counter()
        if any(p is None for p in situation.plans):
            return path_failure("", "an agent's goal is unreachable", _since(start))
        if self.protocol == "free text":
            return self._free_text(situation, start)
        options = path_candidates(situation, self.per_agent)
        if not options:
            return path_failure("", "no agent can give way", _since(start))
        try:
            if self.mode == "score":
                prompt = path_prompt(situation, self.prompt)
                scores = self.backend.score_options(prompt, [f" {k}" for k in range(1, len(options) + 1)])
                return path_proposal(options[scores.best], latency_s=_since(start), raw_text=str(scores.best + 1))
            reply = self.backend.generate(
                path_prompt(situation, self.prompt, json_answer=True), max_new_tokens=self.max_new_tokens, stop=["\n\n"]
            )
        except UserError as exc:
            return path_failure("", f"backend: {exc}", _since(start))
        parsed = match_path_answer(reply.text, options)
        if not parsed.ok or parsed.value is None:
            return path_failure(reply.text, parsed.failure or "unusable answer", _since(start))
        return path_proposal(parsed.value, latency_s=_since(start), raw_text=reply.text)

    def _free_text(self, situation: Situation, start: float) -> PathProposal:
        """No list: the model names who gives way and the temporary cell itself (constrained, or generated)."""
        try:
            if self.mode == "score":
                prompted, scores = constrained(self.backend, "path_adapter", situation, self.free_prompt)
                answer: CellAnswer = prompted.choices[scores.best].value
                side, cell = answer.adapting, answer.temp_cell
                return PathProposal(
                    side,
                    cell,
                    oracle.path_instruction(side, cell),  # type: ignore[arg-type]
                    oracle.path_intent(side, cell),  # type: ignore[arg-type]
                    latency_s=_since(start),
                    raw_text=scores.best_option.strip(),
                )
            prompt = FREE_PATH_PROMPT.format(conflict=path_conflict_text(situation), view=monitor_view(situation))
            reply = self.backend.generate(prompt, max_new_tokens=FREE_TEXT_TOKENS, stop=["\n"])
        except UserError as exc:
            return path_failure("", f"backend: {exc}", _since(start))
        side, cell = parse_side(reply.text), parse_cell(reply.text)
        if side is None or cell is None:
            return path_failure(reply.text, "no side and cell (e.g. human (3, 2)) in the answer", _since(start))
        return PathProposal(
            side,
            cell,
            oracle.path_instruction(side, cell),
            oracle.path_intent(side, cell),
            latency_s=_since(start),
            raw_text=reply.text,
        )


__all__ = [
    "DEFAULT_BACKEND",
    "constrained",
    "MODES",
    "PROTOCOLS",
    "LLMPathAdapter",
    "LLMSubtaskAdapter",
    "match_path_answer",
    "path_prompt",
    "subtask_choice_labels",
    "subtask_prompt",
    "subtask_proposal",
]
