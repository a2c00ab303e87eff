"""``decide: simulate``: counterfactual play, MonTA-oracle's decision (the planning-tool upper bound).

Each decision is :func:`~overcooked_pz.adaptation.labels.counterfactual.counterfactual_label`: every
candidate (keep working greedily, stay, park on a pocket cell, give way, change subtask, ask the
human to wait or to give way) is played ``horizon`` ticks against the partner model, and the best
is adopted, so the robot does at least as well as the trivial strategies over the simulated
horizon. It is asked through the clock as module ``simulate`` (its wall time is real thinking time
under a real-time clock, and is reported apart from the monitor's).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from monta.decide.loop import CandidateDecider
from monta.memory import Memory
from overcooked_pz.adaptation.candidates import Candidate, CounterfactualConfig
from overcooked_pz.adaptation.labels.counterfactual import counterfactual_label
from overcooked_pz.state import OvercookedState

LIVE_HORIZON = 100
"""MonTA-oracle's default simulation horizon: 40 ticks (the labels' default) is too short to see a
delivery in the tight kitchens, so the robot flips back to greedy work that deadlocks later
(measured on monta_19 with a greedy partner, seeds 0-2: 0/40/80 at 40 ticks, 100/100/100 at 100)."""

Pick = Callable[["SimulateDecider", OvercookedState, Any], Candidate]
"""What to play of a landed label (default its best): the chooser's harvest records and explores here."""


class SimulateDecider(CandidateDecider):
    """Simulates every candidate with ``config.partner`` (see the module docstring)."""

    module = "simulate"

    def __init__(self, config: CounterfactualConfig, memory: Memory, decide_every: int) -> None:
        super().__init__(config, memory, decide_every)
        self.pick: Pick | None = None

    def ask(self, state: OvercookedState) -> Any:
        seat = self.seat
        assert seat is not None
        return seat.think(
            self.module,
            counterfactual_label,
            seat.layout,
            state,
            seat.index,
            self.config,
            pending=self.memory.pending,
            prefer=self.memory.incumbent(),
            seed=state.timestep,
        )

    def landed(self, state: OvercookedState, label: Any) -> None:
        self.adopt(state, label.best if self.pick is None else self.pick(self, state, label))


__all__ = ["LIVE_HORIZON", "Pick", "SimulateDecider"]
