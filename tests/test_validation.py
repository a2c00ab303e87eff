"""The one config validator: pydantic errors become the project's one line."""

from __future__ import annotations

from typing import Annotated

import pytest

from overcooked_pz.errors import UserError
from overcooked_pz.validation import Bool, Int, Number, Schema, Str, check_parameters, validate


class Inner(Schema):
    rate: Annotated[float, Number(0, 1, "a probability")] = 0.5
    label: Str = "x"


class Outer(Schema):
    count: Annotated[int, Int(1, 10, "ten is plenty")]
    inner: list[Inner] = []
    flag: Bool = False


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"count": 11}, "f.yaml: count: at most 10 (ten is plenty), got 11"),
        ({"count": True}, "f.yaml: count: expected a positive integer, got True"),
        ({"count": 2, "inner": [{}, {"rat": 1}]}, "f.yaml: inner[1].rat: unknown field; did you mean 'rate'?"),
        ({"count": 2, "inner": [{"rate": float("inf")}]}, "f.yaml: inner[0].rate: expected a number in [0, 1], got inf"),
        ({"count": 2, "inner": [{"label": 3}]}, "f.yaml: inner[0].label: expected a string, got 3"),
        ({"count": 2, "flag": "yes"}, "f.yaml: flag: expected true or false, got 'yes'"),
        ({"cuont": 2}, "f.yaml: cuont: unknown field; did you mean 'count'?"),
        ({}, "f.yaml: count: required"),
    ],
)
def test_errors_are_one_line_with_file_field_and_value(data: dict, message: str) -> None:
    with pytest.raises(UserError, match=r"^f\.yaml: ") as err:
        validate(Outer, data, where="f.yaml")
    assert str(err.value) == message


def test_parameters_are_checked_against_annotations_and_built_once() -> None:
    built: list[float] = []

    def factory(noise: float = 0.0, anything=None) -> None:  # type: ignore[no-untyped-def]
        if not 0 <= noise <= 1:
            raise UserError(f"noise: {noise} is not a probability in [0, 1]")
        built.append(noise)

    with pytest.raises(UserError, match=r"^p\.noise: expected a number, got 'lots'$"):
        check_parameters(factory, {"noise": "lots"}, "p")
    with pytest.raises(UserError, match=r"^p: noise: 5 is not a probability in \[0, 1\]$"):
        check_parameters(factory, {"noise": 5}, "p")
    check_parameters(factory, {"noise": 1, "anything": object()}, "p")
    check_parameters(factory, {"noise": 0.5}, "p", build=False)
    assert built == [1]
