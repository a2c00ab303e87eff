"""Wall time of one mode check through a game, its partner rebuilt from the whole game so far
(``check_state: rebuild``, the third stop's) against a copy of a replica fed as the game goes
(``check_state: snapshot``), measured in this one run on the same recorded game.

A recorded game (the greedy robot beside a humanlike partner, 400 ticks) is read as a MonTA-check3
robot reads it: at each look (tick 10, then every 20) the check infers the partner and plays both
modes forward (posterior over ``greedy, paced, slow, fast, stay``, 150 ticks, 2 draws), each way
with its own tracker fed from the start; every check is timed whole (inference, partners, forward
games). A rebuild check's cost grows with the tick (it replays every tick so far for each member
and draw); a snapshot check's should not. Target: late (tick >= 250) / early (tick < 100) mean
time of a snapshot check <= 1.5, and the snapshot's late checks faster than the rebuild's. The
forward games shrink after tick 250 (they stop at tick 400), which hides part of a rebuild's growth,
so the partners' preparation alone is timed too: the ``paced`` member's two draws made ready at each
look, by a rebuild and by a replica's copy.

    python -m benchmarks mode_check [--layout FILE] [--repeats 1] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from monta.mode_check import CheckConfig, check_modes, draw_seed  # noqa: E402
from monta.partner_inference import ForwardPartners, PartnerTracker, replay  # noqa: E402
from overcooked_pz.layout import load_layout  # noqa: E402
from overcooked_pz.plugins import make_policy  # noqa: E402
from overcooked_pz.rollout import rollout  # noqa: E402
from overcooked_pz.rules import initial_state  # noqa: E402

LAYOUT = "monta/models/modes/kitchens/modes_low_004.yaml"
"""A val kitchen of the mode model (development data, never an evaluation kitchen)."""
LIBRARY = ("greedy", "paced", "slow", "fast", "stay")
LOOKS = tuple(range(10, 400, 20))
TARGET_FLAT = 1.5


def _recorded_game(layout_name: str):  # noqa: ANN202 - (layout, states) of the game both measurements replay
    """The kitchen and the states of one recorded game, greedy robot beside the humanlike partner."""
    layout = load_layout(layout_name)
    robot, other = make_policy("greedy"), make_policy("humanlike")
    robot.reset(layout, 0, 0)
    other.reset(layout, 1, 5)
    game = rollout(layout, initial_state(layout), [robot, other], 400, record=True)
    return layout, [*game.states, game.final]


def _checks(layout_name: str, state: str) -> list[tuple[int, float, dict[str, float]]]:
    """(tick, seconds, scores) of each look of one recorded game, checked the ``state`` way."""
    layout, states = _recorded_game(layout_name)
    config = CheckConfig("simulate", 150, 2, 10.0, 40, LIBRARY, "posterior", state)  # type: ignore[arg-type]
    tracker = PartnerTracker(layout, 1, LIBRARY, config.window, seed=0)
    forward = ForwardPartners(layout, 1)
    out = []
    for t in LOOKS:
        began = time.perf_counter()
        verdict = check_modes(layout, states[: t + 1], 0, "work", config, tracker, lambda: make_policy("greedy"), 0,
                              forward=forward)
        out.append((t, time.perf_counter() - began, verdict.scores))
    return out


def _preparation(layout_name: str) -> dict[str, list[float]]:
    """Seconds to make the ``paced`` member's two draws ready at each look, both ways."""
    layout, states = _recorded_game(layout_name)
    forward = ForwardPartners(layout, 1)
    out: dict[str, list[float]] = {"rebuild": [], "snapshot": []}
    for t in LOOKS:
        began = time.perf_counter()
        for k in range(2):
            replay("paced", layout, 1, draw_seed(0, t, k), states[:t])
        out["rebuild"].append(time.perf_counter() - began)
        began = time.perf_counter()
        for k in range(2):
            forward.partner("paced", draw_seed(0, t, k, "snapshot"), states[:t])
        out["snapshot"].append(time.perf_counter() - began)
    return out


def _mean(xs: list[float]) -> float:
    return sum(xs) / len(xs)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layout", default=LAYOUT)
    parser.add_argument("--repeats", type=int, default=1, help="rounds, each timing both ways in turn (best kept)")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args(argv)
    best: dict[str, list[float]] = {}
    for _ in range(args.repeats):
        for state in ("rebuild", "snapshot"):
            seconds = [s for _, s, _ in _checks(args.layout, state)]
            best[state] = seconds if state not in best else [min(a, b) for a, b in zip(best[state], seconds)]
    figures: dict[str, dict[str, float]] = {}
    for state, seconds in best.items():
        early = [s for t, s in zip(LOOKS, seconds) if t < 100]
        late = [s for t, s in zip(LOOKS, seconds) if t >= 250]
        figures[state] = {"early_s": _mean(early), "late_s": _mean(late), "late_over_early": _mean(late) / _mean(early),
                          "mean_s": _mean(seconds), "n": len(seconds)}
        print(f"{state:8s}: {len(seconds)} checks, mean {_mean(seconds) * 1000:.0f} ms; tick < 100: "
              f"{_mean(early) * 1000:.0f} ms (n={len(early)}); tick >= 250: {_mean(late) * 1000:.0f} ms "
              f"(n={len(late)}); late/early {_mean(late) / _mean(early):.2f}")
    for t, a, b in zip(LOOKS, best["rebuild"], best["snapshot"]):
        print(f"  tick {t:3d}: rebuild {a * 1000:6.0f} ms  snapshot {b * 1000:6.0f} ms")
    prepared = _preparation(args.layout)
    for state, seconds in prepared.items():
        early = [s for t, s in zip(LOOKS, seconds) if t < 100]
        late = [s for t, s in zip(LOOKS, seconds) if t >= 250]
        figures[f"{state}_partners"] = {"early_s": _mean(early), "late_s": _mean(late)}
        print(f"partners ready ({state}, paced x 2 draws): tick < 100: {_mean(early) * 1000:.1f} ms; "
              f"tick >= 250: {_mean(late) * 1000:.1f} ms")
    flat = figures["snapshot"]["late_over_early"] <= TARGET_FLAT
    faster = figures["snapshot"]["late_s"] < figures["rebuild"]["late_s"]
    print(f"target snapshot late/early <= {TARGET_FLAT}: {'met' if flat else 'MISSED'}; "
          f"snapshot late checks faster than rebuild's: {'met' if faster else 'MISSED'}")
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=1))
    return 0 if flat and faster else 1


if __name__ == "__main__":
    sys.exit(main())
