"""Plug-ins: one ``load_object("pkg.mod:Name")`` and the entry-point registries of policies and
module kinds (``pyproject.toml``), with did-you-mean errors for unknown names."""

from __future__ import annotations

import pytest

from overcooked_pz.adaptation.interfaces import ModuleConfigError, NeverAdaptMonitor, known_kinds, make_module
from overcooked_pz.errors import UserError
from overcooked_pz.plugins import (
    MODULE_GROUP,
    POLICIES,
    POLICY_GROUP,
    Registry,
    load_object,
    make_policy,
    module_kinds,
    policy_parameters,
)


def test_load_object_imports_a_dotted_name() -> None:
    assert load_object("overcooked_pz.adaptation.interfaces:NeverAdaptMonitor") is NeverAdaptMonitor
    assert load_object("overcooked_pz.plugins:Registry.load") is Registry.load


@pytest.mark.parametrize(
    ("spec", "match"),
    [
        ("no_such_package.x:Y", r"^where: cannot import 'no_such_package\.x'"),
        ("overcooked_pz.plugins:Nope", r"^where: overcooked_pz\.plugins has no 'Nope'"),
        ("overcooked_pz.plugins", r"^where: expected 'package\.module:Name', got 'overcooked_pz\.plugins'"),
        ("overcooked_pz.plugins:", r"^where: expected 'package\.module:Name'"),
    ],
)
def test_load_object_errors_name_the_field_and_spec(spec: str, match: str) -> None:
    with pytest.raises(UserError, match=match):
        load_object(spec, "where")


def test_entry_points_register_the_policies_of_baselines_and_monta() -> None:
    assert list(POLICIES) == [
        "bc",
        "greedy",
        "human_proxy",
        "humanlike",
        "humanlike_instructable",
        "instructable",
        "joint",
        "monta",
        "park",
        "ppo",
        "random",
        "saa",
        "stay",
        "switching",
    ]
    from baselines.instructable import InstructableGreedy
    from monta.saa import SAA

    assert POLICIES["instructable"] is InstructableGreedy
    assert POLICIES["saa"] is SAA
    assert "noise" in policy_parameters("greedy")


def test_entry_points_register_monta_module_kinds_by_role() -> None:
    assert list(module_kinds("monitor")) == ["combined", "embedding", "embedding_head", "features", "lora", "prompted"]
    assert list(module_kinds("subtask_adapter")) == ["llm"]
    assert known_kinds("path_adapter") == ["llm", "oracle"]
    from monta.adapters import LLMPathAdapter

    assert isinstance(make_module("path_adapter", {"kind": "llm", "backend": {"kind": "fake"}}), LLMPathAdapter)


def test_an_unknown_policy_gives_a_did_you_mean_error() -> None:
    with pytest.raises(
        UserError, match=r"unknown policy 'gredy' \(known: (.*, )?greedy, .*\); did you mean 'greedy'\?"
    ):
        make_policy("gredy")
    with pytest.raises(UserError, match=r"unknown parameter\(s\) nosie .*; did you mean 'noise'\?"):
        make_policy("greedy", nosie=0.1)


def test_an_unknown_module_kind_gives_a_did_you_mean_error() -> None:
    with pytest.raises(
        ModuleConfigError, match=r"monitor\.kind: unknown kind 'embeding' .*; did you mean 'embedding'\?"
    ):
        make_module("monitor", {"kind": "embeding"})


def test_a_policy_spec_loads_by_dotted_name() -> None:
    policy = make_policy("baselines.simple:StayAgent")
    assert type(policy).__name__ == "StayAgent"


def test_an_empty_group_says_how_to_install() -> None:
    empty = Registry("overcooked_pz.no_such_group", what="thing")
    assert list(empty) == []
    with pytest.raises(UserError, match=r"no entry points in group 'overcooked_pz\.no_such_group' \(install"):
        empty.load("x", "where")


def test_group_names_are_the_documented_ones() -> None:
    assert POLICY_GROUP == "overcooked_pz.policies"
    assert MODULE_GROUP == "overcooked_pz.modules"
