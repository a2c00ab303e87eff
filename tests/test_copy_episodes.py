"""``overcooked-pz copy-episodes``: episodes shared by two sweeps are played once and copied, so
the second sweep skips them (keys, settings included, decide what counts as the same episode)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from overcooked_pz.cli import main
from overcooked_pz.cli.copy_episodes import copy_episodes
from overcooked_pz.harness.config import load_config
from overcooked_pz.harness.results import load_records
from overcooked_pz.harness.runner import episodes, run_episode

SOURCE = """
name: first
teams:
  - {name: GA+GA, partners: [{name: greedy}, {name: greedy}]}
  - {name: stay+GA, partners: [{name: stay}, {name: greedy}]}
layouts: [cramped_room]
seeds: [0, 1]
horizon: 20
output: {out}
"""
TARGET = """
name: second
teams:
  - {name: GA+GA, partners: [{name: greedy}, {name: greedy}]}
  - {name: stay+GA, partners: [{name: stay}, {name: greedy, params: {noise: 0.1}}]}
layouts: [cramped_room]
seeds: [0, 1, 2]
horizon: 20
output: {out}
"""


def _write(tmp_path: Path, name: str, text: str, out: Path) -> Path:
    path = tmp_path / name
    path.write_text(text.replace("{out}", str(out)))
    return path


def _played_source_and_target(tmp_path: Path) -> tuple[Path, Path, Path]:
    """The first sweep played into ``a.jsonl``; the second sweep's config and (empty) output."""
    source_out, target_out = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    source = load_config(_write(tmp_path, "a.yaml", SOURCE, source_out))
    with source_out.open("w") as f:
        for spec in episodes(source):
            f.write(json.dumps(run_episode(spec)) + "\n")
    return source_out, target_out, _write(tmp_path, "b.yaml", TARGET, target_out)


def test_only_episodes_of_the_target_config_with_equal_settings_are_copied(tmp_path: Path) -> None:
    source_out, target_out, target = _played_source_and_target(tmp_path)
    copied = copy_episodes(source_out, target)
    # GA+GA seeds 0-1 match; stay+GA differs in its partner's params; seed 2 was never played
    assert sorted((r["team"], r["seed"]) for r in load_records(target_out)) == [("GA+GA", 0), ("GA+GA", 1)]
    assert copied == 2


def test_copying_twice_adds_nothing(tmp_path: Path) -> None:
    source_out, target_out, target = _played_source_and_target(tmp_path)
    copy_episodes(source_out, target)
    assert copy_episodes(source_out, target) == 0


def test_into_copies_into_another_file_than_the_configs_output(tmp_path: Path) -> None:
    source_out, target_out, target = _played_source_and_target(tmp_path)
    elsewhere = tmp_path / "elsewhere" / "results.jsonl"
    assert main(["copy-episodes", str(source_out), "--config", str(target), "--into", str(elsewhere)]) == 0
    assert (len(load_records(elsewhere)), target_out.exists()) == (2, False)


def test_a_missing_source_is_one_line_and_touches_no_target(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    target = _write(tmp_path, "b.yaml", TARGET, tmp_path / "b.jsonl")
    assert main(["copy-episodes", str(tmp_path / "none.jsonl"), "--config", str(target)]) == 2
    error = capsys.readouterr().err.strip()
    assert (error, (tmp_path / "b.jsonl").exists()) == (
        f"overcooked-pz copy-episodes: error: {tmp_path / 'none.jsonl'}: no such results file",
        False,
    )


GENERATED = """
name: {name}
teams:
  - {{name: GA+GA, partners: [{{name: greedy}}, {{name: greedy}}]}}
layouts:
  generate:
    - {{seed: 2026, count: 1, fluency: "0.2:0.4", size: [9, 7], prefix: fresh_low}}
seeds: [0]
horizon: 20
output: {out}
"""


def test_a_generated_kitchen_is_matched_by_content_and_copied_with_the_targets_path(tmp_path: Path) -> None:
    source_out, target_out = tmp_path / "a" / "results.jsonl", tmp_path / "b" / "results.jsonl"
    source = load_config(_write(tmp_path, "a.yaml", GENERATED.format(name="a", out=source_out), source_out))
    source_out.write_text("".join(json.dumps(run_episode(spec)) + "\n" for spec in episodes(source)))
    target = _write(tmp_path, "b.yaml", GENERATED.format(name="b", out=target_out), target_out)
    copy_episodes(source_out, target)
    assert [r["layout"] for r in load_records(target_out)] == [spec.layout for spec in episodes(load_config(target))]


def test_a_kitchen_file_of_the_same_name_but_other_content_is_not_copied(tmp_path: Path) -> None:
    source_out, target_out = tmp_path / "a" / "results.jsonl", tmp_path / "b" / "results.jsonl"
    source = load_config(_write(tmp_path, "a.yaml", GENERATED.format(name="a", out=source_out), source_out))
    source_out.write_text("".join(json.dumps(run_episode(spec)) + "\n" for spec in episodes(source)))
    other = GENERATED.format(name="b", out=target_out).replace("seed: 2026", "seed: 2027")
    assert copy_episodes(source_out, _write(tmp_path, "b.yaml", other, target_out)) == 0
