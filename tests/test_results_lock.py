"""The results file's lock: one writer at a time, and no ``.jsonl.lock`` left behind."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from overcooked_pz.errors import UserError
from overcooked_pz.harness.results import ResultsFile

pytestmark = pytest.mark.skipif(os.name != "posix", reason="advisory locks are POSIX")


def test_a_finished_run_leaves_no_lock_file(tmp_path: Path) -> None:
    results = ResultsFile(tmp_path / "results.jsonl")
    with results.lock():
        assert results.lock_path.exists()
    assert not results.lock_path.exists()


def test_a_failed_run_leaves_no_lock_file(tmp_path: Path) -> None:
    results = ResultsFile(tmp_path / "results.jsonl")
    with pytest.raises(RuntimeError, match="episode crashed"), results.lock():
        raise RuntimeError("episode crashed")
    assert not results.lock_path.exists()


def test_a_second_writer_is_refused_while_the_first_holds_the_lock(tmp_path: Path) -> None:
    results = ResultsFile(tmp_path / "results.jsonl")
    with results.lock():
        with pytest.raises(UserError, match="another sweep is writing to this results file"):
            with ResultsFile(results.path).lock():
                pass
        assert results.lock_path.exists()


def test_a_lock_file_removed_under_a_waiting_writer_is_not_trusted(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A writer that opened the old lock file just before its holder removed it must lock the new
    file, or two sweeps would each hold a lock on a different file."""
    import fcntl

    results = ResultsFile(tmp_path / "results.jsonl")
    stale = results.lock_path.open("a")  # opened by us, then removed and re-created by a "holder"
    results.lock_path.unlink()
    results.lock_path.touch()
    real_open = Path.open
    opened: list[int] = []

    def open_stale_first(self: Path, *args: object, **kwargs: object):  # type: ignore[no-untyped-def]
        if self == results.lock_path and not opened:
            opened.append(1)
            return stale
        return real_open(self, *args, **kwargs)

    monkeypatch.setattr(Path, "open", open_stale_first)
    with results.lock():
        other = real_open(results.lock_path, "a")
        with pytest.raises(BlockingIOError, match=r"Errno"):  # the lock is held on the file the path names now
            fcntl.flock(other.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        other.close()
    assert opened == [1]
    assert stale.closed
