"""Prompt templates (versioned, rendered under a token budget) and the lenient output parsers."""

from __future__ import annotations

import pytest

from monta.parsing import (
    extract_json,
    match_subtask,
    nearest_cell,
    parse_cell,
    parse_choice,
    parse_subtask,
    parse_subtask_answer,
    parse_yes_no,
)
from monta.prompts import TEMPLATE_NAMES, available, load_template, parse_template_id, template_id
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.errors import UserError
from overcooked_pz.tasks import Subtask

TOKEN_BUDGET = 1200
"""Prompt tokens allowed (SmolLM2 reads 8k; a CPU answers a 1k-token prompt in about a second)."""


def approx_tokens(text: str) -> int:
    """An upper estimate of BPE tokens: the characters over 2.5 (coordinates tokenize densely)."""
    return int(len(text) / 2.5) + 1


@pytest.fixture(scope="module")
def situations() -> list[Situation]:
    from monta.monitors.embedding import generated_situations

    return [s for _, s in generated_situations(70, 0, "train")][:25]


def test_every_template_has_a_version_and_an_id() -> None:
    have = available()
    for name in TEMPLATE_NAMES:
        assert have[name] == sorted(have[name])
        assert have[name]
        assert template_id(name) == f"{name}_v{have[name][-1]}"
    assert parse_template_id("monitor_path_v1") == ("monitor_path", 1)
    assert parse_template_id("monitor_path")[0] == "monitor_path"
    with pytest.raises(UserError, match="unknown template"):
        load_template("nope")
    with pytest.raises(UserError, match="no version 9"):
        load_template("monitor_path", 9)


def test_render_names_missing_fields() -> None:
    with pytest.raises(UserError, match="missing field"):
        load_template("monitor_path").render()


def test_templates_render_under_the_token_budget(situations: list[Situation]) -> None:
    from monta.adapters import path_prompt, subtask_prompt
    from monta.monitors.prompted import monitor_prompt

    for s in situations:
        prompts = [monitor_prompt("subtask", s), monitor_prompt("path", s), subtask_prompt(s, json_answer=True)]
        if all(p is not None for p in s.plans):
            prompts.append(path_prompt(s, json_answer=True))
        for text in prompts:
            assert text.endswith("Answer:")
            assert "{" not in text.split("Answer with")[0].split("\n")[0]
            assert approx_tokens(text) < TOKEN_BUDGET, text[:200]


def test_json_is_extracted_and_repaired() -> None:
    assert extract_json('```json\n{"option": 2}\n```').value == {"option": 2}
    fixed = extract_json("Sure! {'adapting': 'human', option: 2,} hope it helps")
    assert fixed.value == {"adapting": "human", "option": 2}
    assert fixed.repaired
    assert extract_json('{"cell": [3, 2]').value == {"cell": [3, 2]}
    assert not extract_json("no braces here").ok
    assert extract_json("{nonsense: :}").failure


def test_choices_and_yes_no() -> None:
    assert parse_choice(" 3", 4).value == 2
    assert parse_choice("I pick plan 2.", 3).value == 1
    assert parse_choice('{"option": "1"}', 3).value == 0
    hopeless = parse_choice("plan 7", 3)
    assert not hopeless.ok
    assert "1..3" in (hopeless.failure or "")
    assert hopeless.raw == "plan 7"
    assert parse_yes_no(" Yes, they collide").value is True
    assert parse_yes_no("no.").value is False
    assert not parse_yes_no("maybe").ok


def test_cells_are_read_and_clamped_to_listed_options() -> None:
    assert parse_cell("go to [3, 2] now") == (3, 2)
    assert parse_cell({"x": 1, "y": 4}) == (1, 4)
    assert parse_cell("nowhere") is None
    assert nearest_cell((3, 3), [(1, 1), (3, 2)]) == ((3, 2), True)
    assert nearest_cell((1, 1), [(1, 1)]) == ((1, 1), False)


def test_subtasks_are_fuzzy_matched_to_valid_ones() -> None:
    mine = [Subtask("pickup_onion", (0, 1)), Subtask("drop_item", (2, 2)), Subtask("drop_item", (4, 2))]
    theirs = [Subtask("pickup_dish", (4, 3))]
    assert match_subtask(Subtask("drop_item", (4, 1)), mine) == (Subtask("drop_item", (4, 2)), True)
    assert parse_subtask("Pickup_Onion from [0,1].", mine).value == mine[0]
    assert parse_subtask_answer(" you 2", mine, theirs).value == ("robot", mine[1])
    assert parse_subtask_answer('{"adapting": "human", "option": 1}', mine, theirs).value == ("human", theirs[0])
    loose = parse_subtask_answer("The human should pickup dish from (4, 2)", mine, theirs)
    assert loose.value == ("human", theirs[0])
    assert loose.repaired
    assert parse_subtask_answer('{"agent": "robot", "subtask": "drop item on counter at (2, 2)"}', mine, theirs).ok
    bad = parse_subtask_answer("I like turtles", mine, theirs)
    assert not bad.ok
    assert bad.raw == "I like turtles"
