"""A monitor built while a command loads its config counts its work on the command's stream
(``evaluate-modules configs/modules_minilm.yaml`` was silent for minutes while it built)."""

from __future__ import annotations

import io
import re

import pytest

from monta.backends import FakeBackend
from monta.monitors import embedding
from monta.monitors.embedding import EmbeddingMonitor
from overcooked_pz.progress import ambient_stream, progress_to


def test_a_monitor_build_counts_generation_and_embedding(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(embedding, "EMBED_CHUNK", 8)
    stream = io.StringIO()
    with progress_to(stream):
        EmbeddingMonitor(FakeBackend("emb", dim=32), build={"n": 70, "seed": 11})
    text = stream.getvalue()
    assert "generating the monitor's 70 oracle-labelled examples (seed 11; once per process) ..." in text
    assert re.search(r"\] (\d+)/\1 frames ", text), text  # the generation counted to its end
    assert re.search(r"\] (\d+)/\1 examples embedded ", text), text
    assert re.search(r"\] (\d+)/\1 frames embedded ", text), text  # the threshold's calibration frames


def test_without_a_stream_nothing_is_drawn_and_the_stream_is_restored() -> None:
    outer = io.StringIO()
    with progress_to(outer):
        with progress_to(None):
            assert ambient_stream() is None
        assert ambient_stream() is outer
    assert ambient_stream() is None
