"""The scripted baselines: GreedyAgent pairs score, get unstuck, follow instructions, repeat per seed."""

from __future__ import annotations

import pytest
from conftest import play

from baselines import POLICIES, GreedyAgent, InstructableGreedy, RandomAgent, StayAgent, make_policy
from overcooked_pz.constants import ACTION_STAY, NORTH, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout, load_layout, parse_grid
from overcooked_pz.policy import Message, Policy
from overcooked_pz.recipes import Recipe
from overcooked_pz.rules import initial_state
from overcooked_pz.state import Item, OvercookedState, PlayerState


@pytest.mark.parametrize(
    "name, at_least", [("cramped_room", 100), ("asymmetric_advantages", 100), ("forced_coordination", 60)]
)
def test_greedy_pair_scores(name: str, at_least: float) -> None:
    # Overcooked-AI's GreedyHumanModel pair: 180 on cramped_room, 240 on asymmetric_advantages
    score = play(load_layout(name), [GreedyAgent(), GreedyAgent()], 400).score
    assert score >= at_least


def test_greedy_pair_delivers_tomato_orders() -> None:
    score = play(load_layout("cramped_room_tomato"), [GreedyAgent(), GreedyAgent()], 200).score
    assert score > 0
    tomatoes = parse_grid(["XXPXX", "T  2T", "X1  X", "XDXSX"], orders=[Recipe(("tomato",) * 3)])
    score = play(tomatoes, [GreedyAgent(), GreedyAgent()], 150).score
    assert score > 0


def test_greedy_alone_with_a_stay_partner_still_delivers() -> None:
    score = play(load_layout("cramped_room"), [GreedyAgent(), StayAgent()], 200).score
    assert score > 0


STUCK = parse_grid(["XXXPXXX", "O 12  X", "XXXDXSX"], orders=[Recipe(("onion",) * 3)])
"""Player 0's only way to the pot (3, 0) is the cell of a partner that never moves."""


def test_auto_unstuck_changes_position_when_stuck() -> None:
    start = initial_state(STUCK)
    held = (PlayerState((2, 1), NORTH, Item("onion")), start.players[1])
    state = start.with_players(held)
    agent = GreedyAgent()
    states = play(STUCK, [agent, StayAgent()], 12, state=state).states
    assert agent.stats.counters["stuck_steps"] >= 1
    assert any(s.players[0].position != (2, 1) for s in states)
    stubborn = GreedyAgent(auto_unstuck=False)
    states = play(STUCK, [stubborn, StayAgent()], 6, state=state).states
    assert all(s.players[0].position == (2, 1) for s in states)


def run_with_instruction(
    partner: InstructableGreedy, message: Message, steps: int, layout: Layout | None = None
) -> tuple[OvercookedState, ...]:
    """The states of ``steps`` ticks of a StayAgent instructor beside ``partner``, told ``message`` first."""
    layout = layout or load_layout("cramped_room")
    agents: list[Policy] = [StayAgent(), partner]
    for i, agent in enumerate(agents):
        agent.reset(layout, i, i)
    partner.receive(message)
    return play(layout, agents, steps, reset=False).states


def test_instructable_walks_to_the_adapt_to_cell_and_waits() -> None:
    cell: Pos = (1, 1)
    partner = InstructableGreedy(adapt_timeout=8)
    message = Message(0, "please move to (1, 1)", intent={"action": "adapt_to", "cell": list(cell)})
    states = run_with_instruction(partner, message, 30)
    at = [t for t, s in enumerate(states) if s.players[1].position == cell]
    assert at
    assert at[0] <= 6
    first = at[0]
    assert all(s.players[1].position == cell for s in states[first : first + 8])
    assert partner.stats.counters["instructions_followed"] == 1
    assert partner.stats.counters["instructions_completed"] == 1


def test_instructable_resumes_once_the_instructors_path_is_clear() -> None:
    # the instructor (a StayAgent at (1, 2)) already stands at the end of its announced path
    partner = InstructableGreedy(adapt_timeout=50)
    intent = {"action": "adapt_to", "cell": [1, 1], "path": [[2, 2], [1, 2]]}
    states = run_with_instruction(partner, Message(0, "let me pass", intent=intent), 15)
    at = [t for t, s in enumerate(states) if s.players[1].position == (1, 1)]
    assert at
    assert states[-1].players[1].position != (1, 1)
    assert partner.stats.counters["instructions_completed"] == 1


def test_instructable_ignores_with_zero_compliance_and_delays() -> None:
    go = Message(0, "go", intent={"action": "adapt_to", "cell": [1, 1]})
    ignoring = InstructableGreedy(compliance=0.0)
    states = run_with_instruction(ignoring, go, 10)
    assert ignoring.stats.counters["instructions_ignored"] == 1
    assert ignoring.instruction is None
    plain = run_with_instruction(InstructableGreedy(), Message(0, "hi", kind="chat"), 10)
    assert [s.players for s in states] == [s.players for s in plain]
    late = InstructableGreedy(reaction_delay=5)
    states = run_with_instruction(late, Message(0, "wait", intent={"action": "wait", "ticks": 3}), 10)
    assert [s.players[1] for s in states[:6]] == [s.players[1] for s in plain[:6]]
    assert states[5].players[1] == states[8].players[1] != states[9].players[1]


def test_instructable_picks_up_and_drops_on_request() -> None:
    partner = InstructableGreedy()
    message = Message(0, "put an onion on (4, 2)", intent={"action": "drop", "item": "onion", "cell": [4, 2]})
    states = run_with_instruction(partner, message, 25)
    assert any(getattr(s.objects.get((4, 2)), "name", None) == "onion" for s in states)
    picker = InstructableGreedy()
    open_room = parse_grid(["XXPXX", "O1 2O", "X   X", "XDXSX"], orders=[Recipe(("onion",) * 3)])
    states = run_with_instruction(
        picker, Message(0, "dish", intent={"action": "pickup", "item": "dish"}), 10, open_room
    )
    assert "dish" in {getattr(s.players[1].held, "name", None) for s in states}
    doer = InstructableGreedy()
    message = Message(0, "do it", intent={"action": "subtask", "subtask": "pickup dish from (1, 3)"})
    states = run_with_instruction(doer, message, 10, open_room)
    assert "dish" in {getattr(s.players[1].held, "name", None) for s in states}
    assert doer.stats.counters["instructions_completed"] == 1


def test_determinism_per_seed() -> None:
    layout = load_layout("cramped_room")

    def noisy() -> list[Policy]:
        return [GreedyAgent(boltzmann_rationality=1.0, noise=0.1), GreedyAgent(boltzmann_rationality=1.0, noise=0.1)]

    a = play(layout, noisy(), 150, seeds=(300, 301))
    b = play(layout, noisy(), 150, seeds=(300, 301))
    c = play(layout, noisy(), 150, seeds=(400, 401))
    assert a.actions == b.actions
    assert a.score == b.score
    assert a.actions != c.actions


def test_boltzmann_greedy_still_scores() -> None:
    score = play(
        load_layout("cramped_room"),
        [GreedyAgent(boltzmann_rationality=3.0), GreedyAgent(boltzmann_rationality=3.0)],
        400,
    ).score
    assert score > 0


def test_registry() -> None:
    assert set(POLICIES) >= {"greedy", "instructable", "random", "stay"}
    assert isinstance(make_policy("greedy", noise=0.2), GreedyAgent)
    assert isinstance(make_policy("instructable", compliance=0.5, noise=0.1), InstructableGreedy)
    assert isinstance(make_policy("random"), RandomAgent)
    assert isinstance(make_policy("stay"), StayAgent)
    with pytest.raises(UserError, match="known: bc, greedy, human_proxy, humanlike, humanlike_instructable, instructable, joint, monta, park, ppo"):
        make_policy("grredy")
    with pytest.raises(UserError, match="unknown parameter.*nosie"):
        make_policy("greedy", nosie=0.1)
    with pytest.raises(UserError, match="block_partner"):
        make_policy("greedy", block_partner="sometimes")


def test_simple_agents() -> None:
    layout = load_layout("cramped_room")
    random_agent, stay = RandomAgent(), StayAgent()
    actions = play(layout, [random_agent, stay], 50).actions
    assert {a[1] for a in actions} == {ACTION_STAY}
    assert len({a[0] for a in actions}) > 3
