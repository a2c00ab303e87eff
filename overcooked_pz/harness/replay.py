"""Pictures of a recorded episode: a GIF of every tick or a PNG strip of a few.

Episodes keep their trajectory (Overcooked-AI state JSON per tick, and the joint actions) when the
sweep sets ``record: true``. The source is a results file (``--episode K`` picks its K-th record,
counting from 0) or a JSON file (``.json`` / ``.json.gz``) holding one record or one trajectory.

Every read is bounded: a file (or what a ``.gz`` decompresses to, read in chunks) past
:data:`MAX_JSON_BYTES` is refused, and a record's ``trajectory_file`` must name a file inside the
results folder (no absolute path, no ``..``), so a results file cannot make ``replay`` read
anything else on the machine.
"""

from __future__ import annotations

import gzip
import json
import zlib
from collections.abc import Mapping, Sequence
from pathlib import Path, PurePosixPath, PureWindowsPath
from typing import Any, TextIO

from overcooked_pz.errors import UserError
from overcooked_pz.harness.results import load_records
from overcooked_pz.layout import Layout, layout_from_yaml_dict, load_layout
from overcooked_pz.progress import Progress
from overcooked_pz.rules import check_joint_action, step
from overcooked_pz.state import OvercookedState, StateError

MAX_JSON_BYTES = 256 * 1024 * 1024
"""The most a trajectory file may hold, decompressed (a 100,000-tick game is about 200 MB)."""
CAPTION_FIELDS = ("team", "seed", "clock")
"""Record fields each replay frame names (with the score so far; the bar shows the tick)."""


def load_trajectory(source: str | Path, episode: int = 0) -> dict[str, Any]:
    """The trajectory of episode ``episode`` of a results file, or of a one-episode JSON file
    (``.json`` or ``.json.gz``: a record or a trajectory)."""
    return load_episode(source, episode)[0]


def load_episode(source: str | Path, episode: int = 0) -> tuple[dict[str, Any], dict[str, Any]]:
    """:func:`load_trajectory`'s trajectory, and the record's team, seed and clock (those it has)."""
    path = Path(source)
    if path.name.endswith((".json", ".json.gz")):
        data, where = _read_json(path), str(path)
    else:
        records = load_records(path)
        if not 0 <= episode < len(records):
            raise UserError(f"--episode: {path} has episodes 0..{len(records) - 1}, got {episode}")
        data, where = records[episode], f"{path}: episode {episode}"
    about = {k: data[k] for k in CAPTION_FIELDS if isinstance(data, Mapping) and k in data}
    return _trajectory_of(data, where, path.parent), about


def _read_json(path: Path, limit: int | None = None) -> Any:
    """A JSON (or gzipped JSON) file, read at most ``limit`` bytes (decompressed) far."""
    limit = MAX_JSON_BYTES if limit is None else limit
    try:
        if path.suffix == ".gz":
            with gzip.open(path, "rb") as f:
                raw = f.read(limit + 1)  # decompresses in chunks, never past limit + 1
        else:
            with path.open("rb") as f:
                raw = f.read(limit + 1)
    except OSError as exc:  # gzip.BadGzipFile is an OSError
        raise UserError(f"{path}: cannot read: {exc.strerror or exc}") from None
    except (EOFError, zlib.error) as exc:
        raise UserError(f"{path}: not a readable gzip file ({exc})") from None
    if len(raw) > limit:
        what = "decompresses to" if path.suffix == ".gz" else "holds"
        raise UserError(f"{path}: {what} more than {limit} bytes; refused (the limit for one trajectory)")
    try:
        return json.loads(raw)
    except ValueError as exc:
        raise UserError(f"{path}: invalid JSON: {exc}") from None
    except RecursionError:
        raise UserError(f"{path}: invalid JSON: nested too deeply") from None


def trajectory_path(base: Path, name: Any, where: str) -> Path:
    """``base / name`` for a record's ``trajectory_file``: a relative path inside the results folder."""
    if not isinstance(name, str) or not name.strip():
        raise UserError(f"{where}: trajectory_file: expected a relative file path, got {name!r:.80}")
    posix, windows = PurePosixPath(name), PureWindowsPath(name)
    if posix.is_absolute() or windows.is_absolute() or windows.drive or ".." in windows.parts:
        raise UserError(
            f"{where}: trajectory_file: {name[:120]!r} leaves the results folder; refused (it must be relative,"
            " without '..')"
        )
    return base / name


def _trajectory_of(data: Any, where: str, base: Path) -> dict[str, Any]:
    if isinstance(data, Mapping) and "trajectory_file" in data:
        data = _read_json(trajectory_path(base, data["trajectory_file"], where))
    if isinstance(data, Mapping) and "trajectory" in data:
        data = data["trajectory"]
    if not isinstance(data, Mapping) or "states" not in data or "layout" not in data:
        raise UserError(f"{where}: no trajectory recorded (set 'record: true' in the sweep config and rerun)")
    return _checked(dict(data), where)


def _checked(trajectory: dict[str, Any], where: str) -> dict[str, Any]:
    """The trajectory's shape: a layout name, a list of states, joint actions of two valid ints."""
    layout, states = trajectory["layout"], trajectory["states"]
    if not isinstance(layout, str) or not layout:
        raise UserError(f"{where}: trajectory.layout: expected a layout name, got {layout!r:.80}")
    if not isinstance(states, list) or not states:
        raise UserError(f"{where}: trajectory.states: expected a non-empty list of states, got {states!r:.80}")
    actions = trajectory.get("actions") or []
    if not isinstance(actions, list) or len(actions) > len(states):
        shown = len(actions) if isinstance(actions, list) else repr(actions)[:60]
        raise UserError(f"{where}: trajectory.actions: expected at most {len(states)} joint actions, got {shown}")
    for k, joint in enumerate(actions):
        if not isinstance(joint, list):
            raise UserError(f"{where}: trajectory.actions[{k}]: expected a list of actions, got {joint!r:.60}")
        try:
            check_joint_action(joint, 2)
        except ValueError as exc:
            raise UserError(f"{where}: trajectory.actions[{k}]: {exc}") from None
    horizon = trajectory.get("horizon")
    if horizon is not None and (isinstance(horizon, bool) or not isinstance(horizon, int) or horizon < 0):
        raise UserError(f"{where}: trajectory.horizon: expected a tick count >= 0, got {horizon!r:.40}")
    return trajectory


def recorded_episodes(records: Sequence[Mapping[str, Any]]) -> list[int]:
    """Indices of the records that carry a trajectory."""
    return [i for i, r in enumerate(records) if "trajectory" in r or "trajectory_file" in r]


def trajectory_layout(trajectory: Mapping[str, Any]) -> Layout:
    """The recorded kitchen: embedded (a user's own file, so the record replays from any folder)
    or a shipped layout by name."""
    embedded = trajectory.get("layout_data")
    if isinstance(embedded, Mapping):
        return layout_from_yaml_dict(embedded, "trajectory: layout_data", default_name=str(trajectory["layout"]))
    return load_layout(trajectory["layout"])


def _states(trajectory: Mapping[str, Any], layout: Layout) -> list[OvercookedState]:
    states = []
    for k, raw in enumerate(trajectory["states"]):
        try:
            states.append(OvercookedState.from_dict(raw, layout=layout))
        except StateError as exc:
            raise UserError(f"trajectory state {k}: {exc}") from None
        except (TypeError, KeyError, ValueError, AttributeError, IndexError) as exc:
            raise UserError(f"trajectory state {k}: not a recorded state ({type(exc).__name__}: {exc})") from None
    return states


def scores_so_far(layout: Layout, states: Sequence[OvercookedState], actions: Sequence[Sequence[int]]) -> list[float]:
    """The team's score at each tick: tick ``k``'s delivery rewards summed, by the rules' own step."""
    totals, total = [0.0], 0.0
    for state, joint in zip(states, actions):
        total += sum(step(layout, state, tuple(joint), with_events=False)[1].sparse_by_agent)
        totals.append(total)
    return totals


def caption(about: Mapping[str, Any], score: float | None) -> str:
    """``GA+GA, seed 0, paused`` over ``score 40`` (the parts the trajectory knows)."""
    head = ", ".join(f"seed {about['seed']}" if k == "seed" else str(about[k]) for k in CAPTION_FIELDS if k in about)
    tail = "" if score is None else f"score {score:g}"
    return "\n".join(p for p in (head, tail) if p)


def frames(
    trajectory: Mapping[str, Any],
    start: int = 0,
    stop: int | None = None,
    every: int = 1,
    about: Mapping[str, Any] | None = None,
    progress: TextIO | None = None,
) -> list[Any]:
    """Rendered RGB frames of ticks ``start:stop:every``, each captioned with the team, seed, clock
    and score so far (the status bar shows the tick); a ``progress`` stream shows the count."""
    from overcooked_pz.render import Annotations, render_rgb

    layout = trajectory_layout(trajectory)
    horizon = trajectory.get("horizon")
    states = _states(trajectory, layout)
    actions = trajectory.get("actions") or []
    scores: list[float | None] = list(scores_so_far(layout, states, actions)) if actions else []
    scores += [None] * (len(states) - len(scores))
    about = about or {}
    picked = list(zip(states, scores))[start:stop:every]
    bar = Progress(len(picked), progress, unit="frames drawn")
    images = []
    for state, score in picked:
        images.append(render_rgb(layout, state, horizon=horizon, annotations=Annotations(caption=caption(about, score))))
        bar.update()
    bar.close()
    return images


def write_replay(
    trajectory: Mapping[str, Any],
    out: str | Path,
    fps: float = 6.0,
    every: int = 1,
    start: int = 0,
    stop: int | None = None,
    about: Mapping[str, Any] | None = None,
    progress: TextIO | None = None,
) -> Path:
    """``.gif``: an animation; ``.png``: a contact strip (every ``every``-th tick); ``about`` (the
    record's team, seed, clock) goes into each frame's caption."""
    from overcooked_pz.render import save_gif, save_strip

    out = Path(out)
    if out.suffix not in (".gif", ".png"):
        raise UserError(f"--out: expected a .gif or .png path, got {str(out)!r}")
    if every < 1:
        raise UserError(f"--every: expected a positive integer, got {every}")
    images = frames(trajectory, start, stop, every, about, progress)
    if not images:
        raise UserError(f"no ticks in {start}:{stop} of a {len(trajectory['states'])}-state trajectory")
    return save_gif(images, out, fps=fps) if out.suffix == ".gif" else save_strip(images, out)
