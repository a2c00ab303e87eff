"""An episode's identity in a results file, shared by the runner (which writes records) and the
results file (which reads them back), so the storage never depends on the runner.

A key has two halves: the *identity* a person would call "the same episode" (team name, layout
name, seed, clock label) and a hash of every setting that changes its results, in four parts
(:data:`SETTINGS_PARTS`): the team's partners with their parameters, the layout's content, the
clock's full spec (latency and tick rate, not just its name), and the run settings (horizon,
dynamics). A finished record is reused only when both halves match; one whose identity matches
but whose settings do not is reported by name (see :func:`describe_changes`) and rerun.
"""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Iterable, Mapping
from typing import Any

from overcooked_pz.harness.config import canonical_json, stable_hash

SETTINGS_PARTS = ("team", "layout", "clock", "run")
"""What a record's ``settings`` hashes: partners and params, layout content, clock spec, horizon
and dynamics."""
_PART_NAMES = {"team": "team", "layout": "layout", "clock": "clock", "run": "horizon/dynamics of"}

Settings = tuple[tuple[str, str], ...]


def identity(team: str, layout: str, seed: int, clock: str) -> str:
    return json.dumps([team, layout, seed, clock])


def episode_key(team: str, layout: str, seed: int, clock: str, settings: Mapping[str, str]) -> str:
    return json.dumps([team, layout, seed, clock, stable_hash(dict(settings))])


def legacy_key(record: Mapping[str, Any]) -> str:
    """The key of a record without ``settings`` (record version 1, web exports)."""
    partners = canonical_json(record["partners"])
    fields = [record["config_hash"], record["team"], partners, record["layout"], record["seed"], record["clock"]]
    return json.dumps(fields)


def record_identity(record: Mapping[str, Any]) -> str:
    return identity(record["team"], record["layout"], record["seed"], record["clock"])


def record_key(record: Mapping[str, Any]) -> str:
    """The key of a finished record (equal to its spec's ``EpisodeSpec.key``)."""
    settings = record.get("settings")
    if isinstance(settings, Mapping):
        return episode_key(record["team"], record["layout"], record["seed"], record["clock"], settings)
    return legacy_key(record)


def changed_parts(old: Any, new: Mapping[str, str]) -> list[str]:
    """Which settings parts differ between a finished record's ``settings`` and a spec's."""
    if not isinstance(old, Mapping):
        return ["format"]
    return [part for part in SETTINGS_PARTS if old.get(part) != new.get(part)]


def describe_changes(changes: Iterable[tuple[str, str]], path: str) -> list[str]:
    """One line per (part, name) changed: ``N finished episodes were run with different settings
    for clock 'realtime'; rerunning them ...``."""
    out = []
    for (part, name), n in sorted(Counter(changes).items()):
        what = "an older record format without settings" if part == "format" else f"{_PART_NAMES[part]} {name!r}"
        out.append(
            f"{n} finished episode(s) were run with different settings for {what}: rerunning them"
            f" (the old records stay in {path} and are left out of the report)"
            if part != "format"
            else f"{n} finished episode(s) in {path} were recorded in {what}: rerunning them"
        )
    return out
