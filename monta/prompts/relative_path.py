"""The kitchen-relative free-text path prompts (``free_path_adapter_v4``/``_v5``): nothing to memorise per kitchen.

v1-v3 show the whole kitchen in absolute coordinates and ask for an absolute cell (``" human 3,2"``),
so a model tuned on a few kitchens learns which cells *those* kitchens' answers use, not how to read a
collision (docs/results/free_text_adapters.md). v4 shows and asks only what is the same in every
kitchen: each agent's neighbourhood as a small map centred on it (floor, counters, the other agent
and both paths up to the clash), each agent's moves as words, and an answer written as a move from
the agent's own cell (``" human 1 left 1 up"``, ``" you stay"``). The instruction is one static
prefix for every kitchen (cached once by the scorer, in training too).

The encoding is exact: every cell an agent can walk to is one offset from its cell, and back
(:func:`offset_text` / :func:`cell_of`), so the answers are the same ``(side, cell)`` set as v1-v3
(:func:`~monta.prompts.free_text.path_answers`), the oracle's label is one of them and SR_pa judges
the cell the offset names.

v5 (:func:`path_prompt_v5`) puts first what decides the answer, as the tuned v4 adapter never learned
to read it off the maps (a one-answer constant beat it): per agent its nearest waiting cell that clears
the partner, written as the answer would be, and the extra steps giving way there costs it.
"""

from __future__ import annotations

from collections.abc import Sequence

from monta.prompts.cell_answer import CellAnswer
from monta.prompts.choice import Choice, Prompted
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.constants import Pos
from overcooked_pz.planning import AdaptationPlan, adaptation_plans, arrival, distances, first_collision
from overcooked_pz.planning.collisions import Collision, cell_at
from overcooked_pz.tasks import region

RADIUS = 2
"""Each map shows the cells up to this many steps away in x and y (a 5x5 map)."""
PATH_PREFIX_V4 = (
    "Overcooked. You are the robot, the other player is the human. Your paths collide: one of you steps aside "
    "to a cell, waits for the other to pass, then goes on, in the fewest team steps. Each map is centred on "
    "one player (@): . floor, X counter, R or H the other player, r your path, h the human's path, "
    "b both paths. Write who and the move from their own cell to the waiting cell, like: human 1 left 1 up, "
    "or: you stay\n"
)
MOVES = {(1, 0): "right", (-1, 0): "left", (0, 1): "down", (0, -1): "up", (0, 0): "stay"}


def offset_text(offset: tuple[int, int]) -> str:
    """``(dx, dy)`` as words: ``"2 right 1 up"``, ``"stay"`` (y grows downwards, as the grid rows)."""
    dx, dy = offset
    parts = []
    if dx:
        parts.append(f"{abs(dx)} {'right' if dx > 0 else 'left'}")
    if dy:
        parts.append(f"{abs(dy)} {'down' if dy > 0 else 'up'}")
    return " ".join(parts) or "stay"


def parse_offset(text: str) -> tuple[int, int] | None:
    """The offset :func:`offset_text` wrote (None: not one of its phrases)."""
    words = text.split()
    if words == ["stay"]:
        return (0, 0)
    if not words or len(words) % 2 or len(words) > 4:
        return None
    dx = dy = 0
    for count, way in zip(words[::2], words[1::2]):
        if not count.isdigit() or int(count) == 0:
            return None
        n = int(count)
        if way in ("left", "right") and not dx:
            dx = n if way == "right" else -n
        elif way in ("up", "down") and not dy and (len(words) == 2 or dx):
            dy = n if way == "down" else -n
        else:
            return None
    return (dx, dy)


def cell_of(origin: Pos, offset: tuple[int, int]) -> Pos:
    """The cell ``offset`` away from ``origin`` (the inverse of taking ``cell - origin``)."""
    return (origin[0] + offset[0], origin[1] + offset[1])


def path_answers_v4(situation: Situation) -> list[Choice]:
    """Every well-formed answer, as a move from the adapting agent's own cell: the same ``(side,
    cell)`` values, in the same order, as :func:`~monta.prompts.free_text.path_answers`."""
    s = situation
    out = []
    for side, agent in (("robot", s.robot), ("human", s.human)):
        origin = s.state.players[agent].position
        for cell in sorted(region(s.layout, origin)):
            who = "you" if side == "robot" else "human"
            text = offset_text((cell[0] - origin[0], cell[1] - origin[1]))
            out.append(Choice(f" {who} {text}", CellAnswer(side, cell)))
    return out


def moves_text(path: Sequence[Pos], upto: int) -> str:
    """The steps of a timed path up to ``upto`` as words (``right right stay up``)."""
    steps = []
    for t in range(1, upto + 1):
        a, b = cell_at(path, t - 1), cell_at(path, t)
        steps.append(MOVES.get((b[0] - a[0], b[1] - a[1]), "jump"))
    return " ".join(steps) or "stay"


def local_map(situation: Situation, agent: int, upto: int) -> list[str]:
    """The map centred on ``agent``: floor and counters, the other agent, both paths up to ``upto``."""
    s = situation
    layout = s.layout
    me = s.state.players[agent].position
    other = s.state.players[1 - agent].position
    marks: dict[Pos, str] = {}
    for who, letter in ((s.robot, "r"), (s.human, "h")):
        for t in range(1, upto + 1):
            cell = cell_at(s.paths[who], t)
            marks[cell] = "b" if marks.get(cell, letter) != letter else letter
    rows = []
    for dy in range(-RADIUS, RADIUS + 1):
        row = []
        for dx in range(-RADIUS, RADIUS + 1):
            cell = (me[0] + dx, me[1] + dy)
            if cell == me:
                row.append("@")
            elif cell == other:
                row.append("R" if 1 - agent == s.robot else "H")
            elif cell in layout.floor:
                row.append(marks.get(cell, "."))
            else:
                row.append("X")
        rows.append("".join(row))
    return rows


def clash_line(hit: Collision | None) -> str:
    """The paths' first collision as the path prompts' first line (v4-v6)."""
    return "Collision." if hit is None else f"Collision at step {hit.time}: {hit.kind}."


def path_prompt_v4(situation: Situation) -> Prompted:
    """The kitchen-relative prompt: the clash, then per agent its moves and its map, then ``Answer:``."""
    s = situation
    hit = first_collision(*s.paths)
    t = 1 if hit is None else hit.time
    upto = t + 1
    lines = [clash_line(hit)]
    for agent, who in ((s.robot, "You"), (s.human, "Human")):
        lines.append(f"{who} moves: {moves_text(s.paths[agent], upto)}")
        lines += local_map(s, agent, upto)
    lines.append("Answer:")
    return Prompted(PATH_PREFIX_V4 + "\n".join(lines), tuple(path_answers_v4(s)), PATH_PREFIX_V4)


# ------------------------------------------------------------------ v5: the decisive relations first

_PATH_TASK = (
    "Overcooked. You are the robot, the other player is the human. Your paths collide: one of you steps aside "
    "to a cell, waits for the other to pass, then goes on, in the fewest team steps. For each player: what it "
    "carries, its steps to its goal, its nearest cell to wait while the other passes (a move from its own "
    "cell) and the extra steps giving way there costs it. "
)
_PATH_MAP_KEY = "Then a map centred on each player (@): . floor, X counter, R or H the other player, r your path, h the human's path, b both. "
_PATH_ANSWER = "Write who and the move to the waiting cell, like: human 1 left 1 up, or: you stay\n"
PATH_PREFIX_V5 = _PATH_TASK + _PATH_MAP_KEY + _PATH_ANSWER


def nearest_wait(situation: Situation, agent: int) -> AdaptationPlan | None:
    """The give-way plan of ``agent`` through its NEAREST temporary cell that clears the partner (fewest
    moves from its cell, then the planner's order), or None when no cell does. A relation any planner
    sees (the options protocol's "nearest" chooser per side), not the oracle's pick, which is the
    cheapest team plan over every cell and both sides."""
    s = situation
    paths = s.paths
    goals = tuple(p[-1] for p in paths)
    clear = [p for p in adaptation_plans(s.layout, paths, agent, goals=goals) if not p.collides]
    if not clear:
        return None
    reach = distances(s.layout, paths[agent][0])
    return min(clear, key=lambda p: reach[p.temp_cell])  # stable: the planner's cheapest among the nearest


def _carries(situation: Situation, agent: int) -> str:
    held = situation.state.players[agent].held
    if held is None:
        return "nothing"
    return f"{'an' if held.name[0] in 'aeiou' else 'a'} {held.name}"


def relation_lines(situation: Situation) -> list[str]:
    """Per agent, in the answer's own words: what it carries, its steps to its goal on its path, and its
    nearest waiting cell with the extra steps giving way there costs it (:func:`nearest_wait`)."""
    s = situation
    lines = []
    for agent, who, word in ((s.robot, "You", "you"), (s.human, "Human", "human")):
        own = s.paths[agent]
        steps = arrival(own, own[-1])
        head = f"{who}: carry {_carries(s, agent)}, {steps} steps to goal"
        plan = nearest_wait(s, agent)
        if plan is None:
            lines.append(f"{head}; {word} cannot let the other pass.")
            continue
        origin = s.state.players[agent].position
        move = offset_text((plan.temp_cell[0] - origin[0], plan.temp_cell[1] - origin[1]))
        extra = plan.cost - steps
        lines.append(f"{head}; nearest wait: {word} {move}, +{extra} steps for {word}.")
    return lines


def path_prompt_v5(situation: Situation) -> Prompted:
    """v4 with the decisive relations first (:func:`relation_lines`) and only the two maps after them
    (no move words): the same answers, so the same chance level."""
    s = situation
    hit = first_collision(*s.paths)
    t = 1 if hit is None else hit.time
    lines = [clash_line(hit)]
    lines += relation_lines(s)
    for agent, who in ((s.robot, "You"), (s.human, "Human")):
        lines.append(f"{who} map:")
        lines += local_map(s, agent, t + 1)
    lines.append("Answer:")
    return Prompted(PATH_PREFIX_V5 + "\n".join(lines), tuple(path_answers_v4(s)), PATH_PREFIX_V5)


# ------------------------------------------------------------------ v6: the relations alone

PATH_PREFIX_V6 = _PATH_TASK + _PATH_ANSWER
"""v5's instruction without the maps' key."""


def path_prompt_v6(situation: Situation) -> Prompted:
    """v5 without the two maps: the clash and :func:`relation_lines` only. Why: the maps are most of
    v5's suffix and of its cost per call (0.76 s on an idle core against the 0.5 s target), and the
    tuned v5 adapter stays below a reader of the relations alone; the same answers, so the same
    chance level."""
    lines = [clash_line(first_collision(*situation.paths)), *relation_lines(situation)]
    lines.append("Answer:")
    return Prompted(PATH_PREFIX_V6 + "\n".join(lines), tuple(path_answers_v4(situation)), PATH_PREFIX_V6)


__all__ = [
    "PATH_PREFIX_V4",
    "PATH_PREFIX_V5",
    "PATH_PREFIX_V6",
    "RADIUS",
    "cell_of",
    "clash_line",
    "local_map",
    "moves_text",
    "nearest_wait",
    "offset_text",
    "parse_offset",
    "path_answers_v4",
    "path_prompt_v4",
    "path_prompt_v5",
    "path_prompt_v6",
    "relation_lines",
]
