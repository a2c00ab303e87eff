"""The project's one progress display: every long command (sweeps, training, ...) shows this.

Plain text, no dependency: ``[#####.....] 12/40 episodes 31s 23.2/min eta 73s``, redrawn in
place on a terminal and printed as a line every few seconds otherwise (logs, CI), so a user
always sees the count, the rate and the time left. Commands write it to stderr, keeping stdout
for results. :func:`quiet_libraries` keeps the libraries' own bars and warnings (a GGUF model's
"Converting and de-quantizing" bar, peft's config warnings) off the screen while a model loads.
"""

from __future__ import annotations

import contextlib
import functools
import importlib
import importlib.util
import logging
import sys
import time
import warnings
from collections.abc import Iterator
from contextvars import ContextVar
from typing import TextIO

log = logging.getLogger(__name__)

_AMBIENT: ContextVar[TextIO | None] = ContextVar("overcooked_pz_progress_stream", default=None)


@contextlib.contextmanager
def progress_to(stream: TextIO | None) -> Iterator[None]:
    """Within the block, :func:`ambient_stream` is ``stream``: a long build deep inside an object a
    command constructs from a config (a monitor generating and embedding its examples) shows the
    display on the command's stream without every constructor taking one. Restored on exit."""
    token = _AMBIENT.set(stream)
    try:
        yield
    finally:
        _AMBIENT.reset(token)


def ambient_stream() -> TextIO | None:
    """The stream set by the innermost :func:`progress_to` (``None``: draw nothing)."""
    return _AMBIENT.get()


class Progress:
    """Count, rate and ETA of ``total`` units of work; ``stream=None`` draws nothing.

    ``done`` starts the count where a resumed run left off (the rate and ETA count only the
    work done since this display started). ``limit_s``: a time limit that stops the work that many
    seconds after the display starts; when it comes first, the ETA is the time left to it.
    """

    def __init__(
        self,
        total: int,
        stream: TextIO | None = None,
        every_s: float = 5.0,
        width: int = 30,
        *,
        unit: str = "episodes",
        done: int = 0,
        limit_s: float | None = None,
    ) -> None:
        self.total, self.stream, self.every_s, self.width, self.unit = total, stream, every_s, width, unit
        self.limit_s = limit_s
        self.done = self.initial = done
        self.postfix = ""
        self.start = time.perf_counter()
        self._last = -1e9
        self._tty = bool(stream is not None and getattr(stream, "isatty", lambda: False)())

    @classmethod
    def on_stderr(cls, total: int, *, unit: str, done: int = 0) -> Progress:
        """The display as commands show it: on stderr."""
        return cls(total, sys.stderr, unit=unit, done=done)

    def restart(self) -> None:
        """Count the rate and ETA from now (after a slow start, like loading a model, that the
        work to come does not repeat)."""
        self.start = time.perf_counter()
        self.initial = self.done

    def line(self) -> str:
        elapsed = time.perf_counter() - self.start
        frac = self.done / self.total if self.total else 1.0
        filled = int(round(frac * self.width))
        new = self.done - self.initial
        rate = new / elapsed * 60 if elapsed > 0 else 0.0
        eta = (self.total - self.done) / (new / elapsed) if new and elapsed > 0 else None
        capped = self.limit_s is not None and (eta is None or self.limit_s - elapsed < eta)
        if capped:
            eta = max(0.0, self.limit_s - elapsed)
        limit = " (time limit)" if capped else ""
        eta_text = f" eta {eta:.0f}s{limit}" if eta is not None and self.done < self.total else ""
        postfix = f" {self.postfix}" if self.postfix else ""
        bar = f"[{'#' * filled}{'.' * (self.width - filled)}]"
        return f"{bar} {self.done}/{self.total} {self.unit} {elapsed:.0f}s {rate:.1f}/min{eta_text}{postfix}"

    def update(self, n: int = 1, postfix: str | None = None) -> None:
        """``n`` more units done; ``postfix`` (e.g. the running loss) replaces the line's tail."""
        self.done += n
        if postfix is not None:
            self.postfix = postfix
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

    def write(self, text: str) -> None:
        """A message on its own line (above the bar on a terminal)."""
        if self.stream is None:
            return
        self.stream.write(("\r\033[K" if self._tty else "") + text + "\n")
        if self._tty:
            self.stream.write(self.line())
        self.stream.flush()

    def close(self) -> None:
        if self.stream is not None and self._tty:
            self.stream.write("\n")
            self.stream.flush()


# ----------------------------------------------------------------------------- foreign output
LIBRARY_LOGGERS = ("transformers", "peft", "sentence_transformers", "huggingface_hub", "accelerate", "gguf")
GGUF_LOADER = "transformers.modeling_gguf_pytorch_utils"
"""transformers' GGUF loader: it draws its "de-quantizing" bar with plain ``tqdm.auto.tqdm``,
which no transformers or hub switch reaches (tqdm reads ``TQDM_DISABLE`` once, at its import)."""


def _installed(name: str) -> bool:
    try:
        return importlib.util.find_spec(name) is not None
    except (ImportError, ValueError):
        return False


@contextlib.contextmanager
def library_bars_off() -> Iterator[None]:
    """Within the block, the libraries' progress bars are off through their own switches:
    ``huggingface_hub.utils.disable_progress_bars`` (downloads; what ``HF_HUB_DISABLE_PROGRESS_BARS``
    sets), ``transformers.utils.logging.disable_progress_bar`` (its "Loading weights" bar) and,
    for the GGUF loader's plain tqdm, ``tqdm(disable=True)``. Each switch is set back on exit to
    what it was, so a library used elsewhere is unaffected; a library that is not installed is
    skipped. (sentence-transformers' ``encode`` takes ``show_progress_bar=False`` at its call.)"""
    with contextlib.ExitStack() as undo:
        if _installed("huggingface_hub"):
            from huggingface_hub import utils as hub

            if not hub.are_progress_bars_disabled():
                hub.disable_progress_bars()
                undo.callback(hub.enable_progress_bars)
        if _installed("transformers"):
            from transformers.utils import logging as hf_logging

            if hf_logging.is_progress_bar_enabled():
                hf_logging.disable_progress_bar()
                undo.callback(hf_logging.enable_progress_bar)
            if _installed("gguf"):
                loader = importlib.import_module(GGUF_LOADER)
                bar = getattr(loader, "tqdm", None)
                if bar is not None:
                    loader.tqdm = functools.partial(bar, disable=True)
                    undo.callback(setattr, loader, "tqdm", bar)
        yield


@contextlib.contextmanager
def quiet_libraries(what: str, loggers: tuple[str, ...] = LIBRARY_LOGGERS) -> Iterator[list[str]]:
    """Run a model load without the libraries' own progress bars and warnings: the bars are
    switched off (:func:`library_bars_off`), the warnings folded into one debug line of ours
    (``what``: N warnings hidden). Nothing written to stderr is captured or filtered: a library's
    error still reaches the user as it happens.

    Temporary by design: the libraries' switches and loggers and the warning filters are restored
    on exit, so importing or using a library elsewhere is unaffected. The yielded list collects the
    hidden warning messages.
    """
    hidden: list[str] = []
    levels = {name: logging.getLogger(name).level for name in loggers}
    try:
        for name in loggers:
            logging.getLogger(name).setLevel(logging.ERROR)
        with library_bars_off(), warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                yield hidden
            finally:
                hidden.extend(str(w.message).splitlines()[0] for w in caught)
    finally:
        for name, level in levels.items():
            logging.getLogger(name).setLevel(level)
        if hidden:
            log.debug("%s: %d library warning(s) hidden: %s", what, len(hidden), "; ".join(dict.fromkeys(hidden)))
