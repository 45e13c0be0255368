"""One writer a ``--out`` folder, files replaced whole, and a bench folder's own files
kept from other commands (issue 30 item 2, its parts outside Ray)."""

from __future__ import annotations

import json
import multiprocessing
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from signnav.cli import main
from signnav.errors import OutputError
from signnav.evaluation.bench import MANIFEST_FILE, RESULTS_FILE, read_results, run_bench
from signnav.evaluation.outfolder import LOCK_FILE, lock_folder, refuse_records, write_atomic
from signnav.evaluation.suite import file_env
from tests.helpers import write_building


def test_a_second_writer_is_refused_naming_the_first(tmp_path: Path) -> None:
    busy = rf"is being written by signnav bench \(pid {os.getpid()} on .*\); one writer"
    with lock_folder(tmp_path, "signnav bench"), pytest.raises(OutputError, match=busy), \
            lock_folder(tmp_path, "signnav bench-report"):
        pass
    with lock_folder(tmp_path):  # released at the end of the with
        pass


def _hold(folder: str, ready: Any) -> None:
    with lock_folder(folder):
        ready.set()
        time.sleep(60)


def test_a_killed_writer_leaves_the_folder_free(tmp_path: Path) -> None:
    ctx = multiprocessing.get_context("spawn")
    ready = ctx.Event()
    proc = ctx.Process(target=_hold, args=(str(tmp_path), ready))
    proc.start()
    try:
        assert ready.wait(60)
        with pytest.raises(OutputError, match="is being written by"), lock_folder(tmp_path):
            pass
        os.kill(proc.pid, signal.SIGKILL)
        proc.join(30)
        with lock_folder(tmp_path):  # kill -9 dropped the lock: no stale lock to remove
            pass
    finally:
        proc.kill()


def _live(ready: Any) -> None:
    ready.set()
    time.sleep(30)


def test_a_forked_child_does_not_keep_the_lock(tmp_path: Path) -> None:
    ctx = multiprocessing.get_context("fork")
    ready = ctx.Event()
    with lock_folder(tmp_path):
        child = ctx.Process(target=_live, args=(ready,))  # as a pool's worker is forked
        child.start()
        assert ready.wait(30)
    try:
        with lock_folder(tmp_path):  # the child lives on, the lock went with the parent's
            pass
    finally:
        child.kill()
        child.join(10)


def test_write_atomic_replaces_whole_or_not_at_all(tmp_path: Path,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "bench.json"
    write_atomic(path, "old\n")
    write_atomic(path, b"new\n")
    assert path.read_text() == "new\n"

    def no_room(src: object, dst: object) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", no_room)
    with pytest.raises(OutputError, match=r"bench\.json: cannot write"):
        write_atomic(path, "newer\n")
    assert path.read_text() == "new\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bench.json"]  # no temporary left


# -- two bench runs started together into one folder, 20 times --------------------------
def _bench_at(barrier: Any, argv: list[str], err_path: str) -> None:
    with open(err_path, "w", encoding="utf-8") as err, \
            open(os.devnull, "w", encoding="utf-8") as out:
        sys.stderr, sys.stdout = err, out
        barrier.wait()
        code = main(argv)
        err.flush()
    os._exit(code)


def _two_at_once(argvs: list[list[str]], folder: Path) -> list[tuple[int, str]]:
    ctx = multiprocessing.get_context("fork")
    barrier = ctx.Barrier(len(argvs))
    errs = [folder / f"err{i}.txt" for i in range(len(argvs))]
    procs = [ctx.Process(target=_bench_at, args=(barrier, argv, str(err)))
             for argv, err in zip(argvs, errs, strict=True)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(120)
    return [(int(p.exitcode or 0), e.read_text()) for p, e in zip(procs, errs, strict=True)]


@pytest.mark.slow
def test_two_writers_started_together_lose_nothing_over_20_trials(tmp_path: Path) -> None:
    """The issue's target: with two writers, 0 records or bench.json fields lost (the
    second refused) over 20 trials; once with two reasoners, once with two buildings."""
    folder = tmp_path / "buildings"
    folder.mkdir()
    maps = [write_building(folder, name, width=15, episodes=6) for name in ("alpha", "beta")]
    refused = 0
    for trial in range(20):
        out = tmp_path / f"out{trial}"
        if trial % 2 == 0:  # the same building, two reasoners
            argvs = [["bench", "--env", str(maps[0]), "--methods", "ours", "--llm", llm,
                      "--workers", "1", "--quiet", "--out", str(out)]
                     for llm in ("rules", "simulated")]
        else:  # the same reasoner, two buildings
            argvs = [["bench", "--env", str(m), "--methods", "frontier", "--workers", "1",
                      "--quiet", "--out", str(out)] for m in maps]
        results = _two_at_once(argvs, tmp_path)
        won = [argv for argv, (code, _) in zip(argvs, results, strict=True) if code == 0]
        for code, err in results:
            assert code in (0, 2), err
            if code == 2:
                assert err.startswith("signnav: error: ") and err.count("\n") == 1, err
                refused += "is being written by signnav bench" in err
        assert won, results
        manifest = json.loads((out / MANIFEST_FILE).read_text())
        records = read_results(out / RESULTS_FILE).records
        for argv in won:  # everything a run that succeeded wrote is there
            env = Path(argv[2]).stem
            llm = argv[6] if "--llm" in argv else "rules"
            assert env in [e["name"] for e in manifest["envs"]]
            assert manifest["llm"] == llm
            assert sum(r.env == env for r in records) == 6
        assert len(records) == 6 * len(won)
        assert not (out / LOCK_FILE).read_text()  # released, and says no one holds it
    # Started together, the second is refused by the lock (rarely, it starts after the
    # first ended: then it resumes the folder, or is refused for another --llm).
    print(f"two writers: {refused} of 20 trials refused the second by the lock")
    assert refused >= 10, refused


# -- a bench folder's own files ---------------------------------------------------------
@pytest.fixture
def bench_folder(tmp_path: Path) -> Path:
    folder = tmp_path / "buildings"
    folder.mkdir()
    env = file_env(write_building(folder, "alpha", width=9, episodes=2))
    out = tmp_path / "run"
    run_bench(out, envs=[env], methods=["frontier"])
    return out


def test_report_out_refuses_the_records_of_a_bench_folder(
        bench_folder: Path, capsys: pytest.CaptureFixture[str]) -> None:
    before = (bench_folder / RESULTS_FILE).read_bytes()
    for name in (RESULTS_FILE, MANIFEST_FILE, "summary.json"):
        code = main(["report", str(bench_folder), "--no-replays", "--out",
                     str(bench_folder / name)])
        err = capsys.readouterr().err
        assert code == 2 and err.count("\n") == 1, err
        assert f"benchmark folder's {name}, written by signnav bench" in err
    assert (bench_folder / RESULTS_FILE).read_bytes() == before
    assert main(["bench-report", str(bench_folder), "--quiet"]) == 0  # the folder still works
    # and the default, FOLDER/report.html, is fine
    assert main(["report", str(bench_folder), "--no-replays"]) == 0


def test_other_outputs_refuse_a_bench_folders_files(bench_folder: Path) -> None:
    with pytest.raises(OutputError, match="--log"):
        refuse_records(bench_folder / RESULTS_FILE, "--log")
    refuse_records(bench_folder / "report.html", "--out")  # not one of its own
    refuse_records(bench_folder.parent / RESULTS_FILE, "--out")  # not a bench folder


def test_deploy_log_refuses_a_results_file(bench_folder: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    example = Path(__file__).parents[2] / "examples" / "robot-small-h-shape.yaml"
    before = (bench_folder / RESULTS_FILE).read_bytes()
    code = main(["deploy", "--config", str(example), "--goal", "Go to room 10", "--log",
                 str(bench_folder / RESULTS_FILE)])
    assert code == 2 and "--log" in capsys.readouterr().err
    assert (bench_folder / RESULTS_FILE).read_bytes() == before


def test_a_lock_holder_in_another_process_is_named(tmp_path: Path) -> None:
    code = ("import sys, time; from signnav.evaluation.outfolder import lock_folder\n"
            "with lock_folder(sys.argv[1], 'signnav bench'):\n"
            "    print('held', flush=True); time.sleep(60)\n")
    proc = subprocess.Popen([sys.executable, "-c", code, str(tmp_path)],
                            stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None and proc.stdout.readline().strip() == "held"
        with pytest.raises(OutputError, match=rf"signnav bench \(pid {proc.pid} on "), \
                lock_folder(tmp_path):
            pass
    finally:
        proc.kill()
        proc.wait(10)


def test_a_holder_caught_before_it_wrote_its_note_is_still_named(tmp_path: Path) -> None:
    # The holder takes the lock, then writes who it is: a second writer that comes in
    # between reads an empty note and must look again, not settle for "another command".
    code = ("import fcntl, json, os, sys, time\n"
            "fd = os.open(os.path.join(sys.argv[1], '.signnav.lock'), os.O_RDWR | os.O_CREAT)\n"
            "fcntl.flock(fd, fcntl.LOCK_EX)\n"
            "print('held', flush=True); time.sleep(0.3)\n"
            "os.pwrite(fd, json.dumps({'command': 'signnav bench', 'pid': os.getpid(),\n"
            "    'host': 'h', 'since': time.time()}).encode(), 0)\n"
            "time.sleep(60)\n")
    proc = subprocess.Popen([sys.executable, "-c", code, str(tmp_path)],
                            stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None and proc.stdout.readline().strip() == "held"
        with pytest.raises(OutputError, match=rf"signnav bench \(pid {proc.pid} on h"), \
                lock_folder(tmp_path):
            pass
    finally:
        proc.kill()
        proc.wait(10)
