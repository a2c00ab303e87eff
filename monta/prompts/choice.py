"""The choice prompts of the tuned monitor and adapters: each task is a choice among options scored
as continuations of the prompt (see :mod:`monta.training.lora` for why).

The prompts are versioned here (:data:`TEMPLATES`): an adapter records the id it was trained
with and :class:`~monta.monitors.lora.LoRAMonitor` refuses another, because a tuned model only
knows the exact wording it was tuned on. Training (:mod:`monta.training.dataset`) builds its
examples from these; the monitors never depend on training.

* ``monitor`` (v3): the static rules first (a prefix the tuned monitor computes once), then the
  decisive relations of the moment: where the greedy paths first clash (the kitchen's rule), the
  two goals, whether they share a target or a kind, held items, pots and counter objects; no
  coordinate lists and no subtask-conflict verdict (the model learns that rule from the
  relations). Options ``" none" / " subtask" / " path"`` (the evaluator's classes), so a single
  forward pass answers both "adapt?" and "at which level?". v2 (:func:`monitor_prompt`, kept
  for reference; SmolLM2 + LoRA reached 61% with it) had the agents, pots and both greedy paths
  side by side, one line per step (v1 had the grid and two path
  lists, which SmolLM2-135M did not learn from in a CPU budget: a clash was two far-apart cells).
* ``subtask_adapter``: the valid subtasks of both agents (each agent's current goal excluded),
  lettered; the answer is the oracle's plan (who changes, and to what).
* ``path_adapter``: the candidate give-way plans of :func:`~overcooked_pz.adaptation.views.path_candidates`
  with their team steps, lettered. Both candidate lists are shuffled by a hash of the situation,
  because sorted by cost the oracle's answer is nearly always ``A`` and a model would learn the
  letter, not the kitchen.
"""

from __future__ import annotations

import hashlib
import random
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from overcooked_pz.adaptation import views
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.constants import POT
from overcooked_pz.planning.collisions import cell_at, first_collision
from overcooked_pz.state import Soup
from overcooked_pz.tasks import Subtask
from overcooked_pz.text_view import object_words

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
    prefix: str = ""
    """The part of ``prompt`` that never changes (empty: none); ``prompt`` is ``prefix + suffix``,
    and a scorer may compute the prefix once (:class:`~monta.monitors.prefix_scorer.PrefixScorer`)."""

    @property
    def suffix(self) -> str:
        return self.prompt[len(self.prefix) :]

    @property
    def options(self) -> tuple[str, ...]:
        return tuple(c.text for c in self.choices)


@dataclass(frozen=True)
class Template:
    """A task's versioned prompt builder."""

    id: str
    build: Callable[[Situation], Prompted]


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


MONITOR_PREFIX = (
    "Overcooked kitchen: you are the robot, working with a human. Decide whether someone must adapt now.\n"
    "subtask: the two subtasks conflict: both put an ingredient into a pot with one free slot, both fetch the last "
    "ingredient a pot needs, both plate or deliver one soup, both fetch a dish for one soup, one pot started twice "
    "or while the other still fills it, or both use one counter cell.\n"
    "path: the greedy paths clash (one cell at the same step, or a swap).\n"
    "none: neither.\n"
)
"""The static part of the v3 monitor prompt: computed once by the tuned monitor's scorer."""


def clash_line(situation: Situation) -> str:
    """Where the agents' expected paths (:func:`~overcooked_pz.adaptation.labels.oracle.expected_paths`)
    first clash under the kitchen's rule (``first_collision``)."""
    s = situation
    if any(p is None for p in s.plans):
        return "Clash: none (a goal is unreachable)."
    paths = oracle.expected_paths(s)
    hit = first_collision(paths[s.robot], paths[s.human])
    if hit is None:
        return "Clash: none."
    (ax, ay), (bx, by) = hit.cells
    return f"Clash: at step {hit.time}, a {hit.kind} at ({ax},{ay})/({bx},{by})."


def relation_lines(situation: Situation) -> list[str]:
    """The decisive relations first: the clash, the two goals and how they relate, held items, pots."""
    s = situation
    gr, gh = s.goals[s.robot], s.goals[s.human]
    held = [object_words(s.state.players[a].held) for a in (s.robot, s.human)]
    same_target = gr.target is not None and gr.target == gh.target
    return [
        clash_line(s),
        f"You: {gr}, holding {held[0]}. Human: {gh}, holding {held[1]}.",
        f"Same target: {'yes' if same_target else 'no'}. Same kind: {'yes' if gr.kind == gh.kind else 'no'}.",
        *_state_lines(s),
    ]


def monitor_prompt_v3(situation: Situation) -> Prompted:
    """The static rules first (cached), then the relations of this moment, then ``Answer:``."""
    suffix = "\n".join([*relation_lines(situation), "Answer:"])
    choices = tuple(Choice(f" {c}", c) for c in MONITOR_CLASSES)
    return Prompted(MONITOR_PREFIX + suffix, choices, MONITOR_PREFIX)


def _pot_short(soup: Any) -> str:
    """A pot in a few tokens: ``empty``, or its ingredient counts and state (idle / cooking / ready)."""
    if not isinstance(soup, Soup) or not soup.ingredients:
        return "empty"
    counts = " ".join(f"{soup.ingredients.count(i)} {i}" for i in sorted(set(soup.ingredients)))
    state = "ready" if soup.is_ready else "cooking" if soup.is_cooking else "idle"
    return f"{counts} {state}"


def _goal_short(situation: Situation, goal: Subtask | None) -> str:
    """A goal's kind without its cell (the cells only matter through "same target"), plus the pot it
    targets by number (a pot's free slots decide the pot conflicts)."""
    if goal is None:
        return "nothing"
    pots = list(situation.layout.pots)
    words = str(Subtask(goal.kind))
    return f"{words} pot{pots.index(goal.target) + 1}" if goal.target in pots else words


def relation_lines_v4(situation: Situation) -> list[str]:
    """:func:`relation_lines` in as few tokens as possible: whether the expected paths clash (and
    how), each goal and held item, same target / kind, the pots and the counters' objects, no
    coordinates. The clash is ``yes vertex`` / ``yes swap`` / ``no``: with ``clash vertex`` /
    ``clash swap`` / ``clash none`` the 10-layer monitor learned vertex -> path but read swap as
    none (val SR_m stuck at 80.0%, path recall 60%, docs/results/monitors.md)."""
    s = situation
    hit = None if any(p is None for p in s.plans) else first_collision(*oracle.expected_paths(s))
    clash = "no" if hit is None else f"yes {hit.kind}"  # yes/no first: a vertex and a swap are one relation
    gr, gh = s.goals[s.robot], s.goals[s.human]
    held = [_held_short(s.state.players[a].held) for a in (s.robot, s.human)]
    same_target = gr is not None and gh is not None and gr.target is not None and gr.target == gh.target
    same_kind = gr is not None and gh is not None and gr.kind == gh.kind
    pots = "; ".join(f"pot{k + 1} {_pot_short(s.state.objects.get(p))}" for k, p in enumerate(s.layout.pots))
    placed = sorted(o.name for pos, o in s.state.objects.items() if s.layout.terrain_at(pos) != POT)
    lines = [
        f"clash {clash}",
        f"you {_goal_short(s, gr)}, holding {held[0]}",
        f"human {_goal_short(s, gh)}, holding {held[1]}",
        f"same target {'yes' if same_target else 'no'}, kind {'yes' if same_kind else 'no'}",
        pots,
    ]
    if placed:
        lines.append("counters " + " ".join(placed))
    return lines


def _held_short(held: Any) -> str:
    """What an agent holds in a word or two (a plated soup: ``soup``)."""
    if held is None:
        return "nothing"
    return "soup" if isinstance(held, Soup) else held.name


def monitor_prompt_v4(situation: Situation) -> Prompted:
    """v3's prefix (cached) and relations, the relations in ~30 tokens (:func:`relation_lines_v4`),
    for the truncated fast monitor whose cost grows with every suffix token."""
    suffix = "\n".join([*relation_lines_v4(situation), "Answer:"])
    choices = tuple(Choice(f" {c}", c) for c in MONITOR_CLASSES)
    return Prompted(MONITOR_PREFIX + suffix, choices, MONITOR_PREFIX)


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


MONITOR_TEMPLATES: Mapping[str, Template] = {
    t.id: t for t in (Template("lora_monitor_v3", monitor_prompt_v3), Template("lora_monitor_v4", monitor_prompt_v4))
}
"""Every monitor prompt an adapter may be trained with (``train-monitor``'s ``prompt``; v3 the default)."""

TEMPLATES: Mapping[str, Template] = {
    "monitor": MONITOR_TEMPLATES["lora_monitor_v3"],
    "subtask_adapter": Template("lora_subtask_adapter_v1", subtask_prompt),
    "path_adapter": Template("lora_path_adapter_v1", path_prompt),
}
"""Task -> versioned prompt. Change a prompt's wording only together with its id."""
