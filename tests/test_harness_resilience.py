"""The sweep harness under attack (issue 13, issue 16 items 5-6): a refused second sweep edits
nothing, invalid lines are moved aside once, changed settings under an old name are reported and
rerun, a killed worker is retried, and no worker outlives its sweep (SIGTERM, kill -9)."""

from __future__ import annotations

import logging
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
import yaml

from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import parse_config
from overcooked_pz.harness.executors import WorkerLost, pending_specs, run_sweep
from overcooked_pz.harness.keys import record_key
from overcooked_pz.harness.results import ResultsFile, load_records
from overcooked_pz.policy import Policy
from overcooked_pz.state import OvercookedState

REPO = Path(__file__).resolve().parents[1]
TESTS = Path(__file__).resolve().parent
POSIX = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc and sends POSIX signals")


class Sleeper(Policy):
    """Stays, sleeping ``delay`` seconds a tick: a slow episode to interrupt."""

    name = "sleeper"

    def __init__(self, delay: float = 0.0) -> None:
        super().__init__()
        self.delay = delay

    def act(self, state: OvercookedState, clock: Any) -> int:
        time.sleep(self.delay)
        return ACTION_STAY


class SelfKiller(Policy):
    """``kill -9`` of its own worker process: on the first episode only when ``once`` (a marker
    file remembers it), else every time."""

    name = "self-killer"

    def __init__(self, marker: str = "", once: bool = True) -> None:
        super().__init__()
        self.marker, self.once = Path(marker), once

    def act(self, state: OvercookedState, clock: Any) -> int:
        if state.timestep == 3 and (not self.once or not self.marker.exists()):
            self.marker.write_text("killed")
            os.kill(os.getpid(), signal.SIGKILL)
        return ACTION_STAY


SLEEPER, KILLER = f"{__name__}:Sleeper", f"{__name__}:SelfKiller"


def config_dict(tmp_path: Path, **overrides: Any) -> dict[str, Any]:
    data: dict[str, Any] = {
        "name": "small",
        "teams": [{"name": "GA+stay", "partners": ["greedy", "stay"]}],
        "layouts": ["cramped_room"],
        "seeds": {"n": 2},
        "clocks": [{"mode": "realtime", "name": "realtime", "tick_hz": 6, "latency": {"fixed": 0.2}}],
        "horizon": 12,
        "output": str(tmp_path / "results.jsonl"),
    }
    data.update(overrides)
    return data


# ----------------------------------------------------------------------------- the file
def test_refused_second_sweep_does_not_touch_the_locked_file(tmp_path: Path) -> None:
    config = parse_config(config_dict(tmp_path))
    run_sweep(config)
    path = Path(config.output)
    torn = path.read_bytes() + b'{"team": "half a li'
    path.write_bytes(torn)
    results = ResultsFile(path)
    with results.lock():
        with pytest.raises(UserError, match="another sweep is writing to this results file"):
            run_sweep(config)
        assert path.read_bytes() == torn  # the torn line is repaired only by the sweep holding the lock
    assert run_sweep(config).ran == 0
    assert path.read_bytes() == torn[: torn.rindex(b"\n") + 1]


def test_invalid_middle_line_is_moved_aside_once(tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    config = parse_config(config_dict(tmp_path, seeds={"n": 3}))
    run_sweep(config)
    path = Path(config.output)
    lines = path.read_bytes().splitlines(keepends=True)
    path.write_bytes(lines[0] + b"this is not json\n" + b"[1, 2]\n" + b"".join(lines[1:]))
    with caplog.at_level(logging.WARNING, logger="overcooked_pz.harness.results"):
        assert run_sweep(config).ran == 0
    moved = [r.getMessage() for r in caplog.records if "invalid line" in r.getMessage()]
    assert len(moved) == 1
    assert "moved 2 invalid line(s) (line 2, 3)" in moved[0]
    assert path.with_name("results.jsonl.rejected").read_bytes() == b"this is not json\n[1, 2]\n"
    assert path.read_bytes() == b"".join(lines)
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="overcooked_pz.harness.results"):
        assert run_sweep(config).ran == 0
    assert [r for r in caplog.records if "invalid" in r.getMessage()] == []


# ----------------------------------------------------------------------------- the resume key
def test_changed_clock_latency_under_the_old_name_is_reported_and_rerun(tmp_path: Path) -> None:
    config = parse_config(config_dict(tmp_path))
    assert run_sweep(config).ran == 2
    same = pending_specs(config, ResultsFile(config.output))
    assert (len(same.todo), same.skipped, same.changed) == (0, 2, ())
    slower = config_dict(
        tmp_path, clocks=[{"mode": "realtime", "name": "realtime", "tick_hz": 6, "latency": {"fixed": 0.9}}]
    )
    changed = parse_config(slower)
    pending = pending_specs(changed, ResultsFile(config.output))
    assert (len(pending.todo), pending.skipped) == (2, 0)
    assert pending.changed == (
        f"2 finished episode(s) were run with different settings for clock 'realtime': rerunning them"
        f" (the old records stay in {config.output} and are left out of the report)",
    )
    summary = run_sweep(changed)
    assert (summary.ran, summary.changed) == (2, pending.changed)
    assert run_sweep(changed).ran == 0


@pytest.mark.parametrize(
    ("change", "part"),
    [
        (
            {"teams": [{"name": "GA+stay", "partners": [{"name": "greedy", "params": {"noise": 0.3}}, "stay"]}]},
            "team 'GA+stay'",
        ),
        ({"horizon": 13}, "horizon/dynamics of 'horizon 13'"),
    ],
)
def test_each_setting_that_changes_results_is_in_the_key(tmp_path: Path, change: dict[str, Any], part: str) -> None:
    config = parse_config(config_dict(tmp_path))
    run_sweep(config)
    pending = pending_specs(parse_config(config_dict(tmp_path, **change)), ResultsFile(config.output))
    assert len(pending.todo) == 2
    assert f"different settings for {part}" in pending.changed[0]


def test_an_edited_layout_file_under_the_same_name_reruns(tmp_path: Path) -> None:
    layout = tmp_path / "kitchen.yaml"
    layout.write_text("name: kitchen\ngrid: |\n  XXPXX\n  O  2O\n  X1  X\n  XDXSX\n")
    config = parse_config(config_dict(tmp_path, layouts=[str(layout)]))
    run_sweep(config)
    layout.write_text("name: kitchen\ngrid: |\n  XXPXX\n  O  2O\n  X1  X\n  XDXSX\ncook_times: 5\n")
    pending = pending_specs(parse_config(config_dict(tmp_path, layouts=[str(layout)])), ResultsFile(config.output))
    assert len(pending.todo) == 2
    assert "different settings for layout" in pending.changed[0]


def test_records_carry_their_settings_and_keys_match_specs(tmp_path: Path) -> None:
    config = parse_config(config_dict(tmp_path))
    run_sweep(config)
    records = load_records(config.output)
    assert sorted(records[0]["settings"]) == ["clock", "layout", "run", "team"]
    from overcooked_pz.harness.runner import episodes

    assert {record_key(r) for r in records} == {s.key for s in episodes(config)}


def test_results_module_does_not_import_the_runner() -> None:
    source = (REPO / "overcooked_pz" / "harness" / "results.py").read_text()
    assert "harness.runner" not in source
    assert "from overcooked_pz.harness.keys import record_key" in source


# ----------------------------------------------------------------------------- workers
def test_a_killed_worker_is_retried_and_nothing_is_lost(tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    marker = tmp_path / "killed-once"
    teams = [{"name": "K+stay", "partners": [{"name": KILLER, "params": {"marker": str(marker)}}, "stay"]}]
    config = parse_config(config_dict(tmp_path, teams=teams, seeds={"n": 3}, clocks=["paused"]))
    with caplog.at_level(logging.WARNING, logger="overcooked_pz.harness.executors"):
        summary = run_sweep(config, executor="process", workers=2)
    assert marker.read_text() == "killed"
    assert summary.ran == 3
    died = [r.getMessage() for r in caplog.records if "worker process died" in r.getMessage()]
    assert len(died) == 1
    keys = [record_key(r) for r in load_records(config.output)]
    assert len(set(keys)) == len(keys) == 3


def test_workers_that_keep_dying_end_the_sweep_with_one_line(tmp_path: Path) -> None:
    teams = [
        {
            "name": "K+stay",
            "partners": [{"name": KILLER, "params": {"marker": str(tmp_path / "m"), "once": False}}, "stay"],
        }
    ]
    config = parse_config(config_dict(tmp_path, teams=teams, seeds={"n": 1}, clocks=["paused"]))
    with pytest.raises(
        WorkerLost, match=r"a worker process died 4 times .*; 0 episode\(s\) finished in this run are saved in"
    ):
        run_sweep(config, executor="process", workers=1)


def _children(pid: int) -> set[int]:
    """Processes whose parent is ``pid`` (Linux /proc)."""
    out = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                out.add(int(entry.name))
    return out


def _alive(pids: set[int]) -> set[int]:
    alive = set()
    for pid in pids:
        try:
            state = (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if state != "Z":
            alive.add(pid)
    return alive


def _start_slow_sweep(tmp_path: Path) -> tuple[subprocess.Popen[str], Path]:
    """A CLI sweep of slow episodes on 2 workers; its output goes to files (an orphaned worker
    holding a pipe would make the test hang instead of fail)."""
    teams = [{"name": "Z+stay", "partners": [{"name": SLEEPER, "params": {"delay": 0.05}}, "stay"]}]
    data = config_dict(tmp_path, teams=teams, seeds={"n": 6}, clocks=["paused"], horizon=30)
    config = tmp_path / "slow.yaml"
    config.write_text(yaml.safe_dump(data))
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO), str(TESTS)])}
    proc = subprocess.Popen(
        [sys.executable, "-m", "overcooked_pz", "sweep", str(config), "--workers", "2", "--no-report", "--quiet"],
        cwd=tmp_path,
        env=env,
        stdout=(tmp_path / "stdout.txt").open("w"),
        stderr=(tmp_path / "stderr.txt").open("w"),
        text=True,
    )
    return proc, Path(data["output"])


def _wait_for(predicate: Any, timeout: float) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.1)
    return predicate()


@POSIX
def test_sigterm_stops_the_workers_keeps_records_and_says_one_line(tmp_path: Path) -> None:
    proc, results = _start_slow_sweep(tmp_path)
    try:
        assert _wait_for(lambda: results.exists() and results.read_bytes().count(b"\n") >= 1, 60)
        workers = _children(proc.pid)
        assert len(workers) >= 2  # two pool workers (and the resource tracker)
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=30)
    finally:
        proc.kill()
    stderr = (tmp_path / "stderr.txt").read_text()
    assert proc.returncode == 143
    lines = [line for line in stderr.splitlines() if line.strip()]
    assert lines[-1].startswith("overcooked-pz sweep: SIGTERM: stopped; ")
    assert "Traceback" not in stderr
    assert _wait_for(lambda: not _alive(workers), 10), f"still alive: {_alive(workers)}"
    records = load_records(results)
    assert 1 <= len(records) < 6
    assert f"{len(records)} episode(s) finished in this run" in lines[-1]


@POSIX
def test_kill_9_of_the_parent_leaves_no_worker_behind(tmp_path: Path) -> None:
    proc, results = _start_slow_sweep(tmp_path)
    try:
        assert _wait_for(lambda: len(_children(proc.pid)) >= 3, 60)  # two workers and the resource tracker
        workers = _children(proc.pid)
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
    finally:
        proc.kill()
    assert _wait_for(lambda: not _alive(workers), 15), f"still alive: {_alive(workers)}"
