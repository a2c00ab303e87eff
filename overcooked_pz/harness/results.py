"""The results file: JSON Lines, one finished episode per line, written so a kill loses nothing.

Each record is appended, flushed and fsynced as soon as its episode finishes. An episode's key is
its team, layout, seed and clock plus a hash of every setting that changes its results
(:mod:`overcooked_pz.harness.keys`); rerunning a sweep skips the keys already in the file. A torn
last line (the process was killed mid-write) is ignored and cut off before the next append, so the
file stays valid JSON Lines. A complete line that is not a JSON object (edited by hand, a disk
error) is moved once to ``NAME.jsonl.rejected`` beside the file, with a warning saying so. Both
repairs happen only under the sweep's lock, so a second sweep that is refused edits nothing.

Record fields: ``config_hash``, ``team``, ``partners``, ``layout``, ``fluency``, ``seed``,
``clock``, ``settings`` (hashes of team, layout, clock and run settings), ``horizon``, ``score``, ``score_by_agent``, ``shaped_by_agent``, ``deliveries`` (soups
that earned a reward), ``wasted_deliveries`` (soups served that matched no order),
``collisions`` (ticks where the intended moves collided), ``blocked_steps`` (player-ticks where a
move was blocked by the partner), ``stuck_steps`` (what the policies count as stuck, summed),
``messages``, ``adaptations``, ``instructions`` (policy counters ``adaptations`` and
``instructions_sent``, summed), ``latency`` (``{"p0.monitor": {n, mean, p50, p95, max}}``),
``latency_samples``, ``counters`` (per player), ``failures``, ``wall_time`` (seconds),
``version``, and ``trajectory_file`` when recorded (states and actions per tick, gzipped JSON
under ``NAME.trajectories/``, path relative to the results).
"""

from __future__ import annotations

import contextlib
import gzip
import hashlib
import json
import logging
import os
import re
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.harness.keys import record_key

log = logging.getLogger(__name__)


class ResultsFile:
    """Append-only JSONL of episode records, safe to resume after a kill."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)

    def records(self) -> list[dict[str, Any]]:
        """Every complete record, in file order (a torn last line is left out)."""
        return [rec for _, rec in self._scan()]

    def finished_keys(self) -> set[str]:
        return {record_key(rec) for rec in self.records()}

    def _scan(self) -> Iterator[tuple[int, dict[str, Any]]]:
        """(end offset, record) of each good line; malformed complete lines are logged and skipped."""
        if not self.path.exists():
            return
        offset = 0
        with self.path.open("rb") as f:
            for number, raw in enumerate(f, 1):
                offset += len(raw)
                if not raw.endswith(b"\n"):
                    log.warning("%s: line %d is torn (no newline; killed mid-write?): ignored", self.path, number)
                    return
                try:
                    rec = json.loads(raw)
                except (ValueError, RecursionError):
                    log.warning("%s: line %d is not valid JSON: skipped", self.path, number)
                    continue
                if isinstance(rec, dict):
                    yield offset, rec

    def repair(self) -> int:
        """Cut a torn last line off the file and move invalid complete lines to
        ``NAME.jsonl.rejected``; returns the bytes removed. Call it holding :meth:`lock`."""
        if not self.path.exists():
            return 0
        size = self.path.stat().st_size
        good, bad, rejected = 0, [], []
        with self.path.open("rb") as f:
            for number, raw in enumerate(f, 1):
                if not raw.endswith(b"\n"):
                    break
                if _is_record(raw):
                    good += len(raw)
                else:
                    bad.append(number)
                    rejected.append(raw)
        if rejected:
            self._move_aside(bad, rejected)
        elif good < size:
            with self.path.open("r+b") as f:
                f.truncate(good)
                f.flush()
                os.fsync(f.fileno())
            log.warning("%s: removed a torn last line (%d bytes)", self.path, size - good)
        return size - self.path.stat().st_size

    @property
    def rejected_path(self) -> Path:
        """Where invalid lines go: ``NAME.jsonl.rejected`` beside the file."""
        return self.path.with_name(self.path.name + ".rejected")

    def _move_aside(self, numbers: list[int], lines: list[bytes]) -> None:
        """Append the invalid lines to the ``.rejected`` file, then rewrite the results without
        them (and without a torn tail) through a temporary file and an atomic rename."""
        with self.rejected_path.open("ab") as f:
            f.writelines(line if line.endswith(b"\n") else line + b"\n" for line in lines)
            f.flush()
            os.fsync(f.fileno())
        tmp = self.path.with_name(self.path.name + ".tmp")
        with self.path.open("rb") as src, tmp.open("wb") as dst:
            dst.writelines(raw for raw in src if raw.endswith(b"\n") and _is_record(raw))
            dst.flush()
            os.fsync(dst.fileno())
        os.replace(tmp, self.path)
        shown = ", ".join(map(str, numbers[:5])) + (", ..." if len(numbers) > 5 else "")
        log.warning(
            "%s: moved %d invalid line(s) (line %s) to %s; the finished records are kept",
            self.path,
            len(numbers),
            shown,
            self.rejected_path,
        )

    @property
    def trajectory_dir(self) -> Path:
        """Where recorded trajectories go: ``NAME.trajectories/`` beside ``NAME.jsonl``."""
        return self.path.with_name(self.path.stem + ".trajectories")

    def write_trajectory(self, record: Mapping[str, Any], trajectory: Mapping[str, Any]) -> str:
        """Save a trajectory as gzipped JSON (fsynced); returns its path relative to the results."""
        self.trajectory_dir.mkdir(parents=True, exist_ok=True)
        slug = re.sub(r"[^A-Za-z0-9_.-]+", "-", f"{record['team']}_{record['layout']}_s{record['seed']}")
        digest = hashlib.sha256(record_key(record).encode()).hexdigest()[:10]
        path = self.trajectory_dir / f"{slug}_{digest}.json.gz"
        with path.open("wb") as f:
            f.write(gzip.compress(json.dumps(trajectory, separators=(",", ":")).encode(), compresslevel=6))
            f.flush()
            os.fsync(f.fileno())
        return str(path.relative_to(self.path.parent))

    def append(self, record: Mapping[str, Any]) -> None:
        """Write one record as one line, durably (flush + fsync) before returning. A recorded
        trajectory goes to its own file first, so the line is never written without it."""
        if "trajectory" in record:
            record = dict(record)
            record["trajectory_file"] = self.write_trajectory(record, record.pop("trajectory"))
        line = json.dumps(record, separators=(",", ":"), allow_nan=False) + "\n"
        with self.path.open("a", encoding="utf-8") as f:
            f.write(line)
            f.flush()
            os.fsync(f.fileno())

    @property
    def lock_path(self) -> Path:
        return self.path.with_name(self.path.name + ".lock")

    @contextlib.contextmanager
    def lock(self) -> Iterator[None]:
        """Hold ``NAME.jsonl.lock`` so two sweeps never append to one file at once (POSIX).

        The lock file is removed while still held, so a finished or failed run leaves none; a
        sweep that opened the file just before it was removed finds, after acquiring, that the
        path no longer names its file (or names a newer one) and tries again on the new file.
        """
        try:
            import fcntl
        except ImportError:  # Windows: no advisory locks; one writer is the user's job
            yield
            return
        while True:
            f = self.lock_path.open("a")
            try:
                fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                f.close()
                raise UserError(f"{self.path}: another sweep is writing to this results file") from None
            try:
                same = os.path.samestat(os.fstat(f.fileno()), os.stat(self.lock_path))
            except FileNotFoundError:
                same = False
            if same:
                break
            f.close()  # the holder removed it between our open and our lock: lock the new file
        try:
            yield
        finally:
            with contextlib.suppress(FileNotFoundError):
                self.lock_path.unlink()
            f.close()  # closing releases the lock, after the file is gone

    def prepare(self) -> None:
        """Make the folder before a sweep appends to the file (repairs wait for :meth:`lock`)."""
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise UserError(f"{self.path}: cannot create results folder: {exc.strerror or exc}") from None
        if self.path.is_dir():
            raise UserError(f"{self.path}: is a folder; give a results file path (e.g. results/sweep.jsonl)")


def _is_record(raw: bytes) -> bool:
    """Whether a complete line holds a JSON object (what :meth:`ResultsFile.records` keeps)."""
    try:
        return isinstance(json.loads(raw), dict)
    except (ValueError, RecursionError):
        return False


def load_records(path: str | Path) -> list[dict[str, Any]]:
    """Records of a results file, or a UserError if there is none."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: no such results file")
    records = ResultsFile(path).records()
    if not records:
        raise UserError(f"{path}: no finished episodes in this file")
    return records
