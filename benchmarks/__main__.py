"""Run benchmarks: ``python -m benchmarks`` lists them, ``python -m benchmarks NAME [NAME ...]``
runs each with its defaults, ``python -m benchmarks NAME --option ...`` runs one with its own
options (``python -m benchmarks NAME --help`` lists them)."""

from __future__ import annotations

import importlib
import sys
import time
from collections.abc import Sequence

from benchmarks import benchmark_names, summary


def _listing() -> str:
    names = benchmark_names()
    width = max(len(n) for n in names)
    lines = ["benchmarks (python -m benchmarks NAME [NAME ...] | NAME --help):"]
    lines += [f"  {n:<{width}}  {summary(n)}" for n in names]
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    if not args or args[0] in ("-l", "--list"):
        print(_listing())
        return 0
    if args[0] in ("-h", "--help"):
        print(__doc__)
        print(_listing())
        return 0
    split = next((i for i, a in enumerate(args) if a.startswith("-")), len(args))
    names, options = args[:split], args[split:]
    known = benchmark_names()
    unknown = [n for n in names if n not in known]
    if unknown:
        print(f"python -m benchmarks: unknown benchmark {unknown[0]!r} (known: {', '.join(known)})", file=sys.stderr)
        return 2
    if options and len(names) != 1:
        print("python -m benchmarks: options go to one benchmark at a time (NAME --option ...)", file=sys.stderr)
        return 2
    failed = []
    for k, name in enumerate(names, 1):
        print(f"== [{k}/{len(names)}] {name}: {summary(name)}", flush=True)
        began, program = time.perf_counter(), sys.argv[0]
        sys.argv[0] = f"python -m benchmarks {name}"  # argparse's usage line names the runner
        try:
            code = importlib.import_module(f"benchmarks.{name}").main(options)
        except SystemExit as exc:  # argparse's --help and refusals
            code = exc.code
        finally:
            sys.argv[0] = program
        code = 0 if code is None else code
        print(
            f"== {name}: {'done' if code == 0 else f'exit {code}'} in {time.perf_counter() - began:.1f} s", flush=True
        )
        if code != 0:
            failed.append(name)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
