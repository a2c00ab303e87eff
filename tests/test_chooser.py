"""MonTA's learned chooser: its features, its training, its strategy model and how MonTA plays it."""

from __future__ import annotations

import contextlib
import io
import json
import shutil
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import CHOOSER_ARGS, Prefers, play

from monta.agent import MonTA
from monta.features.candidate_rows import Context, can_finish_alone, feature_rows, start_features, when_heard
from monta.strategy.play import STRATEGY_STALL
from monta.strategy.simulate import STRATEGIES
from monta.training.chooser import HIDDEN, LearnedChooser, baselines, make_chooser, pick_rate, train_chooser
from monta.training.moments import Moment, load_moments, play_and_record, save_moments
from monta.training.strategy_model import fit_strategy_model, rule_regret, train_strategy_model
from overcooked_pz.adaptation.candidates import CANDIDATE_KINDS, CounterfactualConfig, candidates
from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import parse_config
from overcooked_pz.harness.heldout import (
    PAPER_HELD_OUT,
    HeldOutError,
    learned_layouts,
    learning_layouts,
    read_provenance,
)
from overcooked_pz.layout import load_layout
from overcooked_pz.layout.files import layout_from_yaml_dict
from overcooked_pz.plugins import make_policy
from overcooked_pz.rules import initial_state

ROOT = Path(__file__).resolve().parents[1]

# a one-wide row: the robot (1) at (3, 1) stands between the human (2) and the pot, dish and serving
ROW = layout_from_yaml_dict({"name": "chooser_row", "grid": "XXXPXXX\nXO2 1DX\nXXXXSXX"})
LISTENING = CounterfactualConfig.parse({"partner": "instructable"})


def _moment(layout: str, kinds: tuple[str, ...], best: int, rows: np.ndarray) -> Moment:
    rewards = tuple(20.0 if i == best else 0.0 for i in range(len(kinds)))
    return Moment(layout, "greedy", 0, 0, rows, best, rewards, kinds, f"{layout}{rows.sum()}{best}")


def _kind_rows(kinds: tuple[str, ...], signal: float) -> np.ndarray:
    """Rows whose kind columns are one-hot; the stay row's last column says whether staying helps."""
    rows = np.zeros((len(kinds), len(CANDIDATE_KINDS) + 1), np.float32)
    for i, k in enumerate(kinds):
        rows[i, CANDIDATE_KINDS.index(k)] = 1.0
        rows[i, -1] = signal if k == "robot_stay" else 0.0
    return rows


def _toy_moments(layouts: list[str], n: int = 30) -> list[Moment]:
    """Stay is best when the signal is on, nothing otherwise."""
    kinds = ("nothing", "robot_stay", "robot_park")
    out = []
    for layout in layouts:
        for k in range(n):
            signal = float(k % 2)
            out.append(_moment(layout, kinds, 1 if signal else 0, _kind_rows(kinds, 2 * signal - 1 + 0.01 * k)))
    return out


def _play(robot: MonTA, partner_name: str, layout: Any, ticks: int) -> tuple:
    """The states of ``ticks`` ticks of ``robot`` (seat 0) beside a fresh ``partner_name``."""
    return play(layout, [robot, make_policy(partner_name)], ticks).states


# ------------------------------------------------------------------ features


def test_feature_rows_have_one_row_per_candidate_with_its_kind_marked() -> None:
    state = initial_state(ROW)
    pool = candidates(ROW, state, 0, LISTENING)
    rows = feature_rows(ROW, state, 0, pool, Context())
    kind_columns = rows[:, -(len(CANDIDATE_KINDS) + 6) : -6]
    marked = [CANDIDATE_KINDS[int(np.argmax(r))] for r in kind_columns]
    assert marked == [c.kind for c in pool]


def test_the_incumbent_candidate_is_flagged_in_its_row_only() -> None:
    state = initial_state(ROW)
    pool = candidates(ROW, state, 0, LISTENING)
    stay = next(c for c in pool if c.kind == "robot_stay")
    rows = feature_rows(ROW, state, 0, pool, Context(incumbent=stay))
    flag = rows[:, -6]
    assert flag.tolist() == [float(c == stay) for c in pool]


def test_an_agent_walled_off_by_its_partner_cannot_finish_alone() -> None:
    state = initial_state(ROW)  # the human at (2, 1) has only the onion behind it; the robot is in the way
    assert (can_finish_alone(ROW, state, 1), can_finish_alone(ROW, state, 0)) == (False, False)


def test_start_features_say_whether_the_partner_listens() -> None:
    state = initial_state(ROW)
    listening, deaf = start_features(ROW, state, 0, True), start_features(ROW, state, 0, False)
    assert (listening[0, 0], deaf[0, 0]) == (1.0, 0.0)


# ------------------------------------------------------------------ training


def test_trained_chooser_learns_a_rule_that_holds_on_other_layouts() -> None:
    moments = _toy_moments(["monta_01", "monta_02", "monta_05"])
    chooser = train_chooser(moments, ["monta_05"], hidden=(0,), refit=False)
    val = chooser.summary["val"]["0"]
    assert val["agree"] == 1.0


def test_the_trivial_pickers_are_reported_beside_the_chooser() -> None:
    moments = _toy_moments(["monta_05"])
    rates = baselines(moments)
    assert {k: round(v["agree"], 2) for k, v in rates.items() if k != "random"} == {
        "never_adapt": 0.5,
        "first_option": 0.5,
    }


def test_regret_is_the_reward_a_pick_gives_up() -> None:
    moments = _toy_moments(["monta_05"], n=4)
    assert pick_rate(moments, lambda m: 2)["regret"] == 20.0


def test_a_chooser_refit_on_val_records_val_as_learned_from() -> None:
    chooser = train_chooser(_toy_moments(["monta_01", "monta_05"]), ["monta_05"], hidden=(0,))
    assert (chooser.train_layouts, chooser.val_layouts) == (("monta_01",), ("monta_05",))


def test_saved_chooser_scores_as_before(tmp_path: Path) -> None:
    chooser = train_chooser(_toy_moments(["monta_01", "monta_05"]), ["monta_05"], hidden=(0,))
    chooser.save(tmp_path)
    again = LearnedChooser.load(tmp_path)
    rows = _toy_moments(["monta_01"], n=2)[1].rows
    np.testing.assert_allclose(again.scores(rows), chooser.scores(rows), rtol=1e-5)


def test_a_saved_chooser_writes_its_provenance(tmp_path: Path) -> None:
    chooser = train_chooser(_toy_moments(["monta_01", "monta_05"]), ["monta_05"], hidden=(0,))
    chooser.save(tmp_path)
    assert read_provenance(tmp_path, "chooser").layouts == {"train": ("monta_01",), "val": ("monta_05",)}


def test_a_chooser_saved_before_provenance_files_is_still_checked(tmp_path: Path) -> None:
    chooser = train_chooser(_toy_moments(["monta_01", "monta_05"]), ["monta_05"], hidden=(0,))
    chooser.save(tmp_path)
    (tmp_path / "provenance.json").unlink()  # what an older build left: chooser.json only
    found = learned_layouts({"chooser": {"kind": "learned", "path": str(tmp_path)}}, "params")
    assert found == [("params.chooser.path", ("monta_01", "monta_05"))]


def test_saved_moments_read_back_equal(tmp_path: Path) -> None:
    moments = _toy_moments(["monta_01"], n=3)
    save_moments(moments, tmp_path / "m.jsonl")
    back = load_moments(tmp_path / "m.jsonl")
    assert [(m.best, m.kinds, m.rows.tolist()) for m in back] == [(m.best, m.kinds, m.rows.tolist()) for m in moments]


def test_a_harvested_moments_label_earns_the_most_reward() -> None:
    moments = play_and_record(MonTA, "cramped_room", "greedy", 0, horizon=48, explore=0.0)
    assert [m.rewards[m.best] for m in moments] == [max(m.rewards) for m in moments]


def test_a_harvested_moment_has_a_row_per_candidate() -> None:
    moments = play_and_record(MonTA, "cramped_room", "instructable", 0, horizon=32, explore=0.0)
    assert [m.rows.shape[0] for m in moments] == [len(m.kinds) for m in moments]


def test_chooser_folder_without_a_model_is_one_line(tmp_path: Path) -> None:
    with pytest.raises(UserError, match=r"chooser\.path: .* holds no chooser\.json"):
        make_chooser({"kind": "learned", "path": str(tmp_path)})


def test_chooser_build_with_an_unknown_field_is_refused(tmp_path: Path) -> None:
    with pytest.raises(
        UserError, match=r"^monta\.chooser\.build\.epochs: unknown field \(known: layouts, exclude, val,"
    ):
        make_chooser({"kind": "learned", "path": str(tmp_path), "build": {"epochs": 3}})


def test_chooser_build_that_learns_an_excluded_val_layout_is_refused(tmp_path: Path) -> None:
    spec = {"kind": "learned", "path": str(tmp_path), "build": {"val": ["monta_19"]}}
    with pytest.raises(UserError, match=r"^monta\.chooser\.build\.val: monta_19 is excluded \(an evaluation layout\)$"):
        make_chooser(spec)


def test_chooser_with_an_old_format_is_refused(tmp_path: Path) -> None:
    (tmp_path / "chooser.json").write_text(json.dumps({"format": "chooser-signals:v0"}))
    with pytest.raises(UserError, match="has format 'chooser-signals:v0'"):
        LearnedChooser.load(tmp_path)


# ------------------------------------------------------------------ the strategy model


def _strategy_examples() -> list[dict]:
    """Stay wins by 60 where the first feature is on, greedy ties adaptive elsewhere."""
    out = []
    for k in range(12):
        cramped = k % 2 == 0
        scores = {"adaptive": 100.0, "greedy": 100.0, "stay": 160.0 if cramped else 40.0}
        out.append({"layout": f"l{k}", "partner": "greedy", "scores": scores, "row": [float(cramped), 0.1 * k]})
    return out


def test_strategy_model_stands_aside_where_standing_aside_wins() -> None:
    model = fit_strategy_model(_strategy_examples(), ridge=1.0)
    picks = [model.pick(np.array([c, 0.5]), listens=False).best for c in (1.0, 0.0)]
    assert picks == ["stay", "adaptive"]


def test_strategy_model_never_asks_a_partner_that_does_not_listen() -> None:
    examples = [dict(e, scores={**e["scores"], "human_wait": 500.0}) for e in _strategy_examples()]
    model = fit_strategy_model(examples, ridge=1.0)
    assert model.pick(np.array([0.0, 0.5]), listens=False).best != "human_wait"


def test_strategy_model_beats_always_adaptive_when_held_out() -> None:
    model, summary = train_strategy_model(_strategy_examples())
    held = summary["leave_one_layout_out"][str(summary["ridge"])]["regret"]
    assert held < summary["trivial"]["always_adaptive"]["regret"]


def test_a_strategy_model_no_better_than_always_adaptive_is_not_kept() -> None:
    examples = [dict(e, scores={"adaptive": 100.0, "greedy": 90.0, "stay": 40.0}) for e in _strategy_examples()]
    model, summary = train_strategy_model(examples)
    assert (model, summary["kept"]) == (None, False)


def test_rule_regret_counts_the_points_given_up() -> None:
    assert rule_regret(_strategy_examples()[:2], ["adaptive", "adaptive"])["regret"] == 30.0


# ------------------------------------------------------------------ playing


def test_monta_plays_the_choosers_pick() -> None:
    layout = load_layout("cramped_room")
    robot = MonTA("never", chooser=Prefers("robot_stay"))
    states = _play(robot, "greedy", layout, 20)
    assert {s.players[0].position for s in states} == {states[0].players[0].position}


def test_monta_stops_asking_a_partner_that_walks_on_to_wait() -> None:
    layout = load_layout("cramped_room")
    robot = MonTA("never", chooser=Prefers("human_wait"))
    _play(robot, "greedy", layout, 20)
    assert robot.stats.counters.get("partner_ignored_wait") == 1


def test_monta_keeps_asking_a_partner_that_waits() -> None:
    layout = load_layout("cramped_room")
    chooser = Prefers("human_wait", contexts=[])
    robot = MonTA("never", chooser=chooser)
    _play(robot, "instructable", layout, 40)
    assert [c.listens for c in chooser.contexts] == [True, True, True]


def test_monta_tells_its_chooser_once_a_partner_walks_on_from_a_wait() -> None:
    layout = load_layout("cramped_room")
    chooser = Prefers("human_wait", contexts=[])
    robot = MonTA("never", chooser=chooser)
    _play(robot, "greedy", layout, 40)
    assert [c.listens for c in chooser.contexts] == [True, False, False]


def test_a_predicted_strategy_gives_way_to_adaptive_play_after_a_stall() -> None:
    fitted = fit_strategy_model(_strategy_examples(), ridge=1.0)
    weights = np.zeros_like(fitted.weights)
    weights[STRATEGIES.index("stay"), -1] = 50.0  # standing aside predicted to win by 50 everywhere
    robot = MonTA("never", chooser=Prefers("nothing", replace(fitted, weights=weights)))
    _play(robot, "greedy", ROW, 80)  # the robot stands between the human and the pot: a stall
    assert (robot.stats.counters.get("strategy_stay"), robot.strategy.chosen) == (1, "adaptive")


def _waiting_robot() -> MonTA:
    """MonTA whose strategy model predicts asking the human to wait, everywhere."""
    fitted = fit_strategy_model(_strategy_examples(), ridge=1.0)
    weights = np.zeros_like(fitted.weights)
    weights[STRATEGIES.index("human_wait"), -1] = 50.0
    return MonTA("never", chooser=Prefers("nothing", replace(fitted, weights=weights)))


def _first_requests(robot: MonTA, layout: Any, ticks: int) -> list[tuple[int, str]]:
    """(tick, text) of each instruction the robot sends an instructable partner in ``ticks`` ticks."""
    episode = play(layout, [robot, make_policy("instructable")], ticks)
    return [(t, m.text) for t, _, m in episode.messages if m.kind == "instruction"]


# the human (2) steps up to fetch an onion onto the one cell by the onion crate: frozen there, it
# would shut the robot (1) off from every onion
CRATE = layout_from_yaml_dict({"name": "chooser_crate", "grid": "XXXXXXXX\nXO    1X\nXX2XPDSX\nXXXXXXXX"})


def test_the_partner_is_heard_where_this_ticks_moves_leave_it() -> None:
    assert when_heard(CRATE, initial_state(CRATE)).players[1].position == (2, 1)


def _heard_robot(layout: Any) -> MonTA:
    """The waiting robot beside a partner that has shown it listens (so a wait may be predicted)."""
    robot = _waiting_robot()
    robot.reset(layout, 0, 0)
    robot.memory.heard_wait = True
    return robot


def test_a_predicted_wait_is_never_the_first_tick_strategy() -> None:
    robot = _waiting_robot()
    assert _first_requests(robot, load_layout("cramped_room"), 1) == []
    assert robot.strategy.chosen != "human_wait"


def test_a_predicted_wait_is_held_while_the_partner_would_wait_in_the_robots_way() -> None:
    robot = _heard_robot(CRATE)
    robot.act(initial_state(CRATE), None)
    assert (robot.stats.counters.get("strategy_wait_held"), robot.strategy.adaptive) == (1, True)


def test_a_predicted_wait_is_sent_at_once_where_the_partner_blocks_nothing() -> None:
    layout = load_layout("cramped_room")
    robot = _heard_robot(layout)
    sent = []
    robot.seat.send = lambda text, **kw: sent.append((kw.get("timestep"), text))
    robot.act(initial_state(layout), None)
    assert sent == [(0, "Could you wait where you are for a moment?")]


def test_a_held_wait_is_dropped_after_a_stall() -> None:
    robot = _heard_robot(CRATE)
    state = initial_state(CRATE)
    heard = state.with_players((state.players[0], replace(state.players[1], position=(2, 1))))
    for t in range(STRATEGY_STALL + 2):  # the partner stays on the crate's cell: the wait never goes
        robot.act(replace(heard, timestep=t), None)
    assert (robot.stats.counters.get("strategy_wait_dropped"), robot.strategy.chosen) == (1, "adaptive")


def test_chooser_replaces_the_simulation_so_counterfactual_is_refused() -> None:
    with pytest.raises(UserError, match="the learned chooser replaces the simulation; leave counterfactual out"):
        MonTA("never", chooser=Prefers("nothing"), counterfactual={"horizon": 40})


# ------------------------------------------------------------------ held out


def test_a_chooser_build_learns_from_no_evaluated_kitchen_by_default() -> None:
    names = learning_layouts(None, PAPER_HELD_OUT, "build")
    assert sorted(set(names) & set(PAPER_HELD_OUT)) == []


def _chooser_sweep(path: Path, layout: str) -> dict[str, Any]:
    """A sweep of the chooser saved at ``path`` with a greedy partner on ``layout``."""
    monta = {"name": "monta", "params": {"monitor": "never", "chooser": {"kind": "learned", "path": str(path)}}}
    return {"teams": [{"partners": [monta, "greedy"]}], "layouts": [layout]}


def test_sweep_refuses_a_chooser_trained_on_an_evaluated_layout(tmp_path: Path) -> None:
    chooser = train_chooser(_toy_moments(["monta_19", "monta_05"]), ["monta_05"], hidden=(0,))
    chooser.save(tmp_path)
    config = _chooser_sweep(tmp_path, "monta_19")
    with pytest.raises(HeldOutError, match=r"params\.chooser\.path: trained on monta_19, which this sweep evaluates"):
        parse_config(config)


def test_sweep_refuses_a_chooser_build_that_would_learn_an_evaluated_layout(tmp_path: Path) -> None:
    chooser = {"kind": "learned", "path": str(tmp_path / "c"), "build": {"exclude": ["monta_07"]}}
    config = {
        "teams": [{"partners": [{"name": "monta", "params": {"monitor": "never", "chooser": chooser}}, "greedy"]}],
        "layouts": ["monta_27"],
    }
    with pytest.raises(HeldOutError, match="trained on monta_27"):
        parse_config(config)


# ------------------------------------------------------------------ the command


def test_train_chooser_refuses_an_evaluated_layout_as_val(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from overcooked_pz.cli import main

    code = main(["train-chooser", "--out", str(tmp_path / "c"), "--val", "monta_19"])
    err = capsys.readouterr().err.strip()
    assert (code, err) == (
        2,
        "overcooked-pz train-chooser: error: train-chooser.val: monta_19 is excluded (an evaluation layout)",
    )


@dataclass(frozen=True)
class Rerun:
    """``train-chooser`` run again on a copy of the session's chooser: the games file's
    modification time before and after, and what the command said on stderr."""

    stamp_before: int
    stamp_after: int
    err: str


@pytest.fixture(scope="module")
def rerun(trained_chooser: Path, tmp_path_factory: pytest.TempPathFactory) -> Rerun:
    from overcooked_pz.cli import main

    out = Path(shutil.copytree(trained_chooser, tmp_path_factory.mktemp("rerun") / "c"))
    before = (out / "moments_round0.jsonl").stat().st_mtime_ns
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        main(["train-chooser", "--out", str(out), *CHOOSER_ARGS])
    return Rerun(before, (out / "moments_round0.jsonl").stat().st_mtime_ns, err.getvalue())


@pytest.mark.slow
def test_train_chooser_rerun_reuses_its_games(rerun: Rerun) -> None:
    assert rerun.stamp_after == rerun.stamp_before


@pytest.mark.slow
def test_train_chooser_says_before_each_fit(rerun: Rerun) -> None:
    fits = [line for line in rerun.err.splitlines() if line.startswith("fitting the chooser")]
    assert len(fits) == len(HIDDEN) + 1  # the games are read back: only the fits run


@pytest.mark.slow
def test_train_chooser_shows_the_strategy_model_beside_the_trivial_rules(trained_chooser: Path) -> None:
    from overcooked_pz.cli.train_chooser import summary_lines

    lines = summary_lines(json.loads((trained_chooser / "chooser.json").read_text())["summary"])
    header = next(i for i, line in enumerate(lines) if line.startswith("strategy model"))
    names = [line.split()[0] for line in lines[header + 1 :]]
    assert names == ["model", "always_adaptive", "always_greedy", "always_stay", "always_park"]


@pytest.mark.slow
def test_train_chooser_saves_the_strategy_examples_its_model_was_fitted_on(trained_chooser: Path) -> None:
    examples = json.loads((trained_chooser / "strategy_examples.json").read_text())
    summary = json.loads((trained_chooser / "chooser.json").read_text())["summary"]["strategy"]
    # always adaptive's regret worked out by hand from the saved games: the points below each game's best
    by_hand = float(np.mean([max(e["scores"].values()) - e["scores"]["adaptive"] for e in examples]))
    assert (summary["examples"], summary["trivial"]["always_adaptive"]["regret"]) == (
        len(examples),
        pytest.approx(by_hand),
    )


@pytest.mark.slow
def test_train_chooser_records_what_it_learned_from(trained_chooser: Path) -> None:
    chooser = LearnedChooser.load(trained_chooser)
    assert (chooser.train_layouts, chooser.val_layouts) == (("monta_05",), ("cramped_room",))


def test_a_kitchen_identical_to_an_excluded_one_is_not_learned_from() -> None:
    with pytest.raises(UserError, match="random0 is the same kitchen as the excluded forced_coordination"):
        learning_layouts(["random0", "corridor"], ["forced_coordination"], "build")


def test_sweep_refuses_a_chooser_trained_on_the_same_kitchen_under_another_name(tmp_path: Path) -> None:
    chooser = train_chooser(_toy_moments(["random0", "monta_05"]), ["monta_05"], hidden=(0,))
    chooser.save(tmp_path)
    config = _chooser_sweep(tmp_path, "forced_coordination")
    with pytest.raises(
        HeldOutError, match=r"trained on random0 \(the kitchen of forced_coordination\), which this sweep evaluates"
    ):
        parse_config(config)


def test_a_generated_layout_file_is_a_learning_layout(tmp_path: Path) -> None:
    path = tmp_path / "gen.yaml"
    path.write_text("name: gen\ngrid: |\n  XSXXXPX\n  X  XX X\n  X1 X 2X\n  XX   OX\n  XXXXDXX\n")
    assert learning_layouts([str(path)], PAPER_HELD_OUT, "build") == [str(path)]


def test_a_folder_of_layout_files_is_each_of_its_kitchens(tmp_path: Path) -> None:
    grid = "grid: |\n  XSXXXPX\n  X  XX X\n  X1 X 2X\n  XX   OX\n  XXXXDXX\n"
    for name in ("b", "a"):
        (tmp_path / f"{name}.yaml").write_text(f"name: {name}\n{grid}")
    assert learning_layouts([str(tmp_path)], PAPER_HELD_OUT, "build") == [
        str(tmp_path / "a.yaml"),
        str(tmp_path / "b.yaml"),
    ]


def test_no_shipped_generated_kitchen_is_a_benchmark_or_classic_kitchen() -> None:
    from overcooked_pz.analysis import benchmark_layout_names
    from overcooked_pz.layout.files import CLASSIC_LAYOUTS

    every = [*benchmark_layout_names(), *CLASSIC_LAYOUTS]
    assert len(learning_layouts([str(ROOT / "configs" / "generated_kitchens")], every, "build")) == 90


def test_a_folder_without_layout_files_is_one_line(tmp_path: Path) -> None:
    with pytest.raises(UserError, match=r"^build\.layouts: folder '.*' holds no layout files \(\*\.yaml\)$"):
        learning_layouts([str(tmp_path)], PAPER_HELD_OUT, "build")


def test_an_unknown_learning_layout_is_one_line() -> None:
    with pytest.raises(
        UserError,
        match=r"build\.layouts: unknown layout 'no_such_kitchen' \(a shipped name, a layout file or a folder of them\)",
    ):
        learning_layouts(["no_such_kitchen"], PAPER_HELD_OUT, "build")


def test_train_chooser_refuses_an_explore_share_above_one(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from overcooked_pz.cli import main

    code = main(["train-chooser", "--out", str(tmp_path / "c"), "--explore", "2"])
    assert (code, capsys.readouterr().err.strip()) == (
        2,
        "overcooked-pz train-chooser: error: train-chooser: explore: at most 1, got 2.0",
    )
