"""Where episodes run: in this process, a process pool, or a Ray cluster.

Whatever the executor, the parent process alone writes the results file, one record as each
episode finishes, so a kill loses at most the episodes in flight and a rerun resumes.

Process pools stay tied to their parent: workers ignore Ctrl-C (the parent stops them), exit by
themselves when the parent dies (a watchdog thread in each, so ``kill -9`` of a sweep leaves no
worker and, once they are gone, no resource tracker behind), and a worker that dies (``kill -9``,
out of memory) costs a warning and a retry of the episodes it took down, not the sweep.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, TextIO

from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import SweepConfig
from overcooked_pz.harness.keys import changed_parts, describe_changes, record_identity, record_key
from overcooked_pz.harness.results import ResultsFile
from overcooked_pz.harness.runner import EpisodeSpec, episodes, run_episode
from overcooked_pz.progress import Progress

log = logging.getLogger(__name__)
EXECUTORS = ("serial", "process", "ray")
RAY_HINT = "pip install 'overcooked-pz[ray]'"


# ----------------------------------------------------------------------------- executors
def run_serial(specs: Sequence[EpisodeSpec], **_: Any) -> Iterator[dict[str, Any]]:
    for spec in specs:
        yield run_episode(spec)


MAX_POOL_RESTARTS = 3
"""Worker deaths a sweep survives (each retries the episodes in flight) before it gives up."""
PARENT_POLL_S = 0.5
"""How often a pool worker checks that its parent is alive."""


class WorkerLost(UserError):
    """Pool workers kept dying; the records finished so far are saved."""


class SweepInterrupted(KeyboardInterrupt):
    """Ctrl-C or SIGTERM stopped a sweep; ``ran`` records of this run are saved in ``path``."""

    def __init__(self, ran: int, path: str, reason: str = "interrupted") -> None:
        super().__init__(reason)
        self.ran, self.path, self.reason = ran, path, reason


def _worker_init(parent_pid: int) -> None:
    """In each pool worker: leave Ctrl-C to the parent and exit as soon as the parent is gone."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    threading.Thread(target=_watch_parent, args=(parent_pid,), name="parent-watchdog", daemon=True).start()


def _watch_parent(parent_pid: int) -> None:
    while os.getppid() == parent_pid:
        time.sleep(PARENT_POLL_S)
    os._exit(1)  # the parent died (we were re-parented): nobody will read our results


def _stop(pool: ProcessPoolExecutor) -> None:
    """Cancel what is queued and end the workers now (an episode in flight is dropped)."""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.terminate()
    for process in processes:
        process.join(timeout=5)


def run_processes(specs: Sequence[EpisodeSpec], workers: int = 2, **_: Any) -> Iterator[dict[str, Any]]:
    """A pool of ``workers`` processes (spawned: safe with threads, CUDA and model handles),
    yielding records as they finish, at most ``2 * workers`` episodes in flight. A dead worker
    breaks the pool: the episodes in flight are retried in a new one, up to
    :data:`MAX_POOL_RESTARTS` times, then :class:`WorkerLost`."""
    ctx = multiprocessing.get_context("spawn")
    queue: list[EpisodeSpec] = list(specs)
    queue.reverse()  # popped from the end: first spec first
    restarts = 0
    while queue:
        pool = ProcessPoolExecutor(
            max_workers=workers, mp_context=ctx, initializer=_worker_init, initargs=(os.getpid(),)
        )
        in_flight: dict[Future[dict[str, Any]], EpisodeSpec] = {}
        try:
            while queue or in_flight:
                while queue and len(in_flight) < 2 * workers:
                    spec = queue.pop()
                    in_flight[pool.submit(run_episode, spec)] = spec
                finished, _ = wait(in_flight, return_when=FIRST_COMPLETED)
                for future in finished:
                    record = future.result()
                    del in_flight[future]
                    yield record
        except BrokenProcessPool:
            _stop(pool)
            restarts += 1
            lost = list(in_flight.values())
            if restarts > MAX_POOL_RESTARTS:
                raise WorkerLost(
                    f"a worker process died {restarts} times (killed, or out of memory?); gave up on"
                    f" {len(lost) + len(queue)} unfinished episode(s)"
                ) from None
            log.warning(
                "a worker process died (killed, or out of memory?); retrying its %d unfinished episode(s) in a new pool",
                len(lost),
            )
            queue.extend(reversed(lost))
            continue
        except BaseException:  # a failed episode, Ctrl-C, SIGTERM, or the consumer stopped: end the workers
            _stop(pool)
            raise
        pool.shutdown()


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
    changed: tuple[str, ...] = ()
    """One line per setting that changed under an old name (those episodes were rerun)."""


@dataclass(frozen=True)
class Pending:
    """The episodes still to run, how many were skipped, and what changed under an old name."""

    todo: list[EpisodeSpec]
    skipped: int
    changed: tuple[str, ...] = ()


def pending_specs(config: SweepConfig, results: ResultsFile, limit: int | None = None) -> Pending:
    """Episodes not yet in the results file (at most ``limit``). A finished record counts only if
    its settings match; one with the same team, layout, seed and clock name but other settings
    (a clock's latency changed under its old name, an edited layout file) is named in
    ``changed`` and its episode is run again."""
    specs = episodes(config)
    records = results.records()
    done = {record_key(r) for r in records}
    old_settings = {record_identity(r): r.get("settings") for r in records}
    todo = [s for s in specs if s.key not in done]
    changes = []
    for spec in todo:
        if spec.identity not in old_settings:
            continue
        names = {
            "team": spec.team.name,
            "layout": spec.layout,
            "clock": spec.clock.label,
            "run": f"horizon {spec.horizon}",
            "format": "",
        }
        changes += [(part, names[part]) for part in changed_parts(old_settings[spec.identity], dict(spec.settings))]
    skipped = len(specs) - len(todo)
    changed = tuple(describe_changes(changes, str(results.path)))
    return Pending(todo if limit is None else todo[:limit], skipped, changed)


@dataclass
class _Count:
    n: int = 0


def run_sweep(
    config: SweepConfig,
    output: str | None = None,
    executor: str = "serial",
    workers: int = 1,
    limit: int | None = None,
    progress: TextIO | None = None,
) -> SweepSummary:
    """Run a sweep's unfinished episodes and append each record as it finishes.

    The file is locked before anything touches it (a refused second sweep edits nothing), then
    repaired. Ctrl-C (or SIGTERM turned into one by the CLI) raises :class:`SweepInterrupted`
    with the count of records kept; workers that keep dying raise :class:`WorkerLost`."""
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
        pending = pending_specs(config, results, limit)
        if pending.skipped:
            log.info("%s: %d episodes already finished, skipped", results.path, pending.skipped)
        for line in pending.changed:
            log.warning("%s", line)
        count = _Count()
        runner = RUNNERS[executor](pending.todo, workers=workers, address=config.ray_address)
        try:
            _drain(runner, results, Progress(len(pending.todo), progress), count)
        except KeyboardInterrupt as exc:
            raise SweepInterrupted(count.n, str(results.path), str(exc) or "interrupted") from None
        except WorkerLost as exc:
            raise WorkerLost(
                f"{exc}; {count.n} episode(s) finished in this run are saved in {results.path}, rerun to resume"
            ) from None
    return SweepSummary(
        str(results.path), count.n, pending.skipped, config.num_episodes, time.perf_counter() - start, pending.changed
    )


@contextmanager
def _signals_held() -> Iterator[None]:
    """Hold Ctrl-C and SIGTERM for the duration of the block (delivered right after it)."""
    mask = getattr(signal, "pthread_sigmask", None)
    if mask is None or threading.current_thread() is not threading.main_thread():
        yield
        return
    held = {signal.SIGINT, signal.SIGTERM}
    previous = mask(signal.SIG_BLOCK, held)
    try:
        yield
    finally:
        mask(signal.SIG_SETMASK, previous)


def _drain(records: Iterable[dict[str, Any]], results: ResultsFile, bar: Progress, count: _Count) -> None:
    """Append each record as it arrives, counting in ``count`` (kept when interrupted)."""
    try:
        for record in records:
            with _signals_held():  # a stop between the write and the count would under-report
                results.append(record)
                count.n += 1
            bar.update()
    finally:
        bar.close()
        close = getattr(records, "close", None)
        if close is not None:
            close()  # a generator's cleanup (stop the pool) runs now, not at garbage collection
