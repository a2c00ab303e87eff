"""MonTA's one config: the parts it names, the older keys it maps, one line per bad field."""

from __future__ import annotations

import pytest

from monta.agent import MonTA
from monta.config import DEFAULT_ADAPTER, DEFAULT_MONITOR, MonTAConfig
from monta.decide.adapters import AdapterDecider
from monta.decide.simulate import SimulateDecider
from overcooked_pz.errors import UserError
from overcooked_pz.layout import load_layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state

ORACLE = {"monitor": "oracle", "subtask_adapter": "oracle", "path_adapter": "oracle", "allow_oracle": True}


def test_the_upper_bounds_monta_oracle_maps_onto_simulated_decisions_and_strategy() -> None:
    config = MonTAConfig.from_params({**ORACLE, "counterfactual": {"horizon": 80, "partner": "greedy"}})
    assert (config.decide, config.strategy, config.horizon, config.partner) == ("simulate", "simulate", 80, "greedy")


def test_a_strategy_check_turned_off_leaves_no_strategy() -> None:
    assert MonTAConfig.from_params({**ORACLE, "strategy_check": False}).strategy == "none"


def test_old_strategy_check_settings_become_the_strategy_fields() -> None:
    config = MonTAConfig.from_params({**ORACLE, "strategy_check": {"horizon": 200, "seeds": 1}})
    assert (config.strategy_horizon, config.strategy_seeds) == (200, 1)


def test_a_chooser_means_learned_decisions_and_strategy() -> None:
    config = MonTAConfig.from_params({"monitor": "never", "chooser": {"kind": "learned", "path": "runs/c"}})
    assert (config.decide, config.strategy) == ("learned", "learned")


def test_a_strategy_model_beside_the_adapters_is_a_learned_strategy() -> None:
    config = MonTAConfig.from_params({"monitor": "never", "strategy_model": {"kind": "learned", "path": "runs/c"}})
    assert (config.decide, config.strategy) == ("adapters", "learned")


def test_the_old_human_model_names_the_partner() -> None:
    assert MonTAConfig.from_params({"monitor": "never", "human_model": "greedy"}).partner == "greedy"


def test_an_empty_monta_is_the_default_trio() -> None:
    config = MonTAConfig.from_params({})
    assert (config.monitor, config.subtask_adapter, config.path_adapter) == (
        DEFAULT_MONITOR,
        DEFAULT_ADAPTER,
        DEFAULT_ADAPTER,
    )


def test_a_misspelt_field_gets_one_line_with_the_right_name() -> None:
    with pytest.raises(UserError, match=r"^monta\.cooldwn: unknown field; did you mean 'cooldown'\?$"):
        MonTAConfig.from_params({"cooldwn": 2})


def test_simulation_needs_allow_oracle() -> None:
    with pytest.raises(UserError, match=r"monta\.decide: simulate .* needs allow_oracle: true"):
        MonTAConfig.from_params({"decide": "simulate"})


def test_learned_decisions_need_a_chooser() -> None:
    with pytest.raises(UserError, match=r"monta\.chooser: decide: learned needs a chooser"):
        MonTAConfig.from_params({"decide": "learned", "monitor": "never"})


def test_the_config_picks_the_decide_part() -> None:
    assert isinstance(MonTA(decide="simulate", allow_oracle=True).decide, SimulateDecider)
    assert isinstance(MonTA(monitor="never").decide, AdapterDecider)


def test_the_simulation_is_timed_as_simulate_and_the_monitor_is_never_asked() -> None:
    """MonTA-oracle's decisions used to be logged as the monitor's latency."""
    layout = load_layout("cramped_room")
    robot = MonTA(**ORACLE, strategy_check=False)
    human = make_policy("greedy")
    robot.reset(layout, 0, 0)
    human.reset(layout, 1, 1)
    rollout(layout, initial_state(layout), [robot, human], 20)
    assert sorted(robot.stats.latencies) == ["simulate"]


def test_an_adaptive_copy_has_the_same_parts_and_no_strategy() -> None:
    robot = MonTA(**ORACLE)
    copy = robot._adaptive_copy()
    assert (copy.config.decide, copy.config.strategy) == ("simulate", "none")
