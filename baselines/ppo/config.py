"""PPO training configs: YAML in, a frozen :class:`PPOConfig` out, every error naming the file,
the field and the value. The fields' types declare what each accepts and its bounds, checked by
the project's one validator (:mod:`overcooked_pz.validation`). No torch here."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import fields
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic.dataclasses import dataclass

from overcooked_pz.errors import UserError
from overcooked_pz.layout import LayoutError, load_layout
from overcooked_pz.validation import CONFIG, NON_EMPTY, Bool, Int, Name, Number, validate
from overcooked_pz.yaml_io import read_yaml

Positive = Annotated[int, Int(1)]
NonNegative = Annotated[float, Number(0)]
Fraction = Annotated[float, Number(0, 1)]


@dataclass(frozen=True, config=CONFIG)
class PPOConfig:
    """PPO on the batched kitchen, in self-play or beside a partner (every field is a YAML key of
    the same name)."""

    layout: Name = "cramped_room"
    out: Name = "runs/ppo"
    seed: Annotated[int, Int()] = 0
    total_env_steps: Annotated[int, Int(1, 10**12, "kitchen-steps; 1e12 is years of CPU")] = 6_000_000
    """Kitchen-steps (each moves both players), as JaxMARL counts timesteps."""
    time_limit_min: Annotated[float, Number(1e-9)] | None = None
    """Stop (and save) after this many minutes of training, whatever the step count."""
    num_envs: Annotated[int, Int(1, 65_536, "kitchens stepped at once; more do not fit in memory")] = 64
    rollout_steps: Positive = 128
    horizon: Annotated[int, Int(1, 1_000_000, "ticks per episode, as in sweeps")] = 400
    old_dynamics: Bool = False
    obs: Literal["grid", "vector"] = "grid"
    partner: Name = "self"
    """``self`` (self-play), ``bc`` (a BC model, batched: ``partner_checkpoint``, default the layout's
    shipped ``baselines/bc/checkpoints/<layout>/bc``; ``human_proxy`` likewise, the held-out one) or
    a registered policy's name, run per kitchen (``greedy``)."""
    partner_checkpoint: Name | None = None
    partner_seat: Literal["alternate", "random"] = "alternate"
    """The partner's seat: kitchen i's is i % 2, or drawn at every episode start."""
    hidden: Annotated[tuple[Positive, ...], NON_EMPTY] = (64, 64)
    lr: NonNegative = 2.5e-4
    anneal_lr: Bool = True
    epochs: Positive = 4
    minibatches: Positive = 8
    gamma: Fraction = 0.99
    gae_lambda: Fraction = 0.95
    clip: NonNegative = 0.2
    ent_coef: NonNegative = 0.01
    vf_coef: NonNegative = 0.5
    max_grad_norm: NonNegative = 0.5
    shaped_coef: NonNegative = 1.0
    """Weight of the shaped reward at the start; it falls linearly to 0 over ``shaping_horizon``."""
    shaping_horizon: Positive = 2_500_000
    device: Name = "cpu"
    threads: Annotated[int, Int(1, 1024, "more threads than cores only slow torch down")] = 1
    """torch's threads, and numpy's BLAS threads while training (the BC partner's forward pass)."""
    checkpoint_every: Positive = 10
    """Updates between checkpoints (a checkpoint is also written at the end and on Ctrl-C)."""
    snapshot_every: Positive | None = None
    """Updates between kept copies of the policy (``out/snapshots/update_NNNNN``), e.g. to evaluate
    the learning curve with another partner afterwards; none by default."""
    eval_episodes: Positive = 64
    init_policy: Name | None = None
    """A trained policy (a folder with ``policy.pt``, or a shipped policy's name) whose weights a
    fresh run starts from, e.g. fine-tuning a self-play policy beside a BC partner; its layout,
    observation and network must be the config's. A resumed run ignores it (the checkpoint wins)."""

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
    config = validate(PPOConfig, dict(data))
    try:
        layout = load_layout(config.layout)
    except LayoutError as exc:
        raise UserError(f"layout: {exc}") from None
    if layout.num_players != 2:
        raise UserError(f"layout: PPO here needs a two-player layout; {config.layout!r} has {layout.num_players}")
    if config.partner not in ("self", "bc", "human_proxy"):
        from overcooked_pz.plugins import POLICIES

        if config.partner not in POLICIES:
            names = ", ".join(["self", *sorted({*POLICIES, "bc", "human_proxy"})])
            raise UserError(f"partner: {config.partner!r} is not self or a policy; one of {names}")
    if config.partner_checkpoint is not None and config.partner not in ("bc", "human_proxy"):
        raise UserError(f"partner_checkpoint: only a bc partner reads one (partner is {config.partner!r})")
    if config.batch_size % config.minibatches:
        raise UserError(
            f"minibatches: {config.minibatches} does not divide num_envs x rollout_steps = {config.batch_size}"
        )
    return config
