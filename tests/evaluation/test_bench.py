"""run_bench: the same records whatever runs them, resumable, summarised in a fixed order."""

from __future__ import annotations

import json
from collections.abc import Iterator, Sequence
from pathlib import Path

import pytest

from signnav.errors import ConfigError, UnknownNameError
from signnav.evaluation.bench import (
    MANIFEST_FILE,
    RESULTS_FILE,
    read_results,
    report,
    run_bench,
)
from signnav.evaluation.executors import (
    JobConfig,
    ProcessExecutor,
    SerialExecutor,
    make_executor,
    run_job,
)
from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.suite import EnvSpec, Job, load_spec, make_jobs
from signnav.policies import POLICIES
from tests.helpers import comparable

# Offline methods, one with randomness, and the reasoning methods of the paper suite
# (a fresh ``rules`` reasoner a job); every registered method is checked separately.
METHODS = ["frontier", "frontier-sampled", "oracle",
           *[m for m in ("ours", "signnav") if m in POLICIES]]


class Interrupted:
    """An executor that is Ctrl-C'd after ``after`` episodes."""

    def __init__(self, after: int) -> None:
        self.after = after

    def run(self, jobs: Sequence[Job], config: JobConfig) -> Iterator[EpisodeRecord]:
        for n, job in enumerate(jobs):
            if n == self.after:
                raise KeyboardInterrupt
            yield run_job(job, config)


@pytest.fixture
def reference(buildings: list[EnvSpec], tmp_path: Path) -> list[EpisodeRecord]:
    run_bench(tmp_path / "ref", envs=buildings, methods=METHODS)
    return read_results(tmp_path / "ref" / RESULTS_FILE).records


def test_writes_results_summary_and_tables(buildings: list[EnvSpec], tmp_path: Path) -> None:
    out = tmp_path / "out"
    outcome = run_bench(out, envs=buildings, methods=["oracle", "frontier"])
    assert (outcome.jobs, outcome.skipped, outcome.ran) == (22, 0, 22)
    lines = (out / RESULTS_FILE).read_text().splitlines()
    assert len(lines) == 22 and all(json.loads(line)["env"] for line in lines)
    summary = json.loads((out / "summary.json").read_text())
    assert [(r["env"], r["method"]) for r in summary["rows"]] == [
        (e, m) for e in ("tiny-a", "tiny-b", "wide-c") for m in ("oracle", "frontier")]
    row = summary["rows"][0]
    assert set(row) >= {"env", "group", "method", "episodes", "spl_mean", "spl_std", "sr_mean",
                        "sr_std", "steps_mean", "llm_calls_mean", "ms_per_step_mean"}
    assert row["group"] == "small" and row["episodes"] == 4 and row["spl_mean"] == 1.0
    assert [(r["group"], r["method"]) for r in summary["groups"]] == [
        ("small", "oracle"), ("small", "frontier"), ("large", "oracle"), ("large", "frontier")]
    assert summary["groups"][0]["episodes"] == 7
    assert [(r["method"], r["episodes"]) for r in summary["overall"]] == [
        ("oracle", 11), ("frontier", 11)]
    assert "| Small | Tiny-A |" in (out / "table.md").read_text()
    assert "\\multirow{3}{*}{Small}" in (out / "table.tex").read_text()


def test_rerun_skips_what_is_done(buildings: list[EnvSpec], tmp_path: Path) -> None:
    out = tmp_path / "out"
    run_bench(out, envs=buildings, methods=["frontier"])
    before = (out / RESULTS_FILE).read_bytes()
    again = run_bench(out, envs=buildings, methods=["frontier"])
    assert (again.ran, again.skipped) == (0, 11)
    assert (out / RESULTS_FILE).read_bytes() == before


def test_map_is_loaded_once_per_process(buildings: list[EnvSpec], tmp_path: Path) -> None:
    load_spec.cache_clear()
    run_bench(tmp_path / "out", envs=buildings, methods=METHODS)
    assert load_spec.cache_info().misses == len(buildings)


def test_interrupted_run_keeps_what_finished_and_resumes(
        buildings: list[EnvSpec], tmp_path: Path, reference: list[EpisodeRecord]) -> None:
    out = tmp_path / "out"
    with pytest.raises(KeyboardInterrupt):
        run_bench(out, envs=buildings, methods=METHODS, executor=Interrupted(after=7))
    assert len(read_results(out / RESULTS_FILE).records) == 7
    with (out / RESULTS_FILE).open("a") as fh:  # and a line cut short by a kill
        fh.write('{"env": "tiny-a", "meth')
    outcome = run_bench(out, envs=buildings, methods=METHODS)
    assert (outcome.skipped, outcome.ran) == (7, len(reference) - 7)
    assert len(outcome.dropped) == 1 and "truncated last line" in outcome.dropped[0]
    assert comparable(read_results(out / RESULTS_FILE).records) == comparable(reference)


@pytest.mark.parametrize("workers", [2, 3])
def test_process_pool_gives_the_same_records(buildings: list[EnvSpec], tmp_path: Path,
                                             reference: list[EpisodeRecord], workers: int) -> None:
    out = tmp_path / "pool"
    run_bench(out, envs=buildings, methods=METHODS, executor=ProcessExecutor(workers))
    assert comparable(read_results(out / RESULTS_FILE).records) == comparable(reference)


def test_summary_order_does_not_depend_on_finishing_order(
        buildings: list[EnvSpec], tmp_path: Path) -> None:
    run_bench(tmp_path / "a", envs=buildings, methods=METHODS)
    run_bench(tmp_path / "b", envs=buildings, methods=METHODS, executor=ProcessExecutor(2))

    def strip(path: Path) -> object:
        doc = json.loads(path.read_text())
        for key in ("rows", "groups", "overall"):
            for row in doc[key]:
                row.pop("ms_per_step_mean")
        return doc

    assert strip(tmp_path / "a" / "summary.json") == strip(tmp_path / "b" / "summary.json")
    table_a = (tmp_path / "a" / "table.md").read_text()
    assert table_a == (tmp_path / "b" / "table.md").read_text()


@pytest.mark.parametrize("count", [2, 3])
def test_shards_in_one_folder_or_many_give_the_same_records(
        buildings: list[EnvSpec], tmp_path: Path, reference: list[EpisodeRecord],
        count: int) -> None:
    shared = tmp_path / "shared"
    for i in range(1, count + 1):
        outcome = run_bench(shared, envs=buildings, methods=METHODS, shard=(i, count))
        assert outcome.ran == len(make_jobs(buildings, METHODS)[i - 1 :: count])
        run_bench(tmp_path / f"shard{i}", envs=buildings, methods=METHODS, shard=(i, count),
                  executor=ProcessExecutor(2))
    assert comparable(read_results(shared / RESULTS_FILE).records) == comparable(reference)
    summary, notes = report([tmp_path / f"shard{i}" for i in range(1, count + 1)],
                            tmp_path / "merged")
    assert notes == []
    assert sum(r.stats.episodes for r in summary.overall) == len(reference)
    merged = json.loads((tmp_path / "merged" / "summary.json").read_text())
    whole = json.loads((shared / "summary.json").read_text())
    assert [(r["env"], r["method"], r["spl_mean"], r["sr_std"]) for r in merged["rows"]] == [
        (r["env"], r["method"], r["spl_mean"], r["sr_std"]) for r in whole["rows"]]
    assert (tmp_path / "merged" / MANIFEST_FILE).exists()


def test_reruns_may_add_methods_but_not_change_the_reasoner(
        buildings: list[EnvSpec], tmp_path: Path) -> None:
    out = tmp_path / "out"
    run_bench(out, envs=buildings[:1], methods=["oracle"])
    outcome = run_bench(out, envs=buildings, methods=["frontier"])
    assert outcome.summary.methods == ["oracle", "frontier"]
    assert [r.env for r in outcome.summary.rows] == ["tiny-a", "tiny-a", "tiny-b", "wide-c"]
    with pytest.raises(ConfigError, match="holds results with --llm rules"):
        run_bench(out, envs=buildings, methods=["frontier"], config=JobConfig(llm="openai"))


def test_unknown_method_fails_before_any_work(buildings: list[EnvSpec], tmp_path: Path) -> None:
    with pytest.raises(UnknownNameError, match="unknown method 'nope'"):
        run_bench(tmp_path / "out", envs=buildings, methods=["frontier", "nope"])
    assert not (tmp_path / "out").exists()


def test_make_executor() -> None:
    assert isinstance(make_executor("process", workers=1), SerialExecutor)
    assert isinstance(make_executor("process", workers=2), ProcessExecutor)
    with pytest.raises(ConfigError, match="unknown executor 'dask'"):
        make_executor("dask")
    with pytest.raises(ConfigError, match="at least 1"):
        make_executor("process", workers=0)


@pytest.mark.parametrize("method", POLICIES.names())
def test_every_registered_method_gives_the_same_records_in_a_pool(
        buildings: list[EnvSpec], tmp_path: Path, method: str) -> None:
    serial = run_bench(tmp_path / "serial", envs=buildings[:2], methods=[method], episodes=2)
    pooled = run_bench(tmp_path / "pool", envs=buildings[:2], methods=[method], episodes=2,
                       executor=ProcessExecutor(2))
    assert serial.ran == pooled.ran == 4
    assert comparable(read_results(tmp_path / "serial" / RESULTS_FILE).records) == comparable(
        read_results(tmp_path / "pool" / RESULTS_FILE).records)
