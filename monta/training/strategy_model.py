"""The learned strategy model: MonTA-oracle's whole-game strategy check, predicted instead of played.

MonTA-oracle plays whole games forward before its first move (:mod:`monta.strategy.simulate`) and
keeps the best of adaptive play, never adapting, standing aside, parking out of the partner's way
and asking the human to wait. The learned MonTA cannot simulate, so it predicts each strategy's
score advantage over adaptive play from the start (:func:`~monta.features.candidate_rows.start_features`:
how cramped the kitchen is, whether each agent could deliver alone with the other standing at its
start or the robot parked, the collision points, whether the partner listens) with one ridge
regression per strategy, and plays the best predicted (adaptive wins ties). The examples are the learning layouts' strategy checks played forward with
the learned chooser as the adaptive player (:func:`strategy_examples`); the ridge strength is picked
by leave-one-layout-out regret, which the summary reports beside the trivial rules (always
adaptive, greedy, stay or park); a model that does not beat always-adaptive there is not
kept.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from monta.features.candidate_rows import start_features
from monta.strategy.simulate import STRATEGIES, StrategyCheckConfig, StrategyScores, check_strategies
from monta.training.moments import PARTNERS, rule_figures
from overcooked_pz.adaptation.candidates import PartnerModel
from overcooked_pz.layout import Layout
from overcooked_pz.state import OvercookedState

RIDGE = (0.3, 1.0, 3.0, 10.0, 30.0)
"""Ridge strengths tried (leave-one-layout-out regret picks)."""


@dataclass(frozen=True)
class StrategyModel:
    """Standardise, then one linear map per strategy to its predicted advantage over adaptive.

    ``strategies`` names the rows of ``weights``: a model saved before a strategy was added never
    picks it, and one fitted before a start feature was appended reads the row's first features
    (:func:`~monta.features.candidate_rows.start_features` only ever appends), so old choosers keep
    playing as they were measured."""

    mean: np.ndarray
    scale: np.ndarray
    weights: np.ndarray  # (strategies, features + 1): the last column is the intercept
    ridge: float
    strategies: tuple[str, ...] = STRATEGIES

    def advantages(self, row: np.ndarray) -> dict[str, float]:
        x = np.asarray(row, np.float64)[: len(self.mean)]
        out = self.weights @ np.append((x - self.mean) / self.scale, 1.0)
        return {name: 0.0 if name == "adaptive" else float(out[i]) for i, name in enumerate(self.strategies)}

    def pick(self, row: np.ndarray, listens: bool) -> StrategyScores:
        """The strategy with the best predicted advantage (``human_wait`` only with a listener;
        ties keep the earlier strategy of :data:`~monta.strategy.simulate.STRATEGIES`)."""
        gains = self.advantages(row)
        allowed = [name for name in STRATEGIES if name in gains and (name != "human_wait" or listens)]
        best = max(allowed, key=lambda name: (gains[name], -STRATEGIES.index(name)))
        return StrategyScores(best, gains)

    def predict(self, layout: Layout, state: OvercookedState, robot: int, listens: bool) -> StrategyScores:
        return self.pick(start_features(layout, state, robot, listens)[0], listens)

    def to_dict(self) -> dict[str, Any]:
        return {
            "strategies": list(self.strategies),
            "mean": self.mean.tolist(),
            "scale": self.scale.tolist(),
            "weights": self.weights.tolist(),
            "ridge": self.ridge,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> StrategyModel:
        return cls(
            np.asarray(data["mean"], np.float64),
            np.asarray(data["scale"], np.float64),
            np.asarray(data["weights"], np.float64),
            float(data["ridge"]),
            tuple(data["strategies"]),
        )


def strategy_examples(
    adaptive: Callable[[], Any],
    layouts: Sequence[str],
    seeds: int = 3,
    on_layout: Callable[[str], None] | None = None,
) -> list[dict[str, Any]]:
    """Each layout and partner model's strategy check, played forward as MonTA-oracle's is
    (:func:`~monta.strategy.simulate.check_strategies`, the robot as player 0), with ``adaptive``
    building the adaptive player (the learned chooser)."""
    from overcooked_pz.layout import load_layout
    from overcooked_pz.rules import initial_state

    out = []
    for name in layouts:
        layout = load_layout(name)
        state = initial_state(layout)
        for partner in PARTNERS:
            model = PartnerModel(partner)
            scores = check_strategies(layout, state, 0, model, StrategyCheckConfig(seeds=seeds), adaptive, 0)
            row = start_features(layout, state, 0, model.follows_instructions)[0].tolist()
            out.append({"layout": name, "partner": partner, "scores": dict(scores.scores), "row": row})
        if on_layout is not None:
            on_layout(name)
    return out


def fit_strategy_model(examples: Sequence[Mapping[str, Any]], ridge: float) -> StrategyModel:
    """One ridge regression per strategy of its score minus adaptive play's (a strategy not
    checked for an example, asking a partner that does not listen, is left out of its fit)."""
    x = np.asarray([e["row"] for e in examples], np.float64)
    mean, scale = x.mean(axis=0), x.std(axis=0) + 1e-6
    z = np.c_[(x - mean) / scale, np.ones(len(x))]
    weights = []
    for name in STRATEGIES:
        y = np.asarray([e["scores"].get(name, np.nan) - e["scores"]["adaptive"] for e in examples])
        ok = ~np.isnan(y)
        penalty = ridge * np.eye(z.shape[1])
        penalty[-1, -1] = 0.0  # the intercept is not shrunk
        a = z[ok]
        weights.append(np.linalg.solve(a.T @ a + penalty, a.T @ y[ok]) if ok.any() else np.zeros(z.shape[1]))
    return StrategyModel(mean, scale, np.asarray(weights), ridge)


def rule_regret(examples: Sequence[Mapping[str, Any]], picks: Sequence[str]) -> dict[str, Any]:
    """How the strategies ``picks`` (one per example) did: how often one was a best strategy (n,
    Wilson interval) and the mean points per game below the best (regret)."""
    regrets = [max(e["scores"].values()) - e["scores"][p] for e, p in zip(examples, picks)]
    return rule_figures([r == 0 for r in regrets], regrets)


def leave_one_layout_out(examples: Sequence[Mapping[str, Any]], ridge: float) -> dict[str, Any]:
    """The model's figures when every layout is predicted by a model fitted without it."""
    picks = [""] * len(examples)
    for name in sorted({e["layout"] for e in examples}):
        model = fit_strategy_model([e for e in examples if e["layout"] != name], ridge)
        for i, e in enumerate(examples):
            if e["layout"] == name:
                picks[i] = model.pick(np.asarray(e["row"]), PartnerModel(e["partner"]).follows_instructions).best
    return rule_regret(examples, picks)


def train_strategy_model(examples: Sequence[Mapping[str, Any]]) -> tuple[StrategyModel | None, dict[str, Any]]:
    """Pick the ridge strength by leave-one-layout-out regret, fit on every example, and report the
    held-out figures beside the trivial rules. A model whose held-out regret is no better than
    always playing adaptively is not kept (None: the chooser plays adaptively)."""
    trials = {str(r): leave_one_layout_out(examples, r) for r in RIDGE}
    ridge = min(RIDGE, key=lambda r: (trials[str(r)]["regret"], -r))
    rules = [n for n in ("adaptive", "greedy", "stay", "park") if all(n in e["scores"] for e in examples)]
    trivial = {f"always_{n}": rule_regret(examples, [n] * len(examples)) for n in rules}
    kept = trials[str(ridge)]["regret"] < trivial["always_adaptive"]["regret"]
    summary = {
        "examples": len(examples),
        "ridge": ridge,
        "leave_one_layout_out": trials,
        "trivial": trivial,
        "kept": kept,
    }
    return (fit_strategy_model(examples, ridge) if kept else None), summary


__all__ = [
    "StrategyModel",
    "fit_strategy_model",
    "leave_one_layout_out",
    "rule_regret",
    "strategy_examples",
    "train_strategy_model",
]
