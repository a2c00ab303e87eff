"""The likeness table (Markdown and CSV) and its plot, from :class:`~overcooked_pz.likeness.LikenessRow`
rows: one table row per partner and layout, a cell ``mean [95% interval] (n)``."""

from __future__ import annotations

import csv
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.likeness import EPSILON, METRICS, SCORE_TICKS, Estimate, LikenessRow
from overcooked_pz.tables import markdown_table

HEADERS = {
    "ll": "log-lik./tick",
    "accuracy": "accuracy",
    "move_accuracy": "move acc.",
    "stay": "stay share",
    "noop_interact": "no-op interact",
    "blocked": "blocked moves",
    "score400": f"score/{SCORE_TICKS}",
}
PLOTTED = ("ll", "move_accuracy", "stay", "score400")


def _cell(estimate: Estimate | None, metric: str) -> str:
    if estimate is None:
        return ""
    return estimate.text(1 if metric == "score400" else 3)


def caption(epsilon: float = EPSILON) -> str:
    return (
        "Each cell: mean [95% bootstrap interval] (n); the unit is a game seat (a game for score). "
        f"log-lik.: mean ln p(person's action), deterministic policies smoothed with epsilon = {epsilon:g}; "
        "accuracy: probability of the person's action (move acc.: on ticks the person moved); stay share: "
        "probability of staying; no-op interact: share of interacts that change nothing; blocked moves: share "
        "of moves into the partner's cell; score: the policy with itself (a row 'a+b': that pair) from each "
        f"game's start, {SCORE_TICKS} ticks, 2019 rules ('people': their first {SCORE_TICKS} ticks). "
        "Split: the games scored (the human proxy is trained on test games, so it is scored on train games)."
    )


def markdown(rows: Sequence[LikenessRow], epsilon: float = EPSILON) -> str:
    """The table, grouped by layout in first-seen order."""
    header = ["layout", "partner", "split", *(HEADERS[m] for m in METRICS)]
    layouts = list(dict.fromkeys(r.layout for r in rows))
    body = []
    for layout in layouts:
        for r in rows:
            if r.layout == layout:
                label = r.label + (f" ({r.note})" if r.note else "")
                body.append([layout, label, r.split, *(_cell(r.metrics.get(m), m) for m in METRICS)])
    return f"{caption(epsilon)}\n\n{markdown_table(header, body, [False] * 3 + [True] * len(METRICS))}"


def write_csv(rows: Sequence[LikenessRow], path: Path) -> Path:
    """Long form: one line per (layout, partner, split, metric)."""
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["layout", "partner", "split", "metric", "mean", "lo", "hi", "n", "note"])
        for r in rows:
            for m in METRICS:
                e = r.metrics.get(m)
                if e is not None:
                    writer.writerow([r.layout, r.label, r.split, m, *(round(v, 5) for v in (e.mean, e.lo, e.hi)), e.n, r.note])
    return path


def to_json(rows: Sequence[LikenessRow]) -> list[dict[str, Any]]:
    return [
        {
            "layout": r.layout,
            "partner": r.label,
            "split": r.split,
            "ticks": r.ticks,
            "note": r.note,
            "metrics": {m: None if e is None else [e.mean, e.lo, e.hi, e.n] for m, e in r.metrics.items()},
        }
        for r in rows
    ]


def plot(rows: Sequence[LikenessRow], path: Path) -> Path | None:
    """Four panels (log-likelihood, move accuracy, stay share, score): x the layouts, a marker per
    partner with its 95% interval, partners side by side within a layout's slot."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    layouts = list(dict.fromkeys(r.layout for r in rows))
    labels = list(dict.fromkeys(f"{r.label} [{r.split}]" for r in rows))
    width = 0.8 / max(len(labels), 1)
    fig, axes = plt.subplots(2, 2, figsize=(12, 7.5), squeeze=False)
    for ax, metric in zip(axes.flat, PLOTTED):
        for i, label in enumerate(labels):
            xs, ys, err = [], [], [[], []]
            for r in rows:
                e = r.metrics.get(metric)
                if f"{r.label} [{r.split}]" != label or e is None:
                    continue
                xs.append(layouts.index(r.layout) + (i - (len(labels) - 1) / 2) * width)
                ys.append(e.mean)
                err[0].append(max(0.0, e.mean - e.lo))  # a rounding ulp below zero is no error bar
                err[1].append(max(0.0, e.hi - e.mean))
            if xs:
                ax.errorbar(xs, ys, yerr=err, fmt="os^Dv<>P*Xh"[i % 11], color=plt.get_cmap("tab20")(i % 20), markersize=4,
                            capsize=2, label=label)
        ax.set_xticks(range(len(layouts)))
        ax.set_xticklabels([n.replace("_", "\n", 1) for n in layouts], fontsize="small")
        ax.set_title(HEADERS[metric], fontsize="medium")
        ax.grid(alpha=0.3, axis="y")
        for b in range(1, len(layouts)):
            ax.axvline(b - 0.5, color="0.85", linewidth=0.8)
    legend: dict[str, Any] = {}
    for ax in axes.flat:  # the people have no likelihood: gather the legend from every panel
        for handle, name in zip(*ax.get_legend_handles_labels()):
            legend.setdefault(name, handle)
    names = [n for n in labels if n in legend]
    handles = [legend[n] for n in names]
    fig.legend(handles, names, loc="lower center", ncol=min(6, len(names)), fontsize="small", frameon=False)
    fig.suptitle("Human-likeness on held-out 2019 games (mean, 95% interval)")
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    try:
        fig.savefig(path, dpi=80)
    except OSError as exc:
        raise UserError(f"{path}: cannot write the plot: {exc.strerror or exc}") from None
    finally:
        plt.close(fig)
    return path


def rows_from_json(data: Sequence[dict[str, Any]]) -> list[LikenessRow]:
    """The rows :func:`to_json` wrote (to redraw a plot or a table without scoring again)."""
    return [
        LikenessRow(
            r["partner"], r["layout"], r["split"],
            {m: None if v is None else Estimate(float(v[0]), float(v[1]), float(v[2]), int(v[3]))
             for m, v in r["metrics"].items()},
            int(r.get("ticks", 0)), str(r.get("note", "")),
        )
        for r in data
    ]


def write_all(rows: Sequence[LikenessRow], out: Path, epsilon: float = EPSILON) -> list[Path]:
    """``likeness.md``, ``likeness.csv``, ``likeness.json`` and ``likeness.png`` in ``out``."""
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"{out}: cannot create the output folder: {exc.strerror or exc}") from None
    md = out / "likeness.md"
    md.write_text(markdown(rows, epsilon) + "\n")
    files = [md, write_csv(rows, out / "likeness.csv")]
    (out / "likeness.json").write_text(json.dumps(to_json(rows), indent=1) + "\n")
    files.append(out / "likeness.json")
    png = plot(rows, out / "likeness.png")
    if png is not None:
        files.append(png)
    return files


__all__ = ["caption", "markdown", "plot", "rows_from_json", "to_json", "write_all", "write_csv"]
