"""Harvested live frames: the moments of real games where a conflict or a deadlock arises.

``overcooked-pz scenarios harvest CONFIG`` plays a sweep-like config (teams, layouts, seeds,
horizon: read by :func:`overcooked_pz.harness.config.parse_config`, so it is validated the way
a sweep is) with an extra ``harvest:`` section, and keeps two kinds of moment per game:

* **conflict onset**: the tick where the oracle's monitor (:func:`oracle.assess`) starts saying
  "adapt" for the situation with both goals inferred the way MonTA infers its partner's
  (:meth:`Situation.from_game`); the ticks after it, while the conflict lasts, are the same moment;
* **deadlock onset**: the tick where neither player has progressed for ``deadlock_ticks`` ticks
  (each stayed within two cells and kept its held item, and no pot changed) while both have goals;
* optionally a **calm** moment every ``calm_every`` ticks (no conflict, no deadlock): the
  negatives a monitor learning from live frames needs.

An idle player (no greedy subtask) is judged by the live-situation model's stand-in goal where
that model is installed (:mod:`overcooked_pz.adaptation.labels.live`), else the moment is skipped.

Each moment is labelled by one function (:data:`LABELLERS`, chosen by ``labeller:``), kept when
the label is resolvable, then de-duplicated: *exact* (same layout, players, goals, robot,
objects), *mirror* (the same moment with the two players' roles swapped) and *near* (same layout,
held items, pot contents, goals and robot, every player within ``tolerance`` cells, Manhattan,
of a kept frame); near duplicates of the curated evaluation frames
(:func:`~overcooked_pz.adaptation.sets.dedup.curated_keys`) are dropped too. The layouts are then split into disjoint train/val/test sets, so a module can
learn from live frames without ever seeing its evaluation kitchens.
"""

from __future__ import annotations

import random
from collections import Counter, defaultdict
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from overcooked_pz.adaptation.frame import Situation, make_frame
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.sets.dedup import curated_keys, near_key
from overcooked_pz.adaptation.sets.generate import SPLITS, GeneratedSet
from overcooked_pz.adaptation.sets.harvest_config import (
    LABELLERS,
    HarvestConfig,
    HarvestError,
    HarvestSettings,
    counterfactual_labeller,
    load_harvest_config,
    oracle_labeller,
    parse_settings,
)
from overcooked_pz.layout import Layout, load_layout
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import Subtask, greedy_subtask


# ----------------------------------------------------------------------------- moments
@dataclass(frozen=True)
class Moment:
    tick: int
    kind: str
    """``conflict``, ``deadlock`` or ``calm``."""
    situation: Situation


def _pots(layout: Layout, state: OvercookedState) -> tuple[Any, ...]:
    return tuple(state.objects.get(p) for p in layout.pots)


def stalled(layout: Layout, window: Sequence[OvercookedState]) -> bool:
    """Neither player got anywhere over ``window``: each stayed within two cells with the same
    held item, and the pots did not change."""
    pots = {repr(_pots(layout, s)) for s in window}
    if len(pots) > 1:
        return False
    for i in range(len(window[0].players)):
        if len({s.players[i].position for s in window}) > 2 or len({repr(s.players[i].held) for s in window}) > 1:
            return False
    return True


def _standin() -> Callable[[Layout, OvercookedState, int], Subtask | None] | None:
    """The live-situation model's goal for an agent with no greedy subtask (idle), where that
    model is installed (:mod:`overcooked_pz.adaptation.labels.live`); without it such moments are skipped."""
    try:
        from overcooked_pz.adaptation.labels.live import standin_goal
    except ImportError:
        return None
    return standin_goal


def live_situation(layout: Layout, state: OvercookedState, robot: int = 0) -> Situation | None:
    """The moment as the monitor sees it: each player's greedy subtask, an idle player's stand-in
    goal; None when a player has no goal at all."""
    standin = _standin()
    goals = []
    for i in range(len(state.players)):
        goal = greedy_subtask(layout, state, i) or (standin(layout, state, i) if standin else None)
        if goal is None:
            return None
        goals.append(goal)
    return Situation(layout, state, (goals[0], goals[1]), robot)


def find_moments(
    layout: Layout,
    states: Sequence[OvercookedState],
    robot: int = 0,
    deadlock_ticks: int = 8,
    calm_every: int | None = None,
) -> Iterator[Moment]:
    """The conflict and deadlock onsets of one game (states[t] is the state before tick t's
    actions), and with ``calm_every`` a calm moment every that many ticks."""
    conflict_before = False
    stalled_before = False
    for tick, state in enumerate(states):
        situation = live_situation(layout, state, robot)
        if situation is None:  # an agent with nothing it could do: nothing to judge
            conflict_before = stalled_before = False
            continue
        conflict = oracle.assess(situation) is not None
        if conflict and not conflict_before:
            yield Moment(tick, "conflict", situation)
        conflict_before = conflict
        window = states[max(0, tick - deadlock_ticks) : tick + 1]
        now_stalled = len(window) > deadlock_ticks and stalled(layout, window)
        if now_stalled and not stalled_before:
            yield Moment(tick, "deadlock", situation)
        elif calm_every and not (conflict or now_stalled) and tick % calm_every == 0:
            yield Moment(tick, "calm", situation)
        stalled_before = now_stalled


# ----------------------------------------------------------------------------- de-duplication
def swapped_seats(situation: Situation) -> Situation:
    """The same moment with the players' seats swapped (the robot stays the same person)."""
    s = situation
    state = s.state.with_players(tuple(reversed(s.state.players)))
    return Situation(s.layout, state, (s.goals[1], s.goals[0]), 1 - s.robot)


def _players_key(situation: Situation, positions: bool) -> str:
    s = situation
    robot, human = s.state.players[s.robot], s.state.players[s.human]
    parts = [f"{p.held.name if p.held else '-'}" + (f"@{p.position}" if positions else "") for p in (robot, human)]
    pots = ",".join(repr(s.state.objects.get(p)) for p in s.layout.pots)
    return f"{s.layout.name}|{'|'.join(parts)}|{s.goals[s.robot]}|{s.goals[s.human]}|{pots}"


def exact_key(situation: Situation) -> str:
    """Seat-independent key: the robot's and the human's cells, facings, held items and goals,
    every object; a moment and its mirror (seats swapped) share it."""
    s = situation
    robot, human = s.state.players[s.robot], s.state.players[s.human]
    objects = sorted((str(k), repr(v)) for k, v in s.state.objects.items())
    return f"{_players_key(s, True)}|{robot.orientation}|{human.orientation}|{objects}"


def is_mirror(a: Situation, b: Situation) -> bool:
    """``b`` is ``a`` with the seats swapped."""
    return a.robot != b.robot and exact_key(a) == exact_key(b)


def _distance(a: Situation, b: Situation) -> int:
    pa = (a.state.players[a.robot].position, a.state.players[a.human].position)
    pb = (b.state.players[b.robot].position, b.state.players[b.human].position)
    return max(abs(x[0] - y[0]) + abs(x[1] - y[1]) for x, y in zip(pa, pb))


class Deduplicator:
    """Keeps the first of every group of duplicates; counts what it dropped and why. ``exclude``:
    near keys (:func:`~overcooked_pz.adaptation.sets.dedup.near_key`) of evaluation frames, never kept."""

    def __init__(self, tolerance: int = 1, exclude: frozenset[str] = frozenset()) -> None:
        self.tolerance = tolerance
        self.exclude = exclude
        self.kept: dict[str, list[Situation]] = defaultdict(list)
        """Kept situations by their position-free key (layout, held items, goals, pots)."""
        self.exact: set[str] = set()
        self.dropped: Counter[str] = Counter()

    def add(self, situation: Situation) -> bool:
        """True when ``situation`` is new (and now kept)."""
        if self.exclude and near_key(situation) in self.exclude:
            self.dropped["evaluation"] += 1
            return False
        key = exact_key(situation)
        bucket = self.kept[_players_key(situation, False)]
        if key in self.exact:
            same = next(s for s in bucket if exact_key(s) == key)
            self.dropped["mirror" if is_mirror(same, situation) else "exact"] += 1
            return False
        if any(_distance(s, situation) <= self.tolerance for s in bucket):
            self.dropped["near"] += 1
            return False
        self.exact.add(key)
        bucket.append(situation)
        return True


# ----------------------------------------------------------------------------- splitting
def split_by_layout(
    layouts: Sequence[str], ratios: Sequence[float], seed: int, test: Sequence[str] = ()
) -> dict[str, list[str]]:
    """Disjoint, seeded layout lists per split: ``test`` layouts in test; of the others, with
    enough layouts every split with a positive ratio gets at least one, the rest by ratio
    (largest remainder)."""
    pinned = sorted(set(layouts) & set(test))
    names = sorted(set(layouts) - set(pinned))
    random.Random(seed).shuffle(names)
    wanted = [r > 0 for r in ratios]
    sizes = [1 if w and len(names) >= sum(wanted) else 0 for w in wanted]
    spare = len(names) - sum(sizes)
    shares = [r * spare for r in ratios]
    extra = [int(x) for x in shares]
    for k in sorted(range(3), key=lambda k: (-(shares[k] - extra[k]), k))[: spare - sum(extra)]:
        extra[k] += 1
    out, start = {}, 0
    for split, size in zip(SPLITS, (a + b for a, b in zip(sizes, extra))):
        out[split] = sorted(names[start : start + size])
        start += size
    out["test"] = sorted(out["test"] + pinned)
    return out


def balance(frames: Sequence[dict[str, Any]], cap: int) -> list[dict[str, Any]]:
    """At most ``cap`` frames per label type, round-robin over layouts (sorted), game order within
    a layout; the kept frames stay in their original order."""
    keep: set[int] = set()
    for kind in dict.fromkeys(f["expected"]["type"] for f in frames):
        queues: dict[str, list[int]] = defaultdict(list)
        for k, f in enumerate(frames):
            if f["expected"]["type"] == kind:
                queues[f["layout"]].append(k)
        chosen: list[int] = []
        while len(chosen) < cap and any(queues.values()):
            for name in sorted(queues):
                if queues[name] and len(chosen) < cap:
                    chosen.append(queues[name].pop(0))
        keep.update(chosen)
    return [f for k, f in enumerate(frames) if k in keep]


# ----------------------------------------------------------------------------- the whole harvest
def _states(record: Mapping[str, Any]) -> list[OvercookedState]:
    return [OvercookedState.from_dict(d) for d in record["trajectory"]["states"]]


def harvest(
    config: HarvestConfig,
    play: Callable[[Any], Mapping[str, Any]] | None = None,
    progress: Any = None,
) -> GeneratedSet:
    """Play every episode of the config (recorded), collect, label and de-duplicate its moments,
    split them by layout; ``play`` runs one :class:`EpisodeSpec` (default: the sweep runner)."""
    from overcooked_pz.harness.runner import episodes, run_episode

    settings = config.settings
    label_of = LABELLERS[settings.labeller]
    specs = [replace(spec, record=True) for spec in episodes(config.sweep)]
    dedup = Deduplicator(settings.tolerance, curated_keys())
    frames: list[dict[str, Any]] = []
    found: Counter[str] = Counter()
    unlabelled = 0
    for spec in specs:
        record = (play or run_episode)(spec)
        layout = load_layout(spec.layout)
        moments = find_moments(layout, _states(record), settings.robot, settings.deadlock_ticks, settings.calm_every)
        for moment in moments:
            found[moment.kind] += 1
            if not dedup.add(moment.situation):
                continue
            expected = label_of(moment.situation)
            if expected is None:
                unlabelled += 1
                continue
            s = moment.situation
            frame_id = f"live_{Path(spec.layout).stem}_{spec.team.name}_s{spec.seed}_t{moment.tick:03d}"
            frame = make_frame(
                _safe(frame_id),
                s.layout,
                s.state,
                s.goals,
                s.robot,
                f"live {moment.kind}{'' if moment.kind == 'calm' else ' onset'}: {spec.team.name} seed {spec.seed} tick {moment.tick}",
            )
            frames.append({**frame.to_dict(), "expected": dict(expected)})
        if progress is not None:
            progress.update(1, postfix=f"{len(frames)} frames")
    return _split(frames, settings, found, dedup, unlabelled, config)


def _safe(text: str) -> str:
    return "".join(c if c.isalnum() or c in "_-" else "-" for c in text)


def _split(
    frames: list[dict[str, Any]],
    settings: HarvestSettings,
    found: Counter[str],
    dedup: Deduplicator,
    unlabelled: int,
    config: HarvestConfig,
) -> GeneratedSet:
    layouts = split_by_layout([f["layout"] for f in frames], settings.split, settings.split_seed, settings.test_layouts)
    where = {name: split for split, names in layouts.items() for name in names}
    by_split: dict[str, list[dict[str, Any]]] = {s: [f for f in frames if where[f["layout"]] == s] for s in SPLITS}
    found_types = {str(f["expected"]["type"]) for f in frames}
    types = [*oracle.LABEL_TYPES, *sorted(found_types - set(oracle.LABEL_TYPES))]
    capped = 0
    if settings.max_per_type is not None:
        for split, kept in by_split.items():
            by_split[split] = balance(kept, settings.max_per_type)
            capped += len(kept) - len(by_split[split])
    manifest = {
        "kind": "live",
        "config": config.sweep.name,
        "teams": [t.name for t in config.sweep.teams],
        "seeds": list(config.sweep.seeds),
        "horizon": config.sweep.horizon,
        "labeller": settings.labeller,
        "deadlock_ticks": settings.deadlock_ticks,
        "tolerance": settings.tolerance,
        "split": list(settings.split),
        "test_layouts": list(settings.test_layouts),
        "layouts": layouts,
        "moments": dict(found),
        "duplicates": dict(dedup.dropped),
        "unlabelled": unlabelled,
        "over_cap": capped,
        "counts": {s: {t: sum(f["expected"]["type"] == t for f in by_split[s]) for t in types} for s in SPLITS},
        "totals": {s: len(by_split[s]) for s in SPLITS},
    }
    return GeneratedSet(by_split, manifest)


__all__ = [
    "LABELLERS",
    "Deduplicator",
    "HarvestConfig",
    "HarvestError",
    "HarvestSettings",
    "Moment",
    "balance",
    "exact_key",
    "swapped_seats",
    "find_moments",
    "harvest",
    "load_harvest_config",
    "counterfactual_labeller",
    "oracle_labeller",
    "parse_settings",
    "split_by_layout",
    "stalled",
]
