"""``evaluate-modules``: every model's monitor and adapters on the config's frame sets.

The pieces live apart: :mod:`~overcooked_pz.adaptation.evaluate.config` (the YAML),
:mod:`~overcooked_pz.adaptation.evaluate.metrics` (SR, who, regret, chance, intervals),
:mod:`~overcooked_pz.adaptation.evaluate.closed_loop` (the path adapter's rollout) and
:mod:`~overcooked_pz.adaptation.evaluate.report` (tables, radar, files). This module runs them: labels and
the per-frame references (the oracle's makespan, the chance of a random pick) are computed once
per frame; every module call is made once per frame and timed, so no latency is ever a cached
result; the headline summaries hold the frames on held-out layouts only, the rest is reported
apart (``training_layouts``).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

from overcooked_pz.adaptation.evaluate.closed_loop import LoopResult, closed_loop, reference_steps, step_limit
from overcooked_pz.adaptation.evaluate.config import (
    EvalConfig,
    EvalConfigError,
    FrameSet,
    ModelEntry,
    load_eval_config,
)
from overcooked_pz.adaptation.evaluate.metrics import (
    ADAPTER_HZ,
    MONITOR_HZ,
    adapter_summary,
    evaluate_monitor,
    evaluate_path_adapter,
    evaluate_subtask_adapter,
    monitor_rows,
    monitor_summary,
    path_chance,
    path_rows,
    path_summary,
    subtask_chance,
    subtask_rows,
    subtask_success,
)
from overcooked_pz.adaptation.evaluate.report import headline, markdown_table, radar_plot, radar_values, write_outputs
from overcooked_pz.adaptation.frame import Frame, Situation, make_frame
from overcooked_pz.adaptation.interfaces import OraclePathAdapter, OracleSubtaskAdapter
from overcooked_pz.adaptation.labels import oracle

PARTS = ("held_out", "training_layouts")
LIVE_PARTS = ("live_held_out", "live_training_layouts")
"""The same two parts over the live (harvested) sets, reported apart from the synthetic ones."""
HUMAN_PART = "human"
"""The moments of the 2019 human games: one part of their own (classic layouts, never trained on)."""


def part_of(kind: str, held_out: bool) -> str:
    """The report part of a row: synthetic sets make the headline, live and human sets their own parts."""
    if kind == "human":
        return HUMAN_PART
    return (PARTS if kind != "live" else LIVE_PARTS)[0 if held_out else 1]


def protocol(model: ModelEntry) -> str:
    """How the model's adapters answer: ``planner`` (the oracle), ``options`` (a pick from the
    listed candidates), ``free text`` (it writes the cell or subtask itself), ``-`` (none)."""
    out = []
    for adapter in (model.subtask_adapter, model.path_adapter):
        if adapter is None:
            continue
        if isinstance(adapter, (OracleSubtaskAdapter, OraclePathAdapter)):
            out.append("planner")
        else:
            out.append(str(getattr(adapter, "protocol", "options")))
    return "/".join(dict.fromkeys(out)) or "-"


def _prepare(fs: FrameSet, labels: Sequence[oracle.Label], config: EvalConfig) -> dict[str, dict[str, Any]]:
    """Per frame of a set, once for every model: the oracle's closed-loop makespan and the chance
    of a uniformly random pick from the listed candidates."""
    refs: dict[str, int | None] = {}
    sa: dict[str, tuple[float, float]] = {}
    pa: dict[str, tuple[float, float]] = {}
    for frame, label in zip(fs.frames, labels):
        if not label.resolvable:
            continue
        if label.conflict == "subtask":
            sa[frame.id] = subtask_chance(frame.situation, label, config.margin)
        elif label.conflict == "path":
            refs[frame.id] = reference_steps(frame.situation)
            pa[frame.id] = path_chance(frame.situation, label, refs[frame.id], config.margin, config.step_slack)
    return {"references": refs, "subtask_chance": sa, "path_chance": pa}


def _rows(
    model: ModelEntry,
    fs: FrameSet,
    labels: Sequence[oracle.Label],
    prep: Mapping[str, Any],
    config: EvalConfig,
    tick: Callable[[], None] | None,
) -> dict[str, list[dict[str, Any]]]:
    """Every module of ``model`` called once per frame of ``fs`` (rows tagged with set and split)."""
    held = set(config.held_out_layouts)
    out: dict[str, list[dict[str, Any]]] = {"monitor": [], "subtask_adapter": [], "path_adapter": []}
    for frame, label in zip(fs.frames, labels):
        one, lab = [frame], [label]
        if model.monitor is not None:
            out["monitor"] += monitor_rows(model.monitor, one, lab)
        if model.subtask_adapter is not None:
            out["subtask_adapter"] += subtask_rows(
                model.subtask_adapter, one, lab, config.margin, prep["subtask_chance"]
            )
        if model.path_adapter is not None:
            out["path_adapter"] += path_rows(
                model.path_adapter,
                model.monitor,
                one,
                lab,
                config.margin,
                config.step_slack,
                prep["references"],
                prep["path_chance"],
            )
        if tick is not None:
            tick()
    for rows in out.values():
        for row in rows:
            row["set"], row["held_out"] = fs.name, row["layout"] in held
            row["part"] = part_of(fs.kind, row["held_out"])
    return out


SUMMARIES: Mapping[str, Callable[[Sequence[Mapping[str, Any]]], dict[str, Any]]] = {
    "monitor": monitor_summary,
    "subtask_adapter": adapter_summary,
    "path_adapter": path_summary,
}


def summarize(
    model: ModelEntry, rows: Mapping[str, Sequence[Mapping[str, Any]]], keep_frames: bool = True
) -> dict[str, Any]:
    """Each role's summary over ``rows`` (None where the model lacks that module)."""
    out: dict[str, Any] = {}
    for role, summary in SUMMARIES.items():
        if getattr(model, role) is None:
            out[role] = None
            continue
        result = summary(rows[role])
        out[role] = result if keep_frames else {k: v for k, v in result.items() if k != "frames"}
    return out


def _split(rows: Mapping[str, Sequence[Mapping[str, Any]]], part: str) -> dict[str, list[Mapping[str, Any]]]:
    return {role: [r for r in got if r["part"] == part] for role, got in rows.items()}


def run_evaluation(
    config: EvalConfig,
    progress: Callable[[str], None] | None = None,
    tick: Callable[[], None] | None = None,
    ready: Callable[[], None] | None = None,
) -> dict[str, Any]:
    """Metrics per model: ``held_out`` (the headline), ``training_layouts`` (apart), the same two
    over live sets (``live_held_out``, ``live_training_layouts``, when there are any), ``human``
    over the human-game sets (when there are any), and per set.
    ``progress`` gets a line per model, ``tick`` is called after every frame of every model,
    ``ready`` once the labels and makespans are done (where a display starts its rate)."""
    labels = {fs.name: [oracle.label(f.situation, with_cbs=False) for f in fs.frames] for fs in config.sets}
    held = set(config.held_out_layouts)
    if progress:
        progress("labelling done; computing the oracle's makespans and chance levels per frame")
    prep = {fs.name: _prepare(fs, labels[fs.name], config) for fs in config.sets}
    if ready:
        ready()
    results: dict[str, Any] = {
        "settings": {
            "held_out_layouts": list(config.held_out_layouts),
            "margin": config.margin,
            "step_slack": config.step_slack,
            "monitor_hz": MONITOR_HZ,
            "adapter_hz": ADAPTER_HZ,
        },
        "sets": {
            fs.name: {
                "n": len(fs.frames),
                "held_out": sum(1 for f in fs.frames if f.layout_name in held),
                "kind": fs.kind,
                "types": dict(Counter(lb.type for lb in labels[fs.name])),
            }
            for fs in config.sets
        },
        "models": {},
    }
    for model in config.models:
        rows: dict[str, list[dict[str, Any]]] = {"monitor": [], "subtask_adapter": [], "path_adapter": []}
        per_set = {}
        for fs in config.sets:
            got = _rows(model, fs, labels[fs.name], prep[fs.name], config, tick)
            per_set[fs.name] = summarize(model, got, keep_frames=False)
            for role in rows:
                rows[role] += got[role]
        entry = {"protocol": protocol(model), "sets": per_set}
        live = any(fs.kind == "live" for fs in config.sets)
        human = any(fs.kind == "human" for fs in config.sets)
        parts = PARTS + (LIVE_PARTS if live else ()) + ((HUMAN_PART,) if human else ())
        entry.update({part: summarize(model, _split(rows, part)) for part in parts})
        results["models"][model.name] = entry
        if progress:
            progress(f"{model.name}: " + ", ".join(f"{k}={_short(v)}" for k, v in headline(entry["held_out"]).items()))
    return results


def _short(value: float | None) -> str:
    return "-" if value is None else f"{value:.3g}"


def frames_from(situations: Iterable[Situation], prefix: str = "live") -> list[Frame]:
    """Frames from live situations (e.g. recorded during play), to evaluate modules on them."""
    return [make_frame(f"{prefix}_{k:05d}", s.layout, s.state, s.goals, s.robot) for k, s in enumerate(situations)]


__all__ = [
    "ADAPTER_HZ",
    "MONITOR_HZ",
    "EvalConfig",
    "EvalConfigError",
    "FrameSet",
    "LoopResult",
    "ModelEntry",
    "closed_loop",
    "evaluate_monitor",
    "evaluate_path_adapter",
    "evaluate_subtask_adapter",
    "frames_from",
    "headline",
    "load_eval_config",
    "markdown_table",
    "radar_plot",
    "radar_values",
    "run_evaluation",
    "step_limit",
    "subtask_success",
    "write_outputs",
]
