"""Every README snippet runs as written.

Python blocks are executed; YAML layout blocks are loaded; every ``overcooked-pz`` command is
parsed by the real CLI parser, the files it names must exist, and the quick ones are run for real,
in README order, in a scratch folder that sees the repository's ``configs/`` and ``scenarios/``.
Commands that start a server, train, need the offline models or take minutes are checked
without running them (sweeps through ``--dry-run``, benchmark scripts and ``python -m benchmarks NAME`` through ``--help``).
"""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from importlib.metadata import metadata
from pathlib import Path

import pytest
from conftest import run_cli

from overcooked_pz.cli import build_parser
from overcooked_pz.layout import load_layout

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")
SHARED_FOLDERS = ("configs", "scenarios")


def blocks(lang: str) -> list[str]:
    return re.findall(rf"```{lang}\n(.*?)```", README, re.S)


def commands() -> list[str]:
    """Every shell line of the README's bash blocks, comments stripped."""
    found = []
    for block in blocks("bash"):
        for line in block.splitlines():
            line = re.sub(r"\s+#.*$", "", line).strip()
            if line and not line.startswith("#"):
                found.append(line)
    return found


def cli_commands() -> list[list[str]]:
    """The ``overcooked-pz`` invocations, split into argv (chained ``&&`` parts included)."""
    found = []
    for line in commands():
        for part in line.split("&&"):
            argv = shlex.split(part)
            if argv and argv[0] == "overcooked-pz":
                found.append(argv[1:])
    return found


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


def runs_for_real(argv: list[str]) -> bool:
    return any(tuple(argv[: len(key)]) == key for key in RUN_FOR_REAL)


def test_readme_starts_with_exactly_two_setup_commands() -> None:
    first = [line for line in blocks("bash")[0].splitlines() if line.strip()]
    assert len(first) == 2, first


def test_main_job_command_installs_the_core_and_runs_the_quickstart() -> None:
    first = [line for line in blocks("bash")[0].splitlines() if line.strip()][0]
    assert first == "pip install -e . && overcooked-pz sweep configs/quickstart.yaml"


def test_test_command_pins_torch_before_any_extra_that_needs_it() -> None:
    """Unpinned, an extra's torch requirement resolves a multi-GB CUDA build: the pin comes first."""
    test_command = [line for line in blocks("bash")[0].splitlines() if line.strip()][1]
    steps = [step.strip() for step in test_command.split("&&")]
    assert re.fullmatch(r"pip install torch==[\d.]+", steps[0]), steps[0]


def test_test_command_installs_extras_that_exist() -> None:
    extras = set(metadata("overcooked-pz").get_all("Provides-Extra") or ())
    for line in commands():
        for match in re.finditer(r'-e "?\.\[([^\]]+)\]', line):
            unknown = set(match.group(1).split(",")) - set(extras)
            assert not unknown, f"{line}: unknown extras {sorted(unknown)}"


@pytest.mark.parametrize("index", range(len(blocks("python"))))
def test_python_snippet_runs(index: int, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    code = blocks("python")[index]
    exec(compile(code, f"README.md python block {index}", "exec"), {"__name__": "__readme__"})


@pytest.mark.parametrize("index", [i for i, b in enumerate(blocks("yaml")) if b.lstrip().startswith("name:")])
def test_yaml_layout_snippet_loads(index: int, tmp_path: Path) -> None:
    path = tmp_path / "my_kitchen.yaml"
    path.write_text(blocks("yaml")[index])
    assert load_layout(path).name == "my_kitchen"


@pytest.mark.parametrize("argv", cli_commands(), ids=lambda argv: " ".join(argv)[:60])
def test_cli_command_parses_and_names_existing_files(argv: list[str]) -> None:
    """The sub-command and its flags exist; the repository files it names (configs, frames) exist."""
    try:
        build_parser().parse_args(argv)
    except SystemExit as exc:  # argparse's way of refusing
        pytest.fail(f"overcooked-pz {' '.join(argv)}: the CLI refuses it (exit {exc.code})")
    for arg in argv:
        if arg.startswith(SHARED_FOLDERS) and "/" in arg:
            assert (ROOT / arg).exists(), f"overcooked-pz {' '.join(argv)}: {arg} does not exist"


@pytest.mark.slow
@pytest.mark.parametrize(
    "argv",
    [a for a in cli_commands() if a[0] == "sweep" and not runs_for_real(a) and (ROOT / a[1]).exists()],
    ids=lambda argv: " ".join(argv)[:60],
)
def test_sweep_config_validates(argv: list[str], tmp_path: Path) -> None:
    """Sweeps that take minutes are validated through ``--dry-run`` (every episode resolved)."""
    config = ROOT / argv[1]
    result = run_cli("sweep", str(config), "--dry-run", "--output", str(tmp_path / "results.jsonl"), cwd=ROOT, timeout=600, test_plugins=False)
    assert result.returncode == 0, result.stderr[-2000:]


BENCHMARK_COMMAND = r"python (scripts/\S+\.py|-m benchmarks(?: [a-z_]+)+)"
"""A script the README runs, or the benchmark runner with the benchmarks it names."""


@pytest.mark.slow
@pytest.mark.parametrize(
    "command", sorted({m for line in commands() for m in re.findall(BENCHMARK_COMMAND, line)})
)
def test_benchmark_command_exists_and_has_help(command: str) -> None:
    argv = command.split()
    for target in [argv] if argv[0] != "-m" else [argv[:2] + [name] for name in argv[2:]]:
        result = subprocess.run(
            [sys.executable, *target, "--help"], cwd=ROOT, capture_output=True, text=True, timeout=120
        )
        assert result.returncode == 0, result.stderr[-2000:]


@pytest.mark.slow
def test_quick_cli_commands_run_in_readme_order(tmp_path: Path) -> None:
    """The quick commands, exactly as written, one after the other (report reads the sweep's output)."""
    for folder in SHARED_FOLDERS:
        (tmp_path / folder).symlink_to(ROOT / folder)
    ran = []
    for argv in cli_commands():
        if not runs_for_real(argv):
            continue
        result = run_cli(*argv, cwd=tmp_path, timeout=600, test_plugins=False)
        assert result.returncode == 0, f"overcooked-pz {' '.join(argv)}:\n{result.stderr[-3000:]}"
        ran.append(argv)
    assert len(ran) >= 8, f"only {len(ran)} README commands ran for real"
