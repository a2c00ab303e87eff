"""``overcooked-pz train-ppo CONFIG.yaml``: PPO on the batched kitchen, in self-play or beside a
partner (a BC human model, the greedy agent, any policy: the config's ``partner``), resumably.

Rerunning the same command after an interruption continues from the checkpoint in the config's
``out``; ``--restart`` discards it. The folder it writes loads as the partner
``{name: ppo, params: {checkpoint: OUT}}``. Needs torch (``pip install 'overcooked-pz[llm]'`` or
any torch build).
"""

from __future__ import annotations

import argparse
import json
import signal
import sys

from overcooked_pz.cli.train_monitor import _interrupt  # SIGTERM as Ctrl-C: the checkpoint is saved
from overcooked_pz.errors import UserError


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "train-ppo",
        help="train a PPO partner on the batched kitchen, in self-play or beside a BC model or policy (torch)",
        description=(
            "PPO on N batched kitchens, in self-play (both players share one network) or beside the "
            "config's partner (bc: a behaviour-cloned human model; greedy or any policy), with the shaped "
            "reward annealed to 0; progress, checkpoints every few updates, resume on rerun, a "
            "learning curve (curve.jsonl with CleanRL's diagnostics, curve.png) and a final evaluation "
            "with the training partner."
        ),
    )
    parser.add_argument("config", metavar="CONFIG", help="training YAML (e.g. configs/ppo_cramped.yaml)")
    parser.add_argument("--out", default=None, help="output folder (default: the config's out)")
    parser.add_argument("--device", default=None, help="torch device (default: the config's, cpu)")
    parser.add_argument("--threads", type=int, default=None, help="torch threads (default: the config's, 1)")
    parser.add_argument("--seed", type=int, default=None, help="training seed (default: the config's)")
    parser.add_argument(
        "--time-limit-min", type=float, default=None,
        help="minutes of training (default: the config's time_limit_min); raise it to train a finished run on",
    )  # fmt: skip
    parser.add_argument("--restart", action="store_true", help="discard a checkpoint in OUT and train from scratch")
    parser.add_argument("--check", action="store_true", help="validate the config, then stop")
    parser.add_argument("--quiet", action="store_true", help="no progress output")
    parser.add_argument(
        "--tensorboard", action="store_true", help="also log to OUT/tensorboard (needs the tensorboard package)"
    )
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from baselines.ppo.config import load_config

    given = {"out": args.out, "device": args.device, "threads": args.threads, "time_limit_min": args.time_limit_min,
             "seed": args.seed}  # fmt: skip
    overrides = {k: v for k, v in given.items() if v is not None}
    config = load_config(args.config, overrides)
    if args.check:
        print(json.dumps(config.to_dict(), indent=1))
        return 0
    try:
        from baselines.ppo.train import train
    except ImportError as exc:
        raise UserError(f"train-ppo needs torch ({exc}); install a torch build first") from None
    previous = signal.signal(signal.SIGTERM, _interrupt)  # a killed job saves its checkpoint too
    try:
        result = train(config, None if args.quiet else sys.stderr, restart=args.restart, tensorboard=args.tensorboard)
    finally:
        signal.signal(signal.SIGTERM, previous)
    ev = result.evaluation
    print(
        f"policy: {result.out} ({result.updates} updates, {result.env_steps:,} kitchen-steps, {result.wall_s / 60:.1f} min)"
    )
    with_whom = "self-play" if config.partner == "self" else f"with partner {config.partner}"
    print(
        f"{with_whom}: sparse reward per {config.horizon}-step episode {ev['sparse_mean']} ± {ev['sparse_ci95']} "
        f"(95% CI, n {ev['episodes']} episodes)"
    )
    for seat in (0, 1):
        if f"learner_seat{seat}" in ev:
            s = ev[f"learner_seat{seat}"]
            print(f"  learner in seat {seat}: {s['sparse_mean']} ± {s['sparse_ci95']} (n {s['episodes']})")
    print(f"learning curve: {result.out / 'curve.png'}; pair it as {{name: ppo, params: {{checkpoint: {result.out}}}}}")
    return 0
