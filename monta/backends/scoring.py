"""The one option scorer: every answer option of a prompt scored in ONE forward pass.

Each sequence is the prompt followed by every option, with a tree attention mask (the prompt is
causal; each option sees the prompt and itself, never another option) and positions restarting
after the prompt, so option ``k`` gets exactly the log-probability it would get as the prompt's
only continuation. A batch pads its sequences to one length. Inference
(:meth:`monta.backends.local.LocalTransformersBackend.score_options`, a batch of one) and LoRA
training (:mod:`monta.training.lora`, a batch of examples, with gradients) both call
:func:`score_option_trees`, so a tuned model is trained on the very numbers it is judged by.
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import torch


@dataclass(frozen=True)
class OptionTree:
    """A prompt's token ids and each option's token ids (as the backend tokenises them)."""

    prompt_ids: tuple[int, ...]
    option_ids: tuple[tuple[int, ...], ...]


MIN_PREFIX = 16
"""Fewer shared prompt tokens than this are not worth a cached prefix."""


@dataclass
class PrefixCache:
    """The key/value cache of a prompt prefix shared by many calls (a model's fixed instructions)."""

    ids: tuple[int, ...]
    cache: Any

    @property
    def length(self) -> int:
        return len(self.ids)


def cache_keyword(model: Any) -> str:
    """The forward keyword that passes a KV cache: ``cache`` on transformers releases that renamed
    it (5.2x: the old name warns on every process), ``past_key_values`` before (a PEFT wrapper is
    looked through to its base model)."""
    base = model.get_base_model() if hasattr(model, "get_base_model") else model
    return _cache_keyword_of(type(base))


@lru_cache(maxsize=32)
def _cache_keyword_of(cls: type) -> str:
    """:func:`cache_keyword` per model class (it runs on every scoring call)."""
    try:
        parameters = inspect.signature(cls.forward).parameters
    except (TypeError, ValueError, AttributeError):
        return "past_key_values"
    return "cache" if "cache" in parameters else "past_key_values"


def output_cache(out: Any) -> Any:
    """The KV cache a forward pass returned, under either transformers name."""
    cache = out.get("cache") if hasattr(out, "get") else None
    return cache if cache is not None else out.past_key_values


def prefix_cache(model: Any, ids: Sequence[int], device: str) -> PrefixCache:
    """One forward pass over ``ids``, kept as a reusable KV cache (call under ``inference_mode``)."""
    import torch

    out = model(input_ids=torch.tensor([list(ids)], device=device), use_cache=True)
    return PrefixCache(tuple(ids), output_cache(out))


def shared_prefix(a: Sequence[int], b: Sequence[int]) -> int:
    """How many leading token ids two prompts share."""
    n = 0
    for x, y in zip(a, b):
        if x != y:
            break
        n += 1
    return n


def score_option_trees(
    model: Any, trees: Sequence[OptionTree], device: str, prefix: PrefixCache | None = None
) -> torch.Tensor:
    """(B, K) summed log-probs of each tree's options (``-inf`` where a tree has fewer than K).

    Differentiable (no ``inference_mode`` here: callers that do not train enter it themselves).
    ``prefix``: the KV cache of the prompts' first ``prefix.length`` tokens (one tree only), so
    only the rest of the prompt and the options are computed; the cache is left as it was.
    """
    import torch

    skip = 0 if prefix is None else prefix.length
    if skip and len(trees) != 1:
        raise ValueError("a cached prefix scores one tree at a time")
    layouts = []
    for tree in trees:
        rest = tree.prompt_ids[skip:]
        n, ids, pos, spans = len(rest), list(rest), list(range(skip, skip + len(rest))), []
        for o in tree.option_ids:
            spans.append((len(ids), len(o)))
            ids += o
            pos += range(skip + n, skip + n + len(o))
        layouts.append((n, ids, pos, spans))
    total = max(len(ids) for _, ids, _, _ in layouts)
    n_opts = max(len(t.option_ids) for t in trees)
    allow = torch.zeros(len(trees), total, total, dtype=torch.bool)
    input_ids = torch.zeros(len(trees), total, dtype=torch.long)
    positions = torch.zeros(len(trees), total, dtype=torch.long)
    for b, (n, ids, pos, spans) in enumerate(layouts):
        input_ids[b, : len(ids)] = torch.tensor(ids)
        positions[b, : len(pos)] = torch.tensor(pos)
        allow[b, :n, :n] = torch.ones(n, n, dtype=torch.bool).tril()
        for start, length in spans:
            allow[b, start : start + length, :n] = True
            allow[b, start : start + length, start : start + length] = torch.ones(
                length, length, dtype=torch.bool
            ).tril()
        idle = torch.arange(len(ids), total)
        allow[b, idle, idle] = True  # padding attends to itself only (never an all-masked row)
    first = min(n for n, _, _, _ in layouts) - 1  # the earliest row that predicts a token: a prompt's last
    keep = total - first
    dtype = model.dtype
    if skip:
        allow = torch.cat([torch.ones(len(trees), total, skip, dtype=torch.bool), allow], dim=-1)
    mask = torch.zeros(allow.shape, dtype=dtype).masked_fill(~allow, torch.finfo(dtype).min)[:, None]
    cached = {} if prefix is None else {cache_keyword(model): prefix.cache}
    out = model(
        input_ids=input_ids.to(device),
        attention_mask=mask.to(device),
        position_ids=positions.to(device),
        logits_to_keep=keep,
        use_cache=prefix is not None,
        **cached,
    )
    if prefix is not None:
        prefix.cache.crop(skip - prefix.cache.get_seq_length())  # drop what this call appended
    logprobs = torch.log_softmax(out.logits[:, -keep:].float(), dim=-1)
    missing = torch.tensor(-math.inf, device=logprobs.device)
    rows = []
    for b, ((n, _, _, spans), tree) in enumerate(zip(layouts, trees)):
        sums = []
        for (start, length), o in zip(spans, tree.option_ids):
            # the prompt's last token predicts every option's first; token j > 0 is predicted at start + j - 1
            predicting = [n - 1] + [start + j - 1 for j in range(1, length)]
            sums.append(logprobs[b, [p - first for p in predicting], list(o)].sum())
        rows.append(torch.stack(sums + [missing] * (n_opts - len(sums))))
    return torch.stack(rows)


# ------------------------------------------------------------------ the trie scorer (inference)


@dataclass(frozen=True)
class OptionTrie:
    """The options' token prefixes, each computed once: node ``i`` is the token ``tokens[i]`` at
    ``depths[i]`` tokens after the prompt, below node ``parents[i]`` (-1: the prompt itself).

    Only tokens that predict another are nodes (an option's last token is never an input), so
    ``" you (1,2)"`` and ``" you (1,3)"`` share the nodes of ``" you (1,"`` and add one each.
    ``predictors[k]``: the nodes whose outputs predict option ``k``'s tokens 1.. (token 0 is
    predicted by the prompt's last token).
    """

    tokens: tuple[int, ...]
    depths: tuple[int, ...]
    parents: tuple[int, ...]
    predictors: tuple[tuple[int, ...], ...]

    @classmethod
    def build(cls, option_ids: Sequence[Sequence[int]]) -> OptionTrie:
        index: dict[tuple[int, ...], int] = {}
        tokens: list[int] = []
        depths: list[int] = []
        parents: list[int] = []
        predictors = []
        for option in option_ids:
            o = tuple(option)
            for j in range(len(o) - 1):
                key = o[: j + 1]
                if key not in index:
                    index[key] = len(tokens)
                    tokens.append(o[j])
                    depths.append(j)
                    parents.append(index[o[:j]] if j else -1)
            predictors.append(tuple(index[o[: j + 1]] for j in range(len(o) - 1)))
        return cls(tuple(tokens), tuple(depths), tuple(parents), tuple(predictors))

    def ancestors(self, node: int) -> list[int]:
        """``node`` and every node above it (the tokens it attends to after the prompt)."""
        out = []
        while node >= 0:
            out.append(node)
            node = self.parents[node]
        return out


def score_option_trie(model: Any, tree: OptionTree, device: str, prefix: PrefixCache | None = None) -> torch.Tensor:
    """(K,) summed log-probs of one tree's options, equal to :func:`score_option_trees` (within float
    tolerance) at a fraction of the tokens: the prompt (after ``prefix``'s cached tokens), then the
    options' shared prefixes once each (:class:`OptionTrie`), in one forward pass. Each node sees the
    prompt, its ancestors and itself at the position it has in its options, so its output is the one
    every option through it would get alone. For inference (callers enter ``inference_mode``);
    ``prefix`` is left as it was."""
    import torch

    if any(not o for o in tree.option_ids):
        raise ValueError("an option has no tokens")
    skip = 0 if prefix is None else prefix.length
    rest = tree.prompt_ids[skip:]
    if not rest:
        raise ValueError("the cached prefix must leave at least one prompt token")
    trie = OptionTrie.build(tree.option_ids)
    n, m = len(rest), len(trie.tokens)
    total = n + m
    allow = torch.zeros(total, skip + total, dtype=torch.bool)
    allow[:, :skip] = True
    allow[:n, skip : skip + n] = torch.ones(n, n, dtype=torch.bool).tril()
    allow[n:, skip : skip + n] = True
    rows = [n + i for i in range(m) for _ in trie.ancestors(i)]
    cols = [skip + n + a for i in range(m) for a in trie.ancestors(i)]
    allow[rows, cols] = True
    input_ids = torch.tensor([list(rest) + list(trie.tokens)])
    positions = torch.tensor([list(range(skip, skip + n)) + [skip + n + d for d in trie.depths]])
    dtype = model.dtype
    mask = torch.zeros(allow.shape, dtype=dtype).masked_fill(~allow, torch.finfo(dtype).min)[None, None]
    cached = {} if prefix is None else {cache_keyword(model): prefix.cache}
    out = model(
        input_ids=input_ids.to(device),
        attention_mask=mask.to(device),
        position_ids=positions.to(device),
        logits_to_keep=m + 1,
        use_cache=prefix is not None,
        **cached,
    )
    if prefix is not None:
        prefix.cache.crop(skip - prefix.cache.get_seq_length())  # drop what this call appended
    logprobs = torch.log_softmax(out.logits[0, -(m + 1) :].float(), dim=-1)  # row 0: the prompt's last token
    owner, at, token = [], [], []
    for k, (option, nodes) in enumerate(zip(tree.option_ids, trie.predictors)):
        owner += [k] * len(option)
        at += [0] + [1 + node for node in nodes]
        token += list(option)
    picked = logprobs[at, token]
    return torch.zeros(len(tree.option_ids), dtype=picked.dtype, device=picked.device).index_add_(
        0, torch.tensor(owner, device=picked.device), picked
    )


def extend_prefix(model: Any, prefix: PrefixCache, ids: Sequence[int], device: str) -> PrefixCache:
    """``prefix`` grown by ``ids`` (its cache extended in place by one forward pass over them only;
    call under ``inference_mode``)."""
    import torch

    start = prefix.length
    model(
        input_ids=torch.tensor([list(ids)], device=device),
        position_ids=torch.arange(start, start + len(ids), device=device)[None],
        use_cache=True,
        **{cache_keyword(model): prefix.cache},
    )
    return PrefixCache(prefix.ids + tuple(ids), prefix.cache)
