"""A Gymnasium single-agent view of the kitchen: you play one player, a registered policy the other.

    import gymnasium, overcooked_pz
    env = gymnasium.make("overcooked_pz/Kitchen-v0", layout="cramped_room", partner="greedy",
                         partner_params={}, agent_index=0, obs_type="vector")

For training an RL agent against a fixed partner (or for pairing a trained agent with MonTA). The
partner acts on the same state each tick with a paused clock (its thinking costs no game time)
unless ``partner_clock`` says otherwise (e.g. ``{"mode": "realtime", "latency": {"fixed": 0.5}}``).
Messages the partner sends arrive in ``info["messages"]``. Rewards and observations are those of
:class:`overcooked_pz.env.KitchenEnv` for the agent's player.

The registry entry has ``max_episode_steps=None`` on purpose: the kitchen truncates itself at its
``horizon`` argument, and a fixed registry limit would cut longer horizons short (or disagree with
shorter ones). ``env.unwrapped.horizon`` is the episode length.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import gymnasium
import numpy as np

from overcooked_pz.clock import Clock, make_clock, parse_clock
from overcooked_pz.env import KitchenEnv
from overcooked_pz.layout import Layout
from overcooked_pz.policy import Policy


def _make_partner(partner: str | Policy, params: Mapping[str, Any]) -> Policy:
    if isinstance(partner, Policy):
        if params:
            raise ValueError("partner_params is only for a partner given by name")
        return partner
    from overcooked_pz.harness.config import PartnerSpec
    from overcooked_pz.harness.runner import build_policy

    return build_policy(PartnerSpec(partner, dict(params)))


class SingleAgentKitchen(gymnasium.Env):
    """One player of :class:`~overcooked_pz.env.KitchenEnv`; the partner is a Policy."""

    metadata = {"render_modes": ["ansi", "rgb_array"], "render_fps": 6}

    def __init__(
        self,
        layout: str | Layout = "cramped_room",
        partner: str | Policy = "greedy",
        partner_params: Mapping[str, Any] | None = None,
        agent_index: int = 0,
        obs_type: str = "grid",
        horizon: int = 400,
        old_dynamics: bool = False,
        reward: str = "team",
        shaped_reward_coef: float = 0.0,
        partner_clock: Mapping[str, Any] | str = "paused",
        render_mode: str | None = None,
    ) -> None:
        self.kitchen = KitchenEnv(layout, horizon, old_dynamics, obs_type, render_mode, reward, shaped_reward_coef)
        if self.kitchen.layout.num_players != 2:
            raise ValueError(
                f"the single-agent view needs a two-player layout; {self.kitchen.layout.name} has {self.kitchen.layout.num_players}"
            )
        if agent_index not in (0, 1):
            raise ValueError(f"agent_index must be 0 or 1, got {agent_index!r}")
        self.agent_index = agent_index
        self.partner_index = 1 - agent_index
        self.partner = _make_partner(partner, partner_params or {})
        self.clock_spec = parse_clock(partner_clock, "partner_clock")
        self.render_mode = render_mode
        self.observation_space = self.kitchen.observation_space(self._agent)
        self.action_space = self.kitchen.action_space(self._agent)
        self._clock: Clock | None = None

    @property
    def _agent(self) -> str:
        return self.kitchen.possible_agents[self.agent_index]

    @property
    def layout(self) -> Layout:
        return self.kitchen.layout

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[Any, dict[str, Any]]:
        """Start a game; the partner's randomness comes from ``seed`` (via ``np_random``)."""
        super().reset(seed=seed)
        self.action_space.seed(seed)
        observations, _ = self.kitchen.reset(seed=seed, options=options)
        partner_seed = int(self.np_random.integers(2**31))
        self.partner.reset(self.layout, self.partner_index, seed=partner_seed)
        if self._clock is not None:
            self._clock.close()
        self._clock = make_clock(self.clock_spec, self.partner.stats, seed=partner_seed)
        return observations[self._agent], {}

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        if self._clock is None:
            raise RuntimeError("step() called before reset()")
        if isinstance(action, np.ndarray) and action.shape == ():
            action = action.item()
        partner_action = int(self.partner.act(self.kitchen.game_state, self._clock))
        messages = [m.text for m in self.partner.outbox]
        self.partner.outbox = []
        actions = {self._agent: action, self.kitchen.possible_agents[self.partner_index]: partner_action}
        observations, rewards, terminations, truncations, infos = self.kitchen.step(actions)
        self._clock.advance()
        info = dict(infos[self._agent])
        info.update(partner_action=partner_action, messages=messages)
        return (
            observations[self._agent],
            rewards[self._agent],
            terminations[self._agent],
            truncations[self._agent],
            info,
        )

    def render(self) -> Any:
        return self.kitchen.render()

    def close(self) -> None:
        if self._clock is not None:
            self._clock.close()
            self._clock = None
        self.partner.close()
        self.kitchen.close()


def make_single_agent(**kwargs: Any) -> SingleAgentKitchen:
    """The entry point Gymnasium's registry calls."""
    return SingleAgentKitchen(**kwargs)
