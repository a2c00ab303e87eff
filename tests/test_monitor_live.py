"""The embedding monitor learns from harvested live frames and records the layouts it learned from."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import monta.monitors.embedding as embedding
from monta.backends import FakeBackend, ResultCache
from overcooked_pz.adaptation.frame import load_frames
from overcooked_pz.errors import UserError

LIVE = Path(__file__).resolve().parents[1] / "scenarios" / "live"


@pytest.fixture()
def built(monkeypatch: pytest.MonkeyPatch, tmp_path: Path):
    val = load_frames(LIVE / "val")[:2]  # stand-ins for the generated frames, so nothing is generated
    monkeypatch.setattr(embedding, "generated_situations", lambda *a: tuple((f"gen_{f.id}", f.situation) for f in val))
    backend = FakeBackend("emb", dim=64, cache=ResultCache())
    build = {"n": 10, "seed": 0, "exclude_layouts": ["monta_07"], "live": str(LIVE)}
    return embedding.EmbeddingMonitor(backend, build=build, path=str(tmp_path / "m"), classifier="logistic"), tmp_path


def test_build_with_live_adds_the_live_train_split_to_the_examples(built) -> None:
    monitor, _ = built
    live_ids = {f.id for f in load_frames(LIVE / "train")}
    assert live_ids <= set(monitor.examples.ids)


def test_build_records_generated_and_live_layouts(built) -> None:
    monitor, tmp_path = built
    stored = json.loads((tmp_path / "m" / "monitor.json").read_text())["train_layouts"]
    expected = {f.layout_name for f in load_frames(LIVE / "train")} | {f.layout_name for f in load_frames(LIVE / "val")[:2]}
    assert stored == sorted(expected)


def test_unknown_build_field_is_named() -> None:
    with pytest.raises(UserError, match=r"monitor\.build\.nn: unknown field"):
        embedding.EmbeddingMonitor(FakeBackend("emb", dim=8, cache=ResultCache()), build={"nn": 3})


def test_calibrated_monitor_records_example_and_calibration_layouts(tmp_path: Path) -> None:
    from monta.training.calibrate import calibrate_monitor

    backend = FakeBackend("emb", dim=64, cache=ResultCache())
    calibrate_monitor(LIVE / "val", LIVE / "train", tmp_path / "cal", backend)
    stored = json.loads((tmp_path / "cal" / "monitor.json").read_text())["train_layouts"]
    expected = {f.layout_name for split in ("train", "val") for f in load_frames(LIVE / split)}
    assert stored == sorted(expected)
