"""Plots a reader can trust: 95% intervals inside [0, 1], labels with the group, log axes
where the data span orders of magnitude, only the methods that ask in the questions plot."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
from PIL import Image

from signnav.evaluation.bench import RESULTS_FILE, read_results
from signnav.evaluation.metrics import EpisodeRecord, bootstrap_ci, wilson_ci
from signnav.evaluation.suite import EnvSpec
from signnav.visualisation.bench_plots import (
    MANY_ENVS,
    asking_methods,
    bar_positions,
    bench_plots,
    intervals,
    log_scale,
)
from signnav.visualisation.report import load_bench


def _rec(env: str, method: str, episode: int, spl: float, steps: int = 10,
         calls: int = 0) -> EpisodeRecord:
    return EpisodeRecord(env=env, method=method, episode=episode, seed=episode, start=(0, 0),
                         goal="1", success=spl > 0, steps=steps, shortest=5, spl=spl,
                         reason="reached" if spl > 0 else "horizon", llm_calls=calls)


def test_wilson_interval() -> None:
    assert wilson_ci(8, 10) == pytest.approx((0.4902, 0.9433), abs=1e-4)  # the textbook case
    lo, hi = wilson_ci(10, 10)
    assert hi == 1.0 and 0.65 < lo < 0.75  # not the empty interval of 1.00 +- 0.00
    lo, hi = wilson_ci(0, 10)
    assert lo == 0.0 and 0.25 < hi < 0.35


def test_bootstrap_interval_is_seeded_and_inside_zero_one() -> None:
    values = [1.0, 1.0, 1.0, 0.2, 1.0, 0.9, 1.0, 0.1, 1.0, 1.0]  # mean 0.82, std 0.33
    lo, hi = bootstrap_ci(values)
    assert (lo, hi) == bootstrap_ci(values)
    assert 0.0 <= lo < sum(values) / len(values) < hi <= 1.0
    assert bootstrap_ci([0.7]) == (0.7, 0.7) and bootstrap_ci([1.0] * 5) == (1.0, 1.0)


def test_error_bars_never_leave_zero_one() -> None:
    """0.76 +- 0.33 (a std) reached 1.09; the 95% intervals stay inside [0, 1]."""
    spls = [1.0, 1.0, 0.29, 1.0, 0.25, 1.0, 1.0, 0.6, 1.0, 0.46]
    recs = [_rec("e", "ours", i, s) for i, s in enumerate(spls)]
    spl, sr = intervals(recs, [("E", ["e"])], ["ours"])
    for mean, lo, hi in (spl[(0, "ours")], sr[(0, "ours")]):
        assert 0.0 <= lo <= mean <= hi <= 1.0


def test_labels_name_the_group_and_many_environments_are_grouped() -> None:
    envs = [EnvSpec(name="small-h-shape", group="small", title="H-Shape"),
            EnvSpec(name="large-h-shape", group="large", title="H-Shape")]
    recs = [_rec(e.name, "ours", 0, 1.0) for e in envs]
    assert [label for label, _ in bar_positions(recs, envs)] == ["Small\nH-Shape",
                                                                 "Large\nH-Shape"]
    many = [EnvSpec(name=f"b{i}", group="double-loaded" if i % 2 else "wings", title=f"B{i}")
            for i in range(MANY_ENVS + 2)]
    positions = bar_positions([_rec(e.name, "ours", 0, 1.0) for e in many], many)
    assert [label for label, _ in positions] == ["Wings\n(8 environments)",
                                                 "Double-loaded\n(8 environments)"]


def test_log_axes_only_where_the_data_span_orders_of_magnitude() -> None:
    assert log_scale([6, 12, 165, 650])
    assert not log_scale([120, 165, 300, 650])
    assert not log_scale([0.0, 5.0])


def test_the_questions_plot_leaves_out_methods_that_ask_nothing(bench_dir: Path) -> None:
    records = read_results(bench_dir / RESULTS_FILE).records
    assert asking_methods(records, ["frontier", "ours", "signnav"]) == ["ours", "signnav"]
    frontier_only = [r for r in records if r.method == "frontier"]
    plots = bench_plots(load_bench(bench_dir).summary(), frontier_only)
    assert set(plots) == {"spl_sr", "steps"}


def test_plots_are_pictures_of_a_sane_size(bench_dir: Path) -> None:
    bench = load_bench(bench_dir)
    for stem, data in bench_plots(bench.summary(), bench.records).items():
        with Image.open(io.BytesIO(data)) as im:
            assert 600 <= im.size[0] <= 1800 and 300 <= im.size[1] <= 700, (stem, im.size)


def test_a_method_keeps_its_colour_and_a_variant_takes_it_when_alone() -> None:
    from signnav.visualisation.bench_plots import method_colour

    alone = ["ours:alpha=0.8", "signnav"]
    both = ["ours", "ours:alpha=0.8", "signnav"]
    assert method_colour("ours:alpha=0.8", alone) == method_colour("ours", both)
    assert method_colour("ours:alpha=0.8", both) != method_colour("ours", both)
    assert method_colour("signnav", alone) == method_colour("signnav", both)
    assert len({method_colour(m, both) for m in both}) == 3
