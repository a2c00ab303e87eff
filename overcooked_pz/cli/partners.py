"""``overcooked-pz partners``: how human-like the partners are.

``likeness`` scores registered policies against held-out 2019 human games
(:mod:`overcooked_pz.likeness`) and writes the table and plot; ``fit-humanlike`` fits the
human-paced greedy partner to the train games (:mod:`baselines.humanlike_fit`).
"""

from __future__ import annotations

import argparse
import logging
from collections.abc import Callable
from pathlib import Path

from overcooked_pz.errors import UserError

log = logging.getLogger(__name__)

DEFAULT_ROWS = (
    "people",
    "stay",
    "repeat_last",
    "random",
    "greedy",
    "instructable",
    "humanlike",
    "ppo",
    "bc",
    "bc+human_proxy",
    "people@train",
    "greedy@train",
    "human_proxy@train",
)
"""The rows of the shipped table. The human proxy is trained on the test games, so it (and the
rows it is compared with) is scored on the train games."""
PREDICTORS = ("people", "repeat_last")
"""Rows that are not policies: the people's own actions, and their previous action repeated."""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "partners",
        help="human-likeness of partners; fit the human-paced greedy",
        description="How close each partner plays to the people of the 2019 games.",
    )
    sub = parser.add_subparsers(dest="action", required=True, metavar="ACTION")
    lk = sub.add_parser(
        "likeness",
        help="score partners against held-out human games: table (md, csv) and plot",
        description=(
            "Each partner acts in every recorded state for the person's seat and is compared with the person's "
            "action: log-likelihood, accuracy (all ticks, move ticks), stay share, no-op interacts, moves into "
            "the partner, and the pair's score in 400 ticks from the game's start (2019 rules), each with n and a "
            "95% bootstrap interval; beside 'people', 'stay', 'repeat_last' and 'random'. Writes "
            "OUT/likeness.{md,csv,json,png}."
        ),
    )
    lk.add_argument(
        "--rows",
        default=",".join(DEFAULT_ROWS),
        help=(
            "comma-separated rows: a registered policy, 'people', 'repeat_last', or 'A+B' (a pair, score only), "
            "each optionally '@train' or '@test' (the games scored; default test). Default: the shipped table's rows"
        ),
    )
    lk.add_argument("--layouts", default=None, help="comma-separated layouts (default: the five the people played)")
    lk.add_argument("--max-games", type=int, default=None, help="at most this many games per layout and split")
    lk.add_argument("--epsilon", type=float, default=None, help="smoothing of deterministic policies (default 0.05)")
    lk.add_argument("--no-play", action="store_true", help="skip the 400-tick score (the slow part)")
    lk.add_argument("--seed", type=int, default=0, help="seed of the policies and the bootstrap (default 0)")
    lk.add_argument("--out", default="runs/likeness", help="output folder (default runs/likeness)")
    lk.set_defaults(func=_likeness)
    fit = sub.add_parser(
        "fit-humanlike",
        help="fit the human-paced greedy partner to the train games (grid search by log-likelihood)",
        description=(
            "Per layout, pick reaction delay, subtask preference, stay probabilities and noise maximising the "
            "log-likelihood of the people's actions in the TRAIN games among paces whose pair scores at least the "
            "lower end of the people's 95% interval in 400 ticks (global: the layouts' choices averaged); write a "
            "JSON fit file."
        ),
    )
    fit.add_argument(
        "--out",
        default=None,
        help="fit file to write (default: the shipped baselines/humanlike_fit.json; use another with params: {fit: FILE})",
    )
    fit.set_defaults(func=_fit)


def _factory(name: str, scoring: bool = False) -> Callable[[], object]:
    """A policy maker with the 2019 rules; ``scoring`` (the tick-by-tick part) also turns off an
    unstuck rule (``unstuck_ticks: 0``): it forbids repeating actions while the pose repeats, which
    in recorded states where a person stands still gives their stay probability 0."""
    from overcooked_pz.plugins import make_policy, policy_parameters

    accepted = policy_parameters(name)
    params: dict[str, object] = {"old_dynamics": True} if "old_dynamics" in accepted else {}
    if scoring and "unstuck_ticks" in accepted:
        params["unstuck_ticks"] = 0
    make_policy(name, **params)  # unknown names and bad defaults fail here, once

    def make() -> object:
        return make_policy(name, **params)

    return make


def _parse_row(text: str) -> tuple[str, str]:
    name, _, split = text.strip().partition("@")
    split = split or "test"
    if split not in ("train", "test"):
        raise UserError(f"--rows: {text!r}: split {split!r} is not train or test")
    if not name:
        raise UserError(f"--rows: {text!r}: no partner name")
    return name, split


def _likeness(args: argparse.Namespace) -> int:
    import sys

    from overcooked_pz import human_data
    from overcooked_pz.likeness import EPSILON, FactsCache, Predictor, pair_row, score_row
    from overcooked_pz.likeness_table import markdown, write_all
    from overcooked_pz.progress import Progress

    epsilon = EPSILON if args.epsilon is None else args.epsilon
    if not 0 < epsilon < 1:
        raise UserError(f"--epsilon: {epsilon} is not in (0, 1)")
    if args.max_games is not None and args.max_games < 1:
        raise UserError(f"--max-games: {args.max_games} must be >= 1")
    layouts = human_data.LAYOUTS if not args.layouts else tuple(x.strip() for x in args.layouts.split(",") if x.strip())
    explicit = args.rows != ",".join(DEFAULT_ROWS)
    rows = [_parse_row(r) for r in args.rows.split(",") if r.strip()]
    predictors: list[tuple[Predictor, str]] = []
    for name, split in rows:
        try:
            if name == "people":
                predictors.append((Predictor(f"people@{split}" if split == "train" else "people", kind="human"), split))
            elif name == "repeat_last":
                predictors.append((Predictor(name, kind="repeat"), split))
            elif "+" in name:
                a, b = name.split("+", 1)
                predictors.append((Predictor(name, kind="pair", pair=(_factory(a), _factory(b))), split))
            else:
                label = name if split == "test" else f"{name}@train"
                predictors.append((Predictor(label, _factory(name, scoring=True), pair=(_factory(name),) * 2), split))
        except UserError as exc:
            if explicit:
                raise UserError(f"--rows: {name}: {exc}") from None
            print(f"skipped row {name}: {exc}", file=sys.stderr)
    games = {(lay, s): human_data.load_games(lay, s)[: args.max_games] for lay in layouts for s in ("train", "test")}
    total = sum(len(games[(lay, s)]) for lay in layouts for _, s in predictors)
    progress = Progress.on_stderr(total, unit="games")
    cache = FactsCache()
    out_rows = []
    for layout in layouts:
        for predictor, split in predictors:
            chosen = games[(layout, split)]
            progress.update(0, postfix=f"{layout} {predictor.label}")
            if predictor.kind == "pair":
                assert predictor.pair is not None
                try:
                    out_rows.append(pair_row(predictor.label, predictor.pair, chosen, split, args.seed))
                except UserError as exc:
                    progress.write(f"{predictor.label} on {layout}: {exc}")
                progress.update(len(chosen))
                continue
            try:
                row = score_row(predictor, chosen, split, epsilon, args.seed, cache, not args.no_play,
                                on_game=progress.update)
            except UserError as exc:  # e.g. a model trained for another kitchen
                progress.write(f"{predictor.label} on {layout}: not scored: {exc}")
                continue
            out_rows.append(row)
    progress.close()
    if not out_rows:
        raise UserError("no row could be scored")
    files = write_all(out_rows, Path(args.out), epsilon)
    print(markdown(out_rows, epsilon))
    print("\nwrote " + ", ".join(str(f) for f in files))
    return 0


def _fit(args: argparse.Namespace) -> int:
    import sys

    from baselines.humanlike import FIT_FILE
    from baselines.humanlike_fit import DELAYS, PREFERENCES, fit, write_fit
    from overcooked_pz import human_data
    from overcooked_pz.progress import Progress

    n = len(human_data.load_games(split="train")) * len(DELAYS) * len(PREFERENCES)
    progress = Progress.on_stderr(n, unit="game passes")
    result = fit(on_game=progress.update)
    progress.close()
    path = write_fit(result, Path(args.out) if args.out else FIT_FILE)
    for name, pace in result["layouts"].items():
        print(f"{name}: " + ", ".join(f"{k}={v}" for k, v in sorted(pace.items())), file=sys.stdout)
    print(f"wrote {path}")
    return 0
