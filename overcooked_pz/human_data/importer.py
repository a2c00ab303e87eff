"""``overcooked-pz human-data import``: the 2019 trials, converted once into our format.

The only place pandas (an extra: ``pip install "overcooked-pz[human-data]"``) and unpickling
occur: the trials ship as pickled DataFrames, and reading a pickle runs whatever it holds, so
this step trusts the file it reads (the ``overcooked-ai`` package's, or a folder the user
names). Everything downstream reads our own JSON format, never a pickle.
"""

from __future__ import annotations

import importlib.util
import logging
from collections.abc import Callable
from pathlib import Path
from typing import Any, TextIO

from overcooked_pz.errors import UserError
from overcooked_pz.human_data.convert import ROW_FIELDS, convert_game
from overcooked_pz.human_data.format import SPLITS, HumanGame, write_manifest, write_split
from overcooked_pz.progress import Progress

log = logging.getLogger(__name__)

TRIAL_FILES = {split: f"clean_{split}_trials.pickle" for split in SPLITS}
MAX_PICKLE_BYTES = 256 * 2**20
"""The 2019 trial files are 30-35 MB; anything far larger is not them."""
GAME_KEY = ("layout_name", "workerid_num", "run")
"""The columns that identify one game (a pair of people on one layout in one run)."""
SOURCE = {
    "source": "overcooked-ai 1.1.0 (PyPI), overcooked_ai_py/data/human_data/clean_{train,test}_trials.pickle",
    "paper": "Carroll et al. 2019, On the Utility of Learning about Humans for Human-AI Coordination (NeurIPS)",
    "licence": "MIT, Copyright (c) 2019 Center for Human-Compatible AI (HumanCompatibleAI/overcooked_ai); see LICENSE here",
    "dynamics": "old_dynamics=True (every game replays exactly from its first state)",
}


def installed_trials_folder() -> Path:
    """The human-data folder of an installed ``overcooked-ai`` package (found, never imported)."""
    spec = importlib.util.find_spec("overcooked_ai_py")
    if spec is None or not spec.submodule_search_locations:
        raise UserError(
            "--from: overcooked-ai is not installed; pip install overcooked-ai==1.1.0, or give the folder "
            "holding clean_train_trials.pickle and clean_test_trials.pickle"
        )
    return Path(next(iter(spec.submodule_search_locations))) / "data" / "human_data"


def read_trials(path: Path) -> list[dict[str, Any]]:
    """One trial file's rows as plain dicts (the one unpickling step; see the module docstring)."""
    try:
        import pandas as pd
    except ImportError:
        raise UserError('human-data import needs pandas: pip install "overcooked-pz[human-data]"') from None
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise UserError(f"{path}: cannot read: {exc.strerror or exc}") from None
    if size > MAX_PICKLE_BYTES:
        raise UserError(f"{path}: {size} bytes, more than the {MAX_PICKLE_BYTES} a trial file has")
    try:
        frame = pd.read_pickle(path)
    except Exception as exc:  # noqa: BLE001 - any failure to unpickle is the file's, reported in one line
        raise UserError(f"{path}: not a pickled DataFrame of trials ({type(exc).__name__}: {exc})") from None
    missing = [c for c in (*ROW_FIELDS, *GAME_KEY, "layout", "round_num") if c not in getattr(frame, "columns", ())]
    if missing:
        raise UserError(f"{path}: not the 2019 trials: missing column(s) {', '.join(missing)}")
    return frame.to_dict("records")


def group_games(rows: list[dict[str, Any]]) -> dict[tuple, list[dict[str, Any]]]:
    """The rows of each game, games in order of layout, run and worker."""
    games: dict[tuple, list[dict[str, Any]]] = {}
    for row in rows:
        games.setdefault(tuple(row[k] for k in GAME_KEY), []).append(row)
    return dict(sorted(games.items(), key=lambda kv: (str(kv[0][0]), str(kv[0][2]), int(kv[0][1]))))


def import_trials(
    source: Path,
    out: Path,
    *,
    progress: TextIO | None = None,
    read: Callable[[Path], list[dict[str, Any]]] = read_trials,
) -> dict[str, list[HumanGame]]:
    """Convert both splits of ``source`` into ``out`` (``manifest.json``, ``train.jsonl.gz``,
    ``test.jsonl.gz``, ``LICENSE``); any game that does not replay refuses the whole import, and
    nothing is written until every game has converted."""
    paths = {split: source / name for split, name in TRIAL_FILES.items()}
    missing = [str(p) for p in paths.values() if not p.is_file()]
    if missing:
        raise UserError(f"--from: {source} lacks {', '.join(missing)}")
    grouped = {split: group_games(read(path)) for split, path in paths.items()}
    bar = Progress(sum(len(g) for g in grouped.values()), progress, unit="games")
    converted: dict[str, list[HumanGame]] = {}
    for split, games in grouped.items():
        converted[split] = []
        for key, rows in games.items():
            where = f"{paths[split].name}: {'/'.join(str(k) for k in key)}"
            converted[split].append(convert_game(rows, split, where))
            bar.update(1, postfix=f"{split} {key[0]}")
    bar.close()
    try:
        out.mkdir(parents=True, exist_ok=True)
        files = {
            f"{split}.jsonl.gz": write_split(out / f"{split}.jsonl.gz", games) for split, games in converted.items()
        }
        (out / "LICENSE").write_text(LICENSE_TEXT)
        write_manifest(out, files, SOURCE)
    except OSError as exc:
        raise UserError(f"--out: cannot write {out}: {exc.strerror or exc}") from None
    return converted


LICENSE_TEXT = """\
The human-human games in this folder are converted from the data shipped with Overcooked-AI
(https://github.com/HumanCompatibleAI/overcooked_ai, package overcooked-ai 1.1.0), collected for
Carroll et al. 2019, "On the Utility of Learning about Humans for Human-AI Coordination".
The sdist carries no licence file; the project's repository licence (as for the layouts in
overcooked_pz/layouts/overcooked_ai) is MIT:

MIT License

Copyright (c) 2019 Center for Human-Compatible AI

Permission is hereby granted, free of charge, to any person obtaining a copy
of this software and associated documentation files (the "Software"), to deal
in the Software without restriction, including without limitation the rights
to use, copy, modify, merge, publish, distribute, sublicense, and/or sell
copies of the Software, and to permit persons to whom the Software is
furnished to do so, subject to the following conditions:

The above copyright notice and this permission notice shall be included in all
copies or substantial portions of the Software.

THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER
LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
SOFTWARE.
"""
