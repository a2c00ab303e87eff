"""The instruction-following partner :class:`InstructableGreedy`: a :class:`GreedyAgent` that acts
on ``Message.intent``, the stand-in for a human in closed-loop runs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from baselines.greedy import GreedyAgent, adjacent
from overcooked_pz.constants import ACTION_STAY, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.policy import Message, cell_of
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import DROP_ITEM, PICKUP_ITEM, PICKUP_OF, Subtask, resolve_target, subtask_done


@dataclass
class _Instruction:
    """An accepted instruction waiting for its reaction delay, then executed."""

    intent: dict[str, Any]
    sender: int
    start: int
    arrived: int | None = None
    sender_at_arrival: Pos | None = None
    picked: bool = False


ADAPT_ACTIONS = ("adapt_to", "move_to", "goto")


class InstructableGreedy(GreedyAgent):
    """A :class:`GreedyAgent` that follows the partner's instructions (``Message.intent``):

    - ``{"action": "adapt_to", "cell": [x, y]}``: walk to the cell and wait there until the
      instructor's path is clear (it has moved and is no longer next to us, or it reached the
      end of ``intent["path"]`` when given), or ``adapt_timeout`` ticks after arriving; then resume.
    - ``{"action": "pickup", "item": "dish"}``: put down what it holds, pick that item up.
    - ``{"action": "drop", "item": "onion", "cell": [x, y]}``: get the item if needed, put it on
      that counter (the nearest empty one without a cell).
    - ``{"action": "wait", "ticks": n}``: stay ``n`` ticks (default 5).
    - ``{"action": "subtask", "subtask": "pot ingredient into pot at (2, 0)"}``: do that subtask.

    Each instruction is accepted with probability ``compliance`` and acted on ``reaction_delay``
    ticks after it was sent; a newer one replaces the current one. Counts go to
    ``instructions_followed`` / ``instructions_ignored`` / ``instructions_completed``.
    """

    name = "instructable"

    def __init__(
        self,
        compliance: float = 1.0,
        reaction_delay: int = 0,
        adapt_timeout: int = 20,
        **greedy: Any,
    ) -> None:
        if not 0 <= compliance <= 1:
            raise UserError(f"compliance: {compliance} is not a probability in [0, 1]")
        if reaction_delay < 0 or adapt_timeout < 1:
            raise UserError("reaction_delay must be >= 0 and adapt_timeout >= 1")
        super().__init__(**greedy)
        self.compliance = compliance
        self.reaction_delay = reaction_delay
        self.adapt_timeout = adapt_timeout
        self.instruction: _Instruction | None = None
        self._prev: OvercookedState | None = None

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        for key in ("instructions_followed", "instructions_ignored", "instructions_completed"):
            self.stats.counters.setdefault(key, 0)
        self.instruction = None
        self._prev = None

    def receive(self, message: Message) -> None:
        if message.kind != "instruction" or not message.intent.get("action"):
            return
        if self.rng.random() >= self.compliance:
            self.stats.count("instructions_ignored")
            return
        self.stats.count("instructions_followed")
        self.instruction = _Instruction(dict(message.intent), message.sender, message.timestep + self.reaction_delay)

    def _act(self, state: OvercookedState) -> int:
        prev, self._prev = self._prev, state
        todo = self.instruction
        if todo is None or state.timestep < todo.start:
            return super()._act(state)
        action = self._follow(state, prev, todo)
        if action is None:
            self.instruction = None
            self.stats.count("instructions_completed")
            return super()._act(state)
        return action

    def _follow(self, state: OvercookedState, prev: OvercookedState | None, todo: _Instruction) -> int | None:
        """The action for the current instruction, or None when it is finished (or impossible)."""
        kind = todo.intent["action"]
        if kind in ADAPT_ACTIONS:
            return self._adapt(state, todo)
        if kind == "wait":
            return ACTION_STAY if state.timestep < todo.start + int(todo.intent.get("ticks", 5)) else None
        if kind == "pickup":
            return self._pickup(state, str(todo.intent.get("item", "")))
        if kind == "drop":
            return self._drop(state, todo)
        if kind == "subtask":
            return self._subtask(state, prev, todo)
        return None

    def _adapt(self, state: OvercookedState, todo: _Instruction) -> int | None:
        assert self.layout is not None
        try:
            cell = cell_of(todo.intent["cell"])
        except (KeyError, TypeError, ValueError, IndexError):
            return None
        me = state.players[self.index]
        if cell not in self.layout.floor or state.timestep > todo.start + 3 * self.adapt_timeout:
            return None
        sender = state.players[todo.sender].position if todo.sender < len(state.players) else None
        if me.position != cell:
            return self.action_to_cell(state, cell)
        if todo.arrived is None:
            todo.arrived, todo.sender_at_arrival = state.timestep, sender
        if state.timestep - todo.arrived >= self.adapt_timeout:
            return None
        if sender is not None and self._path_clear(todo, sender, me.position):
            return None
        return ACTION_STAY

    def _path_clear(self, todo: _Instruction, sender: Pos, me: Pos) -> bool:
        path = todo.intent.get("path")
        if path:
            return sender == cell_of(path[-1])
        return sender != todo.sender_at_arrival and not adjacent(sender, me)

    def _pickup(self, state: OvercookedState, item: str) -> int | None:
        me = state.players[self.index]
        if item not in PICKUP_OF:
            return None
        if me.held is not None:
            if me.held.name == item:
                return None
            return self._do(state, Subtask(DROP_ITEM))
        return self._do(state, Subtask(PICKUP_OF[item]))

    def _drop(self, state: OvercookedState, todo: _Instruction) -> int | None:
        me = state.players[self.index]
        item = str(todo.intent.get("item", ""))
        cell = todo.intent.get("cell")
        target = cell_of(cell) if cell is not None else None
        if me.held is None:
            if todo.picked:
                return None  # dropped
            if item not in PICKUP_OF:
                return None
            return self._do(state, Subtask(PICKUP_OF[item]))
        if item and me.held.name != item:
            return self._do(state, Subtask(DROP_ITEM)) if not todo.picked else None
        todo.picked = True
        if target is not None and target in state.objects:
            target = None
        return self._do(state, Subtask(DROP_ITEM, target))

    def _subtask(self, state: OvercookedState, prev: OvercookedState | None, todo: _Instruction) -> int | None:
        assert self.layout is not None
        try:
            subtask = Subtask.parse(str(todo.intent.get("subtask", "")))
        except ValueError:
            return None
        if (
            prev is not None
            and todo.arrived is not None
            and subtask_done(self.layout, prev, state, self.index, subtask)
        ):
            return None
        todo.arrived = state.timestep
        if state.timestep > todo.start + 3 * self.adapt_timeout:
            return None
        return self._do(state, subtask)

    def _do(self, state: OvercookedState, subtask: Subtask) -> int | None:
        assert self.layout is not None
        resolved = resolve_target(self.layout, state, self.index, subtask)
        if resolved is None or resolved.target is None:
            return None
        if subtask.kind == PICKUP_ITEM and resolved.target not in state.objects:
            return None
        return self.action_towards(state, resolved.target)
