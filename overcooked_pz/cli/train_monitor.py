"""``overcooked-pz train-monitor CONFIG.yaml``: fine-tune a monitor (or an adapter) with LoRA, resumably.

Rerunning the same command after an interruption continues from the last checkpoint in the
config's ``out``; ``--restart`` discards it. The adapter directory it writes loads in MonTA as
``monitor: {kind: lora, adapter: OUT}``.
"""

from __future__ import annotations

import argparse
import json
import signal
from typing import Any

CONFIG_HELP = "training YAML (e.g. configs/monitor_lora_cpu.yaml)"


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "train-monitor",
        help="fine-tune a small LM as a monitor or adapter (LoRA), evaluated on held-out layouts",
        description=(
            "Build a labelled set from generated frames (oracle or teacher labels, split by layout), "
            "fine-tune a causal LM with LoRA by scoring the answer options, evaluate SR and latency on "
            "the val split after each epoch, keep the best adapter and write it with its metadata. "
            "A rerun resumes from the last checkpoint."
        ),
    )
    parser.add_argument("config", metavar="CONFIG", help=CONFIG_HELP)
    parser.add_argument("--out", default=None, help="adapter directory (default: the config's out)")
    parser.add_argument("--restart", action="store_true", help="discard a checkpoint in OUT and train from scratch")
    parser.add_argument("--check", action="store_true", help="validate the config and the data, then stop")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.set_defaults(func=run)


def _interrupt(signum: int, frame: Any) -> None:
    raise KeyboardInterrupt


def _pct(value: Any) -> str:
    return "-" if value is None else f"{100 * value:.1f}%"


def _sec(value: Any) -> str:
    return "-" if value is None else f"{value:.3f} s"


def run(args: argparse.Namespace) -> int:
    from monta.training.config import load_config

    config = load_config(args.config, {"out": args.out} if args.out else None)
    _check_models(config)
    if args.check:
        return _check(config)
    from monta.training.events import ShownProgress
    from monta.training.lora import train

    progress = ShownProgress(args.quiet)
    previous = signal.signal(signal.SIGTERM, _interrupt)  # a killed job saves its checkpoint too
    try:
        result = train(config, progress, restart=args.restart)
    finally:
        signal.signal(signal.SIGTERM, previous)
        progress.close()
    meta = result.metadata
    print(f"adapter: {result.out}")
    print(
        f"best epoch {meta.get('best_epoch')}: val SR {_pct(meta.get('best_val_SR'))}; train time {meta.get('train_time_s')} s"
    )
    for name, metrics in (meta.get("test") or {}).items():
        print(f"test ({name}): SR {_pct(metrics.get('SR'))}, L {_sec(metrics.get('L'))}, n {metrics.get('n')}")
    return 0


def _check_models(config: Any) -> None:
    """The base model and a teacher's backend resolved (offline, no weights) before any frame is made."""
    from monta.backends.registry import check_backend
    from monta.training.lora import resolve_base

    resolve_base(config.base_model, config.gguf_file)
    if config.data.teacher is not None:
        check_backend(config.data.teacher, where="data.teacher")


def _check(config: Any) -> int:
    from monta.training.lora import SilentProgress, prepare_data

    dataset, teacher = prepare_data(config, SilentProgress())
    sizes = {s: len(v) for s, v in dataset.splits.items()}
    print(json.dumps({"template": dataset.template_id, "sizes": sizes, **dataset.info, **teacher}, indent=1))
    return 0
