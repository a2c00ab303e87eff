"""Frames of the fine-grained benchmark, and the :class:`Situation` every module sees.

A *frame* is one moment of play seen from the robot (the blue agent): a layout, the full state
(Overcooked-AI's state JSON), each agent's goal subtask with its target cell, which agent is the
robot, an id and a description. Frames are YAML or JSON files; a file holds one frame (a mapping)
or a list of them. Loading validates everything and raises :class:`FrameError` naming the file,
the field and the bad value, so a hand-edited frame never fails deep inside a planner.

A :class:`Situation` (layout, state, robot index, goals) is built from a frame or from a live game
state plus inferred goals, so the benchmark and the live agent run the same module code.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import yaml

from overcooked_pz.constants import COUNTER, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout, layout_from_yaml_dict, load_layout, shipped_layout_paths
from overcooked_pz.planning.bfs import Plan
from overcooked_pz.state import OvercookedState, StateError
from overcooked_pz.tasks import (
    SOURCE_TERRAIN,
    SUBTASK_KINDS,
    TARGET_TERRAIN,
    Subtask,
    greedy_plan,
    greedy_subtask,
    reachable,
)

FRAME_SUFFIXES = (".yaml", ".yml", ".json")
ROBOT_COLOR, HUMAN_COLOR = "blue", "green"


class FrameError(UserError):
    """A frame file that cannot be used: the message names the file, field and value."""

    def __init__(self, source: str, field_name: str, reason: str):
        self.source, self.field_name, self.reason = source, field_name, reason
        super().__init__(f"{source}: {field_name}: {reason}")


# ------------------------------------------------------------------ situation


@dataclass(frozen=True)
class Situation:
    """What a monitor or adapter sees: the kitchen, the state, both goals (indexed by player) and
    which player is the robot. Greedy paths are computed once and cached on the instance."""

    layout: Layout
    state: OvercookedState
    goals: tuple[Subtask, Subtask]
    robot: int = 0
    routes: Mapping[int, tuple[Pos, ...]] | None = None
    """Committed timed cells replacing an agent's greedy path (an adaptation in progress), so a
    monitor judges the route the agent will really take."""

    @property
    def human(self) -> int:
        return 1 - self.robot

    @cached_property
    def plans(self) -> tuple[Plan | None, Plan | None]:
        """Each player's greedy BFS plan to its goal, ignoring the partner (None: unreachable)."""
        return tuple(greedy_plan(self.layout, self.state, i, g) for i, g in enumerate(self.goals))  # type: ignore[return-value]

    @cached_property
    def paths(self) -> tuple[tuple[Pos, ...], tuple[Pos, ...]]:
        """Each player's timed cells along its greedy plan (a lone start cell when unreachable)."""
        out = []
        for i, plan in enumerate(self.plans):
            if self.routes and i in self.routes:
                out.append(tuple(self.routes[i]))
            else:
                out.append(plan.cells if plan is not None else (self.state.players[i].position,))
        return tuple(out)  # type: ignore[return-value]

    @classmethod
    def from_game(
        cls,
        layout: Layout,
        state: OvercookedState,
        robot: int = 0,
        goals: Mapping[int, Subtask] | None = None,
    ) -> Situation:
        """A live game moment: goals given per player where known (e.g. the robot's own), the rest
        inferred with :func:`greedy_subtask` (what a greedy partner would do next)."""
        known = dict(goals or {})
        out: list[Subtask] = []
        for i in range(2):
            goal = known.get(i) or greedy_subtask(layout, state, i)
            if goal is None:
                raise FrameError("<game>", f"goals[{i}]", "no goal given and none inferable")
            out.append(goal)
        return cls(layout, state, (out[0], out[1]), robot)


# ------------------------------------------------------------------ frames


@dataclass(frozen=True)
class Frame:
    """One benchmark moment. ``expected`` is the oracle label copied in for readers only; tests
    recompute it and never trust the file."""

    id: str
    layout: Layout = field(repr=False)
    state: OvercookedState = field(repr=False)
    goals: tuple[Subtask, Subtask]
    robot: int = 0
    description: str = ""
    expected: Mapping[str, Any] | None = None
    source: str = "<frame>"

    @property
    def layout_name(self) -> str:
        return self.layout.name

    @property
    def situation(self) -> Situation:
        return Situation(self.layout, self.state, self.goals, self.robot)

    def to_dict(self) -> dict[str, Any]:
        """The frame file's mapping; a layout that is not the shipped one of its name (a user's
        own kitchen) is embedded as ``layout_data``, so the file loads back anywhere."""
        out: dict[str, Any] = {
            "id": self.id,
            "layout": self.layout.name,
            "description": self.description,
            "robot": self.robot,
            "goals": [goal_to_dict(g) for g in self.goals],
            "state": self.state.to_dict(),
        }
        if self.expected is not None:
            out["expected"] = dict(self.expected)
        if not _is_shipped(self.layout):
            out["layout_data"] = self.layout.to_yaml_dict()
        return out


def _is_shipped(layout: Layout) -> bool:
    """Whether ``load_layout(layout.name)`` gives this very kitchen back."""
    if layout.name not in shipped_layout_paths():
        return False
    return load_layout(layout.name).to_yaml_dict() == layout.to_yaml_dict()


def goal_to_dict(goal: Subtask) -> dict[str, Any]:
    return {"kind": goal.kind, "target": None if goal.target is None else list(goal.target)}


def describe_goals(goals: tuple[Subtask, Subtask], robot: int = 0) -> str:
    """The paper's short description, e.g. ``Blue: pickup onion, Green: pot ingredient``."""
    return f"Blue: {goals[robot].kind.replace('_', ' ')}, Green: {goals[1 - robot].kind.replace('_', ' ')}"


def make_frame(
    frame_id: str,
    layout: Layout,
    state: OvercookedState,
    goals: tuple[Subtask, Subtask],
    robot: int = 0,
    description: str = "",
    expected: Mapping[str, Any] | None = None,
) -> Frame:
    """A frame from objects already known to be valid (the generator's path: no re-parsing)."""
    return Frame(
        frame_id, layout, state, goals, robot, description or describe_goals(goals, robot), expected, "<generated>"
    )


def frame_from_dict(data: Any, source: str = "<frame>") -> Frame:
    """Validate one frame mapping; every problem raises :class:`FrameError`."""
    if not isinstance(data, Mapping):
        raise FrameError(source, "<frame>", f"expected a mapping, got {type(data).__name__}")
    known = ("id", "layout", "layout_data", "description", "robot", "goals", "state", "expected")
    unknown = set(data) - set(known)
    if unknown:
        raise FrameError(source, sorted(unknown)[0], f"unknown field (known: {', '.join(known)})")
    frame_id = str(data.get("id", Path(source).stem))
    layout = _layout(data.get("layout"), source, data.get("layout_data"))
    state = _state(data.get("state"), layout, source)
    robot = data.get("robot", 0)
    if robot not in (0, 1) or isinstance(robot, bool):
        raise FrameError(source, "robot", f"{robot!r} is not 0 or 1")
    goals = _goals(data.get("goals"), layout, state, source)
    expected = data.get("expected")
    if expected is not None and not isinstance(expected, Mapping):
        raise FrameError(source, "expected", f"expected a mapping, got {expected!r}")
    description = str(data.get("description") or describe_goals(goals, robot))
    return Frame(frame_id, layout, state, goals, robot, description, expected, source)


def _layout(name: Any, source: str, embedded: Any = None) -> Layout:
    if not isinstance(name, str) or not name:
        raise FrameError(source, "layout", f"expected a layout name, got {name!r}")
    if embedded is not None:
        if not isinstance(embedded, Mapping):
            raise FrameError(source, "layout_data", f"expected a layout mapping (name, grid, ...), got {embedded!r}")
        try:
            return layout_from_yaml_dict(embedded, f"{source}: layout_data", default_name=name)
        except UserError as exc:
            raise FrameError(source, "layout_data", str(exc)) from None
    try:
        return load_layout(name)
    except UserError as exc:
        raise FrameError(source, "layout", f"unknown layout {name!r} ({exc})") from None


def _state(data: Any, layout: Layout, source: str) -> OvercookedState:
    if not isinstance(data, Mapping):
        raise FrameError(source, "state", f"expected Overcooked-AI state JSON (a mapping), got {data!r}")
    try:
        state = OvercookedState.from_dict(data, layout=layout)
    except StateError as exc:
        raise FrameError(source, f"state.{exc.field}" if exc.field else "state", exc.reason) from None
    if len(state.players) != 2:
        raise FrameError(source, "state.players", f"a frame has exactly 2 players, got {len(state.players)}")
    return state


def _inside(layout: Layout, pos: Pos) -> bool:
    return 0 <= pos[0] < layout.width and 0 <= pos[1] < layout.height


def _goals(data: Any, layout: Layout, state: OvercookedState, source: str) -> tuple[Subtask, Subtask]:
    if not isinstance(data, list) or len(data) != 2:
        raise FrameError(source, "goals", f"expected a list of 2 goals (one per player), got {data!r}")
    return (_goal(data[0], 0, layout, state, source), _goal(data[1], 1, layout, state, source))


def _goal(data: Any, i: int, layout: Layout, state: OvercookedState, source: str) -> Subtask:
    where = f"goals[{i}]"
    if not isinstance(data, Mapping):
        raise FrameError(source, where, f"expected {{kind, target}}, got {data!r}")
    kind = data.get("kind")
    if kind not in SUBTASK_KINDS:
        raise FrameError(source, f"{where}.kind", f"{kind!r} is not a subtask kind (known: {', '.join(SUBTASK_KINDS)})")
    raw = data.get("target")
    if not isinstance(raw, (list, tuple)) or len(raw) != 2 or not all(isinstance(v, int) for v in raw):
        raise FrameError(source, f"{where}.target", f"expected [x, y] integers, got {raw!r}")
    target = (int(raw[0]), int(raw[1]))
    wanted = SOURCE_TERRAIN.get(kind) or TARGET_TERRAIN[kind]
    terrain = layout.terrain_at(target) if _inside(layout, target) else None
    allowed = {wanted, COUNTER} if kind in SOURCE_TERRAIN else {wanted}
    if terrain not in allowed:
        raise FrameError(
            source, f"{where}.target", f"{list(target)} is {terrain!r}, not a {wanted!r} cell as {kind} needs"
        )
    if target not in reachable(layout, state.players[i].position):
        raise FrameError(source, f"{where}.target", f"{list(target)} is not reachable from player {i}")
    return Subtask(kind, target)


# ------------------------------------------------------------------ files


def _read(path: Path) -> Any:
    try:
        text = path.read_text()
    except OSError as exc:
        raise FrameError(str(path), "<file>", f"cannot read: {exc.strerror}") from None
    try:
        return json.loads(text) if path.suffix == ".json" else yaml.safe_load(text)
    except (json.JSONDecodeError, yaml.YAMLError) as exc:
        raise FrameError(str(path), "<file>", f"not valid {path.suffix[1:].upper()}: {exc}") from None


def load_frame(path: str | Path) -> Frame:
    """One frame file (a file holding a list must have exactly one frame)."""
    frames = _frames_in(Path(path))
    if len(frames) != 1:
        raise FrameError(str(path), "<file>", f"holds {len(frames)} frames; use load_frames")
    return frames[0]


def _frames_in(path: Path) -> list[Frame]:
    data = _read(path)
    if isinstance(data, list):
        return [frame_from_dict(d, f"{path}[{k}]") for k, d in enumerate(data)]
    return [frame_from_dict(data, str(path))]


def load_frames(path: str | Path) -> list[Frame]:
    """Every frame of a file, or of the frame files under a folder (recursively, sorted by path)."""
    root = Path(path)
    if not root.exists():
        raise FrameError(str(root), "<path>", "no such file or folder")
    if root.is_file():
        return _frames_in(root)
    files = sorted(p for p in root.rglob("*") if p.suffix in FRAME_SUFFIXES and p.name != "manifest.json")
    if not files:
        raise FrameError(str(root), "<path>", f"no frame files ({', '.join(FRAME_SUFFIXES)}) in this folder")
    return [f for p in files for f in _frames_in(p)]


def save_frame(frame: Frame, path: str | Path) -> Path:
    """Write a frame as YAML (``.yaml``/``.yml``) or JSON (anything else)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data = frame.to_dict()
    if path.suffix in (".yaml", ".yml"):
        path.write_text(yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=120))
    else:
        path.write_text(json.dumps(data, separators=(",", ":")))
    return path
