"""The batched kitchen: N kitchens of one layout stepped together in numpy (no torch).

* :class:`VectorKitchen`: the arrays and the batched rules (``transition``), with conversion of
  any batch entry to and from :class:`~overcooked_pz.state.OvercookedState`;
* :class:`BatchObserver`: lossless grid and feature-vector observations of every agent;
* :class:`BatchedKitchen`: both together with rewards and automatic reset at the horizon.
"""

from overcooked_pz.vector.kitchen import VectorKitchen
from overcooked_pz.vector.observe import BatchObserver

__all__ = ["BatchObserver", "VectorKitchen"]
