"""Uncertainty of per-seed scores: seeded bootstrap intervals of a mean and of a ratio of means
(paired), and a permutation test of a difference, so a report can say which differences between
teams are more than seed noise.

All are exact functions of their inputs and a seed (``random.Random(seed)``), so a report
written twice from the same results is the same. The permutation test pairs the two teams' scores
by seed when they share seeds (every sweep team plays the same seeds: the seed fixes the
partner's randomness, so pairing removes that variance) and enumerates all sign flips when there
are few enough pairs (2^n <= :data:`EXACT_LIMIT`), else samples them.
"""

from __future__ import annotations

import itertools
import random
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

RESAMPLES = 10_000
"""Bootstrap resamples (and permutation samples when not exact)."""
EXACT_LIMIT = 1 << 16
"""Up to this many sign patterns, the paired permutation test enumerates them all."""
ALPHA = 0.05


def bootstrap_interval(
    values: Sequence[float], seed: int = 0, level: float = 0.95, resamples: int = RESAMPLES
) -> tuple[float, float]:
    """The percentile bootstrap interval of the mean (a single value: that value twice)."""
    if not values:
        raise ValueError("bootstrap_interval needs at least one value")
    xs = [float(v) for v in values]
    n = len(xs)
    if min(xs) == max(xs):  # one value, or all the same: no spread to resample
        return xs[0], xs[0]
    rng = random.Random(seed)
    return _percentiles(sorted(sum(rng.choices(xs, k=n)) / n for _ in range(resamples)), level)


def _percentiles(stats: Sequence[float], level: float) -> tuple[float, float]:
    """The two tails of sorted bootstrap statistics (the same rule for every interval here)."""
    tail = (1.0 - level) / 2
    last = len(stats) - 1
    return stats[int(tail * last)], stats[int(round((1.0 - tail) * last))]


def ratio_interval(
    numerator: Sequence[float],
    denominator: Sequence[float],
    seed: int = 0,
    level: float = 0.95,
    resamples: int = RESAMPLES,
) -> tuple[float, float] | None:
    """The paired percentile bootstrap interval of ``mean(numerator) / mean(denominator)``: the
    pairs (one seed's scores of two teams, or one layout's means) are resampled together, so the
    variance they share cancels. ``None`` when the denominator's mean is 0 (no ratio to give);
    resamples whose denominator sums to 0 are dropped."""
    if len(numerator) != len(denominator) or not numerator:
        raise ValueError("ratio_interval needs two non-empty sequences of equal length (pairs)")
    pairs = [(float(a), float(b)) for a, b in zip(numerator, denominator)]
    if sum(b for _, b in pairs) == 0:
        return None
    if len(set(pairs)) == 1:  # one pair, or all the same: no spread to resample
        return pairs[0][0] / pairs[0][1], pairs[0][0] / pairs[0][1]
    rng = random.Random(seed)
    ratios = []
    for _ in range(resamples):
        sample = rng.choices(pairs, k=len(pairs))
        bottom = sum(b for _, b in sample)
        if bottom != 0:
            ratios.append(sum(a for a, _ in sample) / bottom)
    return _percentiles(sorted(ratios), level)


def _paired_p(diffs: Sequence[float], seed: int, resamples: int) -> float:
    observed = abs(sum(diffs))
    n = len(diffs)
    if 2**n <= EXACT_LIMIT:
        patterns = itertools.product((1, -1), repeat=n)
        total = 2**n
    else:
        rng = random.Random(seed)
        patterns = ([rng.choice((1, -1)) for _ in range(n)] for _ in range(resamples))  # type: ignore[assignment]
        total = resamples
    hits = sum(1 for signs in patterns if abs(sum(s * d for s, d in zip(signs, diffs))) >= observed - 1e-9)
    return hits / total


def _unpaired_p(a: Sequence[float], b: Sequence[float], seed: int, resamples: int) -> float:
    pooled = [*a, *b]
    observed = abs(sum(a) / len(a) - sum(b) / len(b))
    rng = random.Random(seed)
    hits = 0
    for _ in range(resamples):
        rng.shuffle(pooled)
        x, y = pooled[: len(a)], pooled[len(a) :]
        hits += abs(sum(x) / len(x) - sum(y) / len(y)) >= observed - 1e-9
    return (hits + 1) / (resamples + 1)


@dataclass(frozen=True)
class Comparison:
    """A team's scores against a baseline's on the same layout and clock."""

    difference: float
    """Mean of the team minus mean of the baseline."""
    p_value: float
    paired: bool
    n: int

    @property
    def significant(self) -> bool:
        return self.p_value < ALPHA

    @property
    def mark(self) -> str:
        """``▲`` significantly above the baseline, ``▼`` below, nothing otherwise."""
        if not self.significant or self.difference == 0:
            return ""
        return "▲" if self.difference > 0 else "▼"


def compare(
    team: Mapping[int, float], baseline: Mapping[int, float], seed: int = 0, resamples: int = RESAMPLES
) -> Comparison:
    """Two-sided permutation test of the difference in mean score; scores keyed by seed, paired
    on the seeds both played when those are all of both teams' seeds."""
    if not team or not baseline:
        raise ValueError("compare needs scores for both teams")
    a, b = list(team.values()), list(baseline.values())
    difference = sum(a) / len(a) - sum(b) / len(b)
    if set(team) == set(baseline):
        diffs = [team[s] - baseline[s] for s in sorted(team)]
        p = 1.0 if all(d == 0 for d in diffs) else _paired_p(diffs, seed, resamples)
        return Comparison(difference, p, True, len(diffs))
    return Comparison(difference, _unpaired_p(a, b, seed, resamples), False, min(len(a), len(b)))


__all__ = ["ALPHA", "Comparison", "bootstrap_interval", "compare", "ratio_interval"]
