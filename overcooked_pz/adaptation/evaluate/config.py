"""The ``evaluate-modules`` config: frame sets, models, and the scoring settings.

``sets``: frame files/folders (``PATH`` or ``{path, name?, limit?, layouts?, kind?}``; ``layouts``
keeps only the frames on those kitchens; ``kind: live`` marks frames harvested from games, ``kind: human``
moments of the 2019 human games, each reported apart from the synthetic ones; the default for a
folder whose ``manifest.json`` says so) or
generated sets (``{generate: {n, seed, layouts?}, name}``). ``models``: ``{name, monitor?, subtask_adapter?,
path_adapter?}``, each module ``{kind, ...keyword arguments}`` (see
:func:`~overcooked_pz.adaptation.interfaces.make_module`; the adapters' trivial choosers ``first``,
``last``, ``random``, ``nearest``, ``self``, ``other`` and ``never`` are kinds here too). ``held_out_layouts``: the kitchens never
used to build or train anything (default: the seed-0 test layouts); the headline table holds
only frames on them, frames on other layouts are reported apart. ``margin`` (default 0): how far
above the oracle's best estimated cost a plan may be and still succeed; ``step_slack`` (default
2): closed-loop steps beyond the oracle's own makespan.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, TextIO

from pydantic import model_validator

from overcooked_pz.adaptation.evaluate.closed_loop import STEP_SLACK
from overcooked_pz.adaptation.frame import Frame, frame_from_dict, load_frames
from overcooked_pz.adaptation.interfaces import ROLES, Monitor, PathAdapter, SubtaskAdapter, make_module
from overcooked_pz.adaptation.proposals import TRIVIAL_KINDS
from overcooked_pz.errors import UserError
from overcooked_pz.paths import resolve_input
from overcooked_pz.progress import Progress, progress_to
from overcooked_pz.validation import NON_EMPTY, Int, Name, Number, Schema, Str, refuse, validate
from overcooked_pz.yaml_io import read_yaml_mapping

HELD_OUT_LAYOUTS = ("monta_18", "monta_24")
"""The seed-0 test layouts of ``scenarios generate`` (never used for examples, calibration or
training); the default ``held_out_layouts``."""


class EvalConfigError(UserError):
    """An evaluate-modules config that cannot be used."""


SET_KINDS = ("synthetic", "live", "human")
"""Where a set's frames come from: drawn or curated moments, moments harvested from scripted games,
or moments of the 2019 human games (:mod:`overcooked_pz.adaptation.sets.human`)."""


@dataclass(frozen=True)
class FrameSet:
    name: str
    frames: tuple[Frame, ...]
    kind: str = "synthetic"


def _set_kind(kind: str | None, path: Path | None, where: str) -> str:
    """The set's ``kind``: given, else ``live`` where a harvest manifest beside the frames says so."""
    if kind is None and path is not None:
        for manifest in (path / "manifest.json", path.parent / "manifest.json"):
            if manifest.is_file():
                try:
                    kind = json.loads(manifest.read_text()).get("kind")
                except (OSError, ValueError, AttributeError):
                    kind = None
                break
    kind = kind or "synthetic"
    if kind not in SET_KINDS:
        raise EvalConfigError(f"{where}.kind: expected one of {', '.join(SET_KINDS)}, got {kind!r}")
    return kind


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


MAX_FRAMES = 100_000
FRAMES_WHY = "frames per generated set; labelling that many takes hours"


class GenerateSpec(Schema):
    """``generate: {n, seed, layouts?}``: a fresh set drawn by ``scenarios generate``."""

    n: Annotated[int, Int(1, MAX_FRAMES, FRAMES_WHY)] = 70
    seed: Annotated[int, Int(0)] = 0
    layouts: list[Name] | None = None


class FrameSetSpec(Schema):
    """``PATH`` | ``{path, name?, limit?, layouts?}`` | ``{generate: {...}, name?, limit?}``."""

    path: Name | None = None
    generate: GenerateSpec | None = None
    name: Name | None = None
    limit: Annotated[int, Int(1)] | None = None
    layouts: list[Name] | None = None
    kind: Name | None = None
    """``synthetic``, ``live`` (harvested from games) or ``human`` (the 2019 human games); default from
    the folder's manifest."""

    @model_validator(mode="before")
    @classmethod
    def _shape(cls, value: Any) -> Any:
        return {"path": value} if isinstance(value, str) else value

    @model_validator(mode="after")
    def _one_source(self) -> FrameSetSpec:
        if (self.path is None) == (self.generate is None):
            refuse("needs exactly one of 'path' (frame files) or 'generate' ({n, seed})")
        return self


class ModelSpec(Schema):
    """One row: a name and up to three modules, each ``{kind, ...keyword arguments}``."""

    name: Name
    monitor: dict[Str, Any] | None = None
    subtask_adapter: dict[Str, Any] | None = None
    path_adapter: dict[Str, Any] | None = None


class EvalSchema(Schema):
    """An evaluate-modules file as written (see the module docstring)."""

    sets: Annotated[list[FrameSetSpec], NON_EMPTY]
    models: Annotated[list[ModelSpec], NON_EMPTY]
    out: Name | None = None
    held_out_layouts: list[Name] = list(HELD_OUT_LAYOUTS)
    margin: Annotated[float, Number(0)] = 0.0
    step_slack: Annotated[int, Int(0, 100_000, "steps beyond the oracle's makespan")] = STEP_SLACK


def _frame_set(spec: FrameSetSpec, config_file: Path, where: str, progress: TextIO | None = None) -> FrameSet:
    path: Path | None = None
    if spec.generate is not None:
        frames = _generated(spec.generate, f"{where}.generate", progress)
        name = spec.name or "generated"
    else:
        assert spec.path is not None  # the schema asks for one of the two
        path = resolve_input(spec.path, config_file, f"{where}.path", EvalConfigError)
        frames = load_frames(path)
        name = spec.name or Path(spec.path).name
        if spec.layouts is not None:
            frames = [f for f in frames if f.layout_name in spec.layouts]
    if spec.limit is not None:
        frames = frames[: spec.limit]
    return FrameSet(name, tuple(frames), _set_kind(spec.kind, path, where))


def _generated(spec: GenerateSpec, where: str, progress: TextIO | None = None) -> list[Frame]:
    from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate

    config = GenerateConfig(n=spec.n, seed=spec.seed, split=(1.0, 0.0, 0.0), layouts=tuple(spec.layouts or ()))
    data = generate(config, progress).frames["train"]
    return [frame_from_dict(d, f"{where}[{d['id']}]") for d in data]


def _model(spec: ModelSpec, where: str, registry: Mapping[str, Mapping[str, Callable[..., Any]]] | None) -> ModelEntry:
    kinds = {role: {**TRIVIAL_KINDS.get(role, {}), **(registry or {}).get(role, {})} for role in ROLES}
    try:
        modules = {role: make_module(role, getattr(spec, role), kinds) for role in ROLES}
    except UserError as exc:
        raise EvalConfigError(f"{where}.{exc}") from None
    return ModelEntry(spec.name, **modules)


def load_eval_config(
    path: str | Path,
    out: str | Path | None = None,
    registry: Mapping[str, Mapping[str, Callable[..., Any]]] | None = None,
    progress: TextIO | None = None,
) -> EvalConfig:
    """Read an evaluate-modules YAML (see the module docstring); a set's relative ``path`` is
    looked for beside the config, then in the working folder, then in the project root
    (:mod:`overcooked_pz.paths`); ``out`` is relative to the working folder. With a ``progress`` stream (stderr), the
    project's progress display counts the models loaded (a language model takes a while)."""
    path = Path(path)
    data = read_yaml_mapping(path, EvalConfigError, "sets and models")
    raw = validate(EvalSchema, data, error=EvalConfigError, where=str(path))
    frame_sets = tuple(_frame_set(s, path, f"{path}: sets[{k}]", progress) for k, s in enumerate(raw.sets))
    bar = Progress(len(raw.models), progress, unit="models loaded")
    entries = []
    for k, spec in enumerate(raw.models):
        bar.update(0, postfix=f"loading {spec.name}")
        with progress_to(progress):  # a monitor building its examples counts them on this stream
            entries.append(_model(spec, f"{path}: models[{k}]", registry))
        bar.update(1, postfix=f"loaded {spec.name}")
    bar.close()
    names = [e.name for e in entries]
    if len(set(names)) != len(names):
        raise EvalConfigError(f"{path}: models: duplicate names {names}")
    target = Path(out or raw.out or f"runs/{path.stem}")
    return EvalConfig(frame_sets, tuple(entries), target, tuple(raw.held_out_layouts), raw.margin, raw.step_slack)
