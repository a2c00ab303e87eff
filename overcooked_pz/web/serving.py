"""Serving an aiohttp app so that slow or many connections cannot take it down (slowloris).

Below the application, every connection is counted and watched: a connection must send its
complete request headers within :attr:`ServeLimits.header_timeout_s` or it is closed; past
:attr:`ServeLimits.max_connections` open connections (or ``max_connections_per_client`` from one
address) a new one gets a 503 and is closed at once, so the process never runs out of file
descriptors (the cap is kept below ``ulimit -n``). The guard middleware closes every plain HTTP
connection after its response, so each request meets the header deadline; websockets, once
upgraded, are the application's (heartbeat and join timeout). Repeated log lines (refusals,
``accept()`` errors) are rate-limited, and the access log names the path only, never the query
(which may hold the access token). SIGINT and SIGTERM stop the server cleanly (games in progress
are recorded as interrupted) and :func:`serve` returns the signal's name.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import signal
import time
from collections import Counter
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

from aiohttp import web
from aiohttp.abc import AbstractAccessLogger

from overcooked_pz.errors import UserError

log = logging.getLogger(__name__)

HEADER_END = b"\r\n\r\n"
BUSY = b"HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nConnection: close\r\n\r\n"
FD_RESERVE = 64
"""File descriptors kept free of connections (the database, static files, logs)."""


@dataclass(frozen=True)
class ServeLimits:
    """Connection limits of one server (see the module docstring)."""

    header_timeout_s: float = 10.0
    max_connections: int = 200
    max_connections_per_client: int = 64
    log_every_s: float = 10.0
    """The same warning is logged at most once in this long (with a count of those held back)."""

    def check(self) -> ServeLimits:
        if not 0 < self.header_timeout_s <= 600:
            raise UserError(f"header_timeout_s: expected 0..600 seconds, got {self.header_timeout_s!r}")
        if self.max_connections < 1 or self.max_connections_per_client < 1:
            raise UserError("max_connections: expected at least 1")
        return self


def fd_capped(limit: int) -> int:
    """``limit``, lowered to leave :data:`FD_RESERVE` descriptors under the soft ``ulimit -n``."""
    try:
        import resource

        soft, _ = resource.getrlimit(resource.RLIMIT_NOFILE)
    except (ImportError, OSError, ValueError):  # no resource module (Windows)
        return limit
    if soft == resource.RLIM_INFINITY:
        return limit
    return max(1, min(limit, soft - FD_RESERVE))


class RateLimitedFilter(logging.Filter):
    """Lets one record per message (its first line) through every ``every_s`` seconds; the next
    one let through says how many were held back. Keeps a flood of accept errors off the disk."""

    def __init__(self, every_s: float, clock: Callable[[], float] = time.monotonic) -> None:
        super().__init__()
        self.every_s = every_s
        self.clock = clock
        self._last: dict[str, float] = {}
        self._held: Counter[str] = Counter()

    def filter(self, record: logging.LogRecord) -> bool:
        key = f"{record.name}:{str(record.msg).splitlines()[0][:120] if record.msg else ''}"
        now = self.clock()
        if now - self._last.get(key, -float("inf")) < self.every_s:
            self._held[key] += 1
            return False
        if len(self._last) > 1000:  # many distinct messages: forget the old ones
            self._last.clear()
        self._last[key] = now
        held = self._held.pop(key, 0)
        if held:
            record.msg = f"{record.msg} ({held} more like this in the last {self.every_s:g} s not logged)"
        return True


@contextlib.contextmanager
def rate_limited(loggers: tuple[str, ...], every_s: float) -> Iterator[RateLimitedFilter]:
    """The filter on ``loggers`` while the block runs."""
    flt = RateLimitedFilter(every_s)
    for name in loggers:
        logging.getLogger(name).addFilter(flt)
    try:
        yield flt
    finally:
        for name in loggers:
            logging.getLogger(name).removeFilter(flt)


class PathOnlyAccessLogger(AbstractAccessLogger):
    """``client "GET /path" status seconds``: no query string, no Referer (either may carry the token)."""

    def log(self, request: Any, response: Any, time: float) -> None:
        self.logger.info('%s "%s %s" %s %.3fs', request.remote, request.method, request.path, response.status, time)


class _Connections:
    """Open connections of one server, in all and per client address."""

    def __init__(self, limits: ServeLimits) -> None:
        self.limits = limits
        self.max_total = fd_capped(limits.max_connections)
        self.total = 0
        self.by_client: Counter[str] = Counter()

    def admit(self, client: str) -> bool:
        if self.total >= self.max_total:
            log.warning("connection refused: %d connections open (the cap)", self.total)
            return False
        if self.by_client[client] >= self.limits.max_connections_per_client:
            log.warning("connection refused: %s already holds %d connections", client, self.by_client[client])
            return False
        self.total += 1
        self.by_client[client] += 1
        return True

    def release(self, client: str) -> None:
        self.total -= 1
        self.by_client[client] -= 1
        if self.by_client[client] <= 0:
            del self.by_client[client]


class _Watched(asyncio.Protocol):
    """aiohttp's protocol for one connection, admitted by :class:`_Connections` and closed when
    its request headers are not complete in time."""

    def __init__(self, inner: asyncio.Protocol, connections: _Connections) -> None:
        self.inner = inner
        self.connections = connections
        self.client: str | None = None
        self.transport: asyncio.BaseTransport | None = None
        self.timer: asyncio.TimerHandle | None = None
        self.tail = b""

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        peer = transport.get_extra_info("peername")
        client = str(peer[0]) if isinstance(peer, tuple) and peer else "?"
        if not self.connections.admit(client):
            with contextlib.suppress(Exception):
                transport.write(BUSY)  # type: ignore[attr-defined]
            transport.close()
            return
        self.client, self.transport = client, transport
        loop = asyncio.get_running_loop()
        self.timer = loop.call_later(self.connections.limits.header_timeout_s, self._too_slow)
        self.inner.connection_made(transport)

    def _too_slow(self) -> None:
        self.timer = None
        log.warning(
            "closed a connection from %s: no complete request headers in %g s",
            self.client,
            self.connections.limits.header_timeout_s,
        )
        if self.transport is not None:
            self.transport.abort()  # type: ignore[attr-defined]

    def data_received(self, data: bytes) -> None:
        if self.client is None:
            return
        if self.timer is not None:
            if HEADER_END in self.tail + data:
                self.timer.cancel()
                self.timer = None
            else:
                self.tail = (self.tail + data)[-3:]
        self.inner.data_received(data)

    def eof_received(self) -> bool | None:
        return self.inner.eof_received() if self.client is not None else None

    def connection_lost(self, exc: Exception | None) -> None:
        if self.client is None:
            return
        if self.timer is not None:
            self.timer.cancel()
        self.connections.release(self.client)
        self.client = None
        self.inner.connection_lost(exc)

    def pause_writing(self) -> None:
        self.inner.pause_writing()

    def resume_writing(self) -> None:
        self.inner.resume_writing()


@dataclass
class Running:
    """A started server: its port, and how to stop it."""

    runner: web.AppRunner
    server: asyncio.AbstractServer
    connections: _Connections

    @property
    def port(self) -> int:
        return int(self.server.sockets[0].getsockname()[1])

    async def close(self) -> None:
        self.server.close()
        await self.runner.cleanup()  # on_shutdown: games in progress are recorded as interrupted


async def start(app: web.Application, host: str, port: int, limits: ServeLimits | None = None) -> Running:
    """``app`` listening on ``host:port`` (0: any free port) behind the connection watch."""
    limits = (limits or ServeLimits()).check()
    runner = web.AppRunner(app, access_log_class=PathOnlyAccessLogger, handle_signals=False, keepalive_timeout=15)
    await runner.setup()
    connections = _Connections(limits)
    factory = runner.server
    assert factory is not None
    loop = asyncio.get_running_loop()
    try:
        server = await loop.create_server(lambda: _Watched(factory(), connections), host, port, reuse_address=True)
    except OSError as exc:
        await runner.cleanup()
        raise UserError(f"--port {port}: cannot listen on {host}:{port} ({exc.strerror or exc})") from None
    return Running(runner, server, connections)


def serve(app: web.Application, host: str, port: int, limits: ServeLimits | None = None) -> str:
    """Serve until SIGINT or SIGTERM; returns the signal's name once the server has stopped."""
    limits = limits or ServeLimits()
    loggers = ("asyncio", "aiohttp.server", "aiohttp.web", __name__)  # not the access log (-v): each line differs
    with rate_limited(loggers, limits.log_every_s):
        return asyncio.run(_serve(app, host, port, limits))


async def _serve(app: web.Application, host: str, port: int, limits: ServeLimits) -> str:
    loop = asyncio.get_running_loop()
    stop: asyncio.Future[str] = loop.create_future()
    for sig in (signal.SIGINT, signal.SIGTERM):  # before listening: a signal as soon as it listens stops it cleanly
        with contextlib.suppress(NotImplementedError, RuntimeError):  # Windows: Ctrl+C raises instead
            loop.add_signal_handler(sig, lambda s=sig: stop.done() or stop.set_result(s.name))
    running = await start(app, host, port, limits)
    try:
        return await stop
    except (KeyboardInterrupt, asyncio.CancelledError):
        return "SIGINT"
    finally:
        await running.close()
