"""The PettingZoo environment: a thin shell over :func:`overcooked_pz.rules.step`.

Overcooked-AI's kitchen: players fetch ingredients, cook soups in pots, plate them and deliver
them, for a reward shared by the team. Any layout (``layout=`` a shipped name, a file or a
:class:`~overcooked_pz.layout.Layout`) with any number of players; two in the classic layouts.

| Import | ``overcooked_pz.parallel_env`` / ``overcooked_pz.env`` (AEC) |
|---|---|
| Registry id | ``overcooked_pz/Kitchen-v0`` (``pettingzoo.make("parallel", ...)``, ``"aec"``) |
| Parallel API | Yes |
| Agents | ``agents = ['agent_0', 'agent_1']`` (one per player start of the layout) |
| Action Shape | ``Discrete(6)`` |
| Action Values | 0 north, 1 south, 2 east, 3 west, 4 stay, 5 interact |
| Observation Shape | ``grid`` (W, H, 5n + 16), 26 channels for two players; ``vector`` (10n + 6 pots + 5,); ``vector_padded`` (10n + 61,); ``dict``; ``text`` |
| Observation Values | ``grid``: 0..1 per flag, 0..3 per ingredient count, 0..the longest cook time |
| State Shape | (W, H, 5n + 17): the ``grid`` in player order plus the timestep |
| State Values | the ``grid``'s bounds, then 0..``horizon`` |

## Observation Space

``obs_type`` picks the encoder (:mod:`overcooked_pz.observations` documents every channel):
``grid`` is Overcooked-AI's lossless encoding (``uint8``, ego player first); ``vector`` a flat,
planner-free description; ``vector_padded`` the same padded to a size set by the number of
players only; ``dict`` holds ``observation`` (the grid), ``vector`` and an all-ones
``action_mask``; ``text`` describes the kitchen in words for language models.

``state()`` is the centralized observation for centralized critics (MAPPO and the like): the
lossless grid of the whole kitchen in player order (``agent_0``'s ``grid``) with one more channel
holding the timestep in every cell, so nothing but the fixed orders is lost. Its space is
``state_space`` (a ``Box`` built once, widened from ``uint8`` so that the clock fits: ``uint16``
for the default horizon). The AEC env forwards both. The game state object itself is
``env.unwrapped.game_state`` (an :class:`~overcooked_pz.state.OvercookedState`).

## Action Space

Six discrete actions, always all legal: four moves (a move into a wall or counter only turns
the player), stay, and interact with the faced cell. A bad action (``7``, ``"up"``, ``None``)
raises ``ValueError`` naming the agent and the value, in the AEC env at the call that gives it,
and leaves the environment usable.

## Rewards

By default every agent receives the team's sparse reward (the sum of delivery rewards this
step); ``reward="individual"`` gives each its own. ``shaped_reward_coef`` adds that multiple of
the shaped reward. ``infos[agent]`` carries ``sparse_reward``, ``shaped_reward`` (this agent's)
and ``events``: the Overcooked-AI events this agent fired this step, as ``{name: True}``
(``env.unwrapped.last_info.events`` has Overcooked-AI's full ``{name: [flag per player]}``).
Episodes truncate at ``horizon``; the game never terminates by itself.

``reset(options={"state": <Overcooked-AI state dict>})`` starts from any possible state (one
the rules could not produce, or whose timestep is at or past the horizon, raises
:class:`~overcooked_pz.errors.StateError` naming the field), and
``env.unwrapped.game_state.to_dict()`` returns the Overcooked-AI state JSON.

## Version History

* v0: first release. Later additions change no transition, observation or reward, so the
  version (and the id ``overcooked_pz/Kitchen-v0``) stays, as PettingZoo bumps it only for
  changes that can alter learning results: ``state()`` and ``state_space``; the game state
  object renamed from ``env.unwrapped.state`` to ``env.unwrapped.game_state`` (the old name hid
  ``state()``); the AEC env refuses a bad action at its own call; ``reset`` refuses a start
  state at or past the horizon.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.utils import EzPickle
from pettingzoo import ParallelEnv
from pettingzoo.utils.conversions import parallel_to_aec_wrapper
from pettingzoo.utils.wrappers import OrderEnforcingWrapper

from overcooked_pz.constants import NUM_ACTIONS
from overcooked_pz.layout import Layout, load_layout
from overcooked_pz.observations import ENCODERS, central_state, state_space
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
        if isinstance(horizon, bool) or not isinstance(horizon, int) or horizon < 1:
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
        self.state_space: spaces.Box = state_space(self.layout, n, horizon)
        """The space of :meth:`state`, built once (PettingZoo reads it as an attribute)."""
        self.game_state: OvercookedState = initial_state(self.layout)
        self.last_info: StepInfo | None = None
        self._renderer = None
        self._window = None

    # Spaces are built once and the same objects returned every call.
    def observation_space(self, agent: str) -> spaces.Space:
        return self._observation_space

    def action_space(self, agent: str) -> spaces.Space:
        return self._action_space

    def state(self) -> np.ndarray:
        """The centralized observation of the whole kitchen, for centralized critics (MAPPO):
        the lossless grid in player order plus a timestep channel (see
        :func:`overcooked_pz.observations.central_state`). The game state object is ``game_state``."""
        return central_state(self.layout, self.game_state, self.horizon, self.state_space.dtype)

    def reset(self, seed: int | None = None, options: Mapping[str, Any] | None = None):
        """Start a game; ``options={"state": dict}`` starts from an Overcooked-AI state (an
        impossible one, or one whose timestep is at or past the horizon, raises
        :class:`~overcooked_pz.errors.StateError` naming the field).

        The kitchen has no randomness of its own: ``seed`` only seeds the action spaces."""
        if seed is not None:
            self._action_space.seed(seed)
        start = (options or {}).get("state")
        if start is None:
            self.game_state = initial_state(self.layout)
        else:
            if not isinstance(start, OvercookedState):
                start = OvercookedState.from_dict(start, recipe_time=self.layout.recipe_book.time)
            self.game_state = check_state(start, self.layout, self.horizon)
        self.agents = list(self.possible_agents)
        self.last_info = None
        return self._observations(), {a: {} for a in self.agents}

    def step(self, actions: Mapping[str, Any]):
        agents = self.agents
        if not agents:
            raise RuntimeError("step() called before reset() or after the episode ended")
        if len(actions) != len(agents) or any(a not in actions for a in agents):
            self._check_action_keys(actions)
        joint = [self.check_action(agent, actions[agent]) for agent in agents]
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
    def check_action(agent: str, action: Any) -> int:
        """``action`` as an int 0..5, or ValueError naming ``agent`` and the value."""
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


class KitchenAEC(parallel_to_aec_wrapper):
    """PettingZoo's AEC converter, refusing a bad action at the call that gives it.

    The plain converter stores any action and hands the joint action to the parallel env when the
    last agent steps: a bad first action then raised at the next agent's call, and at every call
    after it until ``reset``, because the stored action stayed."""

    def step(self, action: Any) -> None:
        agent = self.agent_selection
        if not (self.terminations.get(agent) or self.truncations.get(agent)):
            action = KitchenEnv.check_action(agent, action)
        super().step(action)


def raw_env(**kwargs: Any) -> KitchenAEC:
    """The AEC form without PettingZoo's order-enforcing wrapper."""
    return KitchenAEC(KitchenEnv(**kwargs))


def env(**kwargs: Any) -> OrderEnforcingWrapper:
    """The AEC form of the same game (PettingZoo's converter, wrapped as ``parallel_to_aec`` does);
    ``state()`` and ``state_space`` are the parallel env's."""
    return OrderEnforcingWrapper(raw_env(**kwargs))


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
