"""Time resolving model ids offline: a misspelled id's refusal (with its did-you-mean) against
resolving a shipped id, in the same run; no network, nothing loaded.

The refusal once had a test budget of 1 s (now here: the budget column). Each figure is the
median of ``--repeats`` calls.

    python -m benchmarks resolve [--repeats 20]
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable, Sequence

from monta.backends import BackendError, make_backend
from monta.backends.resolve import resolve_model_id

CASES = (("local", "smolm2-135m", "smollm2-135m"), ("embedding", "all-minilm-l6", "all-minilm-l6-v2"))
"""(backend kind, a typo, the shipped id it means)."""
BUDGET_MS = 1000.0


def median_ms(fn: Callable[[], object], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        began = time.perf_counter()
        fn()
        times.append(time.perf_counter() - began)
    return 1e3 * statistics.median(times)


def refuse(kind: str, typo: str) -> None:
    try:
        make_backend({"kind": kind, "model": typo}, where="monitor.backend")
    except BackendError:
        return
    raise AssertionError(f"{typo!r} was not refused")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args(argv)
    print(f"{'kind':<10} {'typo':<16} {'refusal ms':>10} {'resolve ms':>10} {'ratio':>7}  budget")
    for kind, typo, meant in CASES:
        refused = median_ms(lambda k=kind, t=typo: refuse(k, t), args.repeats)
        resolved = median_ms(lambda m=meant: resolve_model_id(m), args.repeats)
        verdict = "ok" if refused < BUDGET_MS else "OVER"
        print(
            f"{kind:<10} {typo:<16} {refused:>10.3f} {resolved:>10.3f} {refused / resolved:>6.1f}x  {BUDGET_MS:g} ms: {verdict}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
