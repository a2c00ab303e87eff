"""Chance levels of the free-text protocol: a uniformly random well-formed answer, on held-out frames.

For each frame on an ``evaluate-modules`` config's held-out layouts (kitchens generated at evaluation
time included, drawn as ``evaluate-modules`` draws them) and each human-game frame, per set, the share of the well-formed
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

from monta.training.adapter_data import free_text_chance  # noqa: E402
from overcooked_pz.adaptation.evaluate.config import load_eval_sets  # noqa: E402
from overcooked_pz.adaptation.labels import oracle  # noqa: E402


def main(config: str = "configs/modules_free_tuned.yaml") -> None:
    drawn = load_eval_sets(config, progress=sys.stderr)
    held = set(drawn.held_out_layouts)
    for fs in drawn.sets:
        frames = [f for f in fs.frames if f.layout_name in held or fs.kind == "human"]
        print(f"{fs.name}: {len(frames)} held-out frames of {config}", flush=True)
        labels = [oracle.label(f.situation, with_cbs=False) for f in frames]
        for task in ("subtask_adapter", "path_adapter"):
            kind = task.removesuffix("_adapter")
            rates = [
                free_text_chance(task, f.situation, lab)
                for f, lab in zip(frames, labels)
                if lab.conflict == kind and lab.resolvable
            ]
            mean = sum(rates) / len(rates) if rates else float("nan")
            print(f"  {task}: free-text chance {100 * mean:.1f}% over n={len(rates)} frames", flush=True)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("config", nargs="?", default="configs/modules_free_tuned.yaml", help="evaluate-modules config")
    main(parser.parse_args().config)
