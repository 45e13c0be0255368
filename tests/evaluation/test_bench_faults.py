"""Faults during ``bench``: Ctrl-C once and twice, a killed worker, a full disk, two
writers, an edited episodes file. After each, the rerun's records equal an
uninterrupted run's (timings aside), with no duplicated or truncated line.

(A SIGKILL of the parent is in test_bench_cli.py: test_kill_9_loses_nothing_that_finished.)
"""

from __future__ import annotations

import errno
import json
import multiprocessing
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

import signnav.evaluation.bench as bench_module
import signnav.evaluation.executors as executors
from signnav.errors import OutputError, WorkerError
from signnav.evaluation.bench import RESULTS_FILE, fingerprints, read_results, report, run_bench
from signnav.evaluation.executors import JobConfig, ProcessExecutor
from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.suite import EnvSpec, Job, file_env, load_spec
from signnav.world.episodes import Episode, EpisodeSet, load_episodes, save_episodes
from tests.helpers import comparable, write_building

_REAL_RUN_JOB = executors.run_job
_SLOW = {"seconds": 0.0, "started": ""}  # read by forked workers (set before the fork)


def slow_run_job(job: Job, config: JobConfig) -> EpisodeRecord:
    """The real job, after noting that it started and sleeping a while."""
    with open(_SLOW["started"], "a", encoding="utf-8") as fh:
        fh.write(json.dumps([job.env.name, job.method, job.episode]) + "\n")
    time.sleep(_SLOW["seconds"])
    return _REAL_RUN_JOB(job, config)


@pytest.fixture
def slow_jobs(  # ask for it after ``reference``, which must run at full speed
monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> Iterator[dict[str, Any]]:
    monkeypatch.setattr(executors, "run_job", slow_run_job)
    started = tmp_path / "started.jsonl"
    started.touch()
    monkeypatch.setitem(_SLOW, "started", str(started))
    yield _SLOW
    for child in multiprocessing.active_children():  # nothing may outlive a test
        child.kill()


def started_keys() -> set[tuple[str, str, int]]:
    lines = Path(_SLOW["started"]).read_text(encoding="utf-8").splitlines()
    return {(e, m, int(i)) for e, m, i in map(json.loads, lines)}


def keys(records: list[EpisodeRecord]) -> list[tuple[str, str, int]]:
    return [(r.env, r.method, r.episode) for r in records]


def whole_lines(path: Path) -> list[dict[str, Any]]:
    """Every line of a results file, each a whole JSON object."""
    data = path.read_bytes()
    assert data.endswith(b"\n")
    return [json.loads(line) for line in data.splitlines()]


@pytest.fixture
def reference(buildings: list[EnvSpec], tmp_path: Path) -> list[dict[str, object]]:
    run_bench(tmp_path / "ref", envs=buildings, methods=["frontier"])
    return comparable(read_results(tmp_path / "ref" / RESULTS_FILE).records)


def signal_after(seconds: float, *signals: tuple[float, int]) -> threading.Timer:
    """SIGINTs (or others) to this process, ``seconds`` after the run starts, then at the
    offsets given."""
    def fire() -> None:
        base = time.monotonic()
        for offset, sig in signals:
            time.sleep(max(0.0, base + offset - time.monotonic()))
            os.kill(os.getpid(), sig)
    return threading.Timer(seconds, fire)


def test_one_ctrl_c_keeps_the_episodes_that_were_running(
        buildings: list[EnvSpec], tmp_path: Path, reference: list[dict[str, object]],
        slow_jobs: dict[str, Any]) -> None:
    slow_jobs["seconds"] = 1.0
    out = tmp_path / "out"
    timer = signal_after(0.4, (0.0, signal.SIGINT))
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        run_bench(out, envs=buildings, methods=["frontier"], executor=ProcessExecutor(2),
                  on_start=lambda jobs, skipped: timer.start())
    elapsed = time.monotonic() - t0
    timer.join()
    kept = read_results(out / RESULTS_FILE).records
    # Every episode a worker had begun finished and was kept; the queued ones were not run.
    assert set(keys(kept)) == started_keys()
    assert 2 <= len(kept) < 11
    assert elapsed < 4.0, "one Ctrl-C must not wait for more than the running episodes"
    assert not multiprocessing.active_children()
    whole_lines(out / RESULTS_FILE)
    _SLOW["seconds"] = 0.0
    run_bench(out, envs=buildings, methods=["frontier"])
    assert comparable(read_results(out / RESULTS_FILE).records) == reference


def test_a_ctrl_c_while_a_record_is_written_is_handled_as_one_in_the_wait(
        buildings: list[EnvSpec], tmp_path: Path, reference: list[dict[str, object]],
        slow_jobs: dict[str, Any]) -> None:
    """An interrupt that lands outside the executor's wait (here: in the progress
    callback, as a Ctrl-C arriving there would) still lets the running episodes finish,
    and the record in hand is written once."""
    slow_jobs["seconds"] = 1.0
    out = tmp_path / "out"
    seen: list[EpisodeRecord] = []

    def on_record(record: EpisodeRecord) -> None:
        seen.append(record)
        if len(seen) == 1:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_bench(out, envs=buildings, methods=["frontier"], executor=ProcessExecutor(2),
                  on_record=on_record)
    kept = read_results(out / RESULTS_FILE).records
    assert set(keys(kept)) == started_keys()  # the one in hand and all that were running
    assert 2 <= len(kept) < 11
    assert len(whole_lines(out / RESULTS_FILE)) == len(kept)  # none written twice
    assert not multiprocessing.active_children()
    _SLOW["seconds"] = 0.0
    run_bench(out, envs=buildings, methods=["frontier"])
    assert comparable(read_results(out / RESULTS_FILE).records) == reference


def test_two_ctrl_c_stop_at_once(buildings: list[EnvSpec], tmp_path: Path,
                                 reference: list[dict[str, object]],
                                 slow_jobs: dict[str, Any]) -> None:
    slow_jobs["seconds"] = 5.0
    out = tmp_path / "out"
    timer = signal_after(0.4, (0.0, signal.SIGINT), (0.3, signal.SIGINT))
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        run_bench(out, envs=buildings, methods=["frontier"], executor=ProcessExecutor(2),
                  on_start=lambda jobs, skipped: timer.start())
    elapsed = time.monotonic() - t0
    timer.join()
    assert elapsed < 3.0, "the second Ctrl-C must not wait for the running episodes"
    assert not multiprocessing.active_children(), "workers outlived a double Ctrl-C"
    assert read_results(out / RESULTS_FILE).records == []
    _SLOW["seconds"] = 0.0
    run_bench(out, envs=buildings, methods=["frontier"])
    assert comparable(read_results(out / RESULTS_FILE).records) == reference


def test_a_killed_worker_is_one_error_and_the_rerun_completes(
        buildings: list[EnvSpec], tmp_path: Path, reference: list[dict[str, object]],
        slow_jobs: dict[str, Any]) -> None:
    slow_jobs["seconds"] = 0.6
    out = tmp_path / "out"

    def kill_one() -> None:
        time.sleep(0.9)
        victims = multiprocessing.active_children()
        if victims:
            os.kill(victims[0].pid or 0, signal.SIGKILL)

    killer = threading.Thread(target=kill_one)
    with pytest.raises(WorkerError) as info:
        run_bench(out, envs=buildings, methods=["frontier"], executor=ProcessExecutor(2),
                  on_start=lambda jobs, skipped: killer.start())
    killer.join()
    assert "\n" not in str(info.value) and "rerun" in str(info.value)
    deadline = time.monotonic() + 5
    while multiprocessing.active_children() and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not multiprocessing.active_children()
    whole_lines(out / RESULTS_FILE)
    _SLOW["seconds"] = 0.0
    run_bench(out, envs=buildings, methods=["frontier"])
    assert comparable(read_results(out / RESULTS_FILE).records) == reference


class _FullDisk:
    """``os`` as the bench module sees it, whose ``write`` fills the disk after N calls:
    that call writes half its bytes, then every call fails with ENOSPC."""

    def __init__(self, calls: int) -> None:
        self.calls = calls

    def __getattr__(self, name: str) -> Any:
        return getattr(os, name)

    def write(self, fd: int, data: bytes) -> int:
        self.calls -= 1
        if self.calls == 0:
            return os.write(fd, data[: len(data) // 2])
        if self.calls < 0:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return os.write(fd, data)


def test_full_disk_is_one_error_and_the_rerun_repairs_the_cut_line(
        buildings: list[EnvSpec], tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        reference: list[dict[str, object]]) -> None:
    out = tmp_path / "out"
    monkeypatch.setattr(bench_module, "os", _FullDisk(calls=4))
    with pytest.raises(OutputError) as info:
        run_bench(out, envs=buildings, methods=["frontier"])
    message = str(info.value)
    assert "\n" not in message and "No space left on device" in message
    assert "rerun" in message
    assert not (out / RESULTS_FILE).read_bytes().endswith(b"\n")  # a cut line is left
    monkeypatch.undo()
    outcome = run_bench(out, envs=buildings, methods=["frontier"])
    assert any("truncated" in note for note in outcome.dropped)
    assert len(whole_lines(out / RESULTS_FILE)) == 11
    assert comparable(read_results(out / RESULTS_FILE).records) == reference


def test_full_disk_through_the_cli_is_one_line(
        buildings: list[EnvSpec], tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    from signnav.cli import main

    monkeypatch.setattr(bench_module, "os", _FullDisk(calls=1))
    code = main(["bench", "--env", str(buildings[0].map_path), "--methods", "frontier",
                 "--workers", "1", "--quiet", "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "Traceback" not in err and "No space left" in err


def _bench_cli(argv: list[str]) -> subprocess.Popen[str]:
    code = "import sys; from signnav.cli import main; sys.exit(main(sys.argv[1:]))"
    return subprocess.Popen([sys.executable, "-c", code, *argv], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)


@pytest.mark.slow
def test_two_writers_in_one_folder(buildings: list[EnvSpec], tmp_path: Path,
                                   reference: list[dict[str, object]]) -> None:
    out = tmp_path / "out"
    base = ["bench", *[a for s in buildings for a in ("--env", str(s.map_path))],
            "--methods", "frontier", "--workers", "1", "--quiet", "--out", str(out)]
    # The same command twice at once, and the two shards of it at once: one folder has
    # one writer at a time, so a second started while the first writes is refused in
    # one line (and run again after it, it completes the folder).
    for extra in ([], ["--shard", "1/2"]), (["--shard", "2/2"], []):
        argvs = [base + extra[0], base + extra[1]]
        procs = [_bench_cli(argv) for argv in argvs]
        refused = []
        for argv, proc in zip(argvs, procs, strict=True):
            _, err = proc.communicate(timeout=120)
            assert proc.returncode in (0, 2), err
            if proc.returncode == 2:
                assert "is being written by signnav bench (pid" in err, err
                assert err.count("\n") == 1, err
                refused.append(argv)
        assert len(refused) < 2
        for argv in refused:
            proc = _bench_cli(argv)
            _, err = proc.communicate(timeout=120)
            assert proc.returncode == 0, err
        lines = whole_lines(out / RESULTS_FILE)  # no line cut or interleaved
        records = read_results(out / RESULTS_FILE).records
        assert len(set(keys(records))) == len(records) == 11
        assert comparable(records) == reference
        assert len(lines) >= 11
        (out / RESULTS_FILE).unlink()


def test_an_edited_episodes_file_reruns_the_changed_episodes(
        tmp_path: Path) -> None:
    folder = tmp_path / "b"
    folder.mkdir()
    spec = file_env(write_building(folder, "edit-me", width=13, episodes=4))
    out = tmp_path / "out"
    run_bench(out, envs=[spec], methods=["frontier", "oracle"])
    # Episode 1 gets another start and goal; episode 3 is removed.
    path = Path(str(spec.episodes_path))
    old = load_episodes(path)
    changed = Episode(start=(3, 5), goal="101", command="Go to room 101", seed=7)
    save_episodes(EpisodeSet([old[0], changed, old[2]], map=old.map), path)
    load_spec.cache_clear()
    outcome = run_bench(out, envs=[spec], methods=["frontier", "oracle"])
    assert outcome.ran == 2  # episode 1, for both methods
    assert any("another version" in note for note in outcome.dropped)
    fresh = tmp_path / "fresh"
    run_bench(fresh, envs=[spec], methods=["frontier", "oracle"])
    current = fingerprints([spec])
    resumed = read_results(out / RESULTS_FILE, fingerprints=current).records
    assert comparable(resumed) == comparable(read_results(fresh / RESULTS_FILE).records)
    assert [r.start for r in resumed if r.episode == 1] == [(3, 5), (3, 5)]
    # bench-report checks the same fingerprints.
    summary, notes = report([out], tmp_path / "merged")
    assert sum(r.stats.episodes for r in summary.overall) == 6
    assert any("another version" in n for n in notes)


def test_a_folder_with_no_results_is_not_tied_to_its_first_reasoner(
        buildings: list[EnvSpec], tmp_path: Path) -> None:
    out = tmp_path / "out"
    run_bench(out, envs=buildings[:1], methods=["frontier"], episodes=1)
    (out / RESULTS_FILE).write_text("", encoding="utf-8")
    other = JobConfig(llm="openai", llm_config={"base_url": "http://127.0.0.1:9/v1"})
    outcome = run_bench(out, envs=buildings[:1], methods=["frontier"], episodes=1,
                        config=other)
    assert outcome.ran == 1
    manifest = json.loads((out / "bench.json").read_text(encoding="utf-8"))
    assert manifest["llm"] == "openai"


def test_bench_report_names_the_folder_and_reasoner_that_differ(
        buildings: list[EnvSpec], tmp_path: Path) -> None:
    run_bench(tmp_path / "a", envs=buildings[:1], methods=["frontier"], episodes=1)
    run_bench(tmp_path / "b", envs=buildings[:1], methods=["frontier"], episodes=1,
              config=JobConfig(llm="openai", llm_config={"model": "m"}))
    with pytest.raises(Exception, match="openai") as info:
        report([tmp_path / "a", tmp_path / "b"])
    message = str(info.value)
    b = str(tmp_path / "b")
    assert f"{b} holds --llm openai --llm-option model=m" in message
    assert "before" in message and "--llm rules" in message


def test_a_line_that_is_no_record_says_which_key_is_missing(tmp_path: Path) -> None:
    path = tmp_path / RESULTS_FILE
    path.write_text('{"env": "x"}\n{"env": "y"}\n', encoding="utf-8")
    with pytest.raises(Exception, match=r":1: not an episode record \(missing key 'method'\)"):
        read_results(path)
