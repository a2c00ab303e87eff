"""A recorded episode on a user's own kitchen replays from any folder (the layout travels with it)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from overcooked_pz.cli import main

KITCHEN = """name: my_kitchen
grid: |
  XXPXX
  O  2T
  X1  X
  XDXSX
orders: [[onion, onion, onion]]
"""
SWEEP = """name: mine
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
layouts: [kitchens/my_kitchen.yaml]
seeds: {n: 1}
horizon: 30
record: true
output: runs/mine/results.jsonl
"""


def test_replay_of_a_user_kitchen_needs_no_layout_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "kitchens").mkdir()
    (tmp_path / "kitchens" / "my_kitchen.yaml").write_text(KITCHEN)
    (tmp_path / "sweep.yaml").write_text(SWEEP)
    monkeypatch.chdir(tmp_path)
    assert main(["sweep", "sweep.yaml", "--no-report", "--quiet"]) == 0
    shutil.rmtree(tmp_path / "kitchens")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    out = elsewhere / "episode.png"
    assert main(["replay", str(tmp_path / "runs/mine/results.jsonl"), "--episode", "0", "--out", str(out)]) == 0
    assert out.stat().st_size > 0
