"""Episode records and metrics as pure functions: SPL, success rate, aggregates.

SPL (Anderson et al., "On Evaluation of Embodied Navigation Agents", 2018):
``S * L / max(P, L)`` with L the shortest path length (see
:func:`signnav.planning.bfs.shortest_length`) and P the steps taken.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    StrictBool,
    StrictInt,
    StrictStr,
    ValidationError,
    model_validator,
)

from signnav.errors import require

__all__ = ["Aggregate", "EndReason", "EpisodeRecord", "RecordModel", "aggregate",
           "bootstrap_ci", "mean_std", "spl", "wilson_ci"]

#: z of a two-sided 95% interval.
Z95 = 1.959963984540054

EndReason = Literal["reached", "horizon", "unreachable", "exhausted"]


def _is_int(value: object) -> bool:
    return isinstance(value, numbers.Integral) and not isinstance(value, bool)


def spl(success: bool, shortest: int | None, steps: int) -> float:
    """Success weighted by path length for one episode.

    Raises ``TypeError``/``ValueError`` naming the argument for what no episode can have
    (a negative length, a count that is not a whole number).
    """
    if not isinstance(success, bool):
        raise TypeError(f"spl(): success must be a bool, got {type(success).__name__}")
    if shortest is not None and not _is_int(shortest):
        raise TypeError(f"spl(): shortest must be a whole number of steps or None, got "
                        f"{type(shortest).__name__}")
    if not _is_int(steps):
        raise TypeError(f"spl(): steps must be a whole number, got {type(steps).__name__}")
    if shortest is not None and shortest < 0:
        raise ValueError(f"spl(): shortest must be >= 0, got {shortest}")
    if steps < 0:
        raise ValueError(f"spl(): steps must be >= 0, got {steps}")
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
    def from_dict(cls, d: Any) -> EpisodeRecord:
        """A record from its dict (a results line), checked against :class:`RecordModel`.

        Raises ``ValueError`` naming the first field that does not fit.
        """
        try:
            model = RecordModel.model_validate(d)
        except ValidationError as exc:
            raise ValueError(describe_record_error(exc)) from None
        return cls(**{**model.model_dump(), "start": tuple(model.start),
                      "path": [tuple(c) for c in model.path]})

    @property
    def questions_per_step(self) -> float:
        return self.llm_calls / self.steps if self.steps else 0.0


def _number(value: object) -> float:
    """A JSON number (not a string, not a boolean) as a float."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"must be a number, not a {type(value).__name__}")
    return float(value)


Number = Annotated[float, BeforeValidator(_number)]
Count = Annotated[StrictInt, Field(ge=0)]
CellPair = tuple[StrictInt, StrictInt]


class RecordModel(BaseModel):
    """What an :class:`EpisodeRecord` may hold, for reading one from a file.

    The one check of a record every reader uses (``read_results``, so ``bench``,
    ``bench-report``, ``report`` and ``bench-plots``): exact types (a count is a whole
    number, not ``"3"`` or ``3.0``), counts >= 0, an SPL in [0, 1] (0 when the episode
    failed), finite timings.
    """

    # Keys it does not know (a newer signnav's) are left out, not refused.
    model_config = ConfigDict(extra="ignore", frozen=True, allow_inf_nan=False)

    env: Annotated[StrictStr, Field(min_length=1)]
    method: Annotated[StrictStr, Field(min_length=1)]
    episode: Count
    seed: Count
    start: CellPair
    goal: StrictStr
    success: StrictBool
    steps: Count
    shortest: Count | None
    spl: Annotated[Number, Field(ge=0.0, le=1.0)]
    reason: EndReason
    path: list[CellPair] = []
    llm: StrictStr = ""
    llm_calls: Count = 0
    llm_failures: Count = 0
    fallback_steps: Count = 0
    ms_per_step: Annotated[Number, Field(ge=0.0)] = 0.0
    extra: dict[str, Any] = {}
    answers: dict[str, Any] = {}  # checked by the tape that reads it (signnav.reasoning.tape)

    @model_validator(mode="after")
    def _consistent(self) -> RecordModel:
        if not self.success and self.spl != 0.0:
            raise ValueError(f"spl is {self.spl} but success is false (a failed episode's "
                             "SPL is 0)")
        return self


def describe_record_error(exc: ValidationError) -> str:
    """The first problem of a record, in one short line naming the field."""
    err = exc.errors()[0]
    field_name = ".".join(str(p) for p in err["loc"]) or "record"
    message = " ".join(str(err["msg"]).split()).removeprefix("Value error, ")
    if err["type"] == "missing":
        return f"missing key {field_name!r}"
    if err["type"] == "extra_forbidden":
        return f"unknown key {field_name!r}"
    shown = repr(err.get("input"))
    shown = shown if len(shown) <= 40 else shown[:37] + "..."
    where = "" if field_name == "record" else f"{field_name}: "
    return f"{where}{message} (got {shown})" if "input" in err and where else \
        f"{where}{message}"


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
    require(records, Iterable, "aggregate(): records", "an iterable of EpisodeRecord")
    recs = list(records)
    for r in recs:
        require(r, EpisodeRecord, "aggregate(): each of records", "an EpisodeRecord")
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
