"""Held-out evaluation kitchens: a sweep may not evaluate a learned module on a layout it learned from.

Anything learned writes one generic record beside its files, ``provenance.json``
(:data:`PROVENANCE`, :func:`write_provenance`): the layouts it was built on per split (``train``,
``val``, ...), and where known the games and frames it learned from. The check reads that file, so
it knows no trainer's file names: a partner's parameters name a learned folder (``adapter: DIR``,
or ``path: DIR`` of a ``kind: embedding`` or ``kind: learned`` module), and that folder's
``provenance.json`` says what it learned from.

Artifacts saved before provenance files existed stay readable: without ``provenance.json`` the
check falls back to the files their trainers wrote then (``train_layouts`` in an embedding
monitor's ``monitor.json``, ``data.layouts`` in a LoRA adapter's ``monta_adapter.json``,
``train_layouts`` and ``val_layouts`` in a learned chooser's ``chooser.json``); saving such an
artifact again writes its provenance file.

A monitor that is built on first use (``build: {n, seed, exclude_layouts, live}``) is checked
against the layouts its build will draw (the generator's seeded split, computed without drawing
frames) and, with ``live``, the harvested set's train and val layouts (its manifest).
The split is a config field: ``exclude_layouts`` in a monitor's ``build`` and in a training
config's ``data.generate``.

Behaviour-cloned people (the ``bc`` and ``human_proxy`` partners, a checkpoint whose
``meta.json`` has format ``overcooked_pz.bc``) are the exception by design: each is built for the
layout it learned, so a sweep may evaluate it there; what must stay held out are the human
*games* it learned from (``trained_on.games``: the train games for bc, the test games for the
proxy), checked by :func:`check_human_games_held_out` wherever models are scored on human games.

The check walks every partner's parameters (any nesting), so it knows modules by their shape,
not by the package that implements them: a mapping with ``adapter: DIR`` is a LoRA module, one
with ``kind: embedding`` an embedding monitor. Prompted models (``kind: llm``), oracles and plain
policies learn nothing and pass.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.plugins import effective_params

PROVENANCE = "provenance.json"
"""The one provenance file every learned artifact writes beside its own files."""
PROVENANCE_FORMAT = "overcooked_pz.provenance"
MAX_JSON_BYTES = 64 * 2**20
"""Largest metadata file read (a provenance file is a few KB; a chooser's JSON holds its weights)."""
LEGACY_ADAPTER_FILE = "monta_adapter.json"
LEGACY_MONITOR_FILE = "monitor.json"
LEGACY_CHOOSER_FILE = "chooser.json"
"""Files of artifacts saved before ``provenance.json``: read only when it is missing."""
LEARNING_SPLITS = ("train", "val")
"""Splits a module learns from (val picks the threshold or the best checkpoint)."""


class HeldOutError(UserError):
    """A sweep evaluates a learned module on a layout it was trained on."""


def _walk(value: Any, where: str) -> Iterator[tuple[str, Mapping[str, Any]]]:
    if isinstance(value, Mapping):
        yield where, value
        for key, item in value.items():
            yield from _walk(item, f"{where}.{key}")
    elif isinstance(value, Sequence) and not isinstance(value, str):
        for k, item in enumerate(value):
            yield from _walk(item, f"{where}[{k}]")


def _read_json(path: Path, where: str) -> dict[str, Any]:
    try:
        size = path.stat().st_size
        if size > MAX_JSON_BYTES:
            raise HeldOutError(f"{where}: {path} is {size} bytes, more than the {MAX_JSON_BYTES} a metadata file may be")
        data = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise HeldOutError(f"{where}: cannot read {path} ({exc})") from None
    if not isinstance(data, dict):
        raise HeldOutError(f"{where}: {path} is not a JSON object")
    return data


@dataclass(frozen=True)
class Provenance:
    """What a learned artifact was built from: ``layouts`` per split, and the ``games`` and
    ``frames`` (ids or set paths) where its trainer knows them."""

    layouts: Mapping[str, tuple[str, ...]]
    games: tuple[str, ...] = ()
    frames: tuple[str, ...] = ()

    def learned_layouts(self) -> tuple[str, ...]:
        """The layouts of the splits it learns from (:data:`LEARNING_SPLITS`), sorted."""
        return tuple(sorted({n for s in LEARNING_SPLITS for n in self.layouts.get(s, ())}))

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": PROVENANCE_FORMAT,
            "version": 1,
            "layouts": {split: list(names) for split, names in self.layouts.items()},
            "games": list(self.games),
            "frames": list(self.frames),
        }


def write_provenance(folder: str | Path, provenance: Provenance) -> Path:
    """Write ``folder/provenance.json`` (whole: a reader never sees half a file)."""
    path = Path(folder) / PROVENANCE
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.name + ".partial")
    partial.write_text(json.dumps(provenance.to_dict(), indent=1))
    partial.replace(path)
    return path


def _names(value: Any, where: str) -> tuple[str, ...]:
    if isinstance(value, str) or not isinstance(value, Sequence) or not all(isinstance(v, str) for v in value):
        raise HeldOutError(f"{where}: expected a list of names, got {value!r}")
    return tuple(value)


def read_provenance(folder: str | Path, where: str) -> Provenance | None:
    """``folder/provenance.json`` checked field by field, or None when the folder has none."""
    path = Path(folder) / PROVENANCE
    if not path.is_file():
        return None
    data = _read_json(path, where)
    if data.get("format") != PROVENANCE_FORMAT:
        raise HeldOutError(f"{where}: {path} field format: expected {PROVENANCE_FORMAT!r}, got {data.get('format')!r}")
    layouts = data.get("layouts")
    if not isinstance(layouts, Mapping):
        raise HeldOutError(f"{where}: {path} field layouts: expected a mapping split -> names, got {layouts!r}")
    return Provenance(
        {str(s): _kitchen_files(_names(v, f"{where}: {path} field layouts.{s}"), path.parent) for s, v in layouts.items()},
        _names(data.get("games", []), f"{where}: {path} field games"),
        _names(data.get("frames", []), f"{where}: {path} field frames"),
    )


def _kitchen_files(names: Sequence[str], folder: Path) -> tuple[str, ...]:
    """Layout files named relative to the provenance file (an artifact shipping the generated
    kitchens it learned from, ``kitchens/train_001.yaml``) as paths that load from anywhere;
    shipped names and other paths as they are."""
    out = []
    for name in names:
        local = folder / name
        relative = name.endswith((".yaml", ".yml")) and not Path(name).is_absolute()
        out.append(str(local) if relative and local.is_file() else name)
    return tuple(out)


def _adapter_layouts(folder: Path, where: str) -> tuple[str, ...]:
    meta = _read_json(folder / LEGACY_ADAPTER_FILE, where)
    by_split = (meta.get("data") or {}).get("layouts")
    if not isinstance(by_split, Mapping):
        raise HeldOutError(f"{where}: {folder} records no training layouts (data.layouts); retrain it")
    return tuple(sorted({n for s in LEARNING_SPLITS for n in by_split.get(s, ())}))


def _planned(build: Mapping[str, Any], where: str) -> tuple[str, ...]:
    from overcooked_pz.adaptation.sets.generate import GenerateConfig, planned_layouts

    names = {}
    for key in ("layouts", "exclude_layouts"):
        names[key] = build.get(key) or ()
        if isinstance(names[key], str) or not isinstance(names[key], Sequence):
            raise HeldOutError(f"{where}.build.{key}: expected a list of layout names, got {names[key]!r}")
    config = GenerateConfig(
        n=int(build.get("n", 420)),
        seed=int(build.get("seed", 0)),
        layouts=tuple(names["layouts"]),
        exclude_layouts=tuple(names["exclude_layouts"]),
    )
    splits = planned_layouts(config)
    learned = {n for s in LEARNING_SPLITS for n in splits.get(s, ())}
    live = build.get("live")
    if isinstance(live, str):
        learned |= _harvest_layouts(Path(live), f"{where}.build.live")
    return tuple(sorted(learned))


def _harvest_layouts(folder: Path, where: str) -> set[str]:
    """The learning splits' layouts of a harvested frame set (its manifest)."""
    by_split = _read_json(folder / "manifest.json", where).get("layouts")
    if not isinstance(by_split, Mapping):
        raise HeldOutError(f"{where}: {folder}/manifest.json records no layouts per split")
    return {n for s in LEARNING_SPLITS for n in by_split.get(s, ())}


def _embedding_layouts(spec: Mapping[str, Any], where: str) -> tuple[str, ...]:
    path, build = spec.get("path"), spec.get("build")
    saved = read_provenance(path, where) if isinstance(path, str) else None
    if saved is not None:
        return saved.learned_layouts()
    if isinstance(path, str) and (Path(path) / LEGACY_MONITOR_FILE).is_file():
        stored = _read_json(Path(path) / LEGACY_MONITOR_FILE, where).get("train_layouts")
        if stored is None:
            raise HeldOutError(
                f"{where}.path: {path} records no training layouts (built before they were recorded); delete it to rebuild"
            )
        return tuple(stored)
    if path is not None and build is None:
        return ()  # nothing saved there: the monitor's own loading refuses it with its own line
    return _planned(build if isinstance(build, Mapping) else {}, where)


PAPER_HELD_OUT = ("monta_07", "monta_19", "monta_27")
"""The kitchens ``experiments/paper_overall_heldout/config.yaml`` evaluates on: what a chooser build
excludes by default."""


def learning_layouts(layouts: Sequence[str] | None, exclude: Sequence[str], where: str) -> list[str]:
    """The layouts a module learns from: ``layouts`` (shipped names, layout files such as
    ``overcooked-pz layouts generate`` writes, or folders of them; default the 22 benchmark and 5
    classic kitchens) minus ``exclude``; an unknown name is refused, and so is a kitchen that is
    an excluded one."""
    from overcooked_pz.analysis import benchmark_layout_names
    from overcooked_pz.layout import layout_names
    from overcooked_pz.layout.files import CLASSIC_LAYOUTS

    known = set(layout_names())
    groups: dict[str, list[str]] = {}
    for key, group in (("layouts", layouts or ()), ("exclude", exclude)):
        if isinstance(group, str) or not isinstance(group, Sequence):
            raise UserError(f"{where}.{key}: expected a list of layout names, got {group!r}")
        groups[key] = [n for name in group for n in _layout_entry(name, known, f"{where}.{key}")]
    layouts, exclude = groups["layouts"] or None, groups["exclude"]
    names = list(layouts) if layouts else [*benchmark_layout_names(), *CLASSIC_LAYOUTS]
    picked = [n for n in names if n not in set(exclude)]
    kept = {_kitchen_key(n): n for n in exclude}
    for name in picked:
        twin = kept.get(_kitchen_key(name))
        if twin is not None:
            raise UserError(f"{where}.layouts: {name} is the same kitchen as the excluded {twin} (up to mirroring)")
    return picked


def _layout_entry(name: Any, known: set[str], where: str) -> list[str]:
    """One entry of a learning-layout list: a shipped name, a layout file, or a folder (each of
    its ``*.yaml`` files, sorted)."""
    if name in known or Path(name).is_file():
        return [name]
    if Path(name).is_dir():
        files = sorted(str(f) for f in Path(name).glob("*.yaml"))
        if not files:
            raise UserError(f"{where}: folder {name!r} holds no layout files (*.yaml)")
        return files
    raise UserError(f"{where}: unknown layout {name!r} (a shipped name, a layout file or a folder of them)")


def _kitchen_key(name: str) -> frozenset[tuple[str, ...]]:
    """:func:`kitchen_key` of a layout name or file."""
    from overcooked_pz.layout import load_layout

    return kitchen_key(load_layout(name).terrain)


def kitchen_key(terrain: Sequence[str]) -> frozenset[tuple[str, ...]]:
    """A kitchen's terrain up to left-right and up-down mirroring: two kitchens with the same key
    are twins (the same kitchen), so learning from one is learning from the other."""
    rows = tuple(terrain)
    flips = (rows, rows[::-1], tuple(r[::-1] for r in rows), tuple(r[::-1] for r in rows[::-1]))
    return frozenset(flips)


def _chooser_layouts(spec: Mapping[str, Any], where: str) -> tuple[str, ...]:
    """A learned chooser's train and val layouts: saved, or those its ``build`` will learn from
    (nothing saved and no build: its loading refuses it with its own line)."""
    folder = Path(spec["path"])
    saved = read_provenance(folder, where)
    if saved is not None:
        return saved.learned_layouts()
    if (folder / LEGACY_CHOOSER_FILE).is_file():
        meta = _read_json(folder / LEGACY_CHOOSER_FILE, where)
        return tuple(sorted({*meta.get("train_layouts", ()), *meta.get("val_layouts", ())}))
    build = spec.get("build")
    if not isinstance(build, Mapping):
        return ()
    return tuple(learning_layouts(build.get("layouts"), build.get("exclude", PAPER_HELD_OUT), f"{where}.build"))


BC_FORMAT = "overcooked_pz.bc"
"""The ``meta.json`` format of a behaviour-cloned model (:mod:`baselines.bc.model`)."""


def is_human_model(spec: Mapping[str, Any]) -> bool:
    """Whether ``spec`` names a behaviour-cloned model's checkpoint (``checkpoint: DIR`` with a
    ``meta.json`` of format ``overcooked_pz.bc``): learned on its own layout by design."""
    checkpoint = spec.get("checkpoint")
    if not isinstance(checkpoint, str) or not (Path(checkpoint) / "meta.json").is_file():
        return False
    try:
        return json.loads((Path(checkpoint) / "meta.json").read_text()).get("format") == BC_FORMAT
    except (OSError, ValueError, AttributeError):
        return False


def check_human_games_held_out(trained: Iterable[str], evaluated: Iterable[str], where: str) -> None:
    """Refuse (one line) scoring a model on human games it learned from: a bc model is scored on
    the test games, a human proxy on the train games, never the other way round."""
    overlap = sorted(set(trained) & set(evaluated))
    if overlap:
        raise HeldOutError(
            f"{where}: trained on {len(overlap)} of the human games this scores it on ({_some(overlap)}); "
            "score a bc model on the test games and a human proxy on the train games"
        )


def learned_layouts(params: Mapping[str, Any], where: str) -> list[tuple[str, tuple[str, ...]]]:
    """Every learned module inside a partner's ``params``: (its field, the layouts it learned from)."""
    return [(at, learned) for at, learned, _ in _learned_modules(params, where)]


def _learned_modules(params: Mapping[str, Any], where: str) -> list[tuple[str, tuple[str, ...], Provenance | None]]:
    """Every learned module inside ``params``: (its field, its learned layouts, its provenance
    file where it has one: the splits a development sweep reads)."""
    found: list[tuple[str, tuple[str, ...], Provenance | None]] = []
    for at, spec in _walk(params, where):
        if is_human_model(spec):  # built for its layout; its games are checked apart
            continue
        adapter = spec.get("adapter")
        saved = read_provenance(adapter, f"{at}.adapter") if isinstance(adapter, str) else None
        if saved is not None:
            found.append((f"{at}.adapter", saved.learned_layouts(), saved))
        elif isinstance(adapter, str) and (Path(adapter) / LEGACY_ADAPTER_FILE).is_file():
            found.append((f"{at}.adapter", _adapter_layouts(Path(adapter), f"{at}.adapter"), None))
        elif spec.get("kind") == "embedding" and "model" not in spec:  # a backend spec names a model
            path = spec.get("path")
            saved = read_provenance(path, at) if isinstance(path, str) else None
            found.append((at, _embedding_layouts(spec, at), saved))
        elif spec.get("kind") == "learned" and isinstance(spec.get("path"), str):
            found.append((f"{at}.path", _chooser_layouts(spec, f"{at}.path"), read_provenance(spec["path"], at)))
        elif spec.get("kind") == "modes" and isinstance(spec.get("path"), str):
            layouts = _saved_layouts(Path(spec["path"]), f"{at}.path")
            found.append((f"{at}.path", layouts, read_provenance(spec["path"], f"{at}.path")))
        elif isinstance(spec.get("path"), str) and (Path(spec["path"]) / PROVENANCE).is_file():
            saved = read_provenance(spec["path"], f"{at}.path")  # any other module saved as a folder
            found.append((f"{at}.path", saved.learned_layouts() if saved else (), saved))
    return found


def _saved_layouts(folder: Path, where: str) -> tuple[str, ...]:
    """A model folder's learned layouts from its provenance (kitchen files named relative to it
    resolve beside it: a mode model ships its training kitchens); none saved is refused."""
    saved = read_provenance(folder, where)
    if saved is None:
        raise HeldOutError(f"{where}: {folder} has no {PROVENANCE}, so nothing says what it learned from; retrain it")
    return saved.learned_layouts()


def _twins(learned: Sequence[str], evaluated: set[str]) -> list[str]:
    """Each evaluated layout that is the same kitchen (up to mirroring) as a learned one, named
    as ``LEARNED (the kitchen of EVALUATED)``."""
    keys = {}
    for name in learned:
        try:
            keys[_kitchen_key(name)] = name
        except UserError:  # not a shipped name: nothing to compare
            continue
    return sorted(f"{keys[key]} (the kitchen of {n})" for n in evaluated if (key := _kitchen_key(n)) in keys)


SHOWN = 4
"""Layouts a refusal names before it counts the rest (a sweep over a folder evaluates dozens)."""


def _some(names: Sequence[str]) -> str:
    """``a, b, c`` or, past :data:`SHOWN`, the first ones and how many more."""
    if len(names) <= SHOWN:
        return ", ".join(names)
    return f"{', '.join(names[: SHOWN - 1])} and {len(names) - SHOWN + 1} more"


def check_held_out(teams: Sequence[Any], layouts: Sequence[str]) -> None:
    """Refuse (one line) a sweep that evaluates a learned module on a layout it was trained on."""
    evaluated = set(layouts)
    for i, team in enumerate(teams):
        for k, partner in enumerate(team.partners):
            params = effective_params(partner.name, partner.params)
            for at, learned in learned_layouts(params, f"teams[{i}].partners[{k}].params"):
                overlap = sorted(evaluated & set(learned)) or _twins(learned, evaluated)
                if overlap:
                    raise HeldOutError(
                        f"{at}: trained on {_some(overlap)}, which this sweep evaluates "
                        f"(team {team.name!r}); build it with exclude_layouts: the evaluated layouts"
                        + (f" {sorted(evaluated)}" if len(evaluated) <= SHOWN else f" ({len(evaluated)} of them)")
                    )


DEVELOPMENT_SPLIT = "val"
"""The one split a development sweep may run on: what a module picked its threshold or
checkpoint on, never what it was fitted on (``train``) nor what it is tested on (any other split)."""


def check_development(teams: Sequence[Any], layouts: Sequence[str]) -> None:
    """Refuse (one line) a ``development: true`` sweep unless every layout is in the recorded
    :data:`DEVELOPMENT_SPLIT` of every learned module of the sweep, and in none of its other
    splits (train, test), up to mirroring. A design may be tuned there, never reported as held out;
    a module without a provenance file records no val split, so it is refused."""
    modules = [
        (team.name, at, saved)
        for i, team in enumerate(teams)
        for k, partner in enumerate(team.partners)
        for at, _, saved in _learned_modules(
            effective_params(partner.name, partner.params), f"teams[{i}].partners[{k}].params"
        )
    ]
    if not modules:
        raise HeldOutError("development: true: no learned module in this sweep has a val split to develop on")
    keys = {name: _kitchen_key(name) for name in layouts}
    for team, at, saved in modules:
        if saved is None:
            raise HeldOutError(f"development: true: {at} (team {team!r}) has no {PROVENANCE}, so no val split")
        splits = {split: _keys(names) for split, names in saved.layouts.items()}
        for name, key in keys.items():
            other = sorted(s for s, found in splits.items() if s != DEVELOPMENT_SPLIT and (name in found or key in found))
            if other:
                raise HeldOutError(
                    f"development: true: layout {name} is in the {other[0]} split of {at} (team {team!r}); "
                    f"development runs only on its {DEVELOPMENT_SPLIT} split"
                )
            val = splits.get(DEVELOPMENT_SPLIT, set())
            if name not in val and key not in val:
                raise HeldOutError(
                    f"development: true: layout {name} is not in the {DEVELOPMENT_SPLIT} split of {at} (team {team!r})"
                )


def _keys(names: Sequence[str]) -> set[Any]:
    """The names of a split and their kitchens (up to mirroring), for a twin-proof lookup."""
    out: set[Any] = set(names)
    for name in names:
        try:
            out.add(_kitchen_key(name))
        except UserError:  # a name that no longer loads: matched by name alone
            continue
    return out


__all__ = [
    "BC_FORMAT",
    "DEVELOPMENT_SPLIT",
    "PAPER_HELD_OUT",
    "PROVENANCE",
    "HeldOutError",
    "Provenance",
    "check_development",
    "check_held_out",
    "check_human_games_held_out",
    "is_human_model",
    "kitchen_key",
    "learned_layouts",
    "learning_layouts",
    "read_provenance",
    "write_provenance",
]
