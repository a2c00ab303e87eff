"""Our format for recorded human games: one JSON object a game, one line each, gzipped.

A dataset is a folder: ``manifest.json`` (format version, source, licence, and per file its games,
ticks and SHA-256) and one ``<split>.jsonl.gz`` per split. A game's line::

    {"game_id": "train/cramped_room/run-1/w1", "layout": "cramped_room",
     "source_layout": "cramped_room", "split": "train", "run": "run-1", "worker": 1, "round": 0,
     "ticks": 1204, "score": 440,
     "actions": [[4, 4], [0, 5], ...],          # one joint action a tick (0 N, 1 S, 2 E, 3 W, 4 stay, 5 interact)
     "rewards": [0, 0, 20, ...],                # the kitchen's sparse reward of each tick's step
     "seconds": [0.152, 0.301, ...],            # wall-clock seconds into the game when the tick was played
     "states": [{"players": [...], "objects": [...]}, ...]}   # ticks + 1 recorded states

``states`` are Overcooked-AI state JSON less what is implied (:func:`state_json`: no orders, no
timestep, ingredients by name, no ``is_*`` flags); a soup is ``{"name": "soup", "position": [x, y],
"_ingredients": ["onion", ...], "cooking_tick": -1 | n, "cook_time": -1 | n}``; ``states[0]`` is where the game starts, ``states[t + 1]`` what tick ``t``'s joint action led
to. Reads are bounded (compressed and decompressed size, line length) and every field is checked:
a bad file is refused in one line naming the file, the line and the field.
"""

from __future__ import annotations

import gzip
import hashlib
import io
import json
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

from overcooked_pz.constants import NUM_ACTIONS
from overcooked_pz.errors import UserError
from overcooked_pz.json_io import read_json
from overcooked_pz.layout import Layout, load_layout
from overcooked_pz.rules import step
from overcooked_pz.state import OvercookedState, Soup

FORMAT = "overcooked_pz.human_data"
VERSION = 1
SPLITS = ("train", "test")
MAX_FILE_BYTES = 64 * 2**20
"""A split file's largest compressed size (the 2019 ones are about 1.5 MB)."""
MAX_DATA_BYTES = 512 * 2**20
"""The most a split file may decompress to (the 2019 ones: about 30 MB)."""
MAX_LINE_BYTES = 16 * 2**20
"""One game's line (a 2019 game: about 400 kB)."""
MAX_TICKS = 100_000


@dataclass(frozen=True)
class HumanGame:
    """One recorded game: who played where, every joint action and every state it led to.

    ``states`` are parsed from ``state_dicts`` on first use (a game's 1,205 states take ~40 ms).
    """

    game_id: str
    layout: str
    source_layout: str
    split: str
    run: str
    worker: int
    round: int
    actions: tuple[tuple[int, ...], ...]
    rewards: tuple[int, ...]
    seconds: tuple[float, ...]
    state_dicts: tuple[Mapping[str, Any], ...] = field(repr=False)

    @property
    def ticks(self) -> int:
        return len(self.actions)

    @property
    def score(self) -> int:
        return sum(self.rewards)

    def score_until(self, tick: int) -> int:
        """The team's score in the first ``tick`` ticks (400: the published horizon)."""
        return sum(self.rewards[:tick])

    @property
    def pair_id(self) -> str:
        """The pair of people: the same id plays all five layouts of a run (train on some, test on
        others); within a layout, train and test games are by different pairs."""
        return f"{self.run}/w{self.worker}"

    @cached_property
    def kitchen(self) -> Layout:
        return load_layout(self.layout)

    @cached_property
    def states(self) -> tuple[OvercookedState, ...]:
        """The recorded states, ``ticks + 1`` of them (``states[t]`` is the state at tick t)."""
        kitchen = self.kitchen
        out = []
        for t, raw in enumerate(self.state_dicts):
            data = {**raw, "timestep": t, "all_orders": [r.to_dict() for r in kitchen.orders]}
            try:
                out.append(OvercookedState.from_dict(data, layout=kitchen))
            except UserError as exc:
                raise UserError(f"{self.game_id}: states[{t}].{exc}") from None
        return tuple(out)

    @property
    def start(self) -> OvercookedState:
        return self.states[0]

    def to_json(self) -> dict[str, Any]:
        return {
            "game_id": self.game_id,
            "layout": self.layout,
            "source_layout": self.source_layout,
            "split": self.split,
            "run": self.run,
            "worker": self.worker,
            "round": self.round,
            "ticks": self.ticks,
            "score": self.score,
            "actions": [list(a) for a in self.actions],
            "rewards": list(self.rewards),
            "seconds": list(self.seconds),
            "states": [dict(s) for s in self.state_dicts],
        }


def state_json(state: OvercookedState) -> dict[str, Any]:
    """A state as a game line keeps it: Overcooked-AI's state JSON less what is implied (the
    orders are the layout's, the timestep is the index, a held object is where its player is, a
    soup's ``is_*`` flags follow from its tick) and with ingredients by name; ``from_dict`` reads
    it back, ``HumanGame.states[t].to_dict()`` gives the full form."""
    return {
        "players": [
            {"position": list(p.position), "orientation": list(p.orientation), "held_object": _object_json(p.held)}
            for p in state.players
        ],
        "objects": [{**_object_json(obj), "position": list(pos)} for pos, obj in state.objects.items()],
    }


def _object_json(obj: Any) -> dict[str, Any] | None:
    if obj is None:
        return None
    if not isinstance(obj, Soup):
        return {"name": obj.name}
    return {
        "name": obj.name,
        "_ingredients": list(obj.ingredients),
        "cooking_tick": obj.cooking_tick,
        "cook_time": -1 if obj.is_idle else obj.cook_time,
    }


def first_mismatch(game: HumanGame, *, old_dynamics: bool = True) -> str | None:
    """Where replaying ``game`` from its first state with its joint actions leaves the record (the
    first differing tick, state part or reward), or None when every tick is reproduced."""
    kitchen = game.kitchen
    recorded = game.states
    state = recorded[0]
    for t, joint in enumerate(game.actions):
        state, info = step(kitchen, state, joint, old_dynamics=old_dynamics)
        want = recorded[t + 1]
        if state != want:
            return f"tick {t} {list(joint)}: {_difference(state, want)}"
        if info.sparse != game.rewards[t]:
            return f"tick {t} {list(joint)}: reward {info.sparse:g}, recorded {game.rewards[t]}"
    return None


def _difference(got: OvercookedState, want: OvercookedState) -> str:
    for i, (g, w) in enumerate(zip(got.players, want.players)):
        if g != w:
            return f"players[{i}] is {g}, recorded {w}"
    cells = sorted(set(got.objects) | set(want.objects))
    for pos in cells:
        if got.objects.get(pos) != want.objects.get(pos):
            return f"{list(pos)} holds {got.objects.get(pos)}, recorded {want.objects.get(pos)}"
    return "the states differ"


# ----------------------------------------------------------------------------- files
def write_split(path: Path, games: Sequence[HumanGame]) -> dict[str, Any]:
    """Write one split file (atomically: a temporary file renamed); returns its manifest entry."""
    body = "".join(json.dumps(g.to_json(), separators=(",", ":")) + "\n" for g in games).encode()
    data = gzip.compress(body, compresslevel=9, mtime=0)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_bytes(data)
    tmp.replace(path)
    return {"games": len(games), "ticks": sum(g.ticks for g in games), "sha256": hashlib.sha256(data).hexdigest()}


def write_manifest(folder: Path, files: Mapping[str, Mapping[str, Any]], about: Mapping[str, Any]) -> Path:
    manifest = {"format": FORMAT, "version": VERSION, **about, "files": dict(files)}
    path = folder / "manifest.json"
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(manifest, indent=2) + "\n")
    tmp.replace(path)
    return path


def read_manifest(folder: Path) -> dict[str, Any]:
    path = folder / "manifest.json"
    data = read_json(path, "a manifest", "run 'overcooked-pz human-data import'")
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise UserError(
            f"{path}: format: expected {FORMAT!r}, got {data.get('format') if isinstance(data, dict) else data!r:.40}"
        )
    if data.get("version") != VERSION:
        raise UserError(f"{path}: version: this release reads version {VERSION}, got {data.get('version')!r:.20}")
    if not isinstance(data.get("files"), dict):
        raise UserError(f"{path}: files: expected a mapping of split files")
    return data


def read_split(path: Path, sha256: str | None = None) -> Iterator[HumanGame]:
    """The games of one split file, each checked field by field (bounded reads throughout)."""
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise UserError(f"{path}: {size} bytes, more than the {MAX_FILE_BYTES} a split file may have")
        raw = path.read_bytes()
    except OSError as exc:
        raise UserError(f"{path}: cannot read: {exc.strerror or exc}") from None
    if sha256 is not None and hashlib.sha256(raw).hexdigest() != sha256:
        raise UserError(f"{path}: its SHA-256 is not the manifest's (changed or truncated; import it again)")
    try:
        with gzip.GzipFile(fileobj=io.BytesIO(raw)) as f:
            body = f.read(MAX_DATA_BYTES + 1)
    except (OSError, EOFError) as exc:
        raise UserError(f"{path}: not a gzip file: {exc}") from None
    if len(body) > MAX_DATA_BYTES:
        raise UserError(f"{path}: decompresses to more than {MAX_DATA_BYTES} bytes")
    for n, line in enumerate(body.splitlines(), 1):
        if not line.strip():
            continue
        where = f"{path}: line {n}"
        if len(line) > MAX_LINE_BYTES:
            raise UserError(f"{where}: longer than {MAX_LINE_BYTES} bytes")
        try:
            data = json.loads(line)
        except (ValueError, RecursionError) as exc:
            raise UserError(f"{where}: invalid JSON: {exc}") from None
        yield game_from_json(data, where)


def game_from_json(data: Any, where: str) -> HumanGame:
    """A game line as a :class:`HumanGame`; :class:`UserError` names the bad field."""
    if not isinstance(data, dict):
        raise UserError(f"{where}: expected a JSON object (one game), got {type(data).__name__}")

    def get(name: str, kind: type | tuple[type, ...]) -> Any:
        value = data.get(name)
        if not isinstance(value, kind) or isinstance(value, bool):
            raise UserError(f"{where}: {name}: expected {getattr(kind, '__name__', kind)}, got {value!r:.40}")
        return value

    actions, rewards, seconds, states = (
        get("actions", list),
        get("rewards", list),
        get("seconds", list),
        get("states", list),
    )
    ticks = len(actions)
    if ticks > MAX_TICKS:
        raise UserError(f"{where}: actions: {ticks} ticks, more than {MAX_TICKS}")
    for name, values, want in (("rewards", rewards, ticks), ("seconds", seconds, ticks), ("states", states, ticks + 1)):
        if len(values) != want:
            raise UserError(f"{where}: {name}: {len(values)} entries for {ticks} ticks (expected {want})")
    for t, joint in enumerate(actions):
        if not (isinstance(joint, list) and joint and all(type(a) is int and 0 <= a < NUM_ACTIONS for a in joint)):
            raise UserError(f"{where}: actions[{t}]: expected action indices 0..{NUM_ACTIONS - 1}, got {joint!r:.40}")
    for t, r in enumerate(rewards):
        if type(r) is not int:
            raise UserError(f"{where}: rewards[{t}]: expected an integer, got {r!r:.20}")
    for t, s in enumerate(seconds):
        if not isinstance(s, int | float) or isinstance(s, bool):
            raise UserError(f"{where}: seconds[{t}]: expected a number, got {s!r:.20}")
    for t, s in enumerate(states):
        if not isinstance(s, dict):
            raise UserError(f"{where}: states[{t}]: expected a state object, got {s!r:.40}")
    split = get("split", str)
    if split not in SPLITS:
        raise UserError(f"{where}: split: expected one of {', '.join(SPLITS)}, got {split!r:.20}")
    layout = get("layout", str)
    try:
        load_layout(layout)
    except UserError as exc:
        raise UserError(f"{where}: layout: {exc}") from None
    return HumanGame(
        game_id=get("game_id", str),
        layout=layout,
        source_layout=get("source_layout", str),
        split=split,
        run=get("run", str),
        worker=get("worker", int),
        round=get("round", int),
        actions=tuple(tuple(a) for a in actions),
        rewards=tuple(rewards),
        seconds=tuple(float(s) for s in seconds),
        state_dicts=tuple(states),
    )
