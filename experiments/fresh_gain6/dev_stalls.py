"""DEVELOPMENT ONLY (the sixth stop's diagnosis): does GA+bc stall on the five classic layouts, and does
stepping aside after a stall pay? (bc: the stand-in cloned from the 2019 *train* games, never the proxies.)

A stall: both players on the same cells, next to each other, for at least ``K`` ticks. The step-aside
robot is GA that, after ``K`` such ticks, plays the project's ``step_aside`` move (or waits) for ``N``
ticks. Run: ``taskset -c 1 nice -n 10 python experiments/fresh_gain6/dev_stalls.py``.
"""

from __future__ import annotations

from typing import Any

from overcooked_pz.adaptation.candidates import step_aside
from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.layout import load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state
from overcooked_pz.state import OvercookedState

LAYOUTS = ("cramped_room", "asymmetric_advantages", "coordination_ring", "forced_coordination", "counter_circuit_o_1order")
K, N = 5, 3


def _adjacent_and_still(a: OvercookedState, b: OvercookedState) -> bool:
    still = all(a.players[i].position == b.players[i].position for i in (0, 1))
    (x0, y0), (x1, y1) = b.players[0].position, b.players[1].position
    return still and abs(x0 - x1) + abs(y0 - y1) == 1


def stalls(states: list[OvercookedState]) -> tuple[int, int]:
    """(stretches of >= K still adjacent ticks, ticks in them)."""
    count = ticks = run = 0
    for a, b in zip(states, states[1:]):
        if _adjacent_and_still(a, b):
            run += 1
            continue
        if run >= K:
            count, ticks = count + 1, ticks + run
        run = 0
    if run >= K:
        count, ticks = count + 1, ticks + run
    return count, ticks


class StepAside(Policy):
    """GA that steps aside (``how='aside'``) or waits (``'wait'``) for N ticks after a K-tick stall."""

    def __init__(self, how: str, k: int = K, n: int = N) -> None:
        super().__init__()
        self.greedy, self.how, self.k, self.n = make_policy("greedy"), how, k, n

    def reset(self, layout: Any, index: int, seed: int | None = None) -> None:
        self.greedy.reset(layout, index, seed)
        self.layout, self.index, self.prev, self.run, self.left = layout, index, None, 0, 0

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        action = self.greedy.act(state, clock)
        if self.prev is not None and _adjacent_and_still(self.prev, state):
            self.run += 1
        else:
            self.run = 0
        self.prev = state
        if self.run >= self.k and self.left == 0:
            self.left, self.run = self.n, 0
        if self.left == 0:
            return action
        self.left -= 1
        if self.how == "wait":
            return ACTION_STAY
        move = step_aside(self.layout, state, self.index)
        return action if move is None else move


def play(layout_name: str, robot: Policy, seed: int) -> tuple[float, list[OvercookedState]]:
    layout = load_layout(layout_name)
    bc = make_policy("bc")
    robot.reset(layout, 0, seed)
    bc.reset(layout, 1, seed)
    game = rollout(layout, initial_state(layout), [robot, bc], 400, record=True)
    return game.score, [*game.states, game.final]


def main() -> None:
    for name in LAYOUTS:
        for seed in (0, 1):
            score, states = play(name, make_policy("greedy"), seed)
            count, ticks = stalls(states)
            print(f"{name} seed {seed}: GA+bc {score:.0f}, {count} stalls >= {K} ticks, {ticks} ticks stalled", flush=True)
    for name in ("cramped_room", "coordination_ring"):
        for how in ("aside", "wait"):
            ga = [play(name, make_policy("greedy"), s)[0] for s in range(6)]
            aside = [play(name, StepAside(how), s)[0] for s in range(6)]
            print(f"{name} (6 seeds): GA {sum(ga) / 6:.1f}, step-{how} after {K} {sum(aside) / 6:.1f}", flush=True)


if __name__ == "__main__":
    main()
