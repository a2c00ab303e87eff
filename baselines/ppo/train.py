"""PPO on the batched kitchen (torch). In self-play both players share one network and every
player of every kitchen is an actor; beside a partner (:mod:`baselines.ppo.partners`: a BC human
model, the greedy agent, any policy) the learner holds the other seat of each kitchen. Shaped rewards are annealed away linearly, as in the Overcooked
literature (Carroll et al. 2019; JaxMARL's IPPO), so the policy ends up optimising the sparse
delivery reward.

The output folder holds ``policy.pt`` + ``meta.json`` (what the ``ppo`` partner loads),
``checkpoint.pt`` (everything needed to resume: weights, optimiser, counters, random states and
the kitchens, all tensors or plain data, read with ``weights_only=True``), ``curve.jsonl`` (one
line per update: returns and CleanRL's diagnostics) and ``curve.png`` (the learning curve).
"""

from __future__ import annotations

import contextlib
import json
import math
import pickle
import re
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

import numpy as np
import torch
from torch.distributions import Categorical

from baselines.ppo.config import PPOConfig
from baselines.ppo.evaluate import evaluate, mean_ci
from baselines.ppo.model import ActorCritic, load_policy, save_policy
from baselines.ppo.partners import joint_actions, learner_slots, make_partner, obs_type, split_obs, vector_size
from overcooked_pz.errors import UserError
from overcooked_pz.progress import Progress
from overcooked_pz.vector import BatchedKitchen

CHECKPOINT = "checkpoint.pt"
CURVE = "curve.jsonl"
SNAPSHOTS = "snapshots"
COMPATIBLE = (
    "layout", "obs", "hidden", "num_envs", "horizon", "old_dynamics", "partner", "partner_checkpoint", "partner_seat"
)  # fmt: skip
"""Fields a resumed run must share with the checkpoint."""


@dataclass(frozen=True)
class TrainResult:
    out: Path
    updates: int
    env_steps: int
    wall_s: float
    evaluation: dict[str, Any]


class _Trainer:
    def __init__(self, config: PPOConfig, stream: TextIO | None) -> None:
        self.config = config
        self.stream = stream
        self.out = Path(config.out)
        torch.set_num_threads(config.threads)
        torch.manual_seed(config.seed)
        self.rng = np.random.default_rng(config.seed)
        self.partner = make_partner(
            config.partner, config.partner_checkpoint, config.partner_seat, config.layout, config.num_envs,
            config.seed, vector_size(config.layout, config.horizon), config.old_dynamics,
        )  # fmt: skip
        self.kitchens = BatchedKitchen(
            config.layout,
            config.num_envs,
            horizon=config.horizon,
            old_dynamics=config.old_dynamics,
            obs_type=obs_type(config.obs, self.partner),
        )
        self.obs = self.kitchens.reset()
        self.obs_size = int(np.prod(split_obs(self.obs, config.obs)[0].shape[2:]))
        self.device = config.device
        try:
            self.model = ActorCritic(self.obs_size, config.hidden).to(self.device)
        except (RuntimeError, AssertionError) as exc:
            raise UserError(f"device: cannot use {config.device!r}: {exc}") from None
        self.optimizer = torch.optim.Adam(self.model.parameters(), lr=config.lr, eps=1e-5)
        self.update = 0
        self.env_steps = 0
        self.wall_s = 0.0
        self.episode_sparse = np.zeros(config.num_envs)
        self.episode_shaped = np.zeros(config.num_envs)

    # ------------------------------------------------------------ checkpoints
    def save(self) -> None:
        self.out.mkdir(parents=True, exist_ok=True)
        k = self.kitchens.kitchen
        state = {
            "format": "overcooked_pz.ppo.checkpoint/2",
            "model": self.model.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "update": self.update,
            "env_steps": self.env_steps,
            "wall_s": self.wall_s,
            "config": self.config.to_dict(),
            "numpy_rng": self.rng.bit_generator.state,
            "torch_rng": torch.get_rng_state(),
            "kitchens": {name: torch.from_numpy(getattr(k, name).copy()) for name in k._FIELDS},
            "episode_sparse": torch.from_numpy(self.episode_sparse.copy()),
            "episode_shaped": torch.from_numpy(self.episode_shaped.copy()),
            "partner": None if self.partner is None else self.partner.state(),
        }
        torch.save(state, self.out / (CHECKPOINT + ".tmp"))
        (self.out / (CHECKPOINT + ".tmp")).replace(self.out / CHECKPOINT)
        save_policy(self.out, self.model, self.meta())

    def meta(self, evaluation: dict[str, Any] | None = None) -> dict[str, Any]:
        c = self.config
        return {
            "kind": "overcooked_pz ppo self-play" if c.partner == "self" else f"overcooked_pz ppo with {c.partner}",
            "layout": c.layout,
            "obs": c.obs,
            "obs_shape": list(split_obs(self.obs, c.obs)[0].shape[2:]),
            "obs_size": self.obs_size,
            "hidden": list(c.hidden),
            "horizon": c.horizon,
            "old_dynamics": c.old_dynamics,
            "partner": c.partner,
            "partner_checkpoint": c.partner_checkpoint,
            "partner_seat": c.partner_seat,
            "updates": self.update,
            "env_steps": self.env_steps,
            "wall_s": round(self.wall_s, 1),
            "config": c.to_dict(),
            "evaluation": evaluation,
        }

    def load(self) -> bool:
        path = self.out / CHECKPOINT
        if not path.exists():
            return False
        try:
            state = torch.load(path, map_location=self.device, weights_only=True)
        except pickle.UnpicklingError as exc:
            lines = [ln.strip() for ln in str(exc).splitlines() if "GLOBAL" in ln or "Unsupported" in ln]
            first = re.sub(r"^.*?(Unsupported global: GLOBAL \S+).*$", r"\1", lines[0]) if lines else type(exc).__name__
            raise UserError(
                f"{path}: refused: it holds more than tensors and plain data ({first}); "
                "not loaded, rerun with --restart (an old-format checkpoint too)"
            ) from None
        except (OSError, RuntimeError, EOFError) as exc:
            raise UserError(
                f"{path}: cannot read the checkpoint ({str(exc).splitlines()[0]}); rerun with --restart"
            ) from None
        if not isinstance(state, dict) or state.get("format") != "overcooked_pz.ppo.checkpoint/2":
            raise UserError(f"{path}: not a checkpoint of this release (format field); rerun with --restart")
        saved = state["config"]
        for key in COMPATIBLE:
            mine = self.config.to_dict()[key]
            if saved.get(key) != mine:
                raise UserError(
                    f"{path}: the checkpoint has {key} {saved.get(key)!r}, the config {mine!r}; "
                    "rerun with --restart or another out"
                )
        self.model.load_state_dict(state["model"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.update, self.env_steps, self.wall_s = state["update"], state["env_steps"], state["wall_s"]
        self.rng.bit_generator.state = state["numpy_rng"]
        torch.set_rng_state(state["torch_rng"])
        k = self.kitchens.kitchen
        for name, value in state["kitchens"].items():
            getattr(k, name)[...] = value.numpy()
        self.episode_sparse = state["episode_sparse"].numpy().copy()
        self.episode_shaped = state["episode_shaped"].numpy().copy()
        if self.partner is not None:
            self.partner.load_state(state["partner"])
        self.obs = self.kitchens.observe()
        return True

    def init_from(self, checkpoint: str) -> None:
        """Start from a trained policy's weights (fresh optimiser and counters); one line naming
        the field if the policy does not fit this config."""
        from baselines.ppo.policy import resolve_checkpoint

        try:
            model, meta = load_policy(resolve_checkpoint(checkpoint), self.device)
        except UserError as exc:
            raise UserError(f"init_policy: {exc}") from None
        c = self.config
        mine = {"layout": c.layout, "obs": c.obs, "obs_size": self.obs_size, "hidden": list(c.hidden)}
        for key, value in mine.items():
            if meta.get(key) != value:
                raise UserError(
                    f"init_policy: {checkpoint}: the policy has {key} {meta.get(key)!r}, the config {value!r}"
                )
        self.model.load_state_dict(model.state_dict())

    # ------------------------------------------------------------ training
    def shaped_coef(self) -> float:
        c = self.config
        return max(0.0, c.shaped_coef * (1.0 - self.env_steps / c.shaping_horizon))

    def rollout(self) -> dict[str, Any]:
        c = self.config
        n = c.num_envs
        actors = n * 2 if self.partner is None else n
        T = c.rollout_steps
        obs_buf = torch.zeros((T, actors, self.obs_size), dtype=torch.float32, device=self.device)
        act_buf = torch.zeros((T, actors), dtype=torch.long, device=self.device)
        logp_buf = torch.zeros((T, actors), device=self.device)
        val_buf = torch.zeros((T, actors), device=self.device)
        rew_buf = torch.zeros((T, actors), device=self.device)
        done_buf = torch.zeros((T, actors), device=self.device)
        finished_sparse: list[float] = []
        finished_shaped: list[float] = []
        coef = self.shaped_coef()
        for t in range(T):
            slots = learner_slots(n, self.partner)
            mine, vector = split_obs(self.obs, c.obs)
            x = torch.from_numpy(mine[slots].reshape(actors, -1)).to(device=self.device, dtype=torch.float32)
            with torch.no_grad():
                logits, value = self.model(x)
                dist = Categorical(logits=logits)
                action = dist.sample()
            obs_buf[t] = x
            act_buf[t] = action
            logp_buf[t] = dist.log_prob(action)
            val_buf[t] = value
            out = self.kitchens.step(joint_actions(self.kitchens, self.partner, action.cpu().numpy(), slots, vector))
            team = out.sparse.sum(axis=1)
            own_shaped = out.shaped[slots]
            reward = team[slots[0]].astype(np.float32) + coef * own_shaped
            rew_buf[t] = torch.from_numpy(reward.astype(np.float32)).to(self.device)
            done_buf[t] = torch.from_numpy(out.done[slots[0]].astype(np.float32)).to(self.device)
            self.episode_sparse += team
            self.episode_shaped += np.bincount(slots[0], own_shaped, minlength=n)
            if out.done.any():
                finished_sparse += self.episode_sparse[out.done].tolist()
                finished_shaped += self.episode_shaped[out.done].tolist()
                self.episode_sparse[out.done] = 0
                self.episode_shaped[out.done] = 0
                if self.partner is not None:
                    self.partner.episode_start(out.done, self.kitchens)
            self.obs = out.obs
        slots = learner_slots(n, self.partner)
        last_x = split_obs(self.obs, c.obs)[0][slots].reshape(actors, -1)
        with torch.no_grad():
            _, last_value = self.model(torch.from_numpy(last_x).to(device=self.device, dtype=torch.float32))
        adv = torch.zeros_like(rew_buf)
        gae = torch.zeros(actors, device=self.device)
        for t in reversed(range(T)):
            next_value = last_value if t == T - 1 else val_buf[t + 1]
            alive = 1.0 - done_buf[t]
            delta = rew_buf[t] + c.gamma * next_value * alive - val_buf[t]
            gae = delta + c.gamma * c.gae_lambda * alive * gae
            adv[t] = gae
        self.env_steps += n * T
        return {
            "obs": obs_buf.reshape(T * actors, -1),
            "actions": act_buf.reshape(-1),
            "logp": logp_buf.reshape(-1),
            "values": val_buf.reshape(-1),
            "advantages": adv.reshape(-1),
            "returns": (adv + val_buf).reshape(-1),
            "finished_sparse": finished_sparse,
            "finished_shaped": finished_shaped,
            "shaped_coef": coef,
        }

    def learn(self, batch: dict[str, Any]) -> dict[str, float]:
        c = self.config
        if c.anneal_lr:
            for group in self.optimizer.param_groups:
                group["lr"] = c.lr * max(0.0, 1.0 - self.update / c.num_updates)
        size = batch["obs"].shape[0]
        mb = size // c.minibatches
        stats = {"policy_loss": 0.0, "value_loss": 0.0, "entropy": 0.0, "approx_kl": 0.0, "clipfrac": 0.0}
        count = 0
        for _ in range(c.epochs):
            order = torch.from_numpy(self.rng.permutation(size)).to(self.device)
            for start in range(0, size - mb + 1, mb):
                idx = order[start : start + mb]
                logits, value = self.model(batch["obs"][idx])
                dist = Categorical(logits=logits)
                logp = dist.log_prob(batch["actions"][idx])
                adv = batch["advantages"][idx]
                adv = (adv - adv.mean()) / (adv.std() + 1e-8)
                log_ratio = logp - batch["logp"][idx]
                ratio = torch.exp(log_ratio)
                policy_loss = -torch.min(ratio * adv, ratio.clamp(1 - c.clip, 1 + c.clip) * adv).mean()
                old_v, ret = batch["values"][idx], batch["returns"][idx]
                clipped_v = old_v + (value - old_v).clamp(-c.clip, c.clip)
                value_loss = 0.5 * torch.max((value - ret) ** 2, (clipped_v - ret) ** 2).mean()
                entropy = dist.entropy().mean()
                loss = policy_loss + c.vf_coef * value_loss - c.ent_coef * entropy
                self.optimizer.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(self.model.parameters(), c.max_grad_norm)
                self.optimizer.step()
                stats["policy_loss"] += policy_loss.item()
                stats["value_loss"] += value_loss.item()
                stats["entropy"] += entropy.item()
                with torch.no_grad():  # CleanRL's diagnostics: how far the update moved the policy
                    stats["approx_kl"] += ((ratio - 1) - log_ratio).mean().item()
                    stats["clipfrac"] += ((ratio - 1.0).abs() > c.clip).float().mean().item()
                count += 1
        self.update += 1
        out = {k: v / max(count, 1) for k, v in stats.items()}
        out["explained_variance"] = explained_variance(batch["values"], batch["returns"])
        out["lr"] = self.optimizer.param_groups[0]["lr"]
        return out

    def log(self, batch: dict[str, Any], stats: dict[str, float], elapsed: float) -> dict[str, Any]:
        sparse, half = mean_ci(batch["finished_sparse"])
        shaped, _ = mean_ci(batch["finished_shaped"])
        line = {
            "update": self.update,
            "env_steps": self.env_steps,
            "wall_s": round(self.wall_s, 2),
            "shaped_coef": round(batch["shaped_coef"], 4),
            "episodes": len(batch["finished_sparse"]),
            "sparse_mean": None if math.isnan(sparse) else round(sparse, 3),
            "sparse_ci95": None if math.isnan(half) else round(half, 3),
            "shaped_mean": None if math.isnan(shaped) else round(shaped, 3),
            "steps_per_s": round(self.config.batch_size / elapsed, 1) if elapsed > 0 else None,
            **{k: None if math.isnan(v) else round(v, 5) for k, v in stats.items()},
        }
        with (self.out / CURVE).open("a") as fh:
            fh.write(json.dumps(line) + "\n")
        return line


def explained_variance(values: torch.Tensor, returns: torch.Tensor) -> float:
    """1 - Var(returns - values) / Var(returns): how much of the return the critic predicts
    (1 perfect, 0 no better than a constant, NaN when the returns do not vary)."""
    var = returns.var().item()
    return float("nan") if var == 0 else 1.0 - (returns - values).var().item() / var


def _tensorboard(out: Path) -> Any:
    """A TensorBoard writer into ``out/tensorboard`` (one line if the package is missing)."""
    try:
        from torch.utils.tensorboard import SummaryWriter
    except ImportError as exc:
        raise UserError(f"--tensorboard: needs the tensorboard package ({exc}); pip install tensorboard") from None
    return SummaryWriter(str(out / "tensorboard"))


def blas_threads(threads: int) -> contextlib.AbstractContextManager[Any]:
    """numpy's BLAS held to ``threads`` threads while training (threadpoolctl, when installed): the
    BC partner's small matrix products ran 5x slower on two BLAS threads on a loaded 2-core machine
    (``python -m benchmarks bc_partner``), as torch does (``threads``)."""
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        return contextlib.nullcontext()
    return threadpool_limits(threads, user_api="blas")


def train(
    config: PPOConfig, stream: TextIO | None = sys.stderr, restart: bool = False, tensorboard: bool = False
) -> TrainResult:
    """Train (or resume) as the config says; writes the folder described in the module doc
    (``tensorboard``: also TensorBoard event files in ``out/tensorboard``)."""
    with blas_threads(config.threads):
        return _train(config, stream, restart, tensorboard)


def _train(config: PPOConfig, stream: TextIO | None, restart: bool, tensorboard: bool) -> TrainResult:
    out = Path(config.out)
    writer = _tensorboard(out) if tensorboard else None
    if restart and out.exists():
        for name in (CHECKPOINT, CURVE, "policy.pt", "meta.json", "curve.png"):
            (out / name).unlink(missing_ok=True)
        for snapshot in sorted((out / SNAPSHOTS).glob("update_*")):
            for name in ("policy.pt", "meta.json"):
                (snapshot / name).unlink(missing_ok=True)
            snapshot.rmdir()
    trainer = _Trainer(config, stream)
    resumed = trainer.load()
    if not resumed and config.init_policy is not None:
        trainer.init_from(config.init_policy)
        _say(stream, f"starting from the weights of {config.init_policy}")
    out.mkdir(parents=True, exist_ok=True)
    if not resumed:
        (out / CURVE).unlink(missing_ok=True)
    limit = None if config.time_limit_min is None else config.time_limit_min * 60
    total_episodes = config.num_updates * config.batch_size // config.horizon
    progress = Progress(
        total_episodes, stream, unit="episodes", done=trainer.env_steps // config.horizon,
        limit_s=None if limit is None else max(0.0, limit - trainer.wall_s),
    )  # fmt: skip
    partner = "self-play" if config.partner == "self" else f"partner {config.partner} ({config.partner_seat} seats)"
    _say(stream, f"{'resuming at update ' + str(trainer.update) if resumed else 'training'}: {config.layout}, "
         f"{config.num_envs} kitchens, {partner}, {config.num_updates} updates of {config.batch_size} kitchen-steps, "
         f"torch threads {config.threads}, device {config.device}")  # fmt: skip
    learned_under = getattr(getattr(trainer.partner, "model", None), "meta", {}).get("old_dynamics")
    if learned_under is not None and learned_under != config.old_dynamics:
        _say(stream, f"note: the {config.partner} partner learned under old_dynamics {learned_under}; "
             f"the config has old_dynamics {config.old_dynamics}")  # fmt: skip
    if resumed and trainer.update >= config.num_updates:
        _say(stream, f"nothing to train: the checkpoint has all {config.num_updates} updates of total_env_steps "
             f"{config.total_env_steps:,}; raise it to train on, or --restart")  # fmt: skip
    elif resumed and limit is not None and trainer.wall_s >= limit:
        _say(stream, f"nothing to train: the checkpoint has used its time limit ({trainer.wall_s / 60:.1f} of "
             f"time_limit_min {config.time_limit_min:g}); raise it to train on, or --restart")  # fmt: skip
    last_line, last_sparse = 0.0, "-"
    try:
        while trainer.update < config.num_updates and (limit is None or trainer.wall_s < limit):
            t0 = time.perf_counter()
            batch = trainer.rollout()
            stats = trainer.learn(batch)
            elapsed = time.perf_counter() - t0
            trainer.wall_s += elapsed
            line = trainer.log(batch, stats, elapsed)
            if writer is not None:
                for key, value in line.items():
                    if key not in ("update", "env_steps") and isinstance(value, (int, float)):
                        writer.add_scalar(key, value, line["env_steps"])
            if line["episodes"]:
                last_sparse = (f"sparse {line['sparse_mean']:.1f} ± {line['sparse_ci95'] or 0.0:.1f}, "
                               f"shaped {line['shaped_mean']:.1f} (n {line['episodes']})")  # fmt: skip
            progress.update(line["episodes"], postfix=f"per episode: {last_sparse}")
            if time.perf_counter() - last_line > 30 or trainer.update == config.num_updates:
                last_line = time.perf_counter()
                _say(stream, f"update {trainer.update}/{config.num_updates}: {trainer.env_steps:,} steps, "
                     f"per episode: {last_sparse}, shaped coef {line['shaped_coef']:.2f}, "
                     f"approx_kl {line['approx_kl']:.4f}, explained variance {line['explained_variance']}, "
                     f"{line['steps_per_s']} steps/s, {trainer.wall_s / 60:.1f} min")  # fmt: skip
            if trainer.update % config.checkpoint_every == 0:
                trainer.save()
            if config.snapshot_every and trainer.update % config.snapshot_every == 0:
                save_policy(out / SNAPSHOTS / f"update_{trainer.update:05d}", trainer.model, trainer.meta())
    except KeyboardInterrupt:
        trainer.save()
        progress.close()
        _say(stream, f"interrupted: checkpoint saved at update {trainer.update} in {out}; rerun to resume")
        raise
    finally:
        if writer is not None:
            writer.close()
    progress.close()
    if limit is not None and trainer.wall_s >= limit and trainer.update < config.num_updates:
        _say(stream, f"time limit: stopped at update {trainer.update}/{config.num_updates} after "
             f"{trainer.wall_s / 60:.1f} min (time_limit_min {config.time_limit_min:g})")  # fmt: skip
    trainer.save()
    evaluation = evaluate(trainer.model, config, config.eval_episodes)
    save_policy(out, trainer.model, trainer.meta(evaluation))
    plot_curve(out)
    return TrainResult(out, trainer.update, trainer.env_steps, trainer.wall_s, evaluation)


def _say(stream: TextIO | None, text: str) -> None:
    if stream is not None:
        stream.write(("\n" if getattr(stream, "isatty", lambda: False)() else "") + text + "\n")
        stream.flush()


def read_curve(out: str | Path) -> list[dict[str, Any]]:
    path = Path(out) / CURVE
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()] if path.exists() else []


def plot_curve(out: str | Path) -> Path | None:
    """``curve.png``: sparse reward per episode (mean and 95% band) against kitchen-steps, with
    the shaped-reward weight; None if matplotlib is missing."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    rows = [r for r in read_curve(out) if r.get("sparse_mean") is not None]
    if not rows:
        return None
    x = np.array([r["env_steps"] for r in rows]) / 1e6
    y = np.array([r["sparse_mean"] for r in rows])
    h = np.array([r["sparse_ci95"] or 0.0 for r in rows])
    meta_path = Path(out) / "meta.json"
    meta = json.loads(meta_path.read_text()) if meta_path.exists() else {}
    partner = meta.get("partner", "self")
    who = "self-play" if partner == "self" else f"with {partner}"
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(x, y, color="tab:blue", label=f"sparse reward / episode ({who})")
    ax.fill_between(x, y - h, y + h, color="tab:blue", alpha=0.2)
    if partner == "self":
        ax.axhline(150, color="grey", ls="--", lw=0.8, label="target 150")
    ax.set_ylim(bottom=0)
    ax.set_xlabel("kitchen-steps (millions)")
    ax.set_ylabel("sparse reward per 400-step episode")
    ax2 = ax.twinx()
    ax2.plot(x, [r["shaped_coef"] for r in rows], color="tab:orange", lw=0.8, label="shaped-reward weight")
    ax2.set_ylabel("shaped-reward weight")
    ax2.set_ylim(0, 1.05)
    handles = ax.get_legend_handles_labels()[0] + ax2.get_legend_handles_labels()[0]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
    ax.set_title(
        f"PPO {who} on {meta.get('layout', '?')}: {x[-1]:.1f}M kitchen-steps in {rows[-1]['wall_s'] / 60:.1f} min",
        fontsize=10,
    )
    fig.tight_layout(rect=(0, 0.06, 1, 1))  # the legend sits below the axes, covering no line
    path = Path(out) / "curve.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
