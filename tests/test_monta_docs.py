"""docs/monta.md as written: every Python block runs, every YAML block is a MonTA config that loads."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from monta.config import MonTAConfig

PAGE = (Path(__file__).resolve().parents[1] / "docs" / "monta.md").read_text(encoding="utf-8")


def _blocks(lang: str) -> list[str]:
    return re.findall(rf"```{lang}\n(.*?)```", PAGE, re.S)


def _monta_params(data: object) -> list[dict]:
    """Every ``{name: monta, params: ...}`` entry anywhere in a YAML block."""
    found = []
    if isinstance(data, dict):
        if data.get("name") == "monta":
            found.append(data.get("params") or {})
        for value in data.values():
            found += _monta_params(value)
    elif isinstance(data, list):
        for value in data:
            found += _monta_params(value)
    return found


@pytest.mark.parametrize("block", _blocks("python"), ids=lambda b: b.splitlines()[-1][:40])
def test_every_python_block_runs(block: str) -> None:
    exec(compile(block, "docs/monta.md", "exec"), {})


@pytest.mark.parametrize("block", _blocks("yaml"), ids=lambda b: b.splitlines()[0][:40])
def test_every_yaml_block_is_a_monta_config_that_loads(block: str) -> None:
    params = _monta_params(yaml.safe_load(block))
    assert params, "a YAML block of the MonTA page holds no monta entry"
    for entry in params:
        assert isinstance(MonTAConfig.from_params(entry), MonTAConfig)
