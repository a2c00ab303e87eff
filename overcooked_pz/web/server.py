"""The play server: a page per person, a websocket per page, one ticking game per session.

Everything the server knows lives in a :class:`GameHub` stored on the aiohttp application (no
module globals), so tests can run several servers in one process. A session id (in the page's
URL and a cookie) names one person's game: a dropped connection leaves the game running for
``grace_s`` seconds, and a page that reconnects with the same id picks it up where it is.

Socket protocol (JSON text frames, at most :data:`MAX_FRAME_BYTES` each). From the page:
``{"type": "join", "layout": NAME?}``, ``{"type": "action", "action": "north"|"south"|"east"|
"west"|"stay"|"interact"}``, ``{"type": "chat", "text": "..."}``, ``{"type": "restart"}``,
``{"type": "ping"}``. From the server: ``hello`` (the whole game, on join), ``tick``,
``message`` (a panel line), ``over``, ``pong`` and ``error`` (``{"type": "error", "error":
"..."}``, the answer to anything malformed, however deeply nested; the connection stays open).

Safety (:mod:`overcooked_pz.web.guard`): requests for this server's own host names only (DNS
rebinding), same-origin pages only (``--allow-origin`` widens it), an access token when bound
beyond loopback, session ids issued (signed) by the server, never adopted from a client, at most
``max_sessions_per_client`` sessions per client address, and a socket that never joins is closed
after ``join_timeout_s`` seconds, so nobody can fill the server with idle sockets. Slow or too many
connections are handled below the application (:mod:`overcooked_pz.web.serving`). The whole
protocol: docs/web-protocol.md.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from aiohttp import WSMsgType, web

from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout, layout_names, load_layout
from overcooked_pz.web.games import Game, GameConfig, PolicyFactory
from overcooked_pz.web.guard import Access, IdIssuer, guard
from overcooked_pz.web.recording import Recorder

log = logging.getLogger(__name__)

STATIC_DIR = Path(__file__).parent / "static"
MAX_FRAME_BYTES = 4096
"""Larger frames are answered with an error (and ignored)."""
HARD_FRAME_BYTES = 65536
"""Larger frames close the connection (aiohttp refuses to read them)."""
SESSION_RE = re.compile(r"^[A-Za-z0-9_-]{8,64}$")
SESSION_COOKIE = "opz_session"


@dataclass(frozen=True)
class ServerConfig:
    """The server's settings (the ``play`` command's options)."""

    game: GameConfig = field(default_factory=GameConfig)
    db_path: str | None = None
    grace_s: float = 60.0
    max_sessions: int = 64
    layouts: tuple[str, ...] = ()
    """Layouts a page may ask for (``?layout=NAME``); empty means every shipped layout."""
    max_sessions_per_client: int = 8
    """Sessions one client address may hold at once (tabs of one person, not a flood)."""
    join_timeout_s: float = 5.0
    """A session with no game this long after its socket opened is closed and forgotten."""
    access: Access = field(default_factory=Access)


def valid_session(value: Any, ids: IdIssuer) -> bool:
    """A well-formed session id this server issued (a made-up or edited one is not)."""
    return isinstance(value, str) and bool(SESSION_RE.match(value)) and ids.valid(value)


def default_policy_factory(config: GameConfig) -> PolicyFactory:
    """Policies by registry name (:func:`overcooked_pz.plugins.make_policy`) or ``module:Class``."""
    from overcooked_pz.harness.config import PartnerSpec
    from overcooked_pz.harness.runner import build_policy

    spec = PartnerSpec(config.partner, dict(config.partner_params))

    def factory() -> Any:
        return build_policy(spec)

    factory()  # fail at start-up, not in the first person's game
    return factory


class Session:
    """One person's game and the sockets showing it."""

    def __init__(self, session_id: str, client: str, now: float) -> None:
        self.id = session_id
        self.client = client
        self.created_at = now
        self.game: Game | None = None
        self.sockets: set[web.WebSocketResponse] = set()
        self.pending: set[web.WebSocketResponse] = set()
        """Sockets open on this session that have not joined yet."""
        self.task: asyncio.Task[None] | None = None
        self.left_at: float | None = None


class GameHub:
    """All live sessions of one server, their tick loops and the recorder."""

    def __init__(self, config: ServerConfig, policy_factory: PolicyFactory) -> None:
        self.config = config
        self.policy_factory = policy_factory
        self.recorder = Recorder(config.db_path) if config.db_path else None
        if self.recorder is not None and self.recorder.aborted:
            log.warning(
                "%s: %d game(s) cut off by an earlier server crash marked 'aborted'"
                " (export them with 'play export --include-aborted')",
                config.db_path,
                self.recorder.aborted,
            )
        self.sessions: dict[str, Session] = {}
        self.ids = IdIssuer()
        """Signs the session ids this server hands out (a fresh secret per server run)."""
        self.allowed_layouts = frozenset(config.layouts or layout_names())
        self._layouts: dict[str, Layout] = {}
        self._seed = 0
        self._janitor: asyncio.Task[None] | None = None

    # ------------------------------------------------------------------ games
    def layout(self, name: Any) -> Layout:
        """A shipped layout by name; never a path from the page."""
        name = self.config.game.layout if name is None else name
        if not isinstance(name, str) or name not in self.allowed_layouts:
            raise UserError(f"unknown layout {str(name)[:40]!r}")
        if name not in self._layouts:
            self._layouts[name] = load_layout(name)
        return self._layouts[name]

    def new_game(self, session: Session, layout_name: Any) -> Game:
        layout = self.layout(layout_name)
        self._seed = self.recorder.next_game_id() if self.recorder is not None else self._seed + 1
        game = Game(self.config.game, layout, self.policy_factory(), session.id, self.recorder, seed=self._seed)
        session.game = game
        session.task = asyncio.get_running_loop().create_task(self._tick_loop(session, game))
        return game

    def session(self, session_id: str, client: str = "") -> Session:
        if session_id not in self.sessions:
            if len(self.sessions) >= self.config.max_sessions:
                raise UserError("the server is full; try again later")
            mine = sum(1 for s in self.sessions.values() if s.client == client)
            if mine >= self.config.max_sessions_per_client:
                raise UserError(
                    f"too many sessions from your address (at most {self.config.max_sessions_per_client}); close a tab"
                )
            self.sessions[session_id] = Session(session_id, client, asyncio.get_running_loop().time())
        return self.sessions[session_id]

    async def _tick_loop(self, session: Session, game: Game) -> None:
        """Tick at a fixed rate from a fixed start, so slow ticks do not add up to drift."""
        loop = asyncio.get_running_loop()
        period = 1.0 / game.config.tick_hz
        next_at = loop.time() + period
        try:
            while game.running:
                await asyncio.sleep(max(0.0, next_at - loop.time()))
                next_at += period
                if loop.time() - next_at > 5 * period:  # far behind (a suspended laptop): skip ahead
                    next_at = loop.time() + period
                if not game.running:
                    break
                result = game.advance()
                for line in result.messages:
                    await self.broadcast(session, {"type": "message", "message": line.to_json()})
                await self.broadcast(session, game.tick_frame(result))
                if result.over:
                    await self.broadcast(session, {"type": "over", "score": game.score, "deliveries": game.deliveries})
        except asyncio.CancelledError:
            game.finish("interrupted")
            raise
        except Exception:
            log.exception("game %s of session %s crashed", game.game_id, session.id)
            game.finish("interrupted")

    async def broadcast(self, session: Session, payload: Mapping[str, Any]) -> None:
        text = json.dumps(payload, separators=(",", ":"))
        for ws in list(session.sockets):
            try:
                await ws.send_str(text)
            except (ConnectionError, RuntimeError):
                session.sockets.discard(ws)

    # ------------------------------------------------------------------ connections
    def attach(self, session: Session, ws: web.WebSocketResponse) -> None:
        session.sockets.add(ws)
        session.left_at = None

    def detach(self, session: Session, ws: web.WebSocketResponse) -> None:
        session.sockets.discard(ws)
        if not session.sockets:
            session.left_at = asyncio.get_running_loop().time()

    def sweep(self) -> list[web.WebSocketResponse]:
        """Give up on sessions whose person has been gone longer than the grace period, and on
        sessions that never joined a game within ``join_timeout_s``; returns the sockets of the
        latter, for the janitor to close."""
        now = asyncio.get_running_loop().time()
        to_close: list[web.WebSocketResponse] = []
        for sid, session in list(self.sessions.items()):
            if session.game is None and now - session.created_at >= self.config.join_timeout_s:
                log.info("session %s never joined a game: closed", sid)
                to_close += [*session.pending, *session.sockets]
                del self.sessions[sid]
                continue
            if session.sockets or session.left_at is None or now - session.left_at < self.config.grace_s:
                continue
            if session.game is not None and session.game.running:
                log.info(
                    "session %s gone for %.0f s: game %s abandoned", sid, now - session.left_at, session.game.game_id
                )
                session.game.finish("abandoned")
            del self.sessions[sid]
        return to_close

    async def _janitor_loop(self) -> None:
        while True:
            await asyncio.sleep(max(0.05, min(1.0, self.config.grace_s / 4, self.config.join_timeout_s / 4)))
            for ws in self.sweep():
                await _send_error(ws, "no join frame in time: connection closed (reload the page)")
                with contextlib.suppress(ConnectionError, RuntimeError):
                    await ws.close()

    async def start(self, _app: web.Application | None = None) -> None:
        self._janitor = asyncio.get_running_loop().create_task(self._janitor_loop())

    async def close(self, _app: web.Application | None = None) -> None:
        """Stop every game (recorded as interrupted) and close the database."""
        if self._janitor is not None:
            self._janitor.cancel()
        tasks = [s.task for s in self.sessions.values() if s.task is not None and not s.task.done()]
        for task in tasks:
            task.cancel()
        for task in tasks:
            with contextlib.suppress(asyncio.CancelledError):
                await task
        for session in self.sessions.values():
            if session.game is not None:
                session.game.finish("interrupted")
            for ws in list(session.sockets):
                await ws.close()
        if self.recorder is not None:
            self.recorder.close()

    # ------------------------------------------------------------------ frames
    async def handle(self, session: Session, ws: web.WebSocketResponse, data: Mapping[str, Any]) -> None:
        """One frame from the page; bad input raises :class:`UserError`."""
        kind = data.get("type")
        if kind == "ping":
            await ws.send_json({"type": "pong"})
            return
        if kind == "join":
            if data.get("layout") is not None:
                self.layout(data["layout"])  # a bad name is refused even when resuming
            game = session.game
            if game is None:
                game = self.new_game(session, data.get("layout"))
            session.pending.discard(ws)
            self.attach(session, ws)
            await ws.send_json({**game.snapshot(), "type": "hello", "resumed": game.tick > 0})
            return
        game = session.game
        if game is None or ws not in session.sockets:
            raise UserError("send a join frame first")
        if kind == "action":
            game.set_action(data.get("action"))
        elif kind == "chat":
            line = game.add_chat(data.get("text"))
            await self.broadcast(session, {"type": "message", "message": line.to_json()})
        elif kind == "restart":
            if game.running:
                raise UserError("the game is still running")
            game = self.new_game(session, data.get("layout", game.layout.name))
            await self.broadcast(session, {**game.snapshot(), "type": "hello", "resumed": False})
        else:
            raise UserError(f"unknown frame type {str(kind)[:40]!r} (known: join, action, chat, restart, ping)")


HUB_KEY: web.AppKey[GameHub] = web.AppKey("hub", GameHub)


def parse_frame(raw: str) -> dict[str, Any]:
    """A text frame as a JSON object, or a :class:`UserError` saying what is wrong."""
    if len(raw.encode("utf-8", "replace")) > MAX_FRAME_BYTES:
        raise UserError(f"frame too large (at most {MAX_FRAME_BYTES} bytes)")
    try:
        data = json.loads(raw)
    except (ValueError, RecursionError):  # RecursionError: nested deeper than the parser's stack
        raise UserError("frame is not valid JSON") from None
    if not isinstance(data, dict):
        raise UserError("frame must be a JSON object")
    return data


async def _send_error(ws: web.WebSocketResponse, message: str) -> None:
    with contextlib.suppress(ConnectionError, RuntimeError):
        await ws.send_json({"type": "error", "error": message})


async def websocket(request: web.Request) -> web.WebSocketResponse:
    hub = request.app[HUB_KEY]
    ws = web.WebSocketResponse(max_msg_size=HARD_FRAME_BYTES, heartbeat=20)
    await ws.prepare(request)
    session_id = request.query.get("session")
    if not valid_session(session_id, hub.ids):
        await _send_error(ws, "missing, malformed or unknown session id (reload the page: the server issues ids)")
        await ws.close()
        return ws
    try:
        session = hub.session(str(session_id), request.remote or "")
    except UserError as exc:
        await _send_error(ws, str(exc))
        await ws.close()
        return ws
    if ws not in session.sockets:
        session.pending.add(ws)
    try:
        async for msg in ws:
            if msg.type == WSMsgType.TEXT:
                try:
                    await hub.handle(session, ws, parse_frame(msg.data))
                except UserError as exc:
                    await _send_error(ws, str(exc))
                except Exception:
                    log.exception("frame from session %s failed", session.id)
                    await _send_error(ws, "internal error")
            elif msg.type == WSMsgType.BINARY:
                await _send_error(ws, "binary frames are not accepted")
            elif msg.type == WSMsgType.ERROR:
                log.info("session %s: socket error %s", session.id, ws.exception())
                break
    finally:
        session.pending.discard(ws)
        hub.detach(session, ws)
    return ws


def _with_session(request: web.Request, page: str) -> web.StreamResponse:
    """The page, once its URL carries a session id this server issued (from the cookie or made
    here; a client's own id is replaced, never adopted)."""
    ids = request.app[HUB_KEY].ids
    sid = request.query.get("session")
    if not valid_session(sid, ids):
        cookie = request.cookies.get(SESSION_COOKIE)
        sid = cookie if valid_session(cookie, ids) else ids.issue()
        query = dict(request.query)
        query["session"] = str(sid)
        raise web.HTTPFound(request.rel_url.with_query(query))
    response = web.FileResponse(STATIC_DIR / page, headers={"Cache-Control": "no-store"})
    response.set_cookie(SESSION_COOKIE, str(sid), max_age=7 * 24 * 3600, httponly=True, samesite="Strict")
    return response


async def index(request: web.Request) -> web.StreamResponse:
    return _with_session(request, "index.html")


async def layouts(request: web.Request) -> web.Response:
    hub = request.app[HUB_KEY]
    return web.json_response({"default": hub.config.game.layout, "layouts": sorted(hub.allowed_layouts)})


def make_app(config: ServerConfig, policy_factory: PolicyFactory | None = None) -> web.Application:
    """The play application; ``policy_factory`` overrides the partner named in the config."""
    config.game.check()
    if config.game.layout not in (config.layouts or layout_names()):
        raise UserError(f"--layout: unknown layout {config.game.layout!r} (see 'overcooked-pz layouts')")
    hub = GameHub(config, policy_factory or default_policy_factory(config.game))
    hub.layout(config.game.layout)
    app = web.Application(client_max_size=HARD_FRAME_BYTES, middlewares=[guard(config.access)])
    app[HUB_KEY] = hub
    app.router.add_get("/", index)
    app.router.add_get("/ws", websocket)
    app.router.add_get("/api/layouts", layouts)
    app.router.add_static("/static", STATIC_DIR)
    app.on_startup.append(hub.start)
    app.on_shutdown.append(hub.close)
    return app
