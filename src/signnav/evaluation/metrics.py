"""Episode records and metrics as pure functions: SPL, success rate, aggregates.

SPL (Anderson et al., "On Evaluation of Embodied Navigation Agents", 2018):
``S * L / max(P, L)`` with L the shortest path length (see
:func:`signnav.planning.bfs.shortest_length`) and P the steps taken.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any, Literal

__all__ = ["Aggregate", "EndReason", "EpisodeRecord", "aggregate", "bootstrap_ci", "mean_std",
           "spl", "wilson_ci"]

#: z of a two-sided 95% interval.
Z95 = 1.959963984540054

EndReason = Literal["reached", "horizon", "unreachable", "exhausted"]


def spl(success: bool, shortest: int | None, steps: int) -> float:
    """Success weighted by path length for one episode."""
    if not success or shortest is None:
        return 0.0
    if max(steps, shortest) == 0:
        return 1.0
    return shortest / max(steps, shortest)


def mean_std(values: Sequence[float]) -> tuple[float, float]:
    """Mean and *population* standard deviation (the paper's "0.90 +- 0.30")."""
    if not values:
        return (math.nan, math.nan)
    m = sum(values) / len(values)
    var = sum((v - m) ** 2 for v in values) / len(values)
    return (m, math.sqrt(var))


def wilson_ci(successes: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a success rate (95% by default), inside [0, 1].

    Unlike the normal approximation it stays in [0, 1] and is not empty at 0/n or n/n
    (Wilson 1927; Brown, Cai and DasGupta 2001 recommend it for small n).
    """
    if n <= 0:
        return (math.nan, math.nan)
    p = successes / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1.0 - p) / n + z * z / (4 * n * n)) / denom
    # At 0/n and n/n the bound is exactly 0 or 1 (not 1 - 1e-16).
    lo = 0.0 if successes <= 0 else max(0.0, centre - half)
    hi = 1.0 if successes >= n else min(1.0, centre + half)
    return (lo, hi)


def bootstrap_ci(values: Sequence[float], *, level: float = 0.95, resamples: int = 4000,
                 seed: int = 0, low: float = 0.0, high: float = 1.0) -> tuple[float, float]:
    """A percentile bootstrap interval of the mean of ``values``, clipped to
    [``low``, ``high``] (SPL is in [0, 1]). Seeded: the same values give the same interval.
    """
    import numpy as np

    x = np.asarray(values, dtype=np.float64)
    if not len(x):
        return (math.nan, math.nan)
    if len(x) == 1 or float(x.min()) == float(x.max()):
        return (float(x[0]), float(x[0]))
    rng = np.random.default_rng(seed)
    means = x[rng.integers(0, len(x), size=(resamples, len(x)))].mean(axis=1)
    lo, hi = np.quantile(means, [(1 - level) / 2, (1 + level) / 2])
    return (float(np.clip(lo, low, high)), float(np.clip(hi, low, high)))


@dataclass(frozen=True, slots=True, kw_only=True)
class EpisodeRecord:
    """Everything measured about one finished episode (one JSON line in results.jsonl)."""

    env: str
    method: str
    episode: int
    seed: int
    start: tuple[int, int]
    goal: str
    success: bool
    steps: int
    shortest: int | None
    spl: float
    reason: EndReason
    path: list[tuple[int, int]] = field(default_factory=list)
    llm: str = ""
    llm_calls: int = 0
    llm_failures: int = 0
    fallback_steps: int = 0
    ms_per_step: float = 0.0
    extra: dict[str, Any] = field(default_factory=dict)
    #: What each question got (a :mod:`signnav.reasoning.tape` tape), for replays.
    answers: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["start"] = list(self.start)
        d["path"] = [list(c) for c in self.path]
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> EpisodeRecord:
        d = dict(d)
        d["start"] = tuple(d["start"])
        d["path"] = [tuple(c) for c in d.get("path", [])]
        return cls(**d)

    @property
    def questions_per_step(self) -> float:
        return self.llm_calls / self.steps if self.steps else 0.0


@dataclass(frozen=True, slots=True)
class Aggregate:
    episodes: int
    spl_mean: float
    spl_std: float
    sr_mean: float
    sr_std: float
    steps_mean: float
    llm_calls_mean: float
    questions_per_step: float
    ms_per_step_mean: float

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def aggregate(records: Iterable[EpisodeRecord]) -> Aggregate:
    """Means (and population stds) over episodes."""
    recs = list(records)
    spl_m, spl_s = mean_std([r.spl for r in recs])
    sr_m, sr_s = mean_std([1.0 if r.success else 0.0 for r in recs])
    steps = sum(r.steps for r in recs)
    return Aggregate(
        episodes=len(recs),
        spl_mean=spl_m,
        spl_std=spl_s,
        sr_mean=sr_m,
        sr_std=sr_s,
        steps_mean=mean_std([float(r.steps) for r in recs])[0],
        llm_calls_mean=mean_std([float(r.llm_calls) for r in recs])[0],
        questions_per_step=(sum(r.llm_calls for r in recs) / steps) if steps else 0.0,
        ms_per_step_mean=mean_std([r.ms_per_step for r in recs])[0],
    )
