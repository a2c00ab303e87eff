"""Behaviour-cloned pairs played out: 400-tick scores of bc+human_proxy and human_proxy pairs
beside the people's own first 400 ticks, from the recorded start and under the 2019 rules.

    python -m baselines.bc.play [--seeds 10] [--layouts ...] [--checkpoints DIR]
                                [--temperature T] [--unstuck-ticks K] [--stay-weight W]

prints one table (scores with 95% bootstrap intervals, n episodes or games) and the held-out fit
of every model (mean log-likelihood and accuracy over the other split's games, beside "always
stay": the training actions' frequencies): the shipped ones, or ``DIR/<layout>/<role>/`` as
written by ``overcooked-pz train-bc --out DIR``.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Sequence
from pathlib import Path

from baselines.bc.model import obs_type_of, read_meta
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


def partners(
    root: str | Path | None = None, **params: object
) -> tuple[Callable[[str], Policy], Callable[[str], Policy]]:
    """``layout -> policy`` makers of ``bc`` and ``human_proxy``: the shipped models, or
    ``root/<layout>/<role>/``; ``params`` (``temperature``, ``unstuck_ticks``, ``sample``) go to both."""

    def maker(cls: type[BCPolicy], role: str) -> Callable[[str], Policy]:
        if root is None:
            return lambda layout: cls(**params)  # type: ignore[arg-type]
        return lambda layout: cls(checkpoint=str(Path(root) / layout / role), **params)  # type: ignore[arg-type]

    return maker(BCPolicy, "bc"), maker(HumanProxyPolicy, "human_proxy")


def score_rows(
    layouts: Sequence[str], seeds: int, root: str | Path | None = None, **params: object
) -> list[tuple[str, list[float], list[float], list[float]]]:
    """Per layout: the people's first-400-tick scores (every game), bc+proxy's (both seatings, half
    the seeds each) and proxy+proxy's."""
    bc, proxy = partners(root, **params)
    rows = []
    for layout in layouts:
        games = load_games(layout)
        start = games[0].start
        people = [float(g.score_until(HORIZON)) for g in games]
        mixed = [
            play(layout, (bc(layout), proxy(layout)) if s % 2 == 0 else (proxy(layout), bc(layout)), start, s)
            for s in range(seeds)
        ]
        proxies = [play(layout, (proxy(layout), proxy(layout)), start, s) for s in range(seeds)]
        rows.append((layout, people, mixed, proxies))
    return rows


def within(values: Sequence[float], people: Sequence[float]) -> bool:
    """Whether the mean of ``values`` lies inside the people's 95% interval."""
    lo, hi = bootstrap_interval(list(people))
    return lo <= sum(values) / len(values) <= hi


def score_table(layouts: Sequence[str], seeds: int, root: str | Path | None = None, **params: object) -> str:
    """Scores in 400 ticks: people (every game's first 400 ticks), bc+proxy and proxy+proxy."""
    rows = []
    for layout, people, mixed, proxies in score_rows(layouts, seeds, root, **params):
        marks = ["" if not within(v, people) else " (within)" for v in (mixed, proxies)]
        rows.append([layout, _cell(people), _cell(mixed) + marks[0], _cell(proxies) + marks[1]])
    header = ["layout", "people (first 400 ticks)", "bc + human_proxy", "human_proxy pair"]
    return markdown_table(header, rows)


def fit_table(layouts: Sequence[str], root: str | Path | None = None) -> str:
    rows = []
    for layout in layouts:
        for role in ("bc", "human_proxy"):
            meta = read_meta(Path(root or CHECKPOINTS) / layout / role)
            held = meta["held_out"]
            m, s = held["model"], held["always_stay"]
            rows.append(
                [
                    layout,
                    role,
                    obs_type_of(meta),
                    f"{held['split']} n={m['games']} ({m['pairs']} pairs)",
                    f"{m['nll']:.3f} [{m['nll_ci'][0]:.3f}, {m['nll_ci'][1]:.3f}]",
                    f"{s['nll']:.3f} [{s['nll_ci'][0]:.3f}, {s['nll_ci'][1]:.3f}]",
                    f"{m['accuracy']:.1%} [{m['accuracy_ci'][0]:.1%}, {m['accuracy_ci'][1]:.1%}]",
                    f"{s['accuracy']:.1%}",
                    f"{m['move_accuracy']:.1%}",
                ]
            )
    header = [
        "layout",
        "model",
        "obs",
        "scored on",
        "NLL",
        "NLL always stay",
        "accuracy",
        "acc. always stay",
        "acc. on moves",
    ]
    return markdown_table(header, rows, [False, False, False, False, True, True, True, True, True])


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10, help="episodes per pairing (default 10)")
    parser.add_argument("--layouts", nargs="*", default=list(LAYOUTS))
    parser.add_argument("--checkpoints", default=None, help="DIR/<layout>/<role>/ models (default: the shipped ones)")
    parser.add_argument("--temperature", type=float, default=None, help="softmax temperature (default: the model's)")
    parser.add_argument("--unstuck-ticks", type=int, default=None, help="unstuck window (default: the model's)")
    parser.add_argument("--stay-weight", type=float, default=None, help="stay's weight, 0 to 1 (default: the model's)")
    args = parser.parse_args(argv)
    given = (
        ("temperature", args.temperature),
        ("unstuck_ticks", args.unstuck_ticks),
        ("stay_weight", args.stay_weight),
    )
    params = {k: v for k, v in given if v is not None}
    print(fit_table(args.layouts, args.checkpoints))
    print()
    print(score_table(args.layouts, args.seeds, args.checkpoints, **params))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
