"""A model behind an OpenAI-compatible HTTP API (OpenAI, vLLM, llama.cpp server, Ollama, ...).

Standard library only (urllib). ``base_url`` is the API root, e.g. ``http://127.0.0.1:8000/v1``;
``/v1`` is appended when the URL has no ``/v1`` segment. The API key is read from the environment
variable named by ``api_key_env`` at each request and is never logged or put in an error.

Requests that fail with 408/409/429/5xx, a timeout or a dropped connection are retried ``retries``
times with exponential back-off (``backoff * 2**attempt`` seconds, or the server's Retry-After when
longer, capped at 30 s); then, or at once for other statuses or a malformed body, a
:class:`BackendError` names the URL and the status.

``score_options`` asks the model which numbered option is best (``max_tokens=1``,
``logprobs=true``, ``top_logprobs=20``) and reads the log-probability of each option's number from
the first token's top log-probabilities (``method="choice_logprobs"``). When the server returns no
log-probabilities (or there are more than 9 options, whose numbers are not single tokens), it asks
again for a short answer and parses the first number in it (``method="choice_parsed"``: 0 for the
chosen option, -inf for the others). Unlike the local backend, these are probabilities of the
model *choosing* an option, not of the option's text as a continuation.
"""

from __future__ import annotations

import http.client
import json
import logging
import math
import os
import re
import time
import urllib.error
import urllib.parse
import urllib.request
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


def api_root(base_url: str) -> str:
    """``base_url`` without a trailing slash, with ``/v1`` appended unless a path segment is already ``v1``."""
    parsed = urllib.parse.urlparse(base_url)
    if parsed.scheme not in ("http", "https") or not parsed.netloc:
        raise BackendError(f"base_url: expected an http(s) URL, got {base_url!r}")
    root = base_url.rstrip("/")
    return root if "v1" in parsed.path.strip("/").split("/") else root + "/v1"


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
        cache: ResultCache | None = None,
        use_cache: bool = True,
    ) -> None:
        if not isinstance(model, str) or not model:
            raise BackendError(f"model: expected a model name, got {model!r}")
        if not isinstance(timeout, (int, float)) or timeout <= 0:
            raise BackendError(f"timeout: expected seconds > 0, got {timeout!r}")
        if not isinstance(retries, int) or isinstance(retries, bool) or retries < 0:
            raise BackendError(f"retries: expected an int >= 0, got {retries!r}")
        if not isinstance(backoff, (int, float)) or backoff < 0:
            raise BackendError(f"backoff: expected seconds >= 0, got {backoff!r}")
        self.root = api_root(base_url)
        self.model = model
        self.api_key_env = api_key_env
        self.timeout = float(timeout)
        self.retries = retries
        self.backoff = float(backoff)
        super().__init__(f"openai:{self.root}:{model}", cache=cache, use_cache=use_cache)

    # -- HTTP -------------------------------------------------------------------------------------

    def _headers(self) -> dict[str, str]:
        headers = {"Content-Type": "application/json", "Accept": "application/json"}
        key = os.environ.get(self.api_key_env) if self.api_key_env else None
        if key:
            headers["Authorization"] = f"Bearer {key}"
        return headers

    def post(self, path: str, body: Mapping[str, Any]) -> dict[str, Any]:
        """POST JSON to ``root + path`` with retries; the decoded JSON object, or BackendError."""
        url = self.root + path
        data = json.dumps(body).encode()
        last = ""
        for attempt in range(self.retries + 1):
            if attempt:
                log.debug("retrying %s (attempt %d) after: %s", url, attempt + 1, last)
            try:
                return self._post_once(url, data)
            except _Retryable as error:
                last, wait = str(error), error.retry_after
                if attempt < self.retries:
                    time.sleep(min(MAX_SLEEP_S, max(self.backoff * 2**attempt, wait)))
        raise BackendError(f"POST {url} failed after {self.retries + 1} attempts: {last}")

    def _post_once(self, url: str, data: bytes) -> dict[str, Any]:
        request = urllib.request.Request(url, data=data, headers=self._headers(), method="POST")
        try:
            with urllib.request.urlopen(request, timeout=self.timeout) as response:
                raw = response.read()
        except urllib.error.HTTPError as error:
            detail = error.read()[:200].decode(errors="replace")
            message = f"HTTP {error.code} {error.reason}: {detail}"
            if error.code in RETRY_STATUSES:
                raise _Retryable(message, _retry_after(error.headers.get("Retry-After"))) from error
            raise BackendError(f"POST {url} failed: {message}") from error
        except TimeoutError as error:
            raise _Retryable(f"timed out after {self.timeout:g} s") from error
        except urllib.error.URLError as error:
            raise _Retryable(f"connection failed ({error.reason})") from error
        except (ConnectionError, http.client.HTTPException) as error:
            raise _Retryable(f"connection failed ({error!r})") from error
        try:
            decoded = json.loads(raw)
        except ValueError as error:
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
        usage = response.get("usage") or {}
        return Generation(
            text,
            0.0,
            int(usage.get("prompt_tokens") or 0),
            int(usage.get("completion_tokens") or 0),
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


def _retry_after(value: str | None) -> float:
    try:
        return max(0.0, float(value)) if value else 0.0
    except ValueError:
        return 0.0
