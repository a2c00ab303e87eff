"""Summaries of a results file: the score table, a CSV, and plots.

The table has one row per team (and clock, when a sweep used several) and one column per layout,
layouts ordered by teaming fluency, most fluent first, each cell ``mean ± std (n)`` of the score.
"""

from __future__ import annotations

import csv
import math
from collections import defaultdict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.harness.counters import record_count
from overcooked_pz.harness.intervals import ALPHA, bootstrap_interval, compare
from overcooked_pz.harness.population import population_table
from overcooked_pz.tables import markdown_table


@dataclass(frozen=True)
class Cell:
    """The episodes of one team, clock and layout."""

    team: str
    clock: str
    layout: str
    fluency: float | None
    n: int
    mean: float
    std: float
    deliveries: float
    collisions: float
    blocked_steps: float
    stuck_steps: float
    adaptations: float
    instructions: float


def _mean(xs: Sequence[float]) -> float:
    return sum(xs) / len(xs) if xs else 0.0


def _median(xs: Sequence[float]) -> float:
    ordered = sorted(xs)
    mid = len(ordered) // 2
    return ordered[mid] if len(ordered) % 2 else (ordered[mid - 1] + ordered[mid]) / 2


def _std(xs: Sequence[float]) -> float:
    """Sample standard deviation (0 for a single episode)."""
    if len(xs) < 2:
        return 0.0
    m = _mean(xs)
    return math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))


def summarize_scores(records: Sequence[Mapping[str, Any]]) -> list[Cell]:
    """One :class:`Cell` per (team, clock, layout), teams and clocks in first-seen order."""
    groups: dict[tuple[str, str, str], list[Mapping[str, Any]]] = defaultdict(list)
    for rec in records:
        groups[(rec["team"], rec["clock"], rec["layout"])].append(rec)
    cells = []
    for (team, clock, layout), recs in groups.items():
        scores = [float(r["score"]) for r in recs]
        cells.append(
            Cell(
                team,
                clock,
                layout,
                recs[0].get("fluency"),
                len(recs),
                _mean(scores),
                _std(scores),
                *(
                    _mean([record_count(r, k) for r in recs])
                    for k in ("deliveries", "collisions", "blocked_steps", "stuck_steps", "adaptations", "instructions")
                ),
            )
        )
    return cells


def layout_display_name(value: str, recorded: str | None = None) -> str:
    """What a layout is called in tables and plots: its ``name`` (recorded by the sweep, else read
    from the file a config named), never a file path; a file that is gone shows its stem."""
    if recorded:
        return recorded
    path = Path(value)
    if not path.suffix:
        return value  # a shipped layout's name
    from overcooked_pz.layout import LayoutError, load_layout

    try:
        return load_layout(value).name or path.stem
    except (LayoutError, OSError):
        return path.stem


def named_layouts(records: Sequence[Mapping[str, Any]]) -> list[Mapping[str, Any]]:
    """The records with ``layout`` shown by name (:func:`layout_display_name`); two files of one
    name keep their paths, so their episodes never pool."""
    shown: dict[str, str] = {}
    for rec in records:
        if rec["layout"] not in shown:
            shown[rec["layout"]] = layout_display_name(rec["layout"], rec.get("layout_name"))
    clash = {name for name in shown.values() if list(shown.values()).count(name) > 1}
    rename = {v: n for v, n in shown.items() if n != v and n not in clash}
    return [{**rec, "layout": rename[rec["layout"]]} if rec["layout"] in rename else rec for rec in records]


def layout_order(cells: Sequence[Cell]) -> list[str]:
    """Layouts by fluency, descending; layouts without a fluency last, by name."""
    fluency: dict[str, float | None] = {}
    for c in cells:
        fluency.setdefault(c.layout, c.fluency)
    return sorted(fluency, key=lambda n: (fluency[n] is None, -(fluency[n] or 0.0), n))


def row_labels(cells: Sequence[Cell]) -> list[tuple[str, str]]:
    seen: dict[tuple[str, str], None] = {}
    for c in cells:
        seen.setdefault((c.team, c.clock), None)
    return list(seen)


def score_table(cells: Sequence[Cell]) -> str:
    """Score mean ± std (n) per team (and clock) and layout, as a Markdown table: one column per
    team, one row per layout (most fluent first) when there are more layouts than teams, else the
    transpose."""
    layouts = layout_order(cells)
    rows = row_labels(cells)
    several_clocks = len({c for _, c in rows}) > 1
    by_key = {(c.team, c.clock, c.layout): c for c in cells}
    fluency = {c.layout: c.fluency for c in cells}

    def layout_label(name: str) -> str:
        return f"{name} ({fluency[name]:.2f})" if fluency[name] is not None else name

    def team_label(team: str, clock: str) -> str:
        return f"{team} [{clock}]" if several_clocks else team

    def value(team: str, clock: str, layout: str) -> str:
        c = by_key.get((team, clock, layout))
        return "" if c is None else f"{c.mean:.1f} ± {c.std:.1f} ({c.n})"

    if len(layouts) > len(rows):
        header = ["layout (fluency)", *(team_label(t, c) for t, c in rows)]
        body = [[layout_label(n), *(value(t, c, n) for t, c in rows)] for n in layouts]
        numeric = [False] + [True] * len(rows)
    else:
        head = ["team", *(["clock"] if several_clocks else [])]
        header = head + [layout_label(n) for n in layouts]
        body = [[t, *([c] if several_clocks else []), *(value(t, c, n) for n in layouts)] for t, c in rows]
        numeric = [False] * len(head) + [True] * len(layouts)
    lines = [markdown_table(header, body, numeric)]
    corr = fluency_correlations(cells)
    if corr:
        lines.append("")
        lines += [f"Spearman correlation of mean score with fluency, {label}: {rho:+.2f}" for label, rho in corr]
    return "\n".join(lines)


def fluency_correlations(cells: Sequence[Cell]) -> list[tuple[str, float]]:
    """Per team (and clock) with at least 4 layouts of known fluency: Spearman's rho of mean score
    against fluency (does the team suffer as the kitchen gets tighter?)."""
    out = []
    for team, clock in row_labels(cells):
        pairs = [(c.fluency, c.mean) for c in cells if c.team == team and c.clock == clock and c.fluency is not None]
        if len(pairs) >= 4:
            rho = _spearman([p[0] for p in pairs], [p[1] for p in pairs])
            if rho is not None:
                out.append((f"{team} [{clock}]", rho))
    return out


def _ranks(xs: Sequence[float]) -> list[float]:
    order = sorted(range(len(xs)), key=lambda i: xs[i])
    ranks = [0.0] * len(xs)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and xs[order[j + 1]] == xs[order[i]]:
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return ranks


def _spearman(xs: Sequence[float], ys: Sequence[float]) -> float | None:
    rx, ry = _ranks(xs), _ranks(ys)
    mx, my = _mean(rx), _mean(ry)
    sx = sum((a - mx) ** 2 for a in rx) ** 0.5
    sy = sum((b - my) ** 2 for b in ry) ** 0.5
    if sx == 0 or sy == 0:
        return None
    return sum((a - mx) * (b - my) for a, b in zip(rx, ry)) / (sx * sy)


def seed_scores(records: Sequence[Mapping[str, Any]]) -> dict[tuple[str, str, str], dict[int, float]]:
    """Score by seed per (team, clock, layout): what the intervals and tests resample."""
    out: dict[tuple[str, str, str], dict[int, float]] = defaultdict(dict)
    for rec in records:
        out[(rec["team"], rec["clock"], rec["layout"])][int(rec["seed"])] = float(rec["score"])
    return dict(out)


def default_baseline(cells: Sequence[Cell]) -> str:
    """``GA+GA`` when the sweep has it (the paper's baseline), else the first team."""
    teams = [t for t, _ in row_labels(cells)]
    return "GA+GA" if "GA+GA" in teams else teams[0]


def interval_table(records: Sequence[Mapping[str, Any]], baseline: str | None = None, seed: int = 0) -> str:
    """Mean score, seeded 95% bootstrap interval and n per team (and clock) and layout, one row per
    team; ▲/▼ where a team differs from ``baseline`` on that layout and clock by a two-sided
    permutation test at p < 0.05 (paired by seed)."""
    cells = summarize_scores(records)
    baseline = baseline or default_baseline(cells)
    rows = row_labels(cells)
    if baseline not in {t for t, _ in rows}:
        raise UserError(f"--baseline: no team {baseline!r} in the results (teams: {', '.join(dict.fromkeys(t for t, _ in rows))})")
    scores = seed_scores(records)
    layouts = layout_order(cells)
    several_clocks = len({c for _, c in rows}) > 1

    def value(team: str, clock: str, layout: str) -> str:
        per_seed = scores.get((team, clock, layout))
        if not per_seed:
            return ""
        xs = list(per_seed.values())
        lo, hi = bootstrap_interval(xs, seed=seed)
        text = f"{sum(xs) / len(xs):.1f} [{lo:.1f}, {hi:.1f}] ({len(xs)})"
        base = scores.get((baseline, clock, layout))
        if team != baseline and base:
            text += compare(per_seed, base, seed=seed).mark
        return text

    fluency = {c.layout: c.fluency for c in cells}
    head = ["team", *(["clock"] if several_clocks else [])]
    header = head + [f"{n} ({fluency[n]:.2f})" if fluency[n] is not None else n for n in layouts]
    body = [[t, *([c] if several_clocks else []), *(value(t, c, n) for n in layouts)] for t, c in rows]
    caption = (
        f"Mean score [95% bootstrap interval of the mean, seed {seed}] (n seeds); ▲/▼: above/below {baseline} "
        f"on that layout and clock, two-sided paired permutation test p < {ALPHA:g}."
    )
    return f"{caption}\n\n{markdown_table(header, body, [False] * len(head) + [True] * len(layouts))}"


def write_csv(cells: Sequence[Cell], path: Path) -> Path:
    fields = list(Cell.__dataclass_fields__)
    order = {n: i for i, n in enumerate(layout_order(cells))}
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(fields)
        for c in sorted(cells, key=lambda c: (c.team, c.clock, order[c.layout])):
            writer.writerow([round(v, 4) if isinstance(v, float) else v for v in (getattr(c, k) for k in fields)])
    return path


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


MARKERS = ("o", "s", "^", "D", "v", "P", "X", "<", ">", "*")
"""One marker shape per team, so series that coincide stay told apart by shape as well as by offset."""


def score_points(cells: Sequence[Cell]) -> dict[tuple[str, str], list[tuple[float, Cell]]]:
    """Where each (clock, team)'s cells go on the score plot: layout ``k`` (by falling fluency) owns
    the slot ``k - 0.35 .. k + 0.35`` and each team its own offset in it, so no two teams share a
    point even with equal scores."""
    plotted = [c for c in cells if c.fluency is not None]
    teams = list(dict.fromkeys(c.team for c in plotted))
    slot = {name: i for i, name in enumerate(layout_order(plotted))}
    width = 0.7 / max(len(teams), 1)
    offset = {t: (i - (len(teams) - 1) / 2) * width for i, t in enumerate(teams)}
    points: dict[tuple[str, str], list[tuple[float, Cell]]] = {}
    for c in plotted:
        points.setdefault((c.clock, c.team), []).append((slot[c.layout] + offset[c.team], c))
    return points


def plot_score_vs_fluency(cells: Sequence[Cell], path: Path) -> Path | None:
    """Mean score (± std) per layout, layouts left to right by falling teaming fluency: a panel per
    clock, one marker shape and colour per team, teams side by side within a layout's slot (never
    drawn on top of each other) and no lines, since neighbouring layouts are unrelated kitchens."""
    points = score_points(cells)
    if not points:
        return None
    plt = _pyplot()
    plotted = [c for c in cells if c.fluency is not None]
    clocks = list(dict.fromkeys(c.clock for c in plotted))
    teams = list(dict.fromkeys(c.team for c in plotted))
    layouts = layout_order(plotted)
    fluency = {c.layout: c.fluency for c in plotted}
    panel_w = max(5.5, 0.9 + 0.75 * len(layouts) * max(1.0, len(teams) / 4))
    fig, axes = plt.subplots(1, len(clocks), figsize=(panel_w * len(clocks), 4.6), sharey=True, squeeze=False)
    for ax, clock in zip(axes[0], clocks):
        for i, team in enumerate(teams):
            pts = points.get((clock, team), [])
            if pts:
                ax.errorbar(
                    [x for x, _ in pts],
                    [c.mean for _, c in pts],
                    yerr=[c.std for _, c in pts],
                    fmt=MARKERS[i % len(MARKERS)],
                    markersize=6,
                    capsize=3,
                    color=f"C{i % 10}",
                    label=team,
                )
        for boundary in range(1, len(layouts)):
            ax.axvline(boundary - 0.5, color="0.85", linewidth=0.8)
        ax.set_xticks(range(len(layouts)))
        ax.set_xticklabels(
            [f"{n}\n{fluency[n]:.2f}" for n in layouts], fontsize="small", rotation=30 if len(layouts) > 6 else 0
        )
        ax.set_xlim(-0.5, len(layouts) - 0.5)
        _from_zero(ax, [c.mean - c.std for c in plotted])
        ax.set_title(f"clock: {clock}", fontsize="medium")
        ax.set_xlabel("layout and teaming fluency (most fluent left)")
        ax.grid(alpha=0.3, axis="y")
    return _finish(fig, axes, "score (mean ± std over seeds)", "Score per layout, layouts by teaming fluency", 4, path)


def _from_zero(ax: Any, lows: Sequence[float]) -> None:
    """A score axis starts at 0 (at the lowest value when a score is negative): a bar of spread
    read against an axis cut at 80 exaggerates every difference."""
    ax.set_ylim(bottom=min(0.0, *lows) if lows else 0.0)
    ax.set_ylim(top=max(ax.get_ylim()[1], 1.0))


def dodge(teams: Sequence[str], span: float, share: float = 0.08) -> dict[str, float]:
    """Each team's x offset on a continuous axis: side by side within ``share`` of the axis
    ``span``, so two teams with equal scores (a paused clock makes slowGA+GA play GA+GA's games)
    never hide one another."""
    width = share * (span or 1.0) / max(len(teams), 1)
    return {t: (i - (len(teams) - 1) / 2) * width for i, t in enumerate(teams)}


def _finish(fig: Any, axes: Any, ylabel: str, title: str, per_row: int, path: Path) -> Path:
    """The shared end of the score plots: y label, one legend below the panels, save, close."""
    axes[0][0].set_ylabel(ylabel)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), per_row), fontsize="small", frameon=False)
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.08 + 0.04 * ((len(labels) - 1) // per_row), 1, 1))
    fig.savefig(path, dpi=110, bbox_inches="tight")  # a legend wider than the panels is not cut
    _pyplot().close(fig)
    return path


def plot_score_against_fluency(records: Sequence[Mapping[str, Any]], path: Path, seed: int = 0) -> Path | None:
    """Mean score against the layout's teaming fluency (x is the fluency itself, teams dodged
    side by side by at most 4% of its range: :func:`dodge`), a panel per clock, one marker per
    team and layout with its 95% bootstrap interval: does a team keep its score as the kitchen
    gets tighter? Written when at least 4 layouts have a fluency."""
    cells = [c for c in summarize_scores(records) if c.fluency is not None]
    if len({c.layout for c in cells}) < 4:
        return None
    scores = seed_scores(records)
    plt = _pyplot()
    clocks = list(dict.fromkeys(c.clock for c in cells))
    teams = list(dict.fromkeys(c.team for c in cells))
    fluencies = [c.fluency or 0.0 for c in cells]
    offset = dodge(teams, max(fluencies) - min(fluencies))
    lows: list[float] = []
    fig, axes = plt.subplots(1, len(clocks), figsize=(6.5 * len(clocks), 4.8), sharey=True, squeeze=False)
    for ax, clock in zip(axes[0], clocks):
        for i, team in enumerate(teams):
            mine = sorted((c for c in cells if c.team == team and c.clock == clock), key=lambda c: c.fluency or 0.0)
            if not mine:
                continue
            bounds = [bootstrap_interval(list(scores[(team, clock, c.layout)].values()), seed=seed) for c in mine]
            lows += [lo for lo, _ in bounds]
            ax.errorbar(
                [(c.fluency or 0.0) + offset[team] for c in mine],
                [c.mean for c in mine],
                yerr=[[c.mean - lo for c, (lo, _) in zip(mine, bounds)], [hi - c.mean for c, (_, hi) in zip(mine, bounds)]],
                fmt=MARKERS[i % len(MARKERS)],
                markersize=5,
                capsize=2,
                alpha=0.85,
                color=f"C{i % 10}",
                label=f"{team} ({len(mine)} layouts, n={min(c.n for c in mine)}-{max(c.n for c in mine)})",
            )
        ax.set_title(f"clock: {clock}", fontsize="medium")
        ax.set_xlabel("teaming fluency of the layout")
        ax.grid(alpha=0.3)
    for ax in axes[0]:
        _from_zero(ax, lows)
    return _finish(fig, axes, "score (mean, 95% bootstrap interval over seeds)", "Score against teaming fluency", 3, path)


def latency_samples(records: Sequence[Mapping[str, Any]]) -> dict[str, list[float]]:
    """Latencies by ``team / module [clock]`` (players' prefixes dropped), over every record."""
    out: dict[str, list[float]] = defaultdict(list)
    for rec in records:
        for key, xs in (rec.get("latency_samples") or {}).items():
            module = key.split(".", 1)[-1]
            out[f"{rec['team']} / {module} [{rec['clock']}]"].extend(float(x) for x in xs)
    return {k: v for k, v in out.items() if v}


def plot_latency_histograms(records: Sequence[Mapping[str, Any]], path: Path) -> Path | None:
    """One histogram per module of the seconds a decision took."""
    samples = latency_samples(records)
    if not samples:
        return None
    plt = _pyplot()
    n = len(samples)
    cols = min(3, n)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 3 * rows), squeeze=False)
    for ax, (name, xs) in zip(axes.flat, sorted(samples.items())):
        ax.hist(xs, bins=30, color="#4c72b0")
        ax.set_title(f"{name}\nn={len(xs)}, median {_median(xs):.3g} s", fontsize="small")
        ax.set_xlabel("seconds per decision")
        ax.set_ylabel("decisions")
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle("Decision latency per module (team / module [clock])")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def share_table(cells: Sequence[Cell], ceiling: str) -> str:
    """Every team's mean score as a percentage of the ``ceiling`` team's on the same layout (and
    clock), one row per layout, with each team's mean share over the layouts where the ceiling
    scores; ``-`` where the ceiling scores 0."""
    layouts = layout_order(cells)
    rows = row_labels(cells)
    if ceiling not in {t for t, _ in rows}:
        raise UserError(f"ceiling: no team named {ceiling!r} in the results (teams: {', '.join(t for t, _ in rows)})")
    several_clocks = len({c for _, c in rows}) > 1
    by_key = {(c.team, c.clock, c.layout): c for c in cells}
    shares: dict[tuple[str, str], list[float]] = defaultdict(list)

    def value(team: str, clock: str, layout: str) -> str:
        c, top = by_key.get((team, clock, layout)), by_key.get((ceiling, clock, layout))
        if c is None or top is None or top.mean <= 0:
            return "-"
        shares[(team, clock)].append(100 * c.mean / top.mean)
        return f"{100 * c.mean / top.mean:.0f}%"

    header = ["layout", *(f"{t} [{c}]" if several_clocks else t for t, c in rows)]
    body = [[n, *(value(t, c, n) for t, c in rows)] for n in layouts]
    body.append(["mean share", *(f"{_mean(shares[r]):.0f}%" if shares[r] else "-" for r in rows)])
    return markdown_table(header, body, [False] + [True] * len(rows))


def development_episodes(records: Sequence[Mapping[str, Any]]) -> int:
    """How many records a ``development: true`` sweep stamped (``settings.development``): tuning
    data, which a report must never present as a held-out result."""
    return sum(1 for r in records if isinstance(r.get("settings"), Mapping) and r["settings"].get("development") == "true")


def default_report_dir(results: str | Path) -> Path:
    """``runs/NAME/results.jsonl`` -> ``runs/NAME/report``; ``x/foo.jsonl`` -> ``x/foo_report``."""
    results = Path(results)
    return results.parent / "report" if results.stem == "results" else results.with_name(results.stem + "_report")


@dataclass(frozen=True)
class Report:
    """The table (a caption line saying what its numbers are, then Markdown) and the files written."""

    table: str
    files: tuple[Path, ...]


def write_report(
    records: Sequence[Mapping[str, Any]],
    out_dir: str | Path,
    title: str = "Results",
    baseline: str | None = None,
    seed: int = 0,
    ceiling: str | None = None,
    sections: Sequence[str] = (),
) -> Report:
    """report.md (the score table, then the bootstrap-interval table with significance marks
    against ``baseline``), summary.csv, score_vs_fluency.png, score_against_fluency.png (4+
    layouts) and latency_hist.png (when there are latencies); with ``ceiling`` (a team) also the
    "share of <ceiling>" table; ``sections`` (Markdown, e.g. :mod:`overcooked_pz.harness.comparisons`)
    follow the tables."""
    if not records:
        raise UserError("no records to report")
    records = named_layouts(records)
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"{out}: cannot create report folder: {exc.strerror or exc}") from None
    cells = summarize_scores(records)
    episodes = sum(c.n for c in cells)
    tuned = development_episodes(records)
    if tuned:
        title = f"DEVELOPMENT (not held out): {title}"
    caption = (
        f"{episodes} episode{'' if episodes == 1 else 's'}; each cell is the score's mean ± std (episodes) over seeds, "
        "layouts by teaming fluency (in brackets), most fluent first."
    )
    if tuned:
        caption = (
            f"DEVELOPMENT results, not held out: {tuned} of {episodes} episodes ran with development: true, on the "
            "val kitchens a learned module was tuned on. " + caption
        )
    table = f"{caption}\n\n{score_table(cells)}\n\n{interval_table(records, baseline, seed)}"
    populations = population_table(records, seed)
    if populations is not None:
        table += f"\n\n{populations}"
    if ceiling is not None:
        table += f"\n\nShare of {ceiling}: each team's mean score as a percentage of {ceiling}'s on the layout.\n\n"
        table += share_table(cells, ceiling)
    for section in sections:
        table += f"\n\n{section}"
    files = [out / "report.md", write_csv(cells, out / "summary.csv")]
    plots = [
        plot_score_vs_fluency(cells, out / "score_vs_fluency.png"),
        plot_score_against_fluency(records, out / "score_against_fluency.png", seed),
        plot_latency_histograms(records, out / "latency_hist.png"),
    ]
    files += [p for p in plots if p is not None]
    images = "".join(f"\n![{p.stem}]({p.name})\n" for p in files if p.suffix == ".png")
    files[0].write_text(f"# {title}\n\n{table}\n{images}")
    return Report(table, tuple(files))
