"""Versioned prompt templates of MonTA's language-model modules (the paper's appendix prompts).

Each template is a ``<name>_v<N>.txt`` file next to this module, filled with ``str.format`` from
the scenario text views (:mod:`overcooked_pz.adaptation.views`). Its id (``subtask_adapter_v1``)
goes into results and saved monitors, so a changed prompt is a new version, never a silent edit.
The templates end in ``Answer:`` so an option scored as a continuation (``" yes"``, ``" you 2"``)
reads as the model's answer.
"""

from __future__ import annotations

import re
import string
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError

PROMPT_DIR = Path(__file__).parent
TEMPLATE_NAMES = ("subtask_adapter", "path_adapter", "monitor_subtask", "monitor_path")
JSON_HINTS: Mapping[str, str] = {
    "subtask_adapter": ', or as JSON {"adapting": "you" or "human", "option": N}',
    "path_adapter": ', or as JSON {"option": N, "adapting": "you" or "human", "cell": [x, y]}',
}
"""What a generating (not scoring) model is told about the JSON it may answer with."""
_FILE = re.compile(r"^(?P<name>[a-z_]+)_v(?P<version>\d+)\.txt$")


@dataclass(frozen=True)
class PromptTemplate:
    """One template file: its id (``name_vN``), its text and the fields it needs."""

    name: str
    version: int
    text: str

    @property
    def id(self) -> str:
        return f"{self.name}_v{self.version}"

    @property
    def fields(self) -> frozenset[str]:
        return frozenset(f for _, f, _, _ in string.Formatter().parse(self.text) if f)

    def render(self, **values: Any) -> str:
        """The filled prompt; a missing field is a UserError naming it (never a KeyError mid-run)."""
        missing = sorted(self.fields - set(values))
        if missing:
            raise UserError(f"prompt {self.id}: missing field(s) {', '.join(missing)}")
        return self.text.format(**{k: v for k, v in values.items() if k in self.fields}).rstrip()


def available() -> dict[str, list[int]]:
    """Every template name with its versions on disk, oldest first."""
    out: dict[str, list[int]] = {}
    for path in sorted(PROMPT_DIR.glob("*.txt")):
        match = _FILE.match(path.name)
        if match:
            out.setdefault(match["name"], []).append(int(match["version"]))
    return {k: sorted(v) for k, v in out.items()}


@lru_cache(maxsize=32)
def load_template(name: str, version: int | None = None) -> PromptTemplate:
    """Template ``name`` at ``version`` (None: the newest on disk)."""
    versions = available().get(name)
    if not versions:
        raise UserError(f"prompt: unknown template {name!r} (known: {', '.join(sorted(available()))})")
    chosen = versions[-1] if version is None else int(version)
    if chosen not in versions:
        raise UserError(f"prompt {name}: no version {chosen} (have {versions})")
    text = (PROMPT_DIR / f"{name}_v{chosen}.txt").read_text()
    return PromptTemplate(name, chosen, text)


def template_id(name: str, version: int | None = None) -> str:
    """The id recorded with every output of the template, e.g. ``monitor_path_v1``."""
    return load_template(name, version).id


def parse_template_id(text: str) -> tuple[str, int]:
    """``"monitor_path_v1"`` as ``("monitor_path", 1)``; a bare name means the newest version."""
    match = re.fullmatch(r"(?P<name>[a-z_]+?)(?:_v(?P<version>\d+))?", text)
    if not match:
        raise UserError(f"prompt: {text!r} is not a template id like monitor_path_v1")
    version = match["version"]
    return match["name"], (int(version) if version else load_template(match["name"]).version)


__all__ = [
    "JSON_HINTS",
    "PROMPT_DIR",
    "TEMPLATE_NAMES",
    "PromptTemplate",
    "available",
    "load_template",
    "parse_template_id",
    "template_id",
]
