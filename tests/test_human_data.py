"""The 2019 human games as a dataset: the shipped conversion replays exactly, the 2019 schema is
read as documented, and bad input is refused in one line."""

from __future__ import annotations

import dataclasses
import gzip
import json
import subprocess
import sys

import pytest

from overcooked_pz import human_data
from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.errors import UserError
from overcooked_pz.human_data.convert import ConversionError, convert_game, state_from_2019
from overcooked_pz.human_data.format import first_mismatch, read_split
from overcooked_pz.human_data.importer import import_trials
from overcooked_pz.layout import load_layout


@pytest.mark.slow
def test_every_shipped_game_replays_exactly_under_old_dynamics():
    mismatches = [(g.game_id, first_mismatch(g)) for g in human_data.load_games()]
    assert [(game_id, m) for game_id, m in mismatches if m is not None] == []


def test_the_shipped_data_has_the_2019_games_and_ticks():
    games = human_data.load_games()
    by_split = {
        s: (len([g for g in games if g.split == s]), sum(g.ticks for g in games if g.split == s))
        for s in ("train", "test")
    }
    assert by_split == {"train": (39, 46729), "test": (37, 44373)}


def _first_move(game):
    """The first tick at which player 0's move really changed its cell."""
    states = game.states
    return next(t for t in range(game.ticks) if states[t + 1].players[0].position != states[t].players[0].position)


def test_one_changed_action_is_caught_at_its_tick():
    game = human_data.load_games("cramped_room", "train")[0]
    t = _first_move(game)
    actions = list(game.actions)
    actions[t] = (ACTION_STAY, *actions[t][1:])
    changed = dataclasses.replace(game, actions=tuple(actions))
    assert first_mismatch(changed).startswith(f"tick {t} ")


def test_a_game_is_refused_when_new_dynamics_cannot_reproduce_it():
    """The 2019 rules are old dynamics: new dynamics starts cooking differently, and the check sees it."""
    mismatches = [first_mismatch(g, old_dynamics=False) for g in human_data.load_games("cramped_room", "test")]
    assert all(m is not None for m in mismatches)


def test_2019_layout_names_are_ours_and_the_people_differ_between_splits():
    train = human_data.load_games("random3", "train")
    test = human_data.load_games("counter_circuit_o_1order", "test")
    assert {g.layout for g in train + test} == {"counter_circuit_o_1order"}
    assert not {g.pair_id for g in train} & {g.pair_id for g in test}


def test_random3_games_start_where_the_people_stood_not_at_the_shipped_starts():
    game = human_data.load_games("random3", "test")[0]
    recorded = tuple(p.position for p in game.start.players)
    assert recorded == ((6, 3), (1, 3))
    assert recorded != load_layout("counter_circuit_o_1order").start_positions


def test_state_action_pairs_are_each_seats_recorded_action():
    game = human_data.load_games("forced_coordination", "test")[0]
    pairs = list(human_data.state_action_pairs("forced_coordination", "test", seat=1))[: game.ticks]
    assert [a for _, _, a in pairs] == [joint[1] for joint in game.actions]


def test_an_unknown_layout_is_refused_naming_the_known_ones():
    with pytest.raises(UserError, match="layout: 'large_room' has no human games .*cramped_room"):
        human_data.load_games("large_room")


# ----------------------------------------------------------------------------- the 2019 schema
def _row(t, state, action, reward=0.0, layout_name="cramped_room"):
    return {
        "cur_gameloop": float(t),
        "state": repr(state),
        "joint_action": action,
        "reward": reward,
        "time_elapsed": 0.15 * t,
        "layout_name": layout_name,
        "layout": "['XXPXX', 'O  2O', 'X1  X', 'XDXSX']",
        "workerid_num": 7,
        "run": "run-9",
        "round_num": 0.0,
    }


def _player(pos, facing, held=None):
    p = {"position": list(pos), "orientation": list(facing)}
    if held is not None:
        p["held_object"] = {**held, "position": list(pos)}
    return p


def _state(p0, p1, objects=None):
    return {"players": [p0, p1], "objects": objects or {}, "order_list": ["onion"], "pot_explosion": False}


SOUP_2019 = {"name": "soup", "state": ["onion", 3, 23]}  # cooked past ready, as the 2019 game counts
PARTNER = _player((3, 1), (1, 0))


def _delivery_rows():
    """Player 0 takes a soup cooked past ready from the pot, walks to the serving cell, delivers."""
    dish = {"name": "dish"}
    states = [
        _state(_player((2, 1), (0, -1), dish), PARTNER, {"2,0": {**SOUP_2019, "position": [2, 0]}}),
        _state(_player((2, 1), (0, -1), SOUP_2019), PARTNER),
        _state(_player((2, 2), (0, 1), SOUP_2019), PARTNER),
        _state(_player((3, 2), (1, 0), SOUP_2019), PARTNER),
        _state(_player((3, 2), (0, 1), SOUP_2019), PARTNER),
        _state(_player((3, 2), (0, 1)), PARTNER),
    ]
    actions = [
        "['INTERACT', [0, 0]]",
        "[[0, 1], [0, 0]]",
        "[[1, 0], [0, 0]]",
        "[[0, 1], [0, 0]]",
        "['INTERACT', [0, 0]]",
    ]
    rows = [_row(t, states[t], a, 5.0 if t == 4 else 0.0) for t, a in enumerate(actions)]
    for t, row in enumerate(rows):
        row["next_state"] = repr(states[t + 1])
    return rows


def test_a_2019_game_converts_with_its_soup_ticks_clamped_and_reward_scaled():
    game = convert_game(_delivery_rows(), "train", "synthetic")
    pot_soup = game.states[0].objects[(2, 0)]
    assert (pot_soup.cooking_tick, pot_soup.is_ready) == (20, True)
    assert game.actions == ((5, 4), (1, 4), (2, 4), (1, 4), (5, 4))
    assert game.rewards == (0, 0, 0, 0, 20)


def test_a_2019_game_the_kitchen_does_not_reproduce_is_refused():
    rows = _delivery_rows()
    rows[4]["reward"] = 0.0  # the delivery's reward left out
    with pytest.raises(ConversionError, match="synthetic: the kitchen does not reproduce .*tick 4 .*reward 20"):
        convert_game(rows, "train", "synthetic")


def test_objects_keyed_by_another_cell_are_refused_naming_the_key():
    bad = _state(_player((1, 2), (0, -1)), PARTNER, {"2,0": {"name": "onion", "position": [0, 1]}})
    with pytest.raises(ConversionError, match=r"s0.objects\['2,0'\]: key and position \[0, 1\] disagree"):
        state_from_2019(bad, load_layout("cramped_room"), 0, "s0")


def test_import_writes_a_dataset_the_loader_reads_back(tmp_path):
    source = tmp_path / "trials"
    source.mkdir()
    for name in ("clean_train_trials.pickle", "clean_test_trials.pickle"):
        (source / name).write_bytes(b"stand-in: read= below supplies the rows")
    import_trials(source, tmp_path / "out", read=lambda path: _delivery_rows())
    games = human_data.load_games("cramped_room", "test", folder=tmp_path / "out")
    assert [(g.game_id, g.score) for g in games] == [("test/cramped_room/run-9/w7", 20)]


def test_a_changed_split_file_is_refused_by_its_checksum(tmp_path):
    source = tmp_path / "trials"
    source.mkdir()
    for name in ("clean_train_trials.pickle", "clean_test_trials.pickle"):
        (source / name).write_bytes(b"")
    out = tmp_path / "out"
    import_trials(source, out, read=lambda path: _delivery_rows())
    path = out / "train.jsonl.gz"
    path.write_bytes(gzip.compress(gzip.decompress(path.read_bytes()) + b"\n"))
    manifest = json.loads((out / "manifest.json").read_text())
    with pytest.raises(UserError, match="train.jsonl.gz: its SHA-256 is not the manifest's"):
        list(read_split(path, manifest["files"]["train.jsonl.gz"]["sha256"]))


def test_a_bad_action_in_a_game_line_is_refused_naming_the_line_and_field(tmp_path):
    game = json.loads(json.dumps(convert_game(_delivery_rows(), "train", "synthetic").to_json()))
    game["actions"][2] = [2, 7]
    path = tmp_path / "train.jsonl.gz"
    path.write_bytes(gzip.compress((json.dumps(game) + "\n").encode()))
    with pytest.raises(UserError, match=r"train.jsonl.gz: line 1: actions\[2\]: expected action indices 0..5"):
        list(read_split(path))


def test_the_import_command_without_the_trials_says_so_in_one_line(tmp_path):
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "overcooked_pz",
            "human-data",
            "import",
            "--from",
            str(tmp_path),
            "--out",
            str(tmp_path / "o"),
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [
        f"overcooked-pz human-data: error: --from: {tmp_path} lacks {tmp_path / 'clean_train_trials.pickle'}, "
        f"{tmp_path / 'clean_test_trials.pickle'}"
    ]


def test_info_tabulates_a_dataset_and_checks_every_game(tmp_path, capsys):
    from overcooked_pz.cli import main

    source = tmp_path / "trials"
    source.mkdir()
    for name in ("clean_train_trials.pickle", "clean_test_trials.pickle"):
        (source / name).write_bytes(b"")
    import_trials(source, tmp_path / "out", read=lambda path: _delivery_rows())
    assert main(["human-data", "info", "--data", str(tmp_path / "out"), "--check"]) == 0  # seat 1 stays: 50%
    out = capsys.readouterr().out.splitlines()
    assert [line for line in out if line.startswith("| cramped_room")] + out[-1:] == [
        "| cramped_room | train | 1 | 5 | 50% | 20 [20, 20] | 20 |",
        "| cramped_room | test | 1 | 5 | 50% | 20 [20, 20] | 20 |",
        "all 2 games replay exactly (old dynamics)",
    ]
