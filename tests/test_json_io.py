"""Our small JSON files are read bounded, and a bad one is one line naming the file."""

from __future__ import annotations

from pathlib import Path

import pytest

from overcooked_pz.errors import UserError
from overcooked_pz.json_io import MAX_METADATA_BYTES, read_json


def test_a_metadata_file_past_the_cap_is_refused_without_parsing(tmp_path: Path) -> None:
    path = tmp_path / "meta.json"
    path.write_text(" " * (MAX_METADATA_BYTES + 1))
    with pytest.raises(UserError, match=r"meta\.json: larger than 1 MB, not a manifest$"):
        read_json(path, "a manifest")


def test_a_missing_file_names_how_to_get_one(tmp_path: Path) -> None:
    with pytest.raises(UserError, match=r"nope\.json: cannot read: No such file or directory \(run this\)$"):
        read_json(tmp_path / "nope.json", "a manifest", "run this")


def test_invalid_json_is_one_line(tmp_path: Path) -> None:
    path = tmp_path / "bad.json"
    path.write_text("{not json")
    with pytest.raises(UserError, match=r"bad\.json: invalid JSON: "):
        read_json(path, "a manifest")


def test_a_deeply_nested_document_is_one_line(tmp_path: Path) -> None:
    path = tmp_path / "deep.json"
    path.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(UserError, match=r"deep\.json: invalid JSON: "):
        read_json(path, "a manifest")


def test_a_good_file_is_its_document(tmp_path: Path) -> None:
    path = tmp_path / "ok.json"
    path.write_text('{"format": "x", "version": 1}')
    assert read_json(path, "a manifest") == {"format": "x", "version": 1}
