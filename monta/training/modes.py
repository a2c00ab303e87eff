"""The mode model: how many points parking wins over working for the rest of the game, learned.

``overcooked-pz train-modes --out DIR`` generates its training kitchens from its own generator
seeds (:data:`TRAIN_GROUPS`, never the evaluation ones), writes them to ``DIR/kitchens/``,
harvests counterfactual forks on them (:mod:`monta.training.mode_data`; ``DIR/forks.jsonl``,
appended game by game, so a rerun resumes), fits a ridge regression on structured terms
(:data:`~monta.features.modes.DESIGN`; a small network overfitted the few kitchens: its val
error was above a constant's) and picks on the val kitchens the gate of the switch: the margin
the predicted gain of switching must pass, the one whose switches won the most points on the val
forks (no margin wins any: the switch is gated off). ``DIR/mode_model.json`` holds the weights
and the gate, ``DIR/provenance.json`` the kitchen files learned from, so a sweep refuses any
fresh kitchen that is a twin of one (:func:`overcooked_pz.harness.fresh.generate_kitchens`).
"""

from __future__ import annotations

import json
import logging
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from monta.features.modes import DESIGN, FEATURES, design
from monta.training.mode_data import TRAIN_PARTNERS, Fork, as_arrays, data_game
from overcooked_pz.errors import UserError
from overcooked_pz.harness.fresh import draw_kitchens, forbidden_kitchens
from overcooked_pz.harness.heldout import Provenance, write_provenance
from overcooked_pz.json_io import read_json
from overcooked_pz.layout import load_layout
from overcooked_pz.progress import Progress

logger = logging.getLogger(__name__)

MODEL_FILE = "mode_model.json"
FORKS_FILE = "forks.jsonl"
FORMAT = "monta.mode_model"
TRAIN_GROUPS: tuple[Mapping[str, Any], ...] = (
    {"seed": 28901, "count": 16, "fluency": (0.23, 0.40), "size": (9, 7), "prefix": "modes_low"},
    {"seed": 28902, "count": 6, "fluency": (0.40, 0.50), "size": (9, 7), "prefix": "modes_mid"},
    {"seed": 28903, "count": 8, "fluency": (0.50, 0.67), "size": (8, 6), "prefix": "modes_high"},
)
"""The training kitchens' generator groups (seeds no evaluation config uses)."""
VAL_EVERY = 4
"""Every 4th kitchen of each group is a val kitchen (picks the gate, never fitted on)."""
MARGINS = (0.0, 5.0, 10.0, 15.0, 20.0, 30.0, 40.0)
"""The gate margins (points) tried on the val forks."""


@dataclass(frozen=True)
class ModeModel:
    """A ridge regression predicting ``park - work`` (points over the rest of the game) from the
    :data:`~monta.features.modes.DESIGN` terms, and the switch's gate (``margin``: None when no
    margin won points on the val kitchens)."""

    beta: np.ndarray
    margin: float | None
    summary: Mapping[str, Any] = field(default_factory=dict)
    first_beta: np.ndarray | None = None
    """The first tick's terms (:func:`first_pick_labels`); None: :attr:`beta`'s."""

    def predict(self, x: np.ndarray) -> np.ndarray:
        """Predicted points parking wins over working, per feature row of ``x`` (or for one vector)."""
        return design(x) @ self.beta

    def first_value(self, x: np.ndarray) -> float:
        """The first tick's value of parking first over working first, for the start features ``x``."""
        beta = self.beta if self.first_beta is None else self.first_beta
        return float((design(x) @ beta)[0])

    def to_dict(self) -> dict[str, Any]:
        first = None if self.first_beta is None else self.first_beta.tolist()
        return {"format": FORMAT, "features": list(FEATURES), "design": list(DESIGN), "beta": self.beta.tolist(),
                "first_beta": first, "margin": self.margin, "summary": dict(self.summary)}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str) -> ModeModel:
        if not isinstance(data, Mapping) or data.get("format") != FORMAT:
            got = data.get("format") if isinstance(data, Mapping) else type(data).__name__
            raise UserError(f"{where}: field format: expected {FORMAT!r}, got {got!r}")
        for key, names in (("features", FEATURES), ("design", DESIGN)):
            if list(data.get(key) or []) != list(names):
                raise UserError(f"{where}: field {key}: trained on other terms than this version's; retrain it")
        vectors = {}
        for key in ("beta", "first_beta"):
            if key == "first_beta" and data.get(key) is None:
                vectors[key] = None
                continue
            try:
                vectors[key] = np.asarray(data[key], dtype=np.float64)
            except (KeyError, TypeError, ValueError) as exc:
                raise UserError(f"{where}: field {key}: not a list of numbers ({type(exc).__name__}: {exc})") from None
            if vectors[key].shape != (len(DESIGN),) or not np.isfinite(vectors[key]).all():
                raise UserError(f"{where}: field {key}: expected {len(DESIGN)} finite numbers, got shape {vectors[key].shape}")
        margin = data.get("margin")
        if margin is not None and (isinstance(margin, bool) or not isinstance(margin, (int, float))):
            raise UserError(f"{where}: field margin: expected a number of points or null, got {margin!r}")
        return cls(vectors["beta"], None if margin is None else float(margin), dict(data.get("summary") or {}),
                   vectors["first_beta"])


def load_mode_model(folder: str | Path, where: str = "monta.mode_model.path") -> ModeModel:
    """The model saved in ``folder`` (one line when it is missing or not one)."""
    path = Path(folder) / MODEL_FILE
    if not path.is_file():
        raise UserError(f"{where}: {path} does not exist; train it with overcooked-pz train-modes --out {folder}")
    return ModeModel.from_dict(read_json(path, "a mode model (overcooked-pz train-modes)"), f"{where}: {path}")


RIDGE = 1.0
"""The ridge penalty (relative to the mean sample weight)."""


def fit(x: np.ndarray, y: np.ndarray, weights: np.ndarray | None = None, ridge: float = RIDGE) -> ModeModel:
    """Weighted ridge regression of ``y`` on the design terms of ``x`` (no intercept: nothing is
    won with no game left)."""
    w = np.ones(len(y)) if weights is None else np.asarray(weights, dtype=np.float64)
    terms = design(x)
    gram = terms.T @ (w[:, None] * terms) + ridge * float(w.mean()) * np.eye(terms.shape[1])
    return ModeModel(np.linalg.solve(gram, terms.T @ (w * y)), None)


CORRECTED_SHARE = 0.1
"""Share of a mistaken park's cost the first pick counts: the switch corrects it after one window
(40 of 400 ticks). A mistaken first work costs all of it: the training forks show switching to
park mid-game rarely pays (the partner has settled into its routes, the robot holds items)."""


def first_pick_labels(forks: Sequence[Fork]) -> np.ndarray:
    """The first tick's labels: what parking first wins, a loss counted at :data:`CORRECTED_SHARE`."""
    y = np.asarray([f.label for f in forks], dtype=np.float64)
    return np.where(y > 0, y, CORRECTED_SHARE * y)


SCRIPTED = ("greedy",)
"""Training partners that are scripts; the rest are humanlike. Each kind weighs half in the fit,
so the first tick's pick (made before the partner has shown which it is) is not the mix's
majority by construction (5 humanlike members against 1 script)."""


def partner_weights(forks: Sequence[Fork]) -> np.ndarray:
    """Per fork: half the total weight to the scripted partners' forks, half to the humanlike ones'."""
    scripted = np.asarray([f.partner in SCRIPTED for f in forks])
    n_scripted, n_human = max(1, int(scripted.sum())), max(1, int((~scripted).sum()))
    return np.where(scripted, 0.5 / n_scripted, 0.5 / n_human)


def switch_gain(model: ModeModel, forks: Sequence[Fork], margin: float) -> float:
    """Points won per fork (after tick 0; scripted and humanlike partners weighing half each) by
    switching wherever the predicted gain of the other mode passes ``margin``: the true
    rest-of-game difference of each switch made."""
    later = [f for f in forks if f.timestep > 0]
    if not later:
        return 0.0
    x, y = as_arrays(later)
    sign = np.asarray([1.0 if f.mode == "work" else -1.0 for f in later])  # gain of the other mode
    switch = sign * model.predict(x) > margin
    return float((partner_weights(later) * sign * y * switch).sum())


def choose_margin(model: ModeModel, val: Sequence[Fork]) -> tuple[float | None, dict[str, float]]:
    """The margin whose switches win the most on ``val``; None (gated off) when none wins points."""
    gains = {f"{m:g}": switch_gain(model, val, m) for m in MARGINS}
    best = max(MARGINS, key=lambda m: gains[f"{m:g}"])
    return (best if gains[f"{best:g}"] > 0 else None), gains


# ---------------------------------------------------------------- the training run


def training_kitchens(out: Path) -> tuple[list[str], list[str]]:
    """Draw :data:`TRAIN_GROUPS` into ``out/kitchens`` with the sweeps' generator (a twin of a
    shipped kitchen or of another drawn one refused); (train files, val files): every
    :data:`VAL_EVERY`-th kitchen of a group is a val kitchen."""
    groups = [{**g, "fluency": list(g["fluency"]), "size": list(g["size"])} for g in TRAIN_GROUPS]
    drawn = draw_kitchens(groups, out / "kitchens", forbidden_kitchens([]), "train-modes: TRAIN_GROUPS")
    train: list[str] = []
    val: list[str] = []
    seen: dict[int, int] = {}
    for kitchen in drawn:
        k = seen[kitchen.group] = seen.get(kitchen.group, -1) + 1
        (val if k % VAL_EVERY == VAL_EVERY - 1 else train).append(kitchen.path)
    return train, val


def harvest(out: Path, files: Sequence[str], seeds: int, progress: Progress | None = None) -> list[Fork]:
    """Every data game's forks, read from ``out/forks.jsonl`` where already played (resume)."""
    path = out / FORKS_FILE
    done: dict[tuple[str, str, int], list[Fork]] = {}
    if path.is_file():
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            try:
                row = json.loads(line)
            except ValueError:  # a run stopped mid-line: that game is played again
                logger.warning("%s line %d: unreadable (an interrupted run), ignored", path, number)
                continue
            seed = int(row.pop("seed", 0))
            fork = Fork(**{**row, "features": tuple(row["features"]), "scores": tuple(row["scores"])})
            done.setdefault((fork.layout, fork.partner, seed), []).append(fork)
    forks: list[Fork] = []
    with path.open("a", encoding="utf-8") as sink:
        for file in files:
            layout = load_layout(file)
            for partner in TRAIN_PARTNERS:
                for seed in range(seeds):
                    key = (layout.name, partner, seed)
                    if key not in done:
                        done[key] = list(data_game(layout, partner, seed))
                        sink.write("".join(json.dumps({**f.to_dict(), "seed": seed}) + "\n" for f in done[key]))
                        sink.flush()
                    forks.extend(done[key])
                    if progress is not None:
                        progress.update()
    return forks


def train_modes(out: str | Path, seeds: int = 1, progress: bool = True) -> ModeModel:
    """The whole run (see the module docstring); the model saved in ``out``."""
    out = Path(out)
    train_files, val_files = training_kitchens(out)
    games = (len(train_files) + len(val_files)) * len(TRAIN_PARTNERS) * seeds
    bar = Progress.on_stderr(games, unit="games") if progress else None
    train = harvest(out, train_files, seeds, bar)
    val = harvest(out, val_files, seeds, bar)
    if bar is not None:
        bar.close()
    x, y = as_arrays(train)
    model = fit(x, y, weights=partner_weights(train))
    starts = [f for f in train if f.timestep == 0]
    first = fit(as_arrays(starts)[0], first_pick_labels(starts), weights=partner_weights(starts))
    margin, gains = choose_margin(model, val)
    vx, vy = as_arrays(val)
    pred = model.predict(vx)
    summary = {
        "forks": {"train": len(train), "val": len(val)},
        "val_mae": float(np.abs(pred - vy).mean()),
        "val_mae_constant": float(np.abs(np.average(y, weights=partner_weights(train)) - vy).mean()),
        "val_sign_agreement": float(((pred > 0) == (vy > 0)).mean()),
        "ridge": RIDGE,
        "val_switch_gain_by_margin": gains,
        "partners": list(TRAIN_PARTNERS),
        "groups": [{**g, "fluency": list(g["fluency"]), "size": list(g["size"])} for g in TRAIN_GROUPS],
    }
    val_starts = [f for f in val if f.timestep == 0]
    picks = np.asarray([first.first_value(np.asarray(f.features)) > 0 for f in val_starts])
    labels = np.asarray([f.label for f in val_starts])
    summary["val_first_pick_points"] = {  # mean points of the first pick over working first, per partner kind
        kind: float(np.mean(np.where(picks, labels, 0.0)[mask])) if mask.any() else 0.0
        for kind, mask in (("scripted", np.asarray([f.partner in SCRIPTED for f in val_starts])),
                           ("humanlike", np.asarray([f.partner not in SCRIPTED for f in val_starts])))
    }
    model = ModeModel(model.beta, margin, summary, first.beta)
    (out / MODEL_FILE).write_text(json.dumps(model.to_dict()), encoding="utf-8")
    names = {"train": tuple(Path(f).relative_to(out).as_posix() for f in train_files),
             "val": tuple(Path(f).relative_to(out).as_posix() for f in val_files)}
    write_provenance(out, Provenance(layouts=names))
    logger.info("mode model saved to %s (margin %s)", out, margin)
    return model


__all__ = ["FORMAT", "MODEL_FILE", "TRAIN_GROUPS", "ModeModel", "choose_margin", "fit", "load_mode_model",
           "switch_gain", "train_modes"]
