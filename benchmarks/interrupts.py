"""Signals during ``signnav bench``: what is kept, how soon it stops, what lingers.

    .venv/bin/python benchmarks/interrupts.py                    # both executors, 3 trials
    .venv/bin/python benchmarks/interrupts.py --executors ray --signals SIGKILL --trials 5

Each trial runs ``signnav bench --suite paper --episodes 3 --methods ours --llm
simulated:accuracy=1:latency_ms=200 --workers 2 --executor E`` (21 episodes of 1-10
answers each) in a session of its own, waits until ``--after`` records are on disk, and
sends the signal: SIGINT to the whole process group (as a terminal's Ctrl-C does; "SIGINT
x2" sends a second one 0.3 s later), SIGTERM or SIGKILL to the driver alone. Then:

* ``lost``: records on disk at the signal that are gone or changed after it (the file is
  only appended to, so this compares bytes);
* ``after``: records that landed after the signal (a first SIGINT or a SIGTERM lets the
  running episodes finish);
* ``stop s``: from the signal to the driver's exit;
* ``linger s``: from the signal until no process of the run is left (the pool's workers;
  the private Ray cluster's watchdog, raylet, GCS, agents and workers);
* ``resumed``: the same command run again completes the folder with the records of a run
  never interrupted (timings aside), checked against one run with no model latency.

Figures are medians over the trials (``linger s`` also gives the largest).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SIGNALS = ("SIGINT", "SIGINT x2", "SIGTERM", "SIGKILL")
# Ctrl-C raises KeyboardInterrupt in the child even where this was started with SIGINT
# ignored (a shell's background job), which a child would inherit.
CODE = ("import signal, sys; signal.signal(signal.SIGINT, signal.default_int_handler); "
        "from signnav.cli import main; sys.exit(main(sys.argv[1:]))")


def bench_argv(latency_ms: int, workers: int) -> list[str]:
    llm = "simulated:accuracy=1" + (f":latency_ms={latency_ms}" if latency_ms else "")
    return ["bench", "--suite", "paper", "--episodes", "3", "--methods", "ours", "--llm", llm,
            "--workers", str(workers), "--quiet"]


def alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[0] != "Z"
    except OSError:
        return False


def run_processes(pid: int) -> set[int]:
    """``pid``, its descendants, and the members of any session one of them leads."""
    found, todo = set(), [pid]
    while todo:
        p = todo.pop()
        found.add(p)
        for task in Path(f"/proc/{p}/task").glob("*"):
            with contextlib.suppress(OSError):
                todo += [int(c) for c in (task / "children").read_text().split()
                         if int(c) not in found]
    leaders = {p for p in found if p != pid and alive(p) and os.getsid(p) == p}
    for entry in os.listdir("/proc"):
        if entry.isdigit() and alive(int(entry)):
            with contextlib.suppress(OSError):
                if os.getsid(int(entry)) in leaders:
                    found.add(int(entry))
    return found


def comparable(path: Path) -> list[dict[str, object]]:
    rows = []
    for line in path.read_text(encoding="utf-8").splitlines():
        d = json.loads(line)
        d.pop("ms_per_step")
        d.pop("fingerprint", None)
        usage = d.get("extra", {}).get("usage")
        if isinstance(usage, dict):
            usage.pop("latency_s", None)
        rows.append(d)
    return sorted(rows, key=lambda d: (d["env"], d["method"], d["episode"]))


def trial(executor: str, how: str, args: argparse.Namespace, folder: Path,
          reference: list[dict[str, object]]) -> dict[str, object]:
    out = folder / "out"
    argv = bench_argv(args.latency_ms, args.workers)
    proc = subprocess.Popen([sys.executable, "-c", CODE, *argv, "--executor", executor,
                             "--out", str(out)], start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    results = out / "results.jsonl"
    processes: set[int] = set()
    try:
        while proc.poll() is None:
            if results.exists() and results.read_bytes().count(b"\n") >= args.after:
                break
            time.sleep(0.01)
        if proc.poll() is not None:
            raise SystemExit(f"the run ended before the signal: {proc.communicate()[1]}")
        processes = run_processes(proc.pid)
        on_disk = results.read_bytes()
        sent = time.monotonic()
        if how == "SIGKILL":
            proc.kill()
        elif how == "SIGTERM":
            proc.terminate()
        else:
            os.killpg(proc.pid, signal.SIGINT)
            if how == "SIGINT x2":
                time.sleep(0.3)
                os.killpg(proc.pid, signal.SIGINT)
        proc.communicate(timeout=300)
        stop = time.monotonic() - sent
        while any(alive(p) for p in processes) and time.monotonic() - sent < 300:
            time.sleep(0.02)
        linger = time.monotonic() - sent
    finally:
        for p in processes | {proc.pid}:
            if alive(p):
                with contextlib.suppress(OSError):
                    os.kill(p, signal.SIGKILL)
        proc.wait()
    after = results.read_bytes()
    lost = len(set(on_disk.splitlines()) - set(after.splitlines()))
    row: dict[str, object] = {
        "on disk": on_disk.count(b"\n"), "lost": lost,
        "after": after.count(b"\n") - on_disk.count(b"\n"), "exit": proc.returncode,
        "stop s": stop, "linger s": linger, "processes": len(processes)}
    if args.resume:
        subprocess.run([sys.executable, "-c", CODE, *argv, "--out", str(out)], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        row["resumed"] = comparable(results) == reference
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--executors", default="process,ray")
    parser.add_argument("--signals", default=",".join(SIGNALS))
    parser.add_argument("--trials", type=int, default=3)
    parser.add_argument("--after", type=int, default=3, help="records on disk at the signal")
    parser.add_argument("--latency-ms", type=int, default=200)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--no-resume", dest="resume", action="store_false")
    parser.add_argument("--json", help="also write every trial as JSON here")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="signnav-interrupts-") as tmp:
        reference: list[dict[str, object]] = []
        if args.resume:
            subprocess.run([sys.executable, "-c", CODE, *bench_argv(0, 1), "--out",
                            f"{tmp}/reference"], check=True, stderr=subprocess.DEVNULL)
            reference = comparable(Path(tmp) / "reference" / "results.jsonl")
        rows = []
        print("| executor | signal | on disk | lost | after | exit | stop s | linger s "
              "(max) | resumed |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
        for executor in args.executors.split(","):
            for how in args.signals.split(","):
                trials = [trial(executor, how, args, Path(tempfile.mkdtemp(dir=tmp)),
                                reference) for _ in range(args.trials)]
                rows += [{"executor": executor, "signal": how, **t} for t in trials]

                def med(key: str, trials: list[dict[str, object]] = trials) -> float:
                    return statistics.median(float(str(t[key])) for t in trials)

                resumed = (f"{sum(bool(t['resumed']) for t in trials)}/{len(trials)}"
                           if args.resume else "-")
                exits = ",".join(sorted({str(t["exit"]) for t in trials}))
                print(f"| {executor} | {how} | {med('on disk'):.0f} | "
                      f"{sum(int(str(t['lost'])) for t in trials)} | {med('after'):.0f} | "
                      f"{exits} | {med('stop s'):.1f} | {med('linger s'):.1f} "
                      f"({max(float(str(t['linger s'])) for t in trials):.1f}) | {resumed} |",
                      flush=True)
        if args.json:
            Path(args.json).write_text(json.dumps(rows, indent=2) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
