"""What ``evaluate-modules`` writes: the module tables (Markdown), the radar plot, the JSON.

Every cell says what it is: a rate as ``62.5% [40.6, 80.0] n=16`` (95% Wilson interval; SR_m's
is the mean of its per-class Wilson bounds), a latency as ``12.3 ms (81 Hz, meets
7 Hz)``, ``-`` where the model has no such module. The headline table holds the frames on
held-out layouts only; frames on the other (training) layouts get their own table below it.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from overcooked_pz import tables
from overcooked_pz.adaptation.evaluate.metrics import ADAPTER_HZ, CLASSES, MONITOR_HZ
from overcooked_pz.adaptation.labels.oracle import NO_ADAPTATION

ROLE_SHORT = (("monitor", "m"), ("subtask_adapter", "sa"), ("path_adapter", "pa"))
PART_TITLES = {
    "held_out": "held-out layouts (never used to build, calibrate or train anything)",
    "training_layouts": "frames on training layouts (shown apart; not the headline)",
    "live_held_out": "live frames (harvested from games) on held-out layouts",
    "live_training_layouts": "live frames (harvested from games) on training layouts",
    "human": "human frames (moments of the 2019 human-human games; never trained on)",
}


def headline(metrics: Mapping[str, Any]) -> dict[str, float | None]:
    """``SR_m, SR_sa, SR_pa, L_m, L_sa, L_pa, f_m, f_sa, f_pa`` of one model's summaries."""
    out: dict[str, float | None] = {}
    for key in ("SR", "L", "f"):
        for role, short in ROLE_SHORT:
            part = metrics.get(role)
            out[f"{key}_{short}"] = None if part is None else part.get(key)
    return out


def fmt_rate(part: Mapping[str, Any] | None, key: str = "SR") -> str:
    if part is None or part.get(key) is None:
        return "-" if part is None else f"- (n={part.get(f'{key}_n', 0)})"
    ci = part.get(f"{key}_ci")
    interval = "" if ci is None else f" [{100 * ci[0]:.1f}, {100 * ci[1]:.1f}]"
    return f"{100 * part[key]:.1f}%{interval} n={part[f'{key}_n']}"


def fmt_seconds(value: float | None) -> str:
    if value is None:
        return "-"
    if value < 1e-3:
        return f"{value * 1e6:.0f} µs"
    return f"{value * 1e3:.1f} ms" if value < 1 else f"{value:.2f} s"


def fmt_latency(part: Mapping[str, Any] | None, hz: float) -> str:
    if part is None or part.get("L") is None:
        return "-"
    f = part["f"]
    f_text = "inf" if f == math.inf else (f"{f:,.0f}" if f >= 100 else f"{f:.3g}")
    mark = "meets" if part["meets_hz"] else "below"
    return f"{fmt_seconds(part['L'])} ({f_text} Hz, {mark} {hz:g} Hz)"


def _regret(part: Mapping[str, Any] | None) -> str:
    if part is None:
        return "-"
    if part.get("regret") is None:
        return "- (no valid plan)"
    return f"{part['regret']:.2f} (n={part['regret_n']})"


def _pct(value: float | None) -> str:
    return "-" if value is None else f"{100 * value:.1f}%"


COLUMNS = (
    "model",
    "protocol",
    "SR_m",
    "SR_sa",
    "who_sa",
    "regret_sa",
    "SR_pa",
    "who_pa",
    "regret_pa",
    "L_m",
    "L_sa",
    "L_pa",
)


def _row(name: str, entry: Mapping[str, Any], part: str) -> list[str]:
    m = entry[part]
    mon, sa, pa = m.get("monitor"), m.get("subtask_adapter"), m.get("path_adapter")
    return [
        name,
        entry.get("protocol", "-"),
        fmt_rate(mon),
        fmt_rate(sa),
        fmt_rate(sa, "who"),
        _regret(sa),
        fmt_rate(pa),
        fmt_rate(pa, "who"),
        _regret(pa),
        fmt_latency(mon, MONITOR_HZ),
        fmt_latency(sa, ADAPTER_HZ),
        fmt_latency(pa, ADAPTER_HZ),
    ]


def _chance_row(results: Mapping[str, Any], part: str) -> list[str]:
    """What a uniformly random pick from the same lists scores (the first model that has each module)."""
    found: dict[str, Mapping[str, Any]] = {}
    for entry in results["models"].values():
        for role, _ in ROLE_SHORT:
            summary = entry[part].get(role)
            if summary is not None and summary.get("n") and role not in found:
                found[role] = summary
    mon, sa, pa = (found.get(r) for r, _ in ROLE_SHORT)
    get = lambda s, k: _pct(s.get(k)) if s else "-"  # noqa: E731
    return ["chance (uniform pick)", "-", get(mon, "chance"), get(sa, "chance"), get(sa, "chance_who"), "-"] + [
        get(pa, "chance"),
        get(pa, "chance_who"),
        "-",
        "-",
        "-",
        "-",
    ]


def _table(head: list[str] | tuple[str, ...], rows: list[list[str]]) -> list[str]:
    return tables.markdown_table(head, rows, numeric=[False] * len(head)).splitlines()


def markdown_table(results: Mapping[str, Any], part: str = "held_out") -> str:
    """One part's module table (one row per model, the chance row last) and the monitors'
    per-class recall, with a legend saying what every number is."""
    settings = results.get("settings", {})
    layouts = ", ".join(settings.get("held_out_layouts", [])) or "?"
    lines = [
        f"### Modules on {PART_TITLES.get(part, part)}",
        "",
        f"Held-out layouts: {layouts}. Rates: % [95% interval] n (Wilson; SR_m is balanced accuracy, "
        f"interval the mean of the per-class Wilson bounds). SR_sa/SR_pa succeed only with the oracle's side and a cost within "
        f"{settings.get('margin', 0):g} of its best (SR_pa also finishes the closed loop within the oracle's "
        f"makespan + {settings.get('step_slack', 2)} steps). who: the side that adapts is the oracle's. regret: "
        "mean cost above the oracle's best over valid plans (subtask: ticks to the next delivery; path: team "
        f"steps). L: mean measured wall time per call (targets {MONITOR_HZ:g} Hz monitor, {ADAPTER_HZ:g} Hz "
        "adapters). protocol: options = picks from the listed candidates, free text = writes the cell or "
        "subtask itself, planner = the oracle. chance: a uniformly random pick from the same lists.",
        "",
    ]
    rows = [_row(name, entry, part) for name, entry in results["models"].items()]
    lines += _table(COLUMNS, rows + [_chance_row(results, part)])
    recall_rows = []
    for name, entry in results["models"].items():
        mon = entry[part].get("monitor")
        if mon is not None:
            rec = mon["class_recall"]
            recall_rows.append(
                [
                    name,
                    *(fmt_rate({"r": rec[c]["rate"], "r_n": rec[c]["n"], "r_ci": rec[c]["ci"]}, "r") for c in CLASSES),
                ]
            )
    if recall_rows:
        lines += [
            "",
            "Monitor recall per true class (a constant monitor scores 100% on one class and 0% on the rest):",
            "",
        ]
        lines += _table(("model", *CLASSES), recall_rows)
    return "\n".join(lines) + "\n"


def report_markdown(results: Mapping[str, Any]) -> str:
    """The held-out headline first, the training-layout frames apart, then the live sets' two
    parts and the human frames (synthetic, live and human frames are never pooled)."""
    parts = [markdown_table(results, "held_out")]
    for part in ("training_layouts", "live_held_out", "live_training_layouts", "human"):
        if any(_has_frames(e.get(part) or {}) for e in results["models"].values()):
            parts.append(markdown_table(results, part))
    return "\n".join(parts)


def _has_frames(metrics: Mapping[str, Any]) -> bool:
    return any(m is not None and m.get("n") for m in metrics.values())


RADAR_AXES = ("SR_m", "SR_sa", "SR_pa", "f_m", "f_sa", "f_pa")
RADAR_DECADES = (-1, 3)
"""The frequency axes' log10 range relative to the target: a tenth of it at the centre, a thousand
times it at the rim (a ratio cap at 1.0 put every model's frequencies on the rim)."""
REFERENCE_MODEL = "oracle"


def _target(axis: str) -> float:
    return MONITOR_HZ if axis == "f_m" else ADAPTER_HZ


def frequency_radius(value: float, target: float) -> float:
    """Where a frequency sits on its radar axis: log10(value / target) mapped from
    :data:`RADAR_DECADES` onto 0..1 (the target at 0.25), clipped."""
    lo, hi = RADAR_DECADES
    if value <= 0:
        return 0.0
    if math.isinf(value):
        return 1.0
    return min(1.0, max(0.0, (math.log10(value / target) - lo) / (hi - lo)))


def radar_values(head: Mapping[str, float | None]) -> list[float]:
    """Success rates as they are; frequencies on a log scale around their target
    (:func:`frequency_radius`); a missing module at 0."""
    out = []
    for axis in RADAR_AXES:
        value = head.get(axis)
        if value is None:
            out.append(0.0)
        elif axis.startswith("f_"):
            out.append(frequency_radius(float(value), _target(axis)))
        else:
            out.append(float(value))
    return out


def _area(values: list[float]) -> float:
    return sum(a * b for a, b in zip(values, values[1:] + values[:1]))


def radar_plot(results: Mapping[str, Any], path: str | Path) -> Path:
    """One polygon per model over :data:`RADAR_AXES`, held-out frames (matplotlib, Agg). The
    oracle is a dashed, unfilled reference drawn on top, so a model on its line shows through;
    the larger polygons are drawn first and every vertex is marked; the legend sits outside the
    axes, so it covers no label."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    angles = [2 * math.pi * k / len(RADAR_AXES) for k in range(len(RADAR_AXES))]
    closed = angles + angles[:1]
    fig = plt.figure(figsize=(7.6, 5.2))
    ax = fig.add_subplot(111, polar=True)
    values = {name: radar_values(headline(model["held_out"])) for name, model in results["models"].items()}
    colours = {name: f"C{i % 10}" for i, name in enumerate(values)}
    markers = ("o", "s", "^", "D", "v", "P", "X", "<", ">", "*")
    order = sorted((n for n in values if n != REFERENCE_MODEL), key=lambda n: -_area(values[n]))
    for rank, name in enumerate(order):
        v = values[name] + values[name][:1]
        ax.plot(
            closed,
            v,
            color=colours[name],
            marker=markers[rank % len(markers)],
            markersize=5,
            linewidth=1.6,
            label=name,
            zorder=2 + rank,
        )
        ax.fill(closed, v, color=colours[name], alpha=0.07, zorder=1)
    if REFERENCE_MODEL in values:
        v = values[REFERENCE_MODEL] + values[REFERENCE_MODEL][:1]
        ax.plot(
            closed,
            v,
            color="black",
            linestyle=(0, (4, 3)),
            linewidth=1.2,
            label=f"{REFERENCE_MODEL} (reference)",
            zorder=50,
        )
    target = frequency_radius(1.0, 1.0)
    for angle, axis in zip(angles, RADAR_AXES):
        if axis.startswith("f_"):
            ax.plot([angle], [target], marker="o", markersize=10, markerfacecolor="none", color="0.3", zorder=60)
    labels = [a if a.startswith("SR") else f"{a}\n(target {_target(a):g} Hz)" for a in RADAR_AXES]
    ax.set_xticks(angles)
    ax.set_xticklabels(labels, fontsize="small")
    ax.tick_params(axis="x", pad=16)
    ax.set_ylim(0, 1)
    ax.set_yticks([0.25, 0.5, 0.75, 1.0])
    ax.set_yticklabels(["", "0.5", "", "1"], fontsize="x-small", color="0.4")
    ax.legend(loc="center left", bbox_to_anchor=(1.18, 0.5), fontsize="small", frameon=False)
    lo, hi = RADAR_DECADES
    fig.text(
        0.02,
        0.02,
        f"SR axes: success rate 0..1. f axes: decisions per second on a log scale, {10.0**lo:g}x the target at the "
        f"centre to {10.0**hi:g}x at the rim;\nthe grey ring marks the target. Held-out frames only.",
        fontsize="x-small",
        color="0.3",
    )
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)
    return path


def write_outputs(results: Mapping[str, Any], out: str | Path) -> list[Path]:
    """``metrics.json``, ``table.md``, ``radar.png`` and the instruction files under ``out``."""
    root = Path(out)
    root.mkdir(parents=True, exist_ok=True)
    metrics = root / "metrics.json"
    metrics.write_text(json.dumps(_finite(results), indent=1, default=str, allow_nan=False))
    table = root / "table.md"
    table.write_text(report_markdown(results))
    return [metrics, table, radar_plot(results, root / "radar.png"), *write_instructions(results, root)]


def write_instructions(results: Mapping[str, Any], root: Path) -> list[Path]:
    """Per model with adapters, ``instructions_<model>.jsonl``: what it said on each conflict
    frame (``{id, instruction}``), the input of ``overcooked-pz study --instructions``."""
    paths = []
    for name, model in results.get("models", {}).items():
        rows = []
        for part in PART_TITLES:
            for role in ("subtask_adapter", "path_adapter"):
                summary = (model.get(part) or {}).get(role) or {}
                rows += [
                    {"id": r["id"], "instruction": r["instruction"]}
                    for r in summary.get("frames", [])
                    if r.get("instruction") and r["instruction"] != NO_ADAPTATION
                ]
        if rows:
            path = root / f"instructions_{re.sub(r'[^A-Za-z0-9_.-]', '_', name)}.jsonl"
            path.write_text("".join(json.dumps(r) + "\n" for r in rows))
            paths.append(path)
    return paths


def _finite(value: Any) -> Any:
    """The results with infinite numbers (zero latency, blocked plans) written as ``"inf"``."""
    if isinstance(value, float) and not math.isfinite(value):
        return "inf"
    if isinstance(value, Mapping):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    return value
