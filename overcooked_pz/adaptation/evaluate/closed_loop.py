"""The path adapter's closed loop: both agents walk, the monitor watches, the adapter gives way.

Both agents follow greedy BFS paths to their goals (replanned every step from where they are,
ignoring each other; the kitchen's movement and collision rule applies, so colliding moves leave
both in place). Every step the monitor is asked; when it says adapt at the path level and no
adaptation is in progress, the path adapter names one agent and a temporary cell. That agent
(the human complies with the instruction) walks there (the oracle's collision-free legs for that
cell when it has them, else partner-blind BFS legs) and waits until the monitor, shown the
agent's committed route on to its goal, says no adaptation is needed; then it walks on. An agent
that reaches its goal's interact cell facing it has finished; after that it steps out of its
partner's way if it must (:func:`~overcooked_pz.planning.adaptation.step_aside`), as the oracle
assumes. Success: both finished within :func:`step_limit` steps.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.interfaces import Monitor, OracleMonitor, OraclePathAdapter, PathAdapter
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.constants import ACTION_INTERACT, ACTION_STAY, DIRECTION_ACTION, DIRECTIONS, Pos
from overcooked_pz.planning import plan_to_cell
from overcooked_pz.planning.adaptation import step_aside
from overcooked_pz.rules import move_players

MONITOR_HZ = 7.0
"""The paper's monitor frequency target (MonTA: "a lightweight Monitor ... at high frequency (7 Hz)")."""
ADAPTER_HZ = 0.5
"""The adapters' target (one plan every two seconds)."""
ADAPTER_EVERY = round(MONITOR_HZ / ADAPTER_HZ)
"""Loop steps (monitor ticks) between two adapter calls: the adapter's slower clock, so an
adapter whose answer cannot be used is asked again 14 steps later, not at every step."""
STEP_SLACK = 2
"""Steps allowed beyond the oracle's own closed-loop makespan (see :func:`step_limit`)."""
UNBOUNDED = 200
"""The step budget of the reference run itself."""


def timed(call: Callable[[], Any]) -> tuple[Any, float]:
    """A call's result and its measured wall time (or the module's own ``latency_s`` when it
    reports a larger one, e.g. a remote model's server time)."""
    start = time.perf_counter()
    result = call()
    wall = time.perf_counter() - start
    return result, max(wall, float(getattr(result, "latency_s", 0.0) or 0.0))


@dataclass(frozen=True)
class LoopResult:
    """One closed-loop rollout: success, steps taken, the allowance, every call's latency, and
    the first give-way the adapter chose (``adapting``, ``temp_cell``)."""

    success: bool
    steps: int
    limit: int
    monitor_latencies: tuple[float, ...] = ()
    adapter_latencies: tuple[float, ...] = ()
    why: str = ""
    trace: tuple[tuple[Pos, Pos], ...] = field(default=(), repr=False)
    instructions: tuple[str, ...] = ()
    """What the path adapter said, call by call (for the instruction-rating study)."""
    choice: tuple[str, Pos] | None = None


def reference_steps(situation: Situation) -> int | None:
    """The oracle's makespan: steps the oracle monitor and oracle path adapter need in this loop
    (None when even they do not finish)."""
    result = closed_loop(situation, OracleMonitor(), OraclePathAdapter(), limit=UNBOUNDED)
    return result.steps if result.success else None


def step_limit(situation: Situation, slack: int = STEP_SLACK, reference: int | None = None) -> int:
    """The allotted steps: the oracle's own makespan (:func:`reference_steps`) plus ``slack``."""
    ref = reference_steps(situation) if reference is None else reference
    return (UNBOUNDED if ref is None else ref) + slack


@dataclass
class _Detour:
    """An adaptation in progress: the cells still to walk to the temporary cell (first: where the
    agent is) and, after it, the cells on to the goal cell."""

    to_temp: list[Pos]
    after: list[Pos]
    left_temp: bool = False

    @property
    def route(self) -> tuple[Pos, ...]:
        return tuple(self.to_temp + self.after)

    @property
    def at_temp(self) -> bool:
        return len(self.to_temp) == 1 and not self.left_temp


def _detour(situation: Situation, agent: int, temp: Pos) -> _Detour | None:
    """The legs start -> temporary cell -> goal cell: the oracle's plan through ``temp`` when it
    has a collision-free one, else the partner-blind BFS legs (a poor choice still gets walked)."""
    plan = next((o for o in oracle.path_options(situation, agent) if o.temp_cell == temp), None)
    if plan is not None:
        cells = list(plan.cells)
        k = cells.index(temp)
        rest = cells[k + 1 + plan.wait :]
        return _Detour(cells[: k + 1], rest)
    start, goal = situation.paths[agent][0], situation.paths[agent][-1]
    first = plan_to_cell(situation.layout, start, DIRECTIONS[0], temp)
    second = plan_to_cell(situation.layout, temp, DIRECTIONS[0], goal)
    if first is None or second is None:
        return None
    return _Detour(list(first.cells), list(second.cells[1:]))


def _toward(here: Pos, there: Pos) -> int:
    delta = (there[0] - here[0], there[1] - here[1])
    return DIRECTION_ACTION.get(delta, ACTION_STAY)


def _at_goal(situation: Situation, agent: int) -> bool:
    plan = situation.plans[agent]
    return plan is not None and plan.actions == (ACTION_INTERACT,)


def _next_action(situation: Situation, agent: int, detour: _Detour | None, hold: bool) -> int:
    """The agent's next move: on a detour it walks to the temporary cell, waits there while
    ``hold``, then walks on; otherwise along its greedy plan (or its committed route)."""
    if detour is not None:
        if detour.at_temp and hold:
            return ACTION_STAY
        route = detour.route
        if len(route) > 1:
            return _toward(route[0], route[1])
    if situation.routes and agent in situation.routes:
        route = situation.routes[agent]
        return _toward(route[0], route[1]) if len(route) > 1 else ACTION_STAY
    plan = situation.plans[agent]
    if plan is None or not plan.actions or plan.actions[0] == ACTION_INTERACT:
        return ACTION_STAY
    return plan.actions[0]


def _advance(detour: _Detour, position: Pos) -> _Detour | None:
    """The detour after a step (None once it has reached the goal cell)."""
    route = detour.route
    if len(route) > 1 and position == route[1]:
        if len(detour.to_temp) == 1:
            detour = _Detour([detour.after[0]], detour.after[1:], True)
        else:
            detour = _Detour(detour.to_temp[1:], detour.after, detour.left_temp)
    return None if len(detour.route) <= 1 else detour


def closed_loop(
    situation: Situation,
    monitor: Monitor,
    adapter: PathAdapter | None,
    slack: int = STEP_SLACK,
    *,
    limit: int | None = None,
    reference: int | None = None,
) -> LoopResult:
    """Roll the loop of the module docstring out for at most ``limit`` steps (default
    :func:`step_limit`: the oracle's makespan + ``slack``); latency is measured, not simulated."""
    limit = step_limit(situation, slack, reference) if limit is None else limit
    layout, goals, robot = situation.layout, situation.goals, situation.robot
    state = situation.state
    detours: dict[int, _Detour] = {}
    finished: list[int | None] = [None, None]
    """The step at which each agent stood at its goal ready to interact (it interacts then)."""
    mon_lat: list[float] = []
    ada_lat: list[float] = []
    trace: list[tuple[Pos, Pos]] = []
    said: list[str] = []
    choice: tuple[str, Pos] | None = None
    asked = -ADAPTER_EVERY
    for t in range(limit + 1):
        base = Situation(layout, state, goals, robot, {i: d.route for i, d in detours.items()} or None)
        for i in range(2):
            if finished[i] is None and i not in detours and _at_goal(base, i):
                finished[i] = t
        routes = {i: d.route for i, d in detours.items()}
        for i in range(2):
            if finished[i] is not None:  # interacting this step, then out of the partner's way
                here = state.players[i].position
                start = (here, here) if finished[i] == t else (here,)
                routes[i] = step_aside(layout, start, base.paths[1 - i])
        if all(f is not None for f in finished):
            return LoopResult(
                True, t, limit, tuple(mon_lat), tuple(ada_lat), "both done", tuple(trace), tuple(said), choice
            )
        current = Situation(layout, state, goals, robot, routes or None)
        trace.append((state.players[0].position, state.players[1].position))
        decision, latency = timed(lambda c=current: monitor.assess(c))
        mon_lat.append(latency)
        if (
            decision.adapt
            and decision.kind == "path"
            and not detours
            and adapter is not None
            and t - asked >= ADAPTER_EVERY
        ):
            asked = t
            proposal, latency = timed(lambda c=current: adapter.propose(c))
            ada_lat.append(latency)
            said.append(proposal.instruction)
            agent = {"robot": robot, "human": 1 - robot}.get(proposal.adapting_agent or "")
            if choice is None and not proposal.failure and agent is not None and proposal.temp_cell is not None:
                choice = (proposal.adapting_agent or "", proposal.temp_cell)
            if (
                not proposal.failure
                and agent is not None
                and finished[agent] is None
                and proposal.temp_cell in layout.floor
            ):
                detour = _detour(current, agent, proposal.temp_cell)
                if detour is not None:
                    detours[agent] = detour
                    current = Situation(layout, state, goals, robot, {**routes, agent: detour.route})
                    decision, latency = timed(lambda c=current: monitor.assess(c))
                    mon_lat.append(latency)
        hold = decision.adapt
        actions = [_next_action(current, i, detours.get(i), hold) for i in range(2)]
        if t == limit:
            break
        players = move_players(layout, state.players, actions)
        state = state.with_players(players)
        for i, d in list(detours.items()):
            moved = _advance(d, players[i].position)
            if moved is None:
                del detours[i]
            else:
                detours[i] = moved
    return LoopResult(
        False, limit, limit, tuple(mon_lat), tuple(ada_lat), "out of steps", tuple(trace), tuple(said), choice
    )
