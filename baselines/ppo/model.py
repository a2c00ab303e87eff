"""The actor-critic network (torch): two tanh MLPs over the flattened observation, as JaxMARL's
IPPO baseline for Overcooked uses, and its save/load format (``policy.pt`` + ``meta.json``)."""

from __future__ import annotations

import json
import math
import pickle
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import torch
from torch import nn

from overcooked_pz.constants import NUM_ACTIONS
from overcooked_pz.errors import UserError

POLICY_FILE = "policy.pt"
META_FILE = "meta.json"


def _mlp(sizes: Sequence[int], out: int, out_gain: float) -> nn.Sequential:
    layers: list[nn.Module] = []
    for a, b in zip(sizes[:-1], sizes[1:]):
        layers += [_init(nn.Linear(a, b), math.sqrt(2)), nn.Tanh()]
    layers.append(_init(nn.Linear(sizes[-1], out), out_gain))
    return nn.Sequential(*layers)


def _init(layer: nn.Linear, gain: float) -> nn.Linear:
    nn.init.orthogonal_(layer.weight, gain)
    nn.init.zeros_(layer.bias)
    return layer


class ActorCritic(nn.Module):
    """Separate actor and critic MLPs (orthogonal init, small final actor layer)."""

    def __init__(self, obs_size: int, hidden: Sequence[int]) -> None:
        super().__init__()
        self.obs_size = obs_size
        self.actor = _mlp([obs_size, *hidden], NUM_ACTIONS, 0.01)
        self.critic = _mlp([obs_size, *hidden], 1, 1.0)

    def forward(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.actor(obs), self.critic(obs).squeeze(-1)


def save_policy(folder: Path, model: ActorCritic, meta: dict[str, Any]) -> None:
    """Write the weights and what is needed to rebuild the network and its observation."""
    folder.mkdir(parents=True, exist_ok=True)
    torch.save(model.state_dict(), folder / (POLICY_FILE + ".tmp"))
    (folder / (POLICY_FILE + ".tmp")).replace(folder / POLICY_FILE)
    (folder / META_FILE).write_text(json.dumps(meta, indent=1))


def load_policy(folder: str | Path, device: str = "cpu") -> tuple[ActorCritic, dict[str, Any]]:
    """The network and metadata of a trained policy folder (a UserError if it is not one)."""
    folder = Path(folder)
    try:
        meta = json.loads((folder / META_FILE).read_text())
    except OSError as exc:
        raise UserError(
            f"{folder}: not a trained PPO policy folder (no readable {META_FILE}: {exc.strerror})"
        ) from None
    except json.JSONDecodeError as exc:
        raise UserError(f"{folder / META_FILE}: invalid JSON: {exc}") from None
    try:
        model = ActorCritic(int(meta["obs_size"]), [int(h) for h in meta["hidden"]])
    except (KeyError, TypeError, ValueError) as exc:
        raise UserError(f"{folder / META_FILE}: obs_size and hidden: expected integers ({exc!r})") from None
    try:
        state = torch.load(folder / POLICY_FILE, map_location=device, weights_only=True)  # never unpickles code
    except (pickle.UnpicklingError, RuntimeError, EOFError, ValueError, TypeError) as exc:
        raise UserError(f"{folder / POLICY_FILE}: refused: not a file of tensors ({_first_line(exc)})") from None
    except OSError as exc:
        raise UserError(f"{folder / POLICY_FILE}: cannot read: {exc.strerror or exc}") from None
    try:
        model.load_state_dict(state)
    except (KeyError, TypeError, RuntimeError) as exc:
        raise UserError(
            f"{folder / POLICY_FILE}: weights do not fit meta.json's network ({_first_line(exc)})"
        ) from None
    model.to(device).eval()
    return model, meta


def _first_line(exc: BaseException) -> str:
    """An exception's first line, short (torch's messages run to a screen)."""
    text = str(exc).strip()
    return text.splitlines()[0][:160] if text else type(exc).__name__
