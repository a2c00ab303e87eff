"""The learned chooser: MonTA's adapter that picks among the counterfactual candidates without simulating.

MonTA-oracle decides by simulating every candidate adaptation with the partner model
(:func:`~overcooked_pz.adaptation.labels.counterfactual.counterfactual_label`). The learned chooser sees the
same candidate list and scores each candidate from its feature row
(:func:`~monta.features.candidate_rows.feature_rows`: the planner's signals of the moment, no look-ahead)
with a :class:`~monta.monitors.classifier.SoftmaxClassifier` (the one classifier of the learned
monitors) trained to say which candidate the simulation would pick, on moments harvested on other
layouts (:mod:`monta.training.moments`). The layouts are split by name into train and val (val picks the
hidden-layer size); the saved model (``DIR/chooser.json``) records both, so the held-out check of a
sweep (:mod:`overcooked_pz.harness.heldout`) refuses to evaluate it on any of them.

``MonTA(chooser={kind: learned, path: DIR})`` plays with it (:class:`monta.agent.MonTA`).
"""

from __future__ import annotations

import dataclasses
import json
import random
import sys
import time
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np

from monta.features.candidate_rows import Context, feature_rows
from monta.monitors.classifier import SoftmaxClassifier, fit_softmax
from monta.strategy.simulate import StrategyScores
from monta.training.moments import (
    PARTNERS,
    Moment,
    harvest_moments,
    load_moments,
    rule_figures,
    save_moments,
    write_whole,
)
from monta.training.strategy_model import StrategyModel, strategy_examples, train_strategy_model
from overcooked_pz.adaptation.candidates import Candidate
from overcooked_pz.errors import UserError
from overcooked_pz.harness import heldout
from overcooked_pz.layout import Layout
from overcooked_pz.progress import Progress
from overcooked_pz.state import OvercookedState
from overcooked_pz.validation import Int, Number, Schema, Str, validate

METADATA = "chooser.json"
STRATEGY_EXAMPLES = "strategy_examples.json"
"""The strategy model's examples, saved beside the chooser (each learning kitchen and partner's
strategy scores and start features), so its fit can be studied or redone without replaying."""
FEATURES = "chooser-signals:v2"
CLASSES = ("rest", "best")
DEFAULT_VAL = ("monta_05", "monta_08", "monta_17", "monta_22", "monta_25", "cramped_room")
"""Learning layouts that pick the chooser's size (low and high fluency, a classic kitchen)."""
HIDDEN = (0, 16, 32)
"""Hidden-layer sizes tried (0: linear); val picks by mean regret, then agreement."""


@dataclass(frozen=True)
class ChooserDecision:
    """The chooser's pick (``best``, as a counterfactual label has) and every candidate's score."""

    best: Candidate
    scores: tuple[float, ...]
    seconds: float


@dataclass(frozen=True)
class LearnedChooser:
    """A fitted chooser and what it was built from; ``strategy``: the whole-game strategy model
    (None: always adaptive)."""

    model: SoftmaxClassifier
    train_layouts: tuple[str, ...]
    val_layouts: tuple[str, ...]
    summary: Mapping[str, Any]
    strategy: StrategyModel | None = None

    def pick_strategy(self, layout: Layout, state: OvercookedState, robot: int, listens: bool) -> StrategyScores:
        """The whole-game strategy predicted from the start (:mod:`monta.training.strategy_model`);
        adaptive play without a strategy model."""
        if self.strategy is None:
            return StrategyScores("adaptive", {})
        return self.strategy.predict(layout, state, robot, listens)

    def scores(self, rows: np.ndarray) -> np.ndarray:
        """Each row's logit of being the simulation's pick."""
        logits = self.model.logits(np.asarray(rows, np.float64))
        return logits[:, 1] - logits[:, 0]

    def choose(
        self, layout: Layout, state: OvercookedState, robot: int, pool: Sequence[Candidate], context: Context
    ) -> ChooserDecision:
        """The candidate of ``pool`` with the best score (ties: the earlier one)."""
        start = time.perf_counter()
        scores = self.scores(feature_rows(layout, state, robot, pool, context))
        best = int(np.argmax(scores))
        return ChooserDecision(pool[best], tuple(float(s) for s in scores), time.perf_counter() - start)

    def save(self, folder: str | Path) -> Path:
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        data = {
            "format": FEATURES,
            "train_layouts": list(self.train_layouts),
            "val_layouts": list(self.val_layouts),
            "summary": dict(self.summary),
            "model": self.model.to_dict(),
            "strategy": None if self.strategy is None else self.strategy.to_dict(),
        }
        path = folder / METADATA
        write_whole(path, json.dumps(data, indent=1))
        heldout.write_provenance(
            folder, heldout.Provenance({"train": tuple(self.train_layouts), "val": tuple(self.val_layouts)})
        )
        return path

    @classmethod
    def load(cls, folder: str | Path, where: str = "chooser.path") -> LearnedChooser:
        path = Path(folder) / METADATA
        if not path.is_file():
            raise UserError(f"{where}: {folder} holds no {METADATA} (build one with overcooked-pz train-chooser)")
        try:
            data = json.loads(path.read_text())
        except ValueError as exc:
            raise UserError(f"{where}: {path} is not valid JSON ({exc})") from None
        if not isinstance(data, dict) or data.get("format") != FEATURES:
            found = data.get("format") if isinstance(data, dict) else None
            raise UserError(f"{where}: {path} has format {found!r}, this version reads {FEATURES!r}; rebuild it")
        model = SoftmaxClassifier.from_dict(data["model"], str(path))
        strategy = data.get("strategy")
        strategy_model = None if strategy is None else StrategyModel.from_dict(strategy)
        layouts = (tuple(data["train_layouts"]), tuple(data["val_layouts"]))
        return cls(model, *layouts, data.get("summary", {}), strategy_model)


# ------------------------------------------------------------------ training


def _split(moments: Sequence[Moment]) -> tuple[np.ndarray, list[str]]:
    x = np.concatenate([m.rows for m in moments])
    truth = [CLASSES[int(i == m.best)] for m in moments for i in range(len(m.rows))]
    return x, truth


def pick_rate(moments: Sequence[Moment], pick: Callable[[Moment], int]) -> dict[str, Any]:
    """How a picking rule does on labelled moments: agreement with the simulation's pick (with its
    n and Wilson interval) and the mean reward it gives up over the horizon (regret)."""
    picks = [pick(m) for m in moments]
    hits = [p == m.best for p, m in zip(picks, moments)]
    return rule_figures(hits, [m.rewards[m.best] - m.rewards[p] for p, m in zip(picks, moments)])


def baselines(moments: Sequence[Moment], seed: int = 0) -> dict[str, dict[str, Any]]:
    """The trivial pickers beside the model: never adapt (``nothing``), the first listed candidate
    (the adaptation under way, else nothing), a random candidate."""
    rng = random.Random(seed)
    return {
        "never_adapt": pick_rate(moments, lambda m: m.kinds.index("nothing")),
        "first_option": pick_rate(moments, lambda m: 0),
        "random": pick_rate(moments, lambda m: rng.randrange(len(m.kinds))),
    }


def train_chooser(
    moments: Sequence[Moment],
    val_layouts: Sequence[str],
    *,
    hidden: Sequence[int] = HIDDEN,
    seed: int = 0,
    refit: bool = True,
    on_fit: Callable[[str], None] | None = None,
) -> LearnedChooser:
    """Fit on the moments of the layouts not in ``val_layouts``, pick the hidden size on the val
    layouts, then (``refit``) refit on all of them. Both are recorded as learned from: val picks
    the size even without the refit. ``on_fit`` hears a line before each fit (minutes on tens of
    thousands of moments)."""
    say = on_fit or (lambda line: None)
    val_set = set(val_layouts)
    train = [m for m in moments if m.layout not in val_set]
    val = [m for m in moments if m.layout in val_set]
    if not train or not val:
        raise UserError(
            f"train-chooser: need moments on both train and val layouts (got {len(train)} train, {len(val)} val)"
        )
    x, truth = _split(train)
    trials = {}
    for size in hidden:
        say(f"fitting the chooser: hidden layer {size}, {len(train)} moments (val picks the size)")
        model = fit_softmax(x, truth, hidden=size, seed=seed, classes=CLASSES)
        chooser = LearnedChooser(model, (), (), {})
        trials[size] = pick_rate(val, lambda m, c=chooser: int(np.argmax(c.scores(m.rows))))
    size = min(trials, key=lambda h: (trials[h]["regret"], -trials[h]["agree"], h))
    say(f"fitting the chooser: hidden layer {size}, {len(moments) if refit else len(train)} moments")
    if refit:
        x_all, truth_all = _split(moments)
        model = fit_softmax(x_all, truth_all, hidden=size, seed=seed, classes=CLASSES)
    else:
        model = fit_softmax(x, truth, hidden=size, seed=seed, classes=CLASSES)
    summary = {
        "moments": {"train": len(train), "val": len(val)},
        "hidden": size,
        "refit_on_val": refit,
        "val": {str(h): r for h, r in trials.items()},
        "val_baselines": baselines(val, seed),
        "kinds_picked_by_simulation": _kind_counts(moments),
    }
    layouts = (tuple(sorted({m.layout for m in train})), tuple(sorted({m.layout for m in val})))
    return LearnedChooser(model, *layouts, summary)


def _kind_counts(moments: Sequence[Moment]) -> dict[str, int]:
    return dict(sorted(Counter(m.kinds[m.best] for m in moments).items()))


# ------------------------------------------------------------------ the pipeline


def build_chooser(
    player: type,
    out: str | Path,
    layouts: Sequence[str],
    val_layouts: Sequence[str],
    *,
    seeds: int = 4,
    rounds: int = 0,
    explore: float = 0.25,
    on_game: Callable[[str, int], None] | None = None,
    on_skip: Callable[[int], None] | None = None,
    on_layout: Callable[[str], None] | None = None,
    on_fit: Callable[[str], None] | None = None,
) -> LearnedChooser:
    """Harvest, fit and save a chooser in ``out`` (see :mod:`overcooked_pz.cli.train_chooser`).
    Round 0 is MonTA-oracle's play; each further round is played by the chooser fitted so far
    (with a tenth of random picks), relabelled by simulation and added, so the chooser also learns
    the states its own mistakes lead to. A round already saved in ``out`` is read, not replayed
    (``on_skip`` gets its game count)."""
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    moments: list[Moment] = []
    student: LearnedChooser | None = None
    for k in range(rounds + 1):
        path = folder / f"moments_round{k}.jsonl"
        if path.is_file():
            got = load_moments(path)
            if on_skip is not None:
                on_skip(len(layouts) * len(PARTNERS) * seeds)
        else:
            got = harvest_moments(
                player, layouts, range(seeds), explore=explore if k == 0 else 0.1, student=student, on_game=on_game
            )
            save_moments(got, path)
        seen = {m.key for m in moments}
        moments += [m for m in got if m.key not in seen]
        if k < rounds:
            student = train_chooser(moments, val_layouts, refit=False, on_fit=on_fit)
    chooser = train_chooser(moments, val_layouts, on_fit=on_fit)
    examples = strategy_examples(lambda: player("never", chooser=chooser), layouts, on_layout=on_layout)
    write_whole(folder / STRATEGY_EXAMPLES, json.dumps(examples))
    strategy, figures = train_strategy_model(examples)
    chooser = dataclasses.replace(chooser, strategy=strategy, summary={**chooser.summary, "strategy": figures})
    chooser.save(folder)
    return chooser


# ------------------------------------------------------------------ the module


class ChooserBuild(Schema):
    """How a chooser is trained: ``train-chooser``'s options and a config's ``chooser.build``
    (``layouts``: shipped names, layout files or folders of them, default the benchmark and classic kitchens;
    ``exclude``: never learned from, default the evaluated monta_07/19/27; ``val``: learning
    layouts that pick the network size; games per layout and partner; extra rounds; the share
    of random picks while harvesting)."""

    layouts: list[Str] | None = None
    exclude: list[Str] = list(heldout.PAPER_HELD_OUT)
    val: list[Str] = list(DEFAULT_VAL)
    seeds: Annotated[int, Int(1)] = 4
    rounds: Annotated[int, Int(0)] = 0
    explore: Annotated[float, Number(0, 1)] = 0.25

    def learning_layouts(self, where: str) -> list[str]:
        """The layouts learned from (:func:`overcooked_pz.harness.heldout.learning_layouts`);
        every val layout must be one of them."""
        picked = heldout.learning_layouts(self.layouts, self.exclude, where)
        leaked = sorted(set(self.val) & set(self.exclude))
        if leaked:
            raise UserError(f"{where}.val: {', '.join(leaked)} is excluded (an evaluation layout)")
        missing = sorted(set(self.val) - set(picked))
        if missing:
            raise UserError(f"{where}.val: {', '.join(missing)} is not a learning layout")
        return picked


class ChooserSpec(Schema):
    """A config's ``chooser: {kind: learned, path: DIR, build: {...}}``."""

    kind: Literal["learned"] = "learned"
    path: Str
    build: ChooserBuild | None = None


def train_with_progress(player: type, out: str | Path, build: ChooserBuild, where: str) -> LearnedChooser:
    """:func:`build_chooser` with the project's progress line on stderr (games, then one
    strategy check per layout): what ``train-chooser`` and a config's ``build`` both run."""
    layouts = build.learning_layouts(where)
    total = (build.rounds + 1) * len(layouts) * len(PARTNERS) * build.seeds + len(layouts)
    bar = Progress.on_stderr(total, unit="games")
    try:
        return build_chooser(
            player,
            out,
            layouts,
            build.val,
            seeds=build.seeds,
            rounds=build.rounds,
            explore=build.explore,
            on_game=lambda name, n: bar.update(1),
            on_skip=bar.update,
            on_layout=lambda name: bar.update(1),
            on_fit=bar.write,
        )
    finally:
        bar.close()


def check_chooser_spec(spec: Any, where: str = "monta.training.chooser") -> ChooserSpec | None:
    """A chooser entry checked (one line naming the field) without loading or building it; None
    for a chooser object already built (anything with ``choose`` and ``pick_strategy``)."""
    if hasattr(spec, "choose"):
        return None
    checked = validate(ChooserSpec, spec, at=where)
    if checked.build is not None:
        checked.build.learning_layouts(f"{where}.build")
    return checked


def make_chooser(spec: Any, where: str = "monta.training.chooser", player: type | None = None) -> LearnedChooser | None:
    """The chooser of a config entry: None, a built chooser (returned as is), or ``{kind: learned,
    path: DIR}``, with ``build`` (:class:`ChooserBuild`) to train it there on first use when DIR
    holds none, playing ``player`` (:class:`monta.agent.MonTA`, which passes itself)."""
    if spec is None or hasattr(spec, "choose"):
        return spec
    checked = check_chooser_spec(spec, where)
    assert checked is not None
    if checked.build is not None and player is not None and not (Path(checked.path) / METADATA).is_file():
        print(f"{where}: training the chooser in {checked.path} (once; later episodes load it)", file=sys.stderr)
        return train_with_progress(player, checked.path, checked.build, f"{where}.build")
    return LearnedChooser.load(checked.path, f"{where}.path")


__all__ = [
    "CLASSES",
    "DEFAULT_VAL",
    "METADATA",
    "STRATEGY_EXAMPLES",
    "ChooserDecision",
    "LearnedChooser",
    "baselines",
    "ChooserBuild",
    "ChooserSpec",
    "build_chooser",
    "check_chooser_spec",
    "make_chooser",
    "pick_rate",
    "train_chooser",
    "train_with_progress",
]
