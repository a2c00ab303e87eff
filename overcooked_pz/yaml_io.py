"""Reading a user's YAML file, with errors that name the file (and the line) instead of a traceback.

One reader for every config the project takes (sweeps, module evaluations, training runs)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from overcooked_pz.errors import UserError


def read_yaml(path: str | Path, error: type[UserError] = UserError) -> Any:
    """The parsed document; ``error`` (a :class:`UserError`) names the file and line on failure."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise error(f"{path}: cannot read: {exc.strerror or exc}") from None
    except UnicodeDecodeError as exc:
        raise error(f"{path}: not UTF-8 text (byte {exc.start}: {exc.object[exc.start:exc.start + 1]!r})") from None
    try:
        return yaml.safe_load(text)
    except RecursionError:
        raise error(f"{path}: invalid YAML: nested too deeply") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f": line {mark.line + 1}" if mark else ""
        raise error(f"{path}{line}: invalid YAML: {getattr(exc, 'problem', exc)}") from None


def read_yaml_mapping(path: str | Path, error: type[UserError] = UserError, what: str = "settings") -> dict[str, Any]:
    """Like :func:`read_yaml`, for files that must hold a mapping (of ``what``)."""
    data = read_yaml(path, error)
    if not isinstance(data, dict):
        raise error(f"{path}: expected a mapping of {what}, got {type(data).__name__}")
    return data
