"""``overcooked-pz train-modes --out DIR``: train the mode model of MonTA's mode switch on generated kitchens.

Generates its training kitchens from its own generator seeds (never an evaluation config's),
harvests counterfactual forks on them (work vs park for the rest of the game, with the greedy and
humanlike training partners), fits the model, picks its gate on the val kitchens and saves it to
``DIR`` (``mode_model.json``, ``provenance.json``, ``kitchens/``), loadable as
``mode_model: {kind: modes, path: DIR}`` on ``monta`` with ``strategy: modes``. The forks are
saved game by game (``DIR/forks.jsonl``): rerunning the command resumes.
"""

from __future__ import annotations

import argparse
import json


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "train-modes",
        help="train the mode model of MonTA's live switch between working and parking",
        description=(
            "Harvest counterfactual forks (the rest of the game worked vs parked) on kitchens generated from the "
            "training seeds, fit the mode model, gate it on the val kitchens and save it to OUT, loadable as "
            "mode_model: {kind: modes, path: OUT} with strategy: modes. Rerun the same command to resume."
        ),
    )
    parser.add_argument("--out", required=True, metavar="DIR", help="where the model, its kitchens and forks go")
    parser.add_argument("--seeds", type=int, default=1, help="data games per kitchen and partner (default 1)")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from monta.training.modes import train_modes
    from overcooked_pz.errors import UserError

    if args.seeds < 1:
        raise UserError(f"train-modes --seeds: expected a whole number >= 1, got {args.seeds}")
    model = train_modes(args.out, seeds=args.seeds)
    summary = dict(model.summary)
    if args.json:
        print(json.dumps({**summary, "margin": model.margin}, indent=1))
        return 0
    forks = summary["forks"]
    gate = "gated off (no margin won points on the val kitchens)" if model.margin is None else f"margin {model.margin:g}"
    print(f"saved the mode model to {args.out}: {forks['train']} train forks, {forks['val']} val forks; switch {gate}")
    print(
        f"val: mean abs error {summary['val_mae']:.1f} points (constant {summary['val_mae_constant']:.1f}), "
        f"sign agreement {summary['val_sign_agreement']:.1%}"
    )
    gains = ", ".join(f"{m}: {g:+.2f}" for m, g in summary["val_switch_gain_by_margin"].items())
    print(f"val points won per fork by switching, by margin: {gains}")
    return 0
