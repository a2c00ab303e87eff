"""``overcooked-pz train-chooser --out DIR``: train MonTA's learned chooser on layouts it is not evaluated on.

Plays MonTA-oracle games on the learning layouts (the 22 benchmark and 5 classic kitchens minus
``--exclude``), keeps every decision with the simulation's verdict, fits the chooser and writes
``DIR/chooser.json`` (loadable as ``chooser: {kind: learned, path: DIR}`` on ``monta``). Each
round's moments are saved as they finish (``DIR/moments_round{k}.jsonl``), so rerunning the
command after an interruption resumes where it stopped.
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from overcooked_pz.harness.heldout import PAPER_HELD_OUT


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "train-chooser",
        help="train MonTA's learned chooser (picks among the counterfactual candidates without simulating)",
        description=(
            "Harvest MonTA-oracle decisions on the learning layouts (labelled by simulating every candidate "
            "adaptation), fit the chooser, pick its size on the val layouts and save it to OUT, loadable as "
            "chooser: {kind: learned, path: OUT}. Rerun the same command to resume."
        ),
    )
    parser.add_argument("--out", required=True, metavar="DIR", help="where the chooser and its moments go")
    parser.add_argument(
        "--layouts",
        nargs="+",
        default=None,
        help="learning layouts: names, layout files or folders of them (default: the benchmark and classic ones)",
    )
    parser.add_argument(
        "--exclude",
        nargs="*",
        default=None,
        help=f"layouts never learned from: the ones you evaluate on (default: {' '.join(PAPER_HELD_OUT)})",
    )
    parser.add_argument("--val", nargs="+", default=None, help="learning layouts that pick the model size")
    parser.add_argument("--seeds", type=int, default=None, help="games per layout and partner model (default 4)")
    parser.add_argument(
        "--rounds", type=int, default=None, help="extra rounds played by the chooser itself, relabelled (default 0)"
    )
    parser.add_argument(
        "--explore", type=float, default=None, help="share of random picks while harvesting (default 0.25)"
    )
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.set_defaults(func=run)


def summary_lines(summary: dict[str, Any]) -> list[str]:
    """The validation figures beside the trivial pickers, as a reader wants them."""
    val = summary["val"][str(summary["hidden"])]
    lines = [
        f"moments: {summary['moments']['train']} train, {summary['moments']['val']} val; hidden layer {summary['hidden']}",
        "val (picks the simulation's best candidate; regret = reward given up over the horizon):",
    ]
    rows = {"chooser": val, **summary["val_baselines"]}
    lines += [_figure_line(name, r) for name, r in rows.items()]
    strategy = summary.get("strategy")
    if strategy:
        verdict = "kept" if strategy["kept"] else "not kept: no better than always adaptive"
        lines.append(
            f"strategy model, each kitchen predicted by a model fitted without it (regret = points a game; {verdict}):"
        )
        rules = {"model": strategy["leave_one_layout_out"][str(strategy["ridge"])], **strategy["trivial"]}
        lines += [_figure_line(name, r) for name, r in rules.items()]
    return lines


def _figure_line(name: str, r: dict[str, Any]) -> str:
    """A rule's agreement with the best pick (interval, n) and its regret, on one line."""
    lo, hi = r["interval"] or (0.0, 0.0)
    return f"  {name:<15} {r['agree']:.1%} [{lo:.1%}, {hi:.1%}] of n={r['n']}, regret {r['regret']:.2f}"


def run(args: argparse.Namespace) -> int:
    from monta.agent import MonTA
    from monta.training.chooser import ChooserBuild, train_with_progress
    from overcooked_pz.validation import validate

    given = {"layouts": args.layouts, "exclude": args.exclude, "val": args.val, "seeds": args.seeds}
    given.update(rounds=args.rounds, explore=args.explore)
    build = validate(ChooserBuild, {k: v for k, v in given.items() if v is not None}, where="train-chooser")
    chooser = train_with_progress(MonTA, args.out, build, "train-chooser")
    summary = dict(chooser.summary)
    if args.json:
        print(json.dumps(summary, indent=1))
    else:
        learned = len(chooser.train_layouts) + len(chooser.val_layouts)
        print(
            f"saved the chooser to {args.out} (learned from {learned} layouts; never from {', '.join(build.exclude)})"
        )
        print("\n".join(summary_lines(summary)))
    return 0
