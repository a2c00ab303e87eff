"""The ``evaluate-modules`` config: frame sets, models, and the scoring settings.

``sets``: frame files/folders (``PATH`` or ``{path, name?, limit?, layouts?}``; ``layouts`` keeps
only the frames on those kitchens) or generated sets
(``{generate: {n, seed, layouts?}, name}``). ``models``: ``{name, monitor?, subtask_adapter?,
path_adapter?}``, each module ``{kind, ...keyword arguments}`` (see
:func:`~overcooked_pz.scenarios.modules.make_module`; the adapters' trivial choosers ``first``,
``last``, ``random``, ``nearest``, ``self``, ``other`` and ``never`` are kinds here too). ``held_out_layouts``: the kitchens never
used to build or train anything (default: the seed-0 test layouts); the headline table holds
only frames on them, frames on other layouts are reported apart. ``margin`` (default 0): how far
above the oracle's best estimated cost a plan may be and still succeed; ``step_slack`` (default
2): closed-loop steps beyond the oracle's own makespan.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.scenarios.choices import TRIVIAL_KINDS
from overcooked_pz.scenarios.closed_loop import STEP_SLACK
from overcooked_pz.scenarios.frame import Frame, frame_from_dict, load_frames
from overcooked_pz.scenarios.modules import ROLES, Monitor, PathAdapter, SubtaskAdapter, make_module
from overcooked_pz.yaml_io import read_yaml_mapping

HELD_OUT_LAYOUTS = ("monta_18", "monta_24")
"""The seed-0 test layouts of ``scenarios generate`` (never used for examples, calibration or
training); the default ``held_out_layouts``."""
KEYS = ("sets", "models", "out", "held_out_layouts", "margin", "step_slack")


class EvalConfigError(UserError):
    """An evaluate-modules config that cannot be used."""


@dataclass(frozen=True)
class FrameSet:
    name: str
    frames: tuple[Frame, ...]


@dataclass(frozen=True)
class ModelEntry:
    """One row of the table: a name and up to three modules (None: the model lacks it)."""

    name: str
    monitor: Monitor | None = None
    subtask_adapter: SubtaskAdapter | None = None
    path_adapter: PathAdapter | None = None


@dataclass(frozen=True)
class EvalConfig:
    sets: tuple[FrameSet, ...]
    models: tuple[ModelEntry, ...]
    out: Path
    held_out_layouts: tuple[str, ...] = HELD_OUT_LAYOUTS
    margin: float = 0.0
    step_slack: int = STEP_SLACK


def _frame_set(spec: Any, base: Path, where: str) -> FrameSet:
    if isinstance(spec, str):
        spec = {"path": spec}
    if not isinstance(spec, Mapping):
        raise EvalConfigError(f"{where}: expected a path or a mapping, got {spec!r}")
    limit = spec.get("limit")
    if "generate" in spec:
        frames = _generated(spec["generate"], f"{where}.generate")
        name = str(spec.get("name", "generated"))
    elif "path" in spec:
        path = Path(spec["path"])
        path = path if path.is_absolute() or path.exists() else base / path
        frames = load_frames(path)
        name = str(spec.get("name", Path(spec["path"]).name))
    else:
        raise EvalConfigError(f"{where}: needs 'path' or 'generate'")
    only = spec.get("layouts") if "path" in spec else None
    if only is not None:
        if not isinstance(only, list) or not all(isinstance(n, str) for n in only):
            raise EvalConfigError(f"{where}.layouts: expected a list of layout names, got {only!r}")
        frames = [f for f in frames if f.layout_name in only]
    if limit is not None:
        frames = frames[: int(limit)]
    return FrameSet(name, tuple(frames))


def _generated(spec: Any, where: str) -> list[Frame]:
    from overcooked_pz.scenarios.generate import GenerateConfig, generate

    if not isinstance(spec, Mapping):
        raise EvalConfigError(f"{where}: expected {{n, seed, layouts?}}, got {spec!r}")
    layouts = tuple(spec.get("layouts") or ())
    config = GenerateConfig(
        n=int(spec.get("n", 70)), seed=int(spec.get("seed", 0)), split=(1.0, 0.0, 0.0), layouts=layouts
    )
    data = generate(config).frames["train"]
    return [frame_from_dict(d, f"{where}[{d['id']}]") for d in data]


def _model(spec: Any, where: str, registry: Mapping[str, Mapping[str, Callable[..., Any]]] | None) -> ModelEntry:
    if not isinstance(spec, Mapping) or not isinstance(spec.get("name"), str):
        raise EvalConfigError(f"{where}: expected {{name, monitor?, subtask_adapter?, path_adapter?}}, got {spec!r}")
    unknown = set(spec) - {"name", *ROLES}
    if unknown:
        raise EvalConfigError(f"{where}: unknown key {sorted(unknown)[0]!r} (known: name, {', '.join(ROLES)})")
    kinds = {role: {**TRIVIAL_KINDS.get(role, {}), **(registry or {}).get(role, {})} for role in ROLES}
    modules = {role: make_module(role, spec.get(role), kinds) for role in ROLES}
    return ModelEntry(spec["name"], **modules)


def _number(data: Mapping[str, Any], key: str, default: float, path: Path, kind: type) -> Any:
    value = data.get(key, default)
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, float))
        or value < 0
        or (kind is int and value != int(value))
    ):
        raise EvalConfigError(f"{path}: {key}: expected a non-negative {kind.__name__}, got {value!r}")
    return kind(value)


def load_eval_config(
    path: str | Path,
    out: str | Path | None = None,
    registry: Mapping[str, Mapping[str, Callable[..., Any]]] | None = None,
) -> EvalConfig:
    """Read an evaluate-modules YAML (see the module docstring); relative paths are tried from
    the working folder, then the config's folder."""
    path = Path(path)
    data = read_yaml_mapping(path, EvalConfigError, "sets and models")
    unknown = set(data) - set(KEYS)
    if unknown:
        raise EvalConfigError(f"{path}: unknown key {sorted(unknown)[0]!r} (known: {', '.join(KEYS)})")
    sets, models = data.get("sets"), data.get("models")
    if not isinstance(sets, list) or not sets:
        raise EvalConfigError(f"{path}: sets: expected a non-empty list")
    if not isinstance(models, list) or not models:
        raise EvalConfigError(f"{path}: models: expected a non-empty list")
    held = data.get("held_out_layouts", list(HELD_OUT_LAYOUTS))
    if not isinstance(held, list) or not all(isinstance(n, str) for n in held):
        raise EvalConfigError(f"{path}: held_out_layouts: expected a list of layout names, got {held!r}")
    base = path.parent
    frame_sets = tuple(_frame_set(s, base, f"{path}: sets[{k}]") for k, s in enumerate(sets))
    entries = tuple(_model(m, f"{path}: models[{k}]", registry) for k, m in enumerate(models))
    names = [e.name for e in entries]
    if len(set(names)) != len(names):
        raise EvalConfigError(f"{path}: models: duplicate names {names}")
    target = Path(out or data.get("out") or f"runs/{path.stem}")
    margin = _number(data, "margin", 0.0, path, float)
    slack = _number(data, "step_slack", STEP_SLACK, path, int)
    return EvalConfig(frame_sets, entries, target, tuple(held), margin, slack)
