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
from collections.abc import Callable, Mapping, Sequence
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
    """``generate: {n, seed, layouts? | kitchens?}``: a fresh set drawn by ``scenarios generate``;
    ``kitchens`` (the sweep's ``layouts.generate`` groups, ``[{seed, count, fluency, size, prefix}]``)
    draws the kitchens themselves at evaluation time first (see :func:`load_eval_config`)."""

    n: Annotated[int, Int(1, MAX_FRAMES, FRAMES_WHY)] = 70
    seed: Annotated[int, Int(0)] = 0
    layouts: list[Name] | None = None
    kitchens: Any = None

    @model_validator(mode="after")
    def _one_pool(self) -> GenerateSpec:
        if self.layouts is not None and self.kitchens is not None:
            refuse("give 'layouts' (shipped kitchens) or 'kitchens' (generated now), not both")
        return self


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


@dataclass(frozen=True)
class FreshKitchens:
    """Where a set's kitchens drawn at evaluation time go, and the kitchens they must not twin."""

    folder: Path
    forbidden: Callable[[], Mapping[frozenset[tuple[str, ...]], str]]


def _frame_set(
    spec: FrameSetSpec,
    config_file: Path,
    where: str,
    progress: TextIO | None = None,
    fresh: FreshKitchens | None = None,
) -> FrameSet:
    path: Path | None = None
    if spec.generate is not None:
        layouts = None
        if spec.generate.kitchens is not None and fresh is not None:
            from overcooked_pz.harness.fresh import draw_kitchens

            drawn = draw_kitchens(spec.generate.kitchens, fresh.folder, fresh.forbidden(), f"{where}.generate.kitchens")
            layouts = [k.path for k in drawn]
            if progress is not None:
                progress.write(f"{where}: {len(drawn)} kitchen(s) generated now -> {fresh.folder}\n")
        frames = _generated(spec.generate, f"{where}.generate", progress, layouts)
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


def _generated(
    spec: GenerateSpec, where: str, progress: TextIO | None = None, layouts: Sequence[str] | None = None
) -> list[Frame]:
    from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate

    pool = tuple(layouts if layouts is not None else spec.layouts or ())
    config = GenerateConfig(n=spec.n, seed=spec.seed, split=(1.0, 0.0, 0.0), layouts=pool)
    data = generate(config, progress).frames["train"]
    return [frame_from_dict(d, f"{where}[{d['id']}]") for d in data]


def _model(spec: ModelSpec, where: str, registry: Mapping[str, Mapping[str, Callable[..., Any]]] | None) -> ModelEntry:
    kinds = {role: {**TRIVIAL_KINDS.get(role, {}), **(registry or {}).get(role, {})} for role in ROLES}
    try:
        modules = {role: make_module(role, getattr(spec, role), kinds) for role in ROLES}
    except UserError as exc:
        raise EvalConfigError(f"{where}.{exc}") from None
    return ModelEntry(spec.name, **modules)


@dataclass(frozen=True)
class EvalSets:
    """An evaluate-modules file's frame sets, drawn as :func:`load_eval_config` draws them, without
    loading its models: for scripts that need the very frames a config evaluates (chance levels,
    latency benchmarks)."""

    raw: EvalSchema
    sets: tuple[FrameSet, ...]
    out: Path
    held_out_layouts: tuple[str, ...]


def load_eval_sets(
    path: str | Path,
    out: str | Path | None = None,
    progress: TextIO | None = None,
    kitchen_seeds: Sequence[int] | None = None,
) -> EvalSets:
    """The frame sets of an evaluate-modules YAML (kitchens generated now are drawn, checked and
    written to ``OUT/kitchens/`` and added to the held-out layouts, as :func:`load_eval_config` says)."""
    path = Path(path)
    data = read_yaml_mapping(path, EvalConfigError, "sets and models")
    if kitchen_seeds is not None:
        data = with_kitchen_seeds(data, kitchen_seeds, f"{path}: --kitchen-seeds")
    raw = validate(EvalSchema, data, error=EvalConfigError, where=str(path))
    target = Path(out or raw.out or f"runs/{path.stem}")
    if kitchen_seeds is not None and out is None:
        target = target / ("kitchen_seeds_" + "_".join(str(k) for k in kitchen_seeds))
    fresh = FreshKitchens(target / "kitchens", lambda: _learned_kitchens(raw, path))
    frame_sets = tuple(_frame_set(s, path, f"{path}: sets[{k}]", progress, fresh) for k, s in enumerate(raw.sets))
    generated = tuple(
        f.layout_name for s, fs in zip(raw.sets, frame_sets) if s.generate and s.generate.kitchens for f in fs.frames
    )
    held_out = tuple(dict.fromkeys([*raw.held_out_layouts, *generated]))  # drawn now: held out by construction
    return EvalSets(raw, frame_sets, target, held_out)


def load_eval_config(
    path: str | Path,
    out: str | Path | None = None,
    registry: Mapping[str, Mapping[str, Callable[..., Any]]] | None = None,
    progress: TextIO | None = None,
    kitchen_seeds: Sequence[int] | None = None,
) -> EvalConfig:
    """Read an evaluate-modules YAML (see the module docstring); a set's relative ``path`` is
    looked for beside the config, then in the working folder, then in the project root
    (:mod:`overcooked_pz.paths`); ``out`` is relative to the working folder. A set whose
    ``generate`` has ``kitchens`` first draws those kitchens (refusing, in one line, a twin of a
    shipped kitchen or of one any model's modules learned from), writes them to ``OUT/kitchens/``
    and adds them to the held-out layouts; ``kitchen_seeds`` replaces the groups' seeds, one per
    group in order (the results then go to ``OUT/kitchen_seeds_S1_S2``). With a ``progress`` stream (stderr), the
    project's progress display counts the models loaded (a language model takes a while)."""
    path = Path(path)
    drawn = load_eval_sets(path, out, progress, kitchen_seeds)
    raw = drawn.raw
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
    return EvalConfig(drawn.sets, tuple(entries), drawn.out, drawn.held_out_layouts, raw.margin, raw.step_slack)


def with_kitchen_seeds(data: Mapping[str, Any], seeds: Sequence[int], where: str) -> dict[str, Any]:
    """The config with its sets' kitchen groups drawn from ``seeds`` (one per group, in order)."""
    sets = data.get("sets")
    groups = [
        (i, k)
        for i, spec in enumerate(sets if isinstance(sets, list) else [])
        if isinstance(spec, Mapping) and isinstance(spec.get("generate"), Mapping)
        for k, _ in enumerate(_as_list(spec["generate"].get("kitchens")))
    ]
    if not groups:
        raise EvalConfigError(f"{where}: the config generates no kitchens (sets[i].generate.kitchens)")
    if len(seeds) != len(groups):
        raise EvalConfigError(f"{where}: expected {len(groups)} seed(s), one per kitchen group, got {len(seeds)}")
    if any(s < 0 for s in seeds):
        raise EvalConfigError(f"{where}: seeds are integers >= 0, got {list(seeds)}")
    new_sets = [dict(spec) if isinstance(spec, Mapping) else spec for spec in sets]
    for (i, k), seed in zip(groups, seeds):
        generate = dict(new_sets[i]["generate"])
        kitchens = [dict(g) if isinstance(g, Mapping) else g for g in _as_list(generate["kitchens"])]
        kitchens[k] = {**kitchens[k], "seed": seed}
        new_sets[i] = {**new_sets[i], "generate": {**generate, "kitchens": kitchens}}
    return {**data, "sets": new_sets}


def _as_list(value: Any) -> list[Any]:
    if value is None:
        return []
    return [value] if isinstance(value, Mapping) else list(value) if isinstance(value, list) else [value]


def _learned_kitchens(raw: EvalSchema, path: Path) -> Mapping[frozenset[tuple[str, ...]], str]:
    """The kitchens no generated one may twin: every shipped kitchen and those any model's
    modules learned from (their provenance, or the layouts a planned build will draw)."""
    from overcooked_pz.harness.fresh import forbidden_kitchens

    modules = [
        (f"{path}: models[{k}]", f" (model {m.name!r})", {r: getattr(m, r) for r in ROLES if getattr(m, r)})
        for k, m in enumerate(raw.models)
    ]
    return forbidden_kitchens(modules)
