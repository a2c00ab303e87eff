"""``overcooked-pz train-bc``: behaviour-cloned people from the human games (needs torch).

Trains the ``bc`` model (on a layout's train games) and the ``human_proxy`` (on its test games)
and writes each as ``weights.npz`` + ``meta.json``, playable without torch by the ``bc`` and
``human_proxy`` partners (``params: {checkpoint: DIR}``).
"""

from __future__ import annotations

import argparse
import sys


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "train-bc",
        help="train behaviour-cloned partners (bc, human_proxy) on the human games (needs torch)",
        description=(
            "Train a small MLP per layout and role on the 2019 human games: bc on the train games, human_proxy "
            "on the test games (Carroll et al. 2019); score it on the other split's games; write "
            "OUT/<layout>/<role>/{weights.npz,meta.json}."
        ),
    )
    parser.add_argument("--layouts", nargs="*", default=None, help="layouts (default: the five with human games)")
    parser.add_argument(
        "--roles", nargs="*", choices=("bc", "human_proxy"), default=["bc", "human_proxy"], help="default: both"
    )
    parser.add_argument("--out", default="runs/bc", help="output folder (default runs/bc)")
    parser.add_argument("--data", default=None, help="a human-data folder (default: the shipped one)")
    parser.add_argument("--hidden", type=int, nargs="+", default=[64, 64], help="hidden layer sizes (default 64 64)")
    parser.add_argument("--epochs", type=int, default=40, help="most epochs (default 40; stops early)")
    parser.add_argument("--seed", type=int, default=0, help="seed (default 0)")
    parser.add_argument(
        "--obs",
        choices=("featurized", "vector"),
        default="featurized",
        help="observation: featurized (Carroll et al.'s featurize_state, default) or vector",
    )
    parser.add_argument(
        "--ticks", choices=("all", "moves"), default="all", help="learn from all ticks (default) or only moves"
    )
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from baselines.bc.train import TrainSettings, encoder, train_bc
    from overcooked_pz.errors import UserError
    from overcooked_pz.human_data import LAYOUTS, load_games

    if args.epochs < 1 or any(h < 1 for h in args.hidden):
        raise UserError(f"--epochs and --hidden: expected positive numbers, got {args.epochs} and {args.hidden}")
    layouts = args.layouts or list(LAYOUTS)
    for name in layouts:  # an unknown layout is refused before any training
        load_games(name, folder=args.data)
    settings = TrainSettings(
        hidden=tuple(args.hidden), epochs=args.epochs, seed=args.seed, obs_type=args.obs, ticks=args.ticks
    )
    encoded = encoder(settings.obs_type)  # each game encoded once, for both roles
    for layout in layouts:
        for role in args.roles:
            out = f"{args.out}/{layout}/{role}"
            meta = train_bc(layout, role, out, settings=settings, data=args.data, progress=sys.stderr, encoded=encoded)
            model, stay = meta["held_out"]["model"], meta["held_out"]["always_stay"]
            print(
                f"{layout} {role}: held-out {meta['held_out']['split']} games (n={model['games']}, "
                f"{model['pairs']} pairs): nll {model['nll']:.3f} (always stay {stay['nll']:.3f}), "
                f"accuracy {model['accuracy']:.1%} (always stay {stay['accuracy']:.1%}) -> {out}"
            )
    return 0
