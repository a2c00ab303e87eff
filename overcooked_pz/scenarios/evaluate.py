"""The paper's module metrics over frame sets: SR/L for the monitor and both adapters.

Ground truth is always the oracle, recomputed per frame (a frame's ``expected`` is never read).

* **Monitor** (SR_m, L_m): the predicted class is ``none`` (no adaptation), ``subtask`` or
  ``path``; SR_m is the balanced accuracy over the true classes present (mean per-class recall),
  with precision and recall of "adapt" beside it.
* **Subtask adapter** (SR_sa, L_sa), on frames whose label is a resolvable subtask conflict: a
  success when the proposed robot subtask and the human's (proposed, else its current goal) are
  both valid for their agents (:func:`~overcooked_pz.tasks.valid_subtasks`, or unchanged) and no
  longer conflict under the recipe DAG. ``who_accuracy`` adds whether the right side adapted.
* **Path adapter** (SR_pa, L_pa), closed loop on frames whose label is a resolvable path conflict,
  see :func:`closed_loop`. The model's own monitor drives the loop (the oracle monitor when the
  model has none, so an adapter can be judged alone).

Latency is the wall-clock time of each call, or the module's own ``latency_s`` when it reports a
larger one (e.g. a remote model's server time). ``f = 1 / L``; the monitor should meet
:data:`MONITOR_HZ`, the adapters :data:`ADAPTER_HZ`.
"""

from __future__ import annotations

import json
import math
import re
import time
from collections import Counter
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from overcooked_pz.constants import ACTION_INTERACT, ACTION_STAY, DIRECTION_ACTION, DIRECTIONS, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.planning import NoPlanError, arrival, cbs, plan_to_cell
from overcooked_pz.rules import move_players
from overcooked_pz.scenarios import oracle
from overcooked_pz.scenarios.frame import Frame, Situation, load_frames, make_frame
from overcooked_pz.scenarios.modules import (
    ROLES,
    Monitor,
    MonitorDecision,
    OracleMonitor,
    PathAdapter,
    SubtaskAdapter,
    make_module,
)
from overcooked_pz.tasks import resolve_target, subtasks_conflict, valid_subtasks
from overcooked_pz.yaml_io import read_yaml_mapping

MONITOR_HZ = 10.0
ADAPTER_HZ = 0.5
STEP_MARGIN = 3
"""Closed-loop allowance: steps beyond the reference makespan (see :func:`step_limit`)."""
CLASSES = ("none", "subtask", "path")


class EvalConfigError(UserError):
    """An evaluate-modules config that cannot be used."""


# ------------------------------------------------------------------ timing


def _timed(call: Callable[[], Any]) -> tuple[Any, float]:
    start = time.perf_counter()
    result = call()
    wall = time.perf_counter() - start
    return result, max(wall, float(getattr(result, "latency_s", 0.0) or 0.0))


def _mean(values: Sequence[float]) -> float | None:
    return sum(values) / len(values) if values else None


def _hz(latency: float | None) -> float | None:
    if latency is None:
        return None
    return math.inf if latency <= 0 else 1.0 / latency


# ------------------------------------------------------------------ monitor


def monitor_class(decision: MonitorDecision) -> str:
    if not decision.adapt:
        return "none"
    return decision.kind if decision.kind in ("subtask", "path") else "unknown"


def evaluate_monitor(monitor: Monitor, frames: Sequence[Frame], labels: Sequence[oracle.Label]) -> dict[str, Any]:
    """SR_m (balanced accuracy), precision/recall of "adapt", per-class recall, mean latency."""
    truth, pred, lat, rows = [], [], [], []
    for frame, label in zip(frames, labels):
        decision, latency = _timed(lambda f=frame: monitor.assess(f.situation))
        t, p = label.conflict or "none", monitor_class(decision)
        truth.append(t)
        pred.append(p)
        lat.append(latency)
        rows.append({"id": frame.id, "truth": t, "pred": p, "ok": t == p, "latency_s": latency})
    recall = {c: _ratio(sum(1 for t, p in zip(truth, pred) if t == c and p == c), truth.count(c)) for c in CLASSES}
    present = [r for c, r in recall.items() if truth.count(c)]
    tp = sum(1 for t, p in zip(truth, pred) if t != "none" and p != "none")
    flagged = sum(1 for p in pred if p != "none")
    conflicts = sum(1 for t in truth if t != "none")
    latency = _mean(lat)
    return {
        "SR": _mean(present),
        "accuracy": _ratio(sum(1 for t, p in zip(truth, pred) if t == p), len(truth)),
        "precision": _ratio(tp, flagged),
        "recall": _ratio(tp, conflicts),
        "class_recall": recall,
        "L": latency,
        "f": _hz(latency),
        "meets_hz": None if latency is None else _hz(latency) >= MONITOR_HZ,
        "n": len(truth),
        "frames": rows,
    }


def _ratio(a: int, b: int) -> float | None:
    return a / b if b else None


# ------------------------------------------------------------------ subtask adapter


def subtask_success(situation: Situation, robot_goal: Any, human_goal: Any) -> tuple[bool, str]:
    """Whether the proposed pair is valid for both agents and conflict-free, and why not. A
    proposal without a target cell gets the agent's nearest matching one."""
    s = situation
    goals = [None, None]
    for agent, proposed in ((s.robot, robot_goal), (s.human, human_goal)):
        goal = s.goals[agent] if proposed is None else proposed
        if goal.target is None:  # "pickup dish" without a cell: the nearest matching one
            goal = resolve_target(s.layout, s.state, agent, goal) or goal
        if goal != s.goals[agent] and goal not in valid_subtasks(s.layout, s.state, agent):
            who = "robot" if agent == s.robot else "human"
            return False, f"{who} subtask {goal} is not valid now"
        goals[agent] = goal
    conflict = subtasks_conflict(s.layout, s.state, goals[0], goals[1])
    return (conflict is None, "ok" if conflict is None else f"still conflicts: {conflict.kind}")


def evaluate_subtask_adapter(
    adapter: SubtaskAdapter | None, frames: Sequence[Frame], labels: Sequence[oracle.Label]
) -> dict[str, Any]:
    """SR_sa, who_accuracy and mean latency over the resolvable subtask-conflict frames. A model
    without an adapter keeps both goals, so it fails every such frame (and has no latency)."""
    rows, lat = [], []
    for frame, label in zip(frames, labels):
        if label.conflict != "subtask" or not label.resolvable:
            continue
        if adapter is None:
            rows.append({"id": frame.id, "ok": False, "why": "no subtask adapter", "who": None, "right_side": False})
            continue
        proposal, latency = _timed(lambda f=frame: adapter.propose(f.situation))
        lat.append(latency)
        if proposal.failure:
            ok, why, side = False, f"failure: {proposal.failure}", None
        else:
            ok, why = subtask_success(frame.situation, proposal.robot_subtask, proposal.human_subtask)
            side = "other" if proposal.human_subtask is not None else "self"
        right_side = side is not None and (label.who == "both" or side == label.who)
        rows.append(
            {
                "id": frame.id,
                "ok": ok,
                "why": why,
                "who": side,
                "right_side": right_side,
                "latency_s": latency,
                "instruction": proposal.instruction,
            }
        )
    return _adapter_summary(rows, lat, extra={"who_accuracy": _ratio(sum(r["right_side"] for r in rows), len(rows))})


def _adapter_summary(
    rows: list[dict[str, Any]], lat: list[float], extra: Mapping[str, Any] | None = None
) -> dict[str, Any]:
    latency = _mean(lat)
    return {
        "SR": _ratio(sum(1 for r in rows if r["ok"]), len(rows)),
        "L": latency,
        "f": _hz(latency),
        "meets_hz": None if latency is None else _hz(latency) >= ADAPTER_HZ,
        "n": len(rows),
        **(extra or {}),
        "frames": rows,
    }


# ------------------------------------------------------------------ path adapter (closed loop)


@dataclass(frozen=True)
class LoopResult:
    """One closed-loop rollout: success, steps taken, the allowance, and every call's latency."""

    success: bool
    steps: int
    limit: int
    monitor_latencies: tuple[float, ...] = ()
    adapter_latencies: tuple[float, ...] = ()
    why: str = ""
    trace: tuple[tuple[Pos, Pos], ...] = field(default=(), repr=False)
    instructions: tuple[str, ...] = ()
    """What the path adapter said, call by call (for the instruction-rating study)."""


def step_limit(situation: Situation, margin: int = STEP_MARGIN) -> int:
    """The allotted steps: the makespan of the better reference plan to the two goal cells, plus
    ``margin``, plus two steps to turn and interact at the end (the paths count them, the
    references do not). The reference is the slower of the CBS optimum (what perfect joint
    planning achieves) and the oracle's best give-way plan (what any single give-way can achieve:
    on some floors one agent giving way costs far more than CBS's joint detours)."""
    paths = situation.paths
    starts, goals = [p[0] for p in paths], [p[-1] for p in paths]
    try:
        makespan = cbs(situation.layout, starts, goals).makespan
    except NoPlanError:
        makespan = max(len(p) for p in paths)
    options = oracle.path_options(situation, situation.robot) + oracle.path_options(situation, situation.human)
    if options:
        best = min(options, key=lambda o: o.cost)
        agent = situation.robot if best.adapting == "robot" else situation.human
        partner = arrival(paths[1 - agent], goals[1 - agent])
        makespan = max(makespan, len(best.cells) - 1, partner)
    return makespan + margin + 2


@dataclass
class _Detour:
    """An adaptation in progress: the cells still to walk to the temporary cell (first: where the
    agent is) and, after it, the cells on to the goal's interact cell."""

    to_temp: list[Pos]
    after: list[Pos]
    left_temp: bool = False

    @property
    def route(self) -> tuple[Pos, ...]:
        return tuple(self.to_temp + self.after)

    @property
    def at_temp(self) -> bool:
        return len(self.to_temp) == 1 and not self.left_temp


def _detour(situation: Situation, agent: int, temp: Pos) -> _Detour | None:
    """BFS legs start -> temporary cell -> goal cell, as :func:`adaptation_plans` builds them."""
    start, goal = situation.paths[agent][0], situation.paths[agent][-1]
    first = plan_to_cell(situation.layout, start, DIRECTIONS[0], temp)
    second = plan_to_cell(situation.layout, temp, DIRECTIONS[0], goal)
    if first is None or second is None:
        return None
    return _Detour(list(first.cells), list(second.cells[1:]))


def _toward(here: Pos, there: Pos) -> int:
    delta = (there[0] - here[0], there[1] - here[1])
    return DIRECTION_ACTION.get(delta, ACTION_STAY)


def _next_action(situation: Situation, agent: int, detour: _Detour | None, hold: bool) -> tuple[int, bool]:
    """The agent's next action and whether it is done (at its goal's interact cell, facing it).
    On a detour it walks to the temporary cell, waits there while ``hold``, then walks on."""
    if detour is not None:
        if detour.at_temp and hold:
            return ACTION_STAY, False
        route = detour.route
        if len(route) > 1:
            return _toward(route[0], route[1]), False
    plan = situation.plans[agent]
    done = plan is not None and plan.actions == (ACTION_INTERACT,)
    if plan is None or done or not plan.actions:
        return ACTION_STAY, done
    action = plan.actions[0]
    return (ACTION_STAY if action == ACTION_INTERACT else action), False


def _advance(detour: _Detour, position: Pos) -> _Detour | None:
    """The detour after a step (None once it has reached the goal cell)."""
    route = detour.route
    if len(route) > 1 and position == route[1]:
        if len(detour.to_temp) == 1:
            detour = _Detour([detour.after[0]], detour.after[1:], True)
        else:
            detour = _Detour(detour.to_temp[1:], detour.after, detour.left_temp)
    return None if len(detour.route) <= 1 else detour


def closed_loop(
    situation: Situation, monitor: Monitor, adapter: PathAdapter | None, margin: int = STEP_MARGIN
) -> LoopResult:
    """Both agents follow greedy BFS paths to their goals (replanned every step from where they
    are, ignoring each other; the kitchen's movement and collision rule applies, so colliding
    moves leave both in place). Every step the monitor is asked; when it says adapt at the path
    level and no adaptation is in progress, the path adapter names one agent and a temporary
    cell. That agent (the human complies with the instruction) walks there by BFS and waits until
    the monitor, now shown the agent's committed route (on from the temporary cell to its goal),
    says no adaptation is needed; then it walks on and finishes greedily. An agent at its goal's
    interact cell, facing it, is done and stays. Success: both done within :func:`step_limit`
    steps (the reference makespan + ``margin``); latency is measured, not simulated.
    """
    limit = step_limit(situation, margin)
    layout, goals, robot = situation.layout, situation.goals, situation.robot
    state = situation.state
    detours: dict[int, _Detour] = {}
    mon_lat: list[float] = []
    ada_lat: list[float] = []
    trace: list[tuple[Pos, Pos]] = []
    said: list[str] = []
    for t in range(limit + 1):
        routes = {i: d.route for i, d in detours.items()}
        current = Situation(layout, state, goals, robot, routes or None)
        trace.append((state.players[0].position, state.players[1].position))
        decision, latency = _timed(lambda c=current: monitor.assess(c))
        mon_lat.append(latency)
        if decision.adapt and decision.kind == "path" and not detours and adapter is not None:
            proposal, latency = _timed(lambda c=current: adapter.propose(c))
            ada_lat.append(latency)
            said.append(proposal.instruction)
            agent = {"robot": robot, "human": 1 - robot}.get(proposal.adapting_agent or "")
            if not proposal.failure and agent is not None and proposal.temp_cell in layout.floor:
                detour = _detour(current, agent, proposal.temp_cell)
                if detour is not None:
                    detours[agent] = detour
                    current = Situation(layout, state, goals, robot, {agent: detour.route})
                    decision, latency = _timed(lambda c=current: monitor.assess(c))
                    mon_lat.append(latency)
        hold = decision.adapt
        actions, done = zip(*(_next_action(current, i, detours.get(i), hold) for i in range(2)))
        if all(done):
            return LoopResult(True, t, limit, tuple(mon_lat), tuple(ada_lat), "both done", tuple(trace), tuple(said))
        if t == limit:
            break
        players = move_players(layout, state.players, actions)
        state = state.with_players(players)
        for i, d in list(detours.items()):
            moved = _advance(d, players[i].position)
            if moved is None:
                del detours[i]
            else:
                detours[i] = moved
    return LoopResult(False, limit, limit, tuple(mon_lat), tuple(ada_lat), "out of steps", tuple(trace), tuple(said))


def evaluate_path_adapter(
    adapter: PathAdapter | None,
    monitor: Monitor | None,
    frames: Sequence[Frame],
    labels: Sequence[oracle.Label],
) -> dict[str, Any]:
    """SR_pa (closed loop) and mean adapter latency over the resolvable path-conflict frames."""
    driver = monitor if monitor is not None else OracleMonitor()
    rows, lat = [], []
    for frame, label in zip(frames, labels):
        if label.conflict != "path" or not label.resolvable:
            continue
        result = closed_loop(frame.situation, driver, adapter)
        lat += result.adapter_latencies
        rows.append(
            {
                "id": frame.id,
                "ok": result.success,
                "why": result.why,
                "steps": result.steps,
                "limit": result.limit,
                "adapter_calls": len(result.adapter_latencies),
                "instruction": result.instructions[0] if result.instructions else None,
            }
        )
    return _adapter_summary(rows, lat)


# ------------------------------------------------------------------ config and run


@dataclass(frozen=True)
class FrameSet:
    name: str
    frames: tuple[Frame, ...]


@dataclass(frozen=True)
class ModelEntry:
    """One column of the table: a name and up to three modules (None: the model lacks it)."""

    name: str
    monitor: Monitor | None = None
    subtask_adapter: SubtaskAdapter | None = None
    path_adapter: PathAdapter | None = None


@dataclass(frozen=True)
class EvalConfig:
    sets: tuple[FrameSet, ...]
    models: tuple[ModelEntry, ...]
    out: Path


def _frame_set(spec: Any, base: Path, where: str) -> FrameSet:
    """``PATH`` or ``{path, name?, limit?}`` or ``{generate: {n, seed, layouts?}, name}``."""
    if isinstance(spec, str):
        spec = {"path": spec}
    if not isinstance(spec, Mapping):
        raise EvalConfigError(f"{where}: expected a path or a mapping, got {spec!r}")
    limit = spec.get("limit")
    if "generate" in spec:
        frames = _generated(spec["generate"], f"{where}.generate")
        name = str(spec.get("name", "generated"))
    elif "path" in spec:
        path = Path(spec["path"])
        path = path if path.is_absolute() or path.exists() else base / path
        frames = load_frames(path)
        name = str(spec.get("name", Path(spec["path"]).name))
    else:
        raise EvalConfigError(f"{where}: needs 'path' or 'generate'")
    if limit is not None:
        frames = frames[: int(limit)]
    return FrameSet(name, tuple(frames))


def _generated(spec: Any, where: str) -> list[Frame]:
    from overcooked_pz.scenarios.generate import GenerateConfig, generate

    if not isinstance(spec, Mapping):
        raise EvalConfigError(f"{where}: expected {{n, seed, layouts?}}, got {spec!r}")
    layouts = tuple(spec.get("layouts") or ())
    config = GenerateConfig(
        n=int(spec.get("n", 70)), seed=int(spec.get("seed", 0)), split=(1.0, 0.0, 0.0), layouts=layouts
    )
    data = generate(config).frames["train"]
    from overcooked_pz.scenarios.frame import frame_from_dict

    return [frame_from_dict(d, f"{where}[{d['id']}]") for d in data]


def _model(spec: Any, where: str, registry: Mapping[str, Mapping[str, Callable[..., Any]]] | None) -> ModelEntry:
    if not isinstance(spec, Mapping) or not isinstance(spec.get("name"), str):
        raise EvalConfigError(f"{where}: expected {{name, monitor?, subtask_adapter?, path_adapter?}}, got {spec!r}")
    unknown = set(spec) - {"name", *ROLES}
    if unknown:
        raise EvalConfigError(f"{where}: unknown key {sorted(unknown)[0]!r} (known: name, {', '.join(ROLES)})")
    modules = {role: make_module(role, spec.get(role), registry) for role in ROLES}
    return ModelEntry(spec["name"], **modules)


def load_eval_config(
    path: str | Path,
    out: str | Path | None = None,
    registry: Mapping[str, Mapping[str, Callable[..., Any]]] | None = None,
) -> EvalConfig:
    """Read an evaluate-modules YAML: ``sets`` (frame files/folders or generated sets), ``models``
    and ``out``; relative paths are tried from the working folder, then the config's folder."""
    path = Path(path)
    data = read_yaml_mapping(path, EvalConfigError, "sets and models")
    sets = data.get("sets")
    models = data.get("models")
    if not isinstance(sets, list) or not sets:
        raise EvalConfigError(f"{path}: sets: expected a non-empty list")
    if not isinstance(models, list) or not models:
        raise EvalConfigError(f"{path}: models: expected a non-empty list")
    base = path.parent
    frame_sets = tuple(_frame_set(s, base, f"{path}: sets[{k}]") for k, s in enumerate(sets))
    entries = tuple(_model(m, f"{path}: models[{k}]", registry) for k, m in enumerate(models))
    names = [e.name for e in entries]
    if len(set(names)) != len(names):
        raise EvalConfigError(f"{path}: models: duplicate names {names}")
    target = Path(out or data.get("out") or f"runs/{path.stem}")
    return EvalConfig(frame_sets, entries, target)


def evaluate_model(model: ModelEntry, frames: Sequence[Frame], labels: Sequence[oracle.Label]) -> dict[str, Any]:
    """Every metric of one model on one list of frames. A missing monitor has no metrics (None);
    a missing adapter means "never adapt" there: it fails its conflict frames, latency None."""
    out: dict[str, Any] = {}
    out["monitor"] = evaluate_monitor(model.monitor, frames, labels) if model.monitor is not None else None
    out["subtask_adapter"] = evaluate_subtask_adapter(model.subtask_adapter, frames, labels)
    out["path_adapter"] = evaluate_path_adapter(model.path_adapter, model.monitor, frames, labels)
    return out


def run_evaluation(config: EvalConfig, progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Metrics per model: per set and over all frames together (``all``)."""
    labels = {fs.name: [oracle.label(f.situation, with_cbs=False) for f in fs.frames] for fs in config.sets}
    results: dict[str, Any] = {
        "sets": {
            fs.name: {"n": len(fs.frames), "types": dict(Counter(lb.type for lb in labels[fs.name]))}
            for fs in config.sets
        },
        "models": {},
    }
    every = [f for fs in config.sets for f in fs.frames]
    every_labels = [lb for fs in config.sets for lb in labels[fs.name]]
    for model in config.models:
        per_set = {fs.name: _strip(evaluate_model(model, fs.frames, labels[fs.name])) for fs in config.sets}
        overall = evaluate_model(model, every, every_labels)
        results["models"][model.name] = {"all": overall, "sets": per_set}
        if progress:
            progress(f"{model.name}: " + ", ".join(f"{k}={v}" for k, v in headline(overall).items()))
    return results


def _strip(metrics: dict[str, Any]) -> dict[str, Any]:
    """Per-set metrics without the per-frame rows (those live once, under ``all``)."""
    return {k: None if v is None else {m: x for m, x in v.items() if m != "frames"} for k, v in metrics.items()}


ROLE_SHORT = (("monitor", "m"), ("subtask_adapter", "sa"), ("path_adapter", "pa"))


def headline(metrics: Mapping[str, Any]) -> dict[str, float | None]:
    """``L_m, L_sa, L_pa, SR_m, SR_sa, SR_pa`` (and ``f_*``) of one model's metrics."""
    out: dict[str, float | None] = {}
    for role, short in ROLE_SHORT:
        out[f"L_{short}"] = None if metrics.get(role) is None else metrics[role]["L"]
    for role, short in ROLE_SHORT:
        out[f"SR_{short}"] = None if metrics.get(role) is None else metrics[role]["SR"]
    for role, short in ROLE_SHORT:
        out[f"f_{short}"] = None if metrics.get(role) is None else metrics[role]["f"]
    return out


# ------------------------------------------------------------------ outputs


def _fmt_latency(value: float | None, hz: float) -> str:
    if value is None:
        return "-"
    f = _hz(value)
    mark = "meets" if f is not None and f >= hz else "below"
    f_text = "inf" if f == math.inf else f"{f:.3g}"
    return f"{value:.3g} s ({f_text} Hz, {mark} {hz:g} Hz)"


def _fmt_rate(value: float | None) -> str:
    return "-" if value is None else f"{100 * value:.1f}%"


def markdown_table(results: Mapping[str, Any]) -> str:
    """The paper's table: rows L_m, L_sa, L_pa, SR_m, SR_sa, SR_pa; one column per model."""
    names = list(results["models"])
    heads = {n: headline(results["models"][n]["all"]) for n in names}
    lines = ["| metric | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
    for short, hz in (("m", MONITOR_HZ), ("sa", ADAPTER_HZ), ("pa", ADAPTER_HZ)):
        lines.append(f"| L_{short} | " + " | ".join(_fmt_latency(heads[n][f"L_{short}"], hz) for n in names) + " |")
    for short in ("m", "sa", "pa"):
        lines.append(f"| SR_{short} | " + " | ".join(_fmt_rate(heads[n][f"SR_{short}"]) for n in names) + " |")
    return "\n".join(lines) + "\n"


RADAR_AXES = ("SR_m", "SR_sa", "SR_pa", "f_m", "f_sa", "f_pa")


def radar_values(head: Mapping[str, float | None]) -> list[float]:
    """Success rates as they are, frequencies divided by their threshold and capped at 1."""
    out = []
    for axis in RADAR_AXES:
        value = head.get(axis)
        if value is None:
            out.append(0.0)
        elif axis.startswith("f_"):
            out.append(min(1.0, value / (MONITOR_HZ if axis == "f_m" else ADAPTER_HZ)))
        else:
            out.append(float(value))
    return out


def radar_plot(results: Mapping[str, Any], path: str | Path) -> Path:
    """One polygon per model over :data:`RADAR_AXES` (matplotlib, Agg backend)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    angles = [2 * math.pi * k / len(RADAR_AXES) for k in range(len(RADAR_AXES))]
    fig = plt.figure(figsize=(5, 5))
    ax = fig.add_subplot(111, polar=True)
    for name, model in results["models"].items():
        values = radar_values(headline(model["all"]))
        ax.plot(angles + angles[:1], values + values[:1], label=name)
        ax.fill(angles + angles[:1], values + values[:1], alpha=0.15)
    labels = [a if a.startswith("SR") else f"{a}/{MONITOR_HZ if a == 'f_m' else ADAPTER_HZ:g}Hz" for a in RADAR_AXES]
    ax.set_xticks(angles)
    ax.set_xticklabels(labels)
    ax.set_ylim(0, 1)
    ax.legend(loc="lower right", bbox_to_anchor=(1.25, -0.1))
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def write_outputs(results: Mapping[str, Any], out: str | Path) -> list[Path]:
    """``metrics.json``, ``table.md`` and ``radar.png`` under ``out``."""
    root = Path(out)
    root.mkdir(parents=True, exist_ok=True)
    metrics = root / "metrics.json"
    metrics.write_text(json.dumps(_finite(results), indent=1, default=str, allow_nan=False))
    table = root / "table.md"
    table.write_text(markdown_table(results))
    return [metrics, table, radar_plot(results, root / "radar.png"), *write_instructions(results, root)]


def write_instructions(results: Mapping[str, Any], root: Path) -> list[Path]:
    """Per model with adapters, ``instructions_<model>.jsonl``: what it said on each conflict
    frame (``{id, instruction}``), the input of ``overcooked-pz study --instructions``."""
    paths = []
    for name, model in results.get("models", {}).items():
        rows = []
        for role in ("subtask_adapter", "path_adapter"):
            part = (model.get("all") or {}).get(role) or {}
            rows += [
                {"id": r["id"], "instruction": r["instruction"]} for r in part.get("frames", []) if r.get("instruction")
            ]
        if rows:
            path = root / f"instructions_{re.sub(r'[^A-Za-z0-9_.-]', '_', name)}.jsonl"
            path.write_text("".join(json.dumps(r) + "\n" for r in rows))
            paths.append(path)
    return paths


def _finite(value: Any) -> Any:
    """The results with infinite frequencies (zero latency) written as the string ``"inf"``."""
    if isinstance(value, float) and not math.isfinite(value):
        return "inf"
    if isinstance(value, Mapping):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    return value


def frames_from(situations: Iterable[Situation], prefix: str = "live") -> list[Frame]:
    """Frames from live situations (e.g. recorded during play), to evaluate modules on them."""
    return [make_frame(f"{prefix}_{k:05d}", s.layout, s.state, s.goals, s.robot) for k, s in enumerate(situations)]
