"""One live game between a person in the browser and an agent partner, one tick at a time.

Kept apart from the server so the rules of live play are testable without a socket: the
person's latest key press in a tick is their action (none counts as stay); the agent thinks on a
worker thread from the moment a state exists, and if its answer is not in by the next tick it
stays for that tick (a slow model never stalls the game). A late answer is played on the tick it
lands, as the realtime clock lands a slow decision ``ceil(latency * tick_hz)`` ticks late, and
the agent is then asked again on the current state. The person's messages
reach the agent's ``receive`` on the same worker thread, before its next ``act``, so a policy
never sees two threads at once.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Mapping
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from overcooked_pz.clock import WallClock
from overcooked_pz.constants import ACTION_NAMES, ACTION_STAY
from overcooked_pz.errors import UserError
from overcooked_pz.harness.runner import intended_targets
from overcooked_pz.layout import Layout
from overcooked_pz.policy import Message, Policy
from overcooked_pz.rules import initial_state, is_collision, step
from overcooked_pz.state import OvercookedState
from overcooked_pz.web.recording import GameMeta, Recorder

log = logging.getLogger(__name__)

ACTIONS_BY_NAME: Mapping[str, int] = MappingProxyType({name: i for i, name in enumerate(ACTION_NAMES)})
"""The only action names the browser may send."""
MAX_CHAT_CHARS = 280
"""Longest message a person may type; longer ones are refused, not cut."""
MESSAGE_KINDS = ("instruction", "notice", "chat")
CHAT_BURST, CHAT_WINDOW_S = 10, 10.0
"""At most this many messages from a person in this many seconds (a stuck key cannot flood the agent)."""
QUICK_REPLIES: Mapping[str, str] = MappingProxyType({"ok": "ok", "yes": "ok", "no": "no"})
"""Answers an agent can read from ``intent["reply"]`` without parsing text (the OK / No buttons)."""


@dataclass(frozen=True)
class GameConfig:
    """What every game of a server shares (the CLI's options)."""

    layout: str = "cramped_room"
    partner: str = "greedy"
    partner_params: Mapping[str, Any] = field(default_factory=dict)
    tick_hz: float = 6.0
    horizon: int = 400
    agent_index: int = 0

    @property
    def human_index(self) -> int:
        return 1 - self.agent_index

    def check(self) -> GameConfig:
        """Raise :class:`UserError` on settings a game cannot run with."""
        if not 0.5 <= self.tick_hz <= 60:
            raise UserError(f"--tick-hz: expected 0.5..60 ticks a second, got {self.tick_hz:g}")
        if not 1 <= self.horizon <= 100_000:
            raise UserError(f"--horizon: expected 1..100000 ticks, got {self.horizon}")
        if self.agent_index not in (0, 1):
            raise UserError(f"agent index must be 0 or 1, got {self.agent_index}")
        return self


@dataclass(frozen=True)
class PanelMessage:
    """A line of the communication panel, as the browser shows it and the database keeps it."""

    sender: int
    role: str
    kind: str
    text: str
    intent: Mapping[str, Any]
    tick: int
    seconds: float

    def to_json(self) -> dict[str, Any]:
        return {
            "sender": self.sender,
            "role": self.role,
            "kind": self.kind,
            "text": self.text,
            "intent": dict(self.intent),
            "tick": self.tick,
            "seconds": round(self.seconds, 2),
        }


@dataclass(frozen=True)
class TickResult:
    """What one tick produced, for the server to send."""

    tick: int
    actions: tuple[int, ...]
    reward: float
    agent_missed: bool
    messages: tuple[PanelMessage, ...]
    over: bool


@dataclass(frozen=True)
class _AgentAnswer:
    action: int
    outbox: tuple[Message, ...]
    seconds: float
    error: str | None = None


def action_index(name: Any) -> int:
    """The action of a name the browser sent; anything else is a :class:`UserError`."""
    if not isinstance(name, str) or name not in ACTIONS_BY_NAME:
        raise UserError(f"unknown action {str(name)[:40]!r} (known: {', '.join(ACTION_NAMES)})")
    return ACTIONS_BY_NAME[name]


def clean_chat(text: Any) -> str:
    """A person's message, stripped of control characters; empty or too long is refused."""
    if not isinstance(text, str):
        raise UserError("message text must be a string")
    text = "".join(ch for ch in text if ch.isprintable()).strip()
    if not text:
        raise UserError("empty message")
    if len(text) > MAX_CHAT_CHARS:
        raise UserError(f"message too long ({len(text)} characters; at most {MAX_CHAT_CHARS})")
    return text


class Game:
    """A running game: state, score, the agent's worker thread and the panel's messages."""

    def __init__(
        self,
        config: GameConfig,
        layout: Layout,
        policy: Policy,
        session: str,
        recorder: Recorder | None = None,
        seed: int = 0,
    ) -> None:
        self.config = config
        self.layout = layout
        self.policy = policy
        self.session = session
        self.recorder = recorder
        self.seed = seed
        self.state: OvercookedState = initial_state(layout)
        self.tick = 0
        self.status = "running"
        self.score = 0.0
        self.score_by_agent = [0.0, 0.0]
        self.shaped_by_agent = [0.0, 0.0]
        self.deliveries = 0
        self.collisions = 0
        self.stuck_steps = 0
        self.missed_ticks = 0
        self.failures = 0
        self.messages: list[PanelMessage] = []
        self.pending_action = ACTION_STAY
        self._inbox: list[Message] = []
        self._chat_times: list[float] = []
        self._future: Future[_AgentAnswer] | None = None
        self._future_tick = 0
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="overcooked-pz-agent")
        policy.reset(layout, config.agent_index, seed=seed)
        self.clock = WallClock(policy.stats, config.tick_hz)
        self.game_id = 0
        if recorder is not None:
            meta = GameMeta(
                session,
                layout.name,
                config.partner,
                config.partner_params,
                config.agent_index,
                config.human_index,
                config.tick_hz,
                config.horizon,
                seed,
            )
            self.game_id = recorder.start_game(meta, self.state.to_dict())
        self._ask_agent()

    # ------------------------------------------------------------------ input
    @property
    def running(self) -> bool:
        return self.status == "running"

    @property
    def seconds(self) -> float:
        return self.tick / self.config.tick_hz

    @property
    def time_left(self) -> float:
        return max(0, self.config.horizon - self.tick) / self.config.tick_hz

    def set_action(self, name: Any) -> int:
        """The person's action for the coming tick; a later press in the same tick replaces it."""
        action = action_index(name)
        if self.running:
            self.pending_action = action
        return action

    def add_chat(self, text: Any) -> PanelMessage:
        """A message from the person: shown, recorded, and handed to the agent's ``receive``."""
        text = clean_chat(text)
        now = time.monotonic()
        self._chat_times = [t for t in self._chat_times if now - t < CHAT_WINDOW_S]
        if len(self._chat_times) >= CHAT_BURST:
            raise UserError(f"too many messages (at most {CHAT_BURST} in {CHAT_WINDOW_S:g} s)")
        self._chat_times.append(now)
        human = self.config.human_index
        reply = QUICK_REPLIES.get(text.lower().rstrip(".!"))
        intent = {"reply": reply} if reply else {}
        self._inbox.append(Message(human, text, "chat", dict(intent), self.tick))
        return self._log(human, "human", "chat", text, intent)

    def _log(self, sender: int, role: str, kind: str, text: str, intent: Mapping[str, Any]) -> PanelMessage:
        line = PanelMessage(sender, role, kind, text, dict(intent), self.tick, self.seconds)
        self.messages.append(line)
        if self.recorder is not None:
            self.recorder.record_message(self.game_id, sender, role, kind, text, line.intent, self.tick)
        return line

    # ------------------------------------------------------------------ the agent
    def _ask_agent(self) -> None:
        inbox, self._inbox = self._inbox, []
        self._future_tick = self.tick
        self._future = self._pool.submit(self._agent_work, self.state, inbox)

    def _agent_work(self, state: OvercookedState, inbox: list[Message]) -> _AgentAnswer:
        """Runs on the worker thread: deliver the person's messages, then ask for an action."""
        start = time.perf_counter()
        try:
            for message in inbox:
                self.policy.receive(message)
            action = self.policy.act(state, self.clock)
            error = None
            if isinstance(action, bool) or not hasattr(action, "__index__") or not 0 <= int(action) < len(ACTION_NAMES):
                error, action = f"invalid action {action!r}", ACTION_STAY
        except Exception as exc:  # a broken policy must not end the person's game
            log.exception("agent %s failed at tick %d", self.config.partner, state.timestep)
            action, error = ACTION_STAY, f"{type(exc).__name__}: {exc}"
        outbox, self.policy.outbox = tuple(self.policy.outbox), []
        return _AgentAnswer(int(action), outbox, time.perf_counter() - start, error)

    def _collect_agent(self) -> tuple[int, bool, list[PanelMessage]]:
        """The agent's action for this tick, whether it missed the tick, and its new messages."""
        future = self._future
        if future is None or not future.done():
            self.missed_ticks += 1
            return ACTION_STAY, True, []
        self._future = None
        answer = future.result()
        current = self._future_tick == self.tick
        if self.recorder is not None:
            self.recorder.record_latency(self.game_id, self._future_tick, "act", answer.seconds, missed=not current)
        if answer.error is not None:
            self.failures += 1
        return answer.action, False, [self._agent_line(m) for m in answer.outbox]

    def _agent_line(self, message: Message) -> PanelMessage:
        kind = message.kind if message.kind in MESSAGE_KINDS else "chat"
        intent = message.intent if isinstance(message.intent, Mapping) else {}
        return self._log(self.config.agent_index, "agent", kind, str(message.text)[:1000], intent)

    # ------------------------------------------------------------------ the tick
    def advance(self) -> TickResult:
        """Play one tick: the agent's answer (or stay), the person's latest key (or stay)."""
        if not self.running:
            raise RuntimeError("the game is over")
        agent_action, missed, lines = self._collect_agent()
        actions = [ACTION_STAY, ACTION_STAY]
        actions[self.config.agent_index] = agent_action
        actions[self.config.human_index] = self.pending_action
        self.pending_action = ACTION_STAY
        old = self.state
        self.state, info = step(self.layout, old, actions)
        self._count(old, actions, info)
        self.tick += 1
        self.clock.advance()
        if self.recorder is not None:
            self.recorder.record_tick(
                self.game_id, self.tick, self.state.to_dict(), actions, info.sparse, info.shaped_by_agent
            )
        over = self.tick >= self.config.horizon
        if over:
            self.finish("finished")
        elif self._future is None:
            self._ask_agent()
        return TickResult(self.tick, tuple(actions), info.sparse, missed, tuple(lines), over)

    def _count(self, old: OvercookedState, actions: list[int], info: Any) -> None:
        before = [p.position for p in old.players]
        targets = intended_targets(self.layout, old, actions)
        if any(t != o for t, o in zip(targets, before)) and is_collision(before, targets):
            self.collisions += 1
        for i, (o, t) in enumerate(zip(before, targets)):
            if t != o and self.state.players[i].position == o:
                self.stuck_steps += 1
        self.score += info.sparse
        for i in range(2):
            self.score_by_agent[i] += info.sparse_by_agent[i]
            self.shaped_by_agent[i] += info.shaped_by_agent[i]
        self.deliveries += sum(info.events.get("soup_delivery", ())) if info.fired else 0

    def summary(self) -> dict[str, Any]:
        """Totals for the game row and the exported record."""
        return {
            "score": self.score,
            "score_by_agent": list(self.score_by_agent),
            "shaped_by_agent": list(self.shaped_by_agent),
            "deliveries": self.deliveries,
            "collisions": self.collisions,
            "stuck_steps": self.stuck_steps,
            "missed_ticks": self.missed_ticks,
            "failures": self.failures + len(self.policy.stats.failures),
            "agent_counters": dict(sorted(self.policy.stats.counters.items())),
        }

    def finish(self, status: str) -> None:
        """End the game (``finished``, ``abandoned`` or ``interrupted``) and free the agent."""
        if not self.running:
            return
        self.status = status
        self._pool.shutdown(wait=False, cancel_futures=True)
        self.clock.close()
        if self.recorder is not None:
            for module, xs in sorted(self.policy.stats.latencies.items()):
                for seconds in xs:
                    self.recorder.record_latency(self.game_id, None, module, seconds)
            self.recorder.finish_game(self.game_id, status, self.tick, self.summary())
        if self._future is not None and not self._future.done():
            self._future.add_done_callback(lambda _f: self._close_policy())  # not under a running act
        else:
            self._close_policy()

    def _close_policy(self) -> None:
        try:
            self.policy.close()
        except Exception:  # closing a broken policy must not hide the game's record
            log.exception("agent %s failed to close", self.config.partner)

    # ------------------------------------------------------------------ for the browser
    def layout_json(self) -> dict[str, Any]:
        return {
            "name": self.layout.name,
            "width": self.layout.width,
            "height": self.layout.height,
            "terrain": list(self.layout.terrain),
        }

    def snapshot(self) -> dict[str, Any]:
        """Everything the page needs to draw the game from scratch (on join and reconnect)."""
        return {
            "type": "hello",
            "session": self.session,
            "game_id": self.game_id,
            "layout": self.layout_json(),
            "partner": self.config.partner,
            "agent_index": self.config.agent_index,
            "human_index": self.config.human_index,
            "tick_hz": self.config.tick_hz,
            "horizon": self.config.horizon,
            "messages": [m.to_json() for m in self.messages],
            **self.tick_frame(),
        }

    def tick_frame(self, result: TickResult | None = None) -> dict[str, Any]:
        return {
            "type": "tick",
            "tick": self.tick,
            "seconds": round(self.seconds, 2),
            "time_left": round(self.time_left, 1),
            "score": self.score,
            "deliveries": self.deliveries,
            "status": self.status,
            "state": self.state.to_dict(),
            "actions": list(result.actions) if result else None,
            "agent_missed": result.agent_missed if result else False,
        }


PolicyFactory = Callable[[], Policy]
