"""One small interface for every model MonTA talks to, and a deterministic fake of it.

A Monitor or adapter only ever needs three things from a model: free text (``generate``), a choice
among known options (``score_options``, so nobody parses free text to pick from a list) and
vectors (``embed``). Every call is timed, because in real time the answer's age is part of the
answer: the latency is in the returned object and in the backend's ``stats``. Exact repeats are
answered from a per-process LRU cache (:mod:`monta.backends.cache`).
"""

from __future__ import annotations

import hashlib
import json
import math
import re
import statistics
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any, ClassVar, TypeVar

import numpy as np

from overcooked_pz.errors import UserError
from overcooked_pz.latency import cache_may_answer, note_cache_hit

from .cache import ResultCache, make_key, process_cache

__all__ = [
    "BackendError",
    "CallStat",
    "FakeBackend",
    "Generation",
    "LatencySummary",
    "Message",
    "ModelBackend",
    "OptionScores",
    "Prompt",
    "normalize_prompt",
    "render_plain",
]

Message = Mapping[str, str]
Prompt = str | Sequence[Message]
NormalPrompt = str | tuple[dict[str, str], ...]
ROLES = ("system", "user", "assistant", "tool", "developer")


class BackendError(UserError):
    """A model backend could not do what was asked: bad input, a missing model, a failing server."""


@dataclass(frozen=True)
class Generation:
    """Text a model produced, and what it cost.

    ``prompt_tokens``/``completion_tokens`` are 0 where a server reports no usage. ``latency_s`` is
    the wall time of this call (a cache hit's is the lookup time, and ``cached`` is True).
    """

    text: str
    latency_s: float
    prompt_tokens: int
    completion_tokens: int
    finish_reason: str = ""
    cached: bool = False


@dataclass(frozen=True)
class OptionScores:
    """How likely a model finds each option.

    ``logprobs[i]`` is the *sum* of the token log-probabilities of ``options[i]`` as a continuation
    of the prompt (``method="continuation"``; never length-normalised), or, for served models, the
    log-probability of answering with option ``i``'s number (``"choice_logprobs"``; ``-inf`` for a
    number outside the server's top log-probabilities) or 0 / ``-inf`` when the number was parsed
    from the reply text (``"choice_parsed"``). ``best`` maximises :attr:`scores`, which are the
    per-token means when ``length_normalized`` (ties go to the earlier option).
    """

    logprobs: tuple[float, ...]
    best: int
    latency_s: float
    options: tuple[str, ...] = ()
    token_counts: tuple[int, ...] = ()
    length_normalized: bool = False
    method: str = "continuation"
    cached: bool = False

    @classmethod
    def build(
        cls,
        options: Sequence[str],
        logprobs: Sequence[float],
        token_counts: Sequence[int],
        *,
        method: str,
        length_normalized: bool = False,
    ) -> OptionScores:
        """Scores with ``best`` worked out (latency is filled in by the backend that times the call)."""
        lp, counts = tuple(float(x) for x in logprobs), tuple(int(n) for n in token_counts)
        scores = _scores(lp, counts, length_normalized)
        best = max(range(len(scores)), key=lambda i: (scores[i], -i))
        return cls(lp, best, 0.0, tuple(options), counts, length_normalized, method)

    def normalized(self, length_normalized: bool) -> OptionScores:
        """The same scores with ``best`` chosen by per-token mean (True) or by sum (False)."""
        if length_normalized == self.length_normalized:
            return self
        return replace(
            OptionScores.build(
                self.options, self.logprobs, self.token_counts, method=self.method, length_normalized=length_normalized
            ),
            latency_s=self.latency_s,
            cached=self.cached,
        )

    @property
    def scores(self) -> tuple[float, ...]:
        """What ``best`` maximises: the sums, or the per-token means when ``length_normalized``."""
        return _scores(self.logprobs, self.token_counts, self.length_normalized)

    @property
    def probs(self) -> tuple[float, ...]:
        """Softmax of :attr:`scores` over the options (a distribution over this list only)."""
        top = max(self.scores)
        if top == -math.inf:
            return tuple(1.0 / len(self.scores) for _ in self.scores)
        weights = [math.exp(s - top) for s in self.scores]
        total = sum(weights)
        return tuple(w / total for w in weights)

    @property
    def best_option(self) -> str:
        return self.options[self.best]

    @property
    def margin(self) -> float:
        """Best score minus the runner-up's: a cheap confidence signal (inf with one option)."""
        ordered = sorted(self.scores, reverse=True)
        return ordered[0] - ordered[1] if len(ordered) > 1 else math.inf


def _scores(logprobs: tuple[float, ...], counts: tuple[int, ...], normalized: bool) -> tuple[float, ...]:
    if not normalized:
        return logprobs
    return tuple(lp / max(n, 1) for lp, n in zip(logprobs, counts))


@dataclass(frozen=True)
class CallStat:
    """One call's record in ``backend.stats``."""

    method: str
    latency_s: float
    cached: bool
    prompt_tokens: int = 0
    completion_tokens: int = 0
    items: int = 1


@dataclass(frozen=True)
class LatencySummary:
    """Latency of one method's calls so far (cache hits included in ``calls``, counted in ``cached``)."""

    calls: int
    cached: int
    median_s: float
    p90_s: float
    max_s: float

    @property
    def hz(self) -> float:
        """Calls per second at the median latency."""
        return 1.0 / self.median_s if self.median_s > 0 else math.inf


def normalize_prompt(prompt: Prompt) -> NormalPrompt:
    """A prompt checked and copied: a str, or a tuple of ``{"role", "content"}`` dicts."""
    if isinstance(prompt, str):
        return prompt
    if not isinstance(prompt, Sequence) or not prompt:
        raise BackendError(f"prompt: expected a str or a non-empty list of messages, got {prompt!r:.80}")
    messages = []
    for i, message in enumerate(prompt):
        if not isinstance(message, Mapping) or set(message) - {"role", "content", "name"}:
            raise BackendError(f"prompt[{i}]: expected a {{role, content}} mapping, got {message!r:.80}")
        role, content = message.get("role"), message.get("content")
        if role not in ROLES:
            raise BackendError(f"prompt[{i}].role: expected one of {', '.join(ROLES)}, got {role!r}")
        if not isinstance(content, str):
            raise BackendError(f"prompt[{i}].content: expected a str, got {content!r:.80}")
        messages.append({"role": role, "content": content})
    return tuple(messages)


def render_plain(messages: Sequence[Message]) -> str:
    """A message list as plain text, for models without a chat template."""
    lines = [f"{m['role']}: {m['content']}" for m in messages]
    return "\n".join(lines) + "\nassistant:"


def check_options(options: Sequence[str]) -> tuple[str, ...]:
    """The options as a tuple, or a BackendError naming the bad one (every backend checks alike)."""
    if isinstance(options, str) or not isinstance(options, Sequence) or not options:
        raise BackendError(f"options: expected a non-empty list of str, got {options!r:.80}")
    for i, option in enumerate(options):
        if not isinstance(option, str) or not option:
            raise BackendError(f"options[{i}]: expected a non-empty str, got {option!r:.80}")
    return tuple(options)


def _check_stop(stop: str | Sequence[str] | None) -> tuple[str, ...]:
    if stop is None:
        return ()
    stops = (stop,) if isinstance(stop, str) else tuple(stop)
    if not all(isinstance(s, str) and s for s in stops):
        raise BackendError(f"stop: expected non-empty strings, got {stop!r:.80}")
    return stops


def truncate_at_stop(text: str, stop: Sequence[str]) -> tuple[str, bool]:
    """``text`` cut before the first stop string (which is dropped, as OpenAI does), and whether one was hit."""
    cuts = [i for i in (text.find(s) for s in stop) if i >= 0]
    return (text[: min(cuts)], True) if cuts else (text, False)


R = TypeVar("R", Generation, OptionScores)


class ModelBackend:
    """The interface: ``generate``, ``score_options`` and ``embed``, each timed and cached.

    Subclasses implement ``_generate``, ``_score_options`` and/or ``_embed``; this class checks the
    inputs, times the call, records it in ``stats`` and answers exact repeats from the cache
    (``generate`` only when ``temperature == 0``, since sampling is meant to vary).
    """

    kind: ClassVar[str] = "base"

    def __init__(self, backend_id: str, *, cache: ResultCache | None = None, use_cache: bool = True) -> None:
        self.backend_id = backend_id
        self.cache_id = backend_id  # what cache keys use: subclasses add what else changes their answers
        self.stats: list[CallStat] = []
        self._cache = (cache if cache is not None else process_cache()) if use_cache else None

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.backend_id!r})"

    @property
    def cache(self) -> ResultCache | None:
        return self._cache

    # -- public API -------------------------------------------------------------------------------

    def generate(
        self,
        prompt: Prompt,
        *,
        max_new_tokens: int,
        temperature: float = 0.0,
        stop: str | Sequence[str] | None = None,
    ) -> Generation:
        """Up to ``max_new_tokens`` tokens of text after ``prompt`` (greedy when ``temperature == 0``).

        A str prompt is used as raw text; a message list goes through the chat template where the
        model has one. Output is cut before the first ``stop`` string.
        """
        normal = normalize_prompt(prompt)
        if not isinstance(max_new_tokens, int) or isinstance(max_new_tokens, bool) or max_new_tokens < 1:
            raise BackendError(f"max_new_tokens: expected an int >= 1, got {max_new_tokens!r}")
        if not isinstance(temperature, (int, float)) or temperature < 0:
            raise BackendError(f"temperature: expected a number >= 0, got {temperature!r}")
        stops = _check_stop(stop)
        temperature = float(temperature)
        inputs = {"prompt": normal, "max_new_tokens": max_new_tokens, "temperature": temperature, "stop": stops}
        return self._timed(
            "generate",
            inputs,
            lambda: self._generate(normal, max_new_tokens, temperature, stops),
            cacheable=temperature == 0,
        )

    def score_options(self, prompt: Prompt, options: Sequence[str], *, length_normalize: bool = False) -> OptionScores:
        """The log-probability of each option after ``prompt``; ``best`` is the likeliest.

        Options are continuations, so after a raw str prompt give them their leading space
        (``" Paris"``). Scores are summed over each option's tokens; ``length_normalize=True`` picks
        ``best`` by the per-token mean instead (the sums are still reported), which stops long
        options losing just for being long.
        """
        normal = normalize_prompt(prompt)
        opts = check_options(options)
        result = self._timed(
            "score_options",
            {"prompt": normal, "options": opts},
            lambda: self._score_options(normal, opts),
            cacheable=True,
        )
        return result.normalized(length_normalize)

    def embed(self, texts: Sequence[str]) -> np.ndarray:
        """One row per text (float32, shape ``(len(texts), dim)``); repeated texts come from the cache."""
        if isinstance(texts, str) or not isinstance(texts, Sequence) or not texts:
            raise BackendError(f"texts: expected a non-empty list of str, got {texts!r:.80}")
        if not all(isinstance(t, str) for t in texts):
            raise BackendError("texts: every item must be a str")
        start = time.perf_counter()
        rows: list[np.ndarray | None] = [None] * len(texts)
        keys = [make_key(self.cache_id, "embed", t) for t in texts]
        if self._cache is not None and cache_may_answer():
            for i, key in enumerate(keys):
                found, value = self._cache.get(key)
                rows[i] = value if found else None
                if found:
                    note_cache_hit()
        missing = list(dict.fromkeys(t for t, row in zip(texts, rows) if row is None))
        if missing:
            computed = np.asarray(self._embed(missing), dtype=np.float32)
            by_text = {}
            for text, row in zip(missing, computed):
                row = row.copy()
                row.setflags(write=False)
                by_text[text] = row
                if self._cache is not None:
                    self._cache.put(make_key(self.cache_id, "embed", text), row)
            rows = [row if row is not None else by_text[t] for t, row in zip(texts, rows)]
        out = np.stack(rows)  # a fresh, writable array: callers may change it
        self.stats.append(CallStat("embed", time.perf_counter() - start, not missing, items=len(texts)))
        return out

    def latency_summary(self) -> dict[str, LatencySummary]:
        """Per method: how many calls, how many cached, and median/p90/max latency."""
        out = {}
        for method in dict.fromkeys(s.method for s in self.stats):
            lat = sorted(s.latency_s for s in self.stats if s.method == method)
            cached = sum(s.cached for s in self.stats if s.method == method)
            p90 = lat[min(len(lat) - 1, math.ceil(0.9 * len(lat)) - 1)]
            out[method] = LatencySummary(len(lat), cached, statistics.median(lat), p90, lat[-1])
        return out

    # -- for subclasses ---------------------------------------------------------------------------

    def _generate(
        self, prompt: NormalPrompt, max_new_tokens: int, temperature: float, stop: tuple[str, ...]
    ) -> Generation:
        raise BackendError(f"{self.backend_id}: this backend does not generate text (use kind local or openai)")

    def _score_options(self, prompt: NormalPrompt, options: tuple[str, ...]) -> OptionScores:
        raise BackendError(f"{self.backend_id}: this backend does not score options (use kind local or openai)")

    def _embed(self, texts: list[str]) -> np.ndarray:
        raise BackendError(f"{self.backend_id}: this backend does not embed text (use kind embedding or openai)")

    def _timed(self, method: str, inputs: dict[str, Any], compute: Callable[[], R], *, cacheable: bool) -> R:
        start = time.perf_counter()
        key = make_key(self.cache_id, method, inputs)
        if cacheable and self._cache is not None and cache_may_answer():  # a measured latency is never a hit
            found, value = self._cache.get(key)
            if found:
                note_cache_hit()
                result = replace(value, latency_s=time.perf_counter() - start, cached=True)
                self._record(method, result)
                return result
        result = replace(compute(), latency_s=time.perf_counter() - start, cached=False)
        if cacheable and self._cache is not None:
            self._cache.put(key, result)
        self._record(method, result)
        return result

    def _record(self, method: str, result: Generation | OptionScores) -> None:
        if isinstance(result, Generation):
            stat = CallStat(method, result.latency_s, result.cached, result.prompt_tokens, result.completion_tokens)
        else:
            stat = CallStat(method, result.latency_s, result.cached, items=len(result.logprobs))
        self.stats.append(stat)


# -- a deterministic fake, for testing the callers --------------------------------------------------


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z0-9]+", text.lower())


def _prompt_text(prompt: NormalPrompt) -> str:
    return prompt if isinstance(prompt, str) else "\n".join(m["content"] for m in prompt)


class FakeBackend(ModelBackend):
    """A model with canned answers: for testing Monitors and adapters without loading anything.

    ``model`` only names it (the backend id is ``fake:<model>``).

    - ``generate``: the reply of the first key of ``replies`` found in the prompt text, else
      ``default_reply``; tokens are counted as words.
    - ``score_options``: ``scores[option]`` (exact text, or stripped), else ``default_logprob``, so
      with no scores the first option wins.
    - ``embed``: word-hashing bag-of-words unit vectors of size ``dim`` (texts sharing words are
      closer), the same in every process.
    - every call sleeps ``latency_s`` first, to stand in for a slow model in real-time tests.
    """

    kind = "fake"

    def __init__(
        self,
        model: str = "fake",
        *,
        replies: Mapping[str, str] | None = None,
        default_reply: str = "",
        scores: Mapping[str, float] | None = None,
        default_logprob: float = -10.0,
        dim: int = 64,
        latency_s: float = 0.0,
        cache: ResultCache | None = None,
        use_cache: bool = True,
    ) -> None:
        if latency_s < 0:
            raise BackendError(f"latency_s: expected a number >= 0, got {latency_s!r}")
        if not isinstance(dim, int) or dim < 1:
            raise BackendError(f"dim: expected an int >= 1, got {dim!r}")
        super().__init__(f"fake:{model}", cache=cache, use_cache=use_cache)
        self.replies = dict(replies or {})
        self.default_reply = default_reply
        self.scores = dict(scores or {})
        self.default_logprob = float(default_logprob)
        self.dim = dim
        self.latency_s = float(latency_s)
        # two fakes of one name but different canned answers must not share cache entries
        config = [self.replies, default_reply, self.scores, self.default_logprob, dim]
        self.cache_id = f"{self.backend_id}#{hashlib.blake2b(json.dumps(config).encode(), digest_size=6).hexdigest()}"

    def _wait(self) -> None:
        if self.latency_s:
            time.sleep(self.latency_s)

    def _generate(
        self, prompt: NormalPrompt, max_new_tokens: int, temperature: float, stop: tuple[str, ...]
    ) -> Generation:
        self._wait()
        text = _prompt_text(prompt)
        reply = next((r for k, r in self.replies.items() if k in text), self.default_reply)
        words = reply.split(" ")
        cut = " ".join(words[:max_new_tokens])
        cut, stopped = truncate_at_stop(cut, stop)
        reason = "stop" if stopped or len(words) <= max_new_tokens else "length"
        return Generation(cut, 0.0, len(_words(text)), len(cut.split()), reason)

    def _score_options(self, prompt: NormalPrompt, options: tuple[str, ...]) -> OptionScores:
        self._wait()
        lp = [self.scores.get(o, self.scores.get(o.strip(), self.default_logprob)) for o in options]
        return OptionScores.build(options, lp, [max(1, len(_words(o))) for o in options], method="fake")

    def _embed(self, texts: list[str]) -> np.ndarray:
        self._wait()
        out = np.zeros((len(texts), self.dim), dtype=np.float32)
        for row, text in zip(out, texts):
            for word in _words(text) or [""]:
                digest = hashlib.blake2b(word.encode(), digest_size=8).digest()
                row[int.from_bytes(digest[:4], "little") % self.dim] += 1.0 if digest[4] & 1 else -1.0
            norm = np.linalg.norm(row)
            if norm:
                row /= norm
        return out
