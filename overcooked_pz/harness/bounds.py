"""Does a team bound others on every layout? The upper-bound check of a results file.

A bound ``TEAM>=RIVAL,RIVAL`` holds on a layout when TEAM's mean score is at least the best
rival's mean within 5% or 10 points (seed noise on a 400-tick game is about that). The default
bounds are those ``experiments/upper_bounds`` was built to check: MonTA-oracle with a greedy
partner bounds the trivial teams a greedy partner makes, and with the instructable partner also
the team whose robot stands still.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.harness.intervals import bootstrap_interval
from overcooked_pz.harness.report import layout_order, seed_scores, summarize_scores
from overcooked_pz.tables import markdown_table


@dataclass(frozen=True)
class Bound:
    """``team`` is to score at least the best of ``rivals`` on every layout."""

    team: str
    rivals: tuple[str, ...]

    def __str__(self) -> str:
        return f"{self.team}>={','.join(self.rivals)}"


UPPER_BOUNDS = (
    Bound("MonTA-oracle+GA", ("GA+GA", "stay+GA", "park+GA")),
    Bound("MonTA-oracle+IG", ("GA+GA", "stay+GA", "park+GA", "GA+stay")),
)
"""The bounds of ``experiments/upper_bounds`` (``--upper-bounds``)."""


def parse_bound(spec: str) -> Bound:
    """``TEAM>=RIVAL,RIVAL`` (the ``--bound`` option's form)."""
    team, sep, rest = spec.partition(">=")
    rivals = tuple(r.strip() for r in rest.split(",") if r.strip())
    if not sep or not team.strip() or not rivals:
        raise UserError(f"--bound: expected TEAM>=RIVAL[,RIVAL...], got {spec!r}")
    return Bound(team.strip(), rivals)


def holds(score: float, best: float) -> bool:
    """At least ``best`` within 5% or 10 points."""
    return score >= best - max(10.0, 0.05 * best)


def bound_report(
    records: Sequence[Mapping[str, Any]], bounds: Sequence[Bound], seed: int = 0, option: str = "--bound"
) -> str:
    """Per layout (and clock, when there are several), each named team's mean [95% bootstrap
    interval] (n seeds) and whether each bound holds; then, per bound, on how many layouts it
    holds, and on how many all of them hold."""
    teams = list(dict.fromkeys(str(r["team"]) for r in records))
    named = list(dict.fromkeys(t for b in bounds for t in (b.team, *b.rivals)))
    missing = [t for t in named if t not in teams]
    if missing:
        raise UserError(f"{option}: no team {missing[0]!r} in the results (teams: {', '.join(teams)})")
    cells = summarize_scores(records)
    scores = seed_scores(records)
    clocks = list(dict.fromkeys(c.clock for c in cells))
    layouts = layout_order(cells)
    head = ["layout", *(["clock"] if len(clocks) > 1 else [])]
    body, counts, every, total = [], dict.fromkeys(bounds, 0), 0, 0
    for layout in layouts:
        for clock in clocks:
            mean = {t: sum(xs.values()) / len(xs) for t in named if (xs := scores.get((t, clock, layout)))}
            if not mean:
                continue
            total += 1
            row = [layout, *([clock] if len(clocks) > 1 else [])]
            for team in named:
                xs = list(scores.get((team, clock, layout), {}).values())
                if not xs:
                    row.append("")
                    continue
                lo, hi = bootstrap_interval(xs, seed=seed)
                spread = "" if lo == hi else f" [{lo:.0f}, {hi:.0f}]"
                row.append(f"{mean[team]:.0f}{spread} ({len(xs)})")
            verdicts = []
            for bound in bounds:
                if bound.team in mean and all(r in mean for r in bound.rivals):
                    ok = holds(mean[bound.team], max(mean[r] for r in bound.rivals))
                    counts[bound] += ok
                    verdicts.append("yes" if ok else "no")
                else:
                    verdicts.append("-")
            every += verdicts == ["yes"] * len(bounds)
            body.append(row + verdicts)
    header = [*head, *named, *(f"bound {b.team}" for b in bounds)]
    table = markdown_table(header, body, [False] * len(head) + [True] * len(named) + [False] * len(bounds))
    unit = "layouts" if len(clocks) == 1 else "layout-clock cells"
    lines = [
        f"Upper-bound check: mean [95% bootstrap interval, seed {seed}] (n seeds); a bound holds where the team "
        "scores at least the best rival within 5% or 10 points.",
        "",
        table,
        "",
    ]
    lines += [f"{b.team} >= best of {', '.join(b.rivals)}: {k} of {total} {unit}" for b, k in counts.items()]
    if len(bounds) > 1:
        lines.append(f"all {len(bounds)} bounds hold on {every} of {total} {unit}")
    return "\n".join(lines)


__all__ = ["UPPER_BOUNDS", "Bound", "bound_report", "holds", "parse_bound"]
