"""Metrics: SPL by hand, population std, aggregation."""

from __future__ import annotations

import math

import pytest

from signnav.evaluation.metrics import EpisodeRecord, aggregate, mean_std, spl


def test_spl_hand_computed() -> None:
    assert spl(True, 10, 10) == 1.0
    assert spl(True, 10, 20) == 0.5
    assert spl(True, 10, 8) == 1.0  # P < L cannot happen, but max() guards it
    assert spl(False, 10, 10) == 0.0
    assert spl(True, None, 5) == 0.0
    assert spl(True, 0, 0) == 1.0
    assert spl(True, 12, 16) == pytest.approx(0.75)


def test_population_std_matches_the_paper() -> None:
    # The paper's "0.90 +- 0.30": 9 successes out of 10, population std.
    m, s = mean_std([1.0] * 9 + [0.0])
    assert m == pytest.approx(0.9) and s == pytest.approx(0.3)
    assert all(math.isnan(v) for v in mean_std([]))


def rec(success: bool, shortest: int, steps: int, calls: int = 0) -> EpisodeRecord:
    return EpisodeRecord(env="e", method="m", episode=0, seed=0, start=(0, 0), goal="1",
                         success=success, steps=steps, shortest=shortest,
                         spl=spl(success, shortest, steps), reason="reached" if success
                         else "horizon", llm_calls=calls)


def test_aggregate() -> None:
    agg = aggregate([rec(True, 10, 10, 2), rec(True, 10, 20, 3), rec(False, 5, 100, 5)])
    assert agg.episodes == 3
    assert agg.spl_mean == pytest.approx(0.5)
    assert agg.sr_mean == pytest.approx(2 / 3)
    assert agg.steps_mean == pytest.approx(130 / 3)
    assert agg.questions_per_step == pytest.approx(10 / 130)


def test_record_json_round_trip() -> None:
    r = rec(True, 3, 4)
    assert EpisodeRecord.from_dict(r.to_dict()) == r
