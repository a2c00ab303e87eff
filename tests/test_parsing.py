"""Model-output parsers on hostile text: every issue-13 input that used to raise or take seconds,
a cap that bounds the work, and a hypothesis fuzz that no output makes a parser raise."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from monta.parsing import (
    MAX_JSON_DEPTH,
    MAX_OUTPUT_CHARS,
    Parsed,
    _repair_json,
    as_int,
    extract_json,
    parse_cell,
    parse_choice,
    parse_side,
    parse_subtask,
    parse_subtask_answer,
    parse_yes_no,
)
from overcooked_pz.tasks import Subtask

MINE = (Subtask("pickup_onion", (0, 1)), Subtask("deliver_soup", (4, 3)))
THEIRS = (Subtask("pickup_dish", (2, 0)),)


def _every_parser(text: str) -> list[object]:
    """Each text parser once on ``text`` (none may raise)."""
    return [
        extract_json(text),
        parse_choice(text, 3),
        parse_yes_no(text),
        parse_side(text),
        parse_cell(text),
        parse_subtask(text, MINE),
        parse_subtask_answer(text, MINE, THEIRS),
    ]


HOSTILE = {
    "float overflow": '{"option": 1e400}',
    "json infinity": '{"option": Infinity, "cell": [Infinity, -Infinity]}',
    "nan": '{"option": NaN}',
    "int past the digit limit in json": '{"option": ' + "9" * 5000 + "}",
    "int past the digit limit in text": "option " + "7" * 5000,
    "cell past the digit limit": "[" + "1" * 5000 + ", 2]",
    "deep json": '{"a": ' * 3000 + "1" + "}" * 3000,
    "deep brackets": "[" * 3000 + "]" * 3000,
    "bare-key run": "{" + "a" * 200_000,
    "bare key then spaces": "{a" + " " * 200_000,
    "repeated bare keys": "{aaaa" * 40_000,
    "many commas": "{" + "a," * 100_000,
    "quotes": "'" * 100_000,
}


@pytest.mark.parametrize("case", sorted(HOSTILE))
def test_hostile_output_never_raises(case: str) -> None:
    results = _every_parser(HOSTILE[case])
    parsed = [r for r in results if isinstance(r, Parsed)]
    assert len(parsed) == 5  # all but parse_side/parse_cell return a Parsed, with the raw text kept
    assert all(p.raw == HOSTILE[case] for p in parsed)


def test_infinite_option_is_no_choice_from_json() -> None:
    got = extract_json('{"option": 1e400}')
    assert got.value == {"option": float("inf")}
    assert parse_choice('{"option": Infinity}', 3).failure == "no option number in 1..3"


def test_long_digit_runs_are_no_number() -> None:
    assert parse_choice("option " + "7" * 5000, 3).failure == "no option number in 1..3"
    assert parse_choice("9" * 5000 + " then 2", 3).value == 1


def test_cells_with_huge_or_infinite_coordinates_are_none() -> None:
    assert parse_cell([float("inf"), 2]) is None
    assert parse_cell({"x": 1e400, "y": 1}) is None
    assert parse_cell("[" + "1" * 5000 + ", 2]") is None
    assert parse_cell(["3", 2.0]) == (3, 2)


def test_as_int_refuses_what_int_would_raise_on() -> None:
    assert as_int(float("nan")) is None
    assert as_int(10**400) is None
    assert as_int("12") == 12
    assert as_int("x") is None
    assert as_int([1]) is None


def test_json_nested_past_the_depth_limit_is_no_object() -> None:
    deep = '{"a": ' * (MAX_JSON_DEPTH + 1) + "1" + "}" * (MAX_JSON_DEPTH + 1)
    assert extract_json(deep).failure == "no JSON object in the output (or nested too deep)"
    fine = '{"a": ' * MAX_JSON_DEPTH + "1" + "}" * MAX_JSON_DEPTH
    assert extract_json(fine).ok


def test_parsers_read_only_the_capped_prefix() -> None:
    """The cap is what bounds the work: an answer after MAX_OUTPUT_CHARS characters is not read."""
    late = "x" * MAX_OUTPUT_CHARS + ' {"option": 2}'
    assert parse_choice(late, 3).failure == "no option number in 1..3"
    assert parse_choice(late[-20:], 3).value == 1


def test_repair_is_one_pass_with_the_old_behaviour() -> None:
    fixed = _repair_json("{'adapting': 'human', option: 2, done: True, note: None, list: [1, 2,],}")
    assert json.loads(fixed) == {"adapting": "human", "option": 2, "done": True, "note": None, "list": [1, 2]}
    assert _repair_json('{"it\'s": "a, b: c"}') == '{"it\'s": "a, b: c"}'  # strings are left alone
    assert json.loads(_repair_json("{adapting agent : 'robot'}")) == {"adapting agent": "robot"}


_TOKENS = st.sampled_from(
    [
        "{",
        "}",
        "[",
        "]",
        ",",
        ":",
        '"',
        "'",
        "\\",
        " ",
        "option",
        "adapting",
        "human",
        "you",
        "yes",
        "no",
        "1",
        "2",
        "-3",
        "1e400",
        "Infinity",
        "NaN",
        "9" * 400,
        "True",
        "None",
        "pickup onion",
        "deliver soup",
        "(4, 3)",
        "[0,1]",
        "\n",
        "```json",
    ]
)


@settings(max_examples=300, deadline=None)
@given(st.one_of(st.text(max_size=300), st.lists(_TOKENS, max_size=80).map("".join)))
def test_no_output_makes_a_parser_raise(text: str) -> None:
    results = _every_parser(text)
    assert len(results) == 7
    answer = parse_subtask_answer(text, MINE, THEIRS)
    if answer.ok:
        side, subtask = answer.value
        assert subtask in (MINE if side == "robot" else THEIRS)


@settings(max_examples=200, deadline=None)
@given(
    st.recursive(
        st.none() | st.booleans() | st.floats() | st.integers() | st.text(max_size=5),
        lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=3), inner, max_size=3),
    )
)
def test_no_json_value_makes_a_parser_raise(value: object) -> None:
    text = json.dumps({"option": value, "cell": value, "adapting": value, "subtask": value})
    assert len(_every_parser(text)) == 7
    assert parse_cell(value) is None or isinstance(parse_cell(value), tuple)
