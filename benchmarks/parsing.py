"""Time the model-output parsers on long hostile outputs: linear in the input up to the cap.

Usage: ``python -m benchmarks parsing``. Each row is the best of 3 runs of every parser on one
input; ``per kB`` should stay flat as the size grows (it did not: the old bare-key regex took
seconds on a key followed by a long run of spaces: 0.4 s at 20 kB, growing with the square). The old regex is timed beside the new one-pass repair in the same run.
"""

from __future__ import annotations

import argparse
import re
from collections.abc import Callable

from benchmarks.fluency import time_one
from monta.parsing import MAX_OUTPUT_CHARS, _repair_json, extract_json, parse_choice, parse_subtask_answer
from overcooked_pz.tasks import Subtask

OPTIONS = (Subtask("pickup_onion", (0, 1)), Subtask("deliver_soup", (4, 3)))


def _old_bare_keys(blob: str) -> str:
    """The bare-key regex ``_repair_json`` used before (quadratic on ``{a`` and many spaces)."""
    return re.sub(r"([{,]\s*)([A-Za-z_][\w ]*?)\s*:", r'\1"\2":', blob)


def all_parsers(text: str) -> None:
    extract_json(text)
    parse_choice(text, 3)
    parse_subtask_answer(text, OPTIONS, OPTIONS)


def main(argv: list[str] | None = None) -> int:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args(argv)
    print(f"cap: parsers read the first {MAX_OUTPUT_CHARS} characters")
    print(
        f"{'input':<14} {'kB':>5}  {'parsers ms':>10}  {'per kB':>7}  {'repair ms':>9}  {'old regex ms':>12}  {'ratio':>6}"
    )
    inputs: dict[str, Callable[[int], str]] = {
        "{a + spaces": lambda n: "{a" + " " * (n - 2),
        "{aaaa": lambda n: ("{aaaa" * n)[:n],
        "{a,": lambda n: ("{a," * n)[:n],
        "nested": lambda n: ("{[" * n)[:n],
    }
    for kind, make in inputs.items():
        for size in (1_000, 4_000, 16_000):
            text = make(size)
            parsers = time_one(all_parsers, text, 3)
            new = time_one(_repair_json, text, 3)
            old = time_one(_old_bare_keys, text, 1)
            print(
                f"{kind:<14} {size / 1e3:>5.0f}  {1e3 * parsers:>10.2f}  {1e3 * parsers / (size / 1e3):>7.3f}"
                f"  {1e3 * new:>9.2f}  {1e3 * old:>12.1f}  {old / new:>5.2f}x"
            )
    text = "{a" + " " * 200_000
    print(f"200 kB of '{{a' and spaces: all parsers {1e3 * time_one(all_parsers, text, 3):.1f} ms (capped)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
