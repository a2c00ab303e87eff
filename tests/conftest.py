"""Shared test helpers: the one test play loop, the CLI in a subprocess, the hand-made kitchens
several files use, and the stand-in chooser. Test modules import these from ``conftest`` (pytest
puts this folder on ``sys.path``); no test module imports another."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from overcooked_pz.clock import ClockSpec, PausedClock, make_clock
from overcooked_pz.layout import Layout
from overcooked_pz.layout.files import layout_from_yaml_dict
from overcooked_pz.policy import Message, Policy, exchange_messages
from overcooked_pz.rules import initial_state, step
from overcooked_pz.state import Item, OvercookedState

REPO = Path(__file__).resolve().parents[1]
TESTS = REPO / "tests"


# ------------------------------------------------------------------ the play loop


@dataclass(frozen=True)
class Episode:
    """One played game: its score, every state (the start first, so ``ticks + 1``), every joint
    action, and every message delivered as ``(tick, sender index, message)``."""

    score: float
    states: tuple[OvercookedState, ...]
    actions: tuple[tuple[int, ...], ...]
    messages: tuple[tuple[int, int, Message], ...]


def play(
    layout: Layout,
    policies: Sequence[Policy],
    ticks: int,
    *,
    seeds: Sequence[int] | None = None,
    state: OvercookedState | None = None,
    clock: ClockSpec | None = None,
    reset: bool = True,
    on_tick: Callable[[int, OvercookedState, tuple[int, ...]], None] | None = None,
) -> Episode:
    """Play ``ticks`` ticks as the harness does: every policy acts on the same state, messages are
    delivered each tick, then the kitchen steps. ``seeds``: each player's reset seed (default: its
    index); ``reset=False`` keeps policies the caller has reset (and, say, sent a message);
    ``clock``: a latency clock per player (default: paused); ``on_tick(t, state, actions)`` runs
    after the players act, before the kitchen steps."""
    if reset:
        for i, policy in enumerate(policies):
            policy.reset(layout, i, i if seeds is None else seeds[i])
    clocks = [make_clock(clock, p.stats, seed=i) if clock else PausedClock(p.stats) for i, p in enumerate(policies)]
    state = initial_state(layout) if state is None else state
    score, states, actions, messages = 0.0, [state], [], []
    for t in range(ticks):
        joint = tuple(p.act(state, c) for p, c in zip(policies, clocks))
        if on_tick is not None:
            on_tick(t, state, joint)
        messages += [(t, sender, m) for sender, m in exchange_messages(policies)]
        state, info = step(layout, state, joint, with_events=False)
        score += info.sparse
        states.append(state)
        actions.append(joint)
        for c in clocks:
            c.advance()
    return Episode(score, tuple(states), tuple(actions), tuple(messages))


# ------------------------------------------------------------------ the command line


def run_cli(*args: str, cwd: Path | None = None, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    """``python -m overcooked_pz ARGS`` in a subprocess (the repository and this folder importable,
    for the test plugins)."""
    path = [str(REPO), str(TESTS), *filter(None, [os.environ.get("PYTHONPATH")])]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(path)}
    return subprocess.run(
        [sys.executable, "-m", "overcooked_pz", *args],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


# ------------------------------------------------------------------ hand-made kitchens

LIVE_ROW = layout_from_yaml_dict({"name": "live_row", "grid": "XXXPXXX\nX2 1  X\nXOX XDX\nXXXSXXX"})
"""A one-wide row with a pocket under the robot (3, 2); the pot (3, 0) has one stand cell (3, 1)."""


def live_row_state(robot: tuple[int, int], human: tuple[int, int], human_held: str | None = None) -> OvercookedState:
    """:data:`LIVE_ROW` with the robot and the human moved (the human holding ``human_held``)."""
    s = initial_state(LIVE_ROW)
    held = None if human_held is None else Item(human_held)
    players = (replace(s.players[0], position=robot), replace(s.players[1], position=human, held=held))
    return s.with_players(players)


# ------------------------------------------------------------------ stand-in chooser


@dataclass
class Prefers:
    """A stand-in chooser: always the first candidate of one kind (else the first); ``strategy``:
    a strategy model asked with zero features. ``contexts``: what each decision was told."""

    kind: str
    strategy: Any = None
    contexts: list[Any] | None = None

    def choose(self, layout: Any, state: Any, robot: int, pool: list, context: Any) -> Any:
        from monta.chooser import ChooserDecision

        if self.contexts is not None:
            self.contexts.append(context)
        pick = next((c for c in pool if c.kind == self.kind), pool[0])
        return ChooserDecision(pick, tuple(float(c is pick) for c in pool), 0.0)

    def pick_strategy(self, layout: Any, state: Any, robot: int, listens: bool) -> Any:
        from monta.strategy_check import StrategyScores

        if self.strategy is None:
            return StrategyScores("adaptive", {})
        return self.strategy.pick(np.zeros(2), listens)
