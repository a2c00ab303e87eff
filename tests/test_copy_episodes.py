"""scripts/copy_episodes.py: episodes shared by two sweeps are played once and copied, so the
second sweep skips them (keys, settings included, decide what counts as the same episode)."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

from overcooked_pz.harness.config import load_config
from overcooked_pz.harness.results import load_records
from overcooked_pz.harness.runner import episodes, run_episode

SPEC = importlib.util.spec_from_file_location("copy_episodes", Path(__file__).parents[1] / "scripts/copy_episodes.py")
assert SPEC is not None
assert SPEC.loader is not None
copy_episodes = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(copy_episodes)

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
    copied = copy_episodes.copy_episodes(str(source_out), str(target_out), str(target))
    # GA+GA seeds 0-1 match; stay+GA differs in its partner's params; seed 2 was never played
    assert sorted((r["team"], r["seed"]) for r in load_records(target_out)) == [("GA+GA", 0), ("GA+GA", 1)]
    assert copied == 2


def test_copying_twice_adds_nothing(tmp_path: Path) -> None:
    source_out, target_out, target = _played_source_and_target(tmp_path)
    copy_episodes.copy_episodes(str(source_out), str(target_out), str(target))
    assert copy_episodes.copy_episodes(str(source_out), str(target_out), str(target)) == 0


def test_a_missing_source_is_one_line(tmp_path: Path, capsys) -> None:
    target = _write(tmp_path, "b.yaml", TARGET, tmp_path / "b.jsonl")
    assert copy_episodes.main([str(tmp_path / "none.jsonl"), str(tmp_path / "b.jsonl"), "--config", str(target)]) == 2
    assert capsys.readouterr().err.strip() == f"error: {tmp_path / 'none.jsonl'}: no such results file"
