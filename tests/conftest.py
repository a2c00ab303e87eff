"""Shared test helpers: the one test play loop, the CLI in a subprocess, the hand-made kitchens
several files use, and the stand-in chooser. Test modules import these from ``conftest`` (pytest
puts this folder on ``sys.path``); no test module imports another."""

from __future__ import annotations

import os
import string
import subprocess
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from overcooked_pz.clock import ClockSpec, PausedClock, make_clock
from overcooked_pz.layout import Layout
from overcooked_pz.layout.files import layout_from_yaml_dict
from overcooked_pz.policy import Message, Policy, exchange_messages
from overcooked_pz.rules import initial_state, step
from overcooked_pz.state import Item, OvercookedState

REPO = Path(__file__).resolve().parents[1]
TESTS = REPO / "tests"
SLOW_S = 10.0
"""A test whose call takes longer than this on a loaded 2-core machine carries ``@pytest.mark.slow``."""


def pytest_terminal_summary(terminalreporter: Any, exitstatus: int, config: Any) -> None:
    """Name the tests that ran past :data:`SLOW_S` without the ``slow`` marker, so the fast
    selection stays fast (a note, not a failure: timings vary with the machine's load)."""
    reports = [r for key in ("passed", "failed") for r in terminalreporter.stats.get(key, [])]
    over = sorted(
        {
            (r.duration, r.nodeid)
            for r in reports
            if r.when == "call" and r.duration > SLOW_S and "slow" not in r.keywords
        },
        reverse=True,
    )
    if over:
        terminalreporter.write_sep("-", f"{len(over)} test(s) over {SLOW_S:g} s without @pytest.mark.slow")
        for duration, nodeid in over:
            terminalreporter.write_line(f"{duration:7.1f}s  {nodeid}")


# ------------------------------------------------------------------ the play loop


@dataclass(frozen=True)
class Episode:
    """One played game: its score, every state (the start first, so ``ticks + 1``), every joint
    action, and every message delivered as ``(tick, sender index, message)``."""

    score: float
    states: tuple[OvercookedState, ...]
    actions: tuple[tuple[int, ...], ...]
    messages: tuple[tuple[int, int, Message], ...]


def play(
    layout: Layout,
    policies: Sequence[Policy],
    ticks: int,
    *,
    seeds: Sequence[int] | None = None,
    state: OvercookedState | None = None,
    clock: ClockSpec | None = None,
    reset: bool = True,
    on_tick: Callable[[int, OvercookedState, tuple[int, ...]], None] | None = None,
) -> Episode:
    """Play ``ticks`` ticks as the harness does: every policy acts on the same state, messages are
    delivered each tick, then the kitchen steps. ``seeds``: each player's reset seed (default: its
    index); ``reset=False`` keeps policies the caller has reset (and, say, sent a message);
    ``clock``: a latency clock per player (default: paused); ``on_tick(t, state, actions)`` runs
    after the players act, before the kitchen steps."""
    if reset:
        for i, policy in enumerate(policies):
            policy.reset(layout, i, i if seeds is None else seeds[i])
    clocks = [make_clock(clock, p.stats, seed=i) if clock else PausedClock(p.stats) for i, p in enumerate(policies)]
    state = initial_state(layout) if state is None else state
    score, states, actions, messages = 0.0, [state], [], []
    for t in range(ticks):
        joint = tuple(p.act(state, c) for p, c in zip(policies, clocks))
        if on_tick is not None:
            on_tick(t, state, joint)
        messages += [(t, sender, m) for sender, m in exchange_messages(policies)]
        state, info = step(layout, state, joint, with_events=False)
        score += info.sparse
        states.append(state)
        actions.append(joint)
        for c in clocks:
            c.advance()
    return Episode(score, tuple(states), tuple(actions), tuple(messages))


# ------------------------------------------------------------------ the command line


def run_cli(
    *args: str, cwd: Path | None = None, timeout: float = 120, test_plugins: bool = True
) -> subprocess.CompletedProcess[str]:
    """``python -m overcooked_pz ARGS`` in a subprocess (the repository and this folder importable,
    for the test plugins unless ``test_plugins=False``, as a user's shell has it); no window, no plot
    backend."""
    path = [str(REPO), *([str(TESTS)] if test_plugins else []), *filter(None, [os.environ.get("PYTHONPATH")])]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(path), "MPLBACKEND": "Agg", "SDL_VIDEODRIVER": "dummy"}
    return subprocess.run(
        [sys.executable, "-m", "overcooked_pz", *args],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


# ------------------------------------------------------------------ hand-made kitchens

LIVE_ROW = layout_from_yaml_dict({"name": "live_row", "grid": "XXXPXXX\nX2 1  X\nXOX XDX\nXXXSXXX"})
"""A one-wide row with a pocket under the robot (3, 2); the pot (3, 0) has one stand cell (3, 1)."""


def live_row_state(robot: tuple[int, int], human: tuple[int, int], human_held: str | None = None) -> OvercookedState:
    """:data:`LIVE_ROW` with the robot and the human moved (the human holding ``human_held``)."""
    s = initial_state(LIVE_ROW)
    held = None if human_held is None else Item(human_held)
    players = (replace(s.players[0], position=robot), replace(s.players[1], position=human, held=held))
    return s.with_players(players)


# ------------------------------------------------------------------ stand-in chooser


@dataclass
class Prefers:
    """A stand-in chooser: always the first candidate of one kind (else the first); ``strategy``:
    a strategy model asked with zero features. ``contexts``: what each decision was told."""

    kind: str
    strategy: Any = None
    contexts: list[Any] | None = None

    def choose(self, layout: Any, state: Any, robot: int, pool: list, context: Any) -> Any:
        from monta.training.chooser import ChooserDecision

        if self.contexts is not None:
            self.contexts.append(context)
        pick = next((c for c in pool if c.kind == self.kind), pool[0])
        return ChooserDecision(pick, tuple(float(c is pick) for c in pool), 0.0)

    def pick_strategy(self, layout: Any, state: Any, robot: int, listens: bool) -> Any:
        from monta.strategy.simulate import StrategyScores

        if self.strategy is None:
            return StrategyScores("adaptive", {})
        return self.strategy.pick(np.zeros(2), listens)


# ------------------------------------------------------------------ a trained chooser

CHOOSER_ARGS = ("--layouts", "monta_05", "cramped_room", "--val", "cramped_room", "--seeds", "1")
"""``train-chooser`` options for the smallest real build: two layouts, one game per partner model."""


@pytest.fixture(scope="session")
def trained_chooser(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A chooser folder built once per session with :data:`CHOOSER_ARGS`. Read it only: a test that
    reruns the command on it works on a copy (``shutil.copytree``)."""
    from overcooked_pz.cli import main

    out = tmp_path_factory.mktemp("chooser") / "c"
    assert main(["train-chooser", "--out", str(out), *CHOOSER_ARGS]) == 0
    return out


# ------------------------------------------------------------------ a tiny language model and its data

TRAINING_LAYOUTS = ("monta_15", "monta_17", "monta_18", "monta_19", "monta_20", "monta_26")


@pytest.fixture(scope="session")
def frames_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A small generated set (train/val/test on disjoint layouts)."""
    root = tmp_path_factory.mktemp("frames")
    from overcooked_pz.adaptation.sets.generate import GenerateConfig, generate, write_set

    write_set(generate(GenerateConfig(n=42, seed=1, layouts=TRAINING_LAYOUTS)), root)
    return root


@pytest.fixture(scope="session")
def tiny_model(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A random 2-layer Llama with a character-level tokenizer, as a Hugging Face folder."""
    torch = pytest.importorskip("torch")
    pytest.importorskip("peft")
    transformers = pytest.importorskip("transformers")
    from tokenizers import Regex, Tokenizer, models, pre_tokenizers

    folder = tmp_path_factory.mktemp("tiny_llama")
    vocab = {"<unk>": 0, "<pad>": 1, "</s>": 2, **{c: k + 3 for k, c in enumerate(sorted(set(string.printable)))}}
    tok = Tokenizer(models.WordLevel(vocab, unk_token="<unk>"))
    tok.pre_tokenizer = pre_tokenizers.Split(Regex(r"[\s\S]"), behavior="isolated")
    fast = transformers.PreTrainedTokenizerFast(
        tokenizer_object=tok, unk_token="<unk>", pad_token="<pad>", eos_token="</s>"
    )
    torch.manual_seed(0)
    config = transformers.LlamaConfig(
        vocab_size=len(vocab),
        hidden_size=32,
        intermediate_size=64,
        num_hidden_layers=2,
        num_attention_heads=2,
        num_key_value_heads=2,
        max_position_embeddings=4096,
    )
    transformers.LlamaForCausalLM(config).save_pretrained(folder)
    fast.save_pretrained(folder)
    return folder


def tiny_train_config(tiny_model: Path, frames_dir: Path, out: Path, **train: object) -> object:
    """The smallest real LoRA run: :func:`tiny_model` on a few frames of :func:`frames_dir`."""
    from monta.training.config import config_from_dict

    return config_from_dict(
        {
            "out": str(out),
            "base_model": str(tiny_model),
            "data": {"frames": str(frames_dir), "train_per_class": 2, "val_per_class": 1, "test_per_class": 1},
            "lora": {"r": 4, "alpha": 8, "target_modules": ["q_proj", "v_proj"], "layers": 1},
            "train": {"epochs": 1, "batch_size": 2, "save_every": 1, "lr": 1e-2, **train},
            "runtime": {"device": "cpu", "dtype": "float32", "threads": 1},
        }
    )


# ------------------------------------------------------------------ a stand-in BC model


def bc_stand_in(folder: Path, layout: str = "cramped_room", *, seed: int = 0, favour: int | None = None) -> Path:
    """A tiny random-weight BC checkpoint (``weights.npz`` + ``meta.json``, the format of
    :mod:`baselines.bc.model`) for ``layout``'s vector observation; ``favour`` makes it pick that
    action almost surely. A test stand-in, never a model."""
    from baselines.bc.model import BCModel, save_model
    from baselines.ppo.partners import vector_size

    rng = np.random.default_rng(seed)
    size = vector_size(layout, 400)
    weights = [rng.normal(0, 0.3, (size, 8)), np.zeros(8), rng.normal(0, 0.3, (8, 6)), np.zeros(6)]
    if favour is not None:
        weights[3][favour] = 50.0
    model = BCModel(
        tuple(np.asarray(w, dtype=np.float32) for w in weights),
        np.zeros(size, dtype=np.float32),
        np.ones(size, dtype=np.float32),
        {"layout": layout, "kind": "test stand-in", "old_dynamics": True},
    )
    return save_model(model, folder)


def load_script(name: str) -> Any:
    """The module of ``scripts/NAME.py`` (scripts are not a package), loaded fresh for a test."""
    import importlib.util

    path = Path(__file__).resolve().parents[1] / "scripts" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise ImportError(f"{path}: not a loadable script")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# ------------------------------------------------------------------ a robot holding the pot's last onion

LAST_ONION = layout_from_yaml_dict(
    {"name": "last_onion", "grid": "XXXXXXX\nX  2  X\nXXX XXX\nD 1  OX\nXXXSPXX", "orders": [["onion"] * 3]}
)
"""A side corridor above a one-pot kitchen (the robot, seat 0, below the doorway; the partner in the
corridor), one order of three onions."""


def holding_last_onion() -> OvercookedState:
    """:data:`LAST_ONION` one tick in with two onions in the pot and the robot holding the third: a
    greedy partner counts that onion as on its way and fetches none."""
    from overcooked_pz.state import Soup

    s = initial_state(LAST_ONION)
    return s.next_tick((replace(s.players[0], held=Item("onion")), s.players[1]), {(4, 4): Soup(("onion", "onion"))})


def doorway_standoff() -> OvercookedState:
    """:data:`LAST_ONION` with the robot in the corridor's doorway (3, 2) and the partner in the
    corridor at (3, 1), on the robot's way to its park cell (2, 1): each waits for the other."""
    s = initial_state(LAST_ONION)
    return s.with_players((replace(s.players[0], position=(3, 2)), replace(s.players[1], position=(3, 1))))


def mode_model_spec(folder: Path, beta: dict[str, float], first: dict[str, float], margin: float | None) -> dict:
    """A hand-set mode model saved in ``folder`` (``beta``: the switch's gain terms, ``first``: the
    first pick's; a positive ``left`` term says park) and its ``{kind: modes, path}`` spec."""
    import json

    from monta.features.modes import DESIGN
    from monta.training.modes import MODEL_FILE, ModeModel

    folder.mkdir(exist_ok=True)
    vec = [np.asarray([terms.get(n, 0.0) for n in DESIGN]) for terms in (beta, first)]
    (folder / MODEL_FILE).write_text(json.dumps(ModeModel(vec[0], margin, {}, vec[1]).to_dict()))
    return {"kind": "modes", "path": str(folder)}
