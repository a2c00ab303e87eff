"""Fitting the human-paced greedy partner (:mod:`baselines.humanlike`) to the TRAIN games.

A small grid search by log-likelihood of the people's actions, per layout, constrained to paces
whose pair scores like the people in 400 ticks (and a ``global`` fit, the per-layout ones
averaged, for other kitchens). For each ``reaction_delay`` x ``prefer`` the pace-free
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
from overcooked_pz.errors import UserError
from overcooked_pz.harness.intervals import bootstrap_interval
from overcooked_pz.human_data import HumanGame
from overcooked_pz.likeness import SCORE_TICKS, play_from_start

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


def best_pace(counts: Counts, noises: Sequence[float] = NOISE_GRID) -> tuple[float, dict[str, float]]:
    """The best (``stay_moving``, ``stay_still``, ``noise``) on the grid, with its log-likelihood."""
    best: tuple[float, dict[str, float]] = (-math.inf, {})
    for sm, ss, nz in itertools.product(STAY_GRID, STAY_GRID, noises):
        ll = log_likelihood(counts, sm, ss, nz)
        if ll > best[0]:
            best = (ll, {"stay_moving": sm, "stay_still": ss, "noise": nz})
    return best


def candidates(counts: Counts) -> list[tuple[float, dict[str, float]]]:
    """Paces to try in play, best likelihood first: for each noise level up to 0.4, the best stays,
    then the stays lowered by 0.1 at a time (a faster partner, a little less likely)."""
    out = []
    for noise in [n for n in NOISE_GRID if n <= 0.4]:
        _, pace = best_pace(counts, (noise,))
        for k in range(6):
            sm = max(0.0, round(pace["stay_moving"] - 0.1 * k, 2))
            ss = max(0.0, round(pace["stay_still"] - 0.1 * k, 2))
            out.append((log_likelihood(counts, sm, ss, noise), {"stay_moving": sm, "stay_still": ss, "noise": noise}))
    return sorted(out, key=lambda c: -c[0])


def pair_score(games: Sequence[HumanGame], pace: dict[str, Any]) -> float:
    """Mean score of two paced agents from each game's start, 400 ticks, 2019 rules, seed 0."""

    def make() -> HumanPacedGreedy:
        return HumanPacedGreedy(old_dynamics=True, tempo=1.0, **pace)

    return sum(play_from_start((make, make), g, SCORE_TICKS) for g in games) / len(games)


def fit(
    layouts: Sequence[str] = human_data.LAYOUTS,
    delays: Sequence[int] = DELAYS,
    prefers: Sequence[str] = PREFERENCES,
    on_game: Callable[[], None] | None = None,
) -> dict[str, Any]:
    """The fit file's content. Per layout: the ``reaction_delay`` x ``prefer`` of best likelihood,
    then, of the paces of :func:`candidates` in order of likelihood, the first whose pair scores in
    400 ticks at least the lower end of the people's 95% interval on the same train games (the
    likeliest pace alone is too slow to cook: the score is part of being like people); ``global``:
    the per-layout choices averaged. Every grid point's best likelihood is kept for checking."""
    out: dict[str, Any] = {"split": "train", "grid": {}, "layouts": {}, "likeliest": {}}
    chosen = []
    for layout in layouts:
        games = human_data.load_games(layout, "train")
        per = {(d, p): planned_counts(games, d, p, on_game) for d in delays for p in prefers}
        table = {key: best_pace(counts) for key, counts in per.items()}
        (d, p), (ll, pace) = max(table.items(), key=lambda kv: kv[1][0])
        out["grid"][layout] = {f"delay={k[0]},prefer={k[1]}": round(v[0], 4) for k, v in table.items()}
        out["likeliest"][layout] = {**pace, "reaction_delay": d, "prefer": p, "train_ll": round(ll, 4)}
        people = [float(g.score_until(SCORE_TICKS)) for g in games]
        floor = bootstrap_interval(people)[0]
        tried = []
        for cand_ll, cand in candidates(per[(d, p)]):
            full = {**cand, "reaction_delay": d, "prefer": p}
            score = pair_score(games, full)
            tried.append((score, cand_ll, full))
            if score >= floor:
                break
        score, cand_ll, full = next((t for t in tried if t[0] >= floor), max(tried, key=lambda t: t[0]))
        out["layouts"][layout] = {**full, "tempo": 1.0, "train_ll": round(cand_ll, 4), "train_score400": score,
                                  "people_score400": round(sum(people) / len(people), 1),
                                  "people_score400_lo": round(floor, 1), "tried": len(tried)}
        chosen.append(full)
    mean = {k: round(sum(c[k] for c in chosen) / len(chosen) * 20) / 20 for k in ("stay_moving", "stay_still", "noise")}
    delay = Counter(c["reaction_delay"] for c in chosen).most_common(1)[0][0]
    prefer = Counter(c["prefer"] for c in chosen).most_common(1)[0][0]
    out["layouts"]["global"] = {**mean, "tempo": 1.0, "reaction_delay": delay, "prefer": prefer}
    return out


def write_fit(result: dict[str, Any], path: Path = FIT_FILE) -> Path:
    try:
        path.write_text(json.dumps(result, indent=1, sort_keys=True) + "\n")
    except OSError as exc:
        raise UserError(f"{path}: cannot write the fit: {exc.strerror or exc}; pass --out FILE") from None
    return path


__all__ = ["DELAYS", "NOISE_GRID", "STAY_GRID", "best_pace", "fit", "log_likelihood", "planned_counts", "write_fit"]
