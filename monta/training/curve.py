"""A free-text adapter's or the LoRA monitor's learning curve on held-out frames, from the adapters a run kept.

A run with ``train.keep_curve`` leaves the adapter of every learning-curve point in
``OUT/curve/step_NNNNNN`` (:mod:`monta.training.lora`). Its own curve is on the val kitchens (what
picks the best epoch); this measures each kept adapter once more on frames it was never chosen
on: the held-out frames of an ``evaluate-modules`` config plus frames generated now on its
held-out kitchens from a stated seed (near duplicates of the config's frames left out), by the
metrics module's own SR_sa / SR_pa / SR_m (the monitor's calls timed on a cold situation). Each point's result is written beside its adapter
(``heldout.json``, keyed by the frames' hash), so a rerun after a kill skips what is done.
"""

from __future__ import annotations

import hashlib
import json
import logging
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

from monta.monitors.adapter_format import METADATA, read_metadata
from overcooked_pz.adaptation.evaluate.metrics import (
    adapter_summary,
    monitor_rows,
    monitor_summary,
    path_rows,
    path_summary,
    subtask_rows,
)
from overcooked_pz.adaptation.frame import Frame
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.errors import UserError
from overcooked_pz.progress import Progress

from .lora import CURVE

log = logging.getLogger(__name__)

CHUNK = 10
"""Frames per progress update."""
RESULT = "heldout.json"
"""A kept adapter's held-out figures, written beside it."""


@dataclass(frozen=True)
class CurvePoint:
    """One kept adapter measured on the held-out frames."""

    step: int
    examples_seen: int
    SR: float | None
    n: int
    ci: tuple[float, float] | None
    latency_median_s: float | None
    cpu_median_s: float | None = None
    """The monitor's median CPU time of one call (the calling thread's): its cost on a loaded machine."""


def kept_adapters(run: str | Path, points: int | None = None, steps: Sequence[int] | None = None) -> list[Path]:
    """The run's kept adapters by step; ``points``: that many, evenly spaced, first and last kept;
    ``steps``: exactly those steps (a step the run did not keep is an error naming it)."""
    folder = Path(run) / CURVE
    found = sorted(p for p in folder.glob("step_*") if (p / METADATA).is_file()) if folder.is_dir() else []
    if not found:
        raise UserError(f"{run}: no kept adapters in {folder} (train with train.keep_curve: true)")
    if steps is not None:
        by_step = {int(p.name.removeprefix("step_")): p for p in found}
        missing = sorted(set(steps) - set(by_step))
        if missing:
            raise UserError(f"--steps: {run} kept no adapter at step {missing[0]} (kept: {sorted(by_step)})")
        return [by_step[k] for k in sorted(set(steps))]
    if points is None or points >= len(found):
        return found
    if points < 2:
        return [found[-1]]
    picks = sorted({round(k * (len(found) - 1) / (points - 1)) for k in range(points)})
    return [found[k] for k in picks]


def task_frames(task: str, frames: Sequence[Frame]) -> list[Frame]:
    """The frames an adapter of ``task`` is judged on: its conflict kind, resolvable by the oracle."""
    kind = task.removesuffix("_adapter")
    out = []
    for frame in frames:
        label = oracle.label(frame.situation, with_cbs=False)
        if label.conflict == kind and label.resolvable:
            out.append(frame)
    return out


def frames_hash(frames: Sequence[Frame]) -> str:
    """Which frames a result was measured on (their ids and layouts, in order)."""
    digest = hashlib.sha256(json.dumps([[f.id, f.layout_name] for f in frames]).encode())
    return digest.hexdigest()[:16]


def result_file(adapter_dir: Path, quantize: str | None = None, prepack: bool = False) -> Path:
    """Where a kept adapter's held-out result goes (one file per way of running it)."""
    suffix = "".join(f"_{part}" for part in (quantize, "prepack" if prepack else None) if part)
    return adapter_dir / RESULT.replace(".json", f"{suffix}.json")


def measure_point(
    adapter_dir: Path,
    frames: Sequence[Frame],
    *,
    threads: int = 1,
    key: str | None = None,
    quantize: str | None = None,
    prepack: bool = False,
    progress: TextIO | None = None,
) -> dict[str, Any]:
    """SR (n, interval) and adapter-call latency of one kept adapter on ``frames`` (``quantize``: the
    backend's int8 option; ``prepack``: its oneDNN-prepacked linears), cached beside it under the
    frames' hash; ``progress``: a stream for the project's progress display (frames done)."""
    key = key or frames_hash(frames)
    cached = result_file(adapter_dir, quantize, prepack)
    if cached.is_file():
        done = json.loads(cached.read_text())
        if done.get("frames_hash") == key:
            return done
    meta = read_metadata(adapter_dir)
    task = meta["task"]
    module = _module(adapter_dir, meta, threads, quantize, prepack)
    labels = [oracle.label(f.situation, with_cbs=False) for f in frames]
    bar = Progress(len(frames), progress, unit="frames")
    rows: list[dict[str, Any]] = []
    for start in range(0, len(frames), CHUNK):  # the metrics module's rows, a chunk at a time (progress)
        part, part_labels = frames[start : start + CHUNK], labels[start : start + CHUNK]
        if task == "monitor":
            rows += monitor_rows(module, part, part_labels)
        elif task == "path_adapter":
            rows += path_rows(module, None, part, part_labels)
        else:
            rows += subtask_rows(module, part, part_labels)
        bar.update(len(part), postfix=adapter_dir.name)
    bar.close()
    summaries = {"monitor": monitor_summary, "path_adapter": path_summary}
    metrics = summaries.get(task, adapter_summary)(rows)
    result = {
        "frames_hash": key,
        "step": meta.get("snapshot_step", meta.get("steps")),
        "examples_seen": (meta.get("snapshot_step") or 0) * meta["config"]["train"]["batch_size"],
        **{k: v for k, v in metrics.items() if k != "frames"},
    }
    cached.write_text(json.dumps(result, indent=1, default=str))
    return result


def _module(
    adapter_dir: Path, meta: Mapping[str, Any], threads: int, quantize: str | None, prepack: bool = False
) -> Any:
    """The kept adapter as the module it was trained to be: the LoRA monitor (its cached prefix, one
    call per frame), or a free-text adapter asked with its own prompt."""
    task = meta.get("task")
    if task == "monitor":
        if quantize is not None or prepack:
            raise UserError(f"{adapter_dir}: --quantize and --prepack are for the free-text adapters, not the monitor")
        from monta.monitors.lora import LoRAMonitor

        return LoRAMonitor(adapter_dir, threads=threads)
    if task not in ("path_adapter", "subtask_adapter"):
        raise UserError(f"{adapter_dir}: task {task!r} is neither the monitor nor a free-text adapter")
    from monta.adapters import LLMPathAdapter, LLMSubtaskAdapter

    spec = {"threads": threads, "use_cache": False, "quantize": quantize, "prepack": prepack}
    cls = LLMPathAdapter if task == "path_adapter" else LLMSubtaskAdapter
    return cls(spec, protocol="free_text", mode="score", prompt=meta["template_id"], adapter=adapter_dir)


def point_of(result: dict[str, Any]) -> CurvePoint:
    ci = result.get("SR_ci")
    return CurvePoint(
        step=int(result["step"]),
        examples_seen=int(result["examples_seen"]),
        SR=result.get("SR"),
        n=int(result.get("SR_n") or 0),
        ci=None if ci is None else (float(ci[0]), float(ci[1])),
        latency_median_s=result.get("L_median"),
        cpu_median_s=result.get("L_cpu_median"),
    )


def measure_curve(
    run: str | Path,
    frames: Sequence[Frame],
    *,
    points: int | None = None,
    steps: Sequence[int] | None = None,
    threads: int = 1,
    quantize: str | None = None,
    prepack: bool = False,
    on_point: Callable[[CurvePoint], None] | None = None,
    progress: TextIO | None = None,
) -> list[CurvePoint]:
    """Every chosen kept adapter of ``run`` on ``frames`` (already the task's frames), in step order."""
    key = frames_hash(frames)
    out = []
    for adapter_dir in kept_adapters(run, points, steps):
        point = point_of(
            measure_point(
                adapter_dir, frames, threads=threads, key=key, quantize=quantize, prepack=prepack, progress=progress
            )
        )
        out.append(point)
        if on_point is not None:
            on_point(point)
    return out


__all__ = [
    "CurvePoint",
    "RESULT",
    "done_steps",
    "frames_hash",
    "kept_adapters",
    "measure_curve",
    "measure_point",
    "task_frames",
]


def done_steps(
    run: str | Path, frames: Sequence[Frame], quantize: str | None = None, prepack: bool = False
) -> list[int]:
    """The steps whose kept adapter already has a result on exactly these frames."""
    key = frames_hash(frames)
    out = []
    for adapter_dir in kept_adapters(run):
        cached = result_file(adapter_dir, quantize, prepack)
        if cached.is_file() and json.loads(cached.read_text()).get("frames_hash") == key:
            out.append(int(adapter_dir.name.removeprefix("step_")))
    return out
