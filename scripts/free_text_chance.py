"""Chance levels of the free-text protocol: a uniformly random well-formed answer, on held-out frames.

For each frame on an ``evaluate-modules`` config's held-out layouts, the share of the well-formed
answers (:mod:`monta.prompts.free_text`: each agent's valid subtasks, or each cell it can walk to) that the
metrics module's rule accepts (right side, cost within the margin; for paths the first give-way,
before the closed loop), averaged over the frames. ``evaluate-modules`` shows the chance of the
options protocol (a random LISTED candidate); this is the free-text one, far lower.

    python scripts/free_text_chance.py [configs/modules_free_tuned.yaml]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from monta.training.adapter_data import free_text_chance, heldout_frames  # noqa: E402
from overcooked_pz.adaptation.labels import oracle  # noqa: E402


def main(config: str = "configs/modules_free_tuned.yaml") -> None:
    frames, _ = heldout_frames(config)
    print(f"{len(frames)} held-out frames of {config}", flush=True)
    for task in ("subtask_adapter", "path_adapter"):
        kind = task.removesuffix("_adapter")
        rates = []
        for frame in frames:
            label = oracle.label(frame.situation, with_cbs=False)
            if label.conflict == kind and label.resolvable:
                rates.append(free_text_chance(task, frame.situation, label))
        mean = sum(rates) / len(rates) if rates else float("nan")
        print(f"{task}: free-text chance {100 * mean:.1f}% over n={len(rates)} frames", flush=True)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("config", nargs="?", default="configs/modules_free_tuned.yaml", help="evaluate-modules config")
    main(parser.parse_args().config)
