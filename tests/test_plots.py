"""What the report plots must show: the radar's legend covers no axis label, its frequency axes
tell models apart, models on the oracle's line stay visible; teams with equal scores never hide
one another; score axes start at 0."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from overcooked_pz.adaptation.evaluate.report import frequency_radius, radar_plot
from overcooked_pz.harness.report import Cell, plot_score_against_fluency, plot_score_vs_fluency


@pytest.fixture
def kept(monkeypatch: pytest.MonkeyPatch) -> list[Any]:
    """Figures the plot functions would close, kept for inspection."""
    import matplotlib.pyplot as plt

    figures: list[Any] = []
    monkeypatch.setattr(plt, "close", figures.append)
    return figures


def part(sr: float, f: float) -> dict[str, float]:
    return {"SR": sr, "f": f, "L": 1 / f}


RESULTS = {
    "models": {
        "oracle": {"held_out": {"monitor": part(1.0, 9000), "subtask_adapter": part(1.0, 2500), "path_adapter": part(1.0, 400)}},
        "minilm": {"held_out": {"monitor": part(0.8, 60)}},
        "first-listed": {"held_out": {"subtask_adapter": part(0.4, 1e5), "path_adapter": part(1.0, 3e4)}},
        "served": {"held_out": {"monitor": part(0.7, 2), "subtask_adapter": part(0.8, 0.3), "path_adapter": part(0.6, 0.2)}},
    }
}


def test_the_radar_legend_covers_no_axis_label(tmp_path: Path, kept: list[Any]) -> None:
    radar_plot(RESULTS, tmp_path / "radar.png")
    fig = kept[0]
    fig.canvas.draw()
    ax = fig.axes[0]
    legend = ax.get_legend().get_window_extent()
    labels = [t for t in ax.get_xticklabels() if t.get_text()]
    assert len(labels) == 6
    assert [t.get_text().split("\n")[0] for t in labels if t.get_window_extent().overlaps(legend)] == []


def test_radar_frequencies_above_the_target_are_told_apart() -> None:
    radii = [frequency_radius(f, 7.0) for f in (0.7, 7.0, 70.0, 700.0, 7000.0, 7e6)]
    assert radii == pytest.approx([0.0, 0.25, 0.5, 0.75, 1.0, 1.0])


def test_a_model_on_the_oracles_line_stays_visible(tmp_path: Path, kept: list[Any]) -> None:
    radar_plot(RESULTS, tmp_path / "radar.png")
    ax = kept[0].axes[0]
    lines = {line.get_label(): line for line in ax.get_lines() if not line.get_label().startswith("_")}
    oracle = lines.pop("oracle (reference)")
    assert oracle.get_linestyle() == "--"
    assert all(oracle.get_zorder() > line.get_zorder() for line in lines.values())  # dashed on top: they show through
    assert len(ax.patches) == 3  # the three models filled, the oracle not


def cell(team: str, layout: str, fluency: float, mean: float) -> Cell:
    return Cell(team, "paused", layout, fluency, 3, mean, 1.0, 0, 0, 0, 0, 0, 0)


def test_equal_scores_against_fluency_are_side_by_side(tmp_path: Path, kept: list[Any]) -> None:
    layouts = [("a", 0.9), ("b", 0.6), ("c", 0.4), ("d", 0.2)]
    records = [
        {"team": team, "layout": n, "fluency": f, "seed": s, "clock": "paused", "score": 100.0 + s}
        for team in ("GA+GA", "slowGA+GA")
        for n, f in layouts
        for s in range(3)
    ]
    plot_score_against_fluency(records, tmp_path / "a.png")
    ax = kept[0].axes[0]
    xs = [sorted(line.get_xdata()) for line in ax.lines if line.get_marker() in ("o", "s")]
    assert len(xs) == 2
    ga, slow = xs
    assert [b - a for a, b in zip(ga, slow)] == pytest.approx([0.08 * 0.7 / 2] * 4)  # 8% of the range, shared by 2
    assert ax.get_ylim()[0] == 0.0


def test_a_one_layout_plot_starts_at_zero(tmp_path: Path, kept: list[Any]) -> None:
    plot_score_vs_fluency([cell("A", "a", 0.8, 150.0), cell("B", "a", 0.8, 160.0)], tmp_path / "s.png")
    assert kept[0].axes[0].get_ylim()[0] == 0.0
