"""Where a relative input path in a config file is looked for: one rule for every config.

A shipped config (``configs/modules_oracle.yaml``) names its inputs relative to the repository
(``scenarios/path_adaptation``), a user's config names them relative to itself; both should work
from any working folder. An input path (frames, layout files) is tried, in order, against:

1. the config file's folder,
2. the working folder,
3. the project root (the folder holding the ``overcooked_pz`` package: the repository in a checkout).

The first that exists wins; if none does, the error names every place tried. Outputs (``out``,
``output``) stay relative to the working folder: a run writes where it is started.
"""

from __future__ import annotations

from pathlib import Path

from overcooked_pz.errors import UserError

PROJECT_ROOT = Path(__file__).resolve().parent.parent
"""The folder holding the ``overcooked_pz`` package (the repository root in a checkout)."""


def input_candidates(value: str | Path, config_file: str | Path | None = None) -> list[Path]:
    """The places a relative ``value`` is looked for, in order (an absolute one: itself)."""
    path = Path(value).expanduser()
    if path.is_absolute():
        return [path]
    bases = ([Path(config_file).parent] if config_file is not None else []) + [Path.cwd(), PROJECT_ROOT]
    out: list[Path] = []
    for base in bases:
        candidate = base / path
        if all(candidate.resolve() != c.resolve() for c in out):
            out.append(candidate)
    return out


def find_input(value: str | Path, config_file: str | Path | None = None) -> Path | None:
    """The first existing place of :func:`input_candidates`, or ``None``."""
    return next((p for p in input_candidates(value, config_file) if p.exists()), None)


def resolve_input(
    value: str | Path, config_file: str | Path | None, where: str, error: type[UserError] = UserError
) -> Path:
    """:func:`find_input`, or ``error``: ``where: VALUE: not found; tried A, B, C``."""
    found = find_input(value, config_file)
    if found is None:
        tried = ", ".join(str(p) for p in input_candidates(value, config_file))
        raise error(f"{where}: {value}: no such file or folder; tried {tried}")
    return found
