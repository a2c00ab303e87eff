"""The served backend against a hostile server on 127.0.0.1: one that hangs, drips a byte a
second (headers or body), redirects to another host, floods 50 MB or closes early. Every call
ends within its deadline, the key never reaches the redirect's host, a flood is cut off at the
cap, and calls reuse one connection."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable, Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

import pytest

pytest.importorskip("httpx")

from monta.backends import BackendError, ResultCache  # noqa: E402
from monta.backends.served import OpenAICompatibleBackend  # noqa: E402

KEY = "sk-test-secret-42"
OK_BODY = json.dumps({"choices": [{"message": {"content": "Paris."}, "finish_reason": "stop"}]}).encode()
FLOOD_BYTES = 50 * 1024 * 1024


class HostileServer:
    """A threaded HTTP/1.1 server whose every POST runs ``self.behaviour(handler)``.

    Handler threads wait on ``stop`` (never a bare sleep), so closing the server ends them at once.
    """

    def __init__(self) -> None:
        self.stop = threading.Event()
        self.behaviour: Callable[[BaseHTTPRequestHandler], None] = ok
        self.connections = 0
        self.authorizations = 0
        self.requests = 0
        self.sent = 0
        fake = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def setup(self) -> None:
                super().setup()
                fake.connections += 1

            def do_POST(self) -> None:  # noqa: N802 (http.server's name)
                self.rfile.read(int(self.headers.get("Content-Length", 0)))
                fake.requests += 1
                fake.authorizations += "Authorization" in self.headers
                try:
                    fake.behaviour(self)
                except (BrokenPipeError, ConnectionResetError):
                    self.close_connection = True

            do_GET = do_POST  # noqa: N815 - a redirect followed as GET (urllib's way) is counted too

            def log_message(self, *args: Any) -> None:
                pass

        self.server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.server.daemon_threads = True
        self.port = self.server.server_address[1]
        self.thread = threading.Thread(target=self.server.serve_forever, args=(0.02,), daemon=True)
        self.thread.start()
        self.url = f"http://127.0.0.1:{self.port}/v1"

    def send(self, handler: BaseHTTPRequestHandler, data: bytes) -> None:
        handler.wfile.write(data)
        handler.wfile.flush()
        self.sent += len(data)

    def close(self) -> None:
        self.stop.set()
        self.server.shutdown()
        self.server.server_close()


def ok(handler: BaseHTTPRequestHandler) -> None:
    handler.send_response(200)
    handler.send_header("Content-Type", "application/json")
    handler.send_header("Content-Length", str(len(OK_BODY)))
    handler.end_headers()
    handler.wfile.write(OK_BODY)


@pytest.fixture
def hostile() -> Iterator[HostileServer]:
    server = HostileServer()
    yield server
    server.close()


@pytest.fixture
def elsewhere() -> Iterator[HostileServer]:
    """A second server, reached under another host name (``localhost``), that counts the keys it gets."""
    server = HostileServer()
    yield server
    server.close()


def backend(server: HostileServer, monkeypatch: pytest.MonkeyPatch, **kwargs: Any) -> OpenAICompatibleBackend:
    monkeypatch.setenv("TEST_KEY", KEY)
    options = {"timeout": 1.0, "retries": 0, "backoff": 0.0, "api_key_env": "TEST_KEY", "cache": ResultCache()}
    return OpenAICompatibleBackend(server.url, "m", **{**options, **kwargs})


def timed(call: Callable[[], Any]) -> tuple[BaseException, float]:
    start = time.monotonic()
    with pytest.raises(BackendError) as info:
        call()
    return info.value, time.monotonic() - start


def test_calls_reuse_one_connection(hostile: HostileServer, monkeypatch: pytest.MonkeyPatch) -> None:
    served = backend(hostile, monkeypatch)
    for k in range(3):
        served.generate(f"question {k}", max_new_tokens=2)
    assert hostile.requests == 3
    assert hostile.connections == 1


def test_a_server_that_hangs_is_cut_off_at_the_deadline(
    hostile: HostileServer, monkeypatch: pytest.MonkeyPatch
) -> None:
    hostile.behaviour = lambda handler: hostile.stop.wait(30)
    error, elapsed = timed(lambda: backend(hostile, monkeypatch).generate("hi", max_new_tokens=2))
    assert "timed out after 1 s" in str(error)
    assert elapsed < 3.0  # the server would hang for 30 s


def test_a_body_dripping_a_byte_a_second_is_cut_off_at_the_total_deadline(
    hostile: HostileServer, monkeypatch: pytest.MonkeyPatch
) -> None:
    def drip(handler: BaseHTTPRequestHandler) -> None:
        handler.send_response(200)
        handler.send_header("Content-Length", "60")
        handler.end_headers()
        for _ in range(60):
            hostile.send(handler, b" ")
            if hostile.stop.wait(0.25):  # each byte well inside any per-read timeout
                return

    hostile.behaviour = drip
    error, elapsed = timed(lambda: backend(hostile, monkeypatch).generate("hi", max_new_tokens=2))
    assert "timed out after 1 s (the whole reply, not one read)" in str(error)
    assert elapsed < 3.0  # the drip lasts 15 s


def test_headers_dripping_a_byte_at_a_time_are_cut_off_at_the_total_deadline(
    hostile: HostileServer, monkeypatch: pytest.MonkeyPatch
) -> None:
    def drip_headers(handler: BaseHTTPRequestHandler) -> None:
        for byte in b"HTTP/1.1 200 OK\r\nX-Slow: " + b"a" * 200:
            hostile.send(handler, bytes([byte]))
            if hostile.stop.wait(0.25):
                return

    hostile.behaviour = drip_headers
    error, elapsed = timed(lambda: backend(hostile, monkeypatch).generate("hi", max_new_tokens=2))
    assert "timed out" in str(error)
    assert elapsed < 3.0


def test_a_redirect_to_another_host_is_not_followed_and_the_key_stays_home(
    hostile: HostileServer, elsewhere: HostileServer, monkeypatch: pytest.MonkeyPatch
) -> None:
    target = f"http://localhost:{elsewhere.port}/v1/chat/completions"

    def redirect(handler: BaseHTTPRequestHandler) -> None:
        handler.send_response(302)
        handler.send_header("Location", target)
        handler.send_header("Content-Length", "0")
        handler.end_headers()

    hostile.behaviour = redirect
    with pytest.raises(BackendError, match=r"HTTP 302 redirect to .*localhost.* not followed"):
        backend(hostile, monkeypatch, retries=2).generate("hi", max_new_tokens=2)
    assert hostile.authorizations == 1  # the key went to base_url's host, once
    assert elsewhere.authorizations == 0


@pytest.mark.parametrize("declared", [True, False], ids=["content-length", "until-close"])
def test_a_50_mb_flood_is_cut_off_at_the_cap(
    hostile: HostileServer, monkeypatch: pytest.MonkeyPatch, declared: bool
) -> None:
    def flood(handler: BaseHTTPRequestHandler) -> None:
        handler.send_response(200)
        if declared:
            handler.send_header("Content-Length", str(FLOOD_BYTES))
        else:
            handler.send_header("Connection", "close")
        handler.end_headers()
        chunk = b"x" * 65536
        for _ in range(FLOOD_BYTES // len(chunk)):
            hostile.send(handler, chunk)
        handler.close_connection = True

    hostile.behaviour = flood
    served = backend(hostile, monkeypatch, timeout=5.0, max_reply_bytes=1024 * 1024)
    with pytest.raises(BackendError, match=r"max_reply_bytes=1048576"):
        served.generate("hi", max_new_tokens=2)
    assert hostile.sent < FLOOD_BYTES // 4  # the reader stopped; the rest never left the server


def test_a_server_closing_mid_body_is_retried_then_reported(
    hostile: HostileServer, monkeypatch: pytest.MonkeyPatch
) -> None:
    def close_early(handler: BaseHTTPRequestHandler) -> None:
        handler.send_response(200)
        handler.send_header("Content-Length", "1000")
        handler.end_headers()
        hostile.send(handler, b'{"choices": [')
        handler.close_connection = True

    hostile.behaviour = close_early
    with pytest.raises(BackendError, match=r"failed after 2 attempts: connection failed \(RemoteProtocolError"):
        backend(hostile, monkeypatch, retries=1).generate("hi", max_new_tokens=2)
    assert hostile.requests == 2


def test_retry_after_past_the_deadline_fails_at_once(hostile: HostileServer, monkeypatch: pytest.MonkeyPatch) -> None:
    def busy(handler: BaseHTTPRequestHandler) -> None:
        handler.send_response(429)
        handler.send_header("Retry-After", "1000")
        handler.send_header("Content-Length", "0")
        handler.end_headers()

    hostile.behaviour = busy
    served = backend(hostile, monkeypatch, retries=3, deadline=2.0)
    error, elapsed = timed(lambda: served.generate("hi", max_new_tokens=2))
    assert "the next try (in 30 s) would pass the call's deadline (2 s)" in str(error)
    assert elapsed < 1.5  # no 30 s sleep, not even the 2 s deadline
    assert hostile.requests == 1


def test_retry_after_inside_the_deadline_is_honoured(hostile: HostileServer, monkeypatch: pytest.MonkeyPatch) -> None:
    replies = iter([429, 200])

    def busy_once(handler: BaseHTTPRequestHandler) -> None:
        if next(replies) == 200:
            ok(handler)
            return
        handler.send_response(429)
        handler.send_header("Retry-After", "0.3")
        handler.send_header("Content-Length", "0")
        handler.end_headers()

    hostile.behaviour = busy_once
    start = time.monotonic()
    assert backend(hostile, monkeypatch, retries=1, deadline=2.0).generate("hi", max_new_tokens=2).text == "Paris."
    assert time.monotonic() - start >= 0.3


def test_the_key_never_appears_in_an_error(hostile: HostileServer, monkeypatch: pytest.MonkeyPatch) -> None:
    def echo_key(handler: BaseHTTPRequestHandler) -> None:
        body = f"unauthorized: {handler.headers.get('Authorization')}".encode()
        handler.send_response(401)
        handler.send_header("Content-Length", str(len(body)))
        handler.end_headers()
        handler.wfile.write(body)

    hostile.behaviour = echo_key
    with pytest.raises(BackendError, match="HTTP 401") as info:
        backend(hostile, monkeypatch).generate("hi", max_new_tokens=2)
    assert KEY not in str(info.value)


@pytest.mark.parametrize(
    ("field", "value", "match"),
    [
        ("deadline", 0, r"deadline: expected seconds > 0, got 0"),
        ("max_reply_bytes", 10, r"max_reply_bytes: expected an int >= 1024, got 10"),
        ("timeout", float("inf"), r"timeout: expected seconds > 0, got inf"),
    ],
)
def test_bad_limits_are_one_line(field: str, value: Any, match: str) -> None:
    with pytest.raises(BackendError, match=match):
        OpenAICompatibleBackend("http://127.0.0.1:9/v1", "m", **{field: value})


def test_any_reply_is_a_result_or_one_backend_error(monkeypatch: pytest.MonkeyPatch) -> None:
    """Fuzz: whatever status, headers and body the server sends, a call returns a Generation or
    raises BackendError (never another exception), and never waits past its deadline."""
    hypothesis = pytest.importorskip("hypothesis")
    st = hypothesis.strategies
    server = HostileServer()
    served = backend(server, monkeypatch, timeout=1.0, max_reply_bytes=4096)
    values = st.recursive(
        st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=20),
        lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=8), inner, max_size=3),
        max_leaves=12,
    )
    replies = st.fixed_dictionaries(
        {
            "choices": st.lists(
                st.fixed_dictionaries({"message": st.fixed_dictionaries({"content": values})}), max_size=2
            )
        },
        optional={"usage": values | st.dictionaries(st.sampled_from(["prompt_tokens", "completion_tokens"]), values)},
    )
    bodies = st.one_of(st.binary(max_size=300), replies.map(lambda reply: json.dumps(reply).encode()))

    @hypothesis.settings(max_examples=120, deadline=None)
    @hypothesis.given(
        status=st.sampled_from([200, 200, 201, 204, 301, 400, 404, 429, 500, 503]),
        body=bodies,
        declared=st.sampled_from(["exact", "none", "short", "long"]),
        retry_after=st.sampled_from(["", "0", "-5", "abc", "1e309", "nan"]),
    )
    def one(status: int, body: bytes, declared: str, retry_after: str) -> None:
        def reply(handler: BaseHTTPRequestHandler) -> None:
            handler.send_response(status)
            if retry_after:
                handler.send_header("Retry-After", retry_after)
            length = {"exact": len(body), "short": max(0, len(body) - 3), "long": len(body) + 3}.get(declared)
            if length is None:
                handler.send_header("Connection", "close")
            else:
                handler.send_header("Content-Length", str(length))
            handler.end_headers()
            handler.wfile.write(body[:length] if declared == "short" else body)
            handler.close_connection = True

        server.behaviour = reply
        start = time.monotonic()
        try:
            served.generate("hi", max_new_tokens=2, temperature=0.5)
        except BackendError:
            pass
        assert time.monotonic() - start < 2.5

    try:
        one()
    finally:
        server.close()


@pytest.mark.parametrize(
    "usage", ["abc", [1, 2], {"prompt_tokens": "many"}, {"prompt_tokens": -3}, {"prompt_tokens": True}]
)
def test_a_malformed_usage_counts_as_absent(
    hostile: HostileServer, monkeypatch: pytest.MonkeyPatch, usage: Any
) -> None:
    body = json.dumps({"choices": [{"message": {"content": "Paris."}}], "usage": usage}).encode()

    def reply(handler: BaseHTTPRequestHandler) -> None:
        handler.send_response(200)
        handler.send_header("Content-Length", str(len(body)))
        handler.end_headers()
        handler.wfile.write(body)

    hostile.behaviour = reply
    result = backend(hostile, monkeypatch).generate("hi", max_new_tokens=2)
    assert (result.text, result.prompt_tokens, result.completion_tokens) == ("Paris.", 0, 0)
