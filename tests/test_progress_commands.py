"""Long commands show the one progress display (count, rate, ETA) on stderr (issue 16 item 4)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from overcooked_pz.cli import main

BAR = r"\[[#.]{30}\] (\d+)/(\d+) "


def _bars(err: str, unit: str) -> list[tuple[int, int]]:
    return [(int(a), int(b)) for a, b in re.findall(BAR + re.escape(unit), err)]


def test_layouts_generate_counts_the_kitchens_found(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["layouts", "generate", "--n", "2", "--seed", "1"]) == 0
    bars = _bars(capsys.readouterr().err, "layouts")
    assert bars[-1] == (2, 2)


def test_scenarios_generate_counts_the_frames_kept(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    args = ["scenarios", "generate", "--n", "14", "--seed", "3", "--out", str(tmp_path), "--split", "1:0:0"]
    assert main([*args, "--layouts", "monta_15", "monta_17"]) == 0
    err = capsys.readouterr().err
    assert _bars(err, "frames")[-1] == (14, 14)
    assert "measuring what 2 layout(s) support" in err


def test_layout_progress_postfix_counts_candidates(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["layouts", "generate", "--n", "1", "--seed", "2"]) == 0
    assert re.search(r"1/1 layouts .* \d+ of at most 20000 candidates tried", capsys.readouterr().err)
