"""A one-node Ray cluster private to this process, which cannot outlive it.

``ray.init()`` without an address starts Ray's processes as children of the driver, in
its process group: a Ctrl-C at the terminal reaches them too, and after a ``kill -9`` of
the driver Ray's agents go on for about a minute (61 s measured; 40-100 s reported).
:class:`LocalRayCluster` instead starts the head node with ``ray start`` under a small
watchdog (this module run as a script) in a session of its own:

* the watchdog is a child subreaper, so every process Ray starts under it stays its
  descendant, whatever it does with its process group;
* it waits for the driver to go: its stdin reaches end of file (the driver closed it,
  exited, or was killed, even with SIGKILL) or its parent changes;
* then it kills every process of its session and removes the cluster's temporary folder.

The cluster takes free ports (nothing clashes with another Ray on the machine) and its
own temporary folder, so no later ``ray.init()`` finds it by accident.
"""

from __future__ import annotations

import contextlib
import os
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from signnav.errors import ConfigError

__all__ = [
    "LocalRayCluster",
    "ensure_auth_token",
    "free_port_args",
    "ray_start_command",
    "session_processes",
]

START_TIMEOUT_S = 180.0  # a loaded 2-core machine takes 5-11 s; a cold one far longer
_POLL_S = 0.1  # how often the watchdog looks for a gone driver
_LOG = "ray-start.log"
_PR_SET_CHILD_SUBREAPER = 36


def ray_start_command(*args: str) -> list[str]:
    """``ray start ARGS`` run by this Python (so the cluster uses this environment)."""
    script = Path(sys.executable).with_name("ray")
    head = [str(script)] if script.exists() else [sys.executable, "-m", "ray.scripts.scripts"]
    return [*head, "start", *args]


def free_port_args(*, head: bool) -> list[str]:
    """``ray start`` options that put every port of a node on a free one.

    Ray's defaults are fixed (52365 for the agent, 10001 for the client server, ...) and
    clash between two nodes, or two clusters, on one machine.
    """
    args = ["--dashboard-agent-listen-port", "0", "--dashboard-agent-grpc-port", "0",
            "--metrics-export-port", "0", "--runtime-env-agent-port", "0"]
    if head:  # the client server's port may not be 0
        args += ["--port", "0", "--dashboard-port", "0",
                 "--ray-client-server-port", str(_free_port())]
    return args


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _short_temp_dir() -> str:
    # Ray's sockets live below it, and a Unix socket path has at most 107 bytes.
    base = tempfile.gettempdir()
    if len(base) > 40 and os.path.isdir("/tmp"):
        base = "/tmp"
    return tempfile.mkdtemp(prefix="signnav-ray-", dir=base)


def ensure_auth_token() -> None:
    """Make the authentication token ``ray.init()`` makes for a cluster of its own.

    Recent Ray (2.61 here) refuses ``ray start`` without one when token authentication
    is on (its default); with a Ray that has no tokens, nothing is done.
    """
    try:
        from ray._private.authentication.authentication_token_setup import (
            ensure_token_if_auth_enabled,
        )
    except ImportError:  # pragma: no cover - a Ray without token authentication
        return
    ensure_token_if_auth_enabled(None, create_token_if_missing=True)


@dataclass
class LocalRayCluster:
    """A running private head node: join it with ``ray.init(address=cluster.address)``."""

    address: str
    temp_dir: str
    _watchdog: subprocess.Popen[bytes]

    @classmethod
    def start(cls, num_cpus: int, *, timeout: float = START_TIMEOUT_S) -> LocalRayCluster:
        """Start a head node with ``num_cpus`` CPUs; wait until it takes drivers."""
        ensure_auth_token()
        temp_dir = _short_temp_dir()
        env = {k: v for k, v in os.environ.items() if k != "RAY_ADDRESS"}
        watchdog = subprocess.Popen(
            [sys.executable, "-m", "signnav.evaluation.ray_cluster",
             "--num-cpus", str(num_cpus), "--temp-dir", temp_dir],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
            start_new_session=True, env=env)
        assert watchdog.stdout is not None
        try:
            line = _read_line(watchdog.stdout.fileno(), timeout)
        except BaseException:  # a Ctrl-C while it starts: take it down with us
            cls(address="", temp_dir=temp_dir, _watchdog=watchdog).stop()
            raise
        if line.startswith("address "):
            return cls(address=line.removeprefix("address ").strip(), temp_dir=temp_dir,
                       _watchdog=watchdog)
        cls(address="", temp_dir=temp_dir, _watchdog=watchdog).stop()
        reason = line.removeprefix("error ").strip() or (
            f"no answer within {timeout:.0f} s" if watchdog.poll() is None
            else "the watchdog exited")
        raise ConfigError(f"--executor ray: cannot start a local Ray cluster ({reason}); "
                          "start one with `ray start --head` and pass --ray-address")

    def stop(self, timeout: float = 15.0) -> None:
        """Stop every process of the cluster and remove its folder (waits for it)."""
        with contextlib.suppress(OSError):
            if self._watchdog.stdin is not None:
                self._watchdog.stdin.close()  # the watchdog's cue
        try:
            self._watchdog.wait(timeout)
        except subprocess.TimeoutExpired:  # pragma: no cover - a wedged watchdog
            with contextlib.suppress(OSError):
                os.killpg(self._watchdog.pid, signal.SIGKILL)
            self._watchdog.wait()
        if self._watchdog.stdout is not None:
            self._watchdog.stdout.close()
        shutil.rmtree(self.temp_dir, ignore_errors=True)

    @property
    def session(self) -> int:
        """The session (and process group) id of the cluster's processes."""
        return self._watchdog.pid


def _read_line(fd: int, timeout: float) -> str:
    """One line from ``fd`` within ``timeout`` seconds ('' at end of file or timeout)."""
    deadline = time.monotonic() + timeout
    data = b""
    while b"\n" not in data:
        left = deadline - time.monotonic()
        if left <= 0 or not select.select([fd], [], [], left)[0]:
            break
        chunk = os.read(fd, 4096)
        if not chunk:
            break
        data += chunk
    return data.decode("utf-8", "replace").partition("\n")[0]


# -- the watchdog (``python -m signnav.evaluation.ray_cluster``) --------------------------
def _stat(pid: int) -> tuple[str, int, int] | None:
    """(state, parent, session) of a process, or None when it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = text.rpartition(")")[2].split()
    return fields[0], int(fields[1]), int(fields[3])


def _processes(session: int, *, parent: int = 0, exclude: int = 0) -> list[int]:
    """Live processes (zombies left out) of ``session``, or whose parent is ``parent``."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == exclude:
            continue
        stat = _stat(int(entry))
        if stat is not None and stat[0] != "Z" and (stat[2] == session or stat[1] == parent):
            pids.append(int(entry))
    return pids


def session_processes(session: int) -> list[int]:
    """The live processes of ``session`` (read from Linux's ``/proc``)."""
    return _processes(session)


def _kill_session() -> None:
    """SIGKILL every other process of this session, and every orphan handed to us."""
    me = os.getpid()
    deadline = time.monotonic() + 10.0
    while time.monotonic() < deadline:
        victims = _processes(os.getsid(0), parent=me, exclude=me)
        for pid in victims:
            with contextlib.suppress(OSError):
                os.kill(pid, signal.SIGKILL)
        _reap()
        if not victims:
            return
        time.sleep(0.02)


def _reap() -> None:
    with contextlib.suppress(ChildProcessError):
        while os.waitpid(-1, os.WNOHANG)[0] > 0:
            pass


def _driver_gone(parent: int) -> bool:
    if os.getppid() != parent:
        return True
    if select.select([0], [], [], _POLL_S)[0]:
        try:
            return not os.read(0, 4096)
        except OSError:
            return True
    return False


def _watch(num_cpus: int, temp_dir: str) -> int:
    parent = os.getppid()
    with contextlib.suppress(Exception):  # Linux only; elsewhere the session still goes
        import ctypes

        ctypes.CDLL(None).prctl(_PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the driver's to handle
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))  # runs the cleanup below
    log = Path(temp_dir) / _LOG
    command = ray_start_command(
        "--head", "--num-cpus", str(num_cpus), "--temp-dir", temp_dir,
        "--include-dashboard", "false", "--disable-usage-stats", *free_port_args(head=True))
    with log.open("wb") as out:
        starter = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=out,
                                   stderr=subprocess.STDOUT)
    try:
        while starter.poll() is None:
            if _driver_gone(parent):
                return 1
        if starter.returncode != 0:
            lines = [ln.strip() for ln in log.read_text(errors="replace").splitlines()]
            reason = next((ln for ln in reversed(lines) if ln), f"exit {starter.returncode}")
            print(f"error `ray start` failed: {reason}", flush=True)
            return 1
        address = (Path(temp_dir) / "ray_current_cluster").read_text().strip()
        print(f"address {address}", flush=True)
        while not _driver_gone(parent):
            _reap()
        return 0
    finally:
        _kill_session()
        shutil.rmtree(temp_dir, ignore_errors=True)


def main(argv: list[str] | None = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m signnav.evaluation.ray_cluster")
    parser.add_argument("--num-cpus", type=int, required=True)
    parser.add_argument("--temp-dir", required=True)
    args = parser.parse_args(argv)
    try:
        return _watch(args.num_cpus, args.temp_dir)
    except Exception as exc:  # reported to the driver as its reason, not a traceback
        print(f"error {type(exc).__name__}: {exc}", flush=True)
        _kill_session()
        return 1


if __name__ == "__main__":
    sys.exit(main())
