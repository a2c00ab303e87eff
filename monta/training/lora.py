"""LoRA fine-tuning of a small causal LM as a chooser: a Monitor's class or an adapter's option.

**Classification by scoring the label tokens.** The model is trained on the summed log-probability
of each answer option as a continuation of the prompt (``" none"`` / ``" subtask"`` / ``" path"``
for the monitor, ``" A"`` ... for the adapters), with cross-entropy over those option scores. A
prompt with a static prefix (the v3 monitor) runs the prefix once per step
(:class:`~monta.monitors.prefix_scorer.PrefixScorer`), so a step costs the changing part only. Not a
classification head, because (1) the model stays a language model, so the untuned base is a
meaningful epoch 0 and the adapter can be dropped in anywhere a local model is used; (2) inference
is exactly :meth:`~monta.backends.local.LocalTransformersBackend.score_options`, the same code as
for an untuned model; (3) all options are scored in ONE forward pass (each option sees the prompt
and itself through a tree attention mask, as ``score_options`` does), in training too.

The run is seeded, evaluated on the held-out (by-layout) val split after each epoch with the
scenario evaluator's own metric functions (SR_m/L_m, SR_sa, SR_pa), keeps the best adapter, and
writes a checkpoint every ``save_every`` steps (and on Ctrl-C) so rerunning the command resumes.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import math
import random
import shutil
import time
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from monta.backends.base import BackendError
from monta.backends.local import (
    ModelSource,
    apply_threads,
    resolve_device,
    resolve_dtype,
)
from monta.backends.scoring import OptionTree, score_option_trees
from monta.monitors import adapter_format
from monta.monitors.adapter_format import (
    FORMAT,
    METADATA,
    AdapterBackend,
    AdapterError,
    require_llm,
)
from monta.monitors.lora import LoRAMonitor, LoRAPathAdapter, LoRASubtaskAdapter
from monta.monitors.prefix_scorer import PrefixScorer, split_tree
from overcooked_pz.adaptation.evaluate.run import evaluate_monitor, evaluate_path_adapter, evaluate_subtask_adapter
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.harness.heldout import write_provenance

from .adapter_data import evaluate_free_text, template_for
from .checkpoint import CHECKPOINT, check_resumable, load_init, load_state, restore, save_checkpoint
from .config import TrainConfig, TrainConfigError
from .data import check_init_adapter, prepare_data
from .dataset import Dataset, Example
from .events import SilentProgress, TrainEvents
from .kitchens import ship_kitchens

if TYPE_CHECKING:
    import torch

log = logging.getLogger(__name__)

CURVE = "curve"
"""``OUT/curve/``: the adapter at each learning-curve point (``train.keep_curve``)."""
MODULES = {"monitor": LoRAMonitor, "subtask_adapter": LoRASubtaskAdapter, "path_adapter": LoRAPathAdapter}


@dataclass(frozen=True)
class TrainResult:
    """Where the adapter went and what it scored (the metadata file holds the rest)."""

    out: Path
    metadata: Mapping[str, Any]


# ------------------------------------------------------------------ model loading


@contextmanager
def _config_errors() -> Iterator[None]:
    """The adapter format's loading errors, raised as training-config errors (before any step)."""
    try:
        yield
    except AdapterError as exc:
        raise TrainConfigError(str(exc)) from None


def resolve_base(name: str, gguf_file: str | None) -> ModelSource:
    """:func:`~monta.monitors.adapter_format.resolve_base`, failing as a training-config error."""
    with _config_errors():
        return adapter_format.resolve_base(name, gguf_file)


def _lora_model(base: Any, config: TrainConfig) -> Any:
    from peft import LoraConfig, get_peft_model

    settings = config.lora
    n_layers = getattr(base.config, "num_hidden_layers", None)
    layers = None
    if settings.layers is not None and n_layers:
        layers = list(range(max(0, n_layers - settings.layers), n_layers))
    lora = LoraConfig(
        r=settings.r,
        lora_alpha=settings.alpha,
        lora_dropout=settings.dropout,
        target_modules=list(settings.target_modules),
        layers_to_transform=layers,
        task_type="CAUSAL_LM",
    )
    try:
        model = get_peft_model(base, lora)
    except ValueError as exc:
        raise TrainConfigError(f"lora.target_modules: {exc}") from None
    for settings_ in model.peft_config.values():  # adapter_config.json names the model's id, not this venv's path
        settings_.base_model_name_or_path = config.base_model
    return model


# ------------------------------------------------------------------ one forward pass for all options


@dataclass(frozen=True)
class Encoded(OptionTree):
    """An example as token ids, with the index of its right option (and of equally good ones)."""

    target: int
    equivalent: tuple[int, ...] = ()


def encode(backend: AdapterBackend, example: Example) -> Encoded:
    """Token ids exactly as the monitor scores them: ``score_options``' rendering, or for a prompt
    with a static prefix the prefix scorer's ``prefix_ids + suffix_ids`` (:func:`split_tree`)."""
    prompted = example.prompted
    if prompted.prefix:
        tree = split_tree(backend, prompted.prefix, prompted.suffix, prompted.options)
        return Encoded(tree.prompt_ids, tree.option_ids, example.target, example.equivalent)
    prompt = backend.prompt_ids(example.prompted.prompt)
    options = backend.option_ids(example.prompted.options)
    return Encoded(tuple(prompt), tuple(tuple(o) for o in options), example.target, example.equivalent)


def batch_loss(
    model: Any, batch: Sequence[Encoded], device: str, prefix: PrefixScorer | None = None
) -> tuple[torch.Tensor, float]:
    """Cross-entropy over the option scores, and the batch's accuracy. With ``prefix`` (a prompt
    whose static prefix every example shares), the prefix runs once for the batch and each
    example continues from its keys and values (recomputed every step: the weights moved); when
    the examples' options differ (free text: each kitchen's cells), each example is scored with its
    own options; the loss is :func:`option_loss`."""
    import torch

    if prefix is not None:
        prefix.reset()
        p = len(prefix.prefix_ids)
        rows = [e.prompt_ids[p:] for e in batch]
        if all(e.option_ids == batch[0].option_ids for e in batch):
            scores = prefix.score_ids(rows, [list(o) for o in batch[0].option_ids])
        else:
            width = max(len(e.option_ids) for e in batch)
            parts = [prefix.score_ids([row], [list(o) for o in e.option_ids])[0] for row, e in zip(rows, batch)]
            pad = torch.tensor(-math.inf, device=parts[0].device)
            scores = torch.stack([torch.cat([s, pad.expand(width - len(s))]) for s in parts])
    else:
        scores = score_option_trees(model, batch, device)
    return option_loss(scores, batch)


def option_loss(scores: torch.Tensor, batch: Sequence[Encoded]) -> tuple[torch.Tensor, float]:
    """Cross-entropy of (B, K) option scores against each example's right option, and the accuracy.
    An example with ``equivalent`` options is right on any of them: minus the log of their summed
    probability, and a pick among them counts as a hit."""
    import torch

    if not any(e.equivalent for e in batch):
        targets = torch.tensor([e.target for e in batch], device=scores.device)
        loss = torch.nn.functional.cross_entropy(scores, targets)
        accuracy = float((scores.argmax(-1) == targets).float().mean())
        return loss, accuracy
    good = torch.zeros(scores.shape, dtype=torch.bool, device=scores.device)
    for b, e in enumerate(batch):
        good[b, [e.target, *e.equivalent]] = True
    log_all = torch.logsumexp(scores, dim=-1)
    log_good = torch.logsumexp(scores.masked_fill(~good, -math.inf), dim=-1)
    accuracy = float(good.gather(1, scores.argmax(-1, keepdim=True)).float().mean())
    return (log_all - log_good).mean(), accuracy


# ------------------------------------------------------------------ evaluation


def evaluate(
    task: str,
    backend: AdapterBackend,
    examples: Sequence[Example],
    protocol: str = "options",
    prompt: str | None = None,
) -> dict[str, Any]:
    """The evaluator's own metrics for the task on these examples' frames (per-frame rows dropped);
    ``prompt``: the free-text prompt id the adapter is asked with (None: v1)."""
    if protocol == "free_text":
        return evaluate_free_text(task, backend, examples, prompt)
    module = MODULES[task](backend=backend, template=template_for(task, protocol, prompt))
    frames = [ex.frame for ex in examples]
    labels = [oracle.label(f.situation, with_cbs=False) for f in frames]
    if task == "monitor":
        metrics = evaluate_monitor(module, frames, labels)
    elif task == "subtask_adapter":
        metrics = evaluate_subtask_adapter(module, frames, labels)
    else:
        metrics = evaluate_path_adapter(module, None, frames, labels)
    out = {k: v for k, v in metrics.items() if k != "frames"}
    if task != "monitor":
        # the oracle's own choice among the options: the closed-loop SR can pass a worse plan
        hits = [module.choose(ex.frame.situation)[1].best == ex.target for ex in examples]
        out["option_accuracy"] = sum(hits) / len(hits) if hits else None
    return out


def selection_key(metrics: Mapping[str, Any]) -> tuple[float, float]:
    """What "best epoch" maximises: SR, then (adapters) agreement with the oracle's option."""
    return (metrics.get("SR") or 0.0, metrics.get("option_accuracy") or 0.0)


def _evaluate_now(
    task: str,
    model: Any,
    backend: AdapterBackend,
    examples: Sequence[Example],
    protocol: str = "options",
    prompt: str | None = None,
) -> dict[str, Any]:
    import torch

    was_training = model.training
    model.eval()
    with torch.inference_mode():
        metrics = evaluate(task, backend, examples, protocol, prompt)
    if was_training:
        model.train()
    return metrics


# ------------------------------------------------------------------ the run


def _schedule(step: int, warmup: int, total: int) -> float:
    """Linear warm-up, then linear decay to zero at ``total``."""
    if warmup and step < warmup:
        return (step + 1) / warmup
    return max(0.0, (total - step) / max(1, total - warmup))


def _batches(n: int, size: int, seed: int, epoch: int) -> list[list[int]]:
    order = list(range(n))
    random.Random(f"{seed}:epoch:{epoch}").shuffle(order)
    return [order[i : i + size] for i in range(0, n, size)]


def train(config: TrainConfig, progress: TrainEvents | None = None, *, restart: bool = False) -> TrainResult:
    """Build the data, fine-tune, evaluate every epoch, keep the best; resume from OUT's checkpoint.

    Every input problem (unknown base, empty or single-label data, an init adapter of another base
    or template, a checkpoint of another config) raises :class:`TrainConfigError` before the first step.
    """
    progress = progress or SilentProgress()
    out = Path(config.out)
    if restart:
        shutil.rmtree(out / CHECKPOINT, ignore_errors=True)
        (out / METADATA).unlink(missing_ok=True)
    if (out / METADATA).is_file() and not (out / CHECKPOINT).exists():
        meta = json.loads((out / METADATA).read_text())
        if meta.get("complete") and meta.get("fingerprint") == config.fingerprint():
            progress.message(
                f"{out} is already trained (best epoch {meta.get('best_epoch')}); --restart to train again"
            )
            return TrainResult(out, meta)
    with _config_errors():
        torch = require_llm()
    source = resolve_base(config.base_model, config.gguf_file)
    check_init_adapter(config)
    state = load_state(out, config.fingerprint())
    dataset, teacher_info = prepare_data(config, progress)
    if state is not None:
        check_resumable(out, state, dataset)
    out.mkdir(parents=True, exist_ok=True)
    return _Run(config, progress, torch, source, dataset, teacher_info, state).run()


class _Run:
    """One training run's mutable state, kept out of module globals."""

    def __init__(
        self,
        config: TrainConfig,
        progress: TrainEvents,
        torch: Any,
        source: ModelSource,
        dataset: Dataset,
        teacher_info: dict[str, Any],
        state: dict[str, Any] | None,
    ) -> None:
        self.config, self.progress, self.torch, self.dataset = config, progress, torch, dataset
        self.teacher_info = teacher_info
        self.out = Path(config.out)
        rt = config.runtime
        apply_threads(rt.threads)
        try:
            self.device = resolve_device(rt.device)
            self.dtype = resolve_dtype(rt.dtype, self.device)
        except BackendError as exc:
            raise TrainConfigError(f"runtime: {exc}") from None
        start = time.perf_counter()
        with _config_errors():
            loaded = adapter_format.load_fresh(source, self.dtype, self.device)
            if config.base_layers is not None:
                loaded = dataclasses.replace(
                    loaded, model=adapter_format.cut_layers(loaded.model, config.base_layers)
                )
        torch.manual_seed(config.seed)
        random.seed(config.seed)
        self.model = load_init(_lora_model(loaded.model, config), config)
        self.model.to(self.device)
        self.load_s = time.perf_counter() - start
        self.backend = AdapterBackend(
            dataclasses.replace(loaded, model=self.model),
            name="training",
            device=self.device,
            threads=rt.threads,
            use_cache=False,
        )
        self.backend.reuse_prefix = False  # the weights change every step: a cached prefix would be stale
        self.train_set = [encode(self.backend, ex) for ex in dataset.splits["train"]]
        prefixes = {ex.prompted.prefix for ex in dataset.splits["train"]}
        shared = prefixes.pop() if len(prefixes) == 1 else ""
        self.prefix = PrefixScorer(self.backend, shared) if shared else None
        t = config.train
        self.per_epoch = math.ceil(len(self.train_set) / t.batch_size)
        self.total = min(t.max_steps or 10**12, t.epochs * self.per_epoch)
        params = [p for p in self.model.parameters() if p.requires_grad]
        self.optimizer = torch.optim.AdamW(params, lr=t.lr, weight_decay=t.weight_decay)
        self.scheduler = torch.optim.lr_scheduler.LambdaLR(
            self.optimizer, lambda s: _schedule(s, t.warmup_steps, self.total)
        )
        self.state = state or {
            "fingerprint": config.fingerprint(),
            "data_hash": dataset.data_hash(),
            "step": 0,
            "epoch": 1,
            "batch": 0,
            "history": [],
            "best": None,
            "train_s": 0.0,
            "eval_s": 0.0,
            "resumed_from": [],
        }
        if state is not None:
            restore(self.out, self.model, self.optimizer, self.scheduler)
            self.state["resumed_from"].append(state["step"])
            progress.message(f"resuming from step {state['step']} (epoch {state['epoch']}, batch {state['batch']})")

    # -- the loop ---------------------------------------------------------------------------------

    def run(self) -> TrainResult:
        t, st = self.config.train, self.state
        if t.eval_before and not st["history"]:
            self._epoch_end(0, None)
        self.progress.start(self.total, st["step"])
        self.model.train()
        try:
            while st["step"] < self.total and st["epoch"] <= t.epochs:
                self._epoch(st["epoch"])
            if not st["history"] or st["history"][-1]["epoch"] != st["epoch"] - 1 or st["batch"]:
                self._epoch_end(st["epoch"], self._running)  # a run cut short by max_steps mid-epoch
        except KeyboardInterrupt:
            self._checkpoint()
            raise
        return self._finish()

    _running: tuple[float, float] | None = None

    def _epoch(self, epoch: int) -> None:
        st, t = self.state, self.config.train
        batches = _batches(len(self.train_set), t.batch_size, self.config.seed, epoch)
        losses, accs = [], []
        while st["batch"] < len(batches) and st["step"] < self.total:
            began = time.perf_counter()
            batch = [self.train_set[i] for i in batches[st["batch"]]]
            loss, acc = batch_loss(self.model, batch, self.device, self.prefix)
            loss.backward()
            self.optimizer.step()
            self.scheduler.step()
            self.optimizer.zero_grad(set_to_none=True)
            st["step"] += 1
            st["batch"] += 1
            st["train_s"] += time.perf_counter() - began
            losses.append(float(loss.detach()))
            accs.append(acc)
            self._running = (sum(losses) / len(losses), sum(accs) / len(accs))
            if st["step"] % t.save_every == 0:
                self._checkpoint()
            self.progress.step(st["step"], losses[-1], acc)
            if t.eval_every and st["step"] % t.eval_every == 0 and st["batch"] < len(batches):
                self._curve_point()
        if st["batch"] >= len(batches):
            self._epoch_end(epoch, self._running)
            st["epoch"], st["batch"] = epoch + 1, 0
            self._checkpoint()

    def _epoch_end(self, epoch: int, running: tuple[float, float] | None) -> None:
        st = self.state
        began = time.perf_counter()
        metrics = self._evaluate(self.dataset.splits["val"])
        st["eval_s"] += time.perf_counter() - began
        entry = {"epoch": epoch, "step": st["step"], "val": metrics}
        if running is not None:
            entry["train_loss"], entry["train_accuracy"] = running
        st["history"].append(entry)
        st.setdefault("curve", []).append(_curve_entry(st["step"], self.config.train.batch_size, metrics))
        self._snapshot()
        self.progress.evaluated(epoch, metrics)
        key = list(selection_key(metrics))
        if epoch > 0 and (st["best"] is None or key > st["best"].get("key", [st["best"]["SR"], 0.0])):
            st["best"] = {"epoch": epoch, "step": st["step"], "SR": key[0], "key": key}
            self.model.save_pretrained(str(self.out), save_embedding_layers=False)
            self._write_metadata(complete=False)

    def _curve_point(self) -> None:
        """A learning-curve point mid-epoch (val SR after ``step * batch_size`` examples seen)."""
        st = self.state
        began = time.perf_counter()
        metrics = self._evaluate(self.dataset.splits["val"])  # in the run's protocol and prompt
        st["eval_s"] += time.perf_counter() - began
        st.setdefault("curve", []).append(_curve_entry(st["step"], self.config.train.batch_size, metrics))
        self._snapshot()

    def _evaluate(self, examples: Sequence[Example]) -> dict[str, Any]:
        c = self.config
        return _evaluate_now(c.task, self.model, self.backend, examples, c.protocol, c.prompt)

    def _snapshot(self) -> None:
        """With ``train.keep_curve``, the adapter as it is now in ``OUT/curve/step_NNNNNN`` (weights and
        metadata: a usable adapter), so the learning curve can be measured on the test split later
        (``scripts/adapter_curve.py``) without retraining."""
        if not self.config.train.keep_curve:
            return
        where = self.out / CURVE / f"step_{self.state['step']:06d}"
        self.model.save_pretrained(str(where), save_embedding_layers=False)
        self._write_metadata(complete=False, where=where)

    def _checkpoint(self) -> None:
        save_checkpoint(self.out, self.model, self.optimizer, self.scheduler, self.state)

    # -- the end ----------------------------------------------------------------------------------

    def _finish(self) -> TrainResult:
        st = self.state
        test: dict[str, Any] = {}
        examples = self.dataset.splits.get("test")
        if self.config.train.test_after and examples and st["best"] is not None:
            began = time.perf_counter()
            with self.model.disable_adapter():
                test["untuned"] = self._evaluate(examples)
            self._load_best()
            test["tuned"] = self._evaluate(examples)
            st["eval_s"] += time.perf_counter() - began
        meta = self._write_metadata(complete=True, test=test)
        shutil.rmtree(self.out / CHECKPOINT, ignore_errors=True)
        return TrainResult(self.out, meta)

    def _load_best(self) -> None:
        from peft import set_peft_model_state_dict
        from safetensors.torch import load_file

        set_peft_model_state_dict(self.model, load_file(str(self.out / "adapter_model.safetensors")))

    def _write_metadata(
        self, *, complete: bool, test: Mapping[str, Any] | None = None, where: Path | None = None
    ) -> dict[str, Any]:
        import peft
        import transformers

        c, st, ds = self.config, self.state, self.dataset
        best = st["best"] or {}
        meta = {
            "format": FORMAT,
            "task": c.task,
            "protocol": c.protocol,
            "base_model": c.base_model,
            "gguf_file": c.gguf_file,
            "base_layers": c.base_layers,
            "template_id": ds.template_id,
            "options": _option_set(ds),
            "dtype": str(self.dtype).removeprefix("torch."),
            "device": self.device,
            "threads": c.runtime.threads,
            "seed": c.seed,
            "data_hash": ds.data_hash(),
            "data": {
                **{k: v for k, v in ds.info.items() if k != "kitchen_files"},
                "sizes": {s: len(v) for s, v in ds.splits.items()},
            },
            **self.teacher_info,
            "lora": dataclasses.asdict(c.lora),
            "best_epoch": best.get("epoch") if where is None else None,
            "snapshot_step": st["step"] if where is not None else None,
            "best_step": best.get("step"),
            "best_val_SR": best.get("SR"),
            "epochs": st["history"],
            "learning_curve": sorted(st.get("curve", []), key=lambda e: e["examples_seen"]),
            "test": dict(test or {}),
            "steps": st["step"],
            "train_time_s": round(st["train_s"], 1),
            "eval_time_s": round(st["eval_s"], 1),
            "load_time_s": round(self.load_s, 1),
            "resumed_from_steps": st["resumed_from"],
            "complete": complete,
            "fingerprint": c.fingerprint(),
            "config": c.to_dict(),
            "versions": {
                "torch": self.torch.__version__,
                "transformers": transformers.__version__,
                "peft": peft.__version__,
            },
        }
        target = self.out if where is None else where
        (target / METADATA).write_text(json.dumps(meta, indent=1, default=_json_default))
        layouts = ds.info.get("layouts", {})
        write_provenance(target, ship_kitchens(target, layouts, ds.info.get("kitchen_files") or {}))
        return meta


def _curve_entry(step: int, batch_size: int, metrics: Mapping[str, Any]) -> dict[str, Any]:
    """One learning-curve point: examples seen (steps x batch size) and the val SR with n and interval."""
    keys = ("SR", "SR_n", "SR_ci", "class_recall")
    return {"step": step, "examples_seen": step * batch_size, **{k: metrics.get(k) for k in keys if k in metrics}}


def _option_set(dataset: Dataset) -> list[str]:
    seen: dict[str, None] = {}
    for examples in dataset.splits.values():
        for ex in examples:
            seen.update(dict.fromkeys(ex.prompted.options))
    return sorted(seen)


def _json_default(value: Any) -> Any:
    if isinstance(value, float) and math.isinf(value):
        return "inf"
    return str(value)
