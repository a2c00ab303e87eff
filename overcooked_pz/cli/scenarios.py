"""``overcooked-pz scenarios``: the fine-grained benchmark's frames.

``generate`` writes a balanced, layout-split set; ``show`` draws a frame like the paper's figure;
``label`` prints the oracle's label; ``list`` tabulates a folder of frames; ``harvest`` keeps the
conflict and deadlock moments of played games (:mod:`overcooked_pz.adaptation.sets.harvest`);
``curate`` rebuilds the curated sets (:mod:`overcooked_pz.adaptation.sets.curated`).
"""

from __future__ import annotations

import argparse
import glob
import json
import sys

from overcooked_pz.adaptation.frame import Frame, load_frames
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.errors import UserError


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "scenarios",
        help="generate, draw, label and list benchmark frames",
        description="Frames of the MonTA fine-grained benchmark: generate sets, draw, label and list frames.",
    )
    sub = parser.add_subparsers(dest="action", required=True, metavar="ACTION")

    gen = sub.add_parser(
        "generate",
        help="write a balanced set split by layout",
        description=(
            "Sample frames on the low-fluency benchmark layouts, label them with the oracle, keep them so "
            "that every label type is equally represented, and write DIR/{train,val,test} and DIR/manifest.json."
        ),
    )
    gen.add_argument("--n", type=int, default=2000, help="frames in all (default 2000)")
    gen.add_argument("--seed", type=int, default=0, help="seed (default 0)")
    gen.add_argument("--out", required=True, help="output folder")
    gen.add_argument(
        "--split", default="0.7:0.15:0.15", help="train:val:test ratios, split by layout (default 0.7:0.15:0.15)"
    )
    gen.add_argument(
        "--layouts",
        nargs="*",
        default=None,
        help="layout names or files, patterns like 'my_layouts/*.yaml' allowed (default: benchmark layouts with "
        "fluency < 50%%); frames on your own files embed the layout",
    )
    gen.add_argument(
        "--jobs", type=int, default=1, help="processes labelling candidates (default 1; output does not depend on it)"
    )
    gen.set_defaults(func=_generate)

    show = sub.add_parser(
        "show",
        help="draw a frame as a PNG",
        description=(
            "Draw a frame: both agents, their goal cells (G) in their colours, their greedy paths as arrows "
            "and the oracle's instruction as the caption."
        ),
    )
    show.add_argument("frame", metavar="FRAME", help="a frame file (or a file/folder with --id)")
    show.add_argument("--id", default=None, help="which frame of a multi-frame file or folder")
    show.add_argument("--out", default="frame.png", help="PNG to write (default frame.png)")
    show.add_argument("--tile", type=int, default=60, help="pixels per cell (default 60)")
    show.set_defaults(func=_show)

    lab = sub.add_parser("label", help="print a frame's oracle label as JSON")
    lab.add_argument("frame", metavar="FRAME", help="a frame file (or a file/folder with --id)")
    lab.add_argument("--id", default=None, help="which frame of a multi-frame file or folder")
    lab.add_argument("--alternatives", type=int, default=5, help="alternatives to print (default 5; -1 all)")
    lab.set_defaults(func=_label)

    har = sub.add_parser(
        "harvest",
        help="play games and keep their conflict and deadlock moments as labelled frames",
        description=(
            "Play a sweep-like CONFIG (teams, layouts, seeds, horizon) plus a harvest: section, keep the "
            "ticks where a conflict or a deadlock arises, label them (oracle), drop exact, mirror and near "
            "duplicates, split by layout and write OUT/{train,val,test} and OUT/manifest.json."
        ),
    )
    har.add_argument("config", metavar="CONFIG", help="harvest YAML (e.g. configs/harvest_live.yaml)")
    har.add_argument("--out", default=None, help="output folder (default: the config's harvest.out)")
    har.add_argument("--quiet", action="store_true", help="no progress bar")
    har.add_argument(
        "--replace",
        action="store_true",
        help="delete OUT's old frame set (OUT/{train,val,test}/*.json, manifest.json) once the new one is "
        "harvested, so no stale frame stays (rebuild a committed set: "
        "overcooked-pz scenarios harvest configs/harvest_live.yaml --replace)",
    )
    har.set_defaults(func=_harvest)

    cur = sub.add_parser(
        "curate",
        help="rebuild the curated path and subtask frame sets (scenarios/path_adaptation, subtask_adaptation)",
        description=(
            "Search the seeded draws of the frame sampler for the curated sets' frames (the paper's mix of "
            "other-adapt, self-adapt and both-ok conflicts) and write ROOT/path_adaptation and "
            "ROOT/subtask_adaptation; or, with --relabel, rewrite every frame's expected label from the oracle."
        ),
    )
    cur.add_argument("--root", default="scenarios", help="where path_adaptation/ and subtask_adaptation/ go")
    cur.add_argument("--only", nargs="+", default=(), metavar="ID", help="frame ids to rebuild, e.g. path_00 (default: all)")
    cur.add_argument("--relabel", action="store_true", help="only rewrite every frame's expected label from the oracle")
    cur.set_defaults(func=_curate)

    lst = sub.add_parser("list", help="table of the frames in a folder or file")
    lst.add_argument("path", metavar="DIR", help="a frame folder or file")
    lst.add_argument("--oracle", action="store_true", help="recompute each label (default: the stored expected type)")
    lst.set_defaults(func=_list)


def _pick(path: str, frame_id: str | None) -> Frame:
    frames = load_frames(path)
    if frame_id is None:
        if len(frames) != 1:
            raise UserError(f"{path}: holds {len(frames)} frames; choose one with --id")
        return frames[0]
    for frame in frames:
        if frame.id == frame_id:
            return frame
    raise UserError(f"{path}: no frame with id {frame_id!r} (ids: {', '.join(f.id for f in frames[:10])}...)")


def _generate(args: argparse.Namespace) -> int:
    from overcooked_pz.adaptation.sets.generate import GenerateConfig, GenerateError, generate, parse_split, write_set

    if args.n < 1 or args.jobs < 1:
        raise GenerateError("--n and --jobs must be positive")
    config = GenerateConfig(args.n, args.seed, parse_split(args.split), _expand(args.layouts or ()), args.jobs)
    result = generate(config, progress=sys.stderr)
    root = write_set(result, args.out)
    m = result.manifest
    print(
        f"wrote {sum(m['totals'].values())} frames to {root} in {m['seconds']}s: "
        + ", ".join(f"{s} {n}" for s, n in m["totals"].items())
    )
    for split, counts in m["counts"].items():
        print(
            f"  {split:<5} "
            + "  ".join(f"{t}={c}" for t, c in counts.items())
            + f"  layouts: {', '.join(m['layouts'][split])}"
        )
    return 0


def _harvest(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from overcooked_pz.adaptation.sets.generate import write_set
    from overcooked_pz.adaptation.sets.harvest import harvest, load_harvest_config
    from overcooked_pz.harness.runner import episodes
    from overcooked_pz.progress import Progress

    config = load_harvest_config(args.config)
    if args.out:
        config = replace(config, settings=replace(config.settings, out=args.out))
    total = len(episodes(config.sweep))
    progress = None if args.quiet else Progress.on_stderr(total, unit="games")
    try:
        result = harvest(config, progress=progress)
    finally:
        if progress is not None:
            progress.close()
    if args.replace:
        _remove_set(config.settings.out)
    root = write_set(result, config.settings.out)
    m = result.manifest
    print(
        f"wrote {sum(m['totals'].values())} live frames to {root} from {total} games: "
        + ", ".join(f"{s} {n}" for s, n in m["totals"].items())
        + f"; moments {m['moments']}, duplicates dropped {m['duplicates']}, unlabelled {m['unlabelled']}"
    )
    for split, counts in m["counts"].items():
        print(f"  {split:<5} " + "  ".join(f"{t}={c}" for t, c in counts.items() if c) + f"  layouts: {', '.join(m['layouts'][split])}")
    return 0


def _remove_set(out: str) -> None:
    """The files a frame set consists of, and nothing else a user keeps in that folder."""
    from pathlib import Path

    root = Path(out)
    for path in [*(p for split in ("train", "val", "test") for p in (root / split).glob("*.json")), root / "manifest.json"]:
        path.unlink(missing_ok=True)


def _curate(args: argparse.Namespace) -> int:
    from pathlib import Path

    from overcooked_pz.adaptation.sets.curated import build, relabel

    root = Path(args.root)
    if args.relabel and args.only:
        raise UserError("--relabel rewrites every frame's label; leave out --only")
    lines = relabel(root) if args.relabel else build(root, frozenset(args.only))
    written = 0
    for line in lines:  # each line as its frame is written: a full rebuild takes minutes
        print(line, flush=True)
        written += 1
    if args.relabel:
        print(f"relabelled every frame under {root}: {written} changed type")
    else:
        print(f"wrote {written} frame(s) under {root}")
    return 0


def _expand(patterns: list[str] | tuple[str, ...]) -> tuple[str, ...]:
    """Layout names and files, with ``my_layouts/*.yaml`` patterns expanded here (no shell needed)."""
    out: list[str] = []
    for pattern in patterns:
        if any(c in pattern for c in "*?["):
            found = sorted(glob.glob(pattern))
            if not found:
                raise UserError(f"--layouts: no layout file matches {pattern!r}")
            out += found
        else:
            out.append(pattern)
    return tuple(out)


def _show(args: argparse.Namespace) -> int:
    from overcooked_pz.adaptation.draw import draw_situation
    from overcooked_pz.render import save_png

    if not 8 <= args.tile <= 400:
        raise UserError(f"--tile: {args.tile} is out of range (8 to 400 pixels)")
    frame = _pick(args.frame, args.id)
    image = draw_situation(frame.situation, tile=args.tile)
    path = save_png(image, args.out)
    print(f"wrote {path} ({image.shape[1]}x{image.shape[0]} pixels, frame {frame.id}, {frame.description})")
    return 0


def _label(args: argparse.Namespace) -> int:
    frame = _pick(args.frame, args.id)
    data = oracle.label(frame.situation).to_dict()
    if args.alternatives >= 0:
        data["alternatives"] = data["alternatives"][: args.alternatives]
    print(json.dumps({"id": frame.id, "layout": frame.layout_name, "description": frame.description, **data}, indent=1))
    return 0


def _list(args: argparse.Namespace) -> int:
    frames = load_frames(args.path)
    rows = []
    for f in frames:
        kind = oracle.label(f.situation, with_cbs=False).type if args.oracle else (f.expected or {}).get("type", "?")
        rows.append((f.id, f.layout_name, f.description, kind))
    widths = [max(len(h), *(len(r[k]) for r in rows)) for k, h in enumerate(("id", "layout", "description", "type"))]
    print("  ".join(h.ljust(w) for h, w in zip(("id", "layout", "description", "type"), widths)))
    for row in rows:
        print("  ".join(c.ljust(w) for c, w in zip(row, widths)))
    return 0
