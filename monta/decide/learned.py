"""``decide: learned``: the learned chooser picks among the counterfactual candidates without simulating.

The chooser (:mod:`monta.training.chooser`, trained by ``overcooked-pz train-chooser`` on other kitchens)
scores the candidates the simulation would try from the planner's signals of the moment
(:mod:`monta.features.candidate_rows`); it is asked through the clock as module ``chooser``. The monitor
is asked every ``monitor_every`` ticks beside it, and its "adapt" also calls for a decision. The
human is asked to wait only until it shows it does not listen (it moves within
:data:`~monta.memory.LISTEN_TICKS` ticks of a request).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from monta.decide.loop import CandidateDecider
from monta.features.candidate_rows import Context
from monta.goals import Goals
from monta.memory import Memory
from monta.monitoring import Monitor
from monta.training.chooser import ChooserDecision, LearnedChooser
from overcooked_pz.adaptation.candidates import CounterfactualConfig, PartnerModel, candidates, preferred_first
from overcooked_pz.state import OvercookedState


class LearnedDecider(CandidateDecider):
    """The chooser's pick, asked when there is trouble or the monitor says "adapt"."""

    module = "chooser"
    watches_listener = True

    def __init__(
        self, config: CounterfactualConfig, memory: Memory, decide_every: int, monitor: Monitor, goals: Goals
    ) -> None:
        super().__init__(config, memory, decide_every)
        self.monitor = monitor
        self.goals = goals
        self.chooser: LearnedChooser | None = None  # loaded (or built) when the episode starts

    def step(self, state: OvercookedState) -> None:
        """Hear the monitor (its latest verdict is :attr:`alarm`), then the candidate loop."""
        monitor = self.monitor
        if monitor.idle and monitor.due(state):
            situation = self.goals.situation(state)
            if situation is not None:
                monitor.ask(state, situation)
        decision = monitor.collect(state)
        if decision is not None:
            self.alarm = decision.adapt
        super().step(state)

    def ask(self, state: OvercookedState) -> Any:
        assert self.seat is not None
        return self.seat.think(self.module, self._choose, state)

    def _choose(self, state: OvercookedState) -> ChooserDecision:
        """The chooser's pick among the candidates the simulation would try (asking the human only
        while the partner seems to listen)."""
        seat, memory = self.seat, self.memory
        assert seat is not None and self.chooser is not None
        config = self.config if memory.listens else replace(self.config, partner=PartnerModel())
        incumbent = memory.incumbent()
        pool = preferred_first(candidates(seat.layout, state, seat.index, config), incumbent)
        context = Context(memory.stalled, memory.listens, incumbent)
        return self.chooser.choose(seat.layout, state, seat.index, pool, context)


__all__ = ["LearnedDecider"]
