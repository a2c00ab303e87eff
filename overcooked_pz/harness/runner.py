"""One game between two policies, measured: ``run_episode(EpisodeSpec) -> record``.

The loop is the pure :func:`overcooked_pz.rules.step`; each tick both policies act on the same
state with their own clock, then the messages they sent are handed to the partner (so an
instruction sent at tick ``t`` is read before tick ``t + 1``), then the clocks advance.
"""

from __future__ import annotations

import importlib
import json
import math
import platform
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from overcooked_pz.clock import Clock, ClockSpec, make_clock
from overcooked_pz.constants import ACTION_DIRECTION
from overcooked_pz.deliberating import DeliberatingPolicy
from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import PartnerSpec, SweepConfig, TeamSpec, import_policy_class, stable_hash
from overcooked_pz.harness.keys import Settings, episode_key, identity
from overcooked_pz.layout import Layout, load_layout, read_layout_file, shipped_layout_paths
from overcooked_pz.plugins import make_policy, policy_parameters
from overcooked_pz.policy import Policy, exchange_messages
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state, is_collision
from overcooked_pz.state import OvercookedState

RECORD_VERSION = 2
"""Bumped when the record's fields change meaning (2: ``settings`` hashes in the key)."""
MAX_LATENCY_SAMPLES = 2000
"""Per player and module; enough for a histogram, bounded so a results line stays small."""
MAX_FAILURE_SAMPLES = 5
"""Malformed model outputs kept (raw text included) per episode; the rest are only counted."""


@dataclass(frozen=True)
class EpisodeSpec:
    """Everything one game needs; picklable so it can travel to a worker process or Ray."""

    team: TeamSpec
    layout: str
    seed: int
    clock: ClockSpec = field(default_factory=ClockSpec)
    horizon: int = 400
    old_dynamics: bool = False
    record: bool = False
    config_hash: str = ""
    fluency: float | None = None
    settings: Settings = ()
    """Hashes of what changes results (:data:`overcooked_pz.harness.keys.SETTINGS_PARTS`)."""

    @property
    def key(self) -> str:
        """The results file's key of this episode (finished keys are skipped on resume)."""
        return episode_key(self.team.name, self.layout, self.seed, self.clock.label, dict(self.settings))

    @property
    def identity(self) -> str:
        """The episode as a person names it; a finished one with other settings is reported."""
        return identity(self.team.name, self.layout, self.seed, self.clock.label)


def layout_hash(name: str) -> str:
    """A hash of a layout's content (grid, orders, recipe book, shaping, start state), so an
    edited layout file under the same name reruns (a file is read afresh, not from the cache)."""
    path = Path(name)
    layout = read_layout_file(path) if path.suffix in (".layout", ".yaml", ".yml") else load_layout(name)
    return stable_hash({**layout.to_yaml_dict(), "start_state": layout.start_state})


def episodes(config: SweepConfig) -> list[EpisodeSpec]:
    """The sweep's episodes, in a fixed order (team, layout, clock, seed)."""
    layouts = {name: layout_hash(name) for name in config.layouts}
    return [
        EpisodeSpec(
            team,
            layout,
            seed,
            clock,
            config.horizon,
            config.old_dynamics,
            config.record,
            config.config_hash,
            config.fluency.get(layout),
            (
                ("team", stable_hash(team.partners_key)),
                ("layout", layouts[layout]),
                ("clock", stable_hash(clock.to_config())),
                ("run", config.config_hash),
                *((("development", "true"),) if config.development else ()),
            ),
        )
        for team in config.teams
        for layout in config.layouts
        for clock in config.clocks
        for seed in config.seeds
    ]


# ----------------------------------------------------------------------------- policies
def build_policy(partner: PartnerSpec) -> Policy:
    """A fresh policy from the registry (:func:`overcooked_pz.plugins.make_policy`) or a ``module:Class``,
    wrapped in a :class:`DeliberatingPolicy` when the spec asks for it."""
    policy = _bare_policy(partner)
    if partner.deliberate is not None:
        policy = DeliberatingPolicy(policy, partner.deliberate["module"], partner.deliberate["while_thinking"])
    return policy


def _bare_policy(partner: PartnerSpec) -> Policy:
    if ":" in partner.name:
        return import_policy_class(partner.name, partner.name)(**partner.params)
    return make_policy(partner.name, **partner.params)


def _with_dynamics(partner: PartnerSpec, old_dynamics: bool) -> PartnerSpec:
    """Tell a registry policy that plans with the rules (greedy) which cooking rules are in force."""
    if not old_dynamics or ":" in partner.name or "old_dynamics" in partner.params:
        return partner
    try:
        accepted = policy_parameters(partner.name)
    except UserError:
        return partner
    if "old_dynamics" not in accepted:
        return partner
    return replace(partner, params={**partner.params, "old_dynamics": True})


def player_seed(seed: int, index: int) -> int:
    """Each player's own seed, so swapping partners does not share random streams."""
    return seed * 1000 + index


def teammate_seed(own_seed: int, index: int) -> int:
    """The seed :func:`player_seed` gives the other player of a two-player game, from a player's
    own seed and seat (what an oracle that knows its partner's random draws plays it with)."""
    return own_seed - index + (1 - index)


# ----------------------------------------------------------------------------- counting
@dataclass
class _Tally:
    """What the runner counts by itself, independent of what policies report."""

    score: float = 0.0
    score_by_agent: list[float] = field(default_factory=lambda: [0.0, 0.0])
    shaped_by_agent: list[float] = field(default_factory=lambda: [0.0, 0.0])
    deliveries: int = 0
    wasted_deliveries: int = 0
    collisions: int = 0
    blocked_steps: int = 0
    messages: int = 0


def intended_targets(layout: Layout, state: OvercookedState, actions: Sequence[int]) -> list[tuple[int, int]]:
    """Where each player would end up if it were alone (terrain blocks, partners do not)."""
    out = []
    for p, a in zip(state.players, actions):
        d = ACTION_DIRECTION.get(a)
        out.append(p.position if d is None else layout.moves.get((p.position, d), p.position))
    return out


def _count_step(
    tally: _Tally, layout: Layout, state: OvercookedState, new_state: OvercookedState, actions: Sequence[int], info: Any
) -> None:
    old = [p.position for p in state.players]
    targets = intended_targets(layout, state, actions)
    moving = any(t != o for t, o in zip(targets, old))
    if moving and is_collision(old, targets):
        tally.collisions += 1
    for i, (o, t) in enumerate(zip(old, targets)):
        if t != o and new_state.players[i].position == o:
            tally.blocked_steps += 1
    tally.score += info.sparse
    for i in range(len(actions)):
        tally.score_by_agent[i] += info.sparse_by_agent[i]
        tally.shaped_by_agent[i] += info.shaped_by_agent[i]
    for i, delivered in enumerate(info.events.get("soup_delivery", ())):
        if delivered and info.sparse_by_agent[i] > 0:
            tally.deliveries += 1
        elif delivered:
            tally.wasted_deliveries += 1


def _deliver(policies: Sequence[Policy], tally: _Tally, log: list[dict[str, Any]] | None, tick: int) -> None:
    for sender, message in exchange_messages(policies):
        tally.messages += 1
        if log is not None:
            log.append(
                {"tick": tick, "sender": sender, "kind": message.kind, "text": message.text, "intent": message.intent}
            )


# ----------------------------------------------------------------------------- statistics
def latency_stats(samples: Sequence[float]) -> dict[str, float | int]:
    """n, mean, p50, p95 and max of a module's latencies in seconds."""
    xs = sorted(samples)
    if not xs:
        return {"n": 0}
    return {
        "n": len(xs),
        "mean": round(sum(xs) / len(xs), 6),
        "p50": round(_percentile(xs, 0.5), 6),
        "p95": round(_percentile(xs, 0.95), 6),
        "max": round(xs[-1], 6),
    }


def _percentile(xs: Sequence[float], q: float) -> float:
    """Linear interpolation between closest ranks (numpy's default), on sorted ``xs``."""
    pos = (len(xs) - 1) * q
    lo, hi = math.floor(pos), math.ceil(pos)
    return xs[lo] + (xs[hi] - xs[lo]) * (pos - lo)


def _policy_summary(policies: Sequence[Policy]) -> dict[str, Any]:
    latency: dict[str, Any] = {}
    samples: dict[str, list[float]] = {}
    counters: list[dict[str, int]] = []
    failures: list[dict[str, Any]] = []
    for i, policy in enumerate(policies):
        for module, xs in sorted(policy.stats.latencies.items()):
            latency[f"p{i}.{module}"] = latency_stats(xs)
            samples[f"p{i}.{module}"] = [round(x, 6) for x in xs[:MAX_LATENCY_SAMPLES]]
        counters.append(dict(sorted(policy.stats.counters.items())))
        failures += [{"player": i, **f} for f in policy.stats.failures]
    return {
        "latency": latency,
        "latency_samples": samples,
        "counters": counters,
        "failures": len(failures),
        "failure_samples": json.loads(json.dumps(failures[:MAX_FAILURE_SAMPLES], default=str)),
    }


# ----------------------------------------------------------------------------- the episode
def run_episode(spec: EpisodeSpec) -> dict[str, Any]:
    """Play one game and return its results record (see :mod:`overcooked_pz.harness.results`).

    Errors name the episode: a :class:`UserError` (a bad policy parameter, say) keeps its one
    line with the episode in front; anything else keeps its traceback with a note."""
    where = f"{spec.team.name} on {spec.layout}, seed {spec.seed}, clock {spec.clock.label}"
    try:
        return _run_episode(spec)
    except UserError as exc:
        raise UserError(f"{where}: {exc}") from None
    except Exception as exc:
        exc.add_note(f"in episode {where}")
        raise


def _run_episode(spec: EpisodeSpec) -> dict[str, Any]:
    start = time.perf_counter()
    layout = load_layout(spec.layout)
    policies = [build_policy(_with_dynamics(p, spec.old_dynamics)) for p in spec.team.partners]
    clocks: list[Clock] = []
    for i, policy in enumerate(policies):
        policy.reset(layout, i, seed=player_seed(spec.seed, i))
        clocks.append(make_clock(spec.clock, policy.stats, seed=f"{spec.seed}:{i}:{spec.clock.label}"))
    try:
        tally, trajectory = _play(spec, layout, policies, clocks)
    finally:
        for clock in clocks:
            clock.close()
        for policy in policies:
            policy.close()
    summary = _policy_summary(policies)
    counters = summary["counters"]
    record: dict[str, Any] = {
        "config_hash": spec.config_hash,
        "team": spec.team.name,
        "partners": [p.to_config() for p in spec.team.partners],
        "layout": spec.layout,
        "layout_name": layout.name,
        "fluency": spec.fluency,
        "seed": spec.seed,
        "clock": spec.clock.label,
        "settings": dict(spec.settings),
        "horizon": spec.horizon,
        "score": tally.score,
        "score_by_agent": tally.score_by_agent,
        "shaped_by_agent": tally.shaped_by_agent,
        "deliveries": tally.deliveries,
        "wasted_deliveries": tally.wasted_deliveries,
        "collisions": tally.collisions,
        "blocked_steps": tally.blocked_steps,
        "stuck_steps": sum(c.get("stuck_steps", 0) for c in counters),
        "messages": tally.messages,
        "adaptations": sum(c.get("adaptations", 0) for c in counters),
        "instructions": sum(c.get("instructions_sent", 0) for c in counters),
        **summary,
        "wall_time": round(time.perf_counter() - start, 4),
        "version": _version(),
        "record_version": RECORD_VERSION,
        "python": platform.python_version(),
    }
    if trajectory is not None:
        record["trajectory"] = trajectory
    return record


def _play(
    spec: EpisodeSpec, layout: Layout, policies: Sequence[Policy], clocks: Sequence[Clock]
) -> tuple[_Tally, dict[str, Any] | None]:
    tally = _Tally(score_by_agent=[0.0] * len(policies), shaped_by_agent=[0.0] * len(policies))
    state = initial_state(layout)
    states: list[dict[str, Any]] | None = [state.to_dict()] if spec.record else None
    actions_log: list[list[int]] = []
    messages: list[dict[str, Any]] | None = [] if spec.record else None

    def counted(old: OvercookedState, actions: list[int], new: OvercookedState, info: Any) -> None:
        _count_step(tally, layout, old, new, actions, info)
        if states is not None:
            states.append(new.to_dict())
            actions_log.append(actions)

    rollout(
        layout,
        state,
        policies,
        spec.horizon,
        old_dynamics=spec.old_dynamics,
        clocks=clocks,
        deliver=lambda players, tick: _deliver(players, tally, messages, tick),
        on_step=counted,
        with_events=True,
    )
    if states is None:
        return tally, None
    trajectory = {
        "layout": spec.layout,
        "horizon": spec.horizon,
        "states": states,
        "actions": actions_log,
        "messages": messages,
    }
    if spec.layout not in shipped_layout_paths():
        trajectory["layout_data"] = layout.to_yaml_dict()  # a user's kitchen: replays anywhere
    return tally, trajectory


def _version() -> str:
    try:
        return str(importlib.import_module("overcooked_pz").__version__)
    except (ImportError, AttributeError):
        return "unknown"
