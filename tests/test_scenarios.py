"""Frames, oracle labels, curated sets, the generator, text views and the scenarios CLI."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest
import yaml

from overcooked_pz.adaptation import views
from overcooked_pz.adaptation.frame import FrameError, Situation, frame_from_dict, load_frame, load_frames, save_frame
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.sets.dedup import curated_keys, near_key
from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate, quotas, split_layouts, write_set
from overcooked_pz.cli import main
from overcooked_pz.layout import load_layout
from overcooked_pz.planning import best_adaptation, first_collision
from overcooked_pz.rules import initial_state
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
    assert Counter(lb.type for lb in labels) == {"path_other": 4, "path_self": 3, "path_both": 14}
    assert len({f.layout_name for f in path_frames}) >= 5


def test_path_01_is_path_both_once_the_human_avoids_the_robots_final_cell(path_frames):
    """The human can give way at team cost 6 (CBS 6 too); a partner-blind BFS leg through the
    robot's final cell used to hide that plan and label the frame path_self."""
    label = oracle.label(path_frames[1].situation)
    assert label.type == "path_both"
    best = {o.adapting: o.cost for o in reversed(label.alternatives)}
    assert best == {"robot": 6, "human": 6}
    assert label.cbs_cost == 6


def test_finished_agent_steps_aside_instead_of_blocking_its_goal():
    """The old path_00: the human finishes first and would stand on the robot's way for ever; a
    real agent moves on after its interact, so there is no conflict."""
    data = yaml.safe_load((ROOT / "tests" / "data" / "finished_agent_frame.yaml").read_text())
    s = frame_from_dict(data).situation
    assert first_collision(*s.paths) is not None  # standing for ever, the paths would collide
    human = oracle.expected_paths(s)[1]
    assert human[: len(s.paths[1])] == s.paths[1]  # its own path first, interact included
    assert len(human) > len(s.paths[1])  # then it steps aside
    assert oracle.label(s).type == "no_adapt"


def test_curated_subtask_frames_are_well_posed(subtask_frames):
    for frame in subtask_frames:
        assert oracle.ill_posed(frame.situation) is None, frame.id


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
        assert label.cbs_cost is not None, frame.id
        assert label.cbs_cost <= label.plan.cost, frame.id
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
    assert (label.adapt, label.who, label.plan) == (False, None, None)
    assert (label.instruction, dict(label.intent)) == ("No adaptation", {"action": "none"})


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
    with pytest.raises(FrameError, match=re.escape(field)) as err:
        load_frame(path)
    message = str(err.value)
    assert message.startswith(f"{path}: {field}: ")
    assert value in message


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
        assert (again.id, again.goals, again.state) == (frame.id, frame.goals, frame.state)
        assert "layout_data" not in again.to_dict()  # a shipped layout is named, not embedded


def test_frames_on_a_users_own_kitchen_load_back_anywhere(tmp_path, monkeypatch):
    kitchen = tmp_path / "my_layouts" / "mine.yaml"
    kitchen.parent.mkdir()
    kitchen.write_text("name: mine\ngrid: |\n  XXPXX\n  O1  X\n  X  2D\n  XXSXX\n")
    monkeypatch.chdir(tmp_path)
    made = generate(GenerateConfig(n=7, seed=0, split=(1.0, 0.0, 0.0), layouts=("my_layouts/mine.yaml",)))
    root = write_set(made, tmp_path / "out")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    kitchen.unlink()  # not even the layout file is needed any more
    frames = load_frames(root / "train")
    assert {f.layout_name for f in frames} == {"mine"}
    assert len(frames) == 7


def test_situation_from_game_infers_goals():
    layout = load_layout("monta_21")
    s = Situation.from_game(layout, initial_state(layout), goals={0: Subtask("pickup_onion", layout.locations("O")[0])})
    assert s.goals[0].kind == "pickup_onion"
    assert s.goals[1] is not None
    assert s.human == 1


# ------------------------------------------------------------------ generator


@pytest.mark.slow
def test_generator_is_seeded_balanced_and_split_by_layout(small_set):
    again = generate(GenerateConfig(n=42, seed=5, split=(0.5, 0.25, 0.25), layouts=SMALL_LAYOUTS))
    assert again.frames == small_set.frames
    m = small_set.manifest
    assert set(m["layouts"]["train"]).isdisjoint(m["layouts"]["test"])
    assert set(m["layouts"]["val"]).isdisjoint(m["layouts"]["test"])
    assert set(m["layouts"]["train"]).isdisjoint(m["layouts"]["val"])
    want = quotas(42, (0.5, 0.25, 0.25))
    for split, frames in small_set.frames.items():
        assert Counter(f["expected"]["type"] for f in frames) == Counter(want[split])
        assert {f["layout"] for f in frames} <= set(m["layouts"][split])
        for data in frames[:5]:
            frame = frame_from_dict(data)
            assert oracle.label(frame.situation, with_cbs=False).type == data["expected"]["type"]
    other = generate(GenerateConfig(n=42, seed=6, split=(0.5, 0.25, 0.25), layouts=SMALL_LAYOUTS))
    assert other.frames != small_set.frames


@pytest.mark.slow
def test_generator_rejects_ill_posed_frames_and_evaluation_duplicates(small_set):
    for frames in small_set.frames.values():
        for data in frames:
            assert oracle.ill_posed(frame_from_dict(data).situation) is None, data["id"]
    taken = frame_from_dict(small_set.frames["train"][0]).situation
    again = generate(
        GenerateConfig(
            n=42, seed=5, split=(0.5, 0.25, 0.25), layouts=SMALL_LAYOUTS, exclude=frozenset({near_key(taken)})
        )
    )
    keys = {near_key(frame_from_dict(d).situation) for split in again.frames.values() for d in split}
    assert near_key(taken) not in keys
    assert len(keys) == 42


def test_generated_sets_hold_no_curated_frame(small_set, path_frames, subtask_frames):
    curated = {near_key(f.situation) for f in path_frames + subtask_frames}
    assert curated == curated_keys()
    made = {near_key(frame_from_dict(d).situation) for split in small_set.frames.values() for d in split}
    assert not made & curated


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
    assert [len(out[s]) > 0 for s in ("train", "val", "test")] == [True, True, True]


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
    assert "\n1. " in pv
    assert len(pv.split()) < 450
    sv = views.subtask_view(subtask_frames[0].situation)
    for part in ("Your subtasks: 1. ", "Recipe book", "Pot ("):
        assert part in sv
    assert len(sv.split()) < 500


def test_candidates_are_in_a_seeded_random_order_not_by_cost(path_frames):
    firsts_cheapest = []
    for frame in path_frames:
        s = frame.situation
        listed = views.path_candidates(s)
        assert views.path_candidates(s) == listed  # the same list for every model
        firsts_cheapest.append(listed[0].cost == min(o.cost for o in listed))
    assert 0 < sum(firsts_cheapest) < len(path_frames)
    orders = {tuple(o.temp_cell for o in views.path_candidates(path_frames[2].situation, seed=k)) for k in range(6)}
    assert len(orders) > 1


def test_path_candidates_list_a_plan_that_cannot_clear_the_partner(path_frames):
    s = path_frames[2].situation
    listed = views.path_candidates(s)
    blocked = [o for o in listed if o.cost == float("inf")]
    assert blocked
    assert "cannot let the other pass" in views.path_view(s)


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
    assert data["type"] == "subtask_other"
    assert data["instruction"].startswith("Please")
    assert main(["scenarios", "list", str(PATH_SET)]) == 0
    rows = capsys.readouterr().out.splitlines()
    path_20 = next(r for r in rows if r.startswith("path_20"))
    assert path_20.split()[-1] == "path_both"
    assert "Blue:" in path_20


def test_scenarios_cli_error_is_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(_frame_dict(layout="nope")))
    assert main(["scenarios", "label", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "layout: unknown layout 'nope'" in err
