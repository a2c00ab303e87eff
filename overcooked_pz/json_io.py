"""Reading one of our small JSON files (metadata, manifests), bounded in size, with errors that
name the file instead of a traceback."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError

MAX_METADATA_BYTES = 2**20
"""The largest metadata file read (1 MB): ours are a few kB, so a larger one is not ours."""


def read_json(path: str | Path, what: str, hint: str = "", error: type[UserError] = UserError) -> Any:
    """The parsed document of ``path``; ``what`` names what it should be (``"a manifest"``) and
    ``hint`` how to get one, in the one-line error when it cannot be read."""
    path = Path(path)
    try:
        if path.stat().st_size > MAX_METADATA_BYTES:
            raise error(f"{path}: larger than 1 MB, not {what}")
        return json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise error(f"{path}: cannot read: {exc.strerror or exc}{f' ({hint})' if hint else ''}") from None
    except (ValueError, RecursionError) as exc:
        raise error(f"{path}: invalid JSON: {exc}") from None
