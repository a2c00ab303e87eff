"""``overcooked-pz human-data``: the 2019 human-human games.

``import`` converts the trials of the ``overcooked-ai`` package (or a folder) into our format,
refusing any game the kitchen does not replay exactly; ``info`` tabulates a dataset (games,
ticks, stay share, scores with 95% intervals) and, with ``--check``, replays every game;
``frames`` harvests their blocked-move and stall moments as a ``human`` frame set.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.errors import UserError


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "human-data",
        help="import and summarise the 2019 human-human games",
        description="The 2019 human-human games of Carroll et al.: convert them into our format, or summarise them.",
    )
    sub = parser.add_subparsers(dest="action", required=True, metavar="ACTION")
    imp = sub.add_parser(
        "import",
        help="convert the 2019 trials into our format (needs pandas; trusts the pickles it reads)",
        description=(
            "Read clean_train_trials.pickle and clean_test_trials.pickle (pickled pandas DataFrames: this step "
            "unpickles them, so it trusts them) from the installed overcooked-ai package or --from, replay every "
            "game with old dynamics, and write OUT/{manifest.json,train.jsonl.gz,test.jsonl.gz,LICENSE}. A game "
            "the kitchen does not reproduce refuses the import; nothing is written until every game converts."
        ),
    )
    imp.add_argument(
        "--from",
        dest="source",
        default=None,
        help="folder holding the two .pickle files (default: the installed overcooked-ai package's data/human_data)",
    )
    imp.add_argument("--out", default="human_data", help="output folder (default ./human_data)")
    imp.set_defaults(func=_import)
    info = sub.add_parser(
        "info",
        help="games, ticks, stay share and scores by layout and split",
        description="Tabulate a dataset: games, ticks, the share of stay actions, and scores with 95% intervals.",
    )
    info.add_argument("--data", default=None, help="a dataset folder (default: the shipped one)")
    info.add_argument(
        "--check", action="store_true", help="also replay every game (old dynamics) and say if any differs"
    )
    info.set_defaults(func=_info)
    frames = sub.add_parser(
        "frames",
        help="harvest the blocked-move and stall moments of the human games as a 'human' frame set",
        description=(
            "Find the ticks where a person's move is blocked by the partner or both people stall, infer each "
            "person's goal (the subtask they completed next), de-duplicate, label with the planning oracle, and "
            "write OUT/<id>.json and OUT/manifest.json (kind: human; evaluate-modules reports it apart)."
        ),
    )
    frames.add_argument("--out", default="scenarios/human", help="output folder (default scenarios/human)")
    frames.add_argument("--data", default=None, help="a dataset folder (default: the shipped one)")
    frames.add_argument("--layouts", nargs="*", default=None, help="layouts (default: all five)")
    frames.add_argument("--split", choices=("train", "test"), default=None, help="one split only (default: both)")
    frames.add_argument(
        "--stall-ticks", type=int, default=8, help="ticks without progress that make a stall (default 8)"
    )
    frames.set_defaults(func=_frames)


def _import(args: argparse.Namespace) -> int:
    from overcooked_pz.human_data.importer import import_trials, installed_trials_folder

    source = Path(args.source) if args.source else installed_trials_folder()
    out = Path(args.out)
    games = import_trials(source, out, progress=sys.stderr)
    counts = ", ".join(f"{split} {len(g)} games / {sum(x.ticks for x in g)} ticks" for split, g in games.items())
    print(f"wrote {out}: {counts}; every game replays exactly (old dynamics)")
    return 0


def _info(args: argparse.Namespace) -> int:
    from overcooked_pz.harness.intervals import bootstrap_interval
    from overcooked_pz.human_data import LAYOUTS, SPLITS, first_mismatch, load_games
    from overcooked_pz.tables import markdown_table

    games = load_games(folder=args.data)
    rows = []
    for layout in LAYOUTS:
        for split in SPLITS:
            chosen = [g for g in games if g.layout == layout and g.split == split]
            if not chosen:
                continue
            actions = [a for g in chosen for joint in g.actions for a in joint]
            stay = sum(a == ACTION_STAY for a in actions) / len(actions)
            first = [float(g.score_until(400)) for g in chosen]
            lo, hi = bootstrap_interval(first)
            rows.append(
                [
                    layout,
                    split,
                    len(chosen),
                    sum(g.ticks for g in chosen),
                    f"{stay:.0%}",
                    f"{sum(first) / len(first):.0f} [{lo:.0f}, {hi:.0f}]",
                    f"{sum(g.score for g in chosen) / len(chosen):.0f}",
                ]
            )
    header = ["layout", "split", "games", "ticks", "stay", "score, first 400 ticks [95% CI]", "score, whole game"]
    print(markdown_table(header, rows, [False, False, True, True, True, True, True]))
    if args.check:
        bad = [(g.game_id, m) for g in games if (m := first_mismatch(g))]
        for game_id, mismatch in bad:
            print(f"{game_id}: {mismatch}", file=sys.stderr)
        if bad:
            raise UserError(f"{len(bad)} of {len(games)} games do not replay (old dynamics)")
        print(f"all {len(games)} games replay exactly (old dynamics)")
    return 0


def _frames(args: argparse.Namespace) -> int:
    from overcooked_pz.adaptation.sets.human import harvest_human, write_human_set
    from overcooked_pz.human_data import load_games

    if args.stall_ticks < 1:
        raise UserError(f"--stall-ticks: expected a positive number of ticks, got {args.stall_ticks}")
    games = load_games(args.layouts, args.split, folder=args.data)
    frames, manifest = harvest_human(games, stall_ticks=args.stall_ticks, progress=sys.stderr)
    out = write_human_set(frames, manifest, args.out)
    types = ", ".join(f"{k} {v}" for k, v in sorted(manifest["types"].items()))
    print(f"wrote {len(frames)} frames from {len(games)} games to {out} ({types})")
    return 0
