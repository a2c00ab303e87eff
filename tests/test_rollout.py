"""The one rollout loop and the whole-game check built on it."""

from __future__ import annotations

from typing import Any

import pytest

from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.layout import load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Message, Policy
from overcooked_pz.rollout import Team, best_strategy, rollout
from overcooked_pz.rules import initial_state


class Talker(Policy):
    """Stays, and says one word every tick; remembers what it heard."""

    name = "talker"

    def __init__(self) -> None:
        super().__init__()
        self.heard: list[Message] = []

    def act(self, state: Any, clock: Any = None) -> int:
        self.send("hi", kind="notice", timestep=state.timestep)
        return ACTION_STAY

    def receive(self, message: Message) -> None:
        self.heard.append(message)


def test_messages_are_delivered_each_tick_by_default() -> None:
    layout = load_layout("cramped_room")
    a, b = Talker(), Talker()
    rollout(layout, initial_state(layout), [a, b], 3)
    assert [m.timestep for m in b.heard] == [0, 1, 2]


def test_no_messages_without_delivery() -> None:
    layout = load_layout("cramped_room")
    a, b = Talker(), Talker()
    rollout(layout, initial_state(layout), [a, b], 3, deliver=None)
    assert b.heard == []


def test_a_recorded_rollout_holds_the_state_before_each_joint_action() -> None:
    layout = load_layout("cramped_room")
    game = rollout(layout, initial_state(layout), [Talker(), Talker()], 4, record=True)
    assert [s.timestep for s in game.states] == [0, 1, 2, 3]


def test_an_action_out_of_range_names_the_player() -> None:
    class Broken(Talker):
        def act(self, state: Any, clock: Any = None) -> int:
            return 9

    layout = load_layout("cramped_room")
    with pytest.raises(RuntimeError, match=r"player 1 \(talker\) returned action 9"):
        rollout(layout, initial_state(layout), [Talker(), Broken()], 1)


def test_the_whole_game_check_keeps_the_earlier_of_equal_strategies() -> None:
    layout = load_layout("cramped_room")

    def team(name: str, k: int) -> Team:
        players = [make_policy("stay"), make_policy("stay")]
        for i, p in enumerate(players):
            p.reset(layout, i, k)
        return Team(players)

    checked = best_strategy(layout, initial_state(layout), ("first", "second"), team, 10, seeds=2)
    assert (checked.best, dict(checked.scores)) == ("first", {"first": 0.0, "second": 0.0})


def test_the_whole_game_check_picks_the_team_that_scores() -> None:
    layout = load_layout("cramped_room")

    def team(name: str, k: int) -> Team:
        players = [make_policy(name), make_policy("greedy")]
        for i, p in enumerate(players):
            p.reset(layout, i, k)
        return Team(players)

    assert best_strategy(layout, initial_state(layout), ("stay", "greedy"), team, 120).best == "greedy"
