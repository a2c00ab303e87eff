"""The human-paced scripted partner: the greedy agent at people's tempo.

People in the 2019 games stay on 47-80% of ticks by layout (the greedy agent on about 6%), stay
more just after they moved or picked something up, react to a state they saw a moment ago, and
sometimes press a key that does nothing useful. :class:`HumanPacedGreedy` (policy ``humanlike``)
and :class:`HumanPacedInstructable` (``humanlike_instructable``, which also follows instructions)
wrap the greedy rules (:class:`~baselines.greedy.GreedyAgent`, unchanged) with:

- ``stay_moving`` / ``stay_still``: the probability of staying on a tick after its own pose
  (cell, facing, held item) changed / did not change;
- ``tempo``: a multiplier of the probability of acting (``2`` acts twice as often, ``0.5`` half);
- ``noise``: the probability of a uniformly random action;
- ``reaction_delay``: it plans on the state of that many ticks ago;
- ``prefer``: among subtasks of equal cost, ``first`` (greedy's fixed order) or ``random``
  (drawn, kept while the choices stay the same);
- ``switch_at`` / ``then``: from that tick on, the parameters in ``then`` replace these (a partner
  that changes behaviour mid-game);
- ``fit``: the fit file to read (default: the shipped one).

Parameters left at ``None`` come from the fit to the *train* games of the layout played
(``humanlike_fit.json``, made by ``overcooked-pz partners fit-humanlike``: the likeliest pace
whose pair scores like the people; the ``global`` entry on other layouts). Each act sets ``last_probs``, the six probabilities the action was drawn from,
which :mod:`overcooked_pz.likeness` scores.
"""

from __future__ import annotations

import json
from collections import deque
from functools import cache
from pathlib import Path
from typing import Any

from baselines.greedy import GreedyAgent
from baselines.instructable import InstructableGreedy
from overcooked_pz.constants import ACTION_STAY, NUM_ACTIONS
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import Subtask, greedy_choices

FIT_FILE = Path(__file__).with_name("humanlike_fit.json")
"""Fitted pace parameters per layout and ``global`` (written by :mod:`baselines.humanlike_fit`)."""
PACE_KEYS = ("stay_moving", "stay_still", "tempo", "noise", "reaction_delay", "prefer")
PREFERENCES = ("first", "random")
DEFAULTS: dict[str, Any] = {
    "stay_moving": 0.6,
    "stay_still": 0.5,
    "tempo": 1.0,
    "noise": 0.05,
    "reaction_delay": 0,
    "prefer": "first",
}
"""Used only when no fit file ships (the fit overrides them)."""


@cache
def fitted_parameters(path: str = str(FIT_FILE)) -> dict[str, dict[str, Any]]:
    """The fit file's parameters by layout (``global`` for the rest); empty when it is missing."""
    file = Path(path)
    if not file.is_file():
        return {}
    if file.stat().st_size > 1 << 20:
        raise UserError(f"{file}: larger than 1 MiB, not a fit file")
    try:
        data = json.loads(file.read_text())
    except (OSError, ValueError) as exc:
        raise UserError(f"{file}: not JSON: {exc}") from None
    fits = data.get("layouts") if isinstance(data, dict) else None
    if not isinstance(fits, dict):
        raise UserError(f"{file}: layouts: expected an object of layout -> parameters")
    return {str(k): {p: v for p, v in dict(v).items() if p in PACE_KEYS} for k, v in fits.items()}


def check_pace(values: dict[str, Any], where: str = "") -> None:
    """One line for a parameter out of range (probabilities in [0, 1], tempo > 0, delay >= 0)."""
    for key in ("stay_moving", "stay_still", "noise"):
        value = values.get(key)
        if value is not None and not 0 <= float(value) <= 1:
            raise UserError(f"{where}{key}: {value} is not a probability in [0, 1]")
    tempo = values.get("tempo")
    if tempo is not None and not float(tempo) > 0:
        raise UserError(f"{where}tempo: {tempo} must be > 0")
    delay = values.get("reaction_delay")
    if delay is not None and (int(delay) != delay or delay < 0):
        raise UserError(f"{where}reaction_delay: {delay} must be a whole number >= 0")
    prefer = values.get("prefer")
    if prefer is not None and prefer not in PREFERENCES:
        raise UserError(f"{where}prefer: {prefer!r} is not one of {', '.join(PREFERENCES)}")


class _Paced:
    """The pace layer shared by both classes (mixed in before a GreedyAgent subclass)."""

    layout: Layout | None
    index: int
    rng: Any
    subtask: Subtask | None
    old_dynamics: bool
    handoffs: bool
    _last_action: int
    _options_key: tuple[Subtask, ...]

    def _init_pace(
        self, given: dict[str, Any], switch_at: int | None, then: dict[str, Any] | None, fit: str | None = None
    ) -> None:
        check_pace(given)
        self.fit_file = str(fit) if fit is not None else str(FIT_FILE)
        fitted_parameters(self.fit_file)  # a bad fit file fails here, in one line
        then = dict(then or {})
        unknown = sorted(set(then) - set(PACE_KEYS))
        if unknown:
            raise UserError(f"then.{unknown[0]}: unknown parameter (known: {', '.join(PACE_KEYS)})")
        check_pace(then, "then.")
        if switch_at is not None and switch_at < 0:
            raise UserError(f"switch_at: {switch_at} must be >= 0")
        self.given = {k: v for k, v in given.items() if v is not None}
        self.switch_at, self.then = switch_at, then
        self.pace: dict[str, Any] = dict(DEFAULTS)
        self.last_probs: tuple[float, ...] | None = None

    def _start_pace(self, layout: Layout) -> None:
        fits = fitted_parameters(self.fit_file)
        self.base_pace = {**DEFAULTS, **fits.get("global", {}), **fits.get(layout.name, {}), **self.given}
        self.pace = dict(self.base_pace)
        self._seen: deque[OvercookedState] = deque(maxlen=int(self.pace["reaction_delay"]) + 1)
        self._pose: tuple[Any, ...] | None = None
        self._switched = False
        self.last_probs = None

    def _pose_of(self, state: OvercookedState) -> tuple[Any, ...]:
        me = state.players[self.index]
        return (me.position, me.orientation, None if me.held is None else me.held.name)

    def choose_subtask(self, state: OvercookedState) -> Subtask | None:
        if self.pace["prefer"] != "random":
            return super().choose_subtask(state)  # type: ignore[misc]
        assert self.layout is not None
        options = greedy_choices(self.layout, state, self.index, self.old_dynamics, self.handoffs)
        if not options:
            return None
        low = min(c for _, c in options)
        ties = sorted((s for s, c in options if c == low), key=lambda s: s.sort_key)
        key = tuple(ties)
        if key == self._options_key and self.subtask in key:
            return self.subtask
        self._options_key = key
        return self.rng.choice(ties)

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        if self.switch_at is not None and not self._switched and state.timestep >= self.switch_at:
            self._switched = True
            self.pace = {**self.base_pace, **self.then}
            self._seen = deque(self._seen, maxlen=int(self.pace["reaction_delay"]) + 1)
        self._seen.append(state)
        planned = self._act(self._seen[0])  # type: ignore[attr-defined]
        planned = self._finish(state, planned)  # type: ignore[attr-defined]  # unstuck (its noise is 0)
        pose = self._pose_of(state)
        changed = self._pose is not None and pose != self._pose
        self._pose = pose
        stay = float(self.pace["stay_moving"] if changed else self.pace["stay_still"])
        go = min(1.0, (1.0 - stay) * float(self.pace["tempo"]))
        noise = float(self.pace["noise"])
        probs = [noise / NUM_ACTIONS] * NUM_ACTIONS
        probs[ACTION_STAY] += (1 - noise) * (1 - go)
        probs[planned] += (1 - noise) * go
        self.last_probs = tuple(probs)
        # draws only where there is a choice, so at zero stay and noise it is greedy, draw for draw
        if noise > 0 and self.rng.random() < noise:
            action = self.rng.randrange(NUM_ACTIONS)
        elif go >= 1 or (go > 0 and self.rng.random() < go):
            action = planned
        else:
            action = ACTION_STAY
        self._last_action = action  # the unstuck rule sees what was done, not what was planned
        return action


class HumanPacedGreedy(_Paced, GreedyAgent):
    """The greedy agent at people's pace (see the module docstring); it ignores instructions."""

    name = "humanlike"

    def __init__(
        self,
        stay_moving: float | None = None,
        stay_still: float | None = None,
        tempo: float | None = None,
        noise: float | None = None,
        reaction_delay: int | None = None,
        prefer: str | None = None,
        switch_at: int | None = None,
        then: dict[str, Any] | None = None,
        fit: str | None = None,
        old_dynamics: bool = False,
        block_partner: str = "always",
    ) -> None:
        GreedyAgent.__init__(self, old_dynamics=old_dynamics, block_partner=block_partner)
        given = dict(stay_moving=stay_moving, stay_still=stay_still, tempo=tempo, noise=noise)
        self._init_pace({**given, "reaction_delay": reaction_delay, "prefer": prefer}, switch_at, then, fit)

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        GreedyAgent.reset(self, layout, index, seed)
        self._start_pace(layout)


class HumanPacedInstructable(_Paced, InstructableGreedy):
    """:class:`HumanPacedGreedy` that follows instructions with probability ``compliance``."""

    name = "humanlike_instructable"

    def __init__(
        self,
        compliance: float = 1.0,
        instruction_delay: int = 0,
        stay_moving: float | None = None,
        stay_still: float | None = None,
        tempo: float | None = None,
        noise: float | None = None,
        reaction_delay: int | None = None,
        prefer: str | None = None,
        switch_at: int | None = None,
        then: dict[str, Any] | None = None,
        fit: str | None = None,
        old_dynamics: bool = False,
        block_partner: str = "always",
    ) -> None:
        InstructableGreedy.__init__(
            self, compliance, instruction_delay, old_dynamics=old_dynamics, block_partner=block_partner
        )
        given = dict(stay_moving=stay_moving, stay_still=stay_still, tempo=tempo, noise=noise)
        self._init_pace({**given, "reaction_delay": reaction_delay, "prefer": prefer}, switch_at, then, fit)

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        InstructableGreedy.reset(self, layout, index, seed)
        self._start_pace(layout)


__all__ = ["FIT_FILE", "HumanPacedGreedy", "HumanPacedInstructable", "check_pace", "fitted_parameters"]
