"""The batched kitchen: N kitchens of one layout stepped together in numpy (no torch).

* :class:`VectorKitchen`: the arrays and the batched rules (``transition``), with conversion of
  any batch entry to and from :class:`~overcooked_pz.state.OvercookedState`;
* :class:`BatchObserver`: lossless grid and feature-vector observations of every agent;
* :class:`overcooked_pz.vector.featurize.BatchFeaturizer`: Carroll et al.'s ``featurized``
  observation of every kitchen (what the shipped BC partner reads);
* :class:`BatchedKitchen`: both together with rewards and automatic reset at the horizon;
* :class:`overcooked_pz.vector.gym_env.KitchenVectorEnv`: a Gymnasium ``VectorEnv`` (self-play),
  what ``gymnasium.make_vec("overcooked_pz/Kitchen-v0", num_envs=...)`` builds.
"""

from overcooked_pz.vector.batched import BatchedKitchen, BatchStep
from overcooked_pz.vector.kitchen import VectorKitchen
from overcooked_pz.vector.observe import BatchObserver

__all__ = ["BatchObserver", "BatchStep", "BatchedKitchen", "VectorKitchen"]
