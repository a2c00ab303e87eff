"""The free-text protocol's prompts and its constrained decoding: the model writes the answer itself.

No candidate list is shown (the paper's own protocol): the model reads the kitchen and writes who
adapts and the subtask (``" human: pickup dish"``) or the temporary cell (``" human (3, 2)"``).
Decoding is *constrained*: every well-formed answer (each agent's valid subtasks, or each cell
the agent can walk to) is scored as a continuation of the prompt by the one batched option scorer
(:func:`~monta.backends.scoring.score_option_trees`, through ``score_options``), and the likeliest
is the answer, so the output is always well-formed and greedy decoding's " 1" never happens. The
answers are the same for training (:mod:`monta.training.adapter_data`) and inference
(:class:`monta.adapters.LLMSubtaskAdapter` / :class:`~monta.adapters.LLMPathAdapter`).

The prompts are short (an untuned 135M model gets nothing from a long preamble, and every token
costs latency on a CPU) and open with a fixed instruction, :data:`SUBTASK_PREFIX` /
:data:`PATH_PREFIX`, which the local backend keeps KV-cached between calls. Versioned: change the
wording only together with :data:`TEMPLATE_IDS`.

Version 2 (``free_subtask_adapter_v2`` / ``free_path_adapter_v2``, template files in
:mod:`monta.prompts`) is the shorter prompt of the latency work: after the instruction comes the
kitchen without agents (the same every call in one kitchen, so the backend's kept KV cache covers
it too), then the decisive relations first (the conflict or the collision), the agents, and only
what changes: the pots and counters, or both paths in the steps just before the collision. v1 stays the default
(the measured results and the tuned adapters use it); :func:`free_prompt` takes the id.

Version 3 (path only, ``free_path_adapter_v3``, built here) is the latency prompt: the instruction and
the kitchen as the cached prefix, then only the clash and both agents' cells near it, and answers
written ``" you 3,2"`` (their last token is never fed), ~110 new tokens a call against ~190 for v2
(docs/adapter-latency.md). The same answer cells as v1 and v2.

Version 3 of the subtask prompt (``free_subtask_adapter_v3``) follows the same pattern: the
instruction, the kitchen and its fixed cells (pots, dispensers, serving) as the cached prefix, then
the decisive relations first (why the goals conflict, each agent's goal and how many actions away
it is), then the pots and counters; answers written ``" you: pickup tomato 3,6"`` (the same
(side, subtask) answers as v1 and v2, about half their tokens).

Version 4 of the subtask prompt (``free_subtask_adapter_v4``) is v3 in fewer tokens a call: the same
cached prefix (its instruction says what each agent line holds), the same relations in the same order
and the same answers, with the filler words dropped (about 20 fewer tokens a call than v3).

Version 4 (path only, ``free_path_adapter_v4``, :mod:`monta.prompts.relative_path`) is kitchen-relative:
maps centred on each agent and answers written as a move from the agent's cell (``" human 1 left"``),
so a tuned model cannot learn the training kitchens' absolute cells. The same answer cells again.

Version 5 (path only, ``free_path_adapter_v5``, same module) is v4 with the decisive relations first:
per agent what it carries, its steps to its goal, and its nearest waiting cell that clears the partner
(written as the answer would be) with the extra steps it costs, read off the planner; then the maps.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable

from monta.prompts import load_template
from monta.prompts.cell_answer import CellAnswer
from monta.prompts.choice import Choice, Prompted, cell_at, step_lines
from monta.prompts.relative_path import path_prompt_v4, path_prompt_v5, path_prompt_v6
from overcooked_pz.adaptation import views
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.constants import FLOOR, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.planning import first_collision
from overcooked_pz.render.ansi import pot_text
from overcooked_pz.tasks import Conflict, Subtask, interact_cost, region, subtasks_conflict

TEMPLATE_IDS = {"subtask_adapter": "free_subtask_adapter_v1", "path_adapter": "free_path_adapter_v1"}
"""Each task's default free-text prompt (v1, built in code here)."""
SUBTASK_PREFIX = (
    "Overcooked. You are the robot (a), the human is (b). Your subtasks conflict: one of you changes to "
    "another subtask so the team delivers soonest. Write who and the new subtask, like: human: pickup dish\n"
)
PATH_PREFIX = (
    "Overcooked. You are the robot (a), the human is (b). Your paths collide: one of you walks to a cell, "
    "waits for the other to pass, then goes on, in the fewest team steps. Write who and the cell, like: "
    "human (3,2)\n"
)


def _who(side: str) -> str:
    return "you" if side == "robot" else "human"


def subtask_answers(situation: Situation) -> list[Choice]:
    """Every well-formed answer: each agent's valid subtasks but its current goal (drops on its
    nearest counters only, as :func:`~overcooked_pz.adaptation.views.agent_subtasks` keeps them)."""
    s = situation
    out = []
    for side, agent in (("robot", s.robot), ("human", s.human)):
        for goal in views.agent_subtasks(s, agent):
            if goal != s.goals[agent]:
                out.append(Choice(f" {_who(side)}: {goal}", (side, goal)))
    return out


def path_answers(situation: Situation) -> list[Choice]:
    """Every well-formed answer: each agent and each floor cell it can walk to (its own included)."""
    s = situation
    out = []
    for side, agent in (("robot", s.robot), ("human", s.human)):
        for cell in sorted(region(s.layout, s.state.players[agent].position)):
            out.append(Choice(f" {_who(side)} {_pos(cell)}", CellAnswer(side, cell)))
    return out


def _agents(situation: Situation) -> list[str]:
    s = situation
    lines = []
    for agent, who in ((s.robot, "You (a)"), (s.human, "Human (b)")):
        p = s.state.players[agent]
        held = p.held.name if p.held else "nothing"
        lines.append(f"{who} at {_pos(p.position)} holding {held}, goal: {s.goals[agent]}.")
    return lines


def subtask_prompt(situation: Situation) -> Prompted:
    s = situation
    conflict = subtasks_conflict(s.layout, s.state, s.goals[0], s.goals[1])
    lines = [
        *views.grid_lines(s),
        *_agents(s),
        *views.item_lines(s),
        f"Conflict: {conflict.reason if conflict else 'the goals may conflict'}.",
        "Answer:",
    ]
    return Prompted(SUBTASK_PREFIX + "\n".join(lines), tuple(subtask_answers(s)))


def path_prompt(situation: Situation) -> Prompted:
    s = situation
    hit = first_collision(*s.paths)
    where = "" if hit is None else f" at step {hit.time} ({hit.kind} at {_pos(hit.cells[0])}/{_pos(hit.cells[1])})"
    lines = [
        *views.grid_lines(s),
        *_agents(s),
        "Paths, step: you, human",
        *step_lines(s),
        f"Collision{where}.",
        "Answer:",
    ]
    return Prompted(PATH_PREFIX + "\n".join(lines), tuple(path_answers(s)))


def _pos(cell: Pos) -> str:
    return f"({cell[0]},{cell[1]})"


NEAR_STEPS = 3
"""v2 shows both paths from this many steps before the collision to the collision step."""


def kitchen_lines(situation: Situation) -> list[str]:
    """The grid of :func:`~overcooked_pz.adaptation.views.grid_lines` without agents or targets: the
    same in every call on one kitchen (a prefix the backend keeps cached)."""
    layout = situation.layout
    width = len(str(layout.height - 1))
    lines = [f"{'x':>{width + 2}} " + "".join(str(x % 10) for x in range(layout.width))]
    for y, row in enumerate(layout.terrain):
        lines.append(f"y={y:<{width}} " + "".join("." if c == FLOOR else "X" for c in row))
    return lines


def _render_v2(name: str, static: dict[str, str], moment: dict[str, str]) -> tuple[str, str]:
    """(prompt, its static prefix): the template filled, and the part before the first moment field."""
    template = load_template(name, 2)
    prompt = template.render(**static, **moment)
    first = min(template.text.index("{" + field + "}") for field in moment)
    return prompt, template.text[:first].format(**static)


def subtask_prompt_v2(situation: Situation) -> Prompted:
    s = situation
    conflict = subtasks_conflict(s.layout, s.state, s.goals[0], s.goals[1])
    *items, fixtures = views.item_lines(s)  # the last line: dispensers and serving (fixed per kitchen)
    prompt, prefix = _render_v2(
        "free_subtask_adapter",
        {"kitchen": "\n".join(kitchen_lines(s)), "fixtures": fixtures},
        {
            "conflict": conflict.reason if conflict else "the goals may conflict",
            "agents": "\n".join(_agents(s)),
            "items": "\n".join(items),
        },
    )
    return Prompted(prompt, tuple(subtask_answers(s)), prefix)


def path_prompt_v2(situation: Situation) -> Prompted:
    s = situation
    hit = first_collision(*s.paths)
    where = "" if hit is None else f" at step {hit.time} ({hit.kind} at {_pos(hit.cells[0])}/{_pos(hit.cells[1])})"
    steps = step_lines(s)
    prompt, prefix = _render_v2(
        "free_path_adapter",
        {"kitchen": "\n".join(kitchen_lines(s))},
        {
            "where": where,
            "agents": "\n".join(_agents(s)),
            "steps": "\n".join(steps if hit is None else steps[max(0, hit.time - NEAR_STEPS) : hit.time + 1]),
        },
    )
    return Prompted(prompt, tuple(path_answers(s)), prefix)


PATH_PREFIX_V3 = (
    "Overcooked. You are the robot, the other player is the human. Your paths collide: one of you steps aside "
    "to a cell, waits for the other to pass, then goes on, in the fewest team steps. Cells are x,y. Write who "
    "and the cell, like: human 3,2\n"
)


def path_answers_v3(situation: Situation) -> list[Choice]:
    """:func:`path_answers` written ``" you 3,2"``: no closing bracket, so an answer's last token is
    its y digit and the scorer never feeds it (half the answer tokens of v1/v2 per call)."""
    return [
        Choice(f" {_who(c.value.adapting)} {c.value.temp_cell[0]},{c.value.temp_cell[1]}", c.value)
        for c in path_answers(situation)
    ]


def _cells(path: tuple[Pos, ...], lo: int, hi: int) -> str:
    return " ".join(f"{x},{y}" for x, y in (cell_at(path, t) for t in range(lo, hi + 1)))


def path_prompt_v3(situation: Situation) -> Prompted:
    """The latency prompt: the instruction and the kitchen (a per-kitchen prefix the backend keeps
    cached), then only the decisive relations: where and when the paths clash and each agent's cells
    from :data:`NEAR_STEPS` steps before the clash to one after (about 60 new tokens a call)."""
    s = situation
    hit = first_collision(*s.paths)
    t = 1 if hit is None else hit.time
    lo, hi = max(1, t - NEAR_STEPS), t + 1
    clash = (
        "Collision."
        if hit is None
        else f"Collision at step {t}: {hit.kind} at {_xy(hit.cells[0])}/{_xy(hit.cells[1])}."
    )
    prefix = PATH_PREFIX_V3 + "Kitchen (. floor, X counter):\n" + "\n".join(kitchen_lines(s)) + "\n"
    lines = [clash]
    for agent, who in ((s.robot, "You"), (s.human, "Human")):
        lines.append(
            f"{who} at {_xy(s.state.players[agent].position)}, steps {lo}-{hi}: {_cells(s.paths[agent], lo, hi)}"
        )
    lines.append("Answer:")
    return Prompted(prefix + "\n".join(lines), tuple(path_answers_v3(s)), prefix)


def _xy(cell: Pos) -> str:
    return f"{cell[0]},{cell[1]}"


SUBTASK_PREFIX_V3 = (
    "Overcooked. You are the robot, the other player is the human. Your subtasks conflict: one of you changes "
    "to another subtask so the team delivers soonest. Cells are x,y. Write who and the new subtask, like: "
    "human: pickup dish 3,6\n"
)


def _goal_v3(goal: Subtask) -> str:
    """A subtask as v3 writes it: the bare phrase and the cell as ``x,y`` (``pickup onion 6,3``)."""
    bare = str(Subtask(goal.kind))
    return bare if goal.target is None else f"{bare} {_xy(goal.target)}"


def subtask_answers_v3(situation: Situation) -> list[Choice]:
    """:func:`subtask_answers` written ``" you: pickup tomato 3,6"``: the bare phrase and the cell
    without brackets or ``from``/``at`` words (about half the tokens of v1/v2; the last token, the y
    digit, is never fed to the model)."""
    return [Choice(f" {_who(c.value[0])}: {_goal_v3(c.value[1])}", c.value) for c in subtask_answers(situation)]


def _fixtures_v3(situation: Situation) -> str:
    """The kitchen's fixed cells: pots, dispensers and serving (the same every call in one kitchen)."""
    layout = situation.layout
    parts = [f"pots {' '.join(_xy(p) for p in layout.pots)}"] if layout.pots else []
    for symbol, name in (("O", "onions"), ("T", "tomatoes"), ("D", "dishes"), ("S", "serving")):
        cells = layout.locations(symbol)
        if cells:
            parts.append(f"{name} {' '.join(_xy(c) for c in cells)}")
    return "Fixed: " + "; ".join(parts) + "."


def _agent_v3(situation: Situation, agent: int, who: str) -> str:
    """One agent, what it holds, its goal and how many actions away the goal is (the planner's BFS):
    who is nearer the contested step is what decides who should change."""
    cell, held, goal, steps = _agent_facts(situation, agent)
    return f"{who} {cell} holds {held}, goal {goal}, {steps if steps == 'unreachable' else steps + ' steps'}."


def _agent_facts(situation: Situation, agent: int) -> tuple[str, str, str, str]:
    """An agent's cell, what it holds, its goal and the planner's steps to it (or ``unreachable``),
    as the v3 and v4 agent lines write them."""
    s = situation
    player = s.state.players[agent]
    goal = s.goals[agent]
    steps = math.inf if goal.target is None else interact_cost(s.layout, player, goal.target)
    held = player.held.name if player.held else "nothing"
    return _xy(player.position), held, _goal_v3(goal), "unreachable" if steps == math.inf else f"{steps:g}"


def _kitchen_v3(situation: Situation) -> str:
    """The kitchen grid and its fixed cells: the per-kitchen part of the v3/v4 subtask prompts' cached prefix."""
    return (
        "Kitchen (. floor, X counter):\n" + "\n".join(kitchen_lines(situation)) + "\n" + _fixtures_v3(situation) + "\n"
    )


def subtask_prompt_v3(situation: Situation) -> Prompted:
    """The subtask adapter's latency prompt: the instruction, the kitchen and its fixed cells (a
    per-kitchen prefix the backend keeps cached), then the decisive relations first: why the goals
    conflict, each agent's goal and its distance, and only then the pots and counters."""
    return _subtask_prompt(
        situation,
        SUBTASK_PREFIX_V3,
        lambda c: c.reason if c else "the goals may conflict",
        _agent_v3,
        pot_text,
        "{name} on {cell}",
    )


def _subtask_prompt(
    situation: Situation,
    instruction: str,
    reason: Callable[[Conflict | None], str],
    agent: Callable[[Situation, int, str], str],
    pot: Callable[[object], str],
    placed: str,
) -> Prompted:
    """The one layout of the subtask prompts v3 and v4 (they differ only in how each line is worded):
    the cached prefix (instruction and kitchen), then the conflict, the two agents, the pots and the
    placed items, and v3's answers."""
    s = situation
    conflict = subtasks_conflict(s.layout, s.state, s.goals[0], s.goals[1])
    prefix = instruction + _kitchen_v3(s)
    pots = [f"pot {_xy(p)} {pot(s.state.objects.get(p))}" for p in s.layout.pots]
    items = sorted((pos, o) for pos, o in s.state.objects.items() if pos not in s.layout.pots)
    lines = [
        f"Conflict: {reason(conflict)}.",
        agent(s, s.robot, "You"),
        agent(s, s.human, "Human"),
        "; ".join(pots + [placed.format(name=o.name, cell=_xy(pos)) for pos, o in items]) + "."
        if pots or items
        else "No pots.",
        "Answer:",
    ]
    return Prompted(prefix + "\n".join(lines), tuple(subtask_answers_v3(s)), prefix)


_SHORT_REASONS_V4 = {"two_dishes": "one more dish is enough", "one_slot_left": "the pots take one of the two, not both"}
"""v4's conflict line for the two long reasons (the others are v3's with their cells written ``x,y``)."""


def _reason_v4(conflict: Conflict | None) -> str:
    """The conflict in fewer tokens than v3: a short phrase for the long reasons, cells as ``x,y``."""
    if conflict is None:
        return "the goals may conflict"
    short = _SHORT_REASONS_V4.get(conflict.kind)
    return short or re.sub(r"\((\d+), (\d+)\)", r"\1,\2", conflict.reason)


def _agent_v4(situation: Situation, agent: int, who: str) -> str:
    """v3's agent line without its filler words: ``You 3,4 onion, pot ingredient 1,0, 12.`` (the last
    number: the planner's steps to the goal, as v3's ``12 steps``)."""
    cell, held, goal, steps = _agent_facts(situation, agent)
    return f"{who} {cell} {held}, {goal}, {steps}."


def _pot_v4(soup: object) -> str:
    """A pot in few tokens: ``empty``, ``2 onion 1 tomato idle``, ``3 onion cooking 13`` or ``... ready``."""
    text = pot_text(soup)  # "onion+onion cooking 7 left" / "... idle" / "... ready" / "empty"
    if text == "empty":
        return text
    contents, state = text.split(" ", 1)
    names = contents.split("+")
    counted = " ".join(f"{names.count(n)} {n}" for n in dict.fromkeys(names))
    return f"{counted} {state.removesuffix(' left')}"


def subtask_prompt_v4(situation: Situation) -> Prompted:
    """v3 in fewer tokens a call (docs/adapter-latency.md): the same cached prefix and the same
    answers, then the same relations in the same order with the filler words dropped (the conflict
    shortened, ``holds``/``goal``/``steps`` gone, a pot's ingredients counted). Why: a call's cost on
    a CPU is about proportional to the tokens after the cached prefix."""
    return _subtask_prompt(situation, SUBTASK_PREFIX_V4, _reason_v4, _agent_v4, _pot_v4, "{name} {cell}")


SUBTASK_PREFIX_V4 = (
    "Overcooked. You are the robot, the other player is the human. Your subtasks conflict: one of you changes "
    "to another subtask so the team delivers soonest. Cells are x,y. Each player: its cell, what it holds, its "
    "goal and the steps to it. Write who and the new subtask, like: human: pickup dish 3,6\n"
)


PROMPTS = {"subtask_adapter": subtask_prompt, "path_adapter": path_prompt}
"""The v1 builders (training's :func:`~monta.training.adapter_data.template_for` uses these)."""
VERSIONS: dict[str, Callable[[Situation], Prompted]] = {
    "free_subtask_adapter_v1": subtask_prompt,
    "free_path_adapter_v1": path_prompt,
    "free_subtask_adapter_v2": subtask_prompt_v2,
    "free_path_adapter_v2": path_prompt_v2,
    "free_path_adapter_v3": path_prompt_v3,
    "free_subtask_adapter_v3": subtask_prompt_v3,
    "free_subtask_adapter_v4": subtask_prompt_v4,
    "free_path_adapter_v4": path_prompt_v4,
    "free_path_adapter_v5": path_prompt_v5,
    "free_path_adapter_v6": path_prompt_v6,
}
"""Every free-text prompt by id."""


def free_prompt(task: str, situation: Situation, prompt_id: str | None = None) -> Prompted:
    """The free-text prompt of an adapter task (``prompt_id``: a :data:`VERSIONS` id, default
    :data:`TEMPLATE_IDS`) and its well-formed answers."""
    if prompt_id is None:
        return PROMPTS[task](situation)
    return VERSIONS[check_prompt_id(task, prompt_id)](situation)


def check_prompt_id(task: str, prompt_id: str) -> str:
    """``prompt_id`` if it is a free-text prompt of ``task``, else a UserError naming it."""
    ok = [k for k in VERSIONS if k.startswith(f"free_{task}_v")]
    if prompt_id not in ok:
        raise UserError(f"{task}.prompt: free-text prompts are {', '.join(ok)}, got {prompt_id!r}")
    return prompt_id


__all__ = [
    "CellAnswer",
    "PATH_PREFIX",
    "SUBTASK_PREFIX",
    "TEMPLATE_IDS",
    "VERSIONS",
    "check_prompt_id",
    "free_prompt",
    "kitchen_lines",
    "path_answers",
    "path_prompt",
    "path_prompt_v3",
    "subtask_answers",
    "subtask_answers_v3",
    "subtask_prompt",
    "subtask_prompt_v3",
    "subtask_prompt_v4",
]
