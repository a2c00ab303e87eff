"""Real conflict moments: the ticks of the 2019 human games (:mod:`overcooked_pz.human_data`) where
a person's move is blocked by the partner, or both people stall, as benchmark frames.

Two kinds of moment, each kept at its onset (the first tick of a run of such ticks):

* **blocked**: a person chose a move onto a floor cell and did not move (on floor only the
  partner blocks a move: both aimed at one cell, swapped, or walked into the partner);
* **stall**: over ``stall_ticks`` ticks neither person got anywhere (each within two cells with
  the same held item, no pot changed: :func:`~overcooked_pz.adaptation.sets.harvest.stalled`), once
  both have left their start cells (the first seconds of a game are reaction time, not a stall).

Each person's goal is the subtask they completed next in the recording (hindsight: the next
pickup, potting, serving, delivery or drop within ``lookahead`` ticks, at the cell they faced),
else the greedy subtask (what MonTA would infer live); a moment with neither is skipped. The
blocked person sits in the robot's seat (a stall: player 0). Moments are de-duplicated (exact,
mirror, near; and against the curated frames) by the live harvest's
:class:`~overcooked_pz.adaptation.sets.harvest.Deduplicator`, labelled by the planning oracle, and
written as one folder whose ``manifest.json`` says ``kind: human``: ``evaluate-modules`` reports
such a set apart from the synthetic and the live ones. Nothing should ever train on it.
"""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

from overcooked_pz.adaptation.frame import Situation, make_frame
from overcooked_pz.adaptation.sets.dedup import curated_keys
from overcooked_pz.adaptation.sets.harvest import Deduplicator, stalled
from overcooked_pz.adaptation.sets.harvest_config import oracle_labeller
from overcooked_pz.constants import ACTION_INTERACT, ACTION_STAY, DISH, INGREDIENTS
from overcooked_pz.human_data import HumanGame, load_games
from overcooked_pz.layout import Layout
from overcooked_pz.progress import Progress
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import Subtask, greedy_subtask
from overcooked_pz.tasks.completion import subtask_done
from overcooked_pz.tasks.reach import front
from overcooked_pz.tasks.subtasks import (
    DELIVER_SOUP,
    DROP_ITEM,
    PICKUP_ITEM,
    PICKUP_OF,
    POT_INGREDIENT,
    SERVE_SOUP,
)

KIND = "human"
"""The frame set's kind (``manifest.json``), reported apart by ``evaluate-modules``."""
STALL_TICKS = 8
LOOKAHEAD = 60
"""Ticks ahead (about 9 s of play) in which a person's next completed subtask counts as the goal."""
_DONE_KINDS = (
    SERVE_SOUP,
    DELIVER_SOUP,
    POT_INGREDIENT,
    *(PICKUP_OF[i] for i in (*INGREDIENTS, DISH)),
    PICKUP_ITEM,
    DROP_ITEM,
)
"""Subtasks a step can complete, most specific first (a counter onion is ``pickup_onion``)."""


@dataclass(frozen=True)
class HumanMoment:
    game: HumanGame
    tick: int
    kind: str
    """``blocked`` or ``stall``."""
    situation: Situation


def blocked_players(layout: Layout, before: OvercookedState, after: OvercookedState, joint: Sequence[int]) -> list[int]:
    """The players whose move onto a floor cell did not happen: only the partner blocks on floor."""
    out = []
    for i, action in enumerate(joint):
        if action >= ACTION_STAY:
            continue
        p = before.players[i]
        target = layout.action_moves[(p.position, action)]
        if target != p.position and after.players[i].position == p.position:
            out.append(i)
    return out


def completed_subtask(layout: Layout, before: OvercookedState, after: OvercookedState, agent: int) -> Subtask | None:
    """The subtask ``agent`` completed in this step (at the cell it faced), if any."""
    p0, p1 = before.players[agent], after.players[agent]
    if p0.held == p1.held and before.objects == after.objects:
        return None
    cell = front(p0)
    for kind in _DONE_KINDS:
        subtask = Subtask(kind, cell)
        if subtask_done(layout, before, after, agent, subtask):
            return subtask
    return None


def hindsight_goal(game: HumanGame, tick: int, agent: int, lookahead: int = LOOKAHEAD) -> Subtask | None:
    """What ``agent`` did next: the first subtask it completed from ``tick`` on, within ``lookahead``."""
    states, layout = game.states, game.kitchen
    for t in range(tick, min(game.ticks, tick + lookahead)):
        if game.actions[t][agent] != ACTION_INTERACT:  # only an interact completes a subtask
            continue
        done = completed_subtask(layout, states[t], states[t + 1], agent)
        if done is not None:
            return done
    return None


def _situation(game: HumanGame, tick: int, robot: int, lookahead: int) -> Situation | None:
    layout, state = game.kitchen, game.states[tick]
    goals = []
    for i in range(2):
        goal = hindsight_goal(game, tick, i, lookahead) or greedy_subtask(layout, state, i)
        if goal is None:
            return None
        goals.append(goal)
    return Situation(layout, state, (goals[0], goals[1]), robot)


def find_human_moments(
    game: HumanGame, stall_ticks: int = STALL_TICKS, lookahead: int = LOOKAHEAD
) -> Iterator[HumanMoment]:
    """The blocked-move and stall onsets of one game, in tick order."""
    layout, states = game.kitchen, game.states
    blocked_before: set[int] = set()
    stalled_before = False
    started = False  # a stall counts once both people have moved (not the start's reaction time)
    for t, joint in enumerate(game.actions):
        started = started or all(p.position != q.position for p, q in zip(states[t].players, states[0].players))
        blocked = set(blocked_players(layout, states[t], states[t + 1], joint))
        for i in sorted(blocked - blocked_before):
            situation = _situation(game, t, i, lookahead)
            if situation is not None:
                yield HumanMoment(game, t, "blocked", situation)
        blocked_before = blocked
        window = states[max(0, t - stall_ticks) : t + 1]
        now = started and len(window) > stall_ticks and stalled(layout, window)
        if now and not stalled_before:
            situation = _situation(game, t, 0, lookahead)
            if situation is not None:
                yield HumanMoment(game, t, "stall", situation)
        stalled_before = now


def harvest_human(
    games: Sequence[HumanGame] | None = None,
    stall_ticks: int = STALL_TICKS,
    lookahead: int = LOOKAHEAD,
    tolerance: int = 1,
    progress: TextIO | None = None,
) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """Frames (with the oracle's label as ``expected``) and the manifest of a human frame set, from
    ``games`` (default: every shipped game)."""
    games = list(load_games()) if games is None else list(games)
    dedup = Deduplicator(tolerance, curated_keys())
    frames: list[dict[str, Any]] = []
    found: Counter[str] = Counter()
    unlabelled = 0
    by_kind: dict[str, Counter[str]] = {"blocked": Counter(), "stall": Counter()}
    bar = Progress(len(games), progress, unit="games")
    for game in games:
        for moment in find_human_moments(game, stall_ticks, lookahead):
            found[moment.kind] += 1
            if not dedup.add(moment.situation):
                continue
            expected = oracle_labeller(moment.situation)
            if expected is None:
                unlabelled += 1
                continue
            s = moment.situation
            frame_id = f"human_{game.game_id.replace('/', '_')}_t{moment.tick:04d}_{moment.kind}_p{s.robot}"
            about = f"human {moment.kind} onset: {game.game_id} tick {moment.tick} (robot seat: player {s.robot})"
            frame = make_frame(frame_id, s.layout, s.state, s.goals, s.robot, about)
            frames.append({**frame.to_dict(), "expected": dict(expected)})
            by_kind[moment.kind][str(expected["type"])] += 1
        bar.update(1, postfix=f"{len(frames)} frames")
    bar.close()
    types = Counter(str(f["expected"]["type"]) for f in frames)
    manifest = {
        "kind": KIND,
        "source": "the 2019 human-human games (overcooked_pz.human_data; Carroll et al. 2019, MIT)",
        "games": len(games),
        "stall_ticks": stall_ticks,
        "lookahead": lookahead,
        "tolerance": tolerance,
        "labeller": "oracle",
        "moments": dict(found),
        "duplicates": dict(dedup.dropped),
        "unlabelled": unlabelled,
        "frames": len(frames),
        "types": dict(types),
        "types_by_moment": {kind: dict(c) for kind, c in by_kind.items()},
        "layouts": dict(Counter(f["layout"] for f in frames)),
    }
    return frames, manifest


def write_human_set(frames: Sequence[dict[str, Any]], manifest: dict[str, Any], out: str | Path) -> Path:
    """OUT/<frame id>.json for every frame and OUT/manifest.json (``kind: human``)."""
    root = Path(out)
    root.mkdir(parents=True, exist_ok=True)
    for old in root.glob("human_*.json"):  # a set written again replaces the old frames
        old.unlink()
    for data in frames:
        (root / f"{data['id']}.json").write_text(json.dumps(data, separators=(",", ":")))
    (root / "manifest.json").write_text(json.dumps(manifest, indent=2) + "\n")
    return root
