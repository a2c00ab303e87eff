"""Comparisons of teams that the score table does not show: a team's score as a share of a
reference team's (a ratio of means, with a paired bootstrap interval) and the difference of two
teams paired over layouts.

A share pairs by seed within a layout: both teams played the same seeds, which fix the partner's
randomness, so resampling seeds jointly cancels the variance the teams share. The comparison over
layouts pairs by layout: each team's mean over its own seeds on a layout, then the layouts are
resampled (the question is how the teams differ across kitchens, so the kitchen is the unit).
Every interval is seeded (:mod:`overcooked_pz.harness.intervals`), so a report written twice from
the same results is the same.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.harness.intervals import bootstrap_interval, ratio_interval
from overcooked_pz.harness.report import layout_order, row_labels, seed_scores, summarize_scores
from overcooked_pz.tables import markdown_table


def _check_team(name: str, records: Sequence[Mapping[str, Any]], option: str) -> None:
    teams = list(dict.fromkeys(str(r["team"]) for r in records))
    if name not in teams:
        raise UserError(f"{option}: no team {name!r} in the results (teams: {', '.join(teams)})")


def _percent(value: float, interval: tuple[float, float] | None, n: int) -> str:
    if interval is None:
        return "-"
    lo, hi = (100 * v for v in interval)
    if round(lo) == round(hi) == round(100 * value):
        return f"{100 * value:.0f}% ({n})"
    return f"{100 * value:.0f}% [{lo:.0f}, {hi:.0f}] ({n})"


@dataclass(frozen=True)
class Share:
    """One team's mean as a share of the reference's on the same seeds (and layouts)."""

    value: float
    interval: tuple[float, float] | None
    """95% paired bootstrap interval; ``None`` when the reference's mean is 0."""
    n: int
    """Seeds both played."""


def share(team: Mapping[int, float], reference: Mapping[int, float], seed: int = 0) -> Share | None:
    """``mean(team) / mean(reference)`` over the seeds both played; ``None`` when they share none."""
    seeds = sorted(set(team) & set(reference))
    if not seeds:
        return None
    a, b = [team[s] for s in seeds], [reference[s] for s in seeds]
    interval = ratio_interval(a, b, seed=seed)
    value = sum(a) / sum(b) if sum(b) else float("nan")
    return Share(value, interval, len(seeds))


def share_of_table(records: Sequence[Mapping[str, Any]], reference: str, seed: int = 0) -> str:
    """Every team's mean score as a share of ``reference``'s, same layout and clock (ratio of
    means, 95% paired bootstrap over the seeds both played, (n seeds)), and over all layouts: the
    ratio of the per-seed sums over the layouts the reference played, on the seeds both teams
    played on every one of them."""
    _check_team(reference, records, "--share-of")
    cells = summarize_scores(records)
    layouts = layout_order(cells)
    rows = [(t, c) for t, c in row_labels(cells) if t != reference]
    scores = seed_scores(records)
    several_clocks = len({c for _, c in row_labels(cells)}) > 1

    def cell(team: str, clock: str, layout: str) -> str:
        mine, ref = scores.get((team, clock, layout)), scores.get((reference, clock, layout))
        result = share(mine, ref, seed) if mine and ref else None
        return "-" if result is None else _percent(result.value, result.interval, result.n)

    def overall(team: str, clock: str) -> str:
        played = [n for n in layouts if (reference, clock, n) in scores]
        if not played or any((team, clock, n) not in scores for n in played):
            return "-"
        common = set.intersection(*(set(scores[(t, clock, n)]) for n in played for t in (team, reference)))
        if not common:
            return "-"
        mine = {s: sum(scores[(team, clock, n)][s] for n in played) for s in common}
        ref = {s: sum(scores[(reference, clock, n)][s] for n in played) for s in common}
        result = share(mine, ref, seed)
        return "-" if result is None else _percent(result.value, result.interval, result.n)

    head = ["team", *(["clock"] if several_clocks else [])]
    header = [*head, *layouts, "all layouts"]
    body = [[t, *([c] if several_clocks else []), *(cell(t, c, n) for n in layouts), overall(t, c)] for t, c in rows]
    caption = (
        f"Share of {reference}'s score, same layout and clock: ratio of means [95% paired bootstrap over the "
        f"seeds both played, seed {seed}] (n seeds); 'all layouts' is the ratio of the scores summed over the "
        f"layouts {reference} played; '-' where {reference} scores 0 or a team is missing."
    )
    return f"{caption}\n\n{markdown_table(header, body, [False] * len(head) + [True] * (len(layouts) + 1))}"


@dataclass(frozen=True)
class PairedOverLayouts:
    """Two teams compared over the layouts both played, one clock."""

    clock: str
    layouts: tuple[str, ...]
    means: tuple[float, float]
    """Each team's mean over those layouts (of its per-layout mean over seeds)."""
    intervals: tuple[tuple[float, float], tuple[float, float]]
    """95% bootstrap intervals over layouts of those means."""
    difference: float
    difference_interval: tuple[float, float]
    ratio: float | None
    ratio_interval: tuple[float, float] | None


def paired_over_layouts(
    records: Sequence[Mapping[str, Any]], team: str, other: str, seed: int = 0
) -> list[PairedOverLayouts]:
    """``team`` minus ``other`` per clock: the per-layout differences of mean score, resampled over
    the layouts both played (95% bootstrap), and the ratio of their means over layouts (paired)."""
    for name in (team, other):
        _check_team(name, records, "--paired-over-layouts")
    cells = {(c.team, c.clock, c.layout): c for c in summarize_scores(records)}
    order = layout_order(list(cells.values()))
    out = []
    for clock in dict.fromkeys(str(r["clock"]) for r in records):
        both = tuple(n for n in order if (team, clock, n) in cells and (other, clock, n) in cells)
        if not both:
            continue
        a = [cells[(team, clock, n)].mean for n in both]
        b = [cells[(other, clock, n)].mean for n in both]
        diffs = [x - y for x, y in zip(a, b)]
        out.append(
            PairedOverLayouts(
                clock,
                both,
                (sum(a) / len(a), sum(b) / len(b)),
                (bootstrap_interval(a, seed=seed), bootstrap_interval(b, seed=seed)),
                sum(diffs) / len(diffs),
                bootstrap_interval(diffs, seed=seed),
                sum(a) / sum(b) if sum(b) else None,
                ratio_interval(a, b, seed=seed),
            )
        )
    if not out:
        raise UserError(f"--paired-over-layouts: {team!r} and {other!r} share no layout and clock")
    return out


def paired_over_layouts_text(records: Sequence[Mapping[str, Any]], team: str, other: str, seed: int = 0) -> str:
    """The comparison as report lines, one per clock."""
    lines = [
        f"{team} minus {other}, paired over layouts (95% bootstrap over the layouts both played, seed {seed}; "
        "each layout's value is the team's mean over its seeds):"
    ]
    for p in paired_over_layouts(records, team, other, seed):
        (ma, mb), ((la, ha), (lb, hb)) = p.means, p.intervals
        lo, hi = p.difference_interval
        text = f"- {p.clock}, n={len(p.layouts)} layouts: {p.difference:+.1f} [{lo:+.1f}, {hi:+.1f}]"
        text += f"; {team} {ma:.1f} [{la:.1f}, {ha:.1f}], {other} {mb:.1f} [{lb:.1f}, {hb:.1f}]"
        if p.ratio is not None and p.ratio_interval is not None:
            text += f"; {team} is {100 * p.ratio:.0f}% [{100 * p.ratio_interval[0]:.0f}, "
            text += f"{100 * p.ratio_interval[1]:.0f}] of {other}"
        lines.append(text)
    return "\n".join(lines)


__all__ = ["PairedOverLayouts", "Share", "paired_over_layouts", "paired_over_layouts_text", "share", "share_of_table"]
