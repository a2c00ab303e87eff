"""The learned chooser's training moments: live decisions of MonTA-oracle games, labelled by simulation.

:func:`harvest_moments` plays MonTA-oracle (counterfactual decisions, the strategy check off) with
each partner model on each layout and seed. Every decision it takes is a moment: the candidate list
it simulated, each candidate's feature row (:func:`~monta.features.candidate_rows.feature_rows`, what the
chooser will see: no look-ahead) and the simulation's verdict (the best candidate and every
candidate's reward over the horizon). With probability ``explore`` the robot then plays a random
candidate instead of the best, so the moments also cover the states a chooser that errs gets into
(the chooser is evaluated in its own games, not the oracle's). Exact repeats (same layout, state,
candidates) are kept once. Moments are only harvested on the layouts named, so a chooser trained on
them records those layouts and :mod:`overcooked_pz.harness.heldout` refuses a sweep that evaluates
it on any of them.
"""

from __future__ import annotations

import hashlib
import json
import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from monta.features.candidate_rows import Context, feature_rows
from monta.strategy.simulate import play_forward
from overcooked_pz.adaptation.evaluate.metrics import wilson
from overcooked_pz.layout import load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.rules import initial_state
from overcooked_pz.state import OvercookedState

PARTNERS = ("greedy", "instructable")


@dataclass(frozen=True)
class Moment:
    """One labelled decision: ``rows`` (one per candidate), the index of the simulated best, each
    candidate's simulated reward and kind, and where it came from."""

    layout: str
    partner: str
    seed: int
    tick: int
    rows: np.ndarray
    best: int
    rewards: tuple[float, ...]
    kinds: tuple[str, ...]
    key: str

    def to_dict(self) -> dict[str, Any]:
        return {
            "layout": self.layout,
            "partner": self.partner,
            "seed": self.seed,
            "tick": self.tick,
            "rows": np.round(self.rows.astype(np.float64), 5).tolist(),
            "best": self.best,
            "rewards": list(self.rewards),
            "kinds": list(self.kinds),
            "key": self.key,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Moment:
        rows = np.asarray(data["rows"], np.float32)
        return cls(
            data["layout"],
            data["partner"],
            int(data["seed"]),
            int(data["tick"]),
            rows,
            int(data["best"]),
            tuple(data["rewards"]),
            tuple(data["kinds"]),
            data["key"],
        )


def rule_figures(hits: Sequence[bool], regrets: Sequence[float]) -> dict[str, Any]:
    """How a picking rule did on ``n`` labelled examples: how often it picked a best option (with
    its Wilson 95% interval) and the mean it gave up against the best (regret)."""
    n, k = len(hits), sum(bool(h) for h in hits)
    return {
        "n": n,
        "agree": k / n if n else 0.0,
        "interval": wilson(k, n),
        "regret": float(np.mean(regrets)) if n else 0.0,
    }


def write_whole(path: str | Path, text: str) -> None:
    """Write ``text`` through a temporary file and a rename, so a crash leaves no half file."""
    path = Path(path)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(text)
    tmp.replace(path)


def save_moments(moments: Sequence[Moment], path: str | Path) -> None:
    """Write moments as JSON lines (:func:`write_whole`)."""
    write_whole(path, "".join(json.dumps(m.to_dict()) + "\n" for m in moments))


def load_moments(path: str | Path) -> list[Moment]:
    return [Moment.from_dict(json.loads(line)) for line in Path(path).read_text().splitlines() if line.strip()]


def _recorder(explore: float, seed: int, sink: list[Moment], meta: dict[str, Any], student: Any = None) -> Any:
    """What a MonTA-oracle plays of each landed decision (:attr:`monta.decide.simulate.SimulateDecider.pick`)
    while it records the decision as a :class:`Moment` (and sometimes explores); with a
    ``student`` chooser it plays the student's pick instead of the simulation's."""
    rng = random.Random(seed)

    def pick(decider: Any, state: OvercookedState, label: Any) -> Any:
        seat, memory = decider.seat, decider.memory
        pool = [o.candidate for o in label.outcomes]
        listens = decider.config.partner.follows_instructions
        context = Context(memory.stalled, listens, memory.incumbent())
        rows = feature_rows(seat.layout, state, seat.index, pool, context)
        text = f"{meta['layout']}|{state.to_dict()}|{[str(c) for c in pool]}|{context.incumbent}"
        key = hashlib.sha1(text.encode()).hexdigest()[:16]
        sink.append(
            Moment(
                meta["layout"],
                meta["partner"],
                meta["seed"],
                state.timestep,
                rows,
                pool.index(label.best),
                tuple(o.reward for o in label.outcomes),
                tuple(c.kind for c in pool),
                key,
            )
        )
        chosen = label.best if student is None else pool[int(np.argmax(student.scores(rows)))]
        return rng.choice(pool) if rng.random() < explore else chosen

    return pick


def play_and_record(
    player: type,
    layout_name: str,
    partner: str,
    seed: int,
    *,
    horizon: int = 400,
    explore: float = 0.25,
    cf_horizon: int = 100,
    student: Any = None,
) -> list[Moment]:
    """The moments of one game of ``player`` (:class:`monta.agent.MonTA`) as MonTA-oracle (see the
    module docstring); ``student``: a
    :class:`~monta.training.chooser.LearnedChooser` whose picks are played (the states it gets into)."""
    layout = load_layout(layout_name)
    sink: list[Moment] = []
    meta = {"layout": layout_name, "partner": partner, "seed": seed}
    robot = player(decide="simulate", strategy="none", allow_oracle=True, horizon=cf_horizon, partner=partner)
    robot.decide.pick = _recorder(explore, seed, sink, meta, student)
    human = make_policy(partner)
    robot.reset(layout, 0, seed)
    human.reset(layout, 1, seed * 1000 + 1)
    play_forward(layout, initial_state(layout), robot, human, 0, horizon, old_dynamics=False)
    return sink


def harvest_moments(
    player: type,
    layouts: Sequence[str],
    seeds: Sequence[int],
    partners: Sequence[str] = PARTNERS,
    *,
    explore: float = 0.25,
    horizon: int = 400,
    student: Any = None,
    on_game: Callable[[str, int], None] | None = None,
) -> list[Moment]:
    """Every distinct moment of the games on ``layouts`` x ``partners`` x ``seeds``; ``on_game``
    is called after each game (layout, moments so far) for a progress display."""
    seen: set[str] = set()
    out: list[Moment] = []
    for name in layouts:
        for partner in partners:
            for seed in seeds:
                moments = play_and_record(
                    player, name, partner, seed, horizon=horizon, explore=explore, student=student
                )
                for m in moments:
                    if m.key not in seen:
                        seen.add(m.key)
                        out.append(m)
                if on_game is not None:
                    on_game(name, len(out))
    return out


__all__ = [
    "PARTNERS",
    "Moment",
    "harvest_moments",
    "load_moments",
    "play_and_record",
    "rule_figures",
    "save_moments",
    "write_whole",
]
