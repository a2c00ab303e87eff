"""Fresh kitchens: a sweep's layouts generated at evaluation time, none a twin of a learned one.

A sweep's ``layouts`` may ask for kitchens drawn when the config is loaded, from seeds no module
has seen::

    layouts:
      generate:
        - {seed: 2026, count: 8, fluency: "0.2:0.4", size: [9, 7], prefix: fresh_low}
        - {seed: 2027, count: 4, fluency: "0.5:0.7", size: [8, 6], prefix: fresh_high}
      names: [cramped_room]             # optional: shipped kitchens beside them

Each group is one call of the project's generator (:func:`overcooked_pz.generator.generate_layouts`,
the same as ``overcooked-pz layouts generate --seed S --n COUNT``), so equal seeds give equal
kitchens. Before anything runs, every generated kitchen is compared, up to mirroring (the held-out
guard's twin rule, :func:`overcooked_pz.harness.heldout.kitchen_key`), with every layout any learned
module of the sweep was built from (the provenance :func:`~overcooked_pz.harness.heldout.learned_layouts`
reads), with every shipped kitchen and with the other generated ones; a twin is refused in one line.
The kitchens are then written as YAML beside the results (``kitchens/NAME.yaml`` next to
``results.jsonl``), and the episodes name those files, so a record can be re-read and replayed
later; a file already there that holds another kitchen is refused, never overwritten (records
were played on it).
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

from pydantic import BeforeValidator

from overcooked_pz.analysis import teaming_fluency
from overcooked_pz.errors import UserError
from overcooked_pz.generator import DEFAULT_ORDERS, MAX_SIDE, generate_layouts, layout_yaml
from overcooked_pz.harness.heldout import HeldOutError, kitchen_key, learned_layouts
from overcooked_pz.layout import Layout, LayoutError, load_layout, shipped_layout_paths
from overcooked_pz.plugins import effective_params
from overcooked_pz.tables import markdown_table
from overcooked_pz.validation import Bool, Int, Name, Schema, Str, parse_fluency_range, refuse, shown, validate

logger = logging.getLogger(__name__)

MAX_KITCHENS = 1_000
KITCHENS_WHY = "kitchens per group; more would not finish generating, let alone playing"
MAX_TRIES = 1_000_000
TRIES_WHY = "candidates per group; each costs a fluency analysis"
KITCHEN_FOLDER = "kitchens"
"""Where the generated kitchens go, beside the results file."""

Side = Annotated[int, Int(4, MAX_SIDE, "larger grids make the generator slow")]


def _size_shape(value: Any) -> Any:
    """``"9x7"`` or ``[9, 7]``."""
    if isinstance(value, str):
        parts = value.lower().split("x")
        if len(parts) != 2 or not all(p.strip().isdigit() for p in parts):
            refuse(f"expected [WIDTH, HEIGHT] or 'WxH' (e.g. 9x7), got {shown(value)}")
        return [int(p) for p in parts]
    return value


class GenerateSchema(Schema):
    """One group of fresh kitchens: a generator seed, how many, their fluency band and size."""

    seed: Annotated[int, Int(0)]
    count: Annotated[int, Int(1, MAX_KITCHENS, KITCHENS_WHY)]
    fluency: Any = "0:1"
    """``"LO:HI"`` or ``[LO, HI]``, fractions (as ``layouts generate --fluency``)."""
    size: Annotated[tuple[Side, Side], BeforeValidator(_size_shape)] = (9, 7)
    prefix: Name = "fresh"
    orders: list[list[Str]] | None = None
    every_solo: Bool = False
    max_tries: Annotated[int, Int(1, MAX_TRIES, TRIES_WHY)] = 20_000


def _groups_shape(value: Any) -> Any:
    return [value] if isinstance(value, Mapping) else value


GenerateGroups = Annotated[list[GenerateSchema], BeforeValidator(_groups_shape)]


@dataclass(frozen=True)
class GeneratedKitchen:
    """One kitchen drawn for a sweep: where it was written and what drew it."""

    name: str
    path: str
    group: int
    seed: int
    fluency: float


def with_kitchen_seeds(data: Any, seeds: Sequence[int], where: str = "--kitchen-seeds") -> Any:
    """A sweep document with its generate groups' seeds replaced, one seed per group in order,
    and its output moved to ``.../kitchen_seeds_S1_S2/results.jsonl`` under the config's own
    folder, so kitchens drawn from other seeds never meet the files of the config's own."""
    layouts = data.get("layouts") if isinstance(data, Mapping) else None
    groups = layouts.get("generate") if isinstance(layouts, Mapping) else None
    groups = [groups] if isinstance(groups, Mapping) else groups
    if not isinstance(groups, list) or not groups:
        raise UserError(f"{where}: the config generates no kitchens (layouts: {{generate: [...]}})")
    if len(seeds) != len(groups):
        raise UserError(f"{where}: expected {len(groups)} seed(s), one per layouts.generate group, got {len(seeds)}")
    if any(s < 0 for s in seeds):
        raise UserError(f"{where}: seeds are integers >= 0, got {list(seeds)}")
    new_groups = [{**g, "seed": s} if isinstance(g, Mapping) else g for g, s in zip(groups, seeds)]
    output = Path(str(data.get("output") or f"runs/{data.get('name') or 'sweep'}/results.jsonl"))
    moved = output.parent / ("kitchen_seeds_" + "_".join(str(s) for s in seeds)) / output.name
    return {**data, "layouts": {**layouts, "generate": new_groups}, "output": str(moved)}


def kitchen_folder(output: str | Path) -> Path:
    """``runs/NAME/results.jsonl`` -> ``runs/NAME/kitchens``."""
    return Path(output).parent / KITCHEN_FOLDER


def _forbidden(teams: Sequence[Any]) -> dict[frozenset[tuple[str, ...]], str]:
    """Twin key -> why a generated kitchen with it is not fresh: a learned module's training or
    validation kitchen, or a shipped one (learned modules' own keys win)."""
    modules = [
        (f"teams[{i}].partners[{k}].params", f" (team {team.name!r})", effective_params(partner.name, partner.params))
        for i, team in enumerate(teams)
        for k, partner in enumerate(team.partners)
    ]
    return forbidden_kitchens(modules)


def forbidden_kitchens(modules: Sequence[tuple[str, str, Mapping[str, Any]]]) -> dict[frozenset[tuple[str, ...]], str]:
    """Twin key -> why a kitchen with it is not fresh, for ``(where, whose, params)`` of every
    module that may have learned something (a sweep's partners, an evaluation's models): the
    kitchens their provenance names, then every shipped kitchen."""
    out: dict[frozenset[tuple[str, ...]], str] = {}
    for where, whose, params in modules:
        for at, names in learned_layouts(params, where):
            for name in names:
                try:
                    key = kitchen_key(load_layout(name).terrain)
                except UserError:  # gone since it was learned: nothing to compare with
                    continue
                out.setdefault(key, f"the kitchen {name} that {at}{whose} learned from")
    for name, path in shipped_layout_paths().items():
        try:
            key = kitchen_key(load_layout(path).terrain)
        except LayoutError:
            continue
        out.setdefault(key, f"the shipped kitchen {name}")
    return out


def _draw(group: GenerateSchema, where: str) -> list[Layout]:
    band = parse_fluency_range(group.fluency, f"{where}.fluency")
    try:
        layouts = generate_layouts(
            group.count,
            size=tuple(group.size),
            fluency=band,
            seed=group.seed,
            orders=group.orders or DEFAULT_ORDERS,
            max_tries=group.max_tries,
            name_prefix=group.prefix,
            every_solo=group.every_solo,
        )
    except ValueError as exc:  # e.g. an order the recipe book refuses
        raise UserError(f"{where}: {exc}") from None
    if len(layouts) < group.count:
        raise UserError(
            f"{where}: seed {group.seed} gave {len(layouts)} of {group.count} kitchens with fluency "
            f"{band[0]:g}:{band[1]:g} in {group.max_tries} candidates; widen fluency, change size or raise max_tries"
        )
    return layouts


def generate_kitchens(
    data: Any, output: str | Path, teams: Sequence[Any], where: str = "layouts.generate"
) -> tuple[GeneratedKitchen, ...]:
    """Draw every group, refuse twins (one line), write the kitchens beside ``output``."""
    return draw_kitchens(data, kitchen_folder(output), _forbidden(teams), where)


def draw_kitchens(
    data: Any, folder: str | Path, forbidden: Mapping[frozenset[tuple[str, ...]], str], where: str
) -> tuple[GeneratedKitchen, ...]:
    """Draw every group of ``data``, refuse a twin of a ``forbidden`` kitchen or of another drawn
    one (one line), write the kitchens into ``folder``."""
    groups = validate(GenerateGroups, data, at=where)
    if not groups:
        raise UserError(f"{where}: expected at least one group {{seed, count, fluency, size, prefix}}")
    prefixes = [g.prefix for g in groups]
    for i, prefix in enumerate(prefixes):
        if prefixes.index(prefix) != i:
            raise UserError(f"{where}[{i}].prefix: {prefix!r} is also {where}[{prefixes.index(prefix)}]'s")
    seen: dict[frozenset[tuple[str, ...]], str] = {}
    drawn: list[tuple[Layout, int, int]] = []
    for i, group in enumerate(groups):
        at = f"{where}[{i}]"
        for layout in _draw(group, at):
            key = kitchen_key(layout.terrain)
            if key in forbidden:
                raise HeldOutError(
                    f"{at}: {layout.name} (seed {group.seed}) is {forbidden[key]} (up to mirroring), so it is "
                    "not fresh; pick another seed"
                )
            if key in seen:
                raise UserError(f"{at}: {layout.name} (seed {group.seed}) is the same kitchen as {seen[key]}; pick another seed")
            seen[key] = layout.name
            drawn.append((layout, i, group.seed))
    return tuple(_write(layout, Path(folder), group, seed) for layout, group, seed in drawn)


def _write(layout: Layout, folder: Path, group: int, seed: int) -> GeneratedKitchen:
    """The kitchen's YAML file (left as it is when it already holds this kitchen)."""
    path = folder / f"{layout.name}.yaml"
    text = layout_yaml(layout)
    try:
        if path.is_file():
            data = text.encode("utf-8")  # a file of another size differs: it is never read whole
            if path.stat().st_size != len(data) or path.read_bytes() != data:
                raise UserError(
                    f"{path}: holds another kitchen than seed {seed} draws now; earlier records were played on it, "
                    "so move it (or the whole folder) away, or give the sweep another output"
                )
        else:
            folder.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise UserError(f"{path}: cannot write the generated kitchen: {exc.strerror or exc}") from None
    logger.info("fresh kitchen %s (seed %d) -> %s", layout.name, seed, path)
    return GeneratedKitchen(layout.name, str(path), group, seed, round(float(teaming_fluency(layout).fluency), 4))


def kitchens_table(kitchens: Sequence[GeneratedKitchen]) -> str:
    """The generated kitchens as a Markdown section: what drew each and what it is."""
    rows = []
    for k in kitchens:
        layout = load_layout(k.path)
        report = teaming_fluency(layout)
        size = f"{layout.width}x{layout.height}"
        rows.append([k.name, k.seed, size, report.num_free, report.num_collision, f"{k.fluency:.2f}", k.path])
    header = ["kitchen", "generator seed", "size", "free cells", "collision points", "fluency", "file"]
    caption = (
        f"{len(kitchens)} kitchen(s) generated for this sweep (overcooked_pz.generator); none is a twin "
        "(identical up to mirroring) of a shipped kitchen or of any kitchen a learned module of the sweep was built from."
    )
    return f"{caption}\n\n{markdown_table(header, rows, [False, True, False, True, True, True, False])}"


__all__ = [
    "KITCHEN_FOLDER",
    "GenerateGroups",
    "GenerateSchema",
    "GeneratedKitchen",
    "draw_kitchens",
    "forbidden_kitchens",
    "generate_kitchens",
    "kitchen_folder",
    "kitchens_table",
    "with_kitchen_seeds",
]
