"""Planning tools shared by agents, scenario labels and analysis: one BFS, one collision rule,
two-agent Conflict-Based Search, and candidate adaptation plans."""

from overcooked_pz.planning.adaptation import AdaptationPlan, BestAdaptation, adaptation_plans, arrival, best_adaptation
from overcooked_pz.planning.bfs import Plan, distances, interact_cost, plan_to_cell, plan_to_interact, search
from overcooked_pz.planning.cbs import CBSResult, NoPlanError, cbs
from overcooked_pz.planning.collisions import Collision, collisions, first_collision, plans_collide

__all__ = [
    "AdaptationPlan",
    "BestAdaptation",
    "CBSResult",
    "Collision",
    "NoPlanError",
    "Plan",
    "adaptation_plans",
    "arrival",
    "best_adaptation",
    "cbs",
    "collisions",
    "distances",
    "first_collision",
    "interact_cost",
    "plan_to_cell",
    "plan_to_interact",
    "plans_collide",
    "search",
]
