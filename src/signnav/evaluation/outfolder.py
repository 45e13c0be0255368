"""One writer a benchmark folder, and files replaced whole: what keeps a ``--out`` intact.

:func:`lock_folder` takes an advisory lock on a folder (``flock`` on ``FOLDER/.signnav.lock``)
for as long as a command writes into it; a second writer is refused at once with one line
saying who holds it. The operating system drops the lock when the holder exits, however
it exits (a kill -9 included), so a crashed run never leaves the folder locked; worker
processes forked while it is held do not keep it.

:func:`write_atomic` replaces a file whole (a temporary file beside it, flushed to disk,
then renamed over it): a reader, or a run killed half way, sees the old file or the new
one, never a mix. :func:`refuse_records` keeps other commands from writing over a bench
folder's own files.
"""

from __future__ import annotations

import contextlib
import json
import os
import socket
import sys
import time
from collections.abc import Iterator
from pathlib import Path

from signnav.errors import OutputError

__all__ = ["BENCH_FILES", "LOCK_FILE", "lock_folder", "refuse_records", "write_atomic"]

LOCK_FILE = ".signnav.lock"
#: What ``signnav bench`` writes into its folder (the records and what is rebuilt from them).
BENCH_FILES = ("results.jsonl", "bench.json", "summary.json", "table.md", "table.tex",
               LOCK_FILE)
_RECORDS = ("results.jsonl", "bench.json")  # their presence makes a folder a bench folder

_held: set[int] = set()  # lock file descriptors this process holds (closed in forked children)


def _close_in_child() -> None:
    for fd in list(_held):
        with contextlib.suppress(OSError):
            os.close(fd)
    _held.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_close_in_child)


def _try_lock(fd: int) -> bool:
    """Take the lock on ``fd`` without waiting; ``False`` when another holds it."""
    if sys.platform == "win32":  # pragma: no cover
        import msvcrt

        try:
            msvcrt.locking(fd, msvcrt.LK_NBLCK, 1)
        except OSError:
            return False
        return True
    import fcntl

    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return False
    return True


def _holder(path: Path, wait: float = 1.0) -> str:
    """Who holds the lock, in words, from what the holder wrote into the lock file.

    The holder writes its note just after it takes the lock, so a reader that comes in
    between finds the file empty: it looks again for up to ``wait`` seconds before it
    settles for "another signnav command".
    """
    deadline = time.monotonic() + wait
    while True:
        try:
            info = json.loads(path.read_text(encoding="utf-8") or "{}")
            if isinstance(info, dict) and info:
                since = time.strftime("%Y-%m-%d %H:%M:%S",
                                      time.localtime(float(info["since"])))
                return (f"{info['command']} (pid {int(info['pid'])} on {info['host']}, "
                        f"since {since})")
        except (OSError, ValueError, KeyError, TypeError):
            pass  # not written yet, or half written: look again
        if time.monotonic() >= deadline:
            return "another signnav command"
        time.sleep(0.02)


@contextlib.contextmanager
def lock_folder(folder: str | Path, command: str = "signnav bench") -> Iterator[Path]:
    """Hold the folder's writer lock inside the ``with``; refuse at once if it is held.

    Raises :class:`OutputError` naming the holder when another process (or another
    ``with`` in this one) writes into ``folder``. ``command`` says who this writer is,
    in that message. The folder must exist.
    """
    path = Path(folder) / LOCK_FILE
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT | getattr(os, "O_CLOEXEC", 0), 0o644)
    except OSError as exc:
        raise OutputError(f"{folder}: cannot take the writer lock {LOCK_FILE} "
                          f"({exc.strerror or exc})") from None
    if not _try_lock(fd):
        os.close(fd)
        raise OutputError(f"{folder} is being written by {_holder(path)}; one writer a "
                          "folder at a time: wait for it to finish or use another --out")
    _held.add(fd)
    try:
        info = {"command": command, "pid": os.getpid(), "host": socket.gethostname(),
                "since": time.time(), "argv": sys.argv[1:4]}
        os.ftruncate(fd, 0)
        os.pwrite(fd, (json.dumps(info) + "\n").encode("utf-8"), 0)
    except OSError:  # the note is for people; the lock is what matters
        pass
    try:
        yield path
    finally:
        _held.discard(fd)
        with contextlib.suppress(OSError):
            os.ftruncate(fd, 0)
        os.close(fd)  # releases the lock


def write_atomic(path: str | Path, data: str | bytes) -> None:
    """Replace ``path`` with ``data`` whole (text is written as UTF-8).

    Raises :class:`OutputError` (and leaves the old file as it was) when it cannot.
    """
    target = Path(path)
    payload = data.encode("utf-8") if isinstance(data, str) else data
    tmp = target.with_name(f".{target.name}.{os.getpid()}.{time.monotonic_ns()}.tmp")
    try:
        with tmp.open("wb") as fh:
            fh.write(payload)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, target)
    except OSError as exc:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise OutputError(f"{target}: cannot write ({exc.strerror or exc})") from None


def refuse_records(path: str | Path, what: str) -> None:
    """Refuse to write ``path`` when it is one of a bench folder's own files.

    ``results.jsonl``, ``bench.json`` and the reports rebuilt from them belong to
    ``signnav bench``; another command's output (``report --out``, a picture, a log)
    must not replace them. ``what`` names the option in the one-line error.
    """
    p = Path(path)
    if p.name in BENCH_FILES and any((p.parent / name).exists() for name in _RECORDS):
        raise OutputError(f"{what} {path}: that is a benchmark folder's {p.name}, written by "
                          "signnav bench; give another file name")
