"""Faster CPU kernels for a loaded causal LM's linear layers (inference only).

``prepack``: every remaining ``nn.Linear`` (the decoder's and the output head's) runs oneDNN's fp32
matrix product on weights reordered once for it, instead of MKL's ``sgemm`` repacking them every
call. The same products in another summation order: the log-probs agree within float tolerance
and the answers are the same (``tests/test_adapter_latency.py``). Why: on this AVX2 CPU with the
adapters' 60-100 new tokens a call it cut the decoder's products by ~16% and the 49,152-row output
head by ~35% in CPU time (docs/adapter-latency.md, section 7).
"""

from __future__ import annotations

import copy
from functools import cache
from typing import Any

from .base import BackendError


def _torch() -> Any:
    try:
        import torch
    except ImportError as exc:
        raise BackendError(f"prepack: needs torch ({exc}); pip install 'overcooked-pz[llm]'") from None
    return torch


def can_prepack() -> bool:
    """Whether this torch has the oneDNN (mkldnn) CPU kernels ``prepack`` needs."""
    torch = _torch()
    return bool(torch.backends.mkldnn.is_available()) and hasattr(torch.ops.mkldnn, "_linear_pointwise")


def check_prepack(value: Any, device: str) -> bool:
    """``prepack`` as given (a bool), else a BackendError naming it; True needs the CPU and oneDNN
    (checked before any model is loaded)."""
    if not isinstance(value, bool):
        raise BackendError(f"prepack: expected true or false, got {value!r}")
    if value and device != "cpu":
        raise BackendError(f"prepack: true runs on the CPU only, not device {device!r}")
    if value and not can_prepack():
        raise BackendError("prepack: true needs torch built with oneDNN (mkldnn), which this torch lacks")
    return value


@cache
def _packed_linear_class() -> type:
    """:class:`PackedLinear`'s class, made on first use (so this module imports without torch)."""
    torch = _torch()

    class PackedLinear(torch.nn.Module):
        """An ``nn.Linear`` whose weight is reordered once for oneDNN (fp32, CPU; forward only)."""

        def __init__(self, linear: Any) -> None:
            super().__init__()
            self.in_features, self.out_features = linear.in_features, linear.out_features
            weight = linear.weight.detach().float().contiguous()
            self._packed = torch.ops.mkldnn._reorder_linear_weight(weight, None)
            self.bias = None if linear.bias is None else linear.bias.detach().float()

        def forward(self, x: Any) -> Any:
            return torch.ops.mkldnn._linear_pointwise(x, self._packed, self.bias, "none", [], "")

        def __deepcopy__(self, memo: dict) -> Any:  # an opaque oneDNN tensor has no storage to copy
            raise BackendError("prepack: a prepacked model cannot be copied; prepack the copy instead")

        def extra_repr(self) -> str:
            return f"in_features={self.in_features}, out_features={self.out_features}, bias={self.bias is not None}"

    return PackedLinear


def __getattr__(name: str) -> Any:
    if name == "PackedLinear":  # ``from monta.backends.cpu_kernels import PackedLinear``
        return _packed_linear_class()
    raise AttributeError(name)


def prepack_linears(model: Any, private: bool = False) -> Any:
    """A copy of ``model`` whose plain fp32 ``nn.Linear`` layers are :class:`PackedLinear` (dynamic
    int8 layers and other modules are left as they are); ``model`` itself is not changed (a loaded
    model may be shared), unless ``private`` says nobody else holds it (then it is packed in place,
    not copied). CPU, inference only."""
    torch = _torch()
    packed = model if private else copy.deepcopy(model)
    for parent in list(packed.modules()):
        for name, child in list(parent.named_children()):
            if type(child) is torch.nn.Linear and child.weight.dtype == torch.float32:
                setattr(parent, name, _packed_linear_class()(child))
    return packed.eval()


def packed_count(model: Any) -> int:
    """How many of ``model``'s linear layers are prepacked (for logs and tests)."""
    return sum(isinstance(m, _packed_linear_class()) for m in model.modules())
