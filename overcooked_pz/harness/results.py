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
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict

from overcooked_pz.errors import UserError
from overcooked_pz.harness.keys import record_key
from overcooked_pz.validation import Int, Name, Number, validate

log = logging.getLogger(__name__)

MAX_LINE_BYTES = 16 * 2**20
"""The longest results line read (16 MiB): a record is a few KB (latency samples and failures are
capped), so a longer line is no record, and reading it whole could exhaust memory."""
MAX_SCORE = 1e9
SCORE_WHY = "no game scores that much; squaring it for a spread would overflow"
_COUNT = Annotated[float, Number(0, MAX_SCORE, SCORE_WHY)]


class RecordSchema(BaseModel):
    """The fields of a record that ``report`` and resuming read (others pass through unchecked):
    a hand-edited ``score: "abc"``, ``NaN``, ``1e308`` or a missing ``team`` is named in one line."""

    model_config = ConfigDict(extra="allow", frozen=True)

    team: Name
    layout: Name
    seed: Annotated[int, Int(0)]
    clock: Name
    score: Annotated[float, Number(-MAX_SCORE, MAX_SCORE, SCORE_WHY)]
    config_hash: Name | None = None
    layout_name: Name | None = None
    fluency: Annotated[float, Number(0, 1)] | None = None
    deliveries: _COUNT | None = None
    collisions: _COUNT | None = None
    blocked_steps: _COUNT | None = None
    stuck_steps: _COUNT | None = None
    adaptations: _COUNT | None = None
    instructions: _COUNT | None = None
    latency_samples: dict[str, list[Annotated[float, Number(0)]]] | None = None


def check_record(rec: Any, where: str) -> dict[str, Any]:
    """``rec`` if it is a usable record, else a UserError: ``where: field: expected ..., got VALUE``."""
    if not isinstance(rec, dict):
        raise UserError(f"{where}: expected a JSON object (one episode), got {type(rec).__name__}")
    validate(RecordSchema, rec, where=where)
    return rec


@dataclass(frozen=True)
class _Line:
    number: int
    start: int
    size: int
    raw: bytes | None
    """The line's bytes, or ``None`` for a line longer than :data:`MAX_LINE_BYTES` (not held)."""

    @property
    def complete(self) -> bool:
        return self.raw is None or self.raw.endswith(b"\n")


def _lines(f: Any) -> Iterator[_Line]:
    """Every line of a binary file, reading at most :data:`MAX_LINE_BYTES` + 1 bytes at a time:
    the rest of an over-long line is skipped in chunks, never held."""
    number = start = 0
    while raw := f.readline(MAX_LINE_BYTES + 1):
        number += 1
        size = len(raw)
        if size > MAX_LINE_BYTES and not raw.endswith(b"\n"):
            while raw and not raw.endswith(b"\n"):
                raw = f.readline(MAX_LINE_BYTES)
                size += len(raw)
            yield _Line(number, start, size, None)
        else:
            yield _Line(number, start, size, raw)
        start += size


class ResultsFile:
    """Append-only JSONL of episode records, safe to resume after a kill."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)

    def records(self, strict: bool = False) -> list[dict[str, Any]]:
        """Every complete record, in file order (a torn last line is left out); ``strict``
        refuses a bad line instead of skipping it (see :meth:`_scan`)."""
        return [rec for _, rec in self._scan(strict)]

    def finished_keys(self) -> set[str]:
        return {record_key(rec) for rec in self.records()}

    def _scan(self, strict: bool = False) -> Iterator[tuple[int, dict[str, Any]]]:
        """(end offset, record) of each good line; malformed complete lines are logged and skipped,
        or, with ``strict`` (``report``), refused in one line naming the line, field and value."""
        if not self.path.exists():
            return
        with self.path.open("rb") as f:
            for line in _lines(f):
                where = f"{self.path}: line {line.number}"
                if not line.complete:
                    log.warning("%s is torn (no newline; killed mid-write?): ignored", where)
                    return
                if line.raw is None:
                    if strict:
                        raise UserError(f"{where}: longer than {MAX_LINE_BYTES >> 20} MiB, not a record")
                    log.warning("%s: longer than %d MiB, not a record: skipped", where, MAX_LINE_BYTES >> 20)
                    continue
                try:
                    rec = json.loads(line.raw)
                except (ValueError, RecursionError):
                    if strict:
                        raise UserError(f"{where}: not valid JSON") from None
                    log.warning("%s is not valid JSON: skipped", where)
                    continue
                if strict:
                    yield line.start + line.size, check_record(rec, where)
                elif _valid(rec):
                    yield line.start + line.size, rec
                elif isinstance(rec, dict):
                    log.warning("%s: not a usable record (%s): skipped", where, _problem(rec))

    def repair(self) -> int:
        """Cut a torn last line off the file and move invalid complete lines to
        ``NAME.jsonl.rejected``; returns the bytes removed. Call it holding :meth:`lock`."""
        if not self.path.exists():
            return 0
        size = self.path.stat().st_size
        good, bad = 0, []
        with self.path.open("rb") as f:
            for line in _lines(f):
                if not line.complete:
                    break
                if line.raw is not None and _is_record(line.raw):
                    good += line.size
                else:
                    bad.append(line)
        if bad:
            self._move_aside(bad)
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

    def _move_aside(self, bad: list[_Line]) -> None:
        """Append the invalid lines to the ``.rejected`` file (copied in chunks: a line may be
        huge), then rewrite the results without them (and without a torn tail) through a
        temporary file and an atomic rename."""
        with self.path.open("rb") as src, self.rejected_path.open("ab") as f:
            for line in bad:
                src.seek(line.start)
                _copy_bytes(src, f, line.size)
                if line.raw is not None and not line.raw.endswith(b"\n"):
                    f.write(b"\n")
            f.flush()
            os.fsync(f.fileno())
        tmp = self.path.with_name(self.path.name + ".tmp")
        with self.path.open("rb") as src, tmp.open("wb") as dst:
            dst.writelines(
                line.raw for line in _lines(src) if line.raw is not None and line.complete and _is_record(line.raw)
            )
            dst.flush()
            os.fsync(dst.fileno())
        os.replace(tmp, self.path)
        numbers = [line.number for line in bad]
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
        try:
            if "trajectory" in record:
                record = dict(record)
                record["trajectory_file"] = self.write_trajectory(record, record.pop("trajectory"))
            _append_durably(self.path, (json.dumps(record, separators=(",", ":"), allow_nan=False) + "\n").encode())
        except OSError as exc:
            raise UserError(
                f"{self.path}: cannot write an episode's record: {exc.strerror or exc}; the records already "
                "in the file are kept (free space or fix the folder, then rerun to resume)"
            ) from None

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
    """Whether a complete line holds a usable record (what :meth:`ResultsFile.records` keeps)."""
    try:
        return _valid(json.loads(raw))
    except (ValueError, RecursionError):
        return False


def _problem(rec: Any) -> str | None:
    """Why ``rec`` is no usable record (one line), or ``None``."""
    try:
        check_record(rec, "record")
    except UserError as exc:
        return str(exc).removeprefix("record: ")
    return None


def _valid(rec: Any) -> bool:
    return _problem(rec) is None


def _append_durably(path: Path, data: bytes) -> None:
    """Append ``data`` and fsync; on a failed write (disk full) cut the file back to its old
    length, so no torn line is left for the next run to repair."""
    fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        before = os.fstat(fd).st_size
        try:
            view = memoryview(data)
            while view:
                view = view[os.write(fd, view) :]
            os.fsync(fd)
        except OSError:
            with contextlib.suppress(OSError):
                os.ftruncate(fd, before)
            raise
    finally:
        os.close(fd)


def _copy_bytes(src: Any, dst: Any, size: int, chunk: int = 2**20) -> None:
    while size > 0 and (data := src.read(min(chunk, size))):
        dst.write(data)
        size -= len(data)


def load_records(path: str | Path) -> list[dict[str, Any]]:
    """Records of a results file, or a UserError if there is none."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: no such results file")
    records = ResultsFile(path).records(strict=True)
    if not records:
        raise UserError(f"{path}: no finished episodes in this file")
    return records
