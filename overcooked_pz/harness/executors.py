"""Where episodes run: in this process, a process pool, or a Ray cluster.

Whatever the executor, the parent process alone writes the results file, one record as each
episode finishes, so a kill loses at most the episodes in flight and a rerun resumes.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from typing import Any, TextIO

from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import SweepConfig
from overcooked_pz.harness.results import ResultsFile
from overcooked_pz.harness.runner import EpisodeSpec, episodes, run_episode

log = logging.getLogger(__name__)
EXECUTORS = ("serial", "process", "ray")
RAY_HINT = "pip install 'overcooked-pz[ray]'"


# ----------------------------------------------------------------------------- progress
class Progress:
    """A plain-text progress bar: redrawn in place on a terminal, a line every few seconds
    otherwise (logs, CI)."""

    def __init__(
        self, total: int, stream: TextIO | None = None, every_s: float = 5.0, width: int = 30, unit: str = "episodes"
    ) -> None:
        self.total, self.stream, self.every_s, self.width, self.unit = total, stream, every_s, width, unit
        self.done = 0
        self.start = time.perf_counter()
        self._last = -1e9
        self._tty = bool(stream is not None and getattr(stream, "isatty", lambda: False)())

    def line(self) -> str:
        elapsed = time.perf_counter() - self.start
        frac = self.done / self.total if self.total else 1.0
        filled = int(round(frac * self.width))
        rate = self.done / elapsed * 60 if elapsed > 0 else 0.0
        eta = (self.total - self.done) / (self.done / elapsed) if self.done and elapsed > 0 else None
        eta_text = f" eta {eta:.0f}s" if eta is not None and self.done < self.total else ""
        return f"[{'#' * filled}{'.' * (self.width - filled)}] {self.done}/{self.total} {self.unit} {elapsed:.0f}s {rate:.1f}/min{eta_text}"

    def update(self, n: int = 1) -> None:
        self.done += n
        if self.stream is None:
            return
        now = time.perf_counter()
        if self._tty:
            self.stream.write("\r" + self.line())
            self.stream.flush()
        elif now - self._last >= self.every_s or self.done >= self.total:
            self.stream.write(self.line() + "\n")
            self.stream.flush()
            self._last = now

    def close(self) -> None:
        if self.stream is not None and self._tty:
            self.stream.write("\n")
            self.stream.flush()


# ----------------------------------------------------------------------------- executors
def run_serial(specs: Sequence[EpisodeSpec], **_: Any) -> Iterator[dict[str, Any]]:
    for spec in specs:
        yield run_episode(spec)


def run_processes(specs: Sequence[EpisodeSpec], workers: int = 2, **_: Any) -> Iterator[dict[str, Any]]:
    """A pool of ``workers`` processes (spawned: safe with threads, CUDA and model handles),
    yielding records as they finish, at most ``2 * workers`` episodes in flight."""
    ctx = multiprocessing.get_context("spawn")
    pending = iter(specs)
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx)
    try:
        in_flight = {pool.submit(run_episode, s) for s in _take(pending, 2 * workers)}
        while in_flight:
            finished, in_flight = wait(in_flight, return_when=FIRST_COMPLETED)
            for future in finished:
                yield future.result()
            in_flight |= {pool.submit(run_episode, s) for s in _take(pending, len(finished))}
    except BaseException:  # a failed episode or Ctrl-C: drop the queue, do not wait for it
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown()


def _take(it: Iterator[EpisodeSpec], n: int) -> list[EpisodeSpec]:
    out = []
    for _ in range(n):
        try:
            out.append(next(it))
        except StopIteration:
            break
    return out


def import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise UserError(f"--executor ray needs Ray: {RAY_HINT}") from None
    return ray


def run_ray(
    specs: Sequence[EpisodeSpec], address: str | None = None, workers: int | None = None, **_: Any
) -> Iterator[dict[str, Any]]:
    """Episodes as Ray tasks on the cluster at ``address`` (or ``RAY_ADDRESS``, or a local one)."""
    ray = import_ray()
    started_here = False
    if not ray.is_initialized():
        address = address or os.environ.get("RAY_ADDRESS") or None
        kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
        if address is None and workers and workers > 1:  # a local instance: --workers caps its CPUs
            kwargs["num_cpus"] = workers
        ray.init(address=address, **kwargs)
        started_here = True
    try:
        remote = ray.remote(run_episode)
        pending = [remote.remote(s) for s in specs]
        while pending:
            finished, pending = ray.wait(pending, num_returns=1)
            for ref in finished:
                yield ray.get(ref)
    finally:
        if started_here:
            ray.shutdown()


RUNNERS: dict[str, Callable[..., Iterable[dict[str, Any]]]] = {
    "serial": run_serial,
    "process": run_processes,
    "ray": run_ray,
}


@dataclass(frozen=True)
class SweepSummary:
    """What a sweep did: episodes run now, skipped as already finished, and where they went."""

    path: str
    ran: int
    skipped: int
    total: int
    wall_s: float


def pending_specs(config: SweepConfig, results: ResultsFile, limit: int | None = None) -> tuple[list[EpisodeSpec], int]:
    """Episodes not yet in the results file (at most ``limit``), and how many were skipped."""
    specs = episodes(config)
    done = results.finished_keys()
    todo = [s for s in specs if s.key not in done]
    skipped = len(specs) - len(todo)
    return (todo if limit is None else todo[:limit]), skipped


def run_sweep(
    config: SweepConfig,
    output: str | None = None,
    executor: str = "serial",
    workers: int = 1,
    limit: int | None = None,
    progress: TextIO | None = None,
) -> SweepSummary:
    """Run a sweep's unfinished episodes and append each record as it finishes."""
    if executor not in RUNNERS:
        raise UserError(f"--executor: unknown executor {executor!r} (known: {', '.join(EXECUTORS)})")
    if executor == "ray":
        import_ray()
    if workers < 1:
        raise UserError(f"--workers: expected a positive integer, got {workers}")
    results = ResultsFile(output or config.output)
    results.prepare()
    start = time.perf_counter()
    with results.lock():
        results.repair()
        todo, skipped = pending_specs(config, results, limit)
        if skipped:
            log.info("%s: %d episodes already finished, skipped", results.path, skipped)
        ran = _drain(
            RUNNERS[executor](todo, workers=workers, address=config.ray_address), results, Progress(len(todo), progress)
        )
    return SweepSummary(str(results.path), ran, skipped, config.num_episodes, time.perf_counter() - start)


def _drain(records: Iterable[dict[str, Any]], results: ResultsFile, bar: Progress) -> int:
    """Append each record as it arrives; returns how many."""
    ran = 0
    try:
        for record in records:
            results.append(record)
            ran += 1
            bar.update()
    finally:
        bar.close()
    return ran
