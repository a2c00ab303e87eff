"""The curated frame sets under ``scenarios/`` (committed; ``overcooked-pz scenarios curate``
rebuilds them).

``path_adaptation/``: 21 frames (ids 0-20) with the paper's mix of 4 other-adapt, 4 self-adapt and
13 both-ok path conflicts; ``subtask_adaptation/``: 20 subtask conflicts (7 other-adapt, 7
self-adapt, 6 both-ok; frame 0 other-adapt, 2 self-adapt, 3 both-ok as in the paper). Every frame
is a seeded draw of the generator's sampler on a low-fluency benchmark layout, searched until the
oracle gives the wanted type (and, where possible, the wanted goal kind) and the frame is well
posed; ``expected`` is the oracle's label, copied in for readers. Deterministic: rebuilding gives
the same files while the sampler and the oracle are unchanged.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterator
from pathlib import Path

from overcooked_pz.adaptation.frame import Situation, describe_goals, load_frame, make_frame, save_frame
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.sets.generate import sample_situation
from overcooked_pz.errors import UserError
from overcooked_pz.layout import load_layout

OT, SE, BO = "other", "self", "both"
PATH_TYPES = (OT, SE, BO, BO, BO, OT, SE, BO, BO, BO, OT, SE, BO, BO, BO, OT, SE, BO, BO, BO, BO)
SUBTASK_TYPES = (OT, OT, SE, BO, OT, SE, BO, OT, SE, BO, OT, SE, BO, OT, SE, BO, OT, SE, BO, SE)
PATH_LAYOUTS = (
    "monta_17",
    "monta_18",
    "monta_19",
    "monta_21",
    "monta_23",
    "monta_24",
    "monta_26",
    "monta_27",
    "monta_20",
    "monta_25",
)
SUBTASK_LAYOUTS = (
    "monta_17",
    "monta_18",
    "monta_19",
    "monta_20",
    "monta_21",
    "monta_23",
    "monta_24",
    "monta_25",
    "monta_26",
    "monta_27",
)
SUBTASK_KINDS = (
    "pickup_onion",
    "pickup_dish",
    "pickup_tomato",
    "drop_item",
    "serve_soup",
    "pickup_item",
    "pot_ingredient",
)
PAPER_SUBTASK_PAIRS = {
    0: ("pickup_onion", "pot_ingredient"),
    1: ("pickup_onion", "pickup_onion"),
    2: ("pickup_tomato", "pickup_onion"),
    3: ("pickup_dish", "pickup_dish"),
    4: ("pot_ingredient", "pickup_onion"),
    5: ("pickup_onion", "pickup_tomato"),
}
"""Goal pairs (robot, human) of the paper's subtask frames, preferred where the rules give them
the wanted type (its frame 3, "pickup dish vs pickup onion", is no resource conflict here)."""
PLAIN_PATH_KINDS = frozenset(
    {"pickup_onion", "pickup_tomato", "pickup_dish", "pot_ingredient", "serve_soup", "deliver_soup", "start_cooking"}
)
TRIES = 40_000
STRICT = 15_000
"""Attempts that must also match the preferred goal kinds before the preference is dropped."""


def _search(
    set_name: str, slot: int, want: str, layouts: tuple[str, ...], accept: Callable[[Situation], bool]
) -> tuple[Situation, oracle.Label]:
    for attempt in range(TRIES):
        layout = load_layout(layouts[(slot + attempt) % len(layouts)])
        situation = sample_situation(layout, random.Random(f"curated:{set_name}:{slot}:{attempt}"))
        if situation is None:
            continue
        kind = oracle.assess(situation)
        if kind is None or not want.startswith(kind):
            continue
        if attempt < STRICT and not accept(situation):
            continue
        label = oracle.label(situation)
        if label.type == want and not oracle.ill_posed(situation):
            return situation, label
    raise UserError(f"{set_name} slot {slot}: no {want} frame in {TRIES} attempts (did the sampler or oracle change?)")


FRAME_IDS = frozenset(
    [f"path_{k:02d}" for k in range(len(PATH_TYPES))] + [f"subtask_{k:02d}" for k in range(len(SUBTASK_TYPES))]
)
"""Every curated frame's id (what ``--only`` accepts)."""


def build(root: Path, only: frozenset[str] = frozenset()) -> Iterator[str]:
    """Search and write the frames (all, or those of ``only``), yielding one line per frame written."""
    unknown = sorted(only - FRAME_IDS)
    if unknown:
        raise UserError(f"--only: no curated frame {unknown[0]!r} (ids path_00-path_20, subtask_00-subtask_19)")
    for k, who in enumerate(PATH_TYPES):
        if only and f"path_{k:02d}" not in only:
            continue

        def plain(s: Situation) -> bool:
            return all(g.kind in PLAIN_PATH_KINDS for g in s.goals)

        situation, label = _search("path", k, f"path_{who}", PATH_LAYOUTS, plain)
        yield _write(root / "path_adaptation", f"path_{k:02d}", situation, label)
    for k, who in enumerate(SUBTASK_TYPES):
        if only and f"subtask_{k:02d}" not in only:
            continue
        preferred = PAPER_SUBTASK_PAIRS.get(k, (SUBTASK_KINDS[k % len(SUBTASK_KINDS)], None))

        def kinded(s: Situation, preferred: tuple[str, str | None] = preferred) -> bool:
            robot, human = preferred
            return s.goals[s.robot].kind == robot and human in (None, s.goals[1 - s.robot].kind)

        situation, label = _search("subtask", k, f"subtask_{who}", SUBTASK_LAYOUTS, kinded)
        yield _write(root / "subtask_adaptation", f"subtask_{k:02d}", situation, label)


def _write(folder: Path, frame_id: str, situation: Situation, label: oracle.Label) -> str:
    description = f"{describe_goals(situation.goals, situation.robot)} ({situation.layout.name})"
    frame = make_frame(
        frame_id, situation.layout, situation.state, situation.goals, situation.robot, description, label.summary()
    )
    path = save_frame(frame, folder / f"{frame_id}.yaml")
    return f"{path}: {label.type:<14} {description}: {label.instruction}"


def relabel(root: Path) -> Iterator[str]:
    """Rewrite each curated frame's ``expected`` (and description) from the current oracle,
    yielding a line per frame whose type changed."""
    for folder in ("path_adaptation", "subtask_adaptation"):
        for path in sorted((root / folder).glob("*.yaml")):
            frame = load_frame(path)
            label = oracle.label(frame.situation)
            if dict(frame.expected or {}) != label.summary():
                yield f"{path}: {(frame.expected or {}).get('type')} -> {label.type}"
            s = frame.situation
            _write(root / folder, frame.id, Situation(s.layout, s.state, s.goals, s.robot), label)
