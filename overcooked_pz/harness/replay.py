"""Pictures of a recorded episode: a GIF of every tick or a PNG strip of a few.

Episodes keep their trajectory (Overcooked-AI state JSON per tick, and the joint actions) when the
sweep sets ``record: true``. The source is a results file (``--episode K`` picks its K-th record,
counting from 0) or a JSON file (``.json`` / ``.json.gz``) holding one record or one trajectory.
"""

from __future__ import annotations

import gzip
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.harness.results import load_records
from overcooked_pz.layout import load_layout
from overcooked_pz.state import OvercookedState, StateError


def load_trajectory(source: str | Path, episode: int = 0) -> dict[str, Any]:
    """The trajectory of episode ``episode`` of a results file, or of a one-episode JSON file
    (``.json`` or ``.json.gz``: a record or a trajectory)."""
    path = Path(source)
    if path.name.endswith((".json", ".json.gz")):
        return _trajectory_of(_read_json(path), str(path), path.parent)
    records = load_records(path)
    if not 0 <= episode < len(records):
        raise UserError(f"--episode: {path} has episodes 0..{len(records) - 1}, got {episode}")
    return _trajectory_of(records[episode], f"{path}: episode {episode}", path.parent)


def _read_json(path: Path) -> Any:
    try:
        raw = path.read_bytes()
        return json.loads(gzip.decompress(raw) if path.suffix == ".gz" else raw)
    except OSError as exc:
        raise UserError(f"{path}: cannot read: {exc.strerror or exc}") from None
    except ValueError as exc:
        raise UserError(f"{path}: invalid JSON: {exc}") from None


def _trajectory_of(data: Any, where: str, base: Path) -> dict[str, Any]:
    if isinstance(data, Mapping) and "trajectory_file" in data:
        data = _read_json(base / data["trajectory_file"])
    if isinstance(data, Mapping) and "trajectory" in data:
        data = data["trajectory"]
    if not isinstance(data, Mapping) or "states" not in data or "layout" not in data:
        raise UserError(f"{where}: no trajectory recorded (set 'record: true' in the sweep config and rerun)")
    return dict(data)


def recorded_episodes(records: Sequence[Mapping[str, Any]]) -> list[int]:
    """Indices of the records that carry a trajectory."""
    return [i for i, r in enumerate(records) if "trajectory" in r or "trajectory_file" in r]


def frames(trajectory: Mapping[str, Any], start: int = 0, stop: int | None = None, every: int = 1) -> list[Any]:
    """Rendered RGB frames of ticks ``start:stop:every``."""
    from overcooked_pz.render import render_rgb

    layout = load_layout(trajectory["layout"])
    horizon = trajectory.get("horizon")
    out = []
    for k, raw in enumerate(trajectory["states"][start:stop:every]):
        try:
            state = OvercookedState.from_dict(raw, layout=layout)
        except StateError as exc:
            raise UserError(f"trajectory state {start + k * every}: {exc}") from None
        out.append(render_rgb(layout, state, horizon=horizon))
    return out


def write_replay(
    trajectory: Mapping[str, Any],
    out: str | Path,
    fps: float = 6.0,
    every: int = 1,
    start: int = 0,
    stop: int | None = None,
) -> Path:
    """``.gif``: an animation; ``.png``: a contact strip (every ``every``-th tick)."""
    from overcooked_pz.render import save_gif, save_strip

    out = Path(out)
    if out.suffix not in (".gif", ".png"):
        raise UserError(f"--out: expected a .gif or .png path, got {str(out)!r}")
    if every < 1:
        raise UserError(f"--every: expected a positive integer, got {every}")
    images = frames(trajectory, start, stop, every)
    if not images:
        raise UserError(f"no ticks in {start}:{stop} of a {len(trajectory['states'])}-state trajectory")
    return save_gif(images, out, fps=fps) if out.suffix == ".gif" else save_strip(images, out)
