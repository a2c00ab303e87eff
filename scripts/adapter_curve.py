"""A free-text adapter run's learning curve on held-out frames: each adapter the run kept
(``train.keep_curve``) scored on the held-out frames of an ``evaluate-modules`` config plus frames
generated now on its held-out kitchens from ``--fresh-seed`` (``monta.training.curve``).

Writes RUN/heldout_curve.json, a markdown table on stdout and (``--png``) the curve as a figure.
Each point is cached beside its adapter, so a rerun after a kill resumes.

    python scripts/adapter_curve.py runs/path_adapter_free_long_cpu --n-fresh 600 --points 5 \
        --png docs/results/img/path_adapter_curve.png
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import asdict
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from overcooked_pz.adaptation.frame import Situation
    from overcooked_pz.adaptation.interfaces import PathProposal

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from monta.monitors.adapter_format import read_metadata  # noqa: E402
from monta.training.adapter_data import heldout_frames  # noqa: E402
from monta.training.curve import CurvePoint, done_steps, kept_adapters, measure_curve, task_frames  # noqa: E402
from overcooked_pz.errors import UserError  # noqa: E402


def fresh_frames(config: str, n: int, seed: int, keep: Path) -> list:
    """``n`` frames generated on the config's held-out kitchens from ``seed``, none a near duplicate
    of its frames; written to ``keep`` once and read back from there on a rerun."""
    from overcooked_pz.adaptation.evaluate.config import EvalConfigError, EvalSchema
    from overcooked_pz.adaptation.frame import load_frames
    from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate, write_set
    from overcooked_pz.validation import validate
    from overcooked_pz.yaml_io import read_yaml_mapping

    if not (keep / "train").is_dir():
        raw = validate(EvalSchema, read_yaml_mapping(Path(config), EvalConfigError, "sets"), error=EvalConfigError)
        _, exclude = heldout_frames(config)
        layouts = tuple(raw.held_out_layouts)
        made = generate(
            GenerateConfig(n=n, seed=seed, split=(1.0, 0.0, 0.0), layouts=layouts, exclude=exclude),
            progress=sys.stderr,
        )
        write_set(made, keep)
    return load_frames(keep / "train")


def trivial_rows(task: str, frames: list) -> dict:
    """The project's trivial choosers (``overcooked_pz.adaptation.proposals``: each rule over the
    listed candidates) on the same frames, by the same metrics."""
    from overcooked_pz.adaptation.evaluate.metrics import evaluate_path_adapter, evaluate_subtask_adapter
    from overcooked_pz.adaptation.labels import oracle
    from overcooked_pz.adaptation.proposals import RULES, TrivialPathAdapter, TrivialSubtaskAdapter

    labels = [oracle.label(f.situation, with_cbs=False) for f in frames]
    out = {}
    for rule in RULES:
        if task == "path_adapter":
            out[rule] = evaluate_path_adapter(TrivialPathAdapter(rule), None, frames, labels)
        else:
            out[rule] = evaluate_subtask_adapter(TrivialSubtaskAdapter(rule), frames, labels)
    return out


class StayAdapter:
    """A free-text constant answer: the named side waits on its own cell (``" you stay"`` /
    ``" human stay"`` in the kitchen-relative prompt v4, the most common training answers there)."""

    def __init__(self, side: str) -> None:
        self.side = side

    def propose(self, situation: Situation) -> PathProposal:
        from overcooked_pz.adaptation.interfaces import PathProposal
        from overcooked_pz.adaptation.labels import oracle

        s = situation
        cell = s.state.players[s.robot if self.side == "robot" else s.human].position
        text = f"{'you' if self.side == 'robot' else 'human'} stay"
        return PathProposal(
            self.side, cell, oracle.path_instruction(self.side, cell), oracle.path_intent(self.side, cell), 0.0, text
        )


class NearestWaitAdapter:
    """A reader of the v5 prompt's relations, no model: the side whose nearest clearing wait
    (:func:`~monta.prompts.relative_path.nearest_wait`) costs it fewer extra steps (the robot on a
    tie) goes there. What a tuned v5 adapter must beat to have learned more than copying a line."""

    def propose(self, situation: Situation) -> PathProposal:
        from monta.prompts.relative_path import nearest_wait
        from overcooked_pz.adaptation.interfaces import PathProposal
        from overcooked_pz.adaptation.labels import oracle
        from overcooked_pz.planning import arrival

        s = situation
        best = None
        for side, agent in (("robot", s.robot), ("human", s.human)):
            plan = nearest_wait(s, agent)
            if plan is not None:
                extra = plan.cost - arrival(s.paths[agent])
                if best is None or extra < best[0]:
                    best = (extra, side, plan.temp_cell)
        if best is None:
            return PathProposal(None, None, oracle.NO_ADAPTATION, failure="no side can wait clear")
        _, side, cell = best
        return PathProposal(side, cell, oracle.path_instruction(side, cell), oracle.path_intent(side, cell), 0.0, side)


def constant_rows(frames: list) -> dict:
    """The free-text constants (:class:`StayAdapter`) and the v5 relations' reader
    (:class:`NearestWaitAdapter`) on the same frames, by the same metrics."""
    from overcooked_pz.adaptation.evaluate.metrics import evaluate_path_adapter
    from overcooked_pz.adaptation.labels import oracle

    labels = [oracle.label(f.situation, with_cbs=False) for f in frames]
    out = {
        f"{'you' if side == 'robot' else 'human'} stay": evaluate_path_adapter(StayAdapter(side), None, frames, labels)
        for side in ("robot", "human")
    }
    out["v5 relations: the cheaper nearest wait"] = evaluate_path_adapter(NearestWaitAdapter(), None, frames, labels)
    return out


def plot(points: list[CurvePoint], png: Path, title: str, chance: float | None, val: list[dict]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    xs = [p.examples_seen for p in points]
    ys = [100 * (p.SR or 0.0) for p in points]
    lo = [100 * (p.SR - p.ci[0]) if p.ci and p.SR is not None else 0.0 for p in points]
    hi = [100 * (p.ci[1] - p.SR) if p.ci and p.SR is not None else 0.0 for p in points]
    fig, ax = plt.subplots(figsize=(6, 3.6))
    ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", capsize=3, label="held out (95% Wilson)")
    if val:
        vy = [100 * (v.get("SR") or 0.0) for v in val]
        vci = [v.get("SR_ci") or [v.get("SR") or 0.0] * 2 for v in val]
        verr = [[y - 100 * c[0] for y, c in zip(vy, vci)], [100 * c[1] - y for y, c in zip(vy, vci)]]
        n = val[0].get("SR_n")
        ax.errorbar(
            [v["examples_seen"] for v in val],
            vy,
            yerr=verr,
            marker="s",
            ls="--",
            capsize=3,
            alpha=0.6,
            label=f"validation kitchens (n={n}), picks the adapter",
        )
    ax.axhline(43, color="tab:red", ls="--", lw=1, label="GPT-4o (the paper): 43%")
    if chance is not None:
        ax.axhline(100 * chance, color="grey", ls=":", lw=1, label=f"chance: {100 * chance:.1f}%")
    ax.set_xlabel("training examples seen")
    ax.set_ylabel("SR_pa (%)")
    ax.set_title(title, fontsize=9)
    ax.set_ylim(0, 100)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", help="a train-monitor output folder with curve/step_*/")
    parser.add_argument("--heldout", default="configs/modules_smollm2.yaml", help="evaluate-modules config")
    parser.add_argument("--n-fresh", type=int, default=0, help="frames to generate on its held-out kitchens")
    parser.add_argument("--fresh-seed", type=int, default=7, help="seed of the generated frames")
    parser.add_argument("--max-frames", type=int, default=None, help="the first N task frames only (config's first)")
    parser.add_argument("--points", type=int, default=None, help="measure this many kept adapters (evenly spaced)")
    parser.add_argument("--steps", default=None, help="comma-separated steps to measure (default: --points)")
    parser.add_argument(
        "--quantize", choices=["int8", "int8-mlp-in"], default=None, help="run the adapters with the int8 option"
    )
    parser.add_argument("--prepack", action="store_true", help="run the adapters with prepack: true (same answers)")
    parser.add_argument("--trivial", action="store_true", help="also the trivial choosers on the same frames")
    parser.add_argument("--png", type=Path, default=None, help="write the curve as a figure here")
    args = parser.parse_args(argv)
    try:
        task = read_metadata(kept_adapters(args.run)[0])["task"]
        frames, _ = heldout_frames(args.heldout)
        if args.n_fresh:
            keep = Path(args.run) / f"fresh_{args.fresh_seed}_{args.n_fresh}"
            frames = frames + fresh_frames(args.heldout, args.n_fresh, args.fresh_seed, keep)
        frames = task_frames(task, frames)[: args.max_frames]
        print(f"{len(frames)} held-out {task} frames", file=sys.stderr, flush=True)

        def show(p: CurvePoint) -> None:
            ci = "-" if p.ci is None else f"[{100 * p.ci[0]:.1f}, {100 * p.ci[1]:.1f}]"
            print(f"step {p.step}: SR {100 * (p.SR or 0):.1f}% {ci} n={p.n}", file=sys.stderr, flush=True)

        steps = None if args.steps is None else [int(k) for k in args.steps.split(",")]
        measure_curve(
            args.run,
            frames,
            points=args.points,
            steps=steps,
            quantize=args.quantize,
            prepack=args.prepack,
            on_point=show,
            progress=sys.stderr,
        )
        done = done_steps(args.run, frames, args.quantize, args.prepack)  # every point measured so far
        points = measure_curve(args.run, frames, steps=done, quantize=args.quantize, prepack=args.prepack)
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    from monta.training.adapter_data import free_text_chance
    from overcooked_pz.adaptation.labels import oracle

    chances = [free_text_chance(task, f.situation, oracle.label(f.situation, with_cbs=False)) for f in frames]
    chance = sum(chances) / len(chances) if chances else None
    way = "".join(f"_{part}" for part in (args.quantize, "prepack" if args.prepack else None) if part)
    out = Path(args.run) / f"heldout_curve{way}.json"
    out.write_text(
        json.dumps(
            {"task": task, "n_frames": len(frames), "chance": chance, "points": [asdict(p) for p in points]}, indent=1
        )
    )
    print("| examples seen | step | SR % [95% CI] | n | median call s |\n|---|---|---|---|---|")
    for p in points:
        ci = "-" if p.ci is None else f"[{100 * p.ci[0]:.1f}, {100 * p.ci[1]:.1f}]"
        lat = "-" if p.latency_median_s is None else f"{p.latency_median_s:.2f}"
        print(f"| {p.examples_seen} | {p.step} | {100 * (p.SR or 0):.1f} {ci} | {p.n} | {lat} |")
    if chance is not None:
        print(f"\nchance (a uniformly random well-formed answer): {100 * chance:.1f}% over n={len(frames)}")
    if args.trivial:
        print("\n| trivial chooser (options protocol's list) | SR % [95% CI] | n |\n|---|---|---|")
        for rule, metrics in trivial_rows(task, frames).items():
            ci = (
                "-"
                if metrics["SR_ci"] is None
                else f"[{100 * metrics['SR_ci'][0]:.1f}, {100 * metrics['SR_ci'][1]:.1f}]"
            )
            print(f"| {rule} | {100 * (metrics['SR'] or 0):.1f} {ci} | {metrics['SR_n']} |")
        if task == "path_adapter":
            print("\n| free-text constant answer | SR % [95% CI] | n |\n|---|---|---|")
            for name, metrics in constant_rows(frames).items():
                lo, hi = metrics["SR_ci"] or (0.0, 0.0)
                print(
                    f"| {name} | {100 * (metrics['SR'] or 0):.1f} [{100 * lo:.1f}, {100 * hi:.1f}] | {metrics['SR_n']} |"
                )
    if args.png is not None:
        last = read_metadata(kept_adapters(args.run)[-1])
        prompt = str(last.get("template_id", "")).rsplit("_", 1)[-1]  # free_path_adapter_v4 -> v4
        plot(
            points,
            args.png,
            f"SmolLM2-135M + LoRA, free-text {task}, prompt {prompt}",
            chance,
            last.get("learning_curve") or [],
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
