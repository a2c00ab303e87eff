"""Model backends: one interface (:class:`ModelBackend`) for local, served, embedding and fake models.

The local, served and embedding classes import torch/transformers only when built, so importing this
package is cheap and needs no ``llm`` extra.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from .base import (
    BackendError,
    CallStat,
    FakeBackend,
    Generation,
    LatencySummary,
    Message,
    ModelBackend,
    OptionScores,
    Prompt,
)
from .cache import CacheInfo, ResultCache, process_cache
from .registry import KINDS, make_backend

if TYPE_CHECKING:
    from .embeddings import SentenceTransformerBackend, TruncationInfo
    from .local import LocalTransformersBackend
    from .served import OpenAICompatibleBackend

__all__ = [
    "KINDS",
    "BackendError",
    "CacheInfo",
    "CallStat",
    "FakeBackend",
    "Generation",
    "LatencySummary",
    "LocalTransformersBackend",
    "Message",
    "ModelBackend",
    "OpenAICompatibleBackend",
    "OptionScores",
    "Prompt",
    "ResultCache",
    "SentenceTransformerBackend",
    "TruncationInfo",
    "make_backend",
    "process_cache",
]

_LAZY = {
    "LocalTransformersBackend": "local",
    "OpenAICompatibleBackend": "served",
    "SentenceTransformerBackend": "embeddings",
    "TruncationInfo": "embeddings",
}


def __getattr__(name: str) -> Any:
    """The backend classes, imported on first use."""
    if name in _LAZY:
        from importlib import import_module

        return getattr(import_module(f".{_LAZY[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
