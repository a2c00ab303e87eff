"""A written give-way answer of the free-text path protocol, shared by every prompt version
(:mod:`monta.prompts.free_text` v1-v3, :mod:`monta.prompts.relative_path` v4)."""

from __future__ import annotations

from dataclasses import dataclass

from overcooked_pz.constants import Pos


@dataclass(frozen=True)
class CellAnswer:
    """Who adapts and the temporary cell (named as the oracle's options)."""

    adapting: str
    temp_cell: Pos


__all__ = ["CellAnswer"]
