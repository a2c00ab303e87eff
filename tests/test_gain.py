"""The adaptation-gain section: fluency rule, best trivial team in hindsight, paired gain, module activity."""

from __future__ import annotations

from typing import Any

import pytest

from overcooked_pz.errors import UserError
from overcooked_pz.harness.config import parse_config
from overcooked_pz.harness.gain import (
    FluencyRule,
    GainSettings,
    activity,
    best_trivial,
    episode_scores,
    gain_section,
    paired,
    rule_scores,
)

FLUENCY = {"low": 0.3, "high": 0.6}
POLICIES = {"GA+GA": ["greedy", "greedy"], "park+GA": ["park", "greedy"], "M+GA": ["monta", "greedy"], "S+GA": ["monta", "greedy"]}


def _record(team: str, layout: str, seed: int, score: float, **extra: Any) -> dict[str, Any]:
    params = extra.pop("params", {})
    partners = [{"name": POLICIES[team][0], "params": params}, {"name": POLICIES[team][1], "params": {}}]
    return {"team": team, "clock": "paused", "layout": layout, "seed": seed, "score": score,
            "fluency": FLUENCY[layout], "partners": partners, **extra}


def _records() -> list[dict[str, Any]]:
    table = {  # team -> layout -> scores of seeds 0 and 1
        "GA+GA": {"low": (40, 60), "high": (200, 220)},
        "park+GA": {"low": (100, 120), "high": (60, 80)},
        "M+GA": {"low": (130, 110), "high": (240, 200)},
        "S+GA": {"low": (100, 100), "high": (200, 200)},
    }
    return [_record(t, lay, s, v) for t, by in table.items() for lay, xs in by.items() for s, v in enumerate(xs)]


def test_fluency_rule_parks_below_the_threshold_and_works_above() -> None:
    rule = rule_scores(episode_scores(_records()), FluencyRule(), "paused", FLUENCY)
    assert rule == {("low", 0): 100, ("low", 1): 120, ("high", 0): 200, ("high", 1): 220}


def test_best_trivial_team_is_picked_per_kitchen_by_its_mean() -> None:
    _, picked = best_trivial(episode_scores(_records()), ["GA+GA", "park+GA"], "paused")
    assert picked == {"low": "park+GA", "high": "GA+GA"}


def test_adaptation_gain_is_the_mean_over_kitchens_of_per_seed_differences() -> None:
    scores = episode_scores(_records())
    gain = paired(scores[("M+GA", "paused")], scores[("S+GA", "paused")])
    assert (gain.difference, gain.kitchens, gain.episodes) == (pytest.approx((20 + 20) / 2), 2, 4)


def test_paired_interval_spans_the_per_kitchen_differences() -> None:
    scores = episode_scores(_records())
    gain = paired(scores[("M+GA", "paused")], scores[("GA+GA", "paused")])
    assert gain.interval == (pytest.approx(10.0), pytest.approx(70.0))  # kitchens: low +70, high +10


def test_a_never_monitor_makes_no_calls_though_its_latency_counts_some() -> None:
    rec = _record("M+GA", "low", 0, 1, params={"monitor": "never"}, latency={"p0.monitor": {"n": 400}}, adaptations=0)
    assert activity([rec]).monitor_calls == 0


def test_activity_counts_episodes_where_adapters_adapted() -> None:
    recs = [
        _record("M+GA", "low", 0, 1, params={"monitor": "oracle"}, latency={"p0.monitor": {"n": 7}}, adaptations=3),
        _record("M+GA", "low", 1, 1, params={"monitor": "oracle"}, latency={"p0.monitor": {"n": 5}}, adaptations=0),
    ]
    act = activity(recs)
    assert (act.monitored, act.monitor_calls, act.adapted, act.adaptations) == (2, 12, 1, 3)


def _rows() -> dict[str, str]:
    text = gain_section(_records(), GainSettings(ablations={"M+GA": "S+GA"}))
    return {line.split("|")[1].strip(): line for line in text.splitlines() if line.startswith("| ")}


def test_section_shows_the_adaptation_gain_beside_the_team() -> None:
    assert "+20.0 [+20.0, +20.0] (2 kitchens, 4 pairs)" in _rows()["M+GA"]


def test_section_shows_no_gain_beside_a_trivial_team() -> None:
    assert _rows()["GA+GA"].endswith("|  |  |  |  |  |  |  |")


def test_section_counts_the_kitchens_below_tied_and_above_the_best_trivial_team() -> None:
    # best trivial: park+GA on low (110), GA+GA on high (210); S+GA scores 100 and 200, M+GA 120 and 220
    assert "| 2 / 0 / 0 |" in _rows()["S+GA"]


def test_a_team_above_the_best_trivial_team_on_every_kitchen_is_counted_above() -> None:
    assert "| 0 / 0 / 2 |" in _rows()["M+GA"]


def test_section_shows_the_fluency_rule_mean_over_kitchens() -> None:
    rule = next(line for name, line in _rows().items() if name.startswith("fluency rule"))
    assert "| 160.0 [110.0, 210.0] (2 x 2) |" in rule


def test_config_refuses_an_ablation_that_is_not_a_team(tmp_path: Any) -> None:
    data = {
        "teams": [{"name": "GA+GA", "partners": ["greedy", "greedy"]}, {"name": "park+GA", "partners": ["park", "greedy"]}],
        "layouts": ["cramped_room"],
        "report": {"gain": {"ablations": {"GA+GA": "nope"}}},
    }
    with pytest.raises(UserError, match=r"^report\.gain\.ablations\.GA\+GA: 'nope' is not a team of this sweep"):
        parse_config(data)


def _results_file(tmp_path: Any) -> str:
    import json

    path = tmp_path / "results.jsonl"
    path.write_text("".join(json.dumps({**r, "config_hash": "h"}) + "\n" for r in _records()))
    return str(path)


def test_report_cli_refuses_an_ablation_without_its_team(tmp_path: Any, capsys: Any) -> None:
    from overcooked_pz.cli import main

    main(["report", _results_file(tmp_path), "--ablation", "M+GA"])
    assert capsys.readouterr().err.strip() == "overcooked-pz report: error: --ablation: expected TEAM=ABLATION, got 'M+GA'"


def test_report_cli_prints_the_gain_over_the_named_ablation(tmp_path: Any, capsys: Any) -> None:
    from overcooked_pz.cli import main

    main(["report", _results_file(tmp_path), "--gain", "--ablation", "M+GA=S+GA", "--out", str(tmp_path / "r")])
    row = next(line for line in capsys.readouterr().out.splitlines() if line.startswith("| M+GA | paused | 170.0"))
    assert "| S+GA | +20.0 [+20.0, +20.0] (2 kitchens, 4 pairs) |" in row


def _proxy_records() -> list[dict[str, Any]]:
    """The greedy teams above plus teams beside a human proxy, where parking always wins."""
    def beside_proxy(team: str, robot: str, layout: str, seed: int, score: float) -> dict[str, Any]:
        partners = [{"name": robot, "params": {}}, {"name": "human_proxy", "params": {}}]
        return {"team": team, "clock": "paused", "layout": layout, "seed": seed, "score": score,
                "fluency": FLUENCY[layout], "partners": partners}
    table = {"GA+HP": ("greedy", 10), "park+HP": ("park", 30), "M+HP": ("monta", 20)}
    extra = [beside_proxy(t, robot, lay, s, v) for t, (robot, v) in table.items() for lay in FLUENCY for s in (0, 1)]
    return _records() + extra


def test_best_trivial_beside_a_proxy_is_picked_among_teams_beside_that_proxy() -> None:
    section = gain_section(_proxy_records())
    row = next(line for line in section.splitlines() if line.startswith("| M+HP"))
    assert row.split("|")[5].strip() == "-10.0 [-10.0, -10.0]"


def test_the_hindsight_row_is_given_once_per_partner() -> None:
    section = gain_section(_proxy_records())
    labels = [line.split("|")[1].strip() for line in section.splitlines() if "best trivial team per kitchen" in line]
    assert labels == ["best trivial team per kitchen (hindsight): GA+GA, park+GA", "best trivial team per kitchen (hindsight): GA+HP, park+HP"]


def _population_config() -> dict[str, Any]:
    return {
        "teams": [{"name": "GA+SW", "partners": ["greedy", {"population": "switching"}]},
                  {"name": "park+SW", "partners": ["park", {"population": "switching"}]}],
        "layouts": ["cramped_room"],
        "report": {"gain": {"fluency_rule": {"below": "park+SW", "otherwise": "GA+SW"}}},
    }


def test_config_accepts_a_population_base_team_in_the_gain_settings() -> None:
    assert parse_config(_population_config()).gain.rule.below == "park+SW"


def test_config_still_refuses_a_base_team_no_population_expands() -> None:
    data = _population_config()
    data["report"]["gain"]["fluency_rule"]["below"] = "stay+SW"
    with pytest.raises(UserError, match=r"^report\.gain\.fluency_rule\.below: 'stay\+SW' is not a team of this sweep"):
        parse_config(data)


def test_sweep_gain_section_pools_the_members_under_their_base_team() -> None:
    from overcooked_pz.cli.sweep import sweep_sections
    from overcooked_pz.harness.population import POPULATIONS

    config = parse_config(_population_config())
    members = list(POPULATIONS["switching"])
    records = [{"team": f"{team}@switching.{m}", "clock": "paused", "layout": "cramped_room", "seed": 0,
                "score": 20.0 * i + (100 if team == "GA+SW" else 0), "fluency": 0.8,
                "partners": [{"name": team.split("+")[0].replace("GA", "greedy"), "params": {}}, {"name": "humanlike", "params": {}}]}
               for team in ("GA+SW", "park+SW") for i, m in enumerate(members)]
    section = sweep_sections(config, records)[-1]
    row = next(line for line in section.splitlines() if line.startswith("| fluency rule"))
    assert f"| {100 + 20.0 * sum(range(len(members))) / len(members):.1f} [" in row
