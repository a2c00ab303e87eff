"""Fitting the human-paced greedy partner (:mod:`baselines.humanlike`) to the TRAIN games.

A small grid search by log-likelihood of the people's actions, per layout (and one ``global``
fit over all five for other kitchens). For each ``reaction_delay`` x ``prefer`` the pace-free
agent (no stays, no noise) is run once over the recorded states of both seats; its planned action
then gives the likelihood of every ``stay_moving`` x ``stay_still`` x ``noise`` in closed form
(four counts per pose condition), so the fine grid costs nothing. ``tempo`` stays 1 (it scales
what the stay probabilities already fit). Only train games are read: the likeness table
evaluates the fit on the test games.
"""

from __future__ import annotations

import itertools
import json
import math
from collections import Counter
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from baselines.humanlike import FIT_FILE, PREFERENCES, HumanPacedGreedy
from overcooked_pz import human_data
from overcooked_pz.constants import ACTION_STAY, NUM_ACTIONS
from overcooked_pz.human_data import HumanGame

DELAYS = (0, 1, 2)
STAY_GRID = tuple(round(0.05 * k, 2) for k in range(20))
NOISE_GRID = (0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8)

Counts = Counter  # (changed, human_stays, planned_stays, human == planned) -> ticks


def planned_counts(games: Sequence[HumanGame], delay: int, prefer: str, on_game: Callable[[], None] | None = None) -> Counts:
    """Run the pace-free agent over the games' recorded states and count the four cases of
    (person stays?, agent planned stay?, same action?) by whether the agent's pose just changed."""
    counts: Counts = Counter()
    for game in games:
        for seat in range(len(game.actions[0])):
            agent = HumanPacedGreedy(
                stay_moving=0.0, stay_still=0.0, tempo=1.0, noise=0.0, reaction_delay=delay, prefer=prefer,
                old_dynamics=True,
            )
            agent.reset(game.kitchen, seat, seed=seat)
            pose = None
            for t, state in enumerate(game.states[: game.ticks]):
                planned = agent.act(state)
                me = state.players[seat]
                now = (me.position, me.orientation, None if me.held is None else me.held.name)
                changed = pose is not None and now != pose
                pose = now
                human = game.actions[t][seat]
                counts[(changed, human == ACTION_STAY, planned == ACTION_STAY, human == planned)] += 1
        if on_game is not None:
            on_game()
    return counts


def log_likelihood(counts: Counts, stay_moving: float, stay_still: float, noise: float) -> float:
    """Mean log-likelihood per tick of the paced agent with these parameters (closed form)."""
    total, n = 0.0, 0
    for (changed, h_stay, p_stay, same), k in counts.items():
        stay = stay_moving if changed else stay_still
        go = 1.0 - stay
        if h_stay and p_stay:
            p = (1 - noise) + noise / NUM_ACTIONS
        elif h_stay:
            p = (1 - noise) * (1 - go) + noise / NUM_ACTIONS
        elif same:
            p = (1 - noise) * go + noise / NUM_ACTIONS
        else:
            p = noise / NUM_ACTIONS
        total += k * math.log(p) if p > 0 else -math.inf
        n += k
    return total / n if n else -math.inf


def best_pace(counts: Counts) -> tuple[float, dict[str, float]]:
    """The best (``stay_moving``, ``stay_still``, ``noise``) on the grid, with its log-likelihood."""
    best = (-math.inf, {})
    for sm, ss, nz in itertools.product(STAY_GRID, STAY_GRID, NOISE_GRID):
        ll = log_likelihood(counts, sm, ss, nz)
        if ll > best[0]:
            best = (ll, {"stay_moving": sm, "stay_still": ss, "noise": nz})
    return best


def fit(
    layouts: Sequence[str] = human_data.LAYOUTS,
    delays: Sequence[int] = DELAYS,
    prefers: Sequence[str] = PREFERENCES,
    on_game: Callable[[], None] | None = None,
) -> dict[str, Any]:
    """The fit file's content: per layout and ``global``, the best parameters and their train
    log-likelihood, plus every grid point's best log-likelihood (so the choice can be checked)."""
    per: dict[str, dict[tuple[int, str], Counts]] = {}
    for layout in layouts:
        games = human_data.load_games(layout, "train")
        per[layout] = {(d, p): planned_counts(games, d, p, on_game) for d in delays for p in prefers}
    out: dict[str, Any] = {"split": "train", "grid": {}, "layouts": {}}
    for name in [*layouts, "global"]:
        table = {}
        for d, p in itertools.product(delays, prefers):
            counts = per[name][(d, p)] if name != "global" else sum((per[x][(d, p)] for x in layouts), Counter())
            ll, pace = best_pace(counts)
            table[(d, p)] = (ll, pace, sum(counts.values()))
        (d, p), (ll, pace, ticks) = max(table.items(), key=lambda kv: kv[1][0])
        out["layouts"][name] = {**pace, "tempo": 1.0, "reaction_delay": d, "prefer": p, "train_ll": round(ll, 4),
                                "train_ticks": ticks}
        out["grid"][name] = {f"delay={d},prefer={p}": round(v[0], 4) for (d, p), v in table.items()}
    return out


def write_fit(result: dict[str, Any], path: Path = FIT_FILE) -> Path:
    path.write_text(json.dumps(result, indent=1, sort_keys=True) + "\n")
    return path


__all__ = ["DELAYS", "NOISE_GRID", "STAY_GRID", "best_pace", "fit", "log_likelihood", "planned_counts", "write_fit"]
