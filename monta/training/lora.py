"""LoRA fine-tuning of a small causal LM as a chooser: a Monitor's class or an adapter's option.

**Classification by scoring the label tokens.** The model is trained on the summed log-probability
of each answer option as a continuation of the prompt (``" none"`` / ``" subtask"`` / ``" path"``
for the monitor, ``" A"`` ... for the adapters), with cross-entropy over those option scores. Not a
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
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

from monta.backends.base import BackendError, ModelBackend
from monta.backends.local import (
    LoadedModel,
    LocalTransformersBackend,
    ModelSource,
    apply_threads,
    resolve_device,
    resolve_dtype,
    resolve_model,
)
from monta.monitors.lora import (
    FORMAT,
    METADATA,
    LoRAMonitor,
    LoRAPathAdapter,
    LoRASubtaskAdapter,
    check_metadata,
    read_metadata,
)
from overcooked_pz.scenarios import oracle
from overcooked_pz.scenarios.evaluate import evaluate_monitor, evaluate_path_adapter, evaluate_subtask_adapter
from overcooked_pz.scenarios.frame import FrameError

from .config import TrainConfig, TrainConfigError
from .dataset import Dataset, Example, build_dataset

if TYPE_CHECKING:
    import torch

log = logging.getLogger(__name__)

CHECKPOINT = "checkpoint"
STATE = "state.json"
OPTIMIZER = "optimizer.pt"
MODULES = {"monitor": LoRAMonitor, "subtask_adapter": LoRASubtaskAdapter, "path_adapter": LoRAPathAdapter}


class Progress(Protocol):
    """What the trainer reports; the CLI draws a progress bar, tests may interrupt from ``step``."""

    def start(self, total: int, done: int) -> None: ...
    def step(self, step: int, loss: float, accuracy: float) -> None: ...
    def evaluated(self, epoch: int, metrics: Mapping[str, Any]) -> None: ...
    def message(self, text: str) -> None: ...


class SilentProgress:
    """Reports nothing but log lines (the default outside the CLI)."""

    def start(self, total: int, done: int) -> None:
        pass

    def step(self, step: int, loss: float, accuracy: float) -> None:
        pass

    def evaluated(self, epoch: int, metrics: Mapping[str, Any]) -> None:
        pass

    def message(self, text: str) -> None:
        log.info(text)


@dataclass(frozen=True)
class TrainResult:
    """Where the adapter went and what it scored (the metadata file holds the rest)."""

    out: Path
    metadata: Mapping[str, Any]


# ------------------------------------------------------------------ model loading


def _require() -> Any:
    try:
        import peft  # noqa: F401
        import torch
    except ImportError as exc:
        raise TrainConfigError(
            f"training needs torch, transformers and peft ({exc}); pip install 'overcooked-pz[llm]'"
        ) from None
    return torch


def resolve_base(name: str, gguf_file: str | None) -> ModelSource:
    """The base model's source, checked before anything is loaded: a clear error for a missing one."""
    try:
        source = resolve_model(name, gguf_file)
    except BackendError as exc:
        raise TrainConfigError(f"base_model: {str(exc).removeprefix('model: ')}") from None
    path = Path(source.path).expanduser()
    looks_local = source.path.startswith((".", "/", "~")) or path.exists()
    if looks_local and not path.is_dir():
        raise TrainConfigError(
            f"base_model: {source.path!r} is not a folder (give a model folder or a Hugging Face id)"
        )
    if path.is_dir() and not (path / "config.json").is_file() and not source.gguf_file:
        raise TrainConfigError(f"base_model: {source.path} has no config.json (not a transformers model folder)")
    if source.gguf_file and not (path / source.gguf_file).is_file() and path.is_dir():
        raise TrainConfigError(f"gguf_file: no {source.gguf_file} in {source.path}")
    return source


def load_fresh(source: ModelSource, dtype: torch.dtype, device: str) -> LoadedModel:
    """A private copy of the base (never the process-wide shared one, which LoRA layers would alter)."""
    from monta.backends.local import _load

    try:
        return _load(source, dtype, device)
    except BackendError as exc:
        raise TrainConfigError(f"base_model: {exc}") from None


class AdapterBackend(LocalTransformersBackend):
    """The local backend around a model that already carries an adapter (prompt rendering, option
    scoring and timing are the local backend's own, so tuned and untuned models are scored alike)."""

    kind = "lora"

    def __init__(
        self, loaded: LoadedModel, *, name: str, device: str, threads: int | None, use_cache: bool = True
    ) -> None:
        ModelBackend.__init__(self, f"lora:{name}", use_cache=use_cache)
        self.source = None
        self.device = device
        self.dtype = loaded.model.dtype
        self.threads = threads
        self.model_name = name
        self._loaded = loaded


def load_adapter_backend(
    adapter: Path, meta: Mapping[str, Any], *, device: str = "cpu", dtype: str | None = None, threads: int | None = 1
) -> AdapterBackend:
    """Base model per the metadata, with the adapter's weights, ready to score (eval mode, cached)."""
    _require()
    from peft import PeftModel

    apply_threads(threads)
    source = resolve_base(meta["base_model"], meta.get("gguf_file"))
    where = resolve_device(device)
    chosen = resolve_dtype(dtype or meta.get("dtype", "auto"), where)
    loaded = load_fresh(source, chosen, where)
    model = PeftModel.from_pretrained(loaded.model, str(adapter)).to(where).eval()
    name = f"{adapter.resolve()}@{meta.get('data_hash', '')}:{meta.get('best_epoch', '')}"
    return AdapterBackend(dataclasses.replace(loaded, model=model), name=name, device=where, threads=threads)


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
class Encoded:
    prompt_ids: tuple[int, ...]
    option_ids: tuple[tuple[int, ...], ...]
    target: int


def encode(backend: AdapterBackend, example: Example) -> Encoded:
    """Token ids exactly as ``score_options`` makes them (same rendering, same special tokens)."""
    prompt = backend._prompt_ids(example.prompted.prompt)
    options = backend._option_ids(example.prompted.options)
    return Encoded(tuple(prompt), tuple(tuple(o) for o in options), example.target)


def option_scores(model: Any, batch: Sequence[Encoded], device: str) -> torch.Tensor:
    """(B, K) summed log-probs of each example's options (-inf where an example has fewer than K).

    Each sequence is prompt + every option, with a tree mask (prompt causal; each option sees the
    prompt and itself) and positions restarting after the prompt, as ``score_options`` does.
    """
    import torch

    trees = []
    for e in batch:
        n, ids, pos, spans = len(e.prompt_ids), list(e.prompt_ids), list(range(len(e.prompt_ids))), []
        for o in e.option_ids:
            spans.append((len(ids), len(o)))
            ids += o
            pos += range(n, n + len(o))
        trees.append((n, ids, pos, spans))
    total = max(len(t[1]) for t in trees)
    n_opts = max(len(e.option_ids) for e in batch)
    allow = torch.zeros(len(batch), total, total, dtype=torch.bool)
    input_ids = torch.zeros(len(batch), total, dtype=torch.long)
    positions = torch.zeros(len(batch), total, dtype=torch.long)
    picks: list[tuple[int, int, int, int]] = []  # (example, option, predicting position, token)
    for b, (n, ids, pos, spans) in enumerate(trees):
        input_ids[b, : len(ids)] = torch.tensor(ids)
        positions[b, : len(pos)] = torch.tensor(pos)
        allow[b, :n, :n] = torch.ones(n, n, dtype=torch.bool).tril()
        for k, ((start, length), o) in enumerate(zip(spans, batch[b].option_ids)):
            allow[b, start : start + length, :n] = True
            allow[b, start : start + length, start : start + length] = torch.ones(
                length, length, dtype=torch.bool
            ).tril()
            picks += [(b, k, n - 1 if j == 0 else start + j - 1, tok) for j, tok in enumerate(o)]
        idle = torch.arange(len(ids), total)
        allow[b, idle, idle] = True  # padding attends to itself only (never an all-masked row)
    needed = sorted({p[2] for p in picks})
    row_of = {p: i for i, p in enumerate(needed)}
    dtype = model.dtype
    mask = torch.zeros(allow.shape, dtype=dtype).masked_fill(~allow, torch.finfo(dtype).min)[:, None]
    out = model(
        input_ids=input_ids.to(device),
        attention_mask=mask.to(device),
        position_ids=positions.to(device),
        logits_to_keep=torch.tensor(needed, device=device),
        use_cache=False,
    )
    logprobs = torch.log_softmax(out.logits.float(), dim=-1)
    bs, ks, rows, toks = (
        torch.tensor(col, device=device) for col in zip(*[(b, k, row_of[p], t) for b, k, p, t in picks])
    )
    values = logprobs[bs, rows, toks]
    scores = torch.zeros(len(batch), n_opts, device=device).index_put((bs, ks), values, accumulate=True)
    present = torch.zeros(len(batch), n_opts, dtype=torch.bool, device=device)
    present[bs, ks] = True
    return scores.masked_fill(~present, -math.inf)


def batch_loss(model: Any, batch: Sequence[Encoded], device: str) -> tuple[torch.Tensor, float]:
    """Cross-entropy over the option scores, and the batch's accuracy."""
    import torch

    scores = option_scores(model, batch, device)
    targets = torch.tensor([e.target for e in batch], device=device)
    loss = torch.nn.functional.cross_entropy(scores, targets)
    accuracy = float((scores.argmax(-1) == targets).float().mean())
    return loss, accuracy


# ------------------------------------------------------------------ evaluation


def evaluate(task: str, backend: AdapterBackend, examples: Sequence[Example]) -> dict[str, Any]:
    """The evaluator's own metrics for the task on these examples' frames (per-frame rows dropped)."""
    module = MODULES[task](backend=backend)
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


def _evaluate_now(task: str, model: Any, backend: AdapterBackend, examples: Sequence[Example]) -> dict[str, Any]:
    import torch

    was_training = model.training
    model.eval()
    with torch.inference_mode():
        metrics = evaluate(task, backend, examples)
    if was_training:
        model.train()
    return metrics


# ------------------------------------------------------------------ checkpoints


def _save_checkpoint(out: Path, model: Any, optimizer: Any, scheduler: Any, state: Mapping[str, Any]) -> None:
    """Adapter weights, optimizer and progress, written to a temporary folder then swapped in."""
    import torch

    final, tmp = out / CHECKPOINT, out / f"{CHECKPOINT}.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    model.save_pretrained(str(tmp), save_embedding_layers=False)  # no vocabulary check (a hub call for an id)
    torch.save(
        {"optimizer": optimizer.state_dict(), "scheduler": scheduler.state_dict(), "rng": torch.get_rng_state()},
        tmp / OPTIMIZER,
    )
    (tmp / STATE).write_text(json.dumps(state, indent=1))
    old = out / f"{CHECKPOINT}.old"
    shutil.rmtree(old, ignore_errors=True)
    if final.exists():
        final.rename(old)
    tmp.rename(final)
    shutil.rmtree(old, ignore_errors=True)


def _load_state(out: Path, fingerprint: str) -> dict[str, Any] | None:
    path = out / CHECKPOINT / STATE
    if not path.is_file():
        return None
    state = json.loads(path.read_text())
    if state.get("fingerprint") != fingerprint:
        raise TrainConfigError(
            f"out: {out} holds a checkpoint of a different config; rerun with --restart to discard it, or pick another out"
        )
    return state


def _check_resumable(out: Path, state: Mapping[str, Any], dataset: Dataset) -> None:
    """A checkpoint continues only on the data it was trained on (same frames, template and teacher)."""
    if state.get("data_hash") != dataset.data_hash():
        raise TrainConfigError(
            f"out: the checkpoint in {out} was trained on other data or another prompt template "
            f"({state.get('data_hash')} vs {dataset.data_hash()}); rerun with --restart, or pick another out"
        )


def _restore(out: Path, model: Any, optimizer: Any, scheduler: Any) -> None:
    import torch
    from peft import set_peft_model_state_dict
    from safetensors.torch import load_file

    folder = out / CHECKPOINT
    set_peft_model_state_dict(model, load_file(str(folder / "adapter_model.safetensors")))
    saved = torch.load(folder / OPTIMIZER, weights_only=False)
    optimizer.load_state_dict(saved["optimizer"])
    scheduler.load_state_dict(saved["scheduler"])
    torch.set_rng_state(saved["rng"])


# ------------------------------------------------------------------ the run


def prepare_data(config: TrainConfig, progress: Progress) -> tuple[Dataset, dict[str, Any]]:
    """The dataset (frames folder or freshly generated into OUT/data), with the teacher's labels if any."""
    if config.data.frames is not None:
        dataset = build_dataset(config.task, config.data, config.data.frames, config.seed)
    else:
        try:
            dataset = build_dataset(config.task, config.data, _generated(config, progress), config.seed)
        except FrameError as exc:  # frames of an older layout or generator: draw them again
            progress.message(f"regenerating the data ({exc})")
            dataset = build_dataset(config.task, config.data, _generated(config, progress, fresh=True), config.seed)
    teacher_info: dict[str, Any] = {"teacher": "oracle"}
    if config.data.teacher is not None:
        from .distill import distill

        dataset, teacher_info = distill(dataset, config.data.teacher, progress.message)
    return dataset, teacher_info


def _generated(config: TrainConfig, progress: Progress, *, fresh: bool = False) -> Path:
    from overcooked_pz.scenarios.generate import GenerateConfig, generate, write_set

    spec = dict(config.data.generate or {})
    unknown = set(spec) - {"n", "seed", "layouts", "jobs", "split"}
    if unknown:
        raise TrainConfigError(
            f"data.generate.{sorted(unknown)[0]}: unknown field (known: n, seed, layouts, jobs, split)"
        )
    target = Path(config.out) / "data"
    stamp = target / "generate.json"
    if stamp.is_file() and json.loads(stamp.read_text()) == spec and not fresh:
        return target
    shutil.rmtree(target, ignore_errors=True)
    gen = GenerateConfig(
        n=int(spec.get("n", 700)),
        seed=int(spec.get("seed", config.seed)),
        layouts=tuple(spec.get("layouts") or ()),
        jobs=int(spec.get("jobs", 1)),
        **({"split": tuple(spec["split"])} if "split" in spec else {}),
    )
    progress.message(f"generating {gen.n} frames (seed {gen.seed}) into {target}")
    write_set(generate(gen, progress=progress.message), target)
    stamp.write_text(json.dumps(spec))
    return target


def _check_init_adapter(config: TrainConfig) -> None:
    path = config.train.init_adapter
    if path is not None:
        check_metadata(read_metadata(path), task=config.task, base=config.base_model, where="train.init_adapter")


def _schedule(step: int, warmup: int, total: int) -> float:
    """Linear warm-up, then linear decay to zero at ``total``."""
    if warmup and step < warmup:
        return (step + 1) / warmup
    return max(0.0, (total - step) / max(1, total - warmup))


def _batches(n: int, size: int, seed: int, epoch: int) -> list[list[int]]:
    order = list(range(n))
    random.Random(f"{seed}:epoch:{epoch}").shuffle(order)
    return [order[i : i + size] for i in range(0, n, size)]


def train(config: TrainConfig, progress: Progress | None = None, *, restart: bool = False) -> TrainResult:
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
    torch = _require()
    source = resolve_base(config.base_model, config.gguf_file)
    _check_init_adapter(config)
    state = _load_state(out, config.fingerprint())
    dataset, teacher_info = prepare_data(config, progress)
    if state is not None:
        _check_resumable(out, state, dataset)
    out.mkdir(parents=True, exist_ok=True)
    return _Run(config, progress, torch, source, dataset, teacher_info, state).run()


class _Run:
    """One training run's mutable state, kept out of module globals."""

    def __init__(
        self,
        config: TrainConfig,
        progress: Progress,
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
        loaded = load_fresh(source, self.dtype, self.device)
        torch.manual_seed(config.seed)
        random.seed(config.seed)
        self.model = _load_init(_lora_model(loaded.model, config), config)
        self.model.to(self.device)
        self.load_s = time.perf_counter() - start
        self.backend = AdapterBackend(
            dataclasses.replace(loaded, model=self.model),
            name="training",
            device=self.device,
            threads=rt.threads,
            use_cache=False,
        )
        self.train_set = [encode(self.backend, ex) for ex in dataset.splits["train"]]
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
            _restore(self.out, self.model, self.optimizer, self.scheduler)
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
            loss, acc = batch_loss(self.model, batch, self.device)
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
        if st["batch"] >= len(batches):
            self._epoch_end(epoch, self._running)
            st["epoch"], st["batch"] = epoch + 1, 0
            self._checkpoint()

    def _epoch_end(self, epoch: int, running: tuple[float, float] | None) -> None:
        st = self.state
        began = time.perf_counter()
        metrics = _evaluate_now(self.config.task, self.model, self.backend, self.dataset.splits["val"])
        st["eval_s"] += time.perf_counter() - began
        entry = {"epoch": epoch, "step": st["step"], "val": metrics}
        if running is not None:
            entry["train_loss"], entry["train_accuracy"] = running
        st["history"].append(entry)
        self.progress.evaluated(epoch, metrics)
        key = list(selection_key(metrics))
        if epoch > 0 and (st["best"] is None or key > st["best"].get("key", [st["best"]["SR"], 0.0])):
            st["best"] = {"epoch": epoch, "step": st["step"], "SR": key[0], "key": key}
            self.model.save_pretrained(str(self.out), save_embedding_layers=False)
            self._write_metadata(complete=False)

    def _checkpoint(self) -> None:
        _save_checkpoint(self.out, self.model, self.optimizer, self.scheduler, self.state)

    # -- the end ----------------------------------------------------------------------------------

    def _finish(self) -> TrainResult:
        st = self.state
        test: dict[str, Any] = {}
        examples = self.dataset.splits.get("test")
        if self.config.train.test_after and examples and st["best"] is not None:
            began = time.perf_counter()
            with self.model.disable_adapter():
                test["untuned"] = _evaluate_now(self.config.task, self.model, self.backend, examples)
            self._load_best()
            test["tuned"] = _evaluate_now(self.config.task, self.model, self.backend, examples)
            st["eval_s"] += time.perf_counter() - began
        meta = self._write_metadata(complete=True, test=test)
        shutil.rmtree(self.out / CHECKPOINT, ignore_errors=True)
        return TrainResult(self.out, meta)

    def _load_best(self) -> None:
        from peft import set_peft_model_state_dict
        from safetensors.torch import load_file

        set_peft_model_state_dict(self.model, load_file(str(self.out / "adapter_model.safetensors")))

    def _write_metadata(self, *, complete: bool, test: Mapping[str, Any] | None = None) -> dict[str, Any]:
        import peft
        import transformers

        c, st, ds = self.config, self.state, self.dataset
        best = st["best"] or {}
        meta = {
            "format": FORMAT,
            "task": c.task,
            "base_model": c.base_model,
            "gguf_file": c.gguf_file,
            "template_id": ds.template_id,
            "options": _option_set(ds),
            "dtype": str(self.dtype).removeprefix("torch."),
            "device": self.device,
            "threads": c.runtime.threads,
            "seed": c.seed,
            "data_hash": ds.data_hash(),
            "data": {**dict(ds.info), "sizes": {s: len(v) for s, v in ds.splits.items()}},
            **self.teacher_info,
            "lora": dataclasses.asdict(c.lora),
            "best_epoch": best.get("epoch"),
            "best_step": best.get("step"),
            "best_val_SR": best.get("SR"),
            "epochs": st["history"],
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
        (self.out / METADATA).write_text(json.dumps(meta, indent=1, default=_json_default))
        return meta


def _load_init(model: Any, config: TrainConfig) -> Any:
    """Start from ``train.init_adapter``'s weights when given (already checked for base and template)."""
    path = config.train.init_adapter
    if path is None:
        return model
    from peft import set_peft_model_state_dict
    from safetensors.torch import load_file

    set_peft_model_state_dict(model, load_file(str(Path(path) / "adapter_model.safetensors")))
    return model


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
