"""Frames, oracle labels, curated sets, the generator, text views and the scenarios CLI."""

from __future__ import annotations

import json
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest
import yaml

from overcooked_pz.cli import main
from overcooked_pz.layout import load_layout
from overcooked_pz.planning import best_adaptation
from overcooked_pz.rules import initial_state
from overcooked_pz.scenarios import oracle, views
from overcooked_pz.scenarios.frame import FrameError, Situation, frame_from_dict, load_frame, load_frames, save_frame
from overcooked_pz.scenarios.generate import GenerateConfig, generate, quotas, split_layouts, write_set
from overcooked_pz.tasks import Subtask

ROOT = Path(__file__).resolve().parents[1]
PATH_SET = ROOT / "scenarios" / "path_adaptation"
SUBTASK_SET = ROOT / "scenarios" / "subtask_adaptation"
SMALL_LAYOUTS = ("monta_17", "monta_18", "monta_21", "monta_24")


@pytest.fixture(scope="module")
def path_frames():
    return load_frames(PATH_SET)


@pytest.fixture(scope="module")
def subtask_frames():
    return load_frames(SUBTASK_SET)


@pytest.fixture(scope="module")
def small_set():
    return generate(GenerateConfig(n=42, seed=5, split=(0.5, 0.25, 0.25), layouts=SMALL_LAYOUTS))


# ------------------------------------------------------------------ curated sets


def test_curated_path_set_mix_and_labels(path_frames):
    assert [f.id for f in path_frames] == [f"path_{k:02d}" for k in range(21)]
    labels = [oracle.label(f.situation) for f in path_frames]
    for frame, label in zip(path_frames, labels):
        assert label.summary() == dict(frame.expected), frame.id
    assert Counter(lb.type for lb in labels) == {"path_other": 4, "path_self": 4, "path_both": 13}
    assert len({f.layout_name for f in path_frames}) >= 5


def test_curated_subtask_set_mix_and_labels(subtask_frames):
    assert len(subtask_frames) == 20
    labels = [oracle.label(f.situation) for f in subtask_frames]
    for frame, label in zip(subtask_frames, labels):
        assert label.summary() == dict(frame.expected), frame.id
    assert Counter(lb.type for lb in labels) == {"subtask_other": 7, "subtask_self": 7, "subtask_both": 6}
    assert [labels[k].who for k in (0, 2, 3)] == ["other", "self", "both"]


def test_path_labels_agree_with_best_adaptation_and_cbs(path_frames):
    for frame in path_frames:
        s = frame.situation
        label = oracle.label(s)
        best = best_adaptation(s.layout, s.paths)
        who = {s.robot: "self", s.human: "other", "both": "both"}[best.agent]
        assert label.who == who, frame.id
        assert label.plan.cost == min(c for c in best.team_costs if c is not None)
        assert label.cbs_cost is not None and label.cbs_cost <= label.plan.cost
        assert all(not o.cells or o.cost >= label.plan.cost for o in label.alternatives)


def test_instructions_use_the_papers_forms(path_frames, subtask_frames):
    for frame in path_frames:
        label = oracle.label(frame.situation, with_cbs=False)
        x, y = label.intent["cell"]
        if label.who == "other":
            assert label.instruction == f"Could you adapt to location [{x}, {y}]?"
        else:
            assert label.instruction == f"I will adapt to location [{x}, {y}]"
    for frame in subtask_frames:
        label = oracle.label(frame.situation, with_cbs=False)
        assert label.instruction.startswith("Please " if label.who == "other" else "I will ")
        assert label.intent["action"] == "change_subtask"


def test_no_adaptation_label(small_set):
    data = next(f for f in small_set.frames["train"] if f["expected"]["type"] == "no_adapt")
    label = oracle.label(frame_from_dict(data).situation)
    assert not label.adapt and label.who is None and label.plan is None
    assert label.instruction == "No adaptation" and label.intent == {"action": "none"}


# ------------------------------------------------------------------ frame files


def _frame_dict(**changes):
    data = yaml.safe_load((PATH_SET / "path_00.yaml").read_text())
    data.update(changes)
    return data


@pytest.mark.parametrize(
    ("change", "field", "value"),
    [
        ({"layout": "no_such_kitchen"}, "layout", "no_such_kitchen"),
        (
            {"goals": [{"kind": "juggle", "target": [1, 1]}, {"kind": "pickup_dish", "target": [0, 0]}]},
            "goals[0].kind",
            "juggle",
        ),
        ({"robot": 3}, "robot", "3"),
    ],
)
def test_frame_errors_name_file_field_value(tmp_path, change, field, value):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(_frame_dict(**change)))
    with pytest.raises(FrameError) as err:
        load_frame(path)
    message = str(err.value)
    assert str(path) in message and field in message and value in message


def test_frame_error_player_off_floor(tmp_path):
    data = _frame_dict()
    data["state"]["players"][0]["position"] = [0, 0]
    path = tmp_path / "off.json"
    path.write_text(json.dumps(data))
    with pytest.raises(FrameError, match=r"off\.json: state\.players\[0\]\.position: \[0, 0\] is not a floor cell"):
        load_frame(path)


def test_frame_error_goal_target_not_matching_feature(tmp_path):
    frame = load_frame(PATH_SET / "path_00.yaml")
    floor_cell = sorted(frame.layout.floor)[0]
    data = _frame_dict()
    data["goals"][1] = {"kind": "pot_ingredient", "target": list(floor_cell)}
    with pytest.raises(FrameError, match=r"goals\[1\]\.target: .* not a 'P' cell as pot_ingredient needs"):
        frame_from_dict(data, "mine.yaml")


def test_frame_round_trip(tmp_path, path_frames):
    frame = path_frames[0]
    for suffix in (".yaml", ".json"):
        again = load_frame(save_frame(frame, tmp_path / f"f{suffix}"))
        assert again.goals == frame.goals and again.state == frame.state and again.id == frame.id


def test_situation_from_game_infers_goals():
    layout = load_layout("monta_21")
    s = Situation.from_game(layout, initial_state(layout), goals={0: Subtask("pickup_onion", layout.locations("O")[0])})
    assert s.goals[0].kind == "pickup_onion" and s.goals[1] is not None and s.human == 1


# ------------------------------------------------------------------ generator


def test_generator_is_seeded_balanced_and_split_by_layout(small_set):
    again = generate(GenerateConfig(n=42, seed=5, split=(0.5, 0.25, 0.25), layouts=SMALL_LAYOUTS))
    assert again.frames == small_set.frames
    m = small_set.manifest
    assert set(m["layouts"]["train"]).isdisjoint(m["layouts"]["test"])
    assert set(m["layouts"]["val"]).isdisjoint(m["layouts"]["test"]) and set(m["layouts"]["train"]).isdisjoint(
        m["layouts"]["val"]
    )
    want = quotas(42, (0.5, 0.25, 0.25))
    for split, frames in small_set.frames.items():
        assert Counter(f["expected"]["type"] for f in frames) == Counter(want[split])
        assert {f["layout"] for f in frames} <= set(m["layouts"][split])
        for data in frames[:5]:
            frame = frame_from_dict(data)
            assert oracle.label(frame.situation, with_cbs=False).type == data["expected"]["type"]
    other = generate(GenerateConfig(n=42, seed=6, split=(0.5, 0.25, 0.25), layouts=SMALL_LAYOUTS))
    assert other.frames != small_set.frames


def test_write_set_and_manifest(tmp_path, small_set):
    root = write_set(small_set, tmp_path / "gen")
    manifest = json.loads((root / "manifest.json").read_text())
    assert manifest["totals"] == {s: len(small_set.frames[s]) for s in ("train", "val", "test")}
    assert len(load_frames(root / "test")) == manifest["totals"]["test"]


def test_split_layouts_disjoint_and_nonempty():
    import random

    names = [f"l{k}" for k in range(12)]
    out = split_layouts(names, (0.7, 0.15, 0.15), random.Random(0))
    assert sorted(out["train"] + out["val"] + out["test"]) == sorted(names)
    assert all(out[s] for s in out)


# ------------------------------------------------------------------ views


def test_views_are_short_and_carry_paths(path_frames, subtask_frames):
    for frame in path_frames + subtask_frames:
        s = frame.situation
        text = views.monitor_view(s)
        assert len(text.split()) < 350, frame.id
        for cells in s.paths:
            assert " ".join(f"({x},{y})" for x, y in cells) in text
        assert "a" in views.grid_lines(s)[1 + s.state.players[s.robot].position[1]]
    frame = path_frames[0]
    pv = views.path_view(frame.situation)
    assert "1. " in pv and "steps" in pv and len(pv.split()) < 450
    sv = views.subtask_view(subtask_frames[0].situation)
    assert "Your subtasks: 1. " in sv and "Recipe book" in sv and "Pot (" in sv and len(sv.split()) < 500


# ------------------------------------------------------------------ CLI


def test_scenarios_show_writes_png(tmp_path):
    out = tmp_path / "frame.png"
    cmd = [
        sys.executable,
        "-m",
        "overcooked_pz",
        "scenarios",
        "show",
        str(PATH_SET / "path_00.yaml"),
        "--out",
        str(out),
    ]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_scenarios_label_and_list(capsys):
    assert main(["scenarios", "label", str(SUBTASK_SET / "subtask_00.yaml")]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["type"] == "subtask_other" and data["instruction"].startswith("Please")
    assert main(["scenarios", "list", str(PATH_SET)]) == 0
    out = capsys.readouterr().out
    assert "path_20" in out and "path_both" in out and "Blue:" in out


def test_scenarios_cli_error_is_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(_frame_dict(layout="nope")))
    assert main(["scenarios", "label", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "layout" in err and "nope" in err
