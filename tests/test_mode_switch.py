"""MonTA's mode switch: the partner read from its last ticks, the learned value of working vs
parking, the gate that keeps a losing switch off, and the fresh-kitchen guard on its training kitchens."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from monta.agent import MonTA
from monta.features.modes import DESIGN, FEATURES, Kitchen, mode_features
from monta.training.mode_data import TRAIN_PARTNERS, Fork, _partner, mode_player, replayed
from monta.training.modes import MODEL_FILE, TRAIN_GROUPS, ModeModel, choose_margin, fit, load_mode_model
from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import parse_config
from overcooked_pz.harness.heldout import HeldOutError
from overcooked_pz.layout import load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state

SHIPPED = Path(__file__).resolve().parents[1] / "monta" / "models" / "modes"


def _model(margin: float | None, **terms: float) -> ModeModel:
    return ModeModel(np.asarray([terms.get(name, 0.0) for name in DESIGN]), margin)


def _park_first_then_work(margin: float | None) -> ModeModel:
    """Predicts parking wins 50 points a game with no history, and loses 150 once a window is seen."""
    return _model(margin, left=50.0, **{"left*history": -200.0})


def _play(model: ModeModel, switch: bool, folder: Path, ticks: int = 100) -> MonTA:
    """MonTA with ``model`` (saved in ``folder``) beside a greedy partner on cramped_room."""
    folder.mkdir(exist_ok=True)
    (folder / MODEL_FILE).write_text(json.dumps(model.to_dict()))
    layout = load_layout("cramped_room")
    robot = MonTA(strategy="modes", mode_model={"kind": "modes", "path": str(folder)}, mode_switch=switch)
    partner = make_policy("greedy")
    robot.reset(layout, 0, 0)
    partner.reset(layout, 1, 0)
    rollout(layout, initial_state(layout), [robot, partner], ticks)
    return robot


def test_a_partner_standing_still_reads_as_still_not_moving() -> None:
    layout = load_layout("cramped_room")
    states = [initial_state(layout)] * 41
    x = mode_features(layout, Kitchen.of(layout), states, 0)
    assert (x[FEATURES.index("partner_still")], x[FEATURES.index("partner_moves")]) == (1.0, 0.0)


def test_a_replayed_partner_acts_as_the_games_partner_from_the_fork_on() -> None:
    layout = load_layout("cramped_room")
    spec = TRAIN_PARTNERS["switching"]
    partner = _partner(spec)
    partner.reset(layout, 1, 3)
    robot = mode_player("work")
    robot.reset(layout, 0, 3)
    game = rollout(layout, initial_state(layout), [robot, partner], 260, record=True)
    twin = replayed(lambda: _partner(spec), layout, 1, 3, game.states[:180])
    assert [twin.act(s) for s in game.states[180:]] == [a[1] for a in game.actions[180:]]


def test_the_network_predicts_points_on_rows_it_was_not_fitted_on() -> None:
    rng = np.random.default_rng(0)
    x = rng.uniform(0, 1, (400, len(FEATURES)))
    left, fluency = x[:, FEATURES.index("time_left")], x[:, FEATURES.index("fluency")]
    y = left * (60.0 - 120.0 * fluency) + rng.normal(0, 5, 400)  # cramped: parking wins, open: working
    model = fit(x[:300], y[:300])
    assert float(np.abs(model.predict(x[300:]) - y[300:]).mean()) < 6.0


def _fork(mode: str, label: float) -> Fork:
    features = [0.0] * len(FEATURES)
    features[FEATURES.index("time_left")] = 0.9
    return Fork("k", "greedy", 40, mode, tuple(features), (0.0, label))


def test_a_switch_that_lost_points_on_val_is_gated_off() -> None:
    says_park = _model(0.0, left=1e6)  # always: parking wins
    margin, _ = choose_margin(says_park, [_fork("work", -30.0), _fork("work", -10.0)])
    assert margin is None


def test_a_switch_that_won_points_on_val_keeps_a_margin() -> None:
    says_park = _model(0.0, left=1e6)
    margin, _ = choose_margin(says_park, [_fork("work", 30.0), _fork("work", 10.0)])
    assert margin == 0.0


def test_monta_parks_first_then_switches_to_work_when_the_model_says_so(tmp_path: Path) -> None:
    robot = _play(_park_first_then_work(10.0), switch=True, folder=tmp_path / "m")
    counters = robot.stats.counters
    assert (counters["strategy_park"], counters["mode_switches"], counters["strategy_greedy"]) == (1, 1, 1)


def test_the_strategy_only_ablation_keeps_its_first_pick(tmp_path: Path) -> None:
    robot = _play(_park_first_then_work(10.0), switch=False, folder=tmp_path / "m")
    assert (robot.stats.counters["strategy_park"], robot.stats.counters.get("mode_switches", 0)) == (1, 0)


def test_a_gated_off_model_never_switches(tmp_path: Path) -> None:
    robot = _play(_park_first_then_work(None), switch=True, folder=tmp_path / "m")
    assert robot.stats.counters.get("mode_switches", 0) == 0


def test_strategy_modes_without_a_mode_model_is_one_line() -> None:
    with pytest.raises(UserError, match=r"monta\.mode_model: strategy: modes needs \{kind: modes, path: DIR\}"):
        MonTA(strategy="modes")


def test_a_missing_mode_model_folder_names_the_command(tmp_path: Path) -> None:
    with pytest.raises(UserError, match="train it with overcooked-pz train-modes"):
        load_mode_model(tmp_path)


def test_the_shipped_model_loads_with_its_gate() -> None:
    assert load_mode_model(SHIPPED).beta.shape == (len(DESIGN),)


def test_fresh_kitchens_refuse_a_twin_of_a_mode_model_training_kitchen(tmp_path: Path) -> None:
    group = TRAIN_GROUPS[0]
    data = {
        "teams": [{"name": "M+GA", "partners": [
            {"name": "monta", "params": {"strategy": "modes", "mode_model": {"kind": "modes", "path": str(SHIPPED)}}},
            "greedy",
        ]}],
        "layouts": {"generate": [{"seed": group["seed"], "count": 1, "fluency": list(group["fluency"]),
                                  "size": list(group["size"]), "prefix": "again"}]},
        "output": str(tmp_path / "run" / "results.jsonl"),
    }
    with pytest.raises(HeldOutError, match=r"again_001 \(seed 28901\) is the kitchen .*modes_low_001\.yaml that .*mode_model\.path"):
        parse_config(data)


def test_train_modes_refuses_zero_seeds_in_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from overcooked_pz.cli import main

    assert main(["train-modes", "--out", str(tmp_path / "m"), "--seeds", "0"]) == 2
    assert capsys.readouterr().err.strip().splitlines()[-1].endswith(
        "train-modes --seeds: expected a whole number >= 1, got 0"
    )
