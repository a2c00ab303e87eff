"""Planning tools shared by agents, scenario labels and analysis: one BFS, one collision rule,
two-agent Conflict-Based Search, and candidate adaptation plans."""

from overcooked_pz.planning.bfs import Plan, distances, interact_cost, plan_to_cell, plan_to_interact, search

__all__ = ["Plan", "distances", "interact_cost", "plan_to_cell", "plan_to_interact", "search"]
