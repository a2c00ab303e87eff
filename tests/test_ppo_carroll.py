"""Carroll et al.'s reproduction: the PPO_SP and PPO_BC configs differ only in the partner, the
shipped policies load by name and play, agents meet the human proxy in both seats, and the
evaluation command keeps finished cells."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("torch")

from conftest import load_script

from baselines.ppo.config import load_config  # noqa: E402
from baselines.ppo.policy import CHECKPOINTS, PPOPolicy, resolve_checkpoint  # noqa: E402
from overcooked_pz.errors import UserError  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CLASSIC = ("cramped_room", "asymmetric_advantages", "coordination_ring", "forced_coordination",
           "counter_circuit_o_1order")  # fmt: skip
SHIPPED_CARROLL = sorted(p.parent.name for p in CHECKPOINTS.glob("*_[sb][pc]/meta.json"))


@pytest.mark.parametrize("layout", CLASSIC)
def test_ppo_sp_and_ppo_bc_configs_differ_only_in_partner_seat_and_out(layout: str) -> None:
    sp = load_config(ROOT / "configs" / f"ppo_sp_{layout}.yaml").to_dict()
    bc = load_config(ROOT / "configs" / f"ppo_bc_{layout}.yaml").to_dict()
    differing = {k for k in sp if sp[k] != bc[k]}
    assert differing == {"partner", "partner_seat", "out"}


@pytest.mark.parametrize("layout", CLASSIC)
def test_stage2_configs_differ_only_in_partner_seat_and_out(layout: str) -> None:
    """PPO_SP trained on and PPO_BC (SP-initialised): one recipe, only the partner differs."""
    sp = load_config(ROOT / "configs" / f"ppo_stage2_sp_{layout}.yaml").to_dict()
    bc = load_config(ROOT / "configs" / f"ppo_stage2_bc_{layout}.yaml").to_dict()
    assert {k for k in sp if sp[k] != bc[k]} == {"partner", "partner_seat", "out"}


def test_stage2_configs_start_from_the_layouts_stage1_self_play_policy_under_one_recipe() -> None:
    configs = {layout: load_config(ROOT / "configs" / f"ppo_stage2_bc_{layout}.yaml").to_dict() for layout in CLASSIC}
    assert {la: c["init_policy"] for la, c in configs.items()} == {la: f"{la}_sp" for la in CLASSIC}
    recipes = {json.dumps({k: v for k, v in c.items() if k not in ("layout", "out", "init_policy")}) for c in configs.values()}
    assert len(recipes) == 1


def test_ppo_sp_configs_are_self_play_under_old_dynamics() -> None:
    configs = [load_config(ROOT / "configs" / f"ppo_sp_{layout}.yaml") for layout in CLASSIC]
    assert {(c.partner, c.old_dynamics) for c in configs} == {("self", True)}


@pytest.mark.parametrize("name", SHIPPED_CARROLL)
def test_a_shipped_reproduction_policy_says_its_partner_and_old_dynamics(name: str) -> None:
    meta = json.loads((CHECKPOINTS / name / "meta.json").read_text())
    layout, kind = name.rsplit("_", 1)
    assert (meta["layout"], meta["partner"], meta["old_dynamics"]) == (layout, {"sp": "self", "bc": "bc"}[kind], True)


SHIPPED_STAGE2 = sorted(p.parent.name for kind in ("sp_long", "bc_spinit", "bc_30min")
                        for p in CHECKPOINTS.glob(f"*_{kind}/meta.json"))  # fmt: skip


@pytest.mark.parametrize("name", SHIPPED_STAGE2)
def test_a_shipped_stage2_policy_started_from_its_layouts_self_play_policy(name: str) -> None:
    meta = json.loads((CHECKPOINTS / name / "meta.json").read_text())
    layout, kind = name.removesuffix("_sp_long").removesuffix("_bc_spinit").removesuffix("_bc_30min"), name.rsplit("_", 2)[-2]
    got = (meta["layout"], meta["partner"], meta["old_dynamics"], meta["config"]["init_policy"])
    assert got == (layout, {"sp": "self", "bc": "bc"}[kind], True, f"{layout}_sp")


@pytest.mark.slow
def test_a_shipped_ppo_bc_loaded_by_name_helps_the_greedy_agent_more_than_standing_still() -> None:
    from baselines import make_policy
    from overcooked_pz.layout import load_layout
    from overcooked_pz.rollout import rollout
    from overcooked_pz.rules import initial_state

    layout = load_layout("cramped_room")

    def score(robot: object) -> float:
        greedy = make_policy("greedy", old_dynamics=True)
        robot.reset(layout, 0, seed=0)
        greedy.reset(layout, 1, seed=0)
        return rollout(layout, initial_state(layout), [robot, greedy], 400, old_dynamics=True).score

    assert score(PPOPolicy(checkpoint="cramped_room_bc")) > score(make_policy("stay"))


def test_an_unknown_policy_name_gets_one_line_listing_the_shipped_ones() -> None:
    with pytest.raises(UserError, match=r"'nope' is neither a folder nor a shipped policy \(.*cramped_room_bc"):
        resolve_checkpoint("nope")


def test_the_proxy_takes_seat_i_mod_2_and_the_agent_the_other() -> None:
    from baselines.ppo.proxy_eval import play_with_proxy

    result = play_with_proxy("stay", "cramped_room", seed=0, games=4, horizon=5)
    assert result.agent_seats == (1, 0, 1, 0)


def test_the_paired_difference_is_the_mean_of_per_seed_differences() -> None:
    from baselines.ppo.proxy_eval import paired_difference

    a = {"agent": "a", "seeds": [0, 1, 2], "both": {"per_seed": [10.0, 20.0, 30.0]}}
    b = {"agent": "b", "seeds": [0, 1, 2], "both": {"per_seed": [5.0, 20.0, 20.0]}}
    assert paired_difference(a, b)["mean"] == 5.0


def test_a_paired_difference_on_other_seeds_is_refused() -> None:
    from baselines.ppo.proxy_eval import paired_difference

    a = {"agent": "a", "seeds": [0, 1], "both": {"per_seed": [1.0, 2.0]}}
    b = {"agent": "b", "seeds": [0, 2], "both": {"per_seed": [1.0, 2.0]}}
    with pytest.raises(UserError, match=r"the seeds differ \(\[0, 1\] vs \[0, 2\]\)"):
        paired_difference(a, b)


def test_the_human_pairs_row_counts_the_test_split_games() -> None:
    from baselines.ppo.proxy_eval import human_pairs
    from overcooked_pz.human_data import load_games

    assert human_pairs("cramped_room")["both"]["n"] == len(load_games("cramped_room", "test"))


@pytest.mark.slow
def test_the_evaluation_command_writes_the_table_and_keeps_finished_cells(tmp_path: Path) -> None:
    cmd = [sys.executable, str(ROOT / "scripts" / "carroll_reproduction.py"), "evaluate", "--layouts", "cramped_room",
           "--agents", "stay", "--seeds", "2", "--games", "2", "--json", str(tmp_path / "r.json"),
           "--img", str(tmp_path), "--table", str(tmp_path / "t.md"), "--page", str(tmp_path / "page.md")]  # fmt: skip
    (tmp_path / "page.md").write_text("# page\n<!-- table: scripts/carroll_reproduction.py report -->\nold\n<!-- end of table -->\n")
    first = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert first.returncode == 0, first.stderr
    cell = json.loads((tmp_path / "r.json").read_text())["cells"]["cramped_room/stay"]
    assert (cell["both"]["n"], cell["games_per_seed"]) == (2, 2)
    assert "| stay (n 2 seeds x 2 games) | " in (tmp_path / "page.md").read_text()
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert "stay (stay) + human proxy" not in again.stderr  # the finished cell is not played again


def test_the_evaluation_command_refuses_an_odd_number_of_games(tmp_path: Path) -> None:
    cmd = [sys.executable, str(ROOT / "scripts" / "carroll_reproduction.py"), "evaluate", "--games", "3",
           "--json", str(tmp_path / "r.json")]  # fmt: skip
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert "--games: 3: an even number >= 2" in out.stderr


@pytest.mark.slow
def test_snapshot_every_keeps_a_policy_every_n_updates_and_restart_removes_them(tmp_path: Path) -> None:
    from baselines.ppo.config import parse_config
    from baselines.ppo.train import train

    tiny = {"num_envs": 4, "rollout_steps": 8, "minibatches": 2, "epochs": 1, "eval_episodes": 2,
            "total_env_steps": 4 * 8 * 4, "snapshot_every": 2, "out": str(tmp_path / "run")}  # fmt: skip
    train(parse_config(tiny), stream=None)
    kept = sorted(p.name for p in (tmp_path / "run" / "snapshots").iterdir())
    assert kept == ["update_00002", "update_00004"]
    train(parse_config({**tiny, "total_env_steps": 4 * 8 * 1}), stream=None, restart=True)
    assert sorted(p.name for p in (tmp_path / "run" / "snapshots").iterdir()) == []


def test_train_ppo_time_limit_flag_overrides_the_config() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "overcooked_pz", "train-ppo", str(ROOT / "configs" / "ppo_bc_cramped_room.yaml"),
         "--check", "--time-limit-min", "30"], capture_output=True, text=True, timeout=120, cwd=ROOT,
    )  # fmt: skip
    assert json.loads(out.stdout)["time_limit_min"] == 30.0


def test_train_ppo_seed_flag_overrides_the_config() -> None:
    import contextlib
    import io

    from overcooked_pz.cli import main

    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        main(["train-ppo", str(ROOT / "configs" / "ppo_stage2_bc_coordination_ring.yaml"), "--check", "--seed", "1"])
    assert json.loads(buffer.getvalue())["seed"] == 1


@pytest.mark.parametrize("layout", ["coordination_ring", "forced_coordination"])
def test_a_30_minute_stage2_config_is_the_stage2_recipe_with_three_times_the_kitchen_steps(layout: str) -> None:
    shipped = load_config(ROOT / "configs" / f"ppo_stage2_bc_{layout}.yaml").to_dict()
    longer = load_config(ROOT / "configs" / f"ppo_stage2_bc_{layout}_30min.yaml").to_dict()
    changed = {k: longer[k] for k in shipped if shipped[k] != longer[k]}
    assert changed == {"out": f"runs/ppo_stage2_bc_{layout}_30min", "total_env_steps": 3 * shipped["total_env_steps"],
                       "time_limit_min": 21.5}  # fmt: skip


@pytest.mark.parametrize("row", ["MonTA", "MonTA_check", "MonTA_oracle_bc"])
def test_the_monta_rows_of_the_reproduction_pass_montas_config_validator(row: str) -> None:
    from monta.config import MonTAConfig

    spec, params = load_script("carroll_reproduction").agent_spec(row, "cramped_room", CHECKPOINTS)
    assert (spec, type(MonTAConfig.from_params(params)).__name__) == ("monta", "MonTAConfig")


def test_the_oracle_row_plans_with_the_train_split_bc_model_not_the_proxy() -> None:
    from monta.config import MonTAConfig

    _, params = load_script("carroll_reproduction").agent_spec("MonTA_oracle_bc", "cramped_room", CHECKPOINTS)
    config = MonTAConfig.from_params(params)
    assert (config.decide, config.strategy, config.partner_model.name) == ("simulate", "simulate", "bc")


@pytest.mark.slow
def test_the_report_names_the_size_of_a_row_evaluated_on_fewer_games(tmp_path: Path) -> None:
    cell = {"agent": "saa", "seeds": [0, 1, 2], "games_per_seed": 2,
            "both": {"mean": 12.0, "ci95": [10.0, 14.0], "n": 3, "per_seed": [10.0, 12.0, 14.0]}}  # fmt: skip
    full = {**cell, "agent": "stay", "seeds": list(range(10)), "games_per_seed": 16}
    (tmp_path / "r.json").write_text(json.dumps({"cells": {"cramped_room/SAA": cell, "cramped_room/stay": full}}))
    cmd = [sys.executable, str(ROOT / "scripts" / "carroll_reproduction.py"), "report", "--json", str(tmp_path / "r.json"),
           "--img", str(tmp_path), "--table", str(tmp_path / "t.md"), "--page", str(tmp_path / "none.md")]  # fmt: skip
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=ROOT)
    lines = (tmp_path / "t.md").read_text().splitlines()
    rows = [line.split(" | ")[0] for line in lines if line.startswith(("| SAA", "| stay"))]
    assert (out.returncode, rows) == (0, ["| stay", "| SAA (SmolLM2-135M picks each subtask) (n 3 seeds x 2 games)"])
