"""The package structure stays true: dependencies point one way (``overcooked_pz`` <- ``baselines``
<- ``monta``, the CLI on top of everything) and no two modules import each other, even indirectly.

A static check with :mod:`ast` over the source files, so function-level imports count too.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("overcooked_pz", "baselines", "monta")


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _sources() -> dict[str, Path]:
    return {_module_name(p): p for pkg in PACKAGES for p in sorted((ROOT / pkg).rglob("*.py"))}


def _imported(name: str, path: Path, modules: set[str]) -> Iterator[str]:
    """Every project module ``name`` imports anywhere in its file (the module itself, not its parents)."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            targets = [f"{base}.{alias.name}" if f"{base}.{alias.name}" in modules else base for alias in node.names]
        else:
            continue
        for target in targets:
            while target and target not in modules:
                target = target.rpartition(".")[0]
            if target and target != name:
                yield target


def _graph() -> nx.DiGraph:
    sources = _sources()
    graph = nx.DiGraph()
    graph.add_nodes_from(sources)
    for name, path in sources.items():
        graph.add_edges_from((name, target) for target in _imported(name, path, set(sources)))
    return graph


GRAPH = _graph()


def _top(module: str) -> str:
    return module.split(".")[0]


def _edges_from(prefix: str) -> list[tuple[str, str]]:
    return [(a, b) for a, b in GRAPH.edges if a == prefix or a.startswith(prefix + ".")]


def test_the_graph_sees_function_level_imports() -> None:
    # plugins.load_object imports by name at run time; the CLI imports monta inside its commands
    assert ("overcooked_pz.cli.train_monitor", "monta.training.config") in GRAPH.edges


def test_the_kitchen_imports_neither_baselines_nor_monta_except_the_cli() -> None:
    bad = [
        (a, b)
        for a, b in _edges_from("overcooked_pz")
        if _top(b) in ("baselines", "monta") and not (a == "overcooked_pz.cli" or a.startswith("overcooked_pz.cli."))
    ]
    assert bad == []


def test_baselines_never_import_monta() -> None:
    assert [(a, b) for a, b in _edges_from("baselines") if _top(b) == "monta"] == []


def test_no_import_cycles_between_modules() -> None:
    cycles = [sorted(c) for c in nx.strongly_connected_components(GRAPH) if len(c) > 1]
    assert cycles == []


# ----------------------------------------------------------------------------- the agent layer

MONTA_PARTS = (
    "monta.decide",
    "monta.strategy",
    "monta.monitoring",
    "monta.monitors",
    "monta.memory",
    "monta.execute",
    "monta.fallback",
    "monta.goals",
    "monta.config",
    "monta.features",
    "monta.mode_switch",
    "monta.mode_check",
    "monta.partner_inference",
)
"""MonTA's parts: :mod:`monta.agent` composes them, so none of them may import it."""


def test_monta_parts_never_import_the_agent_that_composes_them() -> None:
    bad = [(a, b) for part in MONTA_PARTS for a, b in _edges_from(part) if b == "monta.agent"]
    assert bad == []


def test_the_decide_and_strategy_parts_never_import_each_other() -> None:
    crossing = [(a, b) for a, b in _edges_from("monta.decide") if b.startswith("monta.strategy")]
    crossing += [(a, b) for a, b in _edges_from("monta.strategy") if b.startswith("monta.decide")]
    assert crossing == []


def test_the_shared_features_import_neither_decide_nor_strategy() -> None:
    # both parts read monta.features; it importing either would make them import each other
    upward = [(a, b) for a, b in _edges_from("monta.features") if b.startswith(("monta.decide", "monta.strategy"))]
    assert upward == []


def test_the_held_out_check_names_monta_files_only_in_its_legacy_fallback() -> None:
    source = (ROOT / "overcooked_pz" / "harness" / "heldout.py").read_text()
    monta_files = ('"monta_adapter.json"', '"monitor.json"', '"chooser.json"')
    named = [line for line in source.splitlines() if any(f in line for f in monta_files)]
    assert named == [
        'LEGACY_ADAPTER_FILE = "monta_adapter.json"',
        'LEGACY_MONITOR_FILE = "monitor.json"',
        'LEGACY_CHOOSER_FILE = "chooser.json"',
    ]


POLICY_TREES = ("baselines", "monta")
NOT_POLICIES = ("monta/backends/", "monta/training/")
"""Model loaders (one model per process, by design) and training code are not policies."""
MUTATORS = frozenset({"append", "extend", "update", "setdefault", "pop", "popitem", "clear", "add", "insert", "remove"})


def _module_state_writes(tree: ast.Module) -> list[str]:
    """Module-level names a function writes to: ``global NAME``, ``NAME[k] = v``, ``del NAME[k]``
    or a mutating method call on a module-level name (the shape of a cache or registry)."""
    names = {
        t.id
        for node in tree.body
        if isinstance(node, (ast.Assign, ast.AnnAssign))
        for t in (node.targets if isinstance(node, ast.Assign) else [node.target])
        if isinstance(t, ast.Name)
    }
    found = []
    for fn in (n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))):
        for node in ast.walk(fn):
            if isinstance(node, ast.Global):
                found += node.names
            elif isinstance(node, ast.Subscript) and isinstance(node.ctx, (ast.Store, ast.Del)):
                if isinstance(node.value, ast.Name) and node.value.id in names:
                    found.append(node.value.id)
            elif isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr in MUTATORS:
                if isinstance(node.func.value, ast.Name) and node.func.value.id in names:
                    found.append(node.func.value.id)
    return found


def test_policies_keep_no_module_global_mutable_state() -> None:
    """A policy's state lives on the policy (reset each episode); a module-level cache keyed by
    ``id()`` outlives its objects and couples episodes (pure-function memos via functools are fine)."""
    offenders = {}
    for pkg in POLICY_TREES:
        for path in sorted((ROOT / pkg).rglob("*.py")):
            rel = path.relative_to(ROOT).as_posix()
            if rel.startswith(NOT_POLICIES):
                continue
            writes = _module_state_writes(ast.parse(path.read_text(), rel))
            if writes:
                offenders[rel] = sorted(set(writes))
    assert offenders == {}


def test_the_module_state_check_sees_a_cache() -> None:
    source = "CACHE = {}\n\ndef get(k):\n    CACHE[k] = 1\n    return CACHE[k]\n"
    assert _module_state_writes(ast.parse(source)) == ["CACHE"]


def test_one_rollout_loop_plays_the_games() -> None:
    """The runner, both whole-game checks and the counterfactual simulation go through it."""
    users = {a for a, b in GRAPH.edges if b == "overcooked_pz.rollout"}
    expected = {
        "overcooked_pz.harness.runner",
        "overcooked_pz.adaptation.labels.counterfactual",
        "baselines.joint",
        "monta.strategy.simulate",
    }
    assert expected <= users
