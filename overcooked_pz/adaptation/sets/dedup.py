"""Keys that say when two frames are the same question, so training never sees an evaluation frame.

Anything learned (monitor examples, adapter training sets) must be de-duplicated against every
evaluation frame, not only split by layout: the curated frames sit on training layouts too. An
*exact* duplicate has the same layout, players (cell, facing, held item), goals, robot and
objects; a *near* duplicate the same layout, player cells, held items, goals and robot, whatever
the facings, counter objects or cooking progress (the question "who adapts" is the same).
:data:`CURATED` are the shipped curated sets; the generator excludes their near keys by default.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from overcooked_pz.adaptation.frame import Situation, load_frames
from overcooked_pz.adaptation.views import situation_key

CURATED = tuple(
    p for p in (Path(__file__).resolve().parents[3] / "scenarios" / n for n in ("path_adaptation", "subtask_adaptation"))
)
"""The curated sets of the repository (used only where they exist)."""


def exact_key(situation: Situation) -> str:
    return situation_key(situation)


def near_key(situation: Situation) -> str:
    s = situation
    players = ";".join(f"{p.position}{p.held.name if p.held else '-'}" for p in s.state.players)
    return f"{s.layout.name}|{players}|{s.goals[0]}|{s.goals[1]}|{s.robot}"


def near_keys(folders: Iterable[str | Path]) -> frozenset[str]:
    """The near keys of every frame under ``folders`` (folders that do not exist are skipped)."""
    out: set[str] = set()
    for folder in folders:
        if Path(folder).exists():
            out |= {near_key(f.situation) for f in load_frames(folder)}
    return frozenset(out)


def curated_keys() -> frozenset[str]:
    return near_keys(CURATED)
