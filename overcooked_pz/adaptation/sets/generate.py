"""Generated frame sets: many oracle-labelled moments on low-fluency kitchens, balanced by label.

Each candidate frame is drawn from its own ``random.Random(f"{seed}:{split}:{k}")``: a layout of
the split, two distinct floor cells and facings, pot contents (empty, filling, cooking, ready),
held items (nothing, onion, tomato, dish, soup; ingredients only where an order uses them), maybe
an object on a counter, and goals drawn from :func:`~overcooked_pz.tasks.valid_subtasks` (so they
fit the held item and the state), half the time the human's chosen among those that conflict with
the robot's. The oracle labels it; a candidate is kept while its label type's quota is open, so
every type of :data:`~overcooked_pz.adaptation.labels.oracle.LABEL_TYPES` is equally represented.
Ill-posed subtask frames (:func:`~overcooked_pz.adaptation.labels.oracle.ill_posed`) are rejected.

Candidates are labelled in rounds, in parallel when ``jobs > 1``, and accepted in index order, so
the output depends on the seed only. Layouts are split BY LAYOUT: test (and val) kitchens never
appear in training; and no frame is a near duplicate of an evaluation frame (the curated sets by
default, :mod:`~overcooked_pz.adaptation.sets.dedup`), since those sit on training layouts too.
"""

from __future__ import annotations

import json
import random
import time
from collections import Counter
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path
from types import MappingProxyType
from typing import Any, TextIO

from overcooked_pz.adaptation.frame import Situation, make_frame
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.sets.dedup import curated_keys, near_key
from overcooked_pz.analysis import benchmark_layout_names, teaming_fluency
from overcooked_pz.constants import DIRECTIONS, DISH, MAX_INGREDIENTS, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout, load_layout
from overcooked_pz.progress import Progress
from overcooked_pz.recipes import Recipe
from overcooked_pz.rules import initial_state
from overcooked_pz.state import ITEMS, Obj, OvercookedState, PlayerState, Soup
from overcooked_pz.tasks import DROP_ITEM, Subtask, reachable, region, subtasks_conflict, valid_subtasks

SPLITS = ("train", "val", "test")
FLUENCY_LIMIT = 0.5
ROUND = 96
"""Candidates labelled per round (per worker batch: ROUND / jobs)."""
MAX_CANDIDATES_PER_FRAME = 100
"""A split gives up (GenerateError) after this many candidates per wanted frame."""
PROBES = 200
"""Candidates per layout probed for the label types it can produce (see :func:`layout_support`)."""
DROP_WEIGHT = 0.3
"""Relative chance of drawing "drop item" as a goal kind (any held item can be dropped)."""


class GenerateError(UserError):
    """Bad generation arguments (split ratios, sizes)."""


@dataclass(frozen=True)
class GenerateConfig:
    n: int = 2000
    seed: int = 0
    split: tuple[float, float, float] = (0.7, 0.15, 0.15)
    layouts: tuple[str, ...] = ()
    """Empty: the benchmark layouts with fluency below :data:`FLUENCY_LIMIT`."""
    jobs: int = 1
    exclude_layouts: tuple[str, ...] = ()
    """Layouts never drawn from (the evaluation kitchens of whatever learns from these frames)."""
    exclude: frozenset[str] | None = None
    """Near keys (:func:`~overcooked_pz.adaptation.sets.dedup.near_key`) no frame may have; None: the
    curated evaluation frames (:func:`~overcooked_pz.adaptation.sets.dedup.curated_keys`)."""


def parse_split(text: str) -> tuple[float, float, float]:
    """``0.7:0.15:0.15`` -> ratios summing to 1 (train, val, test)."""
    try:
        parts = tuple(float(p) for p in text.split(":"))
    except ValueError:
        raise GenerateError(f"--split: {text!r} is not three numbers like 0.7:0.15:0.15") from None
    if len(parts) != 3 or any(p < 0 for p in parts) or sum(parts) <= 0:
        raise GenerateError(f"--split: {text!r} must be three non-negative ratios train:val:test")
    total = sum(parts)
    return (parts[0] / total, parts[1] / total, parts[2] / total)


def low_fluency_layouts(limit: float = FLUENCY_LIMIT) -> list[str]:
    """Benchmark layouts whose teaming fluency is below ``limit``: where adaptation matters."""
    return [n for n in benchmark_layout_names() if teaming_fluency(load_layout(n)).fluency < limit]


def layout_support(name: str, probes: int = PROBES) -> frozenset[str]:
    """The label types seen among up to ``probes`` fixed candidates of one layout (a seed-free
    probe, stopping once every type has been seen)."""
    layout = load_layout(name)
    seen: set[str] = set()
    every = set(oracle.LABEL_TYPES)
    for k in range(probes):
        situation = sample_situation(layout, random.Random(f"probe:{name}:{k}"))
        if situation is not None:
            seen.add(oracle.label(situation, with_cbs=False).type)
        if seen >= every:
            break
    return frozenset(seen & every)


def split_layouts(
    names: Sequence[str],
    ratios: Sequence[float],
    rng: random.Random,
    support: dict[str, frozenset[str]] | None = None,
    tries: int = 500,
) -> dict[str, list[str]]:
    """Disjoint layout lists per split; every split with a positive ratio gets at least one.

    With ``support`` (layout -> label types it can produce), shuffles are redrawn until every
    split's layouts together can produce every label type, so each split can be balanced.
    """
    names = sorted(names)
    wanted = [r > 0 for r in ratios]
    if len(names) < sum(wanted):
        raise GenerateError(f"{len(names)} layouts cannot fill {sum(wanted)} disjoint splits")
    sizes = [max(1, round(r * len(names))) if w else 0 for r, w in zip(ratios, wanted)]
    while sum(sizes) > len(names):
        k = max(range(3), key=lambda i: sizes[i])
        sizes[k] -= 1
    if wanted[0]:
        sizes[0] += len(names) - sum(sizes)
    out: dict[str, list[str]] = {}
    for _ in range(tries):
        order = list(names)
        rng.shuffle(order)
        out, start = {}, 0
        for split, size in zip(SPLITS, sizes):
            out[split] = sorted(order[start : start + size])
            start += size
        if support is None or all(_covers(out[s], support) for s in SPLITS if out[s]):
            return out
    raise GenerateError(f"no split of {names} lets every split produce every label type")


def _covers(names: Sequence[str], support: dict[str, frozenset[str]]) -> bool:
    have = frozenset().union(*(support[n] for n in names))
    return have >= frozenset(oracle.LABEL_TYPES)


def quotas(n: int, ratios: Sequence[float]) -> dict[str, dict[str, int]]:
    """Frames per split and label type: ``n`` split by ``ratios``, each split even over types."""
    per_split = [int(round(n * r)) for r in ratios]
    per_split[0] += n - sum(per_split)
    types = oracle.LABEL_TYPES
    out = {}
    for split, total in zip(SPLITS, per_split):
        base, extra = divmod(total, len(types))
        out[split] = {t: base + (1 if k < extra else 0) for k, t in enumerate(types)}
    return out


# ------------------------------------------------------------------ sampling one candidate


def _soup(layout: Layout, ingredients: tuple[str, ...], tick: int) -> Soup:
    time_ = layout.recipe_book.time(Recipe(ingredients))
    return Soup(ingredients, -1 if tick < 0 else min(tick, time_), -1 if tick < 0 else time_)


def _pot_contents(layout: Layout, rng: random.Random) -> Soup | None:
    order = rng.choice(layout.orders).ingredients
    roll = rng.random()
    if roll < 0.35:
        return None
    if roll < 0.7:
        k = rng.randint(1, min(len(order), MAX_INGREDIENTS) - 1) if len(order) > 1 else 1
        return _soup(layout, tuple(sorted(order[:k])), -1)
    time_ = layout.recipe_book.time(Recipe(order))
    return _soup(layout, order, rng.randint(0, time_ - 1) if roll < 0.85 else time_)


def _held(layout: Layout, rng: random.Random) -> Obj | None:
    wanted = sorted({i for r in layout.orders for i in r.ingredients})
    choice = rng.choice([None, None, *wanted, DISH, "soup"])
    if choice is None:
        return None
    if choice == "soup":
        order = rng.choice(layout.orders).ingredients
        return _soup(layout, order, 1 << 20)
    return ITEMS[choice]


def _counter_object(layout: Layout, rng: random.Random, cells: frozenset[Pos]) -> tuple[Pos, Obj] | None:
    if rng.random() > 0.3:
        return None
    counters = [c for c in layout.counters if c in cells]
    if not counters:
        return None
    name = rng.choice(sorted({i for r in layout.orders for i in r.ingredients} | {DISH}))
    return rng.choice(counters), ITEMS[name]


def sample_state(layout: Layout, rng: random.Random) -> OvercookedState:
    """Random players, held items, pot contents and maybe one counter object on ``layout``."""
    floor = sorted(layout.floor)
    a = rng.choice(floor)
    same_region = sorted(region(layout, a) - {a}) or [c for c in floor if c != a]
    b = rng.choice(same_region)
    players = tuple(PlayerState(p, rng.choice(DIRECTIONS), _held(layout, rng)) for p in (a, b))
    objects: dict[Pos, Obj] = {}
    for pot in layout.pots:
        soup = _pot_contents(layout, rng)
        if soup is not None:
            objects[pot] = soup

    placed = _counter_object(layout, rng, reachable(layout, a) | reachable(layout, b))
    if placed is not None:
        objects[placed[0]] = placed[1]
    return replace(initial_state(layout), players=players, objects=MappingProxyType(objects))


def pick_goal(options: Sequence[Subtask], rng: random.Random) -> Subtask:
    """A kind first, then a target: so the many drop counters do not crowd out the rest."""
    kinds = sorted({g.kind for g in options})
    kind = rng.choices(kinds, [DROP_WEIGHT if k == DROP_ITEM else 1.0 for k in kinds])[0]
    return rng.choice([g for g in options if g.kind == kind])


def sample_situation(layout: Layout, rng: random.Random, robot: int = 0) -> Situation | None:
    """A random state and goals consistent with it (None when an agent has nothing valid to do)."""
    state = sample_state(layout, rng)
    mine, theirs = valid_subtasks(layout, state, robot), valid_subtasks(layout, state, 1 - robot)
    if not mine or not theirs:
        return None
    goal_r = pick_goal(mine, rng)
    if rng.random() < 0.5:
        pair = (lambda h: (goal_r, h)) if robot == 0 else (lambda h: (h, goal_r))
        clashing = [h for h in theirs if subtasks_conflict(layout, state, *pair(h)) is not None]
        theirs = clashing or theirs
    goal_h = pick_goal(theirs, rng)
    goals = (goal_r, goal_h) if robot == 0 else (goal_h, goal_r)
    return Situation(layout, state, goals, robot)


def _candidate(
    args: tuple[int, str, int, tuple[str, ...], frozenset[str], frozenset[str]],
) -> tuple[str, dict[str, Any]] | None:
    """Draw and label candidate ``k`` of a split; skip the costly part when its kind is full,
    and any near duplicate of an excluded (evaluation) frame."""
    seed, split, k, layout_names, full, exclude = args
    rng = random.Random(f"{seed}:{split}:{k}")
    layout = load_layout(rng.choice(layout_names))
    situation = sample_situation(layout, rng)
    if situation is None or (exclude and near_key(situation) in exclude):
        return None
    kind = oracle.assess(situation)
    kind_types = [t for t in oracle.LABEL_TYPES if t.startswith(kind or "no_adapt")]
    if all(t in full for t in kind_types):
        return None
    label = oracle.label(situation, with_cbs=False)
    if not label.resolvable or label.type in full or oracle.ill_posed(situation):
        return None
    frame = make_frame(f"{split}_{k:06d}", layout, situation.state, situation.goals, situation.robot)
    data = frame.to_dict()
    data["expected"] = label.summary()
    return label.type, data


# ------------------------------------------------------------------ the whole set


@dataclass(frozen=True)
class GeneratedSet:
    frames: dict[str, list[dict[str, Any]]]
    manifest: dict[str, Any]


def layout_pool(config: GenerateConfig) -> list[str]:
    """The layouts a config draws from: its ``layouts`` (or the low-fluency ones) less the excluded."""
    names = [n for n in (config.layouts or low_fluency_layouts()) if n not in config.exclude_layouts]
    if not names:
        raise GenerateError(f"exclude_layouts: {list(config.exclude_layouts)} leaves no layout to draw from")
    return names


def planned_layouts(config: GenerateConfig) -> dict[str, list[str]]:
    """The layouts of each split :func:`generate` will use (the same seeded split, without drawing frames)."""
    names = layout_pool(config)
    support = {n: layout_support(n) for n in names}
    return split_layouts(names, config.split, random.Random(config.seed), support)


def generate(config: GenerateConfig, progress: TextIO | None = None) -> GeneratedSet:
    """Every split's frames (as frame dicts, ``expected`` filled) and the manifest; with a
    ``progress`` stream (stderr) the project's progress display counts the frames kept."""
    if config.n < len(oracle.LABEL_TYPES):
        raise GenerateError(f"--n: {config.n} is too small to hold every one of {len(oracle.LABEL_TYPES)} label types")
    names = layout_pool(config)
    for name in names:
        load_layout(name)
    want = quotas(config.n, config.split)
    exclude = curated_keys() if config.exclude is None else config.exclude
    started = time.perf_counter()
    bar = Progress(sum(sum(w.values()) for w in want.values()), progress, unit="frames")
    frames: dict[str, list[dict[str, Any]]] = {}
    tried: dict[str, int] = {}
    pool = ProcessPoolExecutor(config.jobs) if config.jobs > 1 else None
    try:
        bar.write(f"measuring what {len(names)} layout(s) support ...")
        support = dict(zip(names, pool.map(layout_support, names) if pool else map(layout_support, names)))
        layouts = split_layouts(names, config.split, random.Random(config.seed), support)
        bar.write(f"layouts by split: {layouts}")
        bar.restart()  # the layouts' support is computed once; the rate counts the frames
        for split in SPLITS:
            frames[split], tried[split] = _fill(config, split, tuple(layouts[split]), want[split], pool, exclude, bar)
            bar.write(f"{split}: {len(frames[split])} frames from {tried[split]} candidates")
    finally:
        bar.close()
        if pool is not None:
            pool.shutdown()
    counts = {s: dict(Counter(f["expected"]["type"] for f in frames[s])) for s in SPLITS}
    manifest = {
        "seed": config.seed,
        "n": config.n,
        "split": list(config.split),
        "layouts": layouts,
        "exclude_layouts": list(config.exclude_layouts),
        "counts": {s: {t: counts[s].get(t, 0) for t in oracle.LABEL_TYPES} for s in SPLITS},
        "totals": {s: len(frames[s]) for s in SPLITS},
        "candidates": tried,
        "excluded_near_keys": len(exclude),
        "seconds": round(time.perf_counter() - started, 2),
    }
    return GeneratedSet(frames, manifest)


def _fill(
    config: GenerateConfig,
    split: str,
    names: tuple[str, ...],
    want: dict[str, int],
    pool: ProcessPoolExecutor | None,
    exclude: frozenset[str] = frozenset(),
    bar: Progress | None = None,
) -> tuple[list[dict[str, Any]], int]:
    """Label candidates in rounds until every type's quota of this split is met."""
    have: Counter[str] = Counter()
    out: list[dict[str, Any]] = []
    total = sum(want.values())
    limit = max(ROUND, total * MAX_CANDIDATES_PER_FRAME)
    k = 0
    while len(out) < total and names:
        if k >= limit:
            missing = {t: want[t] - have[t] for t in want if have[t] < want[t]}
            raise GenerateError(f"split {split} ({', '.join(names)}): no frames found for {missing} in {k} candidates")
        full = frozenset(t for t in want if have[t] >= want[t])
        batch = [(config.seed, split, i, names, full, exclude) for i in range(k, k + ROUND)]
        results = (
            pool.map(_candidate, batch, chunksize=max(1, ROUND // (2 * config.jobs)))
            if pool
            else map(_candidate, batch)
        )
        for result in results:
            if result is None:
                continue
            kind, data = result
            if have[kind] < want[kind]:
                have[kind] += 1
                out.append(data)
                if bar is not None:
                    bar.update(1, postfix=f"{split}: {k + ROUND} candidates")
        k += ROUND
    return out, k


def write_set(generated: GeneratedSet, out: str | Path) -> Path:
    """DIR/train, DIR/val, DIR/test (one JSON frame file each) and DIR/manifest.json."""
    root = Path(out)
    for split, frames in generated.frames.items():
        folder = root / split
        folder.mkdir(parents=True, exist_ok=True)
        for data in frames:
            (folder / f"{data['id']}.json").write_text(json.dumps(data, separators=(",", ":")))
    (root / "manifest.json").write_text(json.dumps(generated.manifest, indent=2))
    return root


__all__ = [
    "GenerateConfig",
    "GenerateError",
    "GeneratedSet",
    "generate",
    "layout_pool",
    "low_fluency_layouts",
    "parse_split",
    "planned_layouts",
    "quotas",
    "sample_situation",
    "sample_state",
    "split_layouts",
    "write_set",
]
