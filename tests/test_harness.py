"""The sweep harness: config validation, episodes, resumable results, executors, report, replay."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from conftest import run_cli

from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import benchmark_layout_names, layout_fluency, load_config, parse_config
from overcooked_pz.harness.executors import run_sweep
from overcooked_pz.harness.keys import record_key
from overcooked_pz.harness.replay import load_trajectory, write_replay
from overcooked_pz.harness.report import score_table, summarize_scores, write_report
from overcooked_pz.harness.results import ResultsFile, load_records
from overcooked_pz.harness.runner import episodes, latency_stats, run_episode
from overcooked_pz.policy import Policy
from overcooked_pz.state import OvercookedState

REPO = Path(__file__).resolve().parents[1]
TESTS = Path(__file__).resolve().parent


# ----------------------------------------------------------------------------- test policies
class Wanderer(Policy):
    """Random moves decided through the clock, so latencies and late landings are exercised;
    stays while a decision is pending. Sends one instruction every 50 ticks."""

    name = "wanderer"

    def __init__(self, talk: bool = False) -> None:
        super().__init__()
        self.talk = talk

    def reset(self, layout: Any, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        self.thought: Any = None
        self.pending_since: list[int] = []

    def act(self, state: OvercookedState, clock: Any) -> int:
        if self.talk and state.timestep % 50 == 0:
            self.send("please move", timestep=state.timestep, action="move")
        if self.thought is None:
            self.thought = clock.think("planner", self.rng.randrange, 6)
        if not self.thought.ready:
            return ACTION_STAY
        action, self.thought = self.thought.result(), None
        return action

    def receive(self, message: Any) -> None:
        self.stats.count("adaptations")


WANDERER = f"{__name__}:Wanderer"


def tiny_config(tmp_path: Path, **overrides: Any) -> dict[str, Any]:
    data: dict[str, Any] = {
        "name": "tiny",
        "teams": [
            {"name": "W+W", "partners": [{"name": WANDERER, "params": {"talk": True}}, {"name": WANDERER}]},
            {"name": "GA+stay", "partners": [{"name": "greedy"}, {"name": "stay"}]},
        ],
        "layouts": ["cramped_room", "asymmetric_advantages"],
        "seeds": {"n": 2},
        "clocks": [{"mode": "paused"}, {"mode": "realtime", "tick_hz": 6, "latency": {"fixed": 0.5}}],
        "horizon": 40,
        "output": str(tmp_path / "results.jsonl"),
    }
    data.update(overrides)
    return data


def without_wall_time(records: list[dict[str, Any]]) -> list[dict[str, Any]]:
    out = [{k: v for k, v in r.items() if k not in ("wall_time", "latency", "latency_samples")} for r in records]
    return sorted(out, key=lambda r: json.dumps([r["team"], r["layout"], r["seed"], r["clock"]]))


# ----------------------------------------------------------------------------- config
@pytest.mark.parametrize(
    ("patch", "message"),
    [
        (
            {"teams": [{"partners": ["greedy", "greedy"]}, {"partners": [{"name": "gredy"}, "greedy"]}]},
            "teams[1].partners[0].name: unknown policy 'gredy' (known: ",
        ),
        (
            {"layouts": {"fluency": "low"}},
            "layouts.fluency: expected LO:HI with 0 <= LO <= HI <= 1 (e.g. 0.1:0.3), got 'low'",
        ),
        (
            {"layouts": {"fluency": "0.2:1.5"}},
            "layouts.fluency: expected LO:HI with 0 <= LO <= HI <= 1 (e.g. 0.1:0.3), got '0.2:1.5'",
        ),
        ({"layouts": ["cramped_room", "cramped_rom"]}, "layouts[1]: unknown layout 'cramped_rom'"),
        ({"seeds": [0, -1]}, "seeds[1]: expected an integer >= 0, got -1"),
        ({"seeds": {"n": 0}}, "seeds.n: expected a positive integer, got 0"),
        ({"horizon": "400"}, "horizon: expected a positive integer, got '400'"),
        (
            {"teams": [{"name": "x", "partners": ["greedy"]}]},
            "teams[0].partners: expected two partner specs, got ['greedy']",
        ),
        (
            {"teams": [{"partners": [{"name": "greedy", "parms": {}}, "stay"]}]},
            "teams[0].partners[0].parms: unknown field; did you mean 'params'?",
        ),
        (
            {"clocks": [{"mode": "realtime", "latency": {"fixed": "slow"}}]},
            "clocks[0].latency.fixed: expected a number, got 'slow'",
        ),
        ({"horizn": 10}, "horizn: unknown field; did you mean 'horizon'?"),
        ({"ray": {"adress": "auto"}}, "ray.adress: unknown field; did you mean 'address'?"),
        ({"seed": 1}, "seed: unknown field; did you mean 'seeds'?"),
        ({"zzz": 1}, "zzz: unknown field (known: name, teams, layouts, seeds, clocks, horizon, "),
        ({"horizon": 10**21}, "horizon: at most 1e+06 (ticks per episode"),
        ({"horizon": 1.5}, "horizon: expected a positive integer, got 1.5"),
        ({"seeds": {"n": 10**12}}, "seeds.n: at most 100000 (seeds per team"),
        ({"seeds": {"n": 2, "begin": 1}}, "seeds.begin: unknown field (known: n, start)"),
        ({"seeds": 0}, "seeds: a bare integer counts seeds (seeds: 3 runs 0, 1, 2): expected 1 to 100000, got 0"),
        (
            {"seeds": 10**6},
            "seeds: a bare integer counts seeds (seeds: 3 runs 0, 1, 2): expected 1 to 100000, got 1000000",
        ),
        ({"teams": []}, "teams: expected a non-empty list, got []"),
        ({"record": "yes"}, "record: expected true or false, got 'yes'"),
        ({"name": ""}, "name: expected a non-empty string, got ''"),
        (
            {"teams": [{"partners": ["stay", {"name": "greedy", "params": {"noise": "lots"}}]}]},
            "teams[0].partners[1].params.noise: expected a number, got 'lots'",
        ),
        (
            {"teams": [{"partners": ["stay", {"name": "greedy", "params": {"noise": 5}}]}]},
            "teams[0].partners[1].params: noise: 5 is not a probability in [0, 1]",
        ),
        (
            {"teams": [{"partners": ["stay", {"name": WANDERER, "params": {"talk": "often"}}]}]},
            "teams[0].partners[1].params.talk: expected true or false, got 'often'",
        ),
        (
            {"teams": [{"partners": ["stay", {"name": "greedy", "deliberate": {"modul": "x"}}]}]},
            "teams[0].partners[1].deliberate.modul: unknown field; did you mean 'module'?",
        ),
        ([1, 2], "expected a mapping, got [1, 2]"),
    ],
)
def test_config_errors_name_field_and_value(tmp_path: Path, patch: Any, message: str) -> None:
    data = tiny_config(tmp_path, **patch) if isinstance(patch, dict) else patch
    with pytest.raises(UserError, match="^" + re.escape(message)):
        parse_config(data)


def test_unknown_policy_lists_the_registry_and_suggests(tmp_path: Path) -> None:
    with pytest.raises(UserError, match="unknown policy .gredy.") as err:
        parse_config(tiny_config(tmp_path, teams=[{"partners": ["gredy", "stay"]}]))
    message = str(err.value)
    assert all(name in message for name in ("greedy", "instructable", "random", "stay"))
    assert message.endswith("did you mean 'greedy'?")


def test_config_file_errors_name_the_file(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("teams: [\n")
    with pytest.raises(UserError, match=r"bad.yaml: line \d+: invalid YAML"):
        load_config(path)
    path.write_text("teams: [{partners: [greedy, gredy]}]\n")
    with pytest.raises(UserError, match=r"bad.yaml: teams\[0\].partners\[1\].name: unknown policy 'gredy'"):
        load_config(path)


def test_config_resolves_and_hashes_stably(tmp_path: Path) -> None:
    a = parse_config(tiny_config(tmp_path))
    b = parse_config(tiny_config(tmp_path, seeds=[0, 1, 2], name="other"))
    assert a.seeds == (0, 1)
    assert a.num_episodes == 2 * 2 * 2 * 2 == len(episodes(a))
    assert a.teams[1].name == "GA+stay"
    assert a.teams[0].partners[0].params == {"talk": True}
    assert a.clocks[1].label == "realtime@6Hz/fixed0.5"
    assert a.config_hash == b.config_hash, "growing a sweep keeps its hash, so finished episodes are kept"
    assert a.config_hash != parse_config(tiny_config(tmp_path, horizon=41)).config_hash
    assert a.fluency["cramped_room"] == layout_fluency("cramped_room")


def test_fluency_selection_picks_benchmark_layouts_in_range(tmp_path: Path) -> None:
    names = benchmark_layout_names()
    if not names:
        with pytest.raises(UserError, match="layouts.fluency: no shipped benchmark layout"):
            parse_config(tiny_config(tmp_path, layouts={"fluency": "0.0:1.0"}))
        return
    config = parse_config(tiny_config(tmp_path, layouts={"fluency": "0.0:0.5", "names": ["cramped_room"]}))
    assert config.layouts[0] == "cramped_room"
    picked = config.layouts[1:]
    assert picked
    assert all(0.0 <= config.fluency[n] <= 0.5 for n in picked)
    assert set(picked) == {n for n in names if layout_fluency(n) <= 0.5}


# ----------------------------------------------------------------------------- episodes
def test_episode_record_counts_and_delayed_decisions(tmp_path: Path) -> None:
    config = parse_config(tiny_config(tmp_path))
    specs = {(s.team.name, s.layout, s.seed, s.clock.mode): s for s in episodes(config)}
    paused = run_episode(specs[("W+W", "cramped_room", 0, "paused")])
    late = run_episode(specs[("W+W", "cramped_room", 0, "realtime")])
    # paused: a decision every tick; realtime at 6 Hz with 0.5 s: a decision lands 3 ticks later
    assert paused["latency"]["p0.planner"]["n"] == 40
    assert late["latency"]["p0.planner"]["n"] == 10
    assert late["latency"]["p1.planner"] == {"n": 10, "mean": 0.5, "p50": 0.5, "p95": 0.5, "max": 0.5}
    assert paused["messages"] == 1
    assert paused["instructions"] == 1
    assert paused["adaptations"] == 1
    for key in (
        "config_hash",
        "team",
        "partners",
        "layout",
        "fluency",
        "seed",
        "clock",
        "score",
        "deliveries",
        "collisions",
        "blocked_steps",
        "stuck_steps",
        "adaptations",
        "instructions",
        "latency",
        "wall_time",
        "version",
    ):
        assert key in paused
    assert paused == {
        **run_episode(specs[("W+W", "cramped_room", 0, "paused")]),
        "wall_time": paused["wall_time"],
        "latency": paused["latency"],
        "latency_samples": paused["latency_samples"],
    }


def test_greedy_team_delivers_and_stay_partner_blocks(tmp_path: Path) -> None:
    config = parse_config(
        tiny_config(
            tmp_path,
            horizon=200,
            teams=[
                {"name": "GA+GA", "partners": ["greedy", "greedy"]},
                {"name": "S+GA", "partners": ["stay", "greedy"]},
            ],
        )
    )
    by_team = {
        s.team.name: run_episode(s)
        for s in episodes(config)
        if s.layout == "cramped_room" and s.seed == 0 and s.clock.mode == "paused"
    }
    assert by_team["GA+GA"]["deliveries"] > 0
    assert by_team["GA+GA"]["score"] == 20 * by_team["GA+GA"]["deliveries"]
    assert by_team["S+GA"]["blocked_steps"] > 0
    assert by_team["S+GA"]["collisions"] > 0
    assert by_team["S+GA"]["stuck_steps"] == sum(c.get("stuck_steps", 0) for c in by_team["S+GA"]["counters"])


def test_latency_stats() -> None:
    assert latency_stats([]) == {"n": 0}
    assert latency_stats([1.0, 2.0, 3.0, 4.0, 5.0]) == {"n": 5, "mean": 3.0, "p50": 3.0, "p95": 4.8, "max": 5.0}


def test_recorded_trajectory_replays_the_game(tmp_path: Path) -> None:
    config = parse_config(tiny_config(tmp_path, record=True))
    record = run_episode(episodes(config)[0])
    traj = record["trajectory"]
    assert len(traj["states"]) == 41
    assert len(traj["actions"]) == 40
    from overcooked_pz.layout import load_layout
    from overcooked_pz.rules import step

    layout = load_layout(traj["layout"])
    state = OvercookedState.from_dict(traj["states"][0])
    for actions, expected in zip(traj["actions"], traj["states"][1:]):
        state, _ = step(layout, state, actions)
        assert state.to_dict() == expected


# ----------------------------------------------------------------------------- results file
def test_resume_after_a_kill_mid_write(tmp_path: Path) -> None:
    config = parse_config(tiny_config(tmp_path))
    path = Path(config.output)
    full = run_sweep(config)
    assert (full.ran, full.skipped) == (16, 0)
    reference = without_wall_time(load_records(path))
    # simulate a kill: 5 complete lines and half of the 6th
    lines = path.read_bytes().splitlines(keepends=True)
    path.write_bytes(b"".join(lines[:5]) + lines[5][: len(lines[5]) // 2])
    assert len(ResultsFile(path).records()) == 5
    again = run_sweep(config)
    assert (again.ran, again.skipped) == (11, 5)
    records = load_records(path)
    keys = [record_key(r) for r in records]
    assert len(keys) == len(set(keys)) == 16
    assert without_wall_time(records) == reference
    assert all(line.endswith("\n") for line in path.read_text().splitlines(keepends=True))
    assert run_sweep(config).ran == 0


def test_limit_and_growing_a_sweep(tmp_path: Path) -> None:
    config = parse_config(tiny_config(tmp_path))
    assert run_sweep(config, limit=3).ran == 3
    assert run_sweep(config).ran == 13
    grown = parse_config(tiny_config(tmp_path, seeds=[0, 1, 2]))
    assert run_sweep(grown).ran == 8


@pytest.mark.slow
def test_two_workers_give_the_same_records_as_serial(tmp_path: Path) -> None:
    config = parse_config(tiny_config(tmp_path))
    run_sweep(config, output=str(tmp_path / "serial.jsonl"))
    run_sweep(config, output=str(tmp_path / "pool.jsonl"), executor="process", workers=2)
    serial = without_wall_time(load_records(tmp_path / "serial.jsonl"))
    pool = without_wall_time(load_records(tmp_path / "pool.jsonl"))
    assert len(serial) == 16
    assert pool == serial


@pytest.mark.slow
def test_ray_executor_runs_a_two_episode_sweep(tmp_path: Path) -> None:
    ray = pytest.importorskip("ray")
    config = parse_config(
        tiny_config(
            tmp_path,
            teams=[{"name": "GA+GA", "partners": ["greedy", "greedy"]}],
            layouts=["cramped_room"],
            clocks=["paused"],
        )
    )
    ray.init(num_cpus=1, include_dashboard=False, log_to_driver=False)
    try:
        summary = run_sweep(config, executor="ray")
    finally:
        ray.shutdown()
    assert summary.ran == 2
    serial = tmp_path / "serial.jsonl"
    run_sweep(config, output=str(serial))
    assert without_wall_time(load_records(config.output)) == without_wall_time(load_records(serial))


# ----------------------------------------------------------------------------- report, replay
def test_report_table_csv_and_plots(tmp_path: Path) -> None:
    config = parse_config(tiny_config(tmp_path))
    run_sweep(config)
    records = load_records(config.output)
    cells = summarize_scores(records)
    table = score_table(cells)
    header = table.splitlines()[0]
    # layouts by fluency, descending: cramped_room (0.5) before asymmetric_advantages (0.43)
    assert header.index("cramped_room") < header.index("asymmetric_advantages")
    assert re.search(r"\| W\+W \| paused \| \d+\.\d ± \d+\.\d \(2\) \|", table)
    report = write_report(records, tmp_path / "report")
    names = {p.name for p in report.files}
    assert names == {"report.md", "summary.csv", "score_vs_fluency.png", "latency_hist.png"}
    for p in report.files:
        assert p.stat().st_size > 0
    assert (tmp_path / "report" / "score_vs_fluency.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    csv_lines = (tmp_path / "report" / "summary.csv").read_text().splitlines()
    assert csv_lines[0].startswith("team,clock,layout,fluency,n,mean,std")
    assert len(csv_lines) == 1 + 8


def test_replay_writes_a_gif_and_a_strip(tmp_path: Path) -> None:
    config = parse_config(
        tiny_config(tmp_path, record=True, horizon=12, seeds=[0], layouts=["cramped_room"], clocks=["paused"])
    )
    run_sweep(config)
    traj = load_trajectory(config.output, episode=1)
    gif = write_replay(traj, tmp_path / "ep.gif")
    assert gif.read_bytes()[:6] == b"GIF89a"
    from PIL import Image

    with Image.open(gif) as im:
        assert im.n_frames == 13
    strip = write_replay(traj, tmp_path / "ep.png", every=4)
    assert strip.read_bytes()[:4] == b"\x89PNG"
    with pytest.raises(UserError, match="--episode: .* has episodes 0..1, got 5"):
        load_trajectory(config.output, episode=5)


def test_replay_without_trajectory_says_how_to_record(tmp_path: Path) -> None:
    config = parse_config(tiny_config(tmp_path, horizon=5, seeds=[0], layouts=["cramped_room"], clocks=["paused"]))
    run_sweep(config)
    with pytest.raises(UserError, match="record: true"):
        load_trajectory(config.output, 0)


# ----------------------------------------------------------------------------- CLI
def test_sweep_report_replay_cli(tmp_path: Path) -> None:
    config = tmp_path / "tiny.yaml"
    import yaml

    config.write_text(yaml.safe_dump(tiny_config(tmp_path, record=True, horizon=20, seeds=[0])))
    done = run_cli("sweep", str(config), "--workers", "2", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "tiny: ran 8 episodes" in done.stdout
    assert "| team | clock | cramped_room (0.50) |" in done.stdout
    assert "8/8 episodes" in done.stderr
    assert (tmp_path / "report" / "score_vs_fluency.png").exists()
    again = run_cli("sweep", str(config), "--no-report", cwd=tmp_path)
    assert "ran 0 episodes" in again.stdout
    assert "8 already finished" in again.stdout
    report = run_cli("report", str(tmp_path / "results.jsonl"), "--out", str(tmp_path / "rep"), cwd=tmp_path)
    assert report.returncode == 0
    assert (tmp_path / "rep" / "report.md").exists()
    replay = run_cli(
        "replay", str(tmp_path / "results.jsonl"), "--episode", "2", "--out", str(tmp_path / "ep.gif"), cwd=tmp_path
    )
    assert replay.returncode == 0, replay.stderr
    assert (tmp_path / "ep.gif").read_bytes()[:3] == b"GIF"


@pytest.mark.slow
def test_cli_errors_are_one_line(tmp_path: Path) -> None:
    config = tmp_path / "bad.yaml"
    config.write_text("teams: [{name: t, partners: [greedy, gredy]}]\n")
    done = run_cli("sweep", str(config), cwd=tmp_path)
    assert done.returncode == 2
    assert done.stderr.strip().count("\n") == 0
    assert "teams[0].partners[1].name: unknown policy 'gredy'" in done.stderr
    missing = run_cli("report", str(tmp_path / "nope.jsonl"), cwd=tmp_path)
    assert missing.returncode == 2
    assert "no such results file" in missing.stderr


def test_ray_missing_is_a_clear_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)
    config = parse_config(tiny_config(tmp_path))
    with pytest.raises(UserError, match=re.escape("pip install 'overcooked-pz[ray]'")):
        run_sweep(config, executor="ray")


# ----------------------------------------------------------------------------- shipped configs
def test_quickstart_config_is_valid_and_small() -> None:
    config = load_config(REPO / "configs" / "quickstart.yaml")
    assert config.horizon == 400
    assert len(config.clocks) == 2
    assert config.record
    assert {c.mode for c in config.clocks} == {"paused", "realtime"}
    fluencies = [config.fluency[n] for n in config.layouts]
    assert max(fluencies) - min(fluencies) >= 0.5, "the quickstart spans teaming fluency"
    assert config.num_episodes <= 150
    slow = config.teams[1].partners[0]
    assert slow.deliberate == {"module": "decide", "while_thinking": "stay"}


@pytest.mark.parametrize(("seeds", "expected"), [(3, (0, 1, 2)), ([3], (3,)), ({"n": 2, "start": 5}, (5, 6))])
def test_bare_seed_count_means_that_many_seeds(tmp_path: Path, seeds: Any, expected: tuple[int, ...]) -> None:
    assert parse_config(tiny_config(tmp_path, seeds=seeds)).seeds == expected


@pytest.mark.slow
def test_paper_overall_config() -> None:
    path = REPO / "experiments" / "paper_overall" / "config.yaml"
    if not {"monta_07", "monta_19", "monta_27"} <= set(benchmark_layout_names()):
        with pytest.raises(UserError, match=r"layouts\[0\]: unknown layout 'monta_07'"):
            load_config(path)
        return
    config = load_config(path)
    assert config.layouts == ("monta_07", "monta_19", "monta_27")
    assert config.seeds == (0, 1, 2, 3, 4)
    assert [c.mode for c in config.clocks] == ["paused", "realtime"]
    assert all(t.partners[1].name in ("greedy", "instructable") for t in config.teams)
    assert {t.partners[0].name for t in config.teams} >= {"greedy", "saa", "monta"}


def test_dry_run_lists_pending_episodes(tmp_path: Path) -> None:
    import yaml

    config = tmp_path / "tiny.yaml"
    config.write_text(yaml.safe_dump(tiny_config(tmp_path)))
    done = run_cli("sweep", str(config), "--dry-run", "--limit", "3", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "16 episodes (2 teams x 2 layouts x 2 clocks x 2 seeds)" in done.stdout
    assert "0 already in" in done.stdout
    assert done.stdout.count("  W+W  cramped_room") == 3
    assert not (tmp_path / "results.jsonl").exists()


def test_trajectories_live_beside_the_results(tmp_path: Path) -> None:
    config = parse_config(tiny_config(tmp_path, record=True, horizon=6, seeds=[0], clocks=["paused"]))
    run_sweep(config)
    records = load_records(config.output)
    assert [r for r in records if "trajectory" in r] == []
    assert all(r["trajectory_file"].startswith("results.trajectories/") for r in records)
    files = sorted((tmp_path / "results.trajectories").iterdir())
    assert len(files) == 4
    assert all(f.name.endswith(".json.gz") for f in files)
    traj = load_trajectory(tmp_path / records[0]["trajectory_file"])
    assert traj == load_trajectory(config.output, 0)
    assert len(traj["states"]) == 7


def test_two_sweeps_cannot_write_one_file(tmp_path: Path) -> None:
    config = parse_config(tiny_config(tmp_path))
    results = ResultsFile(config.output)
    results.prepare()
    with results.lock():
        with pytest.raises(UserError, match="another sweep is writing to this results file"):
            run_sweep(config)
    assert run_sweep(config).ran == 16


def test_old_dynamics_reaches_planning_partners(tmp_path: Path) -> None:
    from overcooked_pz.harness.runner import _with_dynamics

    config = parse_config(tiny_config(tmp_path, old_dynamics=True))
    greedy, stay = config.teams[1].partners
    assert _with_dynamics(greedy, True).params == {"old_dynamics": True}
    assert _with_dynamics(stay, True) == stay
    assert _with_dynamics(greedy, False) == greedy


def test_report_puts_many_layouts_in_rows_and_reports_the_fluency_trend() -> None:
    from overcooked_pz.harness.report import Cell, fluency_correlations

    fields = list(Cell.__dataclass_fields__)
    cells = []
    for k, fluency in enumerate([0.9, 0.7, 0.5, 0.3, 0.1]):
        values = {
            "team": "T",
            "clock": "paused",
            "layout": f"L{k}",
            "fluency": fluency,
            "n": 1,
            "mean": 100.0 - 20 * k,
            "std": 0.0,
        }
        cells.append(Cell(**{f: values.get(f, 0.0) for f in fields}))
    table = score_table(cells)
    lines = table.splitlines()
    assert lines[0] == "| layout (fluency) | T |"
    assert lines[2].startswith("| L0 (0.90) | 100.0 ± 0.0 (1) |")
    [(label, rho)] = fluency_correlations(cells)
    assert label == "T [paused]"
    assert rho == pytest.approx(1.0)
    assert "Spearman correlation of mean score with fluency, T [paused]: +1.00" in table


def test_config_files_that_are_not_yaml_mappings_are_named_with_the_line(tmp_path: Path) -> None:
    from overcooked_pz.yaml_io import read_yaml_mapping

    broken = tmp_path / "broken.yaml"
    broken.write_text("name: x\nteams: [a, b\n")
    with pytest.raises(UserError, match=r"broken.yaml: line \d+: invalid YAML"):
        load_config(broken)
    listed = tmp_path / "list.yaml"
    listed.write_text("- 1\n- 2\n")
    with pytest.raises(UserError, match=r"list.yaml: expected a mapping of sets and models, got list"):
        read_yaml_mapping(listed, UserError, "sets and models")
    with pytest.raises(UserError, match=r"missing.yaml: cannot read"):
        load_config(tmp_path / "missing.yaml")


def test_config_files_that_are_not_utf8_or_nest_too_deeply_get_one_line(tmp_path: Path) -> None:
    latin = tmp_path / "latin.yaml"
    latin.write_bytes(b"name: caf\xe9\n")
    with pytest.raises(UserError, match=r"latin.yaml: not UTF-8 text \(byte 9: b'\\xe9'\)"):
        load_config(latin)
    deep = tmp_path / "deep.yaml"
    deep.write_text("teams: " + "[" * 3000 + "]" * 3000 + "\n")
    with pytest.raises(UserError, match=r"deep.yaml: invalid YAML: nested too deeply"):
        load_config(deep)


def test_bad_policy_parameters_are_refused_by_dry_run_not_inside_the_episode(tmp_path: Path) -> None:
    import sys

    import yaml

    path = tmp_path / "noisy.yaml"
    data = tiny_config(tmp_path, teams=[{"partners": ["stay", {"name": "greedy", "params": {"noise": "lots"}}]}])
    path.write_text(yaml.safe_dump(data))
    done = subprocess.run(
        [sys.executable, "-m", "overcooked_pz", "sweep", str(path), "--dry-run"],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(REPO)},
    )
    assert done.returncode == 2
    assert done.stderr.strip().splitlines()[-1].endswith(
        "noisy.yaml: teams[0].partners[1].params.noise: expected a number, got 'lots'"
    )
    assert "Traceback" not in done.stderr
