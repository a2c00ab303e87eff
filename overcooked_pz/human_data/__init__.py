"""The 2019 human-human games (Carroll et al. 2019) as a dataset: games, ticks and (state, action)
pairs by layout and split, read from our own JSON format (no pandas, no pickle).

    from overcooked_pz import human_data
    games = human_data.load_games("cramped_room", "train")
    for state, seat, action in human_data.state_action_pairs("cramped_room", "test"): ...

The converted data ships with the package (``DATA_DIR``, about 4 MB; MIT, see its ``LICENSE``);
``overcooked-pz human-data import`` rebuilds it from the ``overcooked-ai`` package. The games
are played under the 2019 rules: step them with ``old_dynamics=True``. See docs/human-data.md.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from overcooked_pz.errors import UserError
from overcooked_pz.human_data.convert import LAYOUT_NAMES
from overcooked_pz.human_data.format import SPLITS, HumanGame, first_mismatch, read_manifest, read_split
from overcooked_pz.state import OvercookedState

DATA_DIR = Path(__file__).parent / "data"
"""The shipped, converted 2019 games (``manifest.json``, ``train.jsonl.gz``, ``test.jsonl.gz``)."""
LAYOUTS = tuple(LAYOUT_NAMES.values())
"""The five classic layouts the people played, by our names."""

__all__ = [
    "DATA_DIR",
    "LAYOUTS",
    "SPLITS",
    "HumanGame",
    "HumanTick",
    "first_mismatch",
    "load_games",
    "state_action_pairs",
    "ticks",
]


@dataclass(frozen=True)
class HumanTick:
    """One recorded tick: the state, the joint action the people chose in it, and what it led to."""

    game: HumanGame
    tick: int
    state: OvercookedState
    joint_action: tuple[int, ...]
    reward: int
    next_state: OvercookedState


def _names(value: str | Iterable[str] | None, known: tuple[str, ...], what: str) -> tuple[str, ...]:
    if value is None:
        return known
    names = (value,) if isinstance(value, str) else tuple(value)
    out = []
    for name in names:
        name = LAYOUT_NAMES.get(name, name) if what == "layout" else name
        if name not in known:
            raise UserError(f"{what}: {name!r} has no human games (known: {', '.join(known)})")
        out.append(name)
    return tuple(out)


def load_games(
    layout: str | Iterable[str] | None = None,
    split: str | Iterable[str] | None = None,
    folder: str | Path | None = None,
) -> list[HumanGame]:
    """The games of ``layout`` (ours, or the 2019 name ``random0``/``random3``) and ``split``
    (``train``/``test``), all when None, from ``folder`` (default: the shipped data)."""
    layouts = _names(layout, LAYOUTS, "layout")
    splits = _names(split, SPLITS, "split")
    root = Path(folder) if folder is not None else DATA_DIR
    games: list[HumanGame] = []
    for s in splits:
        games += [g for g in _read(root.resolve(), s) if g.layout in layouts]
    return games


@lru_cache(maxsize=8)
def _read(root: Path, split: str) -> tuple[HumanGame, ...]:
    """A split's games, read once per process (games are immutable; states parse on use)."""
    manifest = read_manifest(root)
    name = f"{split}.jsonl.gz"
    entry = manifest["files"].get(name)
    if not isinstance(entry, dict):
        raise UserError(f"{root / 'manifest.json'}: files: no entry for {name}")
    games = tuple(read_split(root / name, entry.get("sha256")))
    for g in games:
        if g.split != split:
            raise UserError(f"{root / name}: {g.game_id}: split: {g.split!r}, in the {split} file")
    return games


def ticks(
    layout: str | Iterable[str] | None = None,
    split: str | Iterable[str] | None = None,
    folder: str | Path | None = None,
) -> Iterator[HumanTick]:
    """Every recorded tick of the chosen games, game by game, in order."""
    for game in load_games(layout, split, folder):
        states = game.states
        for t, joint in enumerate(game.actions):
            yield HumanTick(game, t, states[t], joint, game.rewards[t], states[t + 1])


def state_action_pairs(
    layout: str | Iterable[str] | None = None,
    split: str | Iterable[str] | None = None,
    folder: str | Path | None = None,
    seat: int | None = None,
) -> Iterator[tuple[OvercookedState, int, int]]:
    """``(state, seat, action)``: what the person in ``seat`` (both seats when None) did in each
    recorded state (the training pairs of behaviour cloning)."""
    for tick in ticks(layout, split, folder):
        for i, action in enumerate(tick.joint_action):
            if seat is None or i == seat:
                yield tick.state, i, action
