"""The project's benchmarks, one module each, run through one runner: ``python -m benchmarks``.

Every benchmark times something against a baseline measured in the same run on the same machine
(the reference implementation, the simpler path, the single-kitchen step) and prints the ratio, so
its figures mean something on a shared or slower machine. Wall-clock budgets live here, not in the
test suite: a test asserts behaviour, a benchmark measures speed.
"""

from __future__ import annotations

import ast
from pathlib import Path

HERE = Path(__file__).resolve().parent


def benchmark_names() -> list[str]:
    """Every benchmark module of this folder (the runner and private modules left out)."""
    return sorted(p.stem for p in HERE.glob("*.py") if not p.stem.startswith("_"))


def summary(name: str) -> str:
    """A benchmark's docstring's first paragraph, shortened, read without importing the module
    (some need extras)."""
    doc = ast.get_docstring(ast.parse((HERE / f"{name}.py").read_text(encoding="utf-8"))) or ""
    first = " ".join(doc.split("\n\n")[0].split())
    return first if len(first) <= 100 else first[:97].rsplit(" ", 1)[0] + " ..."
