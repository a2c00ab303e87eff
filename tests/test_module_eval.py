"""Module interfaces and their evaluation: the oracles score 100%, never-adapt fails every conflict."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from overcooked_pz.cli import main
from overcooked_pz.scenarios import oracle
from overcooked_pz.scenarios.evaluate import (
    closed_loop,
    evaluate_monitor,
    evaluate_path_adapter,
    evaluate_subtask_adapter,
    load_eval_config,
    markdown_table,
    radar_values,
)
from overcooked_pz.scenarios.frame import load_frames
from overcooked_pz.scenarios.modules import (
    ModuleConfigError,
    Monitor,
    NeverAdaptMonitor,
    OracleMonitor,
    OraclePathAdapter,
    OracleSubtaskAdapter,
    PathAdapter,
    PathProposal,
    SubtaskAdapter,
    make_module,
)

ROOT = Path(__file__).resolve().parents[1]
SETS = (ROOT / "scenarios" / "path_adaptation", ROOT / "scenarios" / "subtask_adaptation")


@pytest.fixture(scope="module")
def frames_and_labels():
    frames = [f for s in SETS for f in load_frames(s)]
    return frames, [oracle.label(f.situation, with_cbs=False) for f in frames]


def test_oracles_implement_the_protocols():
    assert isinstance(OracleMonitor(), Monitor) and isinstance(NeverAdaptMonitor(), Monitor)
    assert isinstance(OracleSubtaskAdapter(), SubtaskAdapter) and isinstance(OraclePathAdapter(), PathAdapter)


def test_oracle_modules_score_100(frames_and_labels):
    frames, labels = frames_and_labels
    m = evaluate_monitor(OracleMonitor(), frames, labels)
    assert m["SR"] == 1.0 and m["precision"] == 1.0 and m["recall"] == 1.0 and m["meets_hz"]
    sa = evaluate_subtask_adapter(OracleSubtaskAdapter(), frames, labels)
    assert sa["n"] == 20 and sa["SR"] == 1.0 and sa["who_accuracy"] == 1.0
    pa = evaluate_path_adapter(OraclePathAdapter(), OracleMonitor(), frames, labels)
    assert pa["n"] == 21 and pa["SR"] == 1.0 and pa["meets_hz"]


def test_never_adapt_fails_every_conflict_frame(frames_and_labels):
    frames, labels = frames_and_labels
    m = evaluate_monitor(NeverAdaptMonitor(), frames, labels)
    assert all(not row["ok"] for row in m["frames"] if row["truth"] != "none")
    assert m["recall"] == 0.0
    assert evaluate_subtask_adapter(None, frames, labels)["SR"] == 0.0
    pa = evaluate_path_adapter(None, NeverAdaptMonitor(), frames, labels)
    assert pa["n"] == 21 and all(not row["ok"] for row in pa["frames"])


def test_closed_loop_oracle_succeeds_never_deadlocks(frames_and_labels):
    frames, labels = frames_and_labels
    frame = next(f for f, lb in zip(frames, labels) if lb.type == "path_other")
    result = closed_loop(frame.situation, OracleMonitor(), OraclePathAdapter())
    assert result.success and result.steps <= result.limit and len(result.adapter_latencies) >= 1
    stuck = closed_loop(frame.situation, NeverAdaptMonitor(), None)
    assert not stuck.success and not stuck.adapter_latencies


class _BadAdapter:
    def propose(self, situation):
        return PathProposal(None, None, "", failure="could not parse")


def test_failed_proposals_count_as_failures(frames_and_labels):
    frames, labels = frames_and_labels
    pa = evaluate_path_adapter(_BadAdapter(), OracleMonitor(), frames, labels)
    assert pa["SR"] == 0.0


def test_make_module_registry_and_dotted_hook():
    assert isinstance(make_module("monitor", {"kind": "never"}), NeverAdaptMonitor)
    hooked = make_module("path_adapter", {"kind": "overcooked_pz.scenarios.modules:OraclePathAdapter"})
    assert isinstance(hooked, OraclePathAdapter)
    extra = {"monitor": {"mine": NeverAdaptMonitor}}
    assert isinstance(make_module("monitor", {"kind": "mine"}, extra), NeverAdaptMonitor)
    assert make_module("monitor", None) is None
    with pytest.raises(ModuleConfigError, match="unknown kind 'llm'"):
        make_module("monitor", {"kind": "llm"})
    with pytest.raises(ModuleConfigError, match="cannot import"):
        make_module("monitor", {"kind": "no_such_package.x:Y"})


def test_radar_values_normalise_to_thresholds():
    values = radar_values({"SR_m": 0.5, "SR_sa": None, "SR_pa": 1.0, "f_m": 5.0, "f_sa": 1.0, "f_pa": 0.25})
    assert values == [0.5, 0.0, 1.0, 0.5, 1.0, 0.5]


def test_evaluate_modules_writes_json_table_radar(tmp_path, capsys):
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
        ],
    }
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(config))
    out = tmp_path / "out"
    assert main(["evaluate-modules", str(path), "--out", str(out)]) == 0
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["models"]["oracle"]["all"]["path_adapter"]["SR"] == 1.0
    assert metrics["models"]["never"]["all"]["monitor"]["recall"] == 0.0
    table = (out / "table.md").read_text()
    for row in ("L_m", "L_sa", "L_pa", "SR_m", "SR_sa", "SR_pa"):
        assert f"| {row} |" in table
    assert "| metric | oracle | never |" in table
    assert (out / "radar.png").read_bytes()[:4] == b"\x89PNG"
    assert "SR_pa" in capsys.readouterr().out
    said = [json.loads(line) for line in (out / "instructions_oracle.jsonl").read_text().splitlines()]
    by_id = {row["id"]: row["instruction"] for row in said}
    path_00 = load_frames(SETS[0] / "path_00.yaml")[0]
    assert by_id["path_00"] == path_00.expected["instruction"]  # what the study shows for this model
    assert not (out / "instructions_never.jsonl").exists()  # no adapters, nothing said


def test_shipped_config_loads():
    config = load_eval_config(ROOT / "configs" / "modules_oracle.yaml")
    assert [m.name for m in config.models] == ["oracle", "never"]
    assert [len(s.frames) for s in config.sets][:2] == [21, 20]


def test_bad_config_names_the_key(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump({"sets": [str(SETS[0])], "models": [{"name": "x", "monitr": {"kind": "oracle"}}]}))
    with pytest.raises(Exception, match="unknown key 'monitr'"):
        load_eval_config(path)


def test_markdown_table_marks_slow_modules():
    results = {
        "models": {
            "slow": {"all": {"monitor": {"L": 0.5, "SR": 0.9, "f": 2.0}, "subtask_adapter": None, "path_adapter": None}}
        }
    }
    table = markdown_table(results)
    assert "below 10 Hz" in table and "90.0%" in table


def test_subtask_success_resolves_missing_targets(frames_and_labels):
    from overcooked_pz.scenarios.evaluate import subtask_success
    from overcooked_pz.tasks import Subtask

    frames, labels = frames_and_labels
    frame, label = next((f, lb) for f, lb in zip(frames, labels) if lb.type == "subtask_other" and lb.plan.goals)
    s = frame.situation
    human = label.plan.goals[s.human]
    assert subtask_success(s, None, human)[0]
    if human.kind in ("pickup_onion", "pickup_tomato", "pickup_dish"):
        assert subtask_success(s, None, Subtask(human.kind))[0]
    assert not subtask_success(s, None, None)[0]
