"""Helpers of the hostile-input tests: the CLI in-process with a deadline, or in a
subprocess under a memory cap, and the one-line-error check every such test makes."""

from __future__ import annotations

import contextlib
import os
import resource
import signal
import subprocess
import sys
import time
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

import pytest

from signnav.cli import main

SRC = Path(__file__).resolve().parents[1] / "src"
#: The memory a hostile input may make signnav use (the issue's target: 1 GB).
MEMORY_CAP = 1 << 30
#: The time a hostile input may make a command take.
DEADLINE_S = 30


@dataclass(frozen=True)
class Ran:
    code: int
    out: str
    err: str
    seconds: float = 0.0


def one_line(ran: Ran, status: int = 2, *, needle: str = "") -> str:
    """Assert ``ran`` ended with exit ``status`` and exactly one line on stderr (a
    ``signnav: error:`` line for status 2), holding ``needle``; return that line."""
    assert ran.code == status, (ran.code, ran.err[-2000:])
    assert ran.err.count("\n") == 1, ran.err[-2000:]
    if status == 2:
        assert ran.err.startswith("signnav: error: "), ran.err
    assert needle in ran.err, (needle, ran.err)
    return ran.err


@contextlib.contextmanager
def deadline(seconds: int = DEADLINE_S) -> Iterator[None]:
    """Fail (instead of hanging the suite) when the block takes longer than ``seconds``."""
    def expired(signum: int, frame: object) -> None:
        raise TimeoutError(f"still running after {seconds} s: a hang")

    old = signal.signal(signal.SIGALRM, expired)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def cli(capsys: pytest.CaptureFixture[str], *argv: str, seconds: int = DEADLINE_S) -> Ran:
    """``signnav ARGV`` in this process, failing the test if it runs past ``seconds``."""
    capsys.readouterr()
    t0 = time.perf_counter()
    with deadline(seconds):
        code = main(list(argv))
    out, err = capsys.readouterr()
    return Ran(code, out, err, time.perf_counter() - t0)


def bounded(*argv: str, memory: int = MEMORY_CAP, seconds: int = DEADLINE_S,
            env: Mapping[str, str] | None = None, cwd: Path | None = None) -> Ran:
    """``signnav ARGV`` in a subprocess whose address space is capped at ``memory``
    bytes (so a run past it fails with a MemoryError, never passes) and that is killed
    after ``seconds``."""
    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))

    full = {**os.environ, "PYTHONPATH": str(SRC), "OPENBLAS_NUM_THREADS": "1",
            "OMP_NUM_THREADS": "1", "MPLBACKEND": "Agg", **(env or {})}
    code = "import sys; from signnav.cli import main; sys.exit(main(sys.argv[1:]))"
    t0 = time.perf_counter()
    try:
        done = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True,
                              text=True, timeout=seconds, env=full, cwd=cwd,
                              preexec_fn=limit)
    except subprocess.TimeoutExpired:
        pytest.fail(f"signnav {' '.join(argv)} ran past {seconds} s")
    return Ran(done.returncode, done.stdout, done.stderr, time.perf_counter() - t0)
