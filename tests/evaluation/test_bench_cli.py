"""``signnav bench`` and ``signnav bench-report`` through their argv."""

from __future__ import annotations

import contextlib
import importlib.util
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from signnav.cli import main
from signnav.evaluation.bench import RESULTS_FILE, read_results
from signnav.evaluation.suite import EnvSpec
from tests.helpers import cli, comparable, write_building


def env_args(buildings: list[EnvSpec]) -> list[str]:
    return [arg for spec in buildings for arg in ("--env", str(spec.map_path))]


def test_bench_writes_everything_and_prints_the_table(
        capsys: pytest.CaptureFixture[str], buildings: list[EnvSpec], tmp_path: Path) -> None:
    out = tmp_path / "out"
    code, stdout, err = cli(capsys, "bench", *env_args(buildings), "--methods", "frontier,oracle",
                            "--workers", "2", "--out", str(out))
    assert code == 0, err
    assert stdout.startswith("| Group | Env. | Frontier Exploration SPL |")
    assert "| Small | Tiny-A |" in stdout and "| Large | Wide-C |" in stdout
    assert "| Other | Tiny-B |" in stdout
    assert "ran 22 episodes (0 of 22 were done already)" in err
    for name in (RESULTS_FILE, "summary.json", "table.md", "table.tex", "bench.json"):
        assert (out / name).is_file(), name
    assert (out / "table.md").read_text() == stdout
    code, _, err = cli(capsys, "bench", *env_args(buildings), "--methods", "frontier,oracle",
                       "--out", str(out), "--quiet")
    assert code == 0 and "ran 0 episodes (22 of 22 were done already)" in err


def test_suite_paper_uses_the_catalog(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                      fake_catalog: list[str]) -> None:
    out = tmp_path / "out"
    code, stdout, err = cli(capsys, "bench", "--suite", "paper", "--methods", "frontier",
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
        code, _, err = cli(capsys, "bench", *common, "--shard", f"{i}/2",
                           "--out", str(tmp_path / f"s{i}"))
        assert code == 0, err
    code, _, err = cli(capsys, "bench", *common, "--out", str(tmp_path / "whole"))
    assert code == 0, err
    code, stdout, err = cli(capsys, "bench-report", str(tmp_path / "s1"), str(tmp_path / "s2"),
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
    code, _, err = cli(capsys, *argv, *args)
    assert code == 2
    assert err.startswith("signnav: error: ") and message in err, err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.skipif(importlib.util.find_spec("ray") is None, reason="ray is not installed")
@pytest.mark.parametrize(("address", "variable", "message"), [
    ("127.0.0.1:1", False, "--ray-address 127.0.0.1:1: no Ray cluster answers there"),
    ("127.0.0.1:1", True, "RAY_ADDRESS 127.0.0.1:1: no Ray cluster answers there"),
    ("nonsense", False, "--ray-address nonsense: not a Ray cluster address"),
    ("http://[::1", True, "RAY_ADDRESS http://[::1: not a Ray cluster address"),
    ("10.0.0.5:99999", False, "not a Ray cluster address; give HOST:PORT"),
])
def test_a_ray_address_that_does_not_work_is_one_line(
        capsys: pytest.CaptureFixture[str], buildings: list[EnvSpec], tmp_path: Path,
        monkeypatch: pytest.MonkeyPatch, address: str, variable: bool, message: str) -> None:
    """Within seconds (``ray.init`` alone retries an address nothing answers at for
    minutes)."""
    argv = ["bench", "--out", str(tmp_path / "out"), "--methods", "frontier", "--executor",
            "ray", *env_args(buildings[:1])]
    if variable:
        monkeypatch.setenv("RAY_ADDRESS", address)
    else:
        argv += ["--ray-address", address]
    t0 = time.monotonic()
    code, _, err = cli(capsys, *argv)
    assert code == 2
    assert err.startswith("signnav: error: ") and message in err, err
    assert len(err.strip().splitlines()) == 1
    assert time.monotonic() - t0 < 30


def test_bench_report_of_a_folder_without_results(capsys: pytest.CaptureFixture[str],
                                                  tmp_path: Path) -> None:
    code, _, err = cli(capsys, "bench-report", str(tmp_path))
    assert code == 2 and "no results.jsonl here" in err


SLOW_LLM = "simulated:accuracy=1:latency_ms=500"  # 1-4 answers an episode of `mid` below
RAY = pytest.param("ray", marks=[
    pytest.mark.slow,
    pytest.mark.skipif(importlib.util.find_spec("ray") is None, reason="ray is not installed")])


def alive(pid: int) -> bool:
    """Running (a zombie waiting for a reaper counts as gone)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rpartition(")")[2].split()[0] != "Z"


def run_processes(pid: int) -> set[int]:
    """``pid``, its descendants, and every process of a session one of them leads (the
    private Ray cluster's watchdog leads one)."""
    found, todo = set(), [pid]
    while todo:
        p = todo.pop()
        found.add(p)
        for task in Path(f"/proc/{p}/task").glob("*"):
            with contextlib.suppress(OSError):
                todo += [int(c) for c in (task / "children").read_text().split()
                         if int(c) not in found]
    leaders = {p for p in found if alive(p) and os.getsid(p) == p and p != pid}
    found |= {int(e) for e in os.listdir("/proc") if e.isdigit() and alive(int(e))
              and _sid(int(e)) in leaders}
    return found


def _sid(pid: int) -> int:
    try:
        return os.getsid(pid)
    except OSError:
        return -1


@pytest.mark.parametrize("executor", ["process", RAY])
@pytest.mark.parametrize("how", ["SIGINT", "SIGINT twice", "SIGTERM", "SIGKILL"])
def test_a_signal_loses_no_finished_record(executor: str, how: str, tmp_path: Path) -> None:
    """Stop a run mid-way: every record on disk at the signal is still there, whole and
    once; a first Ctrl-C or SIGTERM lets the running episodes finish; no process of the
    run (pool workers, the private Ray cluster) outlives it by more than a few seconds;
    the rerun gives the records of a run never interrupted."""
    mid = write_building(tmp_path, "mid", width=15, episodes=12)
    argv = ["bench", "--env", str(mid), "--methods", "ours", "--llm", SLOW_LLM, "--workers", "2"]
    out = tmp_path / "out"
    # Ctrl-C raises KeyboardInterrupt in the child even where pytest was started with
    # SIGINT ignored (a shell's background job), which the child would inherit.
    code = ("import signal, sys; signal.signal(signal.SIGINT, signal.default_int_handler); "
            "from signnav.cli import main; sys.exit(main(sys.argv[1:]))")
    proc = subprocess.Popen(
        [sys.executable, "-c", code, *argv, "--executor", executor, "--out", str(out)],
        start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    results = out / RESULTS_FILE
    processes: set[int] = set()
    try:
        deadline = time.monotonic() + 240  # a Ray cluster takes seconds to start
        while time.monotonic() < deadline and proc.poll() is None:
            if results.exists() and results.read_bytes().count(b"\n") >= 2:
                break
            time.sleep(0.01)
        assert proc.poll() is None, "the run ended before the signal"
        processes = run_processes(proc.pid)
        on_disk = results.read_bytes()
        sent = time.monotonic()
        if how == "SIGKILL":
            proc.kill()  # the driver alone: what it started must notice and go
        elif how == "SIGTERM":
            proc.terminate()
        else:  # Ctrl-C at a terminal signals the whole foreground process group
            os.killpg(proc.pid, signal.SIGINT)
            if how == "SIGINT twice":
                time.sleep(0.3)
                os.killpg(proc.pid, signal.SIGINT)
        _, err = proc.communicate(timeout=120)
        stopped = time.monotonic() - sent
        while any(alive(p) for p in processes) and time.monotonic() - sent < 30:
            time.sleep(0.05)
        linger = time.monotonic() - sent
    finally:
        for p in processes | {proc.pid}:
            if alive(p):
                with contextlib.suppress(OSError):
                    os.kill(p, signal.SIGKILL)
        proc.wait()
    assert not any(alive(p) for p in processes), f"processes of the run outlived it {linger:.1f} s"
    assert linger < 10.0
    after = results.read_bytes()
    assert after.startswith(on_disk), "a record that had finished was lost or rewritten"
    assert after.endswith(b"\n")
    kept = read_results(results).records
    assert len({(r.env, r.method, r.episode) for r in kept}) == after.count(b"\n") == len(kept)
    assert "Traceback" not in (err or "")
    if how == "SIGKILL":
        assert proc.returncode == -signal.SIGKILL
    else:
        assert proc.returncode == (143 if how == "SIGTERM" else 130), err
        assert re.search(r"new episodes? (is|are) kept", err) and "rerun the same command" in err
    if how in ("SIGINT", "SIGTERM") and len(kept) < 12:
        assert len(kept) > on_disk.count(b"\n"), "the running episodes were not let finish"
    if how == "SIGINT twice":
        assert stopped < 10.0, "a second Ctrl-C must not wait for the running episodes"
    assert main([*argv, "--quiet", "--out", str(out)]) == 0
    clean = tmp_path / "clean"
    assert main([*argv[:-4], "--llm", "simulated:accuracy=1", "--workers", "1", "--quiet",
                 "--out", str(clean)]) == 0
    assert comparable(read_results(results).records) == comparable(
        read_results(clean / RESULTS_FILE).records)
