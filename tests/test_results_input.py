"""Results files as untrusted input: every bad record is one line naming the file, line, field and
value (never a traceback, never ``nan ± nan``), lines are read bounded, a full disk keeps the
finished records, and ``report`` takes a sweep's folder and shows layouts by name."""

from __future__ import annotations

import errno
import json
import math
import os
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from overcooked_pz.cli import main
from overcooked_pz.errors import UserError
from overcooked_pz.harness import results as results_module
from overcooked_pz.harness.gain import activity
from overcooked_pz.harness.report import interval_table, named_layouts, score_table, summarize_scores
from overcooked_pz.harness.results import ResultsFile, load_records

GOOD: dict[str, Any] = {
    "config_hash": "abc",
    "team": "GA+GA",
    "layout": "cramped_room",
    "seed": 0,
    "clock": "paused",
    "score": 20.0,
}


def write_lines(path: Path, *records: dict[str, Any] | str) -> Path:
    path.write_text("".join((r if isinstance(r, str) else json.dumps(r)) + "\n" for r in records))
    return path


def only_error_line(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1, err
    return err.strip()


@pytest.mark.parametrize(
    ("bad", "message"),
    [
        ({**GOOD, "score": "abc"}, "line 2: score: expected a number in [-1e+09, 1e+09], got 'abc'"),
        ({**GOOD, "score": 1e308}, "line 2: score: at most 1e+09 (no game scores that much"),
        ({k: v for k, v in GOOD.items() if k != "team"}, "line 2: team: required"),
        ({**GOOD, "seed": "zz"}, "line 2: seed: expected an integer >= 0, got 'zz'"),
        (json.dumps({**GOOD, "seed": 1}).replace("20.0", "NaN"), "line 2: score: expected a number in [-1e+09, 1e+09], got nan"),
        (json.dumps({**GOOD, "seed": 1}).replace("20.0", "-Infinity"), "line 2: score: expected a number in"),
        ({**GOOD, "seed": 1, "deliveries": "many"}, "line 2: deliveries: expected a number in [0, 1e+09], got 'many'"),
        ({**GOOD, "seed": 1, "latency_samples": {"p0.decide": ["slow"]}}, "line 2: latency_samples.p0.decide[0]: "),
    ],
)
def test_report_refuses_a_bad_record_in_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], bad: dict[str, Any] | str, message: str
) -> None:
    path = write_lines(tmp_path / "results.jsonl", GOOD, bad)
    assert main(["report", str(path)]) == 2
    line = only_error_line(capsys)
    assert line.startswith(f"overcooked-pz report: error: {path}: {message}")


def test_an_over_long_line_is_refused_without_reading_it_whole(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(results_module, "MAX_LINE_BYTES", 1000)  # stands for 16 MiB (a 100 MB line)
    path = write_lines(tmp_path / "results.jsonl", GOOD, json.dumps({**GOOD, "team": "x" * 50_000}))
    assert main(["report", str(path)]) == 2
    assert only_error_line(capsys).endswith(f"{path}: line 2: longer than 0 MiB, not a record")


def test_a_resumed_sweep_moves_an_over_long_line_aside_and_keeps_the_rest(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(results_module, "MAX_LINE_BYTES", 1000)
    huge = json.dumps({**GOOD, "team": "x" * 50_000})
    path = write_lines(tmp_path / "results.jsonl", GOOD, huge, {**GOOD, "seed": 1})
    results = ResultsFile(path)
    assert [r["seed"] for r in results.records()] == [0, 1]
    results.repair()
    assert [json.loads(line)["seed"] for line in path.read_text().splitlines()] == [0, 1]
    assert results.rejected_path.read_text() == huge + "\n"


def test_a_record_the_sweep_cannot_use_is_skipped_when_resuming(tmp_path: Path) -> None:
    path = write_lines(tmp_path / "results.jsonl", GOOD, {**GOOD, "seed": "zz"})
    assert ResultsFile(path).records() == [GOOD]


def test_disk_full_while_appending_is_one_line_and_keeps_the_finished_records(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = write_lines(tmp_path / "results.jsonl", GOOD)
    before = path.read_bytes()
    real_write = os.write
    started: list[int] = []

    def half_then_full(fd: int, data: Any) -> int:
        if started:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        if b'"seed":1' not in bytes(data):
            return real_write(fd, data)
        started.append(fd)
        return real_write(fd, bytes(data[:10]))  # a partial write, then the disk is full

    monkeypatch.setattr(os, "write", half_then_full)
    with pytest.raises(UserError, match=r"results.jsonl: cannot write an episode's record: No space left on device; "):
        ResultsFile(path).append({**GOOD, "seed": 1})
    monkeypatch.undo()
    assert path.read_bytes() == before


def test_report_on_a_folder_reads_its_results_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    write_lines(tmp_path / "results.jsonl", GOOD, {**GOOD, "seed": 1, "score": 40.0})
    assert main(["report", str(tmp_path), "--out", str(tmp_path / "rep")]) == 0
    assert "30.0 ± 14.1 (2)" in capsys.readouterr().out


def test_report_on_a_folder_without_results_says_what_it_holds(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    write_lines(tmp_path / "other.jsonl", GOOD)
    assert main(["report", str(tmp_path)]) == 2
    assert only_error_line(capsys).endswith(
        f"{tmp_path}: a folder without results.jsonl; it holds other.jsonl: "
        f"give one, e.g. overcooked-pz report {tmp_path / 'other.jsonl'}"
    )


def test_layouts_are_shown_by_name_not_by_file(tmp_path: Path) -> None:
    kitchen = tmp_path / "kitchen.yaml"
    kitchen.write_text("name: tiny kitchen\ngrid: |\n  XXPXX\n  O1 2D\n  XXSXX\n")
    records = [
        {**GOOD, "layout": "gone/old_file.layout", "layout_name": "recorded name"},
        {**GOOD, "layout": str(kitchen)},
        {**GOOD, "layout": "gone/vanished.json"},
        GOOD,
    ]
    assert [r["layout"] for r in named_layouts(records)] == ["recorded name", "tiny kitchen", "vanished", "cramped_room"]


def test_two_files_of_one_name_keep_their_paths(tmp_path: Path) -> None:
    records = [
        {**GOOD, "layout": "a/k.layout", "layout_name": "kitchen"},
        {**GOOD, "layout": "b/k.layout", "layout_name": "kitchen"},
    ]
    assert [r["layout"] for r in named_layouts(records)] == ["a/k.layout", "b/k.layout"]


JSON_SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**20), 10**20),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=5),
)
FIELDS = ("team", "layout", "seed", "clock", "score", "fluency", "deliveries", "latency_samples", "layout_name")


@st.composite
def records(draw: st.DrawFn) -> dict[str, Any]:
    """A plausible record with a few fields replaced by random JSON (or removed)."""
    rec: dict[str, Any] = {**GOOD, "seed": draw(st.integers(0, 3)), "score": draw(st.floats(-100, 100))}
    for key in draw(st.lists(st.sampled_from(FIELDS), max_size=3, unique=True)):
        choice = draw(st.integers(0, 3))
        if choice == 0:
            rec.pop(key, None)
        elif choice == 1:
            rec[key] = draw(st.lists(JSON_SCALARS, max_size=2))
        elif choice == 2:
            rec[key] = {"p0.x": draw(st.lists(JSON_SCALARS, max_size=2))}
        else:
            rec[key] = draw(JSON_SCALARS)
    return rec


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(recs=st.lists(records(), min_size=1, max_size=4))
def test_any_results_file_is_reported_or_refused_in_one_line(tmp_path: Path, recs: list[dict[str, Any]]) -> None:
    path = tmp_path / "fuzz.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in recs))  # NaN and Infinity written as JSON allows
    try:
        loaded = load_records(path)
    except UserError as exc:
        assert "\n" not in str(exc)
        return
    cells = summarize_scores(named_layouts(loaded))
    assert all(math.isfinite(c.mean) and math.isfinite(c.std) for c in cells)
    assert "nan" not in score_table(cells) + interval_table(loaded, None, 0)


def test_a_sweep_on_a_full_disk_stops_in_one_line_and_keeps_its_finished_episodes(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import yaml

    output = tmp_path / "results.jsonl"
    config = {
        "teams": [{"name": "GA+GA", "partners": ["greedy", "greedy"]}],
        "layouts": ["cramped_room"],
        "seeds": 3,
        "horizon": 5,
        "output": str(output),
    }
    (tmp_path / "tiny.yaml").write_text(yaml.safe_dump(config))
    real = results_module._append_durably
    calls: list[bytes] = []

    def full_after_one(path: Path, data: bytes) -> None:
        calls.append(data)
        if len(calls) > 1:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        real(path, data)

    monkeypatch.setattr(results_module, "_append_durably", full_after_one)
    assert main(["sweep", str(tmp_path / "tiny.yaml"), "--quiet", "--no-report"]) == 2
    line = only_error_line(capsys)
    assert line.startswith(f"overcooked-pz sweep: error: {output}: cannot write an episode's record: No space left")
    assert len(ResultsFile(output).records()) == 1


def test_a_null_counter_reads_as_zero_in_the_score_table(tmp_path: Path) -> None:
    # Found by the fuzz test above: the schema allows ``"deliveries": null``, and the table crashed on it.
    path = tmp_path / "null.jsonl"
    path.write_text(json.dumps({**GOOD, "deliveries": None}) + "\n" + json.dumps({**GOOD, "seed": 1, "deliveries": 4}) + "\n")
    (cell,) = summarize_scores(named_layouts(load_records(path)))
    assert cell.deliveries == 2.0


def test_a_null_adaptation_count_reads_as_no_adaptation_in_the_activity_counts(tmp_path: Path) -> None:
    path = tmp_path / "null.jsonl"
    path.write_text(json.dumps({**GOOD, "adaptations": None}) + "\n" + json.dumps({**GOOD, "seed": 1, "adaptations": 3}) + "\n")
    counts = activity(load_records(path))
    assert (counts.adapted, counts.adaptations) == (1, 3)
