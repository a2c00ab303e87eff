"""The path adapter trained to generalise: the kitchen-relative prompt v4 (answers as moves that
round-trip to the oracle's cells), the oracle's equally good answers as targets, and the generated
training kitchens (twins refused, shipped with the adapter so evaluation refuses them too)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import LIVE_ROW, live_row_state, load_script

from monta.prompts.free_text import free_prompt, path_answers
from monta.prompts.relative_path import cell_of, local_map, nearest_wait, offset_text, parse_offset
from monta.training.adapter_data import sample_answers, template_for
from monta.training.config import TrainConfigError, config_from_dict
from monta.training.dataset import equal_options, make_example
from overcooked_pz.adaptation.frame import Frame, Situation, load_frames
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.planning import distances
from overcooked_pz.tasks import Subtask
from overcooked_pz.tasks.subtasks import PICKUP_DISH, PICKUP_ONION

ROOT = Path(__file__).resolve().parents[1]
V4 = "free_path_adapter_v4"
GROUP = {"seed": 71001, "count": 2, "fluency": "0:0.5", "size": [6, 6], "prefix": "t_train"}
VAL_GROUP = {"seed": 72001, "count": 1, "fluency": "0:0.5", "size": [6, 6], "prefix": "t_val"}


def _path_frames() -> list[tuple[Frame, oracle.Label]]:
    out = []
    for f in load_frames(ROOT / "scenarios" / "path_adaptation"):
        label = oracle.label(f.situation, with_cbs=False)
        if label.conflict == "path" and label.plan is not None:
            out.append((f, label))
    return out


@pytest.mark.parametrize("offset", [(0, 0), (2, 0), (-1, 0), (0, 3), (0, -1), (-2, 1), (1, -4)])
def test_an_offset_written_as_words_reads_back(offset: tuple[int, int]) -> None:
    assert parse_offset(offset_text(offset)) == offset


@pytest.mark.parametrize("text", ["", "left", "0 left", "1 up 1 left", "2 left 1 left", "stay 1 up", "1 north"])
def test_a_phrase_offset_text_never_writes_is_no_offset(text: str) -> None:
    assert parse_offset(text) is None


def test_v4_answers_round_trip_to_the_cells_of_every_other_version() -> None:
    for frame, _ in _path_frames()[:6]:
        s = frame.situation
        for answer in free_prompt("path_adapter", s, V4).choices:
            who, move = answer.text.strip().split(" ", 1)
            agent = s.robot if who == "you" else s.human
            offset = parse_offset(move)
            assert offset is not None
            assert cell_of(s.state.players[agent].position, offset) == answer.value.temp_cell


def test_v4_answers_are_the_v1_answers_in_the_same_order() -> None:
    s = _path_frames()[0][0].situation
    assert [a.value for a in free_prompt("path_adapter", s, V4).choices] == [a.value for a in path_answers(s)]


def test_v4_training_target_is_the_oracle_plan_written_as_a_move() -> None:
    frame, label = _path_frames()[0]
    s = frame.situation
    ex = make_example("path_adapter", frame, template_for("path_adapter", "free_text", V4))
    assert ex is not None
    agent = s.robot if label.plan.adapting == "robot" else s.human
    x, y = s.state.players[agent].position
    cell = label.plan.temp_cell
    who = "you" if label.plan.adapting == "robot" else "human"
    assert ex.prompted.options[ex.target] == f" {who} {offset_text((cell[0] - x, cell[1] - y))}"


def test_v4_prompt_names_no_absolute_cell() -> None:
    frame, _ = _path_frames()[0]
    s = frame.situation
    prompted = free_prompt("path_adapter", s, V4)
    x, y = s.state.players[s.robot].position
    assert f"{x},{y}" not in prompted.prompt


def test_v4_prefix_is_the_same_in_every_kitchen() -> None:
    frames = _path_frames()
    other = next(f for f, _ in frames if f.layout_name != frames[0][0].layout_name)
    assert (
        free_prompt("path_adapter", frames[0][0].situation, V4).prefix
        == free_prompt("path_adapter", other.situation, V4).prefix
    )


def test_local_map_centres_the_agent_and_marks_the_partner() -> None:
    frame, _ = _path_frames()[0]
    s = frame.situation
    me, them = s.state.players[s.robot].position, s.state.players[s.human].position
    rows = local_map(s, s.robot, 3)
    assert rows[2][2] == "@"
    dx, dy = them[0] - me[0], them[1] - me[1]
    if max(abs(dx), abs(dy)) <= 2:
        assert rows[2 + dy][2 + dx] == "H"


def test_equal_options_are_the_oracle_side_at_the_oracle_cost() -> None:
    checked = 0
    for frame, label in _path_frames():
        s = frame.situation
        ex = make_example("path_adapter", frame, template_for("path_adapter", "free_text", V4))
        if ex is None:
            continue
        for k in equal_options(s, ex.prompted, ex.target):
            value = ex.prompted.choices[k].value
            agent = s.robot if value.adapting == "robot" else s.human
            plan = next(o for o in oracle.path_options(s, agent) if o.temp_cell == value.temp_cell)
            assert plan.cost == label.plan.cost
            checked += 1
    assert checked > 0


def test_sampled_answers_keep_every_equally_good_answer() -> None:
    for frame, _ in _path_frames():
        ex = make_example("path_adapter", frame, template_for("path_adapter", "free_text", V4))
        if ex is None:
            continue
        equal = equal_options(frame.situation, ex.prompted, ex.target)
        if equal:
            break
    full = type(ex)(ex.frame, ex.prompted, ex.target, equal)
    small = sample_answers(full, len(equal) + 3, seed=0)
    kept = {small.prompted.choices[k].value for k in small.equivalent}
    assert kept == {ex.prompted.choices[k].value for k in equal}


@pytest.mark.slow
def test_option_loss_with_equal_targets_rewards_the_set() -> None:
    torch = pytest.importorskip("torch")
    from monta.training.lora import Encoded, option_loss

    scores = torch.log(torch.tensor([[0.1, 0.3, 0.6]]))
    one = Encoded((1,), ((1,), (2,), (3,)), 1)
    both = Encoded((1,), ((1,), (2,), (3,)), 1, (2,))
    single, hit_single = option_loss(scores, [one])
    pooled, hit_pooled = option_loss(scores, [both])
    assert float(single) == pytest.approx(-torch.log(torch.tensor(0.3)).item(), rel=1e-5)
    assert float(pooled) == pytest.approx(-torch.log(torch.tensor(0.9)).item(), rel=1e-5)
    assert (hit_single, hit_pooled) == (0.0, 1.0)


def test_equal_targets_changes_the_fingerprint_but_its_default_does_not() -> None:
    base = {"out": "x", "data": {"frames": "f"}}
    plain = config_from_dict(base).fingerprint()
    assert config_from_dict({**base, "train": {"equal_targets": False}}).fingerprint() == plain
    assert config_from_dict({**base, "train": {"equal_targets": True}}).fingerprint() != plain


# ------------------------------------------------------------------ generated training kitchens


def test_training_kitchens_are_drawn_per_split(tmp_path: Path) -> None:
    from monta.training.kitchens import draw_training_kitchens

    drawn = draw_training_kitchens({"train": [GROUP], "val": [VAL_GROUP]}, tmp_path)
    assert [len(drawn["train"]), len(drawn["val"])] == [2, 1]


def test_a_training_kitchen_twin_of_a_forbidden_one_is_refused(tmp_path: Path) -> None:
    from monta.training.kitchens import draw_training_kitchens
    from overcooked_pz.harness.heldout import kitchen_key
    from overcooked_pz.layout import load_layout

    first = draw_training_kitchens({"train": [GROUP], "val": [VAL_GROUP]}, tmp_path / "a")["train"][0]
    forbidden = {kitchen_key(load_layout(first).terrain): "the evaluation kitchen E"}
    with pytest.raises(TrainConfigError, match="is the evaluation kitchen E .up to mirroring., so it is not fresh"):
        draw_training_kitchens({"train": [GROUP], "val": [VAL_GROUP]}, tmp_path / "b", forbidden)


def test_a_val_kitchen_twin_of_a_training_kitchen_is_refused(tmp_path: Path) -> None:
    from monta.training.kitchens import draw_training_kitchens

    twin = {**GROUP, "prefix": "t_again"}
    with pytest.raises(TrainConfigError, match="is the same kitchen as t_train_"):
        draw_training_kitchens({"train": [GROUP], "val": [twin]}, tmp_path)


def test_kitchens_config_needs_train_and_val(tmp_path: Path) -> None:
    from monta.training.kitchens import draw_training_kitchens

    with pytest.raises(TrainConfigError, match=r"data.generate.kitchens: expected \{train: \[groups\], val"):
        draw_training_kitchens({"train": [GROUP]}, tmp_path)


def test_shipped_kitchens_make_evaluation_refuse_the_same_seed(tmp_path: Path) -> None:
    """An adapter's provenance names its shipped kitchen files; drawing an evaluation kitchen from
    the training seed is then refused by the fresh-kitchen guard."""
    from monta.training.kitchens import draw_training_kitchens, kitchen_files, ship_kitchens
    from overcooked_pz.harness.fresh import draw_kitchens, forbidden_kitchens
    from overcooked_pz.harness.heldout import HeldOutError, write_provenance

    drawn = draw_training_kitchens({"train": [GROUP], "val": [VAL_GROUP]}, tmp_path / "data" / "kitchens")
    files = kitchen_files(tmp_path / "data" / "kitchens")
    names = {split: [Path(p).stem for p in paths] for split, paths in drawn.items()}
    adapter = tmp_path / "adapter"
    write_provenance(adapter, ship_kitchens(adapter, names, files))
    forbidden = forbidden_kitchens([("models[0]", "", {"adapter": str(adapter)})])
    with pytest.raises(HeldOutError, match="that models\\[0\\].adapter learned from"):
        draw_kitchens([{**GROUP, "prefix": "fresh"}], tmp_path / "eval", forbidden, "layouts.generate")


@pytest.mark.parametrize("name", ["adapter_lora_path_free_kitchens_cpu", "adapter_lora_path_free_kitchens_gpu"])
def test_kitchens_configs_train_v4_on_generated_kitchens_only(name: str) -> None:
    from monta.training.config import load_config

    config = load_config(ROOT / "configs" / f"{name}.yaml")
    assert (config.prompt, config.train.equal_targets, config.data.heldout) == (
        V4,
        True,
        "configs/modules_smollm2.yaml",
    )
    assert "layouts" not in config.data.generate


@pytest.mark.slow
def test_v4_adapter_trains_with_equal_targets_and_answers_a_move(
    tmp_path: Path, frames_dir: Path, tiny_model: Path
) -> None:
    """The static v4 prefix is scored once per step while each example keeps its own answers."""
    from dataclasses import replace

    from conftest import tiny_train_config

    from monta.adapters import LLMPathAdapter
    from monta.training.lora import train

    out = tmp_path / "path"
    config = tiny_train_config(tiny_model, frames_dir, out, test_after=False, max_options=4, equal_targets=True)
    data = {"frames": str(frames_dir), "max_train": 4, "max_val": 1}
    config = replace(config, task="path_adapter", protocol="free_text", prompt=V4, data=replace(config.data, **data))
    meta = train(config).metadata
    assert meta["steps"] == 2
    adapter = LLMPathAdapter(protocol="free_text", mode="score", adapter=str(out), backend={"threads": 1})
    frame = next(f for f in load_frames(frames_dir / "test") if oracle.label(f.situation, with_cbs=False).conflict)
    proposal = adapter.propose(frame.situation)
    assert proposal.raw_text in {a.text.strip() for a in free_prompt("path_adapter", frame.situation, V4).choices}


# ------------------------------------------------------------------ v5: the decisive relations first

V5 = "free_path_adapter_v5"


def _row_clash(robot: tuple[int, int], human: tuple[int, int]) -> Situation:
    """LIVE_ROW: the robot walks west to the onion, the human (with an onion) east to the dish; the
    only waiting cell is the pocket (3, 2) under the row's middle."""
    goals = (Subtask(PICKUP_ONION, (1, 2)), Subtask(PICKUP_DISH, (5, 2)))
    return Situation(LIVE_ROW, live_row_state(robot, human, "onion"), goals, 0)


def _relations(s: Situation) -> list[str]:
    return [line for line in free_prompt("path_adapter", s, V5).prompt.split("\n") if ": carry " in line]


def test_v5_states_the_robots_pocket_and_its_detour_when_only_the_robot_can_give_way() -> None:
    you, _ = _relations(_row_clash((4, 1), (1, 1)))
    assert you == "You: carry nothing, 3 steps to goal; nearest wait: you 1 left 1 down, +2 steps for you."


def test_v5_says_the_human_cannot_give_way_from_its_dead_end() -> None:
    _, human = _relations(_row_clash((4, 1), (1, 1)))
    assert human == "Human: carry an onion, 4 steps to goal; human cannot let the other pass."


def test_v5_states_the_humans_pocket_when_only_the_human_can_give_way() -> None:
    _, human = _relations(_row_clash((5, 1), (2, 1)))
    assert human == "Human: carry an onion, 3 steps to goal; nearest wait: human 1 right 1 down, +2 steps for human."


def test_v5_nearest_wait_is_an_answer_of_the_prompt() -> None:
    prompted = free_prompt("path_adapter", _row_clash((4, 1), (1, 1)), V5)
    assert " you 1 left 1 down" in prompted.options


def test_v5_relations_come_before_the_maps() -> None:
    lines = free_prompt("path_adapter", _row_clash((4, 1), (1, 1)), V5).prompt.split("\n")
    assert lines.index("You map:") > max(k for k, line in enumerate(lines) if line.startswith("Human: carry"))


def test_v5_nearest_wait_is_the_nearest_clear_cell_not_the_oracles_cheapest() -> None:
    """On the scenario frames the oracle sometimes waits farther away (a cheaper team plan): v5 still
    names the nearest, so it never copies the oracle's pick."""
    differs = 0
    for frame, label in _path_frames():
        s = frame.situation
        agent = s.robot if label.plan.adapting == "robot" else s.human
        plan = nearest_wait(s, agent)
        reach = distances(s.layout, s.state.players[agent].position)
        assert reach[plan.temp_cell] <= reach[label.plan.temp_cell]
        differs += plan.temp_cell != label.plan.temp_cell
    assert differs > 0


def test_v5_answers_are_the_v4_answers() -> None:
    s = _path_frames()[0][0].situation
    assert free_prompt("path_adapter", s, V5).options == free_prompt("path_adapter", s, V4).options


def test_v6_is_the_clash_and_the_v5_relations_without_the_maps() -> None:
    s = _row_clash((4, 1), (1, 1))
    v5 = free_prompt("path_adapter", s, V5)
    v6 = free_prompt("path_adapter", s, "free_path_adapter_v6")
    v5_lines = v5.prompt[len(v5.prefix) :].split("\n")
    assert v6.prompt[len(v6.prefix) :].split("\n") == [*v5_lines[: v5_lines.index("You map:")], "Answer:"]


def test_v6_answers_are_the_v5_answers() -> None:
    s = _path_frames()[0][0].situation
    assert free_prompt("path_adapter", s, "free_path_adapter_v6").options == free_prompt("path_adapter", s, V5).options


def test_nearest_wait_reader_sends_the_side_whose_nearest_wait_clears_the_other() -> None:
    reader = load_script("adapter_curve").NearestWaitAdapter()
    proposal = reader.propose(_row_clash((5, 1), (2, 1)))
    assert (proposal.adapting_agent, proposal.temp_cell) == ("human", (3, 2))


def test_nearest_wait_reader_proposes_nothing_when_neither_side_can_wait_clear() -> None:
    proposal = load_script("adapter_curve").NearestWaitAdapter().propose(_row_clash((4, 1), (2, 1)))
    assert proposal.failure == "no side can wait clear"


def test_the_shipped_v5_path_adapter_answers_with_the_v5_prompt() -> None:
    meta = json.loads((ROOT / "monta" / "models" / "path_adapter_v5" / "monta_adapter.json").read_text())
    assert meta["template_id"] == V5


def test_the_shipped_v5_path_adapter_ships_every_kitchen_it_learned_from() -> None:
    folder = ROOT / "monta" / "models" / "path_adapter_v5"
    layouts = json.loads((folder / "provenance.json").read_text())["layouts"]
    learned = [*layouts["train"], *layouts["val"]]
    assert [p for p in learned if not (folder / p).is_file()] == []


def test_the_shipped_v6_path_adapter_answers_with_the_v6_prompt() -> None:
    meta = json.loads((ROOT / "monta" / "models" / "path_adapter_v6" / "monta_adapter.json").read_text())
    assert meta["template_id"] == "free_path_adapter_v6"


def test_the_shipped_v6_path_adapter_ships_every_kitchen_it_learned_from() -> None:
    folder = ROOT / "monta" / "models" / "path_adapter_v6"
    layouts = json.loads((folder / "provenance.json").read_text())["layouts"]
    learned = [*layouts["train"], *layouts["val"]]
    assert [p for p in learned if not (folder / p).is_file()] == []
