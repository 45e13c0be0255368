"""``signnav bench`` and ``signnav bench-report`` through their argv."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from signnav.cli import main
from signnav.evaluation.bench import RESULTS_FILE, read_results
from signnav.evaluation.suite import EnvSpec

from .conftest import comparable, write_building


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def env_args(buildings: list[EnvSpec]) -> list[str]:
    return [arg for spec in buildings for arg in ("--env", str(spec.map_path))]


def test_bench_writes_everything_and_prints_the_table(
        capsys: pytest.CaptureFixture[str], buildings: list[EnvSpec], tmp_path: Path) -> None:
    out = tmp_path / "out"
    code, stdout, err = run(capsys, "bench", *env_args(buildings), "--methods", "frontier,oracle",
                            "--workers", "2", "--out", str(out))
    assert code == 0, err
    assert stdout.startswith("| Group | Env. | Frontier Exploration SPL |")
    assert "| Small | Tiny-A |" in stdout and "| Large | Wide-C |" in stdout
    assert "| Other | Tiny-B |" in stdout
    assert "ran 22 episodes (0 of 22 were done already)" in err
    for name in (RESULTS_FILE, "summary.json", "table.md", "table.tex", "bench.json"):
        assert (out / name).is_file(), name
    assert (out / "table.md").read_text() == stdout
    code, _, err = run(capsys, "bench", *env_args(buildings), "--methods", "frontier,oracle",
                       "--out", str(out), "--quiet")
    assert code == 0 and "ran 0 episodes (22 of 22 were done already)" in err


def test_suite_paper_uses_the_catalog(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                      fake_catalog: list[str]) -> None:
    out = tmp_path / "out"
    code, stdout, err = run(capsys, "bench", "--suite", "paper", "--methods", "frontier",
                            "--episodes", "2", "--workers", "1", "--out", str(out))
    assert code == 0, err
    summary = json.loads((out / "summary.json").read_text())
    assert [(r["env"], r["group"], r["episodes"]) for r in summary["rows"]] == [
        ("small-x", "small", 2), ("noisy-y", "noisy", 2)]
    assert "| Noisy | Y |" in stdout


def test_shards_then_bench_report(capsys: pytest.CaptureFixture[str],
                                  buildings: list[EnvSpec], tmp_path: Path) -> None:
    common = [*env_args(buildings), "--methods", "frontier-sampled,oracle", "--workers", "1",
              "--quiet"]
    for i in (1, 2):
        code, _, err = run(capsys, "bench", *common, "--shard", f"{i}/2",
                           "--out", str(tmp_path / f"s{i}"))
        assert code == 0, err
    code, _, err = run(capsys, "bench", *common, "--out", str(tmp_path / "whole"))
    assert code == 0, err
    code, stdout, err = run(capsys, "bench-report", str(tmp_path / "s1"), str(tmp_path / "s2"),
                            "--out", str(tmp_path / "merged"))
    assert code == 0, err
    assert "22 episodes from 2 folders" in err
    assert (tmp_path / "merged" / "table.md").read_text() == stdout
    merged = json.loads((tmp_path / "merged" / "summary.json").read_text())
    whole = json.loads((tmp_path / "whole" / "summary.json").read_text())
    for doc in (merged, whole):
        for key in ("rows", "groups", "overall"):
            for row in doc[key]:
                row.pop("ms_per_step_mean")
    assert merged == whole


@pytest.mark.parametrize(("args", "message"), [
    (["--methods", "frontier,nope"], "unknown method 'nope'; choose one of:"),
    (["--shard", "3/2"], "--shard I/N needs 1 <= I <= N"),
    (["--executor", "dask"], "--executor must be one of process, ray"),
    (["--ray-address", "auto"], "--ray-address needs --executor ray"),
    (["--workers", "0"], "--workers must be at least 1"),
    (["--episodes", "0"], "--episodes must be at least 1"),
    (["--llm-option", "novalue"], "--llm-option must be KEY=VALUE"),
    (["--env", "no-such-env"], "unknown environment 'no-such-env'"),
])
def test_user_errors_are_one_line(capsys: pytest.CaptureFixture[str], buildings: list[EnvSpec],
                                  tmp_path: Path, args: list[str], message: str) -> None:
    argv = ["bench", "--out", str(tmp_path / "out"), "--methods", "frontier"]
    if "--env" not in args:
        argv += env_args(buildings[:1])
    code, _, err = run(capsys, *argv, *args)
    assert code == 2
    assert err.startswith("signnav: error: ") and message in err, err
    assert len(err.strip().splitlines()) == 1


def test_bench_report_of_a_folder_without_results(capsys: pytest.CaptureFixture[str],
                                                  tmp_path: Path) -> None:
    code, _, err = run(capsys, "bench-report", str(tmp_path))
    assert code == 2 and "no results.jsonl here" in err


def children(pid: int) -> list[int]:
    path = Path(f"/proc/{pid}/task/{pid}/children")
    return [int(p) for p in path.read_text().split()] if path.exists() else []


def alive(pid: int) -> bool:
    """Running (a zombie waiting for a reaper counts as gone)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rpartition(")")[2].split()[0] != "Z"


def test_kill_9_loses_nothing_that_finished(buildings: list[EnvSpec], tmp_path: Path) -> None:
    """Kill the whole benchmark (pool included) mid-run; the rerun completes it exactly."""
    big = write_building(tmp_path, "long", width=161, episodes=6)
    argv = ["bench", "--env", str(big), "--methods", "frontier-sampled,oracle",
            "--workers", "2", "--quiet"]
    code = ("import sys; from signnav.cli import main; sys.exit(main(sys.argv[1:]))")
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-c", code, *argv, "--out", str(out)],
                            start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    results = out / RESULTS_FILE
    deadline = time.monotonic() + 60
    workers: list[int] = []
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            if results.exists() and results.read_bytes().count(b"\n") >= 3:
                break
            time.sleep(0.01)
        workers = children(proc.pid)
        proc.kill()  # the parent alone: its pool's workers must notice and go
        proc.wait()
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and any(alive(w) for w in workers):
            time.sleep(0.05)
        assert not any(alive(w) for w in workers), "orphaned pool workers kept running"
    finally:
        if any(alive(w) for w in [proc.pid, *workers]):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    finished = read_results(results).records
    assert len(finished) >= 3
    assert main([*argv, "--out", str(out)]) == 0
    assert main([*argv, "--out", str(tmp_path / "clean")]) == 0
    resumed = read_results(results).records
    clean = read_results(tmp_path / "clean" / RESULTS_FILE).records
    assert comparable(resumed) == comparable(clean)
    assert comparable(finished) == comparable(resumed[: len(finished)])


def test_ctrl_c_keeps_what_finished_and_says_how_to_go_on(tmp_path: Path) -> None:
    big = write_building(tmp_path, "long", width=161, episodes=6)
    argv = ["bench", "--env", str(big), "--methods", "frontier-sampled,oracle",
            "--workers", "2", "--out", str(tmp_path / "out")]
    code = "import sys; from signnav.cli import main; sys.exit(main(sys.argv[1:]))"
    proc = subprocess.Popen([sys.executable, "-c", code, *argv], start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    results = tmp_path / "out" / RESULTS_FILE
    deadline = time.monotonic() + 60
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            if results.exists() and results.read_bytes().count(b"\n") >= 2:
                break
            time.sleep(0.01)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    kept = len(read_results(results).records)
    if kept < 12:  # it was still running when interrupted
        assert proc.returncode == 130, err
        assert "interrupted;" in err and "rerun the same command" in err
    assert main([*argv, "--quiet"]) == 0
    assert len(read_results(results).records) == 12
