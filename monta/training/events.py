"""What a training run reports as it goes, and two listeners: silent, and the project's progress
display (:class:`overcooked_pz.progress.Progress`, which ``overcooked-pz train-monitor`` shows).
"""

from __future__ import annotations

import logging
import sys
from collections.abc import Mapping
from typing import Any, Protocol, TextIO

from overcooked_pz.progress import Progress

log = logging.getLogger(__name__)


class TrainEvents(Protocol):
    """What the trainer reports; the CLI draws a progress bar, tests may interrupt from ``step``."""

    def start(self, total: int, done: int) -> None: ...
    def step(self, step: int, loss: float, accuracy: float) -> None: ...
    def evaluated(self, epoch: int, metrics: Mapping[str, Any]) -> None: ...
    def message(self, text: str) -> None: ...


class SilentProgress:
    """Reports nothing but log lines (the default outside the CLI)."""

    def start(self, total: int, done: int) -> None:
        pass

    def step(self, step: int, loss: float, accuracy: float) -> None:
        pass

    def evaluated(self, epoch: int, metrics: Mapping[str, Any]) -> None:
        pass

    def message(self, text: str) -> None:
        log.info(text)


class ShownProgress:
    """The run on :class:`~overcooked_pz.progress.Progress` (stderr): steps with count, rate and ETA,
    the running loss and accuracy, and the last held-out SR; each epoch's evaluation as a line."""

    def __init__(self, quiet: bool = False, stream: TextIO | None = None) -> None:
        self.stream = None if quiet else (stream or sys.stderr)
        self.bar: Progress | None = None
        self.last_eval = ""

    def start(self, total: int, done: int) -> None:
        self.bar = Progress(total, self.stream, unit="steps", done=done)

    def step(self, step: int, loss: float, accuracy: float) -> None:
        if self.bar is not None:
            self.bar.update(1, f"loss {loss:.3f} acc {accuracy:.2f}{self.last_eval}")

    def evaluated(self, epoch: int, metrics: Mapping[str, Any]) -> None:
        sr, latency = metrics.get("SR"), metrics.get("L")
        sr_text = "-" if sr is None else f"{100 * sr:.1f}%"
        latency_text = "-" if latency is None else f"{latency:.3f} s"
        self.last_eval = f" | val SR {sr_text}"
        self.message(f"epoch {epoch}: val SR {sr_text}, L {latency_text} on {metrics.get('n')} frames")

    def message(self, text: str) -> None:
        if self.bar is not None:
            self.bar.write(text)
        elif self.stream is not None:
            print(text, file=self.stream)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
