"""The benchmark runner: ``python -m benchmarks`` lists every benchmark, runs the ones named and
refuses an unknown name in one line; every benchmark answers ``--help`` without running."""

from __future__ import annotations

import pytest

from benchmarks import benchmark_names
from benchmarks.__main__ import main

EXPECTED = {
    "adapters", "backends", "bc_partner", "chooser", "env", "fluency", "harness", "mode_check", "monitor",
    "monitor_depth",
    "parsing", "planning", "policies", "resolve", "vector",
}  # fmt: skip


def test_the_listing_names_every_benchmark(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 0
    listed = {line.split()[0] for line in capsys.readouterr().out.splitlines()[1:]}
    assert listed == EXPECTED


def test_the_runner_knows_every_benchmark_module() -> None:
    assert set(benchmark_names()) == EXPECTED


def test_an_unknown_benchmark_is_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["planing"]) == 2
    assert capsys.readouterr().err.strip() == (
        "python -m benchmarks: unknown benchmark 'planing' (known: " + ", ".join(sorted(EXPECTED)) + ")"
    )


def test_options_for_several_benchmarks_at_once_are_refused(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["env", "planning", "--steps", "10"]) == 2
    assert "options go to one benchmark at a time" in capsys.readouterr().err


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_every_benchmark_answers_help_without_running(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main([name, "--help"]) == 0
    assert f"usage: python -m benchmarks {name}" in capsys.readouterr().out


def test_a_named_benchmark_runs_and_reports_its_ratio(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["policies", "--ticks", "20", "--layouts", "cramped_room", "--policies", "greedy"]) == 0
    out = capsys.readouterr().out
    row = next(line for line in out.splitlines() if line.startswith("greedy"))
    assert row.split()[4].endswith("x")
