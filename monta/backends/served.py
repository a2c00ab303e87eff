"""A model behind an OpenAI-compatible HTTP API (OpenAI, vLLM, llama.cpp server, Ollama, ...).

HTTP through ``httpx`` (the ``llm`` or ``served`` extra), one client per backend, so calls reuse
their connection instead of a handshake per monitor tick. ``base_url`` is the API root, e.g.
``http://127.0.0.1:8000/v1``; ``/v1`` is appended when the URL has no ``/v1`` segment. The API key
is read from the environment variable named by ``api_key_env`` at each request and is never logged
or put in an error.

What a hostile or broken server cannot do (see docs/security.md):

- **take the key elsewhere**: redirects are never followed (a 3xx is an error naming its target),
  so the key goes to ``base_url``'s host only;
- **hold a call open**: ``timeout`` is the wall time of one attempt from connect to the last byte
  (not per read: a server dripping one byte a second is cut off), and ``deadline`` (default
  ``timeout * (retries + 1)``) bounds the whole call, retries and waits included;
- **flood memory**: a reply is read in chunks and refused past ``max_reply_bytes``;
- **stall with Retry-After**: a wait is at most 30 s and never past the call's deadline (the call
  fails at once instead, naming the wait asked for).

Requests that fail with 408/409/429/5xx, a timeout or a dropped connection are retried ``retries``
times with exponential back-off (``backoff * 2**attempt`` seconds, or the server's Retry-After when
longer); then, or at once for other statuses or a malformed body, a :class:`BackendError` names the
URL and the status.

``score_options`` asks the model which numbered option is best (``max_tokens=1``,
``logprobs=true``, ``top_logprobs=20``) and reads the log-probability of each option's number from
the first token's top log-probabilities (``method="choice_logprobs"``). When the server returns no
log-probabilities (or there are more than 9 options, whose numbers are not single tokens), it asks
again for a short answer and parses the first number in it (``method="choice_parsed"``: 0 for the
chosen option, -inf for the others). Unlike the local backend, these are probabilities of the
model *choosing* an option, not of the option's text as a continuation.
"""

from __future__ import annotations

import contextvars
import json
import logging
import math
import os
import re
import threading
import time
import urllib.parse
from collections.abc import Mapping
from typing import Any

import numpy as np

from .base import BackendError, Generation, ModelBackend, NormalPrompt, OptionScores, truncate_at_stop
from .cache import ResultCache

__all__ = ["OpenAICompatibleBackend", "api_root"]

log = logging.getLogger(__name__)

RETRY_STATUSES = frozenset({408, 409, 429, 500, 502, 503, 504})
MAX_SLEEP_S = 30.0
TOP_LOGPROBS = 20
MAX_REPLY_BYTES = 32 * 1024 * 1024
"""Default cap on one reply's body (a batch of 420 1536-d embeddings is about 13 MB)."""


def api_root(base_url: str) -> str:
    """``base_url`` without a trailing slash, with ``/v1`` appended unless a path segment is already ``v1``."""
    parsed = urllib.parse.urlparse(base_url)
    if parsed.scheme not in ("http", "https") or not parsed.netloc:
        raise BackendError(f"base_url: expected an http(s) URL, got {base_url!r}")
    root = base_url.rstrip("/")
    return root if "v1" in parsed.path.strip("/").split("/") else root + "/v1"


_CALL_ENDS: contextvars.ContextVar[float | None] = contextvars.ContextVar("served_call_ends", default=None)
"""When the current attempt must be over (``time.monotonic()``); None outside a call. Read by the
network backend below at every connect, read and write, in the calling thread."""


def _bounded(timeout: float | None) -> float | None:
    """A socket operation's timeout, never past the current attempt's end (then: timed out)."""
    ends = _CALL_ENDS.get()
    if ends is None:
        return timeout
    left = ends - time.monotonic()
    if left <= 0:
        import httpcore

        raise httpcore.ReadTimeout("the attempt's deadline passed")
    return left if timeout is None else min(timeout, left)


def _deadline_backend() -> Any:
    """httpcore's sync network backend with every operation bounded by :func:`_bounded`.

    Why: a socket timeout is per read, so a server dripping one byte a second (in the headers or
    the body) would hold a call open for ever; bounding each read by what is left of the attempt
    makes the timeout a total one, in the calling thread (no extra thread or event loop)."""
    import httpcore

    class Stream(httpcore.NetworkStream):
        def __init__(self, inner: Any) -> None:
            self.inner = inner

        def read(self, max_bytes: int, timeout: float | None = None) -> bytes:
            return bytes(self.inner.read(max_bytes, _bounded(timeout)))

        def write(self, buffer: bytes, timeout: float | None = None) -> None:
            self.inner.write(buffer, _bounded(timeout))

        def close(self) -> None:
            self.inner.close()

        def start_tls(self, ssl_context: Any, server_hostname: str | None = None, timeout: float | None = None) -> Any:
            return Stream(self.inner.start_tls(ssl_context, server_hostname, _bounded(timeout)))

        def get_extra_info(self, info: str) -> Any:
            return self.inner.get_extra_info(info)

    class Backend(httpcore.NetworkBackend):
        def __init__(self) -> None:
            self.inner = httpcore.SyncBackend()

        def connect_tcp(
            self,
            host: str,
            port: int,
            timeout: float | None = None,
            local_address: str | None = None,
            socket_options: Any = None,
        ) -> Any:
            return Stream(self.inner.connect_tcp(host, port, _bounded(timeout), local_address, socket_options))

        def connect_unix_socket(self, path: str, timeout: float | None = None, socket_options: Any = None) -> Any:
            return Stream(self.inner.connect_unix_socket(path, _bounded(timeout), socket_options))

        def sleep(self, seconds: float) -> None:
            self.inner.sleep(seconds)

    return Backend()


def _client() -> Any:
    """One ``httpx.Client`` for a backend: its connection is reused between calls; redirects are
    not followed; environment proxies are not used (a proxy hop would sit outside the deadline)."""
    import httpcore
    import httpx

    transport = httpx.HTTPTransport()
    transport._pool = httpcore.ConnectionPool(  # noqa: SLF001 - the same pool httpx builds, with our backend
        ssl_context=httpx.create_ssl_context(),
        max_connections=8,
        max_keepalive_connections=4,
        keepalive_expiry=30.0,
        network_backend=_deadline_backend(),
    )
    return httpx.Client(transport=transport, follow_redirects=False, timeout=None, trust_env=False)


class _Transport:
    """The backend's client, made on first use and again in a forked worker process."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._client: Any = None
        self._pid = -1

    def ready(self) -> Any:
        with self._lock:
            if self._client is None or self._pid != os.getpid():
                self._client, self._pid = _client(), os.getpid()
            return self._client

    def run(self, make: Any, seconds: float) -> Any:
        """``make(client)`` with every socket operation ending within ``seconds`` from now."""
        client = self.ready()
        token = _CALL_ENDS.set(time.monotonic() + seconds)
        try:
            return make(client)
        finally:
            _CALL_ENDS.reset(token)

    def close(self) -> None:
        with self._lock:
            client, self._client = self._client, None
        if client is not None and self._pid == os.getpid():
            client.close()


class _Retryable(Exception):
    """A failure worth another try, after at least ``retry_after`` seconds."""

    def __init__(self, message: str, retry_after: float = 0.0) -> None:
        super().__init__(message)
        self.retry_after = retry_after


def _messages(prompt: NormalPrompt) -> list[dict[str, str]]:
    return [{"role": "user", "content": prompt}] if isinstance(prompt, str) else [dict(m) for m in prompt]


def _choice_instruction(options: tuple[str, ...], short: bool) -> str:
    lines = "\n".join(f"{i}. {o.strip()}" for i, o in enumerate(options, 1))
    ask = "Reply with the number of the best option only." if short else "Reply with the option's number."
    return f"Choose the option that best continues or answers the text above.\nOptions:\n{lines}\n{ask}"


class OpenAICompatibleBackend(ModelBackend):
    """``generate`` via /chat/completions, ``embed`` via /embeddings, ``score_options`` as documented above."""

    kind = "openai"

    def __init__(
        self,
        base_url: str,
        model: str,
        *,
        api_key_env: str | None = "OPENAI_API_KEY",
        timeout: float = 30.0,
        retries: int = 3,
        backoff: float = 0.5,
        deadline: float | None = None,
        max_reply_bytes: int = MAX_REPLY_BYTES,
        cache: ResultCache | None = None,
        use_cache: bool = True,
    ) -> None:
        if not isinstance(model, str) or not model:
            raise BackendError(f"model: expected a model name, got {model!r}")
        if not _positive(timeout):
            raise BackendError(f"timeout: expected seconds > 0, got {timeout!r}")
        if not isinstance(retries, int) or isinstance(retries, bool) or retries < 0:
            raise BackendError(f"retries: expected an int >= 0, got {retries!r}")
        if not isinstance(backoff, (int, float)) or isinstance(backoff, bool) or not 0 <= backoff < math.inf:
            raise BackendError(f"backoff: expected seconds >= 0, got {backoff!r}")
        if deadline is not None and not _positive(deadline):
            raise BackendError(f"deadline: expected seconds > 0, got {deadline!r}")
        if not isinstance(max_reply_bytes, int) or isinstance(max_reply_bytes, bool) or max_reply_bytes < 1024:
            raise BackendError(f"max_reply_bytes: expected an int >= 1024, got {max_reply_bytes!r}")
        try:
            import httpx  # noqa: F401 - checked here so a missing extra is one line at build time
        except ImportError:
            raise BackendError("kind 'openai' needs httpx: pip install 'overcooked-pz[served]'") from None
        self.root = api_root(base_url)
        self.model = model
        self.api_key_env = api_key_env
        self.timeout = float(timeout)
        self.retries = retries
        self.backoff = float(backoff)
        self.deadline = float(deadline) if deadline is not None else self.timeout * (retries + 1)
        self.max_reply_bytes = max_reply_bytes
        self._transport = _Transport()
        super().__init__(f"openai:{self.root}:{model}", cache=cache, use_cache=use_cache)

    def __getstate__(self) -> dict[str, Any]:
        """Picklable (to a worker process): the connection is not sent, the copy opens its own."""
        state = dict(self.__dict__)
        state["_transport"] = None
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._transport = _Transport()

    def close(self) -> None:
        """Close the connection (a later call opens a new one)."""
        self._transport.close()

    # -- HTTP -------------------------------------------------------------------------------------

    def _headers(self) -> dict[str, str]:
        headers = {"Content-Type": "application/json", "Accept": "application/json", "Accept-Encoding": "identity"}
        key = os.environ.get(self.api_key_env) if self.api_key_env else None
        if key:
            headers["Authorization"] = f"Bearer {key}"
        return headers

    def post(self, path: str, body: Mapping[str, Any]) -> dict[str, Any]:
        """POST JSON to ``root + path`` with retries, all within ``deadline``; the decoded JSON
        object, or BackendError."""
        url = self.root + path
        data = json.dumps(body).encode()
        self._transport.ready()  # the first call's set-up (client, TLS context) is not the server's time
        until = time.monotonic() + self.deadline
        last = ""
        for attempt in range(self.retries + 1):
            if attempt:
                log.debug("retrying %s (attempt %d) after: %s", url, attempt + 1, last)
            left = until - time.monotonic()
            if left <= 0:
                raise BackendError(f"POST {url} failed: the call's deadline ({self.deadline:g} s) passed; last: {last}")
            try:
                return self._post_once(url, data, min(self.timeout, left))
            except _Retryable as error:
                last = str(error)
                if attempt == self.retries:
                    break
                wait = min(MAX_SLEEP_S, max(self.backoff * 2**attempt, error.retry_after))
                if wait >= until - time.monotonic():
                    raise BackendError(
                        f"POST {url} failed: {last}; the next try (in {wait:g} s) would pass the call's deadline"
                        f" ({self.deadline:g} s)"
                    ) from None
                time.sleep(wait)
        raise BackendError(f"POST {url} failed after {self.retries + 1} attempts: {last}")

    def _post_once(self, url: str, data: bytes, seconds: float) -> dict[str, Any]:
        import httpx

        headers = self._headers()
        try:
            status, reason, raw, retry_after, location = self._transport.run(
                lambda client: _exchange(client, url, data, headers, self.max_reply_bytes), seconds
            )
        except httpx.TimeoutException:
            raise _Retryable(f"timed out after {seconds:.3g} s (the whole reply, not one read)") from None
        except _TooLarge as error:
            raise BackendError(f"POST {url}: {error}") from None
        except httpx.TransportError as error:
            raise _Retryable(f"connection failed ({type(error).__name__}: {str(error)[:120]})") from None
        if 300 <= status < 400:
            raise BackendError(
                f"POST {url}: HTTP {status} redirect to {location[:120]!r} not followed (the API key goes to"
                " base_url's host only); set base_url to the final address"
            )
        if status >= 400:
            message = f"HTTP {status} {reason}: {_redact(raw[:200].decode(errors='replace'), headers)}"
            if status in RETRY_STATUSES:
                raise _Retryable(message, retry_after)
            raise BackendError(f"POST {url} failed: {message}")
        try:
            decoded = json.loads(raw)
        except (ValueError, RecursionError) as error:
            raise BackendError(f"POST {url}: the body is not JSON: {raw[:200]!r}") from error
        if not isinstance(decoded, dict):
            raise BackendError(f"POST {url}: expected a JSON object, got {raw[:200]!r}")
        return decoded

    # -- the methods ------------------------------------------------------------------------------

    def _chat(self, messages: list[dict[str, str]], **params: Any) -> tuple[dict[str, Any], dict[str, Any]]:
        """One chat completion: the first choice and the whole response."""
        response = self.post("/chat/completions", {"model": self.model, "messages": messages, **params})
        try:
            choice = response["choices"][0]
            if not isinstance(choice["message"]["content"], (str, type(None))):
                raise TypeError("content is not a string")
        except (KeyError, IndexError, TypeError) as error:
            raise BackendError(
                f"POST {self.root}/chat/completions: malformed response, no choices[0].message.content ({error!r}): "
                f"{json.dumps(response)[:200]}"
            ) from error
        return choice, response

    def _generate(
        self, prompt: NormalPrompt, max_new_tokens: int, temperature: float, stop: tuple[str, ...]
    ) -> Generation:
        params: dict[str, Any] = {"max_tokens": max_new_tokens, "temperature": temperature}
        if stop:
            params["stop"] = list(stop)
        choice, response = self._chat(_messages(prompt), **params)
        text, _ = truncate_at_stop(choice["message"]["content"] or "", stop)
        usage = response.get("usage")
        usage = usage if isinstance(usage, dict) else {}  # optional in the API: a malformed one counts as absent
        return Generation(
            text,
            0.0,
            _count(usage.get("prompt_tokens")),
            _count(usage.get("completion_tokens")),
            str(choice.get("finish_reason") or ""),
        )

    def _score_options(self, prompt: NormalPrompt, options: tuple[str, ...]) -> OptionScores:
        if len(options) <= 9:
            scores = self._score_by_logprobs(prompt, options)
            if scores is not None:
                return scores
            log.debug("%s returned no logprobs; parsing the answer instead", self.root)
        return self._score_by_parsing(prompt, options)

    def _ask(self, prompt: NormalPrompt, options: tuple[str, ...], short: bool) -> list[dict[str, str]]:
        return [*_messages(prompt), {"role": "user", "content": _choice_instruction(options, short)}]

    def _score_by_logprobs(self, prompt: NormalPrompt, options: tuple[str, ...]) -> OptionScores | None:
        params = {"max_tokens": 1, "temperature": 0, "logprobs": True, "top_logprobs": TOP_LOGPROBS}
        choice, _ = self._chat(self._ask(prompt, options, short=True), **params)
        try:
            top = choice["logprobs"]["content"][0]["top_logprobs"]
            pairs = [(str(t["token"]).strip(), float(t["logprob"])) for t in top]
        except (KeyError, IndexError, TypeError, ValueError):
            return None
        best_of: dict[str, float] = {}
        for token, lp in pairs:
            best_of[token] = max(lp, best_of.get(token, -math.inf))
        lp = [best_of.get(str(i), -math.inf) for i in range(1, len(options) + 1)]
        if all(x == -math.inf for x in lp):
            return None
        return OptionScores.build(options, lp, [1] * len(options), method="choice_logprobs")

    def _score_by_parsing(self, prompt: NormalPrompt, options: tuple[str, ...]) -> OptionScores:
        choice, _ = self._chat(self._ask(prompt, options, short=False), max_tokens=8, temperature=0)
        reply = choice["message"]["content"] or ""
        picked = next((int(n) for n in re.findall(r"\d+", reply) if 1 <= int(n) <= len(options)), None)
        if picked is None:
            raise BackendError(f"{self.root}: the model named no option between 1 and {len(options)}: {reply[:80]!r}")
        lp = [0.0 if i == picked else -math.inf for i in range(1, len(options) + 1)]
        return OptionScores.build(options, lp, [1] * len(options), method="choice_parsed")

    def _embed(self, texts: list[str]) -> np.ndarray:
        response = self.post("/embeddings", {"model": self.model, "input": texts})
        try:
            rows = sorted(response["data"], key=lambda row: row["index"])
            out = np.asarray([row["embedding"] for row in rows], dtype=np.float32)
        except (KeyError, TypeError, ValueError) as error:
            raise BackendError(
                f"POST {self.root}/embeddings: malformed response ({error!r}): {json.dumps(response)[:200]}"
            ) from error
        if out.ndim != 2 or len(out) != len(texts):
            raise BackendError(f"POST {self.root}/embeddings: expected {len(texts)} embeddings, got shape {out.shape}")
        return out


class _TooLarge(Exception):
    """A reply past the size cap (not retried: the same request would get the same reply)."""


def _exchange(
    client: Any, url: str, data: bytes, headers: Mapping[str, str], cap: int
) -> tuple[int, str, bytes, float, str]:
    """One POST: status, reason, body (read in chunks, refused past ``cap`` bytes), Retry-After
    and Location."""
    with client.stream("POST", url, content=data, headers=dict(headers)) as response:
        declared = response.headers.get("Content-Length", "")
        if declared.isdigit() and int(declared) > cap:
            raise _TooLarge(f"the reply declares {int(declared)} bytes, over max_reply_bytes={cap}")
        body = bytearray()
        for chunk in response.iter_bytes():
            body += chunk
            if len(body) > cap:
                raise _TooLarge(f"the reply passed max_reply_bytes={cap}; stopped reading")
        retry_after = _retry_after(response.headers.get("Retry-After"))
        return (
            response.status_code,
            response.reason_phrase,
            bytes(body),
            retry_after,
            response.headers.get("Location", ""),
        )


def _count(value: Any) -> int:
    """A token count from the reply, 0 when it is missing or not a count."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value < 2**53:
        return 0
    return int(value)


def _redact(text: str, headers: Mapping[str, str]) -> str:
    """``text`` without the API key (a server may echo the request's headers in its error)."""
    key = headers.get("Authorization", "").removeprefix("Bearer ")
    return text.replace(key, "***") if key else text


def _positive(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and 0 < value < math.inf


def _retry_after(value: str | None) -> float:
    try:
        seconds = float(value) if value else 0.0
    except ValueError:
        return 0.0
    return seconds if 0.0 <= seconds < math.inf else 0.0
