"""Harvested live frames: conflict and deadlock onsets of real games, labelled, de-duplicated, split by layout."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from overcooked_pz.adaptation.frame import frame_from_dict
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.sets.harvest import (
    Deduplicator,
    HarvestError,
    exact_key,
    find_moments,
    harvest,
    live_situation,
    load_harvest_config,
    split_by_layout,
    swapped_seats,
)
from overcooked_pz.layout import load_layout
from overcooked_pz.rules import initial_state
from overcooked_pz.state import PlayerState

TINY = """
name: tiny_harvest
teams:
  - name: GA+noisy
    partners: [greedy, {name: greedy, params: {noise: 0.2}}]
layouts: [monta_20, monta_21, monta_25, monta_27]
seeds: [0]
horizon: 100
harvest: {out: OUT, deadlock_ticks: 8, split: [0.5, 0.5, 0.0], test_layouts: [monta_27]}
"""


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory):
    folder = tmp_path_factory.mktemp("harvest")
    path = folder / "tiny.yaml"
    path.write_text(TINY.replace("OUT", str(folder / "out")))
    return harvest(load_harvest_config(path))


def _all(result) -> list[dict]:
    return [f for frames in result.frames.values() for f in frames]


def test_harvest_keeps_frames_from_the_games(tiny) -> None:
    assert len(_all(tiny)) >= 4


def test_harvested_frames_carry_the_oracle_label(tiny) -> None:
    for data in _all(tiny):
        situation = frame_from_dict(data, data["id"]).situation
        assert data["expected"]["type"] == oracle.label(situation, with_cbs=False).type, data["id"]


def test_harvested_frames_have_no_duplicates(tiny) -> None:
    keys = [exact_key(frame_from_dict(d, d["id"]).situation) for d in _all(tiny)]
    assert len(keys) == len(set(keys))


def test_harvested_splits_have_disjoint_layouts(tiny) -> None:
    by_split = {s: {f["layout"] for f in frames} for s, frames in tiny.frames.items()}
    assert by_split["train"].isdisjoint(by_split["val"] | by_split["test"])
    assert by_split["val"].isdisjoint(by_split["test"])


def test_pinned_test_layout_goes_to_test(tiny) -> None:
    assert tiny.manifest["layouts"]["test"] == ["monta_27"]


def test_manifest_says_live_and_counts_duplicates(tiny) -> None:
    assert tiny.manifest["kind"] == "live"
    assert sum(tiny.manifest["duplicates"].values()) > 0


def _situation(layout_name: str = "monta_20"):
    layout = load_layout(layout_name)
    situation = live_situation(layout, initial_state(layout))
    assert situation is not None
    return situation


def test_dedup_drops_exact_and_mirror_copies() -> None:
    s = _situation()
    dedup = Deduplicator(tolerance=0)
    swapped = swapped_seats(s)
    assert [dedup.add(s), dedup.add(s), dedup.add(swapped)] == [True, False, False]
    assert dict(dedup.dropped) == {"exact": 1, "mirror": 1}


def _moved(situation, dx: int):
    p = situation.state.players[0]
    moved = PlayerState((p.position[0] + dx, p.position[1]), p.orientation, p.held)
    return replace(situation, state=situation.state.with_players((moved, situation.state.players[1])))


def test_dedup_near_duplicates_within_tolerance() -> None:
    s = _situation()
    near = _moved(s, 1)  # the key compares cells only; the moved cell need not be floor
    loose, strict = Deduplicator(tolerance=1), Deduplicator(tolerance=0)
    assert [loose.add(s), loose.add(near)] == [True, False]
    assert [strict.add(s), strict.add(near)] == [True, True]


def test_standing_still_is_a_deadlock_onset_after_k_ticks() -> None:
    s = _situation()
    moments = list(find_moments(s.layout, [s.state] * 12, deadlock_ticks=8))
    assert [(m.tick, m.kind) for m in moments if m.kind == "deadlock"] == [(8, "deadlock")]


def test_split_by_layout_is_seeded_and_disjoint() -> None:
    names = [f"L{k}" for k in range(6)]
    out = split_by_layout(names, (0.6, 0.2, 0.2), seed=4)
    assert out == split_by_layout(list(reversed(names)), (0.6, 0.2, 0.2), seed=4)
    assert sorted(sum(out.values(), [])) == names


def test_bad_harvest_field_is_named(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(TINY.replace("deadlock_ticks: 8", "deadlock_ticks: 0"))
    with pytest.raises(HarvestError, match=r"bad\.yaml: harvest\.deadlock_ticks: expected an integer >= 2, got 0"):
        load_harvest_config(path)


def test_cli_harvest_writes_the_set(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from overcooked_pz.cli import main

    path = tmp_path / "tiny.yaml"
    path.write_text(TINY.replace("OUT", str(tmp_path / "out")).replace("horizon: 100", "horizon: 40"))
    assert main(["scenarios", "harvest", str(path), "--quiet"]) == 0
    manifest = json.loads((tmp_path / "out" / "manifest.json").read_text())
    assert manifest["kind"] == "live"
    assert "live frames" in capsys.readouterr().out


@pytest.mark.parametrize(("replace", "kept"), [(True, False), (False, True)])
def test_cli_harvest_replace_removes_the_old_sets_frames_only(tmp_path: Path, replace: bool, kept: bool) -> None:
    from overcooked_pz.cli import main

    out = tmp_path / "out"
    (out / "train").mkdir(parents=True)
    (out / "train" / "stale.json").write_text("{}")
    (out / "notes.txt").write_text("mine")
    path = tmp_path / "tiny.yaml"
    path.write_text(TINY.replace("OUT", str(out)).replace("horizon: 100", "horizon: 40"))
    assert main(["scenarios", "harvest", str(path), "--quiet", *(["--replace"] if replace else [])]) == 0
    assert ((out / "train" / "stale.json").exists(), (out / "notes.txt").exists()) == (kept, True)


LIVE = Path(__file__).resolve().parents[1] / "scenarios" / "live"


def test_shipped_live_set_labels_are_the_oracles() -> None:
    from overcooked_pz.adaptation.frame import load_frames

    frames = load_frames(LIVE / "train") + load_frames(LIVE / "val") + load_frames(LIVE / "test")
    wrong = [f.id for f in frames if (f.expected or {}).get("type") != oracle.label(f.situation, with_cbs=False).type]
    assert wrong == []


def test_shipped_live_set_keeps_paper_kitchens_out_of_training() -> None:
    manifest = json.loads((LIVE / "manifest.json").read_text())
    learned = set(manifest["layouts"]["train"]) | set(manifest["layouts"]["val"])
    assert learned.isdisjoint({"monta_07", "monta_19", "monta_27"})


def test_shipped_live_set_is_balanced_over_types() -> None:
    manifest = json.loads((LIVE / "manifest.json").read_text())
    assert max(max(c.values()) for c in manifest["counts"].values()) <= 6


def test_balance_takes_layouts_in_turn() -> None:
    from overcooked_pz.adaptation.sets.harvest import balance

    frames = [{"layout": name, "expected": {"type": "path_self"}, "k": k} for k, name in enumerate("AAAB")]
    assert [f["k"] for f in balance(frames, 2)] == [0, 3]
