"""Which kitchens a learned monitor may learn from, and its labelled training and validation frames.

Three disjoint groups of the low-fluency benchmark layouts:

* **held out** (:data:`HELD_OUT`, the metrics' default ``held_out_layouts``): evaluation only;
* **validation** (:data:`VALIDATION`): calibration (thresholds, logit offsets) and model choice;
* **training**: every other low-fluency layout except the overall evaluation's kitchens
  (:data:`OVERALL_EVAL`, ``experiments/paper_overall/config.yaml``), so neither the module benchmark nor the
  closed-loop score is measured on a kitchen a monitor has seen.

Frames are generated (oracle-labelled, balanced by label type, near duplicates of the curated
evaluation frames rejected by the generator) with ``split=(1, 0, 0)`` over one group's layouts.
"""

from __future__ import annotations

from functools import lru_cache

from overcooked_pz.adaptation.evaluate.config import HELD_OUT_LAYOUTS
from overcooked_pz.adaptation.frame import Situation

HELD_OUT = HELD_OUT_LAYOUTS
VALIDATION = ("monta_20", "monta_26")
OVERALL_EVAL = ("monta_07", "monta_19", "monta_27")
SPLITS = ("train", "val")


@lru_cache(maxsize=1)
def train_layouts() -> tuple[str, ...]:
    """Low-fluency layouts outside the held-out, validation and overall-evaluation groups."""
    from overcooked_pz.adaptation.sets.generate import low_fluency_layouts

    banned = {*HELD_OUT, *VALIDATION, *OVERALL_EVAL}
    return tuple(n for n in low_fluency_layouts() if n not in banned)


def split_layouts(split: str) -> tuple[str, ...]:
    if split == "train":
        return train_layouts()
    if split == "val":
        return VALIDATION
    if split == "test":
        return HELD_OUT
    from overcooked_pz.errors import UserError

    raise UserError(f"split: expected train, val or test, got {split!r}")


@lru_cache(maxsize=8)
def labelled_situations(split: str, n: int, seed: int = 0) -> tuple[tuple[str, Situation], ...]:
    """``n`` balanced generated frames on one group's layouts, as (id, situation); cached per process."""
    from overcooked_pz.adaptation.frame import frame_from_dict
    from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate
    from overcooked_pz.progress import ambient_stream

    config = GenerateConfig(n=n, seed=seed, split=(1.0, 0.0, 0.0), layouts=split_layouts(split))
    data = generate(config, ambient_stream()).frames["train"]  # counted on a command's stream
    return tuple((f"{split}:{d['id']}", frame_from_dict(d, d["id"]).situation) for d in data)


__all__ = ["HELD_OUT", "OVERALL_EVAL", "VALIDATION", "labelled_situations", "split_layouts", "train_layouts"]
