"""The ``scenarios harvest`` config: a sweep-like YAML (teams, layouts, seeds, horizon, read by
:func:`overcooked_pz.harness.config.parse_config`) plus a ``harvest:`` section, and the labellers
a harvest can use (``harvest.labeller``: the one switch between labelling rules)."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.errors import UserError
from overcooked_pz.yaml_io import read_yaml

HARVEST_FIELDS = (
    "out",
    "deadlock_ticks",
    "tolerance",
    "split",
    "split_seed",
    "test_layouts",
    "robot",
    "labeller",
    "max_per_type",
    "calm_every",
)

Labeller = Callable[[Situation], "Mapping[str, Any] | None"]
"""A moment's label as the frame's ``expected`` summary (with ``type``), or None to drop it."""


def oracle_labeller(situation: Situation) -> Mapping[str, Any] | None:
    """The planning oracle's label of the moment (None when it cannot resolve it)."""
    label = oracle.label(situation, with_cbs=False)
    return label.summary() if label.resolvable else None


def counterfactual_labeller(situation: Situation) -> Mapping[str, Any] | None:
    """The planner's label where simulating the candidate adaptations agrees with it, else the
    simulation's (:func:`overcooked_pz.adaptation.labels.counterfactual.compare_with_planner`)."""
    from overcooked_pz.adaptation.labels.counterfactual import compare_with_planner

    return compare_with_planner(situation).to_dict()


LABELLERS: dict[str, Labeller] = {"oracle": oracle_labeller, "counterfactual": counterfactual_labeller}
"""Labellers by config name (``harvest.labeller``): the one switch between labelling rules."""


def _check_labeller(name: str) -> None:
    if name == "counterfactual":
        try:
            from overcooked_pz.adaptation.labels.counterfactual import compare_with_planner  # noqa: F401
        except ImportError:
            raise HarvestError(
                "harvest.labeller: 'counterfactual' needs overcooked_pz.adaptation.labels.counterfactual, not in this checkout"
            ) from None


class HarvestError(UserError):
    """A bad harvest config: the message names the file and field."""


# ----------------------------------------------------------------------------- config
@dataclass(frozen=True)
class HarvestSettings:
    out: str = "runs/harvest"
    deadlock_ticks: int = 8
    tolerance: int = 1
    split: tuple[float, float, float] = (0.6, 0.2, 0.2)
    split_seed: int = 0
    test_layouts: tuple[str, ...] = ()
    """Layouts whose frames always go to test (e.g. a sweep's evaluation kitchens, so nothing
    learned from the train split ever saw them); the rest are split by ``split``."""
    robot: int = 0
    labeller: str = "oracle"
    calm_every: int | None = None
    """Also keep a calm moment (no conflict, no deadlock) every this many ticks: the negatives a
    monitor learning from live frames needs; None: conflicts and deadlocks only."""
    max_per_type: int | None = None
    """Per split, keep at most this many frames of each label type, taken round-robin over the
    split's layouts (in game order within a layout): a set balanced over types and kitchens."""


@dataclass(frozen=True)
class HarvestConfig:
    sweep: Any
    """The :class:`~overcooked_pz.harness.config.SweepConfig` of the games to play."""
    settings: HarvestSettings


def _int(value: Any, where: str, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        raise HarvestError(f"{where}: expected an integer >= {low}, got {value!r}")
    return value


def parse_settings(data: Any) -> HarvestSettings:
    """The ``harvest:`` section, every error naming the field."""
    if data is None:
        return HarvestSettings()
    if not isinstance(data, Mapping):
        raise HarvestError(f"harvest: expected a mapping of {', '.join(HARVEST_FIELDS)}, got {data!r}")
    for key in data:
        if key not in HARVEST_FIELDS:
            raise HarvestError(f"harvest.{key}: unknown field (known: {', '.join(HARVEST_FIELDS)})")
    out = data.get("out", HarvestSettings.out)
    if not isinstance(out, str) or not out:
        raise HarvestError(f"harvest.out: expected a folder path, got {out!r}")
    split = data.get("split", list(HarvestSettings.split))
    if (
        not isinstance(split, Sequence)
        or isinstance(split, str)
        or len(split) != 3
        or not all(isinstance(x, (int, float)) and not isinstance(x, bool) and x >= 0 for x in split)
        or sum(split) <= 0
    ):
        raise HarvestError(f"harvest.split: expected three non-negative ratios [train, val, test], got {split!r}")
    labeller = data.get("labeller", "oracle")
    if labeller not in LABELLERS:
        raise HarvestError(f"harvest.labeller: {labeller!r} is not one of {', '.join(LABELLERS)}")
    _check_labeller(labeller)
    robot = _int(data.get("robot", 0), "harvest.robot", 0)
    if robot > 1:
        raise HarvestError(f"harvest.robot: expected 0 or 1, got {robot!r}")
    cap = data.get("max_per_type")
    pinned = data.get("test_layouts") or []
    if isinstance(pinned, str) or not isinstance(pinned, Sequence) or not all(isinstance(x, str) for x in pinned):
        raise HarvestError(f"harvest.test_layouts: expected a list of layout names, got {pinned!r}")
    total = float(sum(split))
    return HarvestSettings(
        out=out,
        deadlock_ticks=_int(data.get("deadlock_ticks", HarvestSettings.deadlock_ticks), "harvest.deadlock_ticks", 2),
        tolerance=_int(data.get("tolerance", HarvestSettings.tolerance), "harvest.tolerance", 0),
        split=(split[0] / total, split[1] / total, split[2] / total),
        split_seed=_int(data.get("split_seed", 0), "harvest.split_seed", 0),
        test_layouts=tuple(pinned),
        robot=robot,
        labeller=labeller,
        max_per_type=None if cap is None else _int(cap, "harvest.max_per_type", 1),
        calm_every=None if data.get("calm_every") is None else _int(data["calm_every"], "harvest.calm_every", 1),
    )


def load_harvest_config(path: str | Path) -> HarvestConfig:
    """A sweep YAML (teams, layouts, seeds, horizon) plus a ``harvest:`` section."""
    from overcooked_pz.harness.config import parse_config

    path = Path(path)
    data = read_yaml(path)
    if not isinstance(data, Mapping):
        raise HarvestError(f"{path}: expected a mapping at the top level")
    rest = {k: v for k, v in data.items() if k != "harvest"}
    try:
        return HarvestConfig(parse_config(rest, default_name=path.stem, config_file=path), parse_settings(data.get("harvest")))
    except UserError as exc:
        raise HarvestError(f"{path}: {exc}") from None


__all__ = [
    "HARVEST_FIELDS",
    "LABELLERS",
    "HarvestConfig",
    "HarvestError",
    "HarvestSettings",
    "Labeller",
    "counterfactual_labeller",
    "load_harvest_config",
    "oracle_labeller",
    "parse_settings",
]
