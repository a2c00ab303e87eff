"""Every code block of the README and of the docs site runs as written.

Pages: ``README.md``, then the pages of ``mkdocs.yml``'s nav in nav order, then any other page
under ``docs/``. Python blocks are executed; YAML layout blocks are loaded; every line of a bash
block must be a kind this module checks: ``overcooked-pz`` commands are parsed by the real CLI
parser, the repository files they name must exist, and the quick ones are run for real, in page
order, in one scratch folder that sees the repository's ``configs/``, ``scenarios/`` and
``experiments/`` (so a page's ``report`` reads the ``sweep`` above it); sweeps that take minutes
go through ``--dry-run``; ``python scripts/...`` must answer ``--help``, and so must every
benchmark a ``python -m benchmarks NAME ...`` line names; ``pip install`` may only
name extras that exist. A block that cannot run here is skipped only by an explicit marker on the
line before its fence, ``<!-- skip-test: why -->``, and only a few may be.
"""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from dataclasses import dataclass
from importlib.metadata import metadata
from pathlib import Path

import pytest
import yaml
from conftest import run_cli

from overcooked_pz.cli import build_parser
from overcooked_pz.harness.config import parse_config
from overcooked_pz.layout import load_layout

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
REPO_FOLDERS = ("configs", "scenarios", "experiments")
SKIP_MARKER = re.compile(r"^<!--\s*skip-test:\s*(?P<reason>.*?)\s*-->$")
FENCE = re.compile(r"^```(?P<lang>[\w-]*)\s*$")
MAX_SKIPPED = 3  # blocks in all pages together; each needs a reason


@dataclass(frozen=True)
class Block:
    """One fenced code block: where it is, its language and text, and why it is skipped (if it is)."""

    page: str
    line: int
    lang: str
    code: str
    skip: str | None

    @property
    def where(self) -> str:
        return f"{self.page}:{self.line}"


def _nav_pages(nav: object) -> list[str]:
    if isinstance(nav, str):
        return [nav]
    if isinstance(nav, dict):
        return [page for value in nav.values() for page in _nav_pages(value)]
    if isinstance(nav, list):
        return [page for item in nav for page in _nav_pages(item)]
    return []


def pages() -> list[Path]:
    """The README, the nav's pages in order (those present), then the other docs pages."""
    config = yaml.safe_load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"))
    in_nav = [DOCS / page for page in _nav_pages(config.get("nav", [])) if page.endswith(".md")]
    ordered = [ROOT / "README.md", *(page for page in in_nav if page.is_file())]
    rest = sorted(page for page in DOCS.rglob("*.md") if page not in ordered)
    return ordered + rest


def parse_blocks(path: Path) -> list[Block]:
    """The fenced blocks of one page, each with the skip reason written on the line before it."""
    return _parse(path, ROOT)


def _parse(path: Path, root: Path) -> list[Block]:
    page = path.relative_to(root).as_posix()
    lines = path.read_text(encoding="utf-8").splitlines()
    found, i = [], 0
    while i < len(lines):
        opening = FENCE.match(lines[i])
        if not opening or not opening.group("lang"):
            i += 1
            continue
        end = next((j for j in range(i + 1, len(lines)) if lines[j].startswith("```")), len(lines))
        before = next((lines[j].strip() for j in range(i - 1, -1, -1) if lines[j].strip()), "")
        marker = SKIP_MARKER.match(before)
        code = "\n".join(lines[i + 1 : end]) + "\n"
        found.append(Block(page, i + 1, opening.group("lang"), code, marker.group("reason") if marker else None))
        i = end + 1
    return found


BLOCKS = [block for path in pages() for block in parse_blocks(path)]
README_BLOCKS = [block for block in BLOCKS if block.page == "README.md"]


def blocks_in(lang: str) -> list[Block]:
    return [block for block in BLOCKS if block.lang == lang and block.skip is None]


@dataclass(frozen=True)
class Command:
    """One ``&&`` part of a bash line, with the page line it came from."""

    where: str
    argv: tuple[str, ...]

    @property
    def text(self) -> str:
        return " ".join(self.argv)


def shell_lines(block: Block) -> list[tuple[int, str]]:
    found = []
    for offset, line in enumerate(block.code.splitlines(), start=1):
        line = re.sub(r"\s+#.*$", "", line).strip()
        if line and not line.startswith("#"):
            found.append((block.line + offset, line))
    return found


def commands() -> list[Command]:
    """Every command of every tested bash block, environment assignments (``PYTHONPATH=.``) dropped."""
    found = []
    for block in blocks_in("bash"):
        for number, line in shell_lines(block):
            for part in line.split("&&"):
                argv = shlex.split(part)
                while argv and re.fullmatch(r"[A-Z_][A-Z0-9_]*=\S*", argv[0]):
                    argv = argv[1:]
                if argv:
                    found.append(Command(f"{block.page}:{number}", tuple(argv)))
    return found


def kind(argv: tuple[str, ...]) -> str | None:
    """Which check covers a command; None for a command no check here covers."""
    if argv[0] == "overcooked-pz" or argv[:3] == ("python", "-m", "overcooked_pz"):
        return "cli"
    if argv[:2] == ("pip", "install"):
        return "pip"
    if argv[:3] == ("python", "-m", "pytest"):
        return "pytest"  # the suite itself
    if argv[0] == "python" and len(argv) > 1 and argv[1].startswith("scripts/") and argv[1].endswith(".py"):
        return "script"
    if argv[:3] == ("python", "-m", "benchmarks"):
        return "benchmark"
    return None


def cli_commands() -> list[Command]:
    return [
        Command(c.where, c.argv[1 if c.argv[0] == "overcooked-pz" else 3 :])
        for c in commands()
        if kind(c.argv) == "cli"
    ]


# Commands run for real (quick, no model, no server). Everything else is checked statically.
RUN_FOR_REAL = {
    ("layouts", "analyze"),
    ("layouts", "generate"),
    ("layouts", "list"),
    ("render",),
    ("demo",),
    ("scenarios", "list"),
    ("scenarios", "show"),
    ("scenarios", "label"),
    ("scenarios", "generate"),
    ("report",),
    ("replay",),
    ("sweep", "configs/quickstart.yaml"),
    ("evaluate-modules", "configs/modules_oracle.yaml"),
}


def runs_for_real(argv: tuple[str, ...]) -> bool:
    return any(tuple(argv[: len(key)]) == key for key in RUN_FOR_REAL)


def setup_lines() -> list[str]:
    """The README's first bash block: the main job, then the test command (``.ci/run`` reads line 2)."""
    bash = [block for block in README_BLOCKS if block.lang == "bash"]
    return [line for line in bash[0].code.splitlines() if line.strip()]


def not_yet_moved(path: str) -> bool:
    """A path under ``experiments/`` before that folder exists in this tree (issue 25 moves the
    experiment records there); once it exists, such paths are checked like any other."""
    return path.startswith("experiments/") and not (ROOT / "experiments").is_dir()


def test_readme_starts_with_exactly_two_setup_commands() -> None:
    first_fence = next(block for block in README_BLOCKS)
    assert first_fence.lang == "bash", f"the README's first code block is {first_fence.lang}, not the setup commands"
    assert len(setup_lines()) == 2, setup_lines()


def test_main_job_command_installs_the_core_and_runs_the_quickstart() -> None:
    assert setup_lines()[0] == "pip install -e . && overcooked-pz sweep configs/quickstart.yaml"


def test_test_command_pins_torch_before_any_extra_that_needs_it() -> None:
    """Unpinned, an extra's torch requirement resolves a multi-GB CUDA build: the pin comes first."""
    steps = [step.strip() for step in setup_lines()[1].split("&&")]
    assert re.fullmatch(r"pip install torch==[\d.]+", steps[0]), steps[0]


def test_readme_stays_a_landing_page() -> None:
    """The depth lives on the docs site; the README is its first screen and links."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 150, f"README.md has {len(text.splitlines())} lines, the limit is 150"


def test_readme_picture_exists_and_is_small() -> None:
    pictures = re.findall(r"!\[[^\]]*\]\(([^)]+\.gif)\)", (ROOT / "README.md").read_text(encoding="utf-8"))
    assert pictures, "README.md shows no GIF"
    size = (ROOT / pictures[0]).stat().st_size
    assert size < 1_000_000, f"{pictures[0]} is {size} bytes; keep the README's picture under 1 MB"


def test_every_bash_command_is_a_kind_this_test_checks() -> None:
    unchecked = [f"{c.where}: {c.text}" for c in commands() if kind(c.argv) is None]
    assert not unchecked, "commands no check covers (make them checkable, or mark the block skip-test):\n" + "\n".join(
        unchecked
    )


def test_few_blocks_are_skipped_and_each_says_why() -> None:
    skipped = [block for block in BLOCKS if block.skip is not None and block.lang in ("python", "bash")]
    unexplained = [block.where for block in skipped if len(block.skip or "") < 10]
    assert not unexplained, f"skip-test markers without a reason: {unexplained}"
    assert len(skipped) <= MAX_SKIPPED, f"{len(skipped)} blocks skipped: {[b.where for b in skipped]}"


def test_skip_markers_stand_before_a_code_block() -> None:
    """A marker anywhere else skips nothing: it is a typo or a leftover."""
    misplaced = []
    for path in pages():
        lines = path.read_text(encoding="utf-8").splitlines()
        for i, line in enumerate(lines):
            if SKIP_MARKER.match(line.strip()):
                after = next((lines[j] for j in range(i + 1, len(lines)) if lines[j].strip()), "")
                if not FENCE.match(after):
                    misplaced.append(f"{path.relative_to(ROOT).as_posix()}:{i + 1}")
    assert not misplaced, f"skip-test markers not followed by a code block: {misplaced}"


def test_pip_commands_install_extras_that_exist() -> None:
    extras = set(metadata("overcooked-pz").get_all("Provides-Extra") or ())
    for command in commands():
        for arg in command.argv:
            match = re.fullmatch(r"\.\[([^\]]+)\]", arg)
            unknown = set(match.group(1).split(",")) - extras if match else set()
            assert not unknown, f"{command.where}: {command.text}: unknown extras {sorted(unknown)}"


@pytest.mark.parametrize("block", blocks_in("python"), ids=lambda block: block.where)
def test_python_snippet_runs(block: Block, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    exec(compile(block.code, block.where, "exec"), {"__name__": "__docs__"})


@pytest.mark.parametrize("block", [b for b in blocks_in("yaml") if "teams:" in b.code], ids=lambda block: block.where)
def test_sweep_yaml_snippet_is_a_valid_sweep(block: Block) -> None:
    """A page's sweep config (its teams, with cramped_room where it names no layouts) passes the
    sweep validator: every policy, parameter and checkpoint it names exists."""
    data = yaml.safe_load(block.code)
    assert isinstance(data, dict), f"{block.where}: a sweep config is a mapping"
    parse_config({"layouts": ["cramped_room"], **data})


@pytest.mark.parametrize(
    "block", [b for b in blocks_in("yaml") if b.code.lstrip().startswith("name:") and "grid:" in b.code], ids=lambda block: block.where
)
def test_yaml_layout_snippet_loads(block: Block, tmp_path: Path) -> None:
    path = tmp_path / "my_kitchen.yaml"
    path.write_text(block.code)
    assert load_layout(path).name == "my_kitchen"


@pytest.mark.parametrize("command", cli_commands(), ids=lambda c: f"{c.where} {c.text}"[:80])
def test_cli_command_parses_and_names_existing_files(command: Command) -> None:
    """The sub-command and its flags exist; the repository files it names (configs, frames) exist."""
    try:
        build_parser().parse_args(list(command.argv))
    except SystemExit as exc:  # argparse's way of refusing
        pytest.fail(f"{command.where}: overcooked-pz {command.text}: the CLI refuses it (exit {exc.code})")
    named = [arg for arg in command.argv if arg.startswith(REPO_FOLDERS) and "/" in arg]
    missing = [arg for arg in named if not (ROOT / arg).exists()]
    pending = [arg for arg in missing if not_yet_moved(arg)]
    assert missing == pending, (
        f"{command.where}: overcooked-pz {command.text}: {sorted(set(missing) - set(pending))} missing"
    )
    if pending:
        pytest.skip(f"{pending}: experiments/ is not in this tree yet")


@pytest.mark.slow
@pytest.mark.parametrize(
    "command",
    [c for c in cli_commands() if c.argv[0] == "sweep" and not runs_for_real(c.argv) and (ROOT / c.argv[1]).exists()],
    ids=lambda c: f"{c.where} {c.text}"[:80],
)
def test_sweep_config_validates(command: Command, tmp_path: Path) -> None:
    """Sweeps that take minutes are validated through ``--dry-run`` (every episode resolved)."""
    config = ROOT / command.argv[1]
    output = str(tmp_path / "results.jsonl")
    result = run_cli("sweep", str(config), "--dry-run", "--output", output, cwd=ROOT, timeout=600, test_plugins=False)
    assert result.returncode == 0, f"{command.where}: {result.stderr[-2000:]}"


@pytest.mark.slow
@pytest.mark.parametrize("script", sorted({c.argv[1] for c in commands() if kind(c.argv) == "script"}))
def test_script_exists_and_has_help(script: str) -> None:
    assert (ROOT / script).is_file(), f"{script} does not exist"
    result = subprocess.run([sys.executable, script, "--help"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr[-2000:]


def benchmark_names_run() -> list[str]:
    """Every benchmark a page runs through ``python -m benchmarks NAME [NAME ...] [--options]``."""
    named = set()
    for c in commands():
        if kind(c.argv) == "benchmark":
            names = c.argv[3:]
            named |= set(names[: next((i for i, a in enumerate(names) if a.startswith("-")), len(names))])
    return sorted(named)


@pytest.mark.parametrize("name", benchmark_names_run())
def test_benchmark_exists_and_has_help(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    from benchmarks.__main__ import main as benchmarks

    assert benchmarks([name, "--help"]) == 0, capsys.readouterr().err
    assert f"usage: python -m benchmarks {name}" in capsys.readouterr().out


@pytest.mark.slow
def test_quick_cli_commands_run_in_page_order(tmp_path: Path) -> None:
    """The quick commands, exactly as written, one after the other (a report reads its sweep's output)."""
    for folder in REPO_FOLDERS:
        if (ROOT / folder).is_dir():
            (tmp_path / folder).symlink_to(ROOT / folder)
    ran = []
    for command in cli_commands():
        if not runs_for_real(command.argv):
            continue
        result = run_cli(*command.argv, cwd=tmp_path, timeout=600, test_plugins=False)
        assert result.returncode == 0, f"{command.where}: overcooked-pz {command.text}:\n{result.stderr[-3000:]}"
        ran.append(command)
    assert len(ran) >= 8, f"only {len(ran)} documented commands ran for real"


def test_skip_marker_is_read_from_the_line_before_the_fence(tmp_path: Path) -> None:
    """Only the block right after a marker is skipped, with the marker's reason."""
    page = tmp_path / "page.md"
    page.write_text(
        "# Page\n\n<!-- skip-test: needs a GPU and a served model -->\n\n```python\nboom()\n```\n\n"
        "```python\nprint('runs')\n```\n"
    )
    first, second = _parse(page, tmp_path)
    assert (first.skip, second.skip) == ("needs a GPU and a served model", None)
