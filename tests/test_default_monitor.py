"""MonTA's default monitor (kind ``combined``), the rule that picks it, the trivial monitors and the
module tables on kitchens generated at evaluation time (twin-guarded)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from monta.config import DEFAULT_MONITOR, MonTAConfig
from monta.features.situation import feature_matrix
from monta.monitors import make_monitor
from monta.monitors.classifier import fit_softmax
from monta.monitors.combined import DEFINING_GROUPS, SHIPPED, CombinedMonitor, save_model
from monta.training.monitor_select import choose
from overcooked_pz.adaptation.evaluate.config import load_eval_config, with_kitchen_seeds
from overcooked_pz.adaptation.frame import load_frames
from overcooked_pz.adaptation.interfaces import ConstantMonitor, RandomMonitor, make_module
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.views import path_meeting
from overcooked_pz.errors import UserError
from overcooked_pz.generator import generate_layouts, layout_yaml
from overcooked_pz.harness.heldout import HeldOutError, Provenance, learned_layouts, write_provenance

ROOT = Path(__file__).resolve().parents[1]
CURATED = (ROOT / "scenarios" / "path_adaptation", ROOT / "scenarios" / "subtask_adaptation")
GROUP = {"seed": 31001, "count": 1, "fluency": "0:0.5", "size": [9, 7], "prefix": "fresh_t"}
GROUPS = ("paths", "distances", "goals", "meeting")


def _situations():
    return [f.situation for folder in CURATED for f in load_frames(folder)]


def _truth(situations):
    return [oracle.assess(s) or "none" for s in situations]


def _saved(folder: Path, groups=GROUPS):
    situations = _situations()
    x = feature_matrix(situations, groups)
    model = fit_softmax(x, _truth(situations), steps=50)
    save_model(folder, model, groups, embedding=False)
    return model


def test_a_saved_combined_monitor_answers_as_the_one_it_was_saved_from(tmp_path: Path) -> None:
    built = CombinedMonitor(model=_saved(tmp_path / "m"), groups=GROUPS)
    loaded = CombinedMonitor(path=str(tmp_path / "m"))
    assert [loaded.assess(s).kind for s in _situations()] == [built.assess(s).kind for s in _situations()]


def test_a_combined_monitor_reading_the_oracles_own_flags_is_refused(tmp_path: Path) -> None:
    _saved(tmp_path / "m", groups=("paths", "conflict"))
    with pytest.raises(UserError, match=r"reads \['conflict'\], the flags the oracle's answer is defined by"):
        CombinedMonitor(path=str(tmp_path / "m"))


def test_a_file_of_another_format_is_refused_naming_the_field(tmp_path: Path) -> None:
    (tmp_path / "m").mkdir()
    (tmp_path / "m" / "monitor.json").write_text(json.dumps({"format": "something else"}))
    with pytest.raises(UserError, match=r"monitor\.json field format: expected 'monta\.combined_monitor'"):
        CombinedMonitor(path=str(tmp_path / "m"))


def test_an_empty_monta_runs_the_shipped_combined_monitor() -> None:
    assert MonTAConfig.from_params({}).monitor == {"kind": "combined", "path": str(SHIPPED)}


def test_the_shipped_default_reads_neither_defining_flag() -> None:
    monitor = make_monitor(dict(DEFAULT_MONITOR))
    assert set(monitor.groups) & set(DEFINING_GROUPS) == set()


def test_the_shipped_defaults_provenance_names_kitchen_files_that_exist() -> None:
    [(_, learned)] = learned_layouts({"monitor": dict(DEFAULT_MONITOR)}, "monta")
    assert [Path(p).is_file() for p in learned] == [True] * len(learned)


def test_the_shipped_default_learned_from_training_and_validation_kitchens_only() -> None:
    provenance = json.loads((SHIPPED / "provenance.json").read_text())
    assert sorted(provenance["layouts"]) == ["train", "val"]


def test_provenance_kitchen_files_resolve_beside_the_provenance_file(tmp_path: Path) -> None:
    folder = tmp_path / "m"
    (folder / "kitchens").mkdir(parents=True)
    layout = generate_layouts(1, seed=5, fluency=(0, 0.5))[0]
    (folder / "kitchens" / "k.yaml").write_text(layout_yaml(layout))
    write_provenance(folder, Provenance({"train": ("kitchens/k.yaml",)}))
    assert learned_layouts({"monitor": {"kind": "combined", "path": str(folder)}}, "m") == [
        ("m.monitor.path", (str(folder / "kitchens" / "k.yaml"),))
    ]


# ------------------------------------------------------------------ the rule


ROWS = [
    {"name": "slow-best", "ships": True, "SR": 0.95, "hz_median": 3.0},
    {"name": "fast", "ships": True, "SR": 0.85, "hz_median": 5000.0},
    {"name": "faster-tie", "ships": True, "SR": 0.8505, "hz_median": 9000.0},
    {"name": "paper", "ships": False, "SR": 0.99, "hz_median": 100.0},
]


def test_the_rule_skips_monitors_below_20_hz_and_breaks_ties_by_speed() -> None:
    assert choose(ROWS)["name"] == "faster-tie"


def test_the_rule_never_ships_a_reference_row() -> None:
    assert choose([ROWS[3], ROWS[1]])["name"] == "fast"


def test_the_rule_refuses_when_no_candidate_is_fast_enough() -> None:
    with pytest.raises(UserError, match=r"no candidate reaches 20 Hz median"):
        choose(ROWS[:1])


# ------------------------------------------------------------------ trivial monitors


def test_an_always_monitor_gives_its_answer_every_time() -> None:
    assert {ConstantMonitor("path").assess(s).kind for s in _situations()} == {"path"}


def test_an_always_monitor_with_an_unknown_answer_is_refused() -> None:
    with pytest.raises(UserError, match=r"monitor\.answer: expected one of none, subtask, path, got 'both'"):
        make_module("monitor", {"kind": "always", "answer": "both"})


def test_a_random_monitor_answers_the_same_moment_the_same_way() -> None:
    situations = _situations()
    first = [RandomMonitor(3).assess(s).kind for s in situations]
    assert [RandomMonitor(3).assess(s).kind for s in situations] == first


def test_a_random_monitor_gives_every_answer_over_a_set() -> None:
    kinds = {RandomMonitor(0).assess(s).kind for s in _situations()}
    assert kinds == {None, "subtask", "path"}


# ------------------------------------------------------------------ kitchens generated at evaluation time


@pytest.fixture
def tmp_path(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The tests' folder, made the working directory: the generator seeds its label probes by the
    kitchen's file name, so ``out`` is given relative (as the shipped configs give it) and the frames
    do not depend on where pytest puts its folders."""
    monkeypatch.chdir(tmp_path)
    return tmp_path


def _config(tmp_path: Path, models: list, group: dict = GROUP, n: int = 7) -> Path:
    path = tmp_path / "c.yaml"
    data = {"out": "out", "sets": [{"name": "fresh", "generate": {"n": n, "seed": 1, "kitchens": [group]}}]}
    path.write_text(yaml.safe_dump({**data, "models": models}))
    return path


def test_frames_of_kitchens_generated_now_are_all_held_out(tmp_path: Path) -> None:
    config = load_eval_config(_config(tmp_path, [{"name": "o", "monitor": {"kind": "oracle"}}]))
    assert {f.layout_name for f in config.sets[0].frames} <= set(config.held_out_layouts)


def test_kitchens_generated_now_are_the_generators_and_written_to_out(tmp_path: Path) -> None:
    load_eval_config(_config(tmp_path, [{"name": "o", "monitor": {"kind": "oracle"}}]))
    [expected] = generate_layouts(1, size=(9, 7), fluency=(0, 0.5), seed=31001, name_prefix="fresh_t")
    assert (tmp_path / "out" / "kitchens" / "fresh_t_001.yaml").read_text() == layout_yaml(expected)


def test_a_kitchen_a_model_learned_from_is_refused_as_not_fresh(tmp_path: Path) -> None:
    folder = tmp_path / "learned"
    (folder / "kitchens").mkdir(parents=True)
    [twin] = generate_layouts(1, size=(9, 7), fluency=(0, 0.5), seed=31001, name_prefix="fresh_t")
    (folder / "kitchens" / "k.yaml").write_text(layout_yaml(twin))
    write_provenance(folder, Provenance({"train": ("kitchens/k.yaml",)}))
    models = [{"name": "mine", "monitor": {"kind": "combined", "path": str(folder)}}]
    with pytest.raises(HeldOutError, match=r"fresh_t_001 \(seed 31001\) is the kitchen .*k\.yaml that .*model 'mine'"):
        load_eval_config(_config(tmp_path, models))


def test_kitchen_seeds_replace_each_groups_seed_in_order() -> None:
    data = {"sets": [{"generate": {"kitchens": [GROUP, {**GROUP, "prefix": "b"}]}}]}
    got = with_kitchen_seeds(data, [7, 8], "--kitchen-seeds")
    assert [g["seed"] for g in got["sets"][0]["generate"]["kitchens"]] == [7, 8]


def test_kitchen_seeds_must_match_the_groups_one_to_one() -> None:
    with pytest.raises(UserError, match=r"--kitchen-seeds: expected 1 seed\(s\), one per kitchen group, got 2"):
        with_kitchen_seeds({"sets": [{"generate": {"kitchens": [GROUP]}}]}, [7, 8], "--kitchen-seeds")


def test_a_set_may_not_name_both_shipped_layouts_and_kitchens(tmp_path: Path) -> None:
    path = _config(tmp_path, [{"name": "o", "monitor": {"kind": "oracle"}}])
    data = yaml.safe_load(path.read_text())
    data["sets"][0]["generate"]["layouts"] = ["monta_18"]
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(UserError, match=r"give 'layouts' \(shipped kitchens\) or 'kitchens' \(generated now\), not both"):
        load_eval_config(path)


def test_the_shipped_fresh_config_names_the_shipped_default_monitor() -> None:
    data = yaml.safe_load((ROOT / "configs" / "modules_fresh.yaml").read_text())
    paths = [m["monitor"].get("path") for m in data["models"] if m.get("monitor", {}).get("kind") == "combined"]
    assert [Path(ROOT / p).resolve() for p in paths] == [SHIPPED]


def test_paths_walking_one_corridor_in_opposite_directions_meet_head_on() -> None:
    meet = path_meeting([(1, 1), (2, 1), (3, 1)], [(4, 1), (3, 1), (2, 1)])
    assert (meet.head_on, meet.shared, meet.first_r, meet.first_h) == (True, 2, 1, 1)


def test_paths_walking_one_corridor_the_same_way_do_not_meet_head_on() -> None:
    assert path_meeting([(1, 1), (2, 1)], [(2, 1), (3, 1)]).head_on is False
