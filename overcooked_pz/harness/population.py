"""Named partner populations: one sweep entry, many partners.

A team whose partner is ``{population: humanlike}`` expands, before the config is validated,
into one team per member, named ``BASE@POPULATION.MEMBER`` (``BASE`` is the team's name, or its
partners joined by ``+``)::

    teams:
      - name: GA
        partners: [greedy, {population: humanlike}]          # 7 teams: GA@humanlike.paced, ...
      - partners: [greedy, {population: humanlike, members: [slow, fast]}]

``overcooked-pz report`` then shows each member as a row and, per team and layout, the mean over
the members (:func:`population_table`). Members are partner specs by registry name, so this
module needs no policy code: the ``humanlike`` ones are :mod:`baselines.humanlike`, fitted to the
2019 train games.
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Mapping, Sequence
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.harness.intervals import bootstrap_interval
from overcooked_pz.tables import markdown_table

POPULATIONS: Mapping[str, Mapping[str, Mapping[str, Any]]] = {
    "humanlike": {
        "paced": {"name": "humanlike"},
        "slow": {"name": "humanlike", "params": {"tempo": 0.5}},
        "fast": {"name": "humanlike", "params": {"tempo": 2.0}},
        "noisy": {"name": "humanlike", "params": {"noise": 0.3}},
        "stubborn": {"name": "humanlike_instructable", "params": {"compliance": 0.0}},
        "compliant": {"name": "humanlike_instructable", "params": {"compliance": 1.0, "instruction_delay": 3}},
        "switching": {"name": "humanlike", "params": {"tempo": 0.5, "switch_at": 200, "then": {"tempo": 2.0, "prefer": "random"}}},
    },
    "scripted": {
        "greedy": {"name": "greedy"},
        "noisy": {"name": "greedy", "params": {"noise": 0.2}},
        "instructable": {"name": "instructable"},
        "half_compliant": {"name": "instructable", "params": {"compliance": 0.5, "reaction_delay": 3}},
    },
    "switching": {
        "greedy_then_idle": {"name": "switching", "params": {"before": "greedy", "after": "stay", "at": 200}},
        "idle_then_greedy": {"name": "switching", "params": {"before": "stay", "after": "greedy", "at": 200}},
        "listening_then_stubborn": {
            "name": "switching",
            "params": {"before": "instructable", "after": {"name": "instructable", "params": {"compliance": 0.0}},
                       "at": 200},
        },
        "slow_then_fast": {"name": "humanlike", "params": {"tempo": 0.5, "switch_at": 200,
                                                           "then": {"tempo": 2.0, "prefer": "random"}}},
    },
}
"""Population name -> member name -> partner spec. ``humanlike``: the human-paced greedy at its
fitted pace, at half and double tempo, noisy, ignoring or following instructions, and one that
turns from slow to fast (and random among equal subtasks) at tick 200. ``scripted``: the greedy
agents the benchmark used so far. ``switching``: partners that change behaviour at tick 200
(:mod:`baselines.switching`): greedy work that stops, idling that turns into greedy work, a
listener that stops following instructions, and the humanlike switcher; there no whole-game
strategy picked at the first tick is right for both halves."""
SEPARATOR = "@"
_NAME = re.compile(r"^(?P<base>.+)@(?P<population>[A-Za-z0-9_-]+)\.(?P<member>[A-Za-z0-9_-]+)$")


def member_team_name(base: str, population: str, member: str) -> str:
    return f"{base}{SEPARATOR}{population}.{member}"


def population_of(team: str) -> tuple[str, str, str] | None:
    """``(base, population, member)`` of an expanded team's name, None for any other team."""
    m = _NAME.match(team)
    if m is None or m["population"] not in POPULATIONS or m["member"] not in POPULATIONS[m["population"]]:
        return None
    return m["base"], m["population"], m["member"]


def base_teams(teams: Sequence[str]) -> dict[str, str]:
    """Each expanded member team's base team (``park+HL@humanlike.slow`` -> ``park+HL``), which a
    config or ``--teams`` may name for all its members."""
    return {team: parsed[0] for team in teams if (parsed := population_of(team)) is not None}


def _members(entry: Mapping[str, Any], where: str) -> list[tuple[str, Mapping[str, Any]]]:
    extra = sorted(set(entry) - {"population", "members"})
    if extra:
        raise UserError(f"{where}.{extra[0]}: unknown field of a population entry (known: population, members)")
    name = entry["population"]
    if not isinstance(name, str) or name not in POPULATIONS:
        raise UserError(f"{where}.population: {name!r} is not a population (known: {', '.join(POPULATIONS)})")
    known = POPULATIONS[name]
    chosen = entry.get("members", list(known))
    if not isinstance(chosen, list) or not chosen:
        raise UserError(f"{where}.members: expected a non-empty list of member names, got {chosen!r}")
    for m in chosen:
        if m not in known:
            raise UserError(f"{where}.members: {m!r} is not a member of {name} (members: {', '.join(known)})")
    return [(m, known[m]) for m in dict.fromkeys(chosen)]


def _is_population(partner: Any) -> bool:
    return isinstance(partner, Mapping) and "population" in partner


def _partner_name(partner: Any) -> str:
    if isinstance(partner, Mapping):
        return str(partner.get("population") or partner.get("name"))
    return str(partner)


def expand_populations(data: Any) -> Any:
    """A sweep document with every population entry replaced by its members (one team each);
    anything else (including malformed teams, which the validator then names) passes through."""
    if not isinstance(data, Mapping) or not isinstance(data.get("teams"), list):
        return data
    teams: list[Any] = []
    for i, team in enumerate(data["teams"]):
        partners = team.get("partners") if isinstance(team, Mapping) else None
        slots = [k for k, p in enumerate(partners)] if isinstance(partners, list) else []
        slots = [k for k in slots if _is_population(partners[k])]  # type: ignore[index]
        if not slots:
            teams.append(team)
            continue
        where = f"teams[{i}].partners[{slots[0]}]"
        if len(slots) > 1:
            raise UserError(f"teams[{i}].partners: one population entry a team (got {len(slots)})")
        assert isinstance(partners, list)
        base = team.get("name") or "+".join(_partner_name(p) for p in partners)
        for member, spec in _members(partners[slots[0]], where):
            expanded = list(partners)
            expanded[slots[0]] = dict(spec)
            teams.append({**team, "name": member_team_name(str(base), partners[slots[0]]["population"], member),
                          "partners": expanded})
    return {**data, "teams": teams}


def population_table(records: Sequence[Mapping[str, Any]], seed: int = 0) -> str | None:
    """Per (team, population, layout, clock): each member's mean score and the mean over members
    with a bootstrap 95% interval over the members' means; None when no team came from a population."""
    by: dict[tuple[str, str, str, str], dict[str, list[float]]] = defaultdict(lambda: defaultdict(list))
    for rec in records:
        parsed = population_of(str(rec.get("team", "")))
        if parsed is None:
            continue
        base, population, member = parsed
        by[(base, population, str(rec["layout"]), str(rec.get("clock", "")))][member].append(float(rec["score"]))
    if not by:
        return None
    tables = []
    for population in dict.fromkeys(k[1] for k in by):
        members = [m for m in POPULATIONS[population] if any(m in v for k, v in by.items() if k[1] == population)]
        several_clocks = len({k[3] for k in by if k[1] == population}) > 1
        header = ["team", "layout", *(["clock"] if several_clocks else []), *members, "mean over members"]
        body = []
        for (base, pop, layout, clock), scores in by.items():
            if pop != population:
                continue
            means = {m: sum(v) / len(v) for m, v in scores.items()}
            cells = [f"{means[m]:.1f} ({len(scores[m])})" if m in means else "" for m in members]
            lo, hi = bootstrap_interval(list(means.values()), seed=seed)
            overall = sum(means.values()) / len(means)
            body.append([base, layout, *([clock] if several_clocks else []), *cells,
                         f"{overall:.1f} [{lo:.1f}, {hi:.1f}] ({len(means)})"])
        numeric = [False] * (2 + several_clocks) + [True] * (len(members) + 1)
        tables.append(
            f"Population {population}: mean score per member (episodes), and the mean over members "
            f"[95% bootstrap interval over the members' means] (members).\n\n{markdown_table(header, body, numeric)}"
        )
    return "\n\n".join(tables)


POOLED_SEED = 10_000
"""A pooled record's seed is ``member index * POOLED_SEED + seed``: one episode key per member and seed."""


def pooled_records(records: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """The records with every population member's team renamed to its base team, and its seed made
    one per member and seed (:data:`POOLED_SEED`), so per-kitchen means pool the members and an
    interval over kitchens stays one over kitchens (the members of a kitchen are not independent).
    Records of other teams pass unchanged."""
    out = []
    for rec in records:
        parsed = population_of(str(rec.get("team", "")))
        if parsed is None:
            out.append(dict(rec))
            continue
        base, population, member = parsed
        index = list(POPULATIONS[population]).index(member)
        out.append({**rec, "team": base, "seed": index * POOLED_SEED + int(rec["seed"])})
    return out


__all__ = ["POPULATIONS", "base_teams", "expand_populations", "pooled_records", "member_team_name", "population_of", "population_table"]
