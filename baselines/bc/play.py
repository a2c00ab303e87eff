"""Behaviour-cloned pairs played out: 400-tick scores of bc+human_proxy and human_proxy pairs
beside the people's own first 400 ticks, from the recorded start and under the 2019 rules.

    python -m baselines.bc.play [--seeds 10] [--layouts ...]

prints one table (scores with 95% bootstrap intervals, n episodes or games) and the held-out fit
of every shipped model (mean log-likelihood and accuracy over the other split's games, beside
"always stay": the training actions' frequencies).
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence

from baselines.bc.model import read_meta
from baselines.bc.policy import CHECKPOINTS, BCPolicy, HumanProxyPolicy
from overcooked_pz.harness.intervals import bootstrap_interval
from overcooked_pz.human_data import LAYOUTS, load_games
from overcooked_pz.layout import load_layout
from overcooked_pz.policy import Policy
from overcooked_pz.rules import step
from overcooked_pz.state import OvercookedState
from overcooked_pz.tables import markdown_table

HORIZON = 400


def play(
    layout_name: str, policies: Sequence[Policy], start: OvercookedState, seed: int, horizon: int = HORIZON
) -> float:
    """The team's sparse score over ``horizon`` ticks from ``start`` (old dynamics)."""
    layout = load_layout(layout_name)
    for i, policy in enumerate(policies):
        policy.reset(layout, i, seed * 1000 + i)
    state = OvercookedState(start.players, start.objects, 0, start.all_orders, start.bonus_orders)
    total = 0.0
    for _ in range(horizon):
        joint = [p.act(state, None) for p in policies]
        state, info = step(layout, state, joint, old_dynamics=True)
        total += info.sparse
    return total


def _cell(values: Sequence[float]) -> str:
    lo, hi = bootstrap_interval(list(values))
    return f"{sum(values) / len(values):.0f} [{lo:.0f}, {hi:.0f}] n={len(values)}"


def score_table(layouts: Sequence[str], seeds: int) -> str:
    """Scores in 400 ticks: people (every game's first 400 ticks), bc+proxy (both seatings, half
    the seeds each) and proxy+proxy."""
    rows = []
    for layout in layouts:
        games = load_games(layout)
        start = games[0].start
        people = [float(g.score_until(HORIZON)) for g in games]
        mixed = [
            play(layout, (BCPolicy(), HumanProxyPolicy()) if s % 2 == 0 else (HumanProxyPolicy(), BCPolicy()), start, s)
            for s in range(seeds)
        ]
        proxies = [play(layout, (HumanProxyPolicy(), HumanProxyPolicy()), start, s) for s in range(seeds)]
        rows.append([layout, _cell(people), _cell(mixed), _cell(proxies)])
    return markdown_table(["layout", "people (first 400 ticks)", "bc + human_proxy", "human_proxy pair"], rows)


def fit_table(layouts: Sequence[str]) -> str:
    rows = []
    for layout in layouts:
        for role in ("bc", "human_proxy"):
            held = read_meta(CHECKPOINTS / layout / role)["held_out"]
            m, s = held["model"], held["always_stay"]
            rows.append(
                [
                    layout,
                    role,
                    f"{held['split']} n={m['games']} ({m['pairs']} pairs)",
                    f"{m['nll']:.3f} [{m['nll_ci'][0]:.3f}, {m['nll_ci'][1]:.3f}]",
                    f"{s['nll']:.3f} [{s['nll_ci'][0]:.3f}, {s['nll_ci'][1]:.3f}]",
                    f"{m['accuracy']:.1%} [{m['accuracy_ci'][0]:.1%}, {m['accuracy_ci'][1]:.1%}]",
                    f"{s['accuracy']:.1%}",
                    f"{m['move_accuracy']:.1%}",
                ]
            )
    header = ["layout", "model", "scored on", "NLL", "NLL always stay", "accuracy", "acc. always stay", "acc. on moves"]
    return markdown_table(header, rows, [False, False, False, True, True, True, True, True])


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10, help="episodes per pairing (default 10)")
    parser.add_argument("--layouts", nargs="*", default=list(LAYOUTS))
    args = parser.parse_args(argv)
    print(fit_table(args.layouts))
    print()
    print(score_table(args.layouts, args.seeds))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
