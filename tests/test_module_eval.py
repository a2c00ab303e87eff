"""Module metrics that measure the decision: the oracle scores 100%, trivial choosers and
never-adapt do not, chance levels and intervals are shown, latencies are real calls."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml

from overcooked_pz.adaptation.evaluate.closed_loop import ADAPTER_EVERY, MONITOR_HZ, closed_loop, reference_steps
from overcooked_pz.adaptation.evaluate.config import EvalConfigError, load_eval_config
from overcooked_pz.adaptation.evaluate.metrics import (
    adapter_summary,
    evaluate_monitor,
    evaluate_path_adapter,
    evaluate_subtask_adapter,
    path_chance,
    path_rows,
    path_summary,
    subtask_chance,
    subtask_judgement,
    subtask_rows,
    subtask_success,
    wilson,
)
from overcooked_pz.adaptation.evaluate.report import markdown_table, radar_values, report_markdown
from overcooked_pz.adaptation.evaluate.run import run_evaluation
from overcooked_pz.adaptation.frame import frame_from_dict, load_frames
from overcooked_pz.adaptation.interfaces import (
    ModuleConfigError,
    Monitor,
    MonitorDecision,
    NeverAdaptMonitor,
    OracleMonitor,
    OraclePathAdapter,
    OracleSubtaskAdapter,
    PathAdapter,
    PathProposal,
    SubtaskAdapter,
    make_module,
)
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.proposals import RULES, TRIVIAL_KINDS, TrivialPathAdapter, TrivialSubtaskAdapter
from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate
from overcooked_pz.adaptation.views import path_candidates
from overcooked_pz.cli import main

ROOT = Path(__file__).resolve().parents[1]
SETS = (ROOT / "scenarios" / "path_adaptation", ROOT / "scenarios" / "subtask_adaptation")
HELD_OUT = ("monta_18", "monta_24")


@pytest.fixture(scope="module")
def frames_and_labels():
    frames = [f for s in SETS for f in load_frames(s)]
    return frames, [oracle.label(f.situation, with_cbs=False) for f in frames]


@pytest.fixture(scope="module")
def held_out():
    """A balanced generated set on the held-out layouts, with each frame's chance and reference."""
    data = generate(GenerateConfig(n=70, seed=0, split=(1.0, 0.0, 0.0), layouts=HELD_OUT)).frames["train"]
    frames = [frame_from_dict(d) for d in data]
    labels = [oracle.label(f.situation, with_cbs=False) for f in frames]
    refs = {f.id: reference_steps(f.situation) for f, lb in zip(frames, labels) if lb.conflict == "path"}
    return frames, labels, refs


def test_oracles_implement_the_protocols():
    for module, protocol in (
        (OracleMonitor(), Monitor),
        (NeverAdaptMonitor(), Monitor),
        (OracleSubtaskAdapter(), SubtaskAdapter),
        (OraclePathAdapter(), PathAdapter),
        (TrivialSubtaskAdapter("first"), SubtaskAdapter),
        (TrivialPathAdapter("first"), PathAdapter),
    ):
        assert isinstance(module, protocol), module


def test_oracle_modules_score_100(frames_and_labels):
    frames, labels = frames_and_labels
    m = evaluate_monitor(OracleMonitor(), frames, labels)
    assert (m["SR"], m["precision"], m["recall"]) == (1.0, 1.0, 1.0)
    assert m["meets_hz"]
    sa = evaluate_subtask_adapter(OracleSubtaskAdapter(), frames, labels)
    assert (sa["n"], sa["SR"], sa["who"], sa["regret"]) == (20, 1.0, 1.0, 0.0)
    pa = evaluate_path_adapter(OraclePathAdapter(), OracleMonitor(), frames, labels)
    assert (pa["n"], pa["SR"], pa["who"], pa["regret"]) == (21, 1.0, 1.0, 0.0)


def test_oracle_scores_100_on_the_held_out_set(held_out):
    frames, labels, refs = held_out
    sa = adapter_summary(subtask_rows(OracleSubtaskAdapter(), frames, labels))
    pa = path_summary(path_rows(OraclePathAdapter(), None, frames, labels, references=refs))
    assert (sa["SR"], sa["n"]) == (1.0, 30)
    assert (pa["SR"], pa["n"]) == (1.0, 30)


@pytest.mark.parametrize("rule", RULES)
def test_trivial_choosers_score_clearly_below_the_oracle(held_out, frames_and_labels, rule):
    frames, labels, refs = held_out
    curated, curated_labels = frames_and_labels
    sa = adapter_summary(subtask_rows(TrivialSubtaskAdapter(rule), frames + curated, labels + curated_labels))
    pa = path_summary(path_rows(TrivialPathAdapter(rule), None, frames, labels, references=refs))
    pa_curated = evaluate_path_adapter(TrivialPathAdapter(rule), None, curated, curated_labels)
    assert sa["SR"] <= 0.8, sa["SR"]
    assert pa["SR"] <= 0.8, pa["SR"]
    assert pa_curated["SR"] <= 0.8, pa_curated["SR"]


def test_chance_levels_are_the_mean_pick_success(held_out):
    frames, labels, refs = held_out
    frame, label = next((f, lb) for f, lb in zip(frames, labels) if lb.type == "path_self")
    listed = path_candidates(frame.situation)
    success, right = path_chance(frame.situation, label, refs[frame.id])
    assert 0 < success < 1, (success, len(listed))  # one listed plan is the best, one cannot clear
    assert right == sum(o.adapting == "robot" for o in listed) / len(listed)
    frame, label = next((f, lb) for f, lb in zip(frames, labels) if lb.conflict == "subtask")
    success, _ = subtask_chance(frame.situation, label)
    assert 0 < success < 1


def test_wilson_interval_matches_the_formula():
    assert wilson(5, 10) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    assert wilson(0, 10) == pytest.approx((0.0, 0.2775), abs=1e-4)
    assert wilson(10, 10) == pytest.approx((0.7225, 1.0), abs=1e-4)
    assert wilson(0, 0) is None


def test_subtask_success_needs_the_oracles_side_and_cost(frames_and_labels):
    frames, labels = frames_and_labels
    frame, label = next((f, lb) for f, lb in zip(frames, labels) if lb.type == "subtask_other")
    s = frame.situation
    best = label.plan.goals[s.human]
    assert subtask_judgement(s, label, None, best)["ok"]
    wrong = next(o for o in label.alternatives if o.adapting == "robot")  # valid, conflict-free, wrong side
    verdict = subtask_judgement(s, label, wrong.goals[s.robot], None)
    assert not verdict["ok"]
    assert verdict["why"].startswith("wrong side")
    assert subtask_success(s, wrong.goals[s.robot], None)[0]  # the old, weaker rule accepted it
    worse = [o for o in label.alternatives if o.adapting == "human" and o.cost > label.plan.cost]
    if worse:
        verdict = subtask_judgement(s, label, None, worse[0].goals[s.human])
        assert verdict["regret"] == worse[0].cost - label.plan.cost
        assert not verdict["ok"]
        assert subtask_judgement(s, label, None, worse[0].goals[s.human], margin=verdict["regret"])["ok"]
    assert subtask_judgement(s, label, None, None)["why"] == "no goal changed"


def test_never_adapt_fails_every_conflict_frame(frames_and_labels):
    frames, labels = frames_and_labels
    m = evaluate_monitor(NeverAdaptMonitor(), frames, labels)
    assert not any(row["ok"] for row in m["frames"] if row["truth"] != "none")
    assert m["recall"] == 0.0
    never_sa = make_module("subtask_adapter", {"kind": "never"}, TRIVIAL_KINDS)
    assert evaluate_subtask_adapter(never_sa, frames, labels)["SR"] == 0.0
    never_pa = make_module("path_adapter", {"kind": "never"}, TRIVIAL_KINDS)
    pa = evaluate_path_adapter(never_pa, NeverAdaptMonitor(), frames, labels)
    assert pa["n"] == 21
    assert not any(row["ok"] for row in pa["frames"])


def test_closed_loop_oracle_succeeds_never_deadlocks(frames_and_labels):
    frames, labels = frames_and_labels
    frame = next(f for f, lb in zip(frames, labels) if lb.type == "path_other")
    result = closed_loop(frame.situation, OracleMonitor(), OraclePathAdapter())
    assert result.success
    assert result.steps == result.limit - 2  # the oracle sets the limit: its makespan + 2
    assert result.choice[0] == "human"
    stuck = closed_loop(frame.situation, NeverAdaptMonitor(), None)
    assert not stuck.success
    assert not stuck.adapter_latencies


class _BadAdapter:
    def __init__(self) -> None:
        self.calls = 0

    def propose(self, situation):
        self.calls += 1
        return PathProposal(None, None, "", failure="could not parse")


def test_failed_proposals_fail_and_are_retried_on_the_adapters_clock(frames_and_labels):
    frames, labels = frames_and_labels
    bad = _BadAdapter()
    pa = evaluate_path_adapter(bad, OracleMonitor(), frames, labels)
    assert pa["SR"] == 0.0
    most = sum(r["limit"] // ADAPTER_EVERY + 1 for r in pa["frames"])
    assert bad.calls <= most


class _CountingMonitor:
    def __init__(self) -> None:
        self.calls = 0

    def assess(self, situation):
        self.calls += 1
        return MonitorDecision(False)


def test_every_frame_is_called_once_per_model_no_cached_second_pass(tmp_path):
    counting = _CountingMonitor()
    config = {"sets": [str(SETS[1])], "models": [{"name": "count", "monitor": {"kind": "counting"}}]}
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(config))
    loaded = load_eval_config(path, registry={"monitor": {"counting": lambda: counting}})
    results = run_evaluation(loaded)
    assert counting.calls == 20
    assert (
        results["models"]["count"]["training_layouts"]["monitor"]["calls"]
        + results["models"]["count"]["held_out"]["monitor"]["calls"]
        == 20
    )


def test_make_module_registry_trivial_kinds_and_dotted_hook():
    assert isinstance(make_module("monitor", {"kind": "never"}), NeverAdaptMonitor)
    hooked = make_module("path_adapter", {"kind": "overcooked_pz.adaptation.interfaces:OraclePathAdapter"})
    assert isinstance(hooked, OraclePathAdapter)
    for rule in RULES:
        assert make_module("path_adapter", {"kind": rule}, TRIVIAL_KINDS).rule == rule
        assert make_module("subtask_adapter", {"kind": rule, "seed": 3}, TRIVIAL_KINDS).seed == 3
    extra = {"monitor": {"mine": NeverAdaptMonitor}}
    assert isinstance(make_module("monitor", {"kind": "mine"}, extra), NeverAdaptMonitor)
    assert make_module("monitor", None) is None
    with pytest.raises(ModuleConfigError, match="unknown kind 'llm'"):
        make_module("monitor", {"kind": "llm"})
    with pytest.raises(ModuleConfigError, match="cannot import"):
        make_module("monitor", {"kind": "no_such_package.x:Y"})
    with pytest.raises(ModuleConfigError, match="unknown rule 'best'"):
        TrivialPathAdapter("best")


def test_radar_values_put_frequencies_on_a_log_scale_around_the_target():
    # targets 7 Hz (monitor) and 0.5 Hz (adapters): a tenth at the centre, the target at 0.25, 1000x at the rim
    values = radar_values({"SR_m": 0.5, "SR_sa": None, "SR_pa": 1.0, "f_m": 70.0, "f_sa": 0.05, "f_pa": 5e6})
    assert values == [0.5, 0.0, 1.0, pytest.approx(0.5), pytest.approx(0.0), 1.0]


def test_evaluate_modules_writes_held_out_table_with_chance_and_intervals(tmp_path, capsys):
    config = {
        "sets": [str(SETS[0]), {"name": "subtasks", "path": str(SETS[1]), "limit": 6}],
        "models": [
            {
                "name": "oracle",
                "monitor": {"kind": "oracle"},
                "subtask_adapter": {"kind": "oracle"},
                "path_adapter": {"kind": "oracle"},
            },
            {"name": "never", "monitor": {"kind": "never"}},
            {"name": "first", "subtask_adapter": {"kind": "first"}, "path_adapter": {"kind": "first"}},
        ],
    }
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(config))
    out = tmp_path / "out"
    assert main(["evaluate-modules", str(path), "--out", str(out)]) == 0
    metrics = json.loads((out / "metrics.json").read_text())
    oracle_held = metrics["models"]["oracle"]["held_out"]
    assert oracle_held["path_adapter"]["SR"] == 1.0
    assert oracle_held["path_adapter"]["n"] == 6  # curated path frames on monta_18/monta_24 only
    assert metrics["models"]["oracle"]["training_layouts"]["path_adapter"]["n"] == 15
    assert metrics["models"]["never"]["held_out"]["subtask_adapter"] is None
    table = (out / "table.md").read_text()
    assert "### Modules on held-out layouts" in table
    assert "### Modules on frames on training layouts" in table
    assert "| chance (uniform pick) |" in table
    never_row = next(line for line in table.splitlines() if line.startswith("| never |"))
    assert never_row.split(" | ")[3:5] == ["-", "-"]  # monitor only: no SR_sa, SR_pa
    assert "e-0" not in table  # no raw floats such as 2.36e-05
    assert " n=6" in table
    assert (out / "radar.png").read_bytes()[:4] == b"\x89PNG"
    assert "SR_pa" in capsys.readouterr().out
    said = [json.loads(line) for line in (out / "instructions_oracle.jsonl").read_text().splitlines()]
    by_id = {row["id"]: row["instruction"] for row in said}
    path_02 = load_frames(SETS[0] / "path_02.yaml")[0]
    assert by_id["path_02"] == path_02.expected["instruction"]  # what the study shows for this model
    assert not (out / "instructions_never.jsonl").exists()  # no adapters, nothing said


def test_shipped_configs_load():
    config = load_eval_config(ROOT / "configs" / "modules_oracle.yaml")
    assert [m.name for m in config.models][:2] == ["oracle", "never"]
    assert [len(s.frames) for s in config.sets][:2] == [21, 20]
    assert config.held_out_layouts == HELD_OUT
    smol = yaml.safe_load((ROOT / "configs" / "modules_smollm2.yaml").read_text())
    assert {m["name"] for m in smol["models"]} >= {"smollm2-options", "smollm2-free-text"}


def test_bad_config_names_the_key(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump({"sets": [str(SETS[0])], "models": [{"name": "x", "monitr": {"kind": "oracle"}}]}))
    with pytest.raises(EvalConfigError, match=re.escape("c.yaml: models[0].monitr: unknown field; did you mean 'monitor'?")):
        load_eval_config(path)
    path.write_text(yaml.safe_dump({"sets": [str(SETS[0])], "models": [{"name": "x"}], "margin": -1}))
    with pytest.raises(EvalConfigError, match="c.yaml: margin: expected a non-negative number, got -1"):
        load_eval_config(path)


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"sets": [{"generate": {"n": "lots"}}]}, "sets[0].generate.n: expected a positive integer, got 'lots'"),
        ({"sets": [{"generate": {"n": 10**12}}]}, "sets[0].generate.n: at most 100000 (frames per generated set"),
        ({"sets": [{"name": "x"}]}, "sets[0]: needs exactly one of 'path' (frame files) or 'generate' ({n, seed})"),
        ({"sets": [{"path": "a", "limit": 0}]}, "sets[0].limit: expected a positive integer, got 0"),
        ({"sets": []}, "sets: expected a non-empty list, got []"),
        ({"sets": [str(SETS[0])], "models": [{"name": "x", "monitor": {"kind": "oracl"}}]}, "models[0].monitor.kind: unknown kind 'oracl'"),
        ({"sets": ["a"], "models": [{"nam": "x"}]}, "models[0].nam: unknown field; did you mean 'name'?"),
        ({"sets": ["a"], "step_slack": True}, "step_slack: expected an integer in [0, 100000], got True"),
        ({"sets": ["a"], "setts": 1}, "setts: unknown field; did you mean 'sets'?"),
    ],
)
def test_eval_config_errors_are_one_line_naming_the_field(tmp_path: Path, data: dict, message: str) -> None:
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump({"models": [{"name": "x"}], **data}))
    with pytest.raises(EvalConfigError, match="^" + re.escape(f"{path}: {message}")):
        load_eval_config(path)


def test_module_parameters_are_checked_against_the_constructor_types() -> None:
    from overcooked_pz.adaptation.interfaces import ModuleConfigError, make_module

    def factory(threshold: float = 0.5) -> object:
        return object()

    with pytest.raises(ModuleConfigError, match=re.escape("monitor.threshold: expected a number, got 'lots'")):
        make_module("monitor", {"kind": "mine", "threshold": "lots"}, {"monitor": {"mine": factory}})


def test_markdown_table_marks_slow_modules_and_shows_units():
    monitor = {
        "SR": 0.9,
        "SR_n": 10,
        "SR_ci": (0.6, 0.98),
        "L": 0.5,
        "f": 2.0,
        "meets_hz": False,
        "class_recall": {c: {"rate": None, "n": 0, "ci": None} for c in ("none", "subtask", "path")},
    }
    results = {
        "settings": {"held_out_layouts": list(HELD_OUT)},
        "models": {
            "slow": {"protocol": "-", "held_out": {"monitor": monitor, "subtask_adapter": None, "path_adapter": None}}
        },
    }
    table = markdown_table(results)
    assert f"500.0 ms (2 Hz, below {MONITOR_HZ:g} Hz)" in table
    assert "90.0% [60.0, 98.0] n=10" in table
    assert report_markdown({**results, "models": {"slow": {**results["models"]["slow"], "training_layouts": {}}}})


class _WaitingMonitor:
    """Waits (no CPU) before answering: its wall time is the wait, its CPU time nearly none."""

    def assess(self, situation):  # noqa: ANN001, ANN201
        import time

        time.sleep(0.03)
        return MonitorDecision(False, None, 0.03)


def test_monitor_rows_time_cpu_apart_from_waiting(frames_and_labels) -> None:  # noqa: ANN001
    from overcooked_pz.adaptation.evaluate.metrics import monitor_rows

    frames, labels = frames_and_labels
    row = monitor_rows(_WaitingMonitor(), frames[:1], labels[:1])[0]
    assert row["latency_s"] >= 0.03
    assert row["cpu_s"] < 0.015, "a call's CPU time leaves out the time it waited"
