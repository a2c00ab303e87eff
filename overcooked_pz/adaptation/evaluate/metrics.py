"""The module metrics: what the monitor and the two adapters decide, judged against the oracle.

Ground truth is always the oracle, recomputed per frame (a frame's ``expected`` is never read).
Every rate is a :func:`rate`: the count, n and a 95% Wilson interval.

* **Monitor** (SR_m): the predicted class is ``none``, ``subtask`` or ``path``; SR_m is the
  balanced accuracy (mean recall over the classes present; interval: the mean of the per-class
  Wilson bounds), shown with every class's recall, so a constant monitor cannot
  score 100% on a one-class set unnoticed. Chance: 1 / classes present.
* **Subtask adapter** (SR_sa), on resolvable subtask-conflict frames: a success only when the
  proposed pair is valid and conflict-free, the side that changes is the oracle's (either where
  the oracle says both) and the pair's estimated delivery time is within ``margin`` of the
  oracle's best. ``who`` (right side) and ``regret`` (estimated ticks over the best) beside it.
* **Path adapter** (SR_pa), closed loop (:mod:`~overcooked_pz.adaptation.evaluate.closed_loop`) on
  resolvable path-conflict frames: a success only when both agents finish within the oracle's
  makespan + slack, the side that gave way is the oracle's, and the chosen plan's team cost is
  within ``margin`` of the best. The model's own monitor drives the loop (the oracle monitor when
  the model has none, so an adapter can be judged alone).
* **Chance**: what a uniformly random pick from the same candidate lists scores, frame by frame.

Latency is the measured wall time of each real call (never a cached result): ``f = 1 / L``
against :data:`MONITOR_HZ` (the paper's 7 Hz) and :data:`ADAPTER_HZ`.
"""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from overcooked_pz.adaptation.evaluate.closed_loop import ADAPTER_HZ, MONITOR_HZ, STEP_SLACK, closed_loop, timed
from overcooked_pz.adaptation.frame import Frame, Situation
from overcooked_pz.adaptation.interfaces import (
    Monitor,
    MonitorDecision,
    OracleMonitor,
    PathAdapter,
    PathProposal,
    SubtaskAdapter,
    SubtaskProposal,
)
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.proposals import path_proposal, subtask_candidates
from overcooked_pz.adaptation.views import path_candidates
from overcooked_pz.tasks import estimate_delivery_time, resolve_target, subtasks_conflict, valid_subtasks

CLASSES = ("none", "subtask", "path")
Z95 = 1.959963984540054


# ------------------------------------------------------------------ rates


def wilson(k: int, n: int, z: float = Z95) -> tuple[float, float] | None:
    """The Wilson score interval of ``k`` successes in ``n`` trials (None when n is 0)."""
    if n == 0:
        return None
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def rate(k: int, n: int) -> dict[str, Any]:
    """``{rate, k, n, ci}``: a proportion with its 95% Wilson interval (rate None when n is 0)."""
    return {"rate": k / n if n else None, "k": k, "n": n, "ci": wilson(k, n)}


def flat(name: str, value: Mapping[str, Any]) -> dict[str, Any]:
    """A rate as ``name`` (the value), ``name_k``, ``name_n`` and ``name_ci`` keys, so callers that
    read ``metrics["SR"]`` get a number."""
    out = {name: value["rate"], f"{name}_n": value["n"], f"{name}_ci": value["ci"]}
    if "k" in value:
        out[f"{name}_k"] = value["k"]
    return out


def balanced(recalls: Mapping[str, Mapping[str, Any]]) -> dict[str, Any]:
    """Balanced accuracy over the classes present; its interval is the mean of the per-class
    Wilson bounds (conservative, and never zero-width like a normal approximation at 0 or 1)."""
    present = [r for r in recalls.values() if r["n"]]
    if not present:
        return {"rate": None, "n": 0, "ci": None}
    value = sum(r["rate"] for r in present) / len(present)
    lo = sum(r["ci"][0] for r in present) / len(present)
    hi = sum(r["ci"][1] for r in present) / len(present)
    return {"rate": value, "n": sum(r["n"] for r in present), "ci": (lo, hi)}


def latency_summary(values: Sequence[float], hz: float) -> dict[str, Any]:
    """Mean and median seconds of measured calls, ``f = 1 / mean`` and whether it meets ``hz``."""
    if not values:
        return {"L": None, "L_median": None, "f": None, "calls": 0, "meets_hz": None}
    mean = sum(values) / len(values)
    f = math.inf if mean <= 0 else 1.0 / mean
    return {"L": mean, "L_median": statistics.median(values), "f": f, "calls": len(values), "meets_hz": f >= hz}


def _mean(values: Iterable[float]) -> float | None:
    values = list(values)
    return sum(values) / len(values) if values else None


# ------------------------------------------------------------------ monitor


def monitor_class(decision: MonitorDecision) -> str:
    if not decision.adapt:
        return "none"
    return decision.kind if decision.kind in ("subtask", "path") else "unknown"


def cold_situation(situation: Situation) -> Situation:
    """The same moment with nothing computed yet (its greedy plans are built inside the monitor's
    call) and the planner's BFS and reachability caches emptied, so the measured latency is the
    monitor's own work from the state, never a result the labelling left behind."""
    from overcooked_pz.planning import bfs
    from overcooked_pz.tasks import reach

    bfs.search.cache_clear()
    reach._reach.cache_clear()
    s = situation
    return Situation(s.layout, s.state, s.goals, s.robot)


def monitor_rows(monitor: Monitor, frames: Sequence[Frame], labels: Sequence[oracle.Label]) -> list[dict[str, Any]]:
    """One row per frame: the true class, the predicted one, the measured latency (of a call on
    a :func:`cold_situation`): wall time, and the calling thread's CPU time (on a loaded machine
    the wall time includes waiting for a core; a 1-thread model runs in the calling thread)."""
    rows = []
    for frame, label in zip(frames, labels):
        situation = cold_situation(frame.situation)
        began = time.thread_time()
        decision, latency = timed(lambda s=situation: monitor.assess(s))
        cpu = time.thread_time() - began
        t, p = label.conflict or "none", monitor_class(decision)
        rows.append(
            {
                "id": frame.id,
                "layout": frame.layout_name,
                "truth": t,
                "pred": p,
                "ok": t == p,
                "latency_s": latency,
                "cpu_s": cpu,
            }
        )
    return rows


def monitor_summary(rows: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """SR_m (balanced accuracy), accuracy, per-class recall, precision/recall of "adapt", chance."""
    truth = [r["truth"] for r in rows]
    pred = [r["pred"] for r in rows]
    recall = {c: rate(sum(1 for t, p in zip(truth, pred) if t == c == p), truth.count(c)) for c in CLASSES}
    tp = sum(1 for t, p in zip(truth, pred) if t != "none" and p != "none")
    present = sum(1 for c in CLASSES if truth.count(c))
    return {
        **flat("SR", balanced(recall)),
        "chance": 1 / present if present else None,
        **flat("accuracy", rate(sum(1 for t, p in zip(truth, pred) if t == p), len(truth))),
        "class_recall": recall,
        **flat("precision", rate(tp, sum(1 for p in pred if p != "none"))),
        **flat("recall", rate(tp, sum(1 for t in truth if t != "none"))),
        **latency_summary([r["latency_s"] for r in rows], MONITOR_HZ),
        "L_cpu_median": statistics.median(cpu) if (cpu := [r["cpu_s"] for r in rows if "cpu_s" in r]) else None,
        "n": len(rows),
        "frames": list(rows),
    }


def evaluate_monitor(monitor: Monitor, frames: Sequence[Frame], labels: Sequence[oracle.Label]) -> dict[str, Any]:
    return monitor_summary(monitor_rows(monitor, frames, labels))


# ------------------------------------------------------------------ subtask adapter


def subtask_success(situation: Situation, robot_goal: Any, human_goal: Any) -> tuple[bool, str]:
    """Whether a proposed pair is valid for both agents and conflict-free (side and cost aside),
    and why not: the weakest condition of SR_sa, for training-time checks."""
    s = situation
    goals = list(s.goals)
    for agent, proposed in ((s.robot, robot_goal), (s.human, human_goal)):
        goal = s.goals[agent] if proposed is None else proposed
        if goal.target is None:
            goal = resolve_target(s.layout, s.state, agent, goal) or goal
        if goal != s.goals[agent] and goal not in valid_subtasks(s.layout, s.state, agent):
            return False, f"{'robot' if agent == s.robot else 'human'} subtask {goal} is not valid now"
        goals[agent] = goal
    conflict = subtasks_conflict(s.layout, s.state, goals[0], goals[1])
    return (conflict is None, "ok" if conflict is None else f"still conflicts: {conflict.kind}")


def subtask_judgement(
    situation: Situation, label: oracle.Label, robot_goal: Any, human_goal: Any, margin: float = 0.0
) -> dict[str, Any]:
    """``{ok, why, who, right_side, cost, regret}`` of a proposed goal pair (None: unchanged). A
    proposal without a target cell gets the agent's nearest matching one."""
    s = situation
    goals = list(s.goals)
    changed = []
    for agent, proposed in ((s.robot, robot_goal), (s.human, human_goal)):
        goal = s.goals[agent] if proposed is None else proposed
        if goal.target is None:  # "pickup dish" without a cell: the nearest matching one
            goal = resolve_target(s.layout, s.state, agent, goal) or goal
        who = "robot" if agent == s.robot else "human"
        if goal != s.goals[agent]:
            if goal not in valid_subtasks(s.layout, s.state, agent):
                return _verdict(False, f"{who} subtask {goal} is not valid now")
            changed.append("self" if agent == s.robot else "other")
        goals[agent] = goal
    if len(changed) != 1:
        return _verdict(False, "no goal changed" if not changed else "both goals changed")
    side = changed[0]
    right = label.who == "both" or side == label.who
    conflict = subtasks_conflict(s.layout, s.state, goals[0], goals[1])
    if conflict is not None:
        return _verdict(False, f"still conflicts: {conflict.kind}", side, right)
    cost = estimate_delivery_time(s.layout, s.state, (goals[0], goals[1]))
    best = label.plan.cost if label.plan is not None else math.inf
    regret = cost - best
    if not right:
        return _verdict(False, f"wrong side ({side}; oracle: {label.who})", side, right, cost, regret)
    if regret > margin:
        return _verdict(False, f"{regret:g} ticks over the best plan", side, right, cost, regret)
    return _verdict(True, "ok", side, right, cost, regret)


def _verdict(
    ok: bool,
    why: str,
    who: str | None = None,
    right: bool = False,
    cost: float | None = None,
    regret: float | None = None,
) -> dict[str, Any]:
    return {"ok": ok, "why": why, "who": who, "right_side": right, "cost": cost, "regret": regret}


def subtask_chance(situation: Situation, label: oracle.Label, margin: float = 0.0) -> tuple[float, float]:
    """(success, right side) of a uniformly random pick from the listed (side, subtask) candidates."""
    s = situation
    listed = subtask_candidates(s)
    if not listed:
        return 0.0, 0.0
    verdicts = [
        subtask_judgement(s, label, g if side == "robot" else None, g if side == "human" else None, margin)
        for side, g in listed
    ]
    return _mean(v["ok"] for v in verdicts) or 0.0, _mean(v["right_side"] for v in verdicts) or 0.0


def subtask_rows(
    adapter: SubtaskAdapter | None,
    frames: Sequence[Frame],
    labels: Sequence[oracle.Label],
    margin: float = 0.0,
    chance: Mapping[str, tuple[float, float]] | None = None,
) -> list[dict[str, Any]]:
    """One row per resolvable subtask-conflict frame. A model without an adapter keeps both
    goals, so it fails every such frame (and has no latency)."""
    rows = []
    for frame, label in zip(frames, labels):
        if label.conflict != "subtask" or not label.resolvable:
            continue
        base = {"id": frame.id, "layout": frame.layout_name}
        if chance is not None:
            base["chance"], base["chance_who"] = chance[frame.id]
        if adapter is None:
            rows.append({**base, **_verdict(False, "no subtask adapter"), "instruction": None})
            continue
        proposal: SubtaskProposal
        proposal, latency = timed(lambda f=frame: adapter.propose(f.situation))
        if proposal.failure:
            verdict = _verdict(False, f"failure: {proposal.failure}")
        else:
            verdict = subtask_judgement(frame.situation, label, proposal.robot_subtask, proposal.human_subtask, margin)
        rows.append({**base, **verdict, "latency_s": latency, "instruction": proposal.instruction})
    return rows


def adapter_summary(rows: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """SR with interval, who-accuracy, mean regret (over valid proposals), chance, latency."""
    n = len(rows)
    regrets = [r["regret"] for r in rows if r.get("regret") is not None and math.isfinite(r["regret"])]
    chance = [r["chance"] for r in rows if "chance" in r]
    chance_who = [r["chance_who"] for r in rows if "chance_who" in r]
    return {
        **flat("SR", rate(sum(1 for r in rows if r["ok"]), n)),
        **flat("who", rate(sum(1 for r in rows if r["right_side"]), n)),
        "regret": _mean(regrets),
        "regret_n": len(regrets),
        "chance": _mean(chance),
        "chance_who": _mean(chance_who),
        **latency_summary([r["latency_s"] for r in rows if "latency_s" in r], ADAPTER_HZ),
        "n": n,
        "frames": list(rows),
    }


def evaluate_subtask_adapter(
    adapter: SubtaskAdapter | None, frames: Sequence[Frame], labels: Sequence[oracle.Label], margin: float = 0.0
) -> dict[str, Any]:
    return adapter_summary(subtask_rows(adapter, frames, labels, margin))


# ------------------------------------------------------------------ path adapter


def path_judgement(
    situation: Situation, label: oracle.Label, choice: tuple[str, Any] | None, margin: float = 0.0
) -> dict[str, Any]:
    """Side and team cost of the first give-way chosen (``(adapting, cell)``), before the loop."""
    s = situation
    if choice is None:
        return _verdict(False, "no give-way chosen")
    adapting, cell = choice
    side = "self" if adapting == "robot" else "other"
    right = label.who == "both" or side == label.who
    agent = s.robot if adapting == "robot" else s.human
    plan = next((o for o in oracle.path_options(s, agent) if o.temp_cell == cell), None)
    if plan is None:
        return _verdict(False, f"{adapting} via {list(cell)} cannot clear the partner", side, right)
    assert label.plan is not None
    regret = plan.cost - label.plan.cost
    if not right:
        return _verdict(False, f"wrong side ({side}; oracle: {label.who})", side, right, plan.cost, regret)
    if regret > margin:
        return _verdict(False, f"{regret:g} team steps over the best plan", side, right, plan.cost, regret)
    return _verdict(True, "ok", side, right, plan.cost, regret)


class _Fixed:
    """A path adapter that always proposes one given plan (the chance computation's picks)."""

    def __init__(self, option: oracle.Option) -> None:
        self.option = option

    def propose(self, situation: Situation) -> PathProposal:
        return path_proposal(self.option)


def path_chance(
    situation: Situation, label: oracle.Label, reference: int | None, margin: float = 0.0, slack: int = STEP_SLACK
) -> tuple[float, float]:
    """(success, right side) of a uniformly random pick from the listed give-way plans, each pick
    rolled out in the closed loop with the oracle monitor."""
    listed = path_candidates(situation)
    if not listed:
        return 0.0, 0.0
    oks, rights = [], []
    for option in listed:
        loop = closed_loop(situation, OracleMonitor(), _Fixed(option), slack, reference=reference)
        verdict = path_judgement(situation, label, loop.choice, margin)
        oks.append(loop.success and verdict["ok"])
        rights.append(verdict["right_side"])
    return _mean(oks) or 0.0, _mean(rights) or 0.0


def path_rows(
    adapter: PathAdapter | None,
    monitor: Monitor | None,
    frames: Sequence[Frame],
    labels: Sequence[oracle.Label],
    margin: float = 0.0,
    slack: int = STEP_SLACK,
    references: Mapping[str, int | None] | None = None,
    chance: Mapping[str, tuple[float, float]] | None = None,
) -> list[dict[str, Any]]:
    """One closed-loop row per resolvable path-conflict frame (see the module docstring)."""
    driver = monitor if monitor is not None else OracleMonitor()
    rows = []
    for frame, label in zip(frames, labels):
        if label.conflict != "path" or not label.resolvable:
            continue
        base: dict[str, Any] = {"id": frame.id, "layout": frame.layout_name}
        if chance is not None:
            base["chance"], base["chance_who"] = chance[frame.id]
        reference = None if references is None else references.get(frame.id)
        result = closed_loop(frame.situation, driver, adapter, slack, reference=reference)
        verdict = path_judgement(frame.situation, label, result.choice, margin)
        if not result.success:
            verdict = {**verdict, "ok": False, "why": f"{result.why} ({result.limit} allowed); {verdict['why']}"}
        rows.append(
            {
                **base,
                **verdict,
                "steps": result.steps,
                "limit": result.limit,
                "adapter_calls": len(result.adapter_latencies),
                "adapter_latencies_s": list(result.adapter_latencies),
                "instruction": result.instructions[0] if result.instructions else None,
            }
        )
    return rows


def path_summary(rows: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """:func:`adapter_summary`, latency over every adapter call of every rollout."""
    flat = [dict(r) for r in rows]
    out = adapter_summary([{k: v for k, v in r.items() if k != "latency_s"} for r in flat])
    calls = [x for r in flat for x in r.get("adapter_latencies_s", [])]
    out.update(latency_summary(calls, ADAPTER_HZ))
    return out


def evaluate_path_adapter(
    adapter: PathAdapter | None, monitor: Monitor | None, *data: Sequence[Any], **options: Any
) -> dict[str, Any]:
    """:func:`path_summary` of :func:`path_rows` (frames, labels and its options)."""
    return path_summary(path_rows(adapter, monitor, *data, **options))
