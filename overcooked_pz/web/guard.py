"""Who may talk to the play and study servers: same-origin pages, and with a token when the
server listens beyond this machine.

A browser sends an ``Origin`` header with every websocket handshake and every cross-site POST, so
refusing foreign origins keeps any other web page the person visits from opening a game socket or
posting study ratings in their name. Requests without an ``Origin`` (curl, tests) are not a
browser's cross-site request and pass. POST bodies must be declared JSON, so a "simple"
cross-site form (``text/plain``) never reaches a handler. When the server binds beyond loopback,
every request but the static files needs the access token: in the URL (``?token=...``, as the
server prints it) or in the cookie the first page load sets.
"""

from __future__ import annotations

import ipaddress
import secrets
import socket
from collections.abc import Awaitable, Callable, Iterable
from dataclasses import dataclass
from typing import Any
from urllib.parse import urlsplit

from aiohttp import hdrs, web

TOKEN_COOKIE = "opz_token"
LOOPBACK_NAMES = frozenset({"localhost", "localhost.localdomain"})


@dataclass(frozen=True)
class Access:
    """Allowed foreign origins (``*`` for any) and the access token (None: no token needed)."""

    allow_origins: frozenset[str] = frozenset()
    token: str | None = None

    @classmethod
    def for_host(cls, host: str, allow_origins: Iterable[str] = (), token: str | None = None) -> Access:
        """Same-origin only plus ``allow_origins``; a token (made here unless given) beyond loopback."""
        origins = frozenset(o.rstrip("/") for o in allow_origins)
        if token is None and not is_loopback(host):
            token = secrets.token_urlsafe(16)
        return cls(origins, token)


def is_loopback(host: str) -> bool:
    """Whether ``host`` is this machine only (127.0.0.0/8, ::1, localhost)."""
    if host in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def public_address(host: str) -> str:
    """The address others reach a server bound to ``host`` at: the machine's outward address
    for a wildcard bind (no packet is sent to find it), else ``host`` itself."""
    if host not in ("0.0.0.0", "::", ""):
        return host
    family = socket.AF_INET6 if host == "::" else socket.AF_INET
    probe = "2001:db8::1" if family == socket.AF_INET6 else "192.0.2.1"
    try:
        with socket.socket(family, socket.SOCK_DGRAM) as s:
            s.connect((probe, 9))
            return str(s.getsockname()[0])
    except OSError:
        return socket.gethostname()


def banner_url(host: str, port: int, path: str, access: Access) -> tuple[str, str | None]:
    """The URL to print for a server on ``host:port`` (with the token when one is needed) and a
    warning line when the server is reachable beyond this machine."""
    shown = public_address(host)
    netloc = f"[{shown}]:{port}" if ":" in shown else f"{shown}:{port}"
    url = f"http://{netloc}{path}" + (f"?token={access.token}" if access.token else "")
    if is_loopback(host):
        return url, None
    return url, (
        f"warning: listening on {host} (reachable from other machines as {shown}); only people with the"
        " token in this URL can play, but anyone on the network can see the port"
    )


def add_arguments(parser: Any) -> None:
    """``--allow-origin`` and ``--token``, shared by ``play`` and ``study``."""
    parser.add_argument(
        "--allow-origin",
        action="append",
        default=[],
        metavar="ORIGIN",
        help="also accept pages from this origin (e.g. https://lab.example.org; '*' for any); repeatable."
        " Default: same origin only",
    )
    parser.add_argument(
        "--token",
        default=None,
        help="access token required in the URL (default: none on 127.0.0.1, a random one beyond it)",
    )


def origin_allowed(request: web.Request, access: Access) -> bool:
    origin = request.headers.get(hdrs.ORIGIN)
    if origin is None:
        return True
    origin = origin.rstrip("/")
    if "*" in access.allow_origins or origin in access.allow_origins:
        return True
    return urlsplit(origin).netloc.lower() == request.host.lower()


def _refuse(status: int, message: str) -> web.Response:
    return web.json_response({"ok": False, "error": message}, status=status)


def guard(access: Access) -> Callable[..., Awaitable[web.StreamResponse]]:
    """The middleware enforcing ``access`` on every route but ``/static``."""

    @web.middleware
    async def middleware(
        request: web.Request, handler: Callable[[web.Request], Awaitable[web.StreamResponse]]
    ) -> web.StreamResponse:
        if request.path.startswith("/static/"):
            return await handler(request)
        from_query = request.query.get("token")
        if access.token is not None:
            given = from_query or request.cookies.get(TOKEN_COOKIE) or ""
            if not secrets.compare_digest(given.encode(), access.token.encode()):
                return _refuse(403, "missing or wrong access token: open the URL the server printed")
        if not origin_allowed(request, access):
            origin = request.headers.get(hdrs.ORIGIN)
            return _refuse(
                403, f"cross-origin request from {origin} refused (start the server with --allow-origin {origin})"
            )
        if request.method == "POST" and request.content_type != "application/json":
            return _refuse(
                415, f"POST bodies must be JSON (Content-Type: application/json), got {request.content_type}"
            )
        response = await handler(request)
        if access.token is not None and from_query and not response.prepared:
            response.set_cookie(TOKEN_COOKIE, access.token, httponly=True, samesite="Strict")
        return response

    return middleware
