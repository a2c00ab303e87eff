"""The mode check: both modes played forward with the inferred partner before the mode switch acts.

The mode model (:mod:`monta.training.modes`) predicts what the other mode wins from a few rates
of the partner's play; on the fresh kitchens its switches won on open kitchens and lost as much
on cramped ones (+4.0 [-10.7, +22.0] beside the greedy script), and it has no term for "the
partner cannot finish an order alone" (forced_coordination with the human proxy: it kept parking
on 5 of 6 seeds). The check asks the game instead: the partner's type is inferred from its last
ticks (:func:`~monta.partner_inference.infer_partner`), and the rest of the game (at most
``horizon`` ticks) is played once working and once parking from the state now, against that
member rebuilt and fed the game so far, ``draws`` times with partner seeds drawn from the robot's
own (it knows a model of its partner, not its random draws; both modes meet the same draws, so
the difference is paired; once for a deterministic member, the greedy script), a parked robot on
its own park cell. The gain is the mean of (other mode - mode in play). Every forward game goes
through the one rollout (:func:`~monta.strategy.simulate.play_forward`).

``partner``: ``likeliest`` plays against the likeliest member alone (the second stop); ``posterior``
against every member whose posterior weight (:meth:`~monta.partner_inference.Inference.posterior`)
is at least :data:`POSTERIOR_FLOOR`, each member's forward scores weighted by it: where the window
cannot tell two members apart, a switch must win against both (beside humanlike partners the
likeliest member alone flipped between slow and paced from one look to the next, and the switch
followed it back to park). ``margin`` is the hysteresis: the other mode must win by more than it.

``state``: how a forward game's partner gets to now. ``rebuild`` (the third stop's) rebuilds the
member and feeds it the whole game so far, so a check's cost grows with the tick, with partner
seeds drawn afresh at every check; ``snapshot`` copies a replica per member and draw that is fed
the game as it goes (:class:`~monta.partner_inference.ForwardPartners`), so each check costs the
ticks since the last one; its draw seeds are fixed for the game (:func:`draw_seed`), and a copy
plays the forward games a rebuild with those seeds plays.

``park_hands: set_down`` (:data:`baselines.simple.HANDS`): the parked robot of a forward game
first sets down what it holds, as the robot's own park then does. Parking with the pot's last
onion in hand leaves a greedy partner waiting for that onion, so from mid-game parking's forward
game scored 0 where the same park empty-handed scored 40 (cramped dev kitchens), and the check
never left work in kitchens where parking from the start won. ``park_yield: true``: while the
partner blocks every way to the park cell, that robot steps off the partner's greedy route
(:func:`~overcooked_pz.adaptation.candidates.step_aside`, as a live park then does) instead of
waiting in the corridor the partner needs.

``modes`` (``check_modes`` of the MonTA config; default ``work, park``, the earlier stops'): the
modes played forward. ``solo`` is the robot's greedy play planned as if the partner held and
claimed nothing (:class:`baselines.greedy.GreedyAgent`'s ``solo``): beside a slow or erratic
partner the greedy rules wait for an onion or a dish the partner holds, which arrives late or never.
With three modes the gain is the best other mode's score minus the mode in play's, and the switch
goes to that mode (:attr:`Verdict.switch_to`; ties: the earlier in ``modes``).

``rule``: ``agree``: the switch acts only when the model's predicted gain passes its gate *and*
the simulated gain passes ``margin`` (the check runs only when the model proposes);
``simulate``: the simulated gain alone decides, at every due tick (the model's prediction is
still made, and counted as its calls).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Literal

from baselines.simple import ParkAgent
from monta.features.modes import HORIZON, PLAYED
from monta.partner_inference import DEFAULT_LIBRARY, DETERMINISTIC, ForwardPartners, Inference, PartnerTracker, replay
from monta.strategy.simulate import play_forward
from overcooked_pz.constants import Pos
from overcooked_pz.layout import Layout
from overcooked_pz.policy import Policy
from overcooked_pz.state import OvercookedState

RULES = ("agree", "simulate")
PARTNERS = ("likeliest", "posterior")
STATES = ("rebuild", "snapshot")
MODES = ("work", "park", "solo")
"""The modes a check can play forward (``check_modes``)."""
POSTERIOR_FLOOR = 0.05
"""A member below this posterior weight gets no forward games (its share of the verdict is small,
its games cost as much as the likeliest's)."""


@dataclass(frozen=True)
class CheckConfig:
    """The check's settings (see the module docstring); ``window``: ticks the partner is read from."""

    rule: Literal["agree", "simulate"] = "agree"
    horizon: int = HORIZON
    draws: int = 2
    margin: float = 0.0
    window: int = 40
    library: tuple[str, ...] = field(default_factory=lambda: tuple(DEFAULT_LIBRARY))
    partner: Literal["likeliest", "posterior"] = "likeliest"
    state: Literal["rebuild", "snapshot"] = "rebuild"
    park_hands: Literal["keep", "set_down"] = "keep"
    """What the forward games' parked robot does with what it holds (:data:`baselines.simple.HANDS`),
    as the robot's own park does (``park_hands`` of the MonTA config)."""
    park_yield: bool = False
    """Whether that parked robot steps off the partner's route while its cell is out of reach
    (``park_yield``), as the robot's own park does."""
    greedy_draws: int = 1
    """Forward games per mode against the greedy member (``check_greedy_draws``): 1 (the earlier
    stops'), or more: its unstuck rule draws random moves, and the robot knows the script, not its
    partner's seed, so in cramped kitchens one draw can say park wins by 40 where it loses."""
    modes: tuple[str, ...] = ("work", "park")
    """The modes played forward (``check_modes``, from :data:`MODES`)."""


@dataclass(frozen=True)
class Verdict:
    """What the check found: the inferred partner, each mode's mean forward score, and the gain of
    best other mode (``switch_to``) over the one in play."""

    inference: Inference
    scores: dict[str, float]
    gain: float
    weights: dict[str, float] = field(default_factory=dict)
    switch_to: str = ""


def mode_robot(
    mode: str,
    work: Callable[[], Policy],
    parked_on: Pos | None = None,
    hands: str = "keep",
    yield_way: bool = False,
    old_dynamics: bool = False,
) -> Policy:
    """The robot a forward game plays for ``mode`` (``work``: the executor's greedy play; ``park``:
    on ``parked_on`` when the robot parks there already, else on a cell picked from the state now,
    as a switch to park picks it; ``hands``, ``yield_way``: as a live park; ``solo``: the greedy play
    planned as if the partner held nothing, ``work(solo=True)``)."""
    if mode == "work":
        return work()
    if mode == "solo":
        return work(solo=True)
    return ParkAgent(parked_on, hands, yield_way, old_dynamics)


def check_modes(
    layout: Layout,
    states: Sequence[OvercookedState],
    robot: int,
    playing: str,
    config: CheckConfig,
    tracker: PartnerTracker,
    work: Callable[[], Policy],
    seed: int,
    old_dynamics: bool = False,
    parked_on: Pos | None = None,
    forward: ForwardPartners | None = None,
    last: int | None = None,
) -> Verdict:
    """Infer the partner from ``states`` (the game so far, the last one now; ``tracker`` holds the
    library fed up to its last call), then play both modes forward (see the module docstring);
    ``playing``: the mode in play (``work`` or ``park``, on ``parked_on``); ``forward``: the
    replicas ``state: snapshot`` copies (fed here up to now); ``last``: read the partner over its last
    ``last`` ticks only (an event-triggered check, :mod:`monta.mode_switch`), not the whole window."""
    who = 1 - robot
    tracker.observe(states)
    inference = tracker.inference(last)
    state, history = states[-1], states[:-1]
    horizon = max(0, min(config.horizon, HORIZON - state.timestep))
    weights = partner_weights(inference, config.partner)
    scores = dict.fromkeys(config.modes, 0.0)
    for name, weight in weights.items():
        draws = config.greedy_draws if name == "greedy" else 1 if name in DETERMINISTIC else config.draws
        for k in range(draws):
            partner_seed = draw_seed(seed, state.timestep, k, config.state)
            for mode in scores:
                player = mode_robot(mode, work, parked_on if mode == playing else None, config.park_hands,
                                    config.park_yield, old_dynamics)
                player.reset(layout, robot, seed)
                partner = (
                    forward.partner(name, partner_seed, history)
                    if forward is not None and config.state == "snapshot"
                    else replay(name, layout, who, partner_seed, history, old_dynamics)
                )
                played = play_forward(layout, state, player, partner, robot, horizon, old_dynamics)
                scores[mode] += weight * played / draws
    others = [mode for mode in config.modes if mode != playing]
    other = max(others, key=lambda mode: (scores[mode], -others.index(mode)))
    return Verdict(inference, scores, scores[other] - scores[playing], weights, other)


def draw_seed(seed: int, timestep: int, k: int, state: str = "rebuild") -> int:
    """The seed of a forward game's partner draw ``k``: from the robot's own seed, and under
    ``rebuild`` the tick (fresh draws each check); under ``snapshot`` fixed for the game (its
    replicas were seeded when made)."""
    return 7919 * (seed + 1) + (31 * timestep if state == "rebuild" else 0) + k


def partner_weights(inference: Inference, partner: str) -> dict[str, float]:
    """The members the forward games are played against and each one's weight (summing to 1):
    the likeliest alone, or the members of the posterior above :data:`POSTERIOR_FLOOR`."""
    if partner == "likeliest":
        return {inference.partner: 1.0}
    kept = {name: w for name, w in inference.posterior().items() if w >= POSTERIOR_FLOOR}
    total = sum(kept.values())
    return {name: w / total for name, w in kept.items()}


def mode_of(strategy: str | None) -> str | None:
    """The mode a whole-game strategy plays (None for any other)."""
    return next((mode for mode, name in PLAYED.items() if name == strategy), None)


__all__ = ["MODES", "PARTNERS", "POSTERIOR_FLOOR", "RULES", "STATES", "CheckConfig", "Verdict", "check_modes", "draw_seed",
           "mode_of", "mode_robot", "partner_weights"]
