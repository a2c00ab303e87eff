"""Adaptation gain: does a learned or oracle team beat what needs no adaptation at all?

Beside every team that is not trivial (a trivial team's robot is a fixed script,
:data:`TRIVIAL_POLICIES`, beside any partner; by the sweep's ``ROBOT+PARTNER`` convention the
partner is the last player), the section shows

- the **fluency rule**, a policy that needs only the kitchen's teaming fluency, known before play:
  the ``below`` team (park+GA) where fluency < ``threshold`` (0.45), else the ``otherwise`` team
  (GA+GA); its score on a kitchen and seed is that team's episode there;
- the **best trivial team per kitchen in hindsight**: on each kitchen the trivial team with the
  highest mean score there (chosen after seeing the results, so an upper bound on picking one),
  among the trivial teams that played beside the same partner on the same episodes (a human proxy,
  each member of a pooled population); a team with no such trivial team (the joint planner plays
  both seats) is compared with the all-script teams;
- the team's **strategy-only ablation** when the config names one (``report: {gain: {ablations:
  {TEAM: ABLATION}}}``: the same whole-game pick with the monitor and adapters off), and the
  **adaptation gain**, team minus ablation;
- in how many episodes the **monitor** was called and the **adapters** adapted, from the
  episode records (a module whose spec is ``never`` makes no calls; calls a cache answered are not
  in the records' latency counts).

Every difference is paired: on each kitchen the mean over the seeds both teams played of the
per-seed differences, then a 95% bootstrap over kitchens (:func:`~overcooked_pz.harness.intervals.bootstrap_interval`,
seeded), so the interval is about new kitchens, not only new seeds.
"""

from __future__ import annotations

import json
from collections import defaultdict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.harness.counters import record_count
from overcooked_pz.harness.intervals import bootstrap_interval
from overcooked_pz.tables import markdown_table

TRIVIAL_POLICIES = ("greedy", "stay", "park")
"""Fixed scripts: a team of only these learns, plans and adapts nothing."""
MONITOR_MODULES = ("monitor",)
ADAPTER_MODULES = ("subtask_adapter", "path_adapter", "chooser", "mode_model")
"""Modules that decide an adaptation (the chooser is the counterfactual path's decider, the mode
model the mode switch's)."""
OFF = ("never", "off", "none")
"""A module spec that makes no calls."""

TIE = 1e-9
"""A kitchen's mean difference within this of 0 is a tie."""

Scores = dict[tuple[str, int], float]
"""Score by (kitchen, seed)."""


@dataclass(frozen=True)
class FluencyRule:
    """Park when the kitchen is cramped, else work: ``below`` if fluency < ``threshold``."""

    below: str = "park+GA"
    otherwise: str = "GA+GA"
    threshold: float = 0.45

    def __str__(self) -> str:
        return f"{self.below} if fluency < {self.threshold:g} else {self.otherwise}"


@dataclass(frozen=True)
class GainSettings:
    """What the section compares: the rule and each team's strategy-only ablation."""

    rule: FluencyRule = field(default_factory=FluencyRule)
    ablations: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class Paired:
    """A paired difference: mean over kitchens, its 95% bootstrap interval, kitchens and episodes."""

    difference: float
    interval: tuple[float, float]
    kitchens: int
    episodes: int
    below: int = 0
    """Kitchens whose mean difference is below 0 (the others are tied or above)."""
    above: int = 0

    def __str__(self) -> str:
        lo, hi = self.interval
        return f"{self.difference:+.1f} [{lo:+.1f}, {hi:+.1f}]"

    @property
    def tally(self) -> str:
        """Kitchens below / tied / above: where a mean difference comes from (a few large losses or
        many small ones)."""
        return f"{self.below} / {self.kitchens - self.below - self.above} / {self.above}"


@dataclass(frozen=True)
class Activity:
    """Episodes in which the monitor was called and the adapters adapted, with the totals."""

    episodes: int
    monitored: int
    monitor_calls: int
    adapted: int
    adapter_calls: int
    adaptations: int


def is_trivial(record: Mapping[str, Any]) -> bool:
    """Whether the record's robot is a fixed script: every player but the last (the partner), or
    every player of a one-player team."""
    players = record.get("partners") or [{}]
    return all(str(p.get("name")) in TRIVIAL_POLICIES for p in players[:-1] or players)


def is_all_script(record: Mapping[str, Any]) -> bool:
    """Whether every player of the record's team, the partner too, is a fixed script."""
    return all(str(p.get("name")) in TRIVIAL_POLICIES for p in record.get("partners") or [{}])


Partners = dict[tuple[str, int], str]
"""The partner (the last player's spec, as JSON) by (kitchen, seed)."""


def episode_partners(records: Sequence[Mapping[str, Any]]) -> dict[tuple[str, str], Partners]:
    """(team, clock) -> the partner it played beside, by (kitchen, seed)."""
    out: dict[tuple[str, str], Partners] = defaultdict(dict)
    for rec in records:
        last = (rec.get("partners") or [{}])[-1]
        out[(str(rec["team"]), str(rec["clock"]))][(str(rec["layout"]), int(rec["seed"]))] = json.dumps(last, sort_keys=True)
    return dict(out)


def beside_same_partner(team: Partners, trivial: Mapping[str, Partners]) -> list[str]:
    """The trivial teams that played beside the same partner as ``team`` on every one of its episodes."""
    return [name for name, theirs in trivial.items() if all(theirs.get(key) == p for key, p in team.items())]


def episode_scores(records: Sequence[Mapping[str, Any]]) -> dict[tuple[str, str], Scores]:
    """(team, clock) -> score by (kitchen, seed)."""
    out: dict[tuple[str, str], Scores] = defaultdict(dict)
    for rec in records:
        out[(str(rec["team"]), str(rec["clock"]))][(str(rec["layout"]), int(rec["seed"]))] = float(rec["score"])
    return dict(out)


def paired(a: Scores, b: Scores, seed: int = 0) -> Paired | None:
    """``a`` minus ``b`` on the (kitchen, seed) pairs both have: per-kitchen mean differences,
    bootstrapped over kitchens; ``None`` when they share no episode."""
    by_kitchen: dict[str, list[float]] = defaultdict(list)
    for key in sorted(set(a) & set(b)):
        by_kitchen[key[0]].append(a[key] - b[key])
    if not by_kitchen:
        return None
    means = [sum(d) / len(d) for d in by_kitchen.values()]
    episodes = sum(len(d) for d in by_kitchen.values())
    below, above = sum(m < -TIE for m in means), sum(m > TIE for m in means)
    return Paired(sum(means) / len(means), bootstrap_interval(means, seed=seed), len(means), episodes, below, above)


def rule_scores(scores: Mapping[tuple[str, str], Scores], rule: FluencyRule, clock: str, fluency: Mapping[str, float]) -> Scores:
    """The fluency rule's score by (kitchen, seed): the episode of the team it picks there."""
    below, otherwise = scores.get((rule.below, clock), {}), scores.get((rule.otherwise, clock), {})
    out: Scores = {}
    for kitchen, value in fluency.items():
        source = below if value < rule.threshold else otherwise
        out.update({key: s for key, s in source.items() if key[0] == kitchen})
    return out


def best_trivial(scores: Mapping[tuple[str, str], Scores], trivial: Sequence[str], clock: str) -> tuple[Scores, dict[str, str]]:
    """The best trivial team per kitchen in hindsight (highest mean there): its episodes, and its name by kitchen."""
    best: dict[str, tuple[float, str]] = {}
    for team in trivial:
        by_kitchen: dict[str, list[float]] = defaultdict(list)
        for (kitchen, _), s in scores.get((team, clock), {}).items():
            by_kitchen[kitchen].append(s)
        for kitchen, xs in by_kitchen.items():
            mean = sum(xs) / len(xs)
            if kitchen not in best or mean > best[kitchen][0]:
                best[kitchen] = (mean, team)
    out: Scores = {}
    for kitchen, (_, team) in best.items():
        out.update({key: s for key, s in scores[(team, clock)].items() if key[0] == kitchen})
    return out, {k: t for k, (_, t) in best.items()}


def _calls(record: Mapping[str, Any], modules: Sequence[str]) -> int:
    """Calls of these modules the record's latency counts hold, over players whose spec is not off."""
    total = 0
    for i, partner in enumerate(record.get("partners") or []):
        params = partner.get("params") or {}
        for module in modules:
            if str(params.get(module, "")).lower() in OFF:
                continue
            total += int((record.get("latency") or {}).get(f"p{i}.{module}", {}).get("n", 0))
    return total


def activity(records: Sequence[Mapping[str, Any]]) -> Activity:
    """How often the monitor and the adapters acted in these episodes."""
    monitor = [_calls(r, MONITOR_MODULES) for r in records]
    adapter = [_calls(r, ADAPTER_MODULES) for r in records]
    adaptations = [int(record_count(r, "adaptations")) for r in records]
    return Activity(
        len(records), sum(m > 0 for m in monitor), sum(monitor), sum(a > 0 for a in adaptations), sum(adapter), sum(adaptations)
    )


def _partner_groups(trivial: Mapping[str, Partners]) -> list[list[str]]:
    """The trivial teams grouped by the partner they played beside, episode by episode."""
    groups: dict[str, list[str]] = {}
    for name, theirs in trivial.items():
        groups.setdefault(json.dumps(sorted(theirs.items())), []).append(name)
    return list(groups.values())


def _mean_cell(scores: Scores, seed: int) -> str:
    if not scores:
        return "-"
    by_kitchen: dict[str, list[float]] = defaultdict(list)
    for (kitchen, _), s in scores.items():
        by_kitchen[kitchen].append(s)
    means = [sum(xs) / len(xs) for xs in by_kitchen.values()]
    lo, hi = bootstrap_interval(means, seed=seed)
    return f"{sum(means) / len(means):.1f} [{lo:.1f}, {hi:.1f}] ({len(means)} x {len(scores) // len(means)})"


def check_settings(settings: GainSettings, teams: Sequence[str], where: str) -> None:
    """Every team the settings name is a team of the sweep (one line otherwise)."""
    named = [("fluency_rule.below", settings.rule.below), ("fluency_rule.otherwise", settings.rule.otherwise)]
    named += [(f"ablations.{team}", team) for team in settings.ablations]
    named += [(f"ablations.{team}", ablation) for team, ablation in settings.ablations.items()]
    for at, name in named:
        if name not in teams:
            raise UserError(f"{where}.{at}: {name!r} is not a team of this sweep (teams: {', '.join(teams)})")


def gain_section(records: Sequence[Mapping[str, Any]], settings: GainSettings | None = None, seed: int = 0) -> str:
    """The adaptation-gain table (Markdown, with its caption): per clock the rule, the hindsight pick and
    each trivial team's score, then every other team with its differences and module activity."""
    settings = settings or GainSettings()
    if not records:
        raise UserError("no records to report")
    scores = episode_scores(records)
    teams = list(dict.fromkeys(str(r["team"]) for r in records))
    trivial = [t for t in teams if all(is_trivial(r) for r in records if r["team"] == t)]
    all_script = [t for t in trivial if all(is_all_script(r) for r in records if r["team"] == t)]
    partners = episode_partners(records)
    fluency = {str(r["layout"]): float(r["fluency"]) for r in records if r.get("fluency") is not None}
    rule_ok = all((t in teams) for t in (settings.rule.below, settings.rule.otherwise))
    clocks = list(dict.fromkeys(str(r["clock"]) for r in records))
    header = ["team", "clock", "score", "minus fluency rule", "minus best trivial",
              "kitchens below / tied / above best trivial", "ablation", "adaptation gain", "monitor called",
              "adapters adapted"]
    blank = [""] * (len(header) - 3)
    body: list[list[str]] = []
    for clock in clocks:
        rule = rule_scores(scores, settings.rule, clock, fluency) if rule_ok else {}
        mine_trivial = {t: partners.get((t, clock), {}) for t in trivial if (t, clock) in scores}
        body.append([f"fluency rule ({settings.rule})", clock, _mean_cell(rule, seed), *blank])
        for group in _partner_groups(mine_trivial):
            best, _ = best_trivial(scores, group, clock)
            label = "best trivial team per kitchen (hindsight)" + (f": {', '.join(group)}" if len(mine_trivial) > len(group) else "")
            body.append([label, clock, _mean_cell(best, seed), *blank])
        for team in teams:
            mine = scores.get((team, clock))
            if not mine:
                continue
            if team in trivial:  # context: what the rule and the hindsight pick choose from
                body.append([team, clock, _mean_cell(mine, seed), *blank])
                continue
            pool = beside_same_partner(partners.get((team, clock), {}), mine_trivial) or [t for t in all_script if t in mine_trivial]
            best, _ = best_trivial(scores, pool, clock)
            ablation = settings.ablations.get(team)
            gain = paired(mine, scores.get((ablation, clock), {}), seed) if ablation else None
            versus_best = paired(mine, best, seed)
            act = activity([r for r in records if r["team"] == team and r["clock"] == clock])
            body.append([
                team,
                clock,
                _mean_cell(mine, seed),
                str(paired(mine, rule, seed) or "-"),
                str(versus_best or "-"),
                "-" if versus_best is None else versus_best.tally,
                ablation or "-",
                "-" if gain is None else f"{gain} ({gain.kitchens} kitchens, {gain.episodes} pairs)",
                f"{act.monitored}/{act.episodes} ({act.monitor_calls} calls)",
                f"{act.adapted}/{act.episodes} ({act.adaptations} adaptations, {act.adapter_calls} calls)",
            ])
    caption = (
        "Adaptation gain. score: mean over kitchens [95% bootstrap over kitchens] (kitchens x seeds). "
        f"Fluency rule: a policy needing only the kitchen's fluency ({settings.rule}), scored on those teams' "
        "episodes" + ("" if rule_ok else " (not in this sweep: -)") + "; best trivial team: per kitchen, the "
        f"trivial team ({', '.join(trivial) or 'none here'}) with the highest mean there, picked in hindsight, among "
        "those that played beside the team's partner on its episodes (else the all-script teams). "
        "Differences are paired by kitchen and seed: per-kitchen mean of the per-seed differences, 95% bootstrap "
        f"over kitchens (seed {seed}); kitchens below / tied / above: of those kitchens, where the team's mean "
        "is below, equal to or above the best trivial team's. Adaptation gain: team minus its strategy-only ablation (same whole-game "
        "pick, monitor and adapters off). Monitor called / adapters adapted: episodes with at least one monitor "
        "call / one adaptation, of all the team's episodes (from the records' latency counts and adaptation "
        "counters; modules set to never and cache hits make no calls; the first-tick strategy pick is neither)."
    )
    return f"{caption}\n\n{markdown_table(header, body, [False, False] + [True] * (len(header) - 2))}"


__all__ = [
    "Activity",
    "FluencyRule",
    "GainSettings",
    "Paired",
    "TRIVIAL_POLICIES",
    "activity",
    "beside_same_partner",
    "best_trivial",
    "check_settings",
    "gain_section",
    "episode_partners",
    "is_all_script",
    "is_trivial",
    "paired",
    "rule_scores",
]
