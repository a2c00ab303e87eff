"""Live situations: what goes wrong in real games, beyond two moving greedy paths (filled below)."""

from __future__ import annotations

from overcooked_pz.layout import Layout
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import Subtask, interact_cost, valid_subtasks


def standin_goal(layout: Layout, state: OvercookedState, agent: int) -> Subtask | None:
    """The goal an agent without a greedy subtask is judged by: its cheapest valid subtask (what
    it could still do from here), None when it can do nothing at all."""
    me = state.players[agent]
    options = [s for s in valid_subtasks(layout, state, agent) if s.target is not None]
    if not options:
        return None
    return min(options, key=lambda s: (interact_cost(layout, me, s.target), s.sort_key))
