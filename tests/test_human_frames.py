"""The moments of the human games as a frame set: blocked moves and stalls found where they happen,
goals inferred from what the person did next, the set shipped and reported apart."""

from __future__ import annotations

import json
from pathlib import Path
from types import MappingProxyType

import pytest

from overcooked_pz import human_data
from overcooked_pz.adaptation.evaluate.config import load_eval_config
from overcooked_pz.adaptation.evaluate.report import report_markdown
from overcooked_pz.adaptation.evaluate.run import run_evaluation
from overcooked_pz.adaptation.frame import load_frames
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.sets.human import (
    blocked_players,
    completed_subtask,
    find_human_moments,
    harvest_human,
    hindsight_goal,
    write_human_set,
)
from overcooked_pz.layout import load_layout
from overcooked_pz.rules import step
from overcooked_pz.state import OvercookedState, PlayerState

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ROOT / "scenarios" / "human"
CRAMPED = load_layout("cramped_room")
N, S, E, W, STAY = 0, 1, 2, 3, 4


def _state(*players):
    return OvercookedState(tuple(PlayerState(p, (0, -1)) for p in players), MappingProxyType({}), 0, CRAMPED.orders)


def _blocked(state, joint):
    after, _ = step(CRAMPED, state, joint, old_dynamics=True)
    return blocked_players(CRAMPED, state, after, joint)


def test_two_people_aiming_at_one_cell_are_both_blocked():
    assert _blocked(_state((1, 1), (3, 1)), (E, W)) == [0, 1]


def test_walking_into_a_partner_who_stays_blocks_only_the_walker():
    assert _blocked(_state((1, 1), (2, 1)), (E, STAY)) == [0]


def test_walking_into_a_counter_is_not_a_block():
    assert _blocked(_state((1, 2), (3, 1)), (W, STAY)) == []


def test_the_hindsight_goal_is_the_next_subtask_the_person_completed():
    game = human_data.load_games("cramped_room", "train")[0]
    states = game.states
    t = next(t for t in range(game.ticks) if completed_subtask(game.kitchen, states[t], states[t + 1], 0))
    done = completed_subtask(game.kitchen, states[t], states[t + 1], 0)
    assert hindsight_goal(game, max(0, t - 5), 0) == done


def test_no_stall_is_found_before_both_people_have_left_their_starts():
    game = human_data.load_games("cramped_room", "test")[0]
    starts = [p.position for p in game.states[0].players]
    first_left = next(t for t, s in enumerate(game.states) if all(p.position != q for p, q in zip(s.players, starts)))
    stalls = [m.tick for m in find_human_moments(game) if m.kind == "stall"]
    assert min(stalls) > first_left


def test_a_harvested_set_loads_as_human_frames_with_the_oracles_labels(tmp_path):
    games = human_data.load_games("coordination_ring", "test")[:1]
    frames, manifest = harvest_human(games)
    write_human_set(frames, manifest, tmp_path)
    loaded = load_frames(tmp_path)
    assert [oracle.label(f.situation, with_cbs=False).summary() for f in loaded] == [f.expected for f in loaded]


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory):
    config = f"""
held_out_layouts: [monta_24]
sets:
  - {{name: subtask_adaptation, path: {ROOT}/scenarios/subtask_adaptation, limit: 3}}
  - {{name: human, path: {SHIPPED}, limit: 6}}
models:
  - {{name: oracle, monitor: {{kind: oracle}}}}
"""
    path = tmp_path_factory.mktemp("human_eval") / "eval.yaml"
    path.write_text(config)
    return run_evaluation(load_eval_config(path))


def test_the_shipped_human_set_is_a_human_set_by_its_manifest(results):
    assert results["sets"]["human"]["kind"] == "human"


def test_human_frames_are_counted_only_in_the_human_part(results):
    oracle_model = results["models"]["oracle"]
    synthetic = oracle_model["held_out"]["monitor"]["n"] + oracle_model["training_layouts"]["monitor"]["n"]
    assert (synthetic, oracle_model["human"]["monitor"]["n"]) == (3, 6)


def test_the_report_has_a_human_table(results):
    assert "### Modules on human frames (moments of the 2019 human-human games" in report_markdown(results)


def test_the_shipped_manifest_counts_its_frames():
    manifest = json.loads((SHIPPED / "manifest.json").read_text())
    assert manifest["frames"] == len(load_frames(SHIPPED))
