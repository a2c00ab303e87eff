"""Sweep configs: YAML in, typed frozen dataclasses out, every error naming the field and value.

A sweep is teams x layouts x seeds x clocks::

    name: quickstart
    teams:
      - name: GA+GA
        partners: [{name: greedy}, {name: greedy, params: {noise: 0.1}}]
    layouts: [cramped_room, monta_07]      # or {fluency: "0.0:0.5"} or {names: [...]}
                                            # or {generate: [{seed, count, fluency, size, prefix}]}
    seeds: {n: 3}                           # or 3 (seeds 0..2), or [0, 1, 2]
    clocks: [{mode: paused}, {mode: realtime, tick_hz: 6.67, latency: {fixed: 0.5}}]
    horizon: 400
    old_dynamics: false
    record: false                           # keep trajectories for ``overcooked-pz replay``
    development: false                      # true: tune on learned modules' val kitchens only
    output: runs/quickstart/results.jsonl   # the default: runs/NAME/results.jsonl
    ray: {address: auto}

A partner ``name`` is a registered policy (entry-point group ``overcooked_pz.policies``, see
:mod:`overcooked_pz.plugins`) or ``module:Class`` for a
:class:`~overcooked_pz.policy.Policy` of your own.

The file's shape is declared in :class:`SweepSchema` and checked by the project's one validator
(:mod:`overcooked_pz.validation`); the names (policies, layouts, clocks) are then resolved here.
A layout file named by a relative path is looked for beside the config, then in the working
folder, then in the project root (:mod:`overcooked_pz.paths`); ``seeds: 3`` is three seeds (0, 1,
2), ``seeds: [3]`` the one seed 3.
``horizon`` and ``seeds.n`` are bounded (:data:`MAX_HORIZON`, :data:`MAX_SEEDS`), and each
partner's ``params`` are checked against its constructor's types, then the policy is built once,
so a bad value fails while loading (and in ``--dry-run``), never inside an episode.

``development: true`` is the one way to run a sweep on kitchens a learned module picked its
threshold on: the held-out guard is replaced by :func:`~overcooked_pz.harness.heldout.check_development`
(every layout in every learned module's recorded ``val`` split, none in its train or test splits),
every record is stamped ``settings.development: "true"`` and ``overcooked-pz report`` titles such
results as development, not held out.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Annotated, Any

from pydantic import BeforeValidator, model_validator

from overcooked_pz.analysis import benchmark_layout_names
from overcooked_pz.clock import ClockSpec, check_while_thinking, parse_clock
from overcooked_pz.errors import UserError
from overcooked_pz.harness.fresh import GeneratedKitchen, generate_kitchens, with_kitchen_seeds
from overcooked_pz.harness.gain import FluencyRule, GainSettings, check_settings
from overcooked_pz.harness.heldout import check_development, check_held_out
from overcooked_pz.harness.population import base_teams, expand_populations
from overcooked_pz.layout import LayoutError, layout_names, load_layout, unknown_layout_message
from overcooked_pz.paths import find_input, resolve_input
from overcooked_pz.plugins import POLICIES, did_you_mean, load_object, policy_parameters
from overcooked_pz.rules import initial_state
from overcooked_pz.validation import (
    NON_EMPTY,
    Bool,
    Int,
    Name,
    Number,
    Schema,
    Str,
    check_parameters,
    parse_fluency_range,
    refuse,
    shown,
    validate,
)
from overcooked_pz.yaml_io import read_yaml

MAX_HORIZON = 1_000_000
HORIZON_WHY = "ticks per episode: 1e6 is about 42 hours of play at 6.67 Hz"
MAX_SEEDS = 100_000
SEEDS_WHY = "seeds per team, layout and clock; a sweep that size would not finish"


# ----------------------------------------------------------------------------- policies
def known_policy_names() -> tuple[str, ...]:
    """The registered policy names (entry-point group ``overcooked_pz.policies``)."""
    return tuple(POLICIES)


def _check_params(name: str, params: Mapping[str, Any], where: str) -> None:
    """Unknown parameter names, values of the wrong type (``noise: lots``) and values the
    constructor refuses (``noise: 5``) fail at load time, not in the middle of a sweep."""
    known = policy_parameters(name)
    for key in params:
        if key not in known:
            raise UserError(
                f"{where}.{key}: unknown parameter of {name!r} (known: {', '.join(known) or 'none'}){did_you_mean(key, known)}"
            )
    check_parameters(POLICIES.load(name, where), params, where)


def import_policy_class(name: str, where: str) -> type:
    """``package.module:Class`` -> the class, or a UserError naming the field."""
    cls = load_object(name, where)
    if not isinstance(cls, type):
        raise UserError(f"{where}: {name!r} is not a class")
    return cls


# ----------------------------------------------------------------------------- dataclasses
@dataclass(frozen=True)
class PartnerSpec:
    """One player of a team: a policy name and its parameters."""

    name: str
    params: Mapping[str, Any] = field(default_factory=dict)
    deliberate: Mapping[str, str] | None = None
    """If set (``{while_thinking, module}``), every decision goes through the clock
    (:class:`overcooked_pz.deliberating.DeliberatingPolicy`): a stand-in for a slow model's pace."""

    def to_config(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name, "params": dict(self.params)}
        if self.deliberate is not None:
            out["deliberate"] = dict(self.deliberate)
        return out


@dataclass(frozen=True)
class TeamSpec:
    """Two partners; player 0 is ``partners[0]``."""

    name: str
    partners: tuple[PartnerSpec, ...]

    def to_config(self) -> dict[str, Any]:
        return {"name": self.name, "partners": [p.to_config() for p in self.partners]}

    @property
    def partners_key(self) -> str:
        """The partners as canonical JSON: part of the episode key, so a renamed parameter reruns."""
        return canonical_json([p.to_config() for p in self.partners])


@dataclass(frozen=True)
class SweepConfig:
    """A resolved sweep: every layout name checked, seeds expanded, clocks parsed."""

    name: str
    teams: tuple[TeamSpec, ...]
    layouts: tuple[str, ...]
    seeds: tuple[int, ...]
    clocks: tuple[ClockSpec, ...]
    horizon: int = 400
    old_dynamics: bool = False
    record: bool = False
    output: str = "runs/sweep/results.jsonl"
    ray_address: str | None = None
    fluency: Mapping[str, float | None] = field(default_factory=dict)
    """Teaming fluency of each layout (``None`` where it cannot be computed)."""
    ceiling: str | None = None
    """``report: {ceiling: TEAM}``: the team every score is also reported as a share of."""
    kitchens: tuple[GeneratedKitchen, ...] = ()
    """The layouts ``layouts: {generate: ...}`` drew for this sweep (see :mod:`overcooked_pz.harness.fresh`)."""
    gain: GainSettings | None = None
    """``report: {gain: {...}}``: the adaptation-gain section's rule and ablations (:mod:`overcooked_pz.harness.gain`)."""
    development: bool = False
    """``development: true``: a tuning run on val kitchens (:func:`~overcooked_pz.harness.heldout.check_development`)."""

    def to_config(self) -> dict[str, Any]:
        """The resolved config as plain data (what the hash and ``--dry-run`` listings show)."""
        return {
            "name": self.name,
            "teams": [t.to_config() for t in self.teams],
            "layouts": list(self.layouts),
            "seeds": list(self.seeds),
            "clocks": [c.to_config() for c in self.clocks],
            "horizon": self.horizon,
            "old_dynamics": self.old_dynamics,
            "record": self.record,
            **({"development": True} if self.development else {}),
        }

    @property
    def config_hash(self) -> str:
        """A stable hash of the settings every episode shares (horizon, dynamics).

        Teams, layouts, seeds and clocks are in each episode's own key, so growing a sweep keeps
        the episodes already run; changing the horizon or dynamics starts over.
        """
        return stable_hash({"horizon": self.horizon, "old_dynamics": self.old_dynamics})

    @property
    def num_episodes(self) -> int:
        return len(self.teams) * len(self.layouts) * len(self.seeds) * len(self.clocks)


def canonical_json(value: Any) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"), default=str)


def stable_hash(value: Any) -> str:
    return hashlib.sha256(canonical_json(value).encode()).hexdigest()[:12]


# ----------------------------------------------------------------------------- the file's schema
def _partner_shape(value: Any) -> Any:
    return {"name": value} if isinstance(value, str) else value


def _deliberate_shape(value: Any) -> Any:
    return {True: {}, False: None}.get(value, value) if isinstance(value, bool) else value


def _two(value: Any) -> Any:
    if not isinstance(value, list) or len(value) != 2:
        refuse(f"expected two partner specs, got {shown(value)}")
    return value


class DeliberateSchema(Schema):
    """``deliberate: true`` or ``{while_thinking: stay|continue, module: NAME}``."""

    while_thinking: Str = "stay"
    module: Name = "decide"


class PartnerSchema(Schema):
    """``greedy`` or ``{name: POLICY, params: {...}, deliberate: ...}``."""

    name: Name
    params: dict[Str, Any] | None = None
    deliberate: Annotated[DeliberateSchema | None, BeforeValidator(_deliberate_shape)] = None

    @model_validator(mode="before")
    @classmethod
    def _shape(cls, value: Any) -> Any:
        return _partner_shape(value)


class TeamSchema(Schema):
    name: Name | None = None
    partners: Annotated[list[PartnerSchema], BeforeValidator(_two)]


class RaySchema(Schema):
    address: Str | None = None
    """``auto`` or ``ray://host:10001``."""


class FluencyRuleSchema(Schema):
    """``{below: park+GA, otherwise: GA+GA, threshold: 0.45}``: teams of the sweep."""

    below: Name = FluencyRule.below
    otherwise: Name = FluencyRule.otherwise
    threshold: Annotated[float, Number(0, 1)] = FluencyRule.threshold


class GainSchema(Schema):
    """The adaptation-gain section: the fluency rule and each team's strategy-only ablation."""

    fluency_rule: FluencyRuleSchema | None = None
    ablations: dict[Name, Name] | None = None
    """``{TEAM: ABLATION}``: the same whole-game pick with the monitor and adapters off."""


class ReportSchema(Schema):
    ceiling: Name | None = None
    """A team of the sweep whose score is every team's ceiling (a "share of" table)."""
    gain: GainSchema | None = None


class SeedRangeSchema(Schema):
    """``seeds: {n: 3, start: 100}``: seeds 100..102, bounded before anything is allocated."""

    n: Annotated[int, Int(1, MAX_SEEDS, SEEDS_WHY)]
    start: Annotated[int, Int(0)] = 0


SeedList = Annotated[list[Annotated[int, Int(0)]], NON_EMPTY]


class SweepSchema(Schema):
    """A sweep file as written; :func:`parse_config` resolves it into a :class:`SweepConfig`."""

    name: Name | None = None
    teams: Annotated[list[TeamSchema], NON_EMPTY]
    layouts: Any = ("cramped_room",)
    seeds: Any = (0,)
    clocks: Any = ({"mode": "paused"},)
    horizon: Annotated[int, Int(1, MAX_HORIZON, HORIZON_WHY)] = 400
    old_dynamics: Bool = False
    record: Bool = False
    development: Bool = False
    """Tuning data, not a result: only learned modules' val kitchens, every record stamped."""
    output: Name | None = None
    ray: RaySchema | None = None
    report: ReportSchema | None = None


# ----------------------------------------------------------------------------- parsing
def load_config(path: str | Path, kitchen_seeds: Sequence[int] | None = None) -> SweepConfig:
    """Read and validate a sweep YAML file (``kitchen_seeds``: other seeds for its generated
    kitchens, :func:`~overcooked_pz.harness.fresh.with_kitchen_seeds`)."""
    path = Path(path)
    data = read_yaml(path)
    if kitchen_seeds:
        data = with_kitchen_seeds(data, kitchen_seeds)
    try:
        return parse_config(data, default_name=path.stem, config_file=path)
    except UserError as exc:
        raise UserError(f"{path}: {exc}") from None


def parse_config(data: Any, default_name: str = "sweep", config_file: str | Path | None = None) -> SweepConfig:
    """Validate plain data (a parsed YAML document) into a :class:`SweepConfig`; layout files
    are looked for beside ``config_file`` first (:mod:`overcooked_pz.paths`)."""
    raw = validate(SweepSchema, expand_populations(data))  # {population: NAME} -> one team a member
    name = raw.name or default_name
    teams = parse_teams(raw.teams)
    output = raw.output or f"runs/{name}/results.jsonl"
    named, generate = _split_generate(raw.layouts)
    layouts = parse_layouts(named, config_file) if named is not None else ()
    kitchens = generate_kitchens(generate, output, teams) if generate is not None else ()
    layouts += tuple(k.path for k in kitchens)
    if raw.development:
        check_development(teams, layouts)  # val kitchens only; records stamped, reports say so
    else:
        check_held_out(teams, layouts)
    _check_old_dynamics(layouts, raw.old_dynamics)
    return SweepConfig(
        name=name,
        teams=teams,
        layouts=layouts,
        seeds=parse_seeds(raw.seeds),
        clocks=parse_clocks(raw.clocks),
        horizon=raw.horizon,
        old_dynamics=raw.old_dynamics,
        record=raw.record,
        development=raw.development,
        output=output,
        ray_address=raw.ray.address if raw.ray else None,
        fluency={n: layout_fluency(n) for n in layouts},
        ceiling=parse_report(raw.report.ceiling if raw.report else None, teams),
        kitchens=kitchens,
        gain=parse_gain(raw.report.gain if raw.report else None, teams),
    )


def parse_gain(data: GainSchema | None, teams: Sequence[TeamSpec]) -> GainSettings | None:
    """``report: {gain: ...}`` -> settings, every team it names a team of the sweep; in a population
    sweep also a base team (``park+HL`` for ``park+HL@humanlike.slow``): the report then pools the members."""
    if data is None:
        return None
    rule = FluencyRule(**data.fluency_rule.model_dump()) if data.fluency_rule else FluencyRule()
    settings = GainSettings(rule, dict(data.ablations or {}))
    names = [t.name for t in teams]
    check_settings(settings, list(dict.fromkeys([*names, *base_teams(names).values()])), "report.gain")
    return settings


def _split_generate(data: Any) -> tuple[Any, Any]:
    """``layouts`` as (the named part or ``None``, the ``generate`` groups or ``None``)."""
    if not isinstance(data, Mapping) or "generate" not in data:
        return data, None
    rest = {k: v for k, v in data.items() if k != "generate"}
    return rest or None, data["generate"]


def parse_report(ceiling: str | None, teams: Sequence[TeamSpec]) -> str | None:
    """``report: {ceiling: TEAM}``: the ceiling must be a team of the sweep."""
    names = [t.name for t in teams]
    if ceiling is not None and ceiling not in names:
        raise UserError(f"report.ceiling: {ceiling!r} is not a team of this sweep (teams: {', '.join(names)})")
    return ceiling


def _list(value: Any, where: str) -> list[Any]:
    if not isinstance(value, Sequence) or isinstance(value, str) or not value:
        raise UserError(f"{where}: expected a non-empty list, got {value!r}")
    return list(value)


def parse_partner(data: Any, where: str, known: Sequence[str]) -> PartnerSpec:
    """One partner (``greedy`` or ``{name, params, deliberate}``): policy and parameters checked."""
    spec = data if isinstance(data, PartnerSchema) else validate(PartnerSchema, data, at=where)
    name, params = spec.name, dict(spec.params or {})
    if ":" in name:
        check_parameters(import_policy_class(name, f"{where}.name"), params, f"{where}.params")
    else:
        if name not in known:
            POLICIES.load(name, f"{where}.name")  # raises: unknown (did you mean ...?) or nothing installed
        _check_params(name, params, f"{where}.params")
    deliberate = spec.deliberate
    return PartnerSpec(
        name, params, None if deliberate is None else parse_deliberate(deliberate.model_dump(), f"{where}.deliberate")
    )


def parse_deliberate(data: Any, where: str) -> dict[str, str] | None:
    """``true`` | ``{while_thinking: stay|continue, module: NAME}`` -> settings, ``None`` if off."""
    if data is None or data is False:
        return None
    if data is True:
        data = {}
    if not isinstance(data, Mapping):
        raise UserError(f"{where}: expected true or {{while_thinking: stay, module: decide}}, got {data!r}")
    extra = sorted(set(data) - {"while_thinking", "module"})
    if extra:
        raise UserError(f"{where}.{extra[0]}: unknown field (known: while_thinking, module)")
    out = {
        "module": data.get("module", "decide"),
        "while_thinking": check_while_thinking(data.get("while_thinking", "stay"), f"{where}.while_thinking"),
    }
    if not isinstance(out["module"], str) or not out["module"]:
        raise UserError(f"{where}.module: expected a module name, got {out['module']!r}")
    return out


def parse_teams(data: Any) -> tuple[TeamSpec, ...]:
    """Teams (schemas, or plain data checked here): partners resolved, names unique."""
    known = known_policy_names()
    raw = data if all(isinstance(t, TeamSchema) for t in data) else validate(list[TeamSchema], data, at="teams")
    teams = []
    names: set[str] = set()
    for i, team in enumerate(raw):
        where = f"teams[{i}]"
        partners = tuple(parse_partner(p, f"{where}.partners[{k}]", known) for k, p in enumerate(team.partners))
        name = team.name or "+".join(p.name for p in partners)
        if name in names:
            raise UserError(f"{where}.name: duplicate team name {name!r}")
        names.add(name)
        teams.append(TeamSpec(name, partners))
    return tuple(teams)


def parse_layouts(data: Any, config_file: str | Path | None = None) -> tuple[str, ...]:
    """A list of names or files, ``{names: [...]}``, ``{fluency: "lo:hi"}`` (benchmark layouts),
    or both; a relative file is looked for beside ``config_file``, then in the working folder,
    then in the project root (:mod:`overcooked_pz.paths`)."""
    if isinstance(data, str):
        data = [data]
    if isinstance(data, Mapping):
        extra = sorted(set(data) - {"names", "fluency"})
        if extra or not data:
            raise UserError(
                f"layouts.{extra[0] if extra else ''}: expected a list of names, {{names: [...]}}, "
                "{fluency: 'lo:hi'} or {generate: [...]}"
            )
        names = (
            [
                _layout_name(n, f"layouts.names[{i}]", config_file)
                for i, n in enumerate(_list(data["names"], "layouts.names"))
            ]
            if "names" in data
            else []
        )
        if "fluency" in data:
            lo, hi = parse_fluency_range(data["fluency"], "layouts.fluency")
            picked = [
                n
                for n in benchmark_layout_names()
                if (f := layout_fluency(n)) is not None and lo - 1e-9 <= f <= hi + 1e-9
            ]
            if not picked:
                raise UserError(f"layouts.fluency: no shipped benchmark layout has fluency in {lo:g}:{hi:g}")
            names += [n for n in picked if n not in names]
        return tuple(names)
    names = [_layout_name(n, f"layouts[{i}]", config_file) for i, n in enumerate(_list(data, "layouts"))]
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise UserError(f"layouts: {dupes[0]!r} is listed twice")
    return tuple(names)


def _layout_name(value: Any, where: str, config_file: str | Path | None = None) -> str:
    """A shipped name as is; a file as written when found from the working folder (so the
    episodes' keys stay those of earlier runs), else the path where it was found."""
    if not isinstance(value, str) or not value:
        raise UserError(f"{where}: expected a layout name or path, got {value!r}")
    names = layout_names()
    if value not in names:
        found = find_input(value, config_file)
        if found is None and not Path(value).suffix:
            raise UserError(f"{where}: {unknown_layout_message(value, names)}")
        found = resolve_input(value, config_file, where)
        if not (Path(value).exists() and Path(value).resolve() == found.resolve()):
            value = str(found)
    try:
        layout = load_layout(value)
        initial_state(layout)  # a start_state the kitchen cannot hold fails here, not in the episode
    except LayoutError as exc:
        raise UserError(f"{where}: {exc}") from None
    if layout.num_players != 2:
        raise UserError(f"{where}: {value!r} has {layout.num_players} players; teams are pairs")
    return value


@cache
def layout_fluency(name: str) -> float | None:
    """Teaming fluency of a layout, or ``None`` if the analysis module is not available."""
    try:
        from overcooked_pz.analysis import teaming_fluency
    except ImportError:
        return None
    return round(float(teaming_fluency(load_layout(name)).fluency), 4)


def _check_old_dynamics(layouts: Sequence[str], old_dynamics: bool) -> None:
    if not old_dynamics:
        return
    for i, name in enumerate(layouts):
        bad = [str(r) for r in load_layout(name).orders if len(r.ingredients) != 3]
        if bad:
            raise UserError(f"layouts[{i}]: old_dynamics needs 3-ingredient orders; {name!r} has {bad}")


def parse_seeds(data: Any) -> tuple[int, ...]:
    """``[0, 1, 2]`` or ``{n: 3}`` (seeds 0..n-1) or ``{n: 3, start: 100}``.

    A bare integer is a count, as ``seeds: 3`` is everywhere else in the project (the strategy
    check, the chooser): ``seeds: 3`` is ``{n: 3}``; one seed numbered 3 is ``[3]``."""
    if isinstance(data, int) and not isinstance(data, bool):
        if not 1 <= data <= MAX_SEEDS:
            raise UserError(
                f"seeds: a bare integer counts seeds (seeds: 3 runs 0, 1, 2): expected 1 to {MAX_SEEDS}, got {data}"
            )
        data = {"n": data}
    if isinstance(data, Mapping):
        seed_range = validate(SeedRangeSchema, data, at="seeds")
        return tuple(range(seed_range.start, seed_range.start + seed_range.n))
    seeds = validate(SeedList, data, at="seeds")  # type: ignore[arg-type]
    if len(seeds) > MAX_SEEDS:
        raise UserError(f"seeds: at most {MAX_SEEDS} ({SEEDS_WHY}), got {len(seeds)}")
    if len(set(seeds)) != len(seeds):
        raise UserError(f"seeds: duplicate seeds in {seeds}")
    return tuple(seeds)


def parse_clocks(data: Any) -> tuple[ClockSpec, ...]:
    clocks = tuple(parse_clock(c, f"clocks[{i}]") for i, c in enumerate(_list(data, "clocks")))
    labels = [c.label for c in clocks]
    for i, label in enumerate(labels):
        if labels.index(label) != i:
            raise UserError(f"clocks[{i}]: same clock as clocks[{labels.index(label)}] ({label})")
        if clocks[i].mode == "wallclock":
            raise UserError(f"clocks[{i}].mode: 'wallclock' is for live play; sweeps use 'paused' or 'realtime'")
    return clocks
