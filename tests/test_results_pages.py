"""The results pages (docs/results/) name only what exists: every ``overcooked-pz`` command in
them parses with the real CLI and the repository files it names exist, every script and image
they name exists, and every link to another page resolves."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from overcooked_pz.cli import build_parser

ROOT = Path(__file__).resolve().parents[1]
PAGES = sorted((ROOT / "docs" / "results").glob("*.md"))
REPO_FOLDERS = ("configs/", "experiments/", "scenarios/", "baselines/", "monta/", "overcooked_pz/", "scripts/")


def _commands(page: Path) -> list[list[str]]:
    """The shell lines of a page's fenced blocks that run ``overcooked-pz`` or ``python``."""
    found = []
    for block in re.findall(r"```(?:bash|text)\n(.*?)```", page.read_text(encoding="utf-8"), re.S):
        for line in block.splitlines():
            line = re.sub(r"\s+#.*$", "", line).strip()
            if line.startswith(("overcooked-pz ", "python ")):
                found.append(shlex.split(line))
    return found


COMMANDS = [(page.name, argv) for page in PAGES for argv in _commands(page)]


def test_every_experiment_record_has_a_results_page_that_names_it() -> None:
    text = "".join(page.read_text(encoding="utf-8") for page in PAGES)
    records = sorted(p.parent.name for p in (ROOT / "experiments").glob("*/config.yaml"))
    assert [name for name in records if f"experiments/{name}" not in text] == []


@pytest.mark.parametrize(("page", "argv"), COMMANDS, ids=[f"{p}: {' '.join(a)[:50]}" for p, a in COMMANDS])
def test_page_command_parses_and_names_existing_files(page: str, argv: list[str]) -> None:
    if argv[0] == "overcooked-pz":
        try:
            build_parser().parse_args(argv[1:])
        except SystemExit as exc:
            pytest.fail(f"{page}: overcooked-pz {' '.join(argv[1:])}: the CLI refuses it (exit {exc.code})")
    named = [a for a in argv[1:] if a.startswith(REPO_FOLDERS) and "<" not in a]
    assert [a for a in named if not (ROOT / a).exists()] == [], page


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_page_images_and_links_exist(page: Path) -> None:
    targets = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", page.read_text(encoding="utf-8"))
    local = [t for t in targets if "://" not in t]
    assert [t for t in local if not (page.parent / t).exists()] == []


def test_pages_carry_no_unfilled_placeholder() -> None:
    assert [p.name for p in PAGES if re.search(r"\bREPRODUCED_[A-Z]+\b", p.read_text(encoding="utf-8"))] == []
