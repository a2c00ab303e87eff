"""The PettingZoo environment: a thin shell over :func:`overcooked_pz.rules.step`.

| Import | ``overcooked_pz.parallel_env`` / ``overcooked_pz.env`` (AEC) |
|---|---|
| Registry id | ``overcooked_pz/Kitchen-v0`` (``pettingzoo.make("parallel", ...)``) |
| Agents | ``agent_0``, ``agent_1`` (one per player start of the layout) |
| Actions | ``Discrete(6)``: 0 north, 1 south, 2 east, 3 west, 4 stay, 5 interact |
| Observations | ``grid`` (W, H, 26) lossless; ``vector``; ``dict`` (with ``action_mask``); ``text`` |

Rewards: by default every agent receives the team's sparse reward (the sum of delivery rewards
this step); ``reward="individual"`` gives each its own. ``shaped_reward_coef`` adds that multiple
of the shaped reward. ``infos[agent]`` carries ``sparse_reward``, ``shaped_reward`` (this agent's)
and ``events``: the Overcooked-AI events this agent fired this step, as ``{name: True}``
(``env.unwrapped.last_info.events`` has Overcooked-AI's full ``{name: [flag per player]}``). Episodes truncate at ``horizon``;
the game never terminates by itself.

``reset(options={"state": <Overcooked-AI state dict>})`` starts from any state, and
``env.unwrapped.game_state.to_dict()`` returns the Overcooked-AI state JSON.

Version history: v0, first release.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.utils import EzPickle
from pettingzoo import ParallelEnv
from pettingzoo.utils.conversions import parallel_to_aec

from overcooked_pz.constants import NUM_ACTIONS
from overcooked_pz.layout import Layout, load_layout
from overcooked_pz.observations import ENCODERS
from overcooked_pz.rules import StepInfo, check_joint_action, initial_state, step
from overcooked_pz.state import OvercookedState, check_state

ENV_ID = "overcooked_pz/Kitchen-v0"


class KitchenEnv(ParallelEnv, EzPickle):
    """Overcooked-AI's kitchen for any number of players (two in the classic layouts)."""

    metadata = {
        "name": "overcooked_pz_kitchen_v0",
        "render_modes": ["ansi", "rgb_array", "human"],
        "render_fps": 6,
        "is_parallelizable": True,
    }

    def __init__(
        self,
        layout: str | Layout = "cramped_room",
        horizon: int = 400,
        old_dynamics: bool = False,
        obs_type: str = "grid",
        render_mode: str | None = None,
        reward: str = "team",
        shaped_reward_coef: float = 0.0,
        max_cycles: int | None = None,
    ) -> None:
        EzPickle.__init__(
            self, layout, horizon, old_dynamics, obs_type, render_mode, reward, shaped_reward_coef, max_cycles
        )
        self.layout = load_layout(layout)
        if max_cycles is not None:
            horizon = max_cycles
        if not isinstance(horizon, int) or horizon < 1:
            raise ValueError(f"horizon must be a positive integer, got {horizon!r}")
        if obs_type not in ENCODERS:
            raise ValueError(f"obs_type {obs_type!r} is not one of {sorted(ENCODERS)}")
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode {render_mode!r} is not one of {self.metadata['render_modes']}")
        if reward not in ("team", "individual"):
            raise ValueError(f"reward must be 'team' or 'individual', got {reward!r}")
        if old_dynamics:
            bad = [str(r) for r in self.layout.orders if len(r.ingredients) != 3]
            if bad:
                raise ValueError(f"old_dynamics needs 3-ingredient orders; {self.layout.name} has {bad}")
        self.horizon = horizon
        self.old_dynamics = old_dynamics
        self.obs_type = obs_type
        self.render_mode = render_mode
        self.reward_mode = reward
        self.shaped_reward_coef = shaped_reward_coef
        self.possible_agents = [f"agent_{i}" for i in range(self.layout.num_players)]
        self.agents: list[str] = []
        self._encoder = ENCODERS[obs_type]
        n = self.layout.num_players
        self._observation_space = self._encoder.space(self.layout, n)
        self._action_space = spaces.Discrete(NUM_ACTIONS)
        self.game_state: OvercookedState = initial_state(self.layout)
        self.last_info: StepInfo | None = None
        self._renderer = None
        self._window = None

    # Spaces are built once and the same objects returned every call.
    def observation_space(self, agent: str) -> spaces.Space:
        return self._observation_space

    def action_space(self, agent: str) -> spaces.Space:
        return self._action_space

    def reset(self, seed: int | None = None, options: Mapping[str, Any] | None = None):
        """Start a game; ``options={"state": dict}`` starts from an Overcooked-AI state (an
        impossible one raises :class:`~overcooked_pz.errors.StateError` naming the field).

        The kitchen has no randomness of its own: ``seed`` only seeds the action spaces."""
        if seed is not None:
            self._action_space.seed(seed)
        start = (options or {}).get("state")
        if start is None:
            self.game_state = initial_state(self.layout)
        else:
            self.game_state = (
                check_state(start, self.layout)
                if isinstance(start, OvercookedState)
                else OvercookedState.from_dict(start, layout=self.layout)
            )
        self.agents = list(self.possible_agents)
        self.last_info = None
        return self._observations(), {a: {} for a in self.agents}

    def step(self, actions: Mapping[str, Any]):
        agents = self.agents
        if not agents:
            raise RuntimeError("step() called before reset() or after the episode ended")
        if len(actions) != len(agents) or any(a not in actions for a in agents):
            self._check_action_keys(actions)
        joint = [self._action(agent, actions[agent]) for agent in agents]
        self.game_state, info = step(self.layout, self.game_state, joint, old_dynamics=self.old_dynamics)
        self.last_info = info
        rewards = self._rewards(info)
        if info.fired:
            fired: list[dict[str, bool]] = [{} for _ in agents]
            for event, player in info.fired:
                fired[player][event] = True
        else:
            fired = [{} for _ in agents]
        sparse, shaped = info.sparse_by_agent, info.shaped_by_agent
        infos = {
            agent: {"sparse_reward": sparse[i], "shaped_reward": shaped[i], "events": fired[i]}
            for i, agent in enumerate(agents)
        }
        done = self.game_state.timestep >= self.horizon
        terminations = dict.fromkeys(agents, False)
        truncations = dict.fromkeys(agents, done)
        observations = self._observations()
        if done:
            self.agents = []
        if self.render_mode == "human":
            self.render()
        return observations, rewards, terminations, truncations, infos

    def _check_action_keys(self, actions: Mapping[str, Any]) -> None:
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise ValueError(f"missing action for {', '.join(missing)}")
        unknown = [a for a in actions if a not in self.possible_agents]
        if unknown:
            raise ValueError(f"unknown agent(s) {unknown}; agents are {self.possible_agents}")

    @staticmethod
    def _action(agent: str, action: Any) -> int:
        if type(action) is int and 0 <= action < NUM_ACTIONS:
            return action
        if isinstance(action, np.ndarray) and action.shape == ():
            action = action.item()
        try:
            return check_joint_action([action], 1)[0]
        except ValueError as exc:
            raise ValueError(f"{agent}: {str(exc).removeprefix('player 0: ')}") from None

    def _rewards(self, info: StepInfo) -> dict[str, float]:
        if self.reward_mode == "team":
            total = float(info.sparse + self.shaped_reward_coef * info.shaped) if info.fired else 0.0
            return dict.fromkeys(self.agents, total)
        coef = self.shaped_reward_coef
        return {a: float(info.sparse_by_agent[i] + coef * info.shaped_by_agent[i]) for i, a in enumerate(self.agents)}

    def _observations(self) -> dict[str, Any]:
        return dict(zip(self.possible_agents, self._encoder.encode_all(self.layout, self.game_state, self.horizon)))

    def render(self):
        if self.render_mode is None:
            return None
        if self.render_mode == "ansi":
            from overcooked_pz.render import render_ansi

            return render_ansi(self.layout, self.game_state)
        from overcooked_pz.render import render_rgb

        frame = render_rgb(self.layout, self.game_state, horizon=self.horizon)
        if self.render_mode == "rgb_array":
            return frame
        self._show(frame)
        return None

    def _show(self, frame: np.ndarray) -> None:
        try:
            import pygame
        except ImportError as exc:
            raise RuntimeError("render_mode='human' needs pygame: pip install pygame") from exc
        if self._window is None:
            pygame.init()
            self._window = pygame.display.set_mode(frame.shape[1::-1])
        surface = pygame.surfarray.make_surface(frame.swapaxes(0, 1))
        self._window.blit(surface, (0, 0))
        pygame.display.flip()

    def close(self) -> None:
        if self._window is not None:
            import pygame

            pygame.quit()
            self._window = None

    def state_dict(self) -> dict[str, Any]:
        return self.game_state.to_dict()


def parallel_env(**kwargs: Any) -> KitchenEnv:
    """The parallel environment (see the module docstring for the arguments)."""
    return KitchenEnv(**kwargs)


def raw_env(**kwargs: Any):
    return parallel_to_aec(KitchenEnv(**kwargs))


def env(**kwargs: Any):
    """The AEC form of the same game, through PettingZoo's converter."""
    return raw_env(**kwargs)


def register_envs() -> None:
    """Register ``overcooked_pz/Kitchen-v0`` with PettingZoo's registry (pettingzoo 1.27+), and its
    single-agent view (:mod:`overcooked_pz.single_agent`) with Gymnasium's, whose ``make_vec``
    builds the batched self-play kitchen (:mod:`overcooked_pz.vector.gym_env`); safe to call twice."""
    import gymnasium

    if ENV_ID not in gymnasium.registry:
        gymnasium.register(
            id=ENV_ID,
            entry_point="overcooked_pz.single_agent:make_single_agent",
            vector_entry_point="overcooked_pz.vector.gym_env:make_vector_env",
        )
    try:
        from pettingzoo.env_registry.registration import aec_registry, parallel_registry, register
    except ImportError:  # pettingzoo < 1.27 has no registry
        return
    if ENV_ID not in parallel_registry:
        register("parallel", ENV_ID, entry_point="overcooked_pz.env:parallel_env")
    if ENV_ID not in aec_registry:
        register("aec", ENV_ID, entry_point="overcooked_pz.env:env")
