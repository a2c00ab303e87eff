"""PPO training configs: YAML in, a frozen :class:`PPOConfig` out, every error naming the file,
the field and the value (the style of :mod:`overcooked_pz.harness.config`). No torch here."""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.layout import LayoutError, load_layout
from overcooked_pz.yaml_io import read_yaml


@dataclass(frozen=True)
class PPOConfig:
    """Self-play PPO on the batched kitchen (every field is a YAML key of the same name)."""

    layout: str = "cramped_room"
    out: str = "runs/ppo"
    seed: int = 0
    total_env_steps: int = 6_000_000
    """Kitchen-steps (each moves both players), as JaxMARL counts timesteps."""
    time_limit_min: float | None = None
    """Stop (and save) after this many minutes of training, whatever the step count."""
    num_envs: int = 64
    rollout_steps: int = 128
    horizon: int = 400
    old_dynamics: bool = False
    obs: str = "grid"
    hidden: tuple[int, ...] = (64, 64)
    lr: float = 2.5e-4
    anneal_lr: bool = True
    epochs: int = 4
    minibatches: int = 8
    gamma: float = 0.99
    gae_lambda: float = 0.95
    clip: float = 0.2
    ent_coef: float = 0.01
    vf_coef: float = 0.5
    max_grad_norm: float = 0.5
    shaped_coef: float = 1.0
    """Weight of the shaped reward at the start; it falls linearly to 0 over ``shaping_horizon``."""
    shaping_horizon: int = 2_500_000
    device: str = "cpu"
    threads: int = 1
    checkpoint_every: int = 10
    """Updates between checkpoints (a checkpoint is also written at the end and on Ctrl-C)."""
    eval_episodes: int = 64

    @property
    def batch_size(self) -> int:
        return self.num_envs * self.rollout_steps

    @property
    def num_updates(self) -> int:
        return max(1, self.total_env_steps // self.batch_size)

    def to_dict(self) -> dict[str, Any]:
        out = {f.name: getattr(self, f.name) for f in fields(self)}
        out["hidden"] = list(self.hidden)
        return out


FIELDS = {f.name: f for f in fields(PPOConfig)}
_POSITIVE_INT = (
    "total_env_steps", "num_envs", "rollout_steps", "horizon", "epochs", "minibatches",
    "threads", "checkpoint_every", "eval_episodes", "shaping_horizon",
)  # fmt: skip
_NON_NEGATIVE = ("lr", "gamma", "gae_lambda", "clip", "ent_coef", "vf_coef", "max_grad_norm", "shaped_coef")


def load_config(path: str | Path, overrides: Mapping[str, Any] | None = None) -> PPOConfig:
    """Read and validate a training YAML file; ``overrides`` (e.g. ``{"out": ...}``) win."""
    path = Path(path)
    data = read_yaml(path)
    try:
        if not isinstance(data, Mapping):
            raise UserError(f"expected a mapping at the top level, got {type(data).__name__}")
        return parse_config({**data, **(overrides or {})})
    except UserError as exc:
        raise UserError(f"{path}: {exc}") from None


def parse_config(data: Mapping[str, Any]) -> PPOConfig:
    """Validate plain data into a :class:`PPOConfig`."""
    for key in data:
        if key not in FIELDS:
            close = difflib.get_close_matches(str(key), FIELDS, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else f" (known: {', '.join(FIELDS)})"
            raise UserError(f"{key}: unknown field{hint}")
    values: dict[str, Any] = {}
    for key, value in data.items():
        values[key] = _check(key, value)
    config = replace(PPOConfig(), **values)
    try:
        layout = load_layout(config.layout)
    except LayoutError as exc:
        raise UserError(f"layout: {exc}") from None
    if layout.num_players != 2:
        raise UserError(f"layout: self-play PPO needs a two-player layout; {config.layout!r} has {layout.num_players}")
    if config.batch_size % config.minibatches:
        raise UserError(
            f"minibatches: {config.minibatches} does not divide num_envs x rollout_steps = {config.batch_size}"
        )
    return config


def _check(key: str, value: Any) -> Any:
    if key in _POSITIVE_INT:
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise UserError(f"{key}: expected a positive integer, got {value!r}")
        return value
    if key in _NON_NEGATIVE:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or value < 0:
            raise UserError(f"{key}: expected a non-negative number, got {value!r}")
        if key in ("gamma", "gae_lambda") and value > 1:
            raise UserError(f"{key}: expected a number in [0, 1], got {value!r}")
        return float(value)
    if key == "time_limit_min":
        if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float)) or value <= 0):
            raise UserError(f"{key}: expected a positive number of minutes or null, got {value!r}")
        return value
    if key in ("anneal_lr", "old_dynamics"):
        if not isinstance(value, bool):
            raise UserError(f"{key}: expected true or false, got {value!r}")
        return value
    if key == "seed":
        if isinstance(value, bool) or not isinstance(value, int):
            raise UserError(f"{key}: expected an integer, got {value!r}")
        return value
    if key == "obs":
        if value not in ("grid", "vector"):
            raise UserError(f"{key}: expected 'grid' or 'vector', got {value!r}")
        return value
    if key == "hidden":
        if not isinstance(value, list) or not value or not all(isinstance(h, int) and h > 0 for h in value):
            raise UserError(f"{key}: expected a non-empty list of layer widths, got {value!r}")
        return tuple(value)
    if key in ("layout", "out", "device"):
        if not isinstance(value, str) or not value:
            raise UserError(f"{key}: expected a non-empty string, got {value!r}")
        return value
    raise UserError(f"{key}: unknown field")  # pragma: no cover (FIELDS is checked first)
