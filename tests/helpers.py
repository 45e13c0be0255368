"""What more than one test module uses: paths to the test data, the CLI driver, a scripted
OpenAI-compatible server, small buildings written as files, the comparison of records
without their timings, the fuzzing settings and strategies, and the hostile-input
drivers (the CLI with a deadline, or in a subprocess under a memory cap).

Fixtures built on these live in ``tests/conftest.py``; a test module imports the plain
helpers from here (``from tests.helpers import cli``).
"""

from __future__ import annotations

import contextlib
import json
import os
import resource
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import timedelta
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from signnav.cli import main as _main
from signnav.evaluation.metrics import EpisodeRecord
from signnav.world.cells import CellKind
from signnav.world.episodes import Episode, EpisodeSet, save_episodes
from signnav.world.grid import GridMap, Label

#: The repository's root, its test data and its examples.
ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data"
REASONING_DATA = DATA / "reasoning"
CORRIDOR = DATA / "maps" / "corridor.yaml"
EXAMPLES = ROOT / "examples"
ROBOT_EXAMPLE = EXAMPLES / "robot-small-h-shape.yaml"
#: The project's shared maps (beside the repository): the drawn Stage hospital plan is
#: GPL-2.0 and read from there, never copied into the repository.
SHARED_REAL = ROOT.parent / "shared" / "maps" / "real"


# -- the command line ---------------------------------------------------------------------
def cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    """``signnav ARGV...`` in this process: (exit status, stdout, stderr)."""
    code = _main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def one_error(code: int, err: str) -> str:
    """``err``, checked to be one ``signnav: error:`` line with exit status 2."""
    assert code == 2, err
    assert err.count("\n") == 1 and err.startswith("signnav: error: "), err
    return err


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on (now)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


# -- a scripted OpenAI-compatible server --------------------------------------------------
@dataclass
class Reply:
    status: int = 200
    body: Any = None  # dict -> JSON, str -> raw text
    delay: float = 0.0
    # Made from the request's credentials (what a hostile server would say back).
    echo: Callable[[list[str]], Any] | None = None


def credentials(headers: dict[str, str]) -> list[str]:
    """What a request's Authorization header carries: a bearer token, or basic auth's
    user and password."""
    import base64

    auth = headers.get("authorization", "")
    kind, _, value = auth.partition(" ")
    if kind.lower() == "bearer":
        return [value]
    if kind.lower() == "basic":
        user, _, password = base64.b64decode(value).decode("utf-8", "replace").partition(":")
        return [user, password]
    return []


def chat_body(content: str, prompt_tokens: int = 11, completion_tokens: int = 7) -> dict[str, Any]:
    return {
        "id": "cmpl-1", "object": "chat.completion", "created": 0, "model": "test-model",
        "choices": [{"index": 0, "finish_reason": "stop",
                     "message": {"role": "assistant", "content": content}}],
        "usage": {"prompt_tokens": prompt_tokens, "completion_tokens": completion_tokens,
                  "total_tokens": prompt_tokens + completion_tokens},
    }


@dataclass
class FakeServer:
    url: str
    replies: list[Reply] = field(default_factory=list)
    requests: list[dict[str, Any]] = field(default_factory=list)
    headers: list[dict[str, str]] = field(default_factory=list)

    def script(self, *replies: Reply) -> None:
        self.replies[:] = list(replies)


@contextmanager
def serve_chat() -> Iterator[FakeServer]:
    """A :class:`FakeServer` on 127.0.0.1 answering each POST with its next scripted reply."""
    state = FakeServer(url="")

    class Handler(BaseHTTPRequestHandler):
        def log_message(self, *args: object) -> None:
            pass

        def do_POST(self) -> None:
            length = int(self.headers.get("Content-Length", 0))
            state.requests.append(json.loads(self.rfile.read(length) or b"{}"))
            state.headers.append({k.lower(): v for k, v in self.headers.items()})
            reply = state.replies.pop(0) if state.replies else Reply(500, {"error": "no reply"})
            if reply.delay:
                time.sleep(reply.delay)
            body = reply.echo(credentials(state.headers[-1])) if reply.echo else reply.body
            raw = body if isinstance(body, str) else json.dumps(body)
            data = raw.encode()
            try:
                self.send_response(reply.status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)
            except (BrokenPipeError, ConnectionResetError):
                pass

    httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    httpd.daemon_threads = True
    httpd.block_on_close = False  # a handler still sleeping (timeout tests) must not hold us
    state.url = f"http://127.0.0.1:{httpd.server_address[1]}/v1"
    thread = threading.Thread(target=httpd.serve_forever, kwargs={"poll_interval": 0.02},
                              daemon=True)
    thread.start()
    try:
        yield state
    finally:
        httpd.shutdown()
        httpd.server_close()


# -- small buildings, and records to compare -----------------------------------------------
def write_building(folder: Path, name: str, *, width: int, episodes: int,
                   group: str | None = None) -> Path:
    """A corridor ``width`` cells long with a door every other cell on both sides.

    Rooms are numbered 101, 102, ... along the south side and 201, ... along the north;
    episode ``i`` starts at the west end and goes to the ``i``-th room from the east.
    """
    rows = [
        "#" * width,
        "#" + "".join("D" if c % 2 == 0 else "#" for c in range(1, width - 1)) + "#",
        "#" + "." * (width - 2) + "#",
        "#" + "." * (width - 2) + "#",
        "#" + "".join("D" if c % 2 == 0 else "#" for c in range(1, width - 1)) + "#",
        "#" * width,
    ]
    doors = [c for c in range(1, width - 1) if c % 2 == 0]
    labels = [f'  - {{cell: [4, {c}], room: "{101 + i}"}}' for i, c in enumerate(doors)]
    labels += [f'  - {{cell: [1, {c}], room: "{201 + i}"}}' for i, c in enumerate(doors)]
    text = "\n".join([
        "format: signnav-map/1",
        f"name: {name}",
        "grid: |",
        *("  " + r for r in rows),
        "labels:",
        *labels,
        "defaults: {view: 3, horizon: 400, start: [2, 1]}",
        *([f"meta: {{group: {group}}}"] if group else []),
    ]) + "\n"
    path = folder / f"{name}.yaml"
    path.write_text(text, encoding="utf-8")
    eps = []
    for i in range(episodes):
        side = 101 if i % 2 == 0 else 201
        room = str(side + len(doors) - 1 - i // 2)
        eps.append(Episode(start=(2 + i % 2, 1), goal=room, command=f"Go to room {room}",
                           seed=1000 + i))
    save_episodes(EpisodeSet(eps, map=name), folder / f"{name}.episodes.yaml")
    return path


def corridor_map(name: str = "test-corridor") -> GridMap:
    """A 4-cell corridor with doors on both walls and a sign at its end.

    Doors 101, 103, 105 on the top wall (row 1), 102, 104 on the bottom (row 6); rooms
    behind them; a sign in the corridor at its right end.
    """
    rows, cols = 10, 24
    kinds = np.full((rows, cols), CellKind.WALL, dtype=np.int8)
    kinds[2:6, 1:23] = CellKind.FREE  # the corridor
    kinds[0:1, 1:23] = CellKind.FREE  # rooms above (a strip)
    kinds[7:9, 1:23] = CellKind.FREE  # rooms below
    labels = {}
    for col, room in ((4, "101"), (10, "103"), (16, "105")):
        kinds[1, col] = CellKind.DOOR
        labels[(1, col)] = Label(room=room)
    for col, room in ((7, "102"), (13, "104")):
        kinds[6, col] = CellKind.DOOR
        labels[(6, col)] = Label(room=room)
    labels[(3, 22)] = Label(sign="Rooms 101-105 left")
    return GridMap(name=name, kinds=kinds, labels=labels)


@dataclass
class RandomWalk:
    """An agent that moves at random through a built-in building, its memory kept."""

    env: Any  # NavEnv
    memory: Any  # AgentMemory
    rng: np.random.Generator

    def steps(self, n: int) -> Iterator[int]:
        """Take ``n`` random moves, folding each view into the memory; yields the step."""
        for i in range(n):
            obs, *_ = self.env.step(int(self.rng.integers(4)))
            self.memory.update(obs)
            yield i


def random_walk(name: str, seed: int = 0) -> RandomWalk:
    """A walk from episode 0's start of built-in ``name``, its first view seen."""
    from signnav.agent.memory import AgentMemory
    from signnav.buildings.catalog import load_env, load_env_episodes
    from signnav.world.env import NavEnv

    m = load_env(name)
    ep = load_env_episodes(name)[0]
    env = NavEnv(m, goal=ep.command, start=ep.start)
    obs, _ = env.reset(seed=0)
    memory = AgentMemory(m.shape)
    memory.update(obs)
    return RandomWalk(env, memory, np.random.default_rng(seed))


def comparable(records: list[EpisodeRecord]) -> list[dict[str, object]]:
    """Records without their wall-clock fields, in job order.

    The timing fields are ``ms_per_step`` and a backend's ``extra["usage"]["latency_s"]``.
    """
    rows = []
    for r in sorted(records, key=lambda r: (r.env, r.method, r.episode)):
        d = r.to_dict()
        d.pop("ms_per_step")
        usage = d["extra"].get("usage")
        if isinstance(usage, dict):
            d["extra"] = {**d["extra"], "usage": {k: v for k, v in usage.items()
                                                  if k != "latency_s"}}
        rows.append(d)
    return rows


# -- fuzzing ------------------------------------------------------------------------------
#: 300 examples a target (``SIGNNAV_FUZZ_EXAMPLES=N`` for a longer run), each within 5 s.
FUZZ = settings(max_examples=int(os.environ.get("SIGNNAV_FUZZ_EXAMPLES", "300")),
                deadline=timedelta(seconds=5),
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.function_scoped_fixture])

#: Text a hostile user would type: anything, with the characters parsers care about.
hostile_text = st.one_of(
    st.text(max_size=300),
    st.text(alphabet="#.D \n\t:-{}[]\"'|>&*!,0123456789abcRrSs\u2013\u2192\x00\ufeff",
            max_size=400),
    st.builds(lambda c, n: c * n, st.sampled_from(["9", "[", "{", "a: ", "- ", "\u2192"]),
              st.integers(0, 30000)),
)
numbers = st.one_of(st.integers(-10**30, 10**30), st.floats(allow_nan=True,
                                                           allow_infinity=True),
                    st.text(max_size=10), st.none(), st.booleans(),
                    st.lists(st.integers(-5, 5), max_size=4))
option_value = st.one_of(st.sampled_from(["abc", "", "nan", "inf", "-1", "0", "1e999", "true",
                                          "every-step", "none", "9" * 400]),
                         st.text(max_size=10), st.integers(-10**6, 10**6).map(str))


def to_yaml(value: Any) -> str:
    return yaml.safe_dump(value, default_flow_style=None, allow_unicode=True)


# -- hostile input: the CLI with a deadline, or in a subprocess under a memory cap -----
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


def cli_in_time(capsys: pytest.CaptureFixture[str], *argv: str,
                seconds: int = DEADLINE_S) -> Ran:
    """``signnav ARGV`` in this process, failing the test if it runs past ``seconds``."""
    capsys.readouterr()
    t0 = time.perf_counter()
    with deadline(seconds):
        code = _main(list(argv))
    out, err = capsys.readouterr()
    return Ran(code, out, err, time.perf_counter() - t0)


def bounded(*argv: str, memory: int = MEMORY_CAP, seconds: int = DEADLINE_S,
            env: Mapping[str, str] | None = None, cwd: Path | None = None) -> Ran:
    """``signnav ARGV`` in a subprocess whose address space is capped at ``memory``
    bytes (so a run past it fails with a MemoryError, never passes) and that is killed
    after ``seconds``."""
    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))

    full = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "OPENBLAS_NUM_THREADS": "1",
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


class Flaky:
    """A backend that fails every other question with a reason (a fake for unit tests:
    how a model that sometimes answers nonsense looks to a policy), else answers as the
    rules backend does."""

    name = "flaky"
    REASON = "flaky: no valid answer after 2 tries: not JSON"

    def __init__(self) -> None:
        from signnav.reasoning import make_reasoner
        from signnav.reasoning.base import Usage

        self.usage = Usage()
        self.inner = make_reasoner("rules")

    def predict_region(self, snapshot: object, goal: str) -> object:
        from signnav.errors import ReasonerError

        self.usage.calls += 1
        if self.usage.calls % 2 == 0:
            raise ReasonerError(self.REASON)
        return self.inner.predict_region(snapshot, goal)  # type: ignore[arg-type]

    def choose_action(self, snapshot: object, goal: str, history: object, *,
                      style: object = None, view: object = None) -> object:
        raise NotImplementedError

    def extract_goal(self, command: str) -> str:
        return self.inner.extract_goal(command)
