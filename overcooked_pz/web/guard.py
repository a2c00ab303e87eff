"""Who may talk to the play and study servers: pages served under this server's own name (Host),
same-origin pages, ids this server issued, and a token when the server listens beyond this machine.

DNS rebinding: a page at ``evil.example`` whose name then resolves to 127.0.0.1 talks to the local
server as a same-origin page (its ``Origin`` matches its ``Host``). So the ``Host`` header must be
a name this server answers to (:attr:`Access.hosts`: loopback names and the bound address, plus
``--allow-host``); any other is refused before anything else. Session and participant ids are
issued by the server (:class:`IdIssuer`, HMAC-signed), so a script cannot invent them.

A browser sends an ``Origin`` header with every websocket handshake and every cross-site POST, so
refusing foreign origins keeps any other web page the person visits from opening a game socket or
posting study ratings in their name. Requests without an ``Origin`` (curl, tests) are not a
browser's cross-site request and pass. POST bodies must be declared JSON, so a "simple"
cross-site form (``text/plain``) never reaches a handler. When the server binds beyond loopback,
every request but the static files needs the access token: in the URL (``?token=...``, as the
server prints it) or in the cookie the first page load sets.
"""

from __future__ import annotations

import hashlib
import hmac
import ipaddress
import secrets
import socket
from collections.abc import Awaitable, Callable, Iterable
from dataclasses import dataclass
from typing import Any
from urllib.parse import urlsplit

from aiohttp import hdrs, web

TOKEN_COOKIE = "opz_token"
LOOPBACK_NAMES = frozenset({"localhost", "localhost.localdomain", "127.0.0.1", "::1"})
MAC_CHARS = 16
"""Hex characters of the signature an issued id ends with."""


@dataclass(frozen=True)
class Access:
    """Allowed foreign origins (``*`` for any), the access token (None: no token needed), and the
    host names requests may carry (``*`` for any; IP literals are checked by :meth:`host_allowed`)."""

    allow_origins: frozenset[str] = frozenset()
    token: str | None = None
    hosts: frozenset[str] = LOOPBACK_NAMES
    any_ip: bool = False
    """Whether any IP literal passes (a wildcard bind: the machine's addresses are not all known)."""

    @classmethod
    def for_host(
        cls,
        host: str,
        allow_origins: Iterable[str] = (),
        token: str | None = None,
        allow_hosts: Iterable[str] = (),
    ) -> Access:
        """Same-origin only plus ``allow_origins``; a token (made here unless given) beyond loopback;
        the loopback names, the bound address (for a wildcard bind: this machine's names) and
        ``allow_hosts`` as Host names."""
        origins = frozenset(o.rstrip("/") for o in allow_origins)
        if token is None and not is_loopback(host):
            token = secrets.token_urlsafe(16)
        names = set(LOOPBACK_NAMES) | {h.strip().lower().strip("[]") for h in allow_hosts if h.strip()}
        wildcard = host in ("0.0.0.0", "::", "")
        if wildcard:
            names |= {socket.gethostname().lower(), socket.getfqdn().lower(), public_address(host).lower()}
        else:
            names.add(host.lower().strip("[]"))
        return cls(origins, token, frozenset(names), any_ip=wildcard)

    def host_allowed(self, host_header: str) -> bool:
        """Whether a request's ``Host`` names this server (not a rebound foreign name)."""
        if "*" in self.hosts:
            return True
        try:
            name = urlsplit("//" + host_header).hostname or ""
        except ValueError:
            return False
        if name in self.hosts:
            return True
        try:
            address = ipaddress.ip_address(name)
        except ValueError:
            return False
        return self.any_ip or address.is_loopback and bool(self.hosts & {"127.0.0.1", "::1"})


class IdIssuer:
    """Session and participant ids the server hands out: a random label and its HMAC, so an id a
    client made up (or changed) is told apart without keeping a list."""

    def __init__(self, secret: bytes | None = None) -> None:
        self._secret = secret if secret is not None else secrets.token_bytes(32)

    def sign(self, label: str) -> str:
        mac = hmac.new(self._secret, label.encode(), hashlib.sha256).hexdigest()[:MAC_CHARS]
        return label + mac

    def issue(self, prefix: str = "") -> str:
        """A fresh id: ``prefix``, random characters, the signature."""
        return self.sign(prefix + secrets.token_hex(8))

    def valid(self, value: object) -> bool:
        if not isinstance(value, str) or len(value) <= MAC_CHARS:
            return False
        return hmac.compare_digest(self.sign(value[:-MAC_CHARS]), value)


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
    """``--allow-origin``, ``--allow-host`` and ``--token``, shared by ``play`` and ``study``."""
    parser.add_argument(
        "--allow-origin",
        action="append",
        default=[],
        metavar="ORIGIN",
        help="also accept pages from this origin (e.g. https://lab.example.org; '*' for any); repeatable."
        " Default: same origin only",
    )
    parser.add_argument(
        "--allow-host",
        action="append",
        default=[],
        metavar="NAME",
        help="also answer requests for this host name (e.g. behind a proxy; '*' for any); repeatable."
        " Default: loopback names and the bound address (refusing other names stops DNS rebinding)",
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
    """The middleware enforcing ``access`` (Host on every route; token, Origin and JSON bodies on
    every route but ``/static``), one request per plain HTTP connection."""

    @web.middleware
    async def middleware(
        request: web.Request, handler: Callable[[web.Request], Awaitable[web.StreamResponse]]
    ) -> web.StreamResponse:
        try:
            response = await _checked(request, handler, access)
        except web.HTTPException as exc:  # a raised redirect or 404 is a response too
            exc.force_close()
            raise
        if not response.prepared and not isinstance(response, web.WebSocketResponse):
            response.force_close()  # one request per connection: each one's headers meet the read deadline
        return response

    return middleware


async def _checked(
    request: web.Request, handler: Callable[[web.Request], Awaitable[web.StreamResponse]], access: Access
) -> web.StreamResponse:
    if not access.host_allowed(request.host):
        return _refuse(
            403,
            f"Host {request.host[:80]!r} refused: this server answers to its own address only"
            " (start it with --allow-host NAME to add a name)",
        )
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
        return _refuse(415, f"POST bodies must be JSON (Content-Type: application/json), got {request.content_type}")
    response = await handler(request)
    if access.token is not None and from_query and not response.prepared:
        response.set_cookie(TOKEN_COOKIE, access.token, httponly=True, samesite="Strict")
    return response
