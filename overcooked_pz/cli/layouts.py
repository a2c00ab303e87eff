"""``overcooked-pz layouts``: list shipped kitchens, measure their teaming fluency, generate new ones.

``analyze`` prints name, size, free cells, collision points and fluency, most fluent first, and
with ``--png-dir`` draws each kitchen with its collision points crossed out in red. ``generate``
writes procedural kitchens with fluency in a range as YAML files in our format.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path

from overcooked_pz.analysis import FluencyReport, benchmark_layout_names, teaming_fluency
from overcooked_pz.errors import UserError
from overcooked_pz.generator import MAX_SIDE, NEED_BOTH_KINDS, generate_layouts, layout_yaml
from overcooked_pz.harness.config import parse_fluency_range
from overcooked_pz.layout import LAYOUT_DIR, Layout, load_layout, shipped_layout_paths
from overcooked_pz.progress import Progress
from overcooked_pz.render import Annotations, render_rgb, save_png
from overcooked_pz.rules import initial_state


class LayoutsArgumentError(UserError):
    """A ``layouts`` option that cannot be parsed or is out of range."""


def parse_size(text: str) -> tuple[int, int]:
    """``WxH`` with both sides in 4..MAX_SIDE (e.g. ``9x7``)."""
    parts = text.lower().split("x")
    try:
        width, height = (int(p) for p in parts) if len(parts) == 2 else (0, 0)
    except ValueError:
        width, height = 0, 0
    if not (4 <= width <= MAX_SIDE and 4 <= height <= MAX_SIDE):
        raise LayoutsArgumentError(f"--size: expected WxH with sides 4 to {MAX_SIDE} (e.g. 9x7), got {text!r}")
    return width, height


def parse_orders(text: str) -> tuple[tuple[str, ...], ...]:
    """``onion,onion,onion;onion,tomato``: orders separated by ``;``, ingredients by ``,``."""
    orders = tuple(tuple(i.strip() for i in order.split(",")) for order in text.split(";") if order.strip())
    if not orders or any(i not in ("onion", "tomato") for order in orders for i in order):
        raise LayoutsArgumentError(f"--orders: expected e.g. 'onion,onion,onion;onion,tomato', got {text!r}")
    if any(not 1 <= len(order) <= 3 for order in orders):
        raise LayoutsArgumentError(f"--orders: each order has 1 to 3 ingredients, got {text!r}")
    return orders


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "layouts",
        help="list layouts, measure teaming fluency, generate kitchens",
        description="List shipped layouts, measure their teaming fluency (MonTA), generate new kitchens.",
    )
    sub = parser.add_subparsers(dest="layouts_command", required=True, metavar="ACTION")

    listing = sub.add_parser(
        "list",
        help="shipped layout names and where they come from",
        description="Print every shipped layout's name and its source folder (overcooked_ai, benchmark, ...).",
    )
    listing.set_defaults(func=run)

    analyze = sub.add_parser(
        "analyze",
        help="free cells, collision points and fluency per layout",
        description=(
            "Print size, free cells, collision points (CP: cells where a player standing still can leave "
            "its partner unable to finish) and teaming fluency (the share of free cells that are not "
            "collision points), most fluent first; --png-dir also draws each kitchen, collision points crossed."
        ),
    )
    analyze.add_argument("layouts", nargs="*", metavar="LAYOUT", help="names or files (default: the 22 benchmarks)")
    analyze.add_argument("--all", action="store_true", help="every shipped layout")
    analyze.add_argument("--png-dir", default=None, help="also draw each layout, collision points crossed, here")
    analyze.set_defaults(func=run)

    generate = sub.add_parser(
        "generate",
        help="procedural kitchens with fluency in a range, as YAML",
        description=(
            "Draw random kitchens of one size, keep those whose teaming fluency falls in --fluency, print "
            "their table and, with --out, write each as a YAML layout file that every command loads."
        ),
    )
    generate.add_argument("--fluency", default="0:1", help="LO:HI fraction range (default 0:1)")
    generate.add_argument("--size", default="9x7", help="grid WxH (default 9x7)")
    generate.add_argument("--n", type=int, default=10, help="how many kitchens (default 10)")
    generate.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    generate.add_argument("--orders", default="onion,onion,onion", help="orders, e.g. 'onion,onion,onion;onion,tomato'")
    generate.add_argument("--max-tries", type=int, default=20_000, help="candidates to draw at most (default 20000)")
    generate.add_argument("--prefix", default="generated", help="layout name prefix (default generated)")
    generate.add_argument("--every-solo", action="store_true", help="each player can deliver while the other idles")
    generate.add_argument(
        "--need-both",
        default=None,
        metavar="KINDS",
        help=f"kitchens no player can serve alone, of these comma-separated kinds ({','.join(NEED_BOTH_KINDS)})",
    )
    generate.add_argument("--out", default=None, help="folder for the YAML files (default: print the table only)")
    generate.set_defaults(func=run)


def source_of(path: Path) -> str:
    """The shipped sub-folder a layout file lives in (``overcooked_ai``, ``benchmark``)."""
    try:
        return path.relative_to(LAYOUT_DIR).parts[0]
    except (ValueError, IndexError):
        return str(path.parent)


def run_list(args: argparse.Namespace) -> int:
    paths = shipped_layout_paths()
    width = max(len(n) for n in paths)
    for name in sorted(paths, key=lambda n: (source_of(paths[n]), n)):
        print(f"{name:<{width}}  {source_of(paths[name])}")
    return 0


def fluency_table(rows: Sequence[tuple[Layout, FluencyReport]]) -> str:
    """Name, size, free cells, collision points and fluency, most fluent first (then by name)."""
    ordered = sorted(rows, key=lambda r: (-r[1].fluency, r[0].name))
    width = max([len("name")] + [len(layout.name) for layout, _ in ordered])
    lines = [f"{'name':<{width}}  {'size':>5}  {'free':>4}  {'CP':>3}  {'fluency':>8}"]
    for layout, report in ordered:
        size = f"{layout.width}x{layout.height}"
        lines.append(
            f"{layout.name:<{width}}  {size:>5}  {report.num_free:>4}  {report.num_collision:>3}  {report.fluency:>8.2%}"
        )
    return "\n".join(lines)


def write_png(layout: Layout, report: FluencyReport, folder: Path) -> Path:
    """The kitchen at its start, each collision point under a red cross."""
    caption = f"{layout.name}\nfluency {report.fluency:.2%} ({report.num_collision}/{report.num_free} collision points)"
    notes = Annotations(crosses=report.collision_points, caption=caption)
    frame = render_rgb(layout, initial_state(layout), annotations=notes)
    return save_png(frame, folder / f"{layout.name}.png")


def run_analyze(args: argparse.Namespace) -> int:
    names: list[str] = list(args.layouts)
    if args.all:
        names += [n for n in sorted(shipped_layout_paths()) if n not in names]
    if not names:
        names = benchmark_layout_names()
    rows = [(layout, teaming_fluency(layout)) for layout in (load_layout(n) for n in names)]
    print(fluency_table(rows))
    if args.png_dir is not None:
        folder = Path(args.png_dir)
        for layout, report in rows:
            write_png(layout, report, folder)
        print(f"wrote {len(rows)} PNG file(s) to {folder}")
    return 0


def parse_need_both(text: str | None) -> tuple[str, ...]:
    """``--need-both KINDS``: comma-separated kinds of :data:`NEED_BOTH_KINDS` (``all``: every kind)."""
    if text is None:
        return ()
    kinds = NEED_BOTH_KINDS if text.strip() == "all" else tuple(k.strip() for k in text.split(",") if k.strip())
    bad = [k for k in kinds if k not in NEED_BOTH_KINDS]
    if bad or not kinds:
        raise LayoutsArgumentError(
            f"--need-both: unknown kind {bad[0] if bad else text!r}; use {','.join(NEED_BOTH_KINDS)} or all"
        )
    return kinds


def run_generate(args: argparse.Namespace) -> int:
    fluency = parse_fluency_range(args.fluency, "--fluency", LayoutsArgumentError)
    size = parse_size(args.size)
    orders = parse_orders(args.orders)
    if args.n < 1 or args.max_tries < 1:
        raise LayoutsArgumentError(f"--n and --max-tries: must be at least 1, got {args.n} and {args.max_tries}")
    need_both = parse_need_both(args.need_both)
    if need_both and (size[0] < 7 or size[1] < 5):
        raise LayoutsArgumentError(f"--size: --need-both kitchens need at least 7x5, got {args.size}")
    bar = Progress.on_stderr(args.n, unit="layouts")
    try:
        layouts = generate_layouts(
            args.n,
            size=size,
            fluency=fluency,
            seed=args.seed,
            orders=orders,
            max_tries=args.max_tries,
            name_prefix=args.prefix,
            every_solo=args.every_solo,
            progress=bar,
            need_both=need_both,
        )
    finally:
        bar.close()
    if layouts:
        print(fluency_table([(layout, teaming_fluency(layout)) for layout in layouts]))
    print(f"generated {len(layouts)} of {args.n} layout(s) with fluency {fluency[0]:.0%}..{fluency[1]:.0%}")
    if args.out is not None:
        folder = Path(args.out)
        try:
            folder.mkdir(parents=True, exist_ok=True)
            for layout in layouts:
                (folder / f"{layout.name}.yaml").write_text(layout_yaml(layout), encoding="utf-8")
        except OSError as exc:
            raise LayoutsArgumentError(f"--out: cannot write to {folder}: {exc.strerror}") from None
        print(f"wrote {len(layouts)} YAML file(s) to {folder}")
    return 0 if layouts else 1


def run(args: argparse.Namespace) -> int:
    """Dispatch on the action (``list``, ``analyze``, ``generate``)."""
    actions = {"list": run_list, "analyze": run_analyze, "generate": run_generate}
    return actions[args.layouts_command](args)
