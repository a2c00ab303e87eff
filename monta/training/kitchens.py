"""Generated training kitchens for a LoRA run: many kitchens, few frames each, none an evaluation kitchen.

``data.generate.kitchens: {train: [GROUP, ...], val: [GROUP, ...]}`` draws each split's kitchens
with the project's generator (a GROUP is the sweep's ``layouts.generate`` group: ``{seed, count,
fluency, size, prefix}``, :func:`~overcooked_pz.harness.fresh.draw_kitchens`), so a run learns from
hundreds of kitchens instead of four and cannot memorise any one's cells. A kitchen that is a twin
(up to mirroring) of a shipped kitchen (every benchmark and classic kitchen, the held-out ones
included) or of another drawn one (train against val too) is refused in one line before any frame
is drawn.

What the run learned from is shipped with it: every adapter folder it writes gets the kitchens'
files (``kitchens/NAME.yaml``) and a ``provenance.json`` naming them, so the held-out guard
(:func:`~overcooked_pz.harness.fresh.forbidden_kitchens`) refuses an evaluation on any of them, or
on a twin, wherever the adapter is copied.
"""

from __future__ import annotations

import shutil
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.harness.heldout import Provenance

from .config import TrainConfigError

FOLDER = "kitchens"
"""Where the drawn kitchens go (under ``OUT/data``) and where an adapter ships them."""
SPLITS = ("train", "val")


def draw_training_kitchens(
    groups: Mapping[str, Sequence[Mapping[str, Any]]],
    folder: str | Path,
    forbidden: Mapping[frozenset[tuple[str, ...]], str] | None = None,
    where: str = "data.generate.kitchens",
) -> dict[str, list[str]]:
    """Each split's kitchen files, drawn into ``folder``; ``forbidden`` (twin key -> why; default
    every shipped kitchen) and every other drawn kitchen refused as a twin."""
    from overcooked_pz.harness.fresh import draw_kitchens, forbidden_kitchens

    if not isinstance(groups, Mapping) or set(groups) != set(SPLITS):
        got = sorted(groups) if isinstance(groups, Mapping) else groups
        raise TrainConfigError(f"{where}: expected {{train: [groups], val: [groups]}}, got {got!r}")
    flat: list[Mapping[str, Any]] = []
    owner: list[str] = []
    for split in SPLITS:
        items = groups[split]
        if isinstance(items, Mapping):
            items = [items]
        if not isinstance(items, Sequence) or isinstance(items, str) or not items:
            raise TrainConfigError(f"{where}.{split}: expected a list of {{seed, count, fluency, size, prefix}} groups")
        flat += [dict(g) for g in items]
        owner += [split] * len(items)
    refused = forbidden_kitchens([]) if forbidden is None else forbidden
    try:
        drawn = draw_kitchens(flat, folder, refused, where)
    except UserError as exc:
        raise TrainConfigError(str(exc)) from None
    out: dict[str, list[str]] = {s: [] for s in SPLITS}
    for kitchen in drawn:
        out[owner[kitchen.group]].append(kitchen.path)
    return out


def kitchen_files(folder: str | Path) -> dict[str, str]:
    """Layout name -> file of the kitchens drawn into ``folder`` (none: empty)."""
    root = Path(folder)
    return {p.stem: str(p) for p in sorted(root.glob("*.yaml"))} if root.is_dir() else {}


def ship_kitchens(target: str | Path, layouts: Mapping[str, Sequence[str]], files: Mapping[str, str]) -> Provenance:
    """Copy the generated kitchens among ``layouts`` (split -> layout names) into ``target/kitchens``
    and return the provenance that names them there (``kitchens/NAME.yaml``; shipped names as they are)."""
    out: dict[str, tuple[str, ...]] = {}
    shipped = Path(target) / FOLDER
    for split, names in layouts.items():
        listed = []
        for name in names:
            source = files.get(name)
            if source is None:
                listed.append(name)
                continue
            shipped.mkdir(parents=True, exist_ok=True)
            if not (shipped / f"{name}.yaml").is_file():
                shutil.copyfile(source, shipped / f"{name}.yaml")
            listed.append(f"{FOLDER}/{name}.yaml")
        out[split] = tuple(listed)
    return Provenance(out)


__all__ = ["FOLDER", "draw_training_kitchens", "kitchen_files", "ship_kitchens"]
