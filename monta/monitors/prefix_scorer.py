"""Option scoring after a fixed prompt prefix whose keys and values are computed once.

A monitor's prompt is mostly the same every tick (the instructions and the rules); only the
situation lines change. :class:`PrefixScorer` runs the prefix through the model once, keeps its
key/value cache, and per call runs only the changing suffix and the answer options (the same
tree mask as :func:`~monta.backends.scoring.score_option_trees`: each option sees the prefix, the
suffix and itself). Token ids are always ``prefix_ids + suffix_ids`` (each tokenised on its own),
and :func:`split_tree` gives training exactly those ids, so an adapter is tuned on the numbers the
cached scorer computes. Several suffixes are scored in one batch (the cache is repeated per row).
Training reuses it too (:meth:`PrefixScorer.score_ids` with gradients): the prefix runs once per
step without gradients and every example of the batch continues from it, so a step costs the
suffixes only; the gradient then flows through the suffix and options, not the prefix's keys
and values (the forward values are exact, the tuned weights see the same prefix at inference).

The cache belongs to the weights it was computed with: build a new scorer after the weights
change (training builds a fresh monitor for every evaluation).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from monta.backends.base import BackendError
from monta.backends.local import apply_threads
from monta.backends.scoring import OptionTree, cache_keyword, output_cache

if TYPE_CHECKING:
    import torch


def split_tree(backend: Any, prefix: str, suffix: str, options: Sequence[str]) -> OptionTree:
    """The token ids the prefix scorer uses: the prefix as a prompt (special tokens included), then
    the suffix as a continuation, then each option."""
    prefix_ids = backend.prompt_ids(prefix)
    suffix_ids = list(backend.tokenizer(suffix, add_special_tokens=False)["input_ids"])
    return OptionTree(tuple(prefix_ids + suffix_ids), tuple(tuple(o) for o in backend.option_ids(tuple(options))))


class PrefixScorer:
    """Summed log-probabilities of options after ``prefix + suffix``, the prefix cached."""

    def __init__(self, backend: Any, prefix: str) -> None:
        self.backend = backend
        self.prefix = prefix
        self.prefix_ids = list(backend.prompt_ids(prefix))
        self._cache: Any = None

    def reset(self) -> None:
        """Forget the prefix's keys and values (after the weights changed, e.g. a training step)."""
        self._cache = None

    def _prefix_cache(self) -> Any:
        import torch
        from transformers import DynamicCache

        if self._cache is None:
            ids = torch.tensor([self.prefix_ids], device=self.backend.device)
            with torch.no_grad():  # not inference_mode: training reuses it under autograd
                model = self.backend.model
                out = model(input_ids=ids, use_cache=True, **{cache_keyword(model): DynamicCache()})
            self._cache = output_cache(out)
        return self._cache

    def score(self, suffixes: Sequence[str], options: Sequence[str]) -> torch.Tensor:
        """(B, K) option scores, one row per suffix (one forward pass for the whole batch)."""
        import torch

        tok = self.backend.tokenizer
        rows = [list(tok(suffix, add_special_tokens=False)["input_ids"]) for suffix in suffixes]
        if not all(rows):
            raise BackendError("prompt: the situation part of the prompt has no tokens")
        option_ids = [list(o) for o in self.backend.option_ids(tuple(options))]
        with self.backend._loaded.lock, torch.inference_mode():
            apply_threads(self.backend.threads)
            return self.score_ids(rows, option_ids)

    def score_ids(self, rows: Sequence[Sequence[int]], option_ids: Sequence[Sequence[int]]) -> torch.Tensor:
        """:meth:`score` on token ids. Differentiable in the suffix and options (training calls it
        with gradients; the prefix's keys and values are constants of the step)."""
        import copy

        import torch

        p = len(self.prefix_ids)
        layouts = []
        for ids in rows:
            n, seq, pos, spans = len(ids), list(ids), list(range(p, p + len(ids))), []
            for o in option_ids:
                spans.append((len(seq), len(o)))
                seq += o
                pos += range(p + n, p + n + len(o))
            layouts.append((n, seq, pos, spans))
        total = max(len(seq) for _, seq, _, _ in layouts)
        batch = len(layouts)
        allow = torch.zeros(batch, total, p + total, dtype=torch.bool)
        input_ids = torch.zeros(batch, total, dtype=torch.long)
        positions = torch.zeros(batch, total, dtype=torch.long)
        for b, (n, seq, pos, spans) in enumerate(layouts):
            input_ids[b, : len(seq)] = torch.tensor(seq)
            positions[b, : len(pos)] = torch.tensor(pos)
            allow[b, : len(seq), :p] = True
            allow[b, :n, p : p + n] = torch.ones(n, n, dtype=torch.bool).tril()
            for start, length in spans:
                allow[b, start : start + length, p : p + n] = True
                block = torch.ones(length, length, dtype=torch.bool).tril()
                allow[b, start : start + length, p + start : p + start + length] = block
            idle = torch.arange(len(seq), total)
            allow[b, idle, p + idle] = True  # padding attends to itself only
        model = self.backend.model
        device = self.backend.device
        mask = torch.zeros(allow.shape, dtype=model.dtype).masked_fill(~allow, torch.finfo(model.dtype).min)[:, None]
        cache = copy.deepcopy(self._prefix_cache())
        if batch > 1:
            cache.batch_repeat_interleave(batch)
        # the suffix's last token predicts an option's first; token j > 0 is predicted at start + j - 1
        wanted = [
            [[n - 1] + [start + j - 1 for j in range(1, length)] for start, length in spans]
            for n, _, _, spans in layouts
        ]
        keep = _kept_positions(wanted)
        extra = {"logits_to_keep": keep.to(device)} if _keeps_logits(model) else {}
        out = model(
            input_ids=input_ids.to(device),
            attention_mask=mask.to(device),
            position_ids=positions.to(device),
            use_cache=True,
            **{cache_keyword(model): cache},
            **extra,
        )
        logprobs = torch.log_softmax(out.logits.float(), dim=-1)  # (B, kept or all positions, V)
        missing = torch.tensor(-math.inf, device=logprobs.device)
        scored = []
        for b, per_option in enumerate(wanted):
            where = {int(q): k for k, q in enumerate(keep[b])} if extra else None
            sums = []
            for predicting, o in zip(per_option, option_ids):
                at = predicting if where is None else [where[q] for q in predicting]
                sums.append(logprobs[b, at, list(o)].sum())
            scored.append(torch.stack(sums + [missing] * (len(option_ids) - len(sums))))
        return torch.stack(scored)


def _kept_positions(wanted: Sequence[Sequence[Sequence[int]]]) -> torch.Tensor:
    """(B, P) the positions whose logits are read, per row (padded with the row's last one), so the
    vocabulary projection runs on those few positions instead of every token of the suffix."""
    import torch

    rows = [sorted({q for predicting in per_option for q in predicting}) for per_option in wanted]
    width = max(len(r) for r in rows)
    return torch.tensor([r + [r[-1]] * (width - len(r)) for r in rows], dtype=torch.long)


def _keeps_logits(model: Any) -> bool:
    """Whether the model's forward takes ``logits_to_keep`` as positions (transformers' causal LMs do)."""
    import inspect

    base = model.get_base_model() if hasattr(model, "get_base_model") else model
    return "logits_to_keep" in inspect.signature(base.forward).parameters


__all__ = ["PrefixScorer", "split_tree"]
