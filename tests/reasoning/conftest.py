"""A scripted OpenAI-compatible server on 127.0.0.1 for the backend tests."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

import pytest

from signnav.agent.memory import Snapshot
from signnav.reasoning.views import reveal
from signnav.world.mapfile import load_map

DATA = Path(__file__).resolve().parents[1] / "data" / "reasoning"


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


@pytest.fixture
def server() -> Iterator[FakeServer]:
    yield from serve()


@pytest.fixture
def other_server() -> Iterator[FakeServer]:
    """A second server (the one a handed-over folder or config points at)."""
    yield from serve()


def serve() -> Iterator[FakeServer]:
    """A scripted server on 127.0.0.1 for as long as the generator runs."""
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


@pytest.fixture
def spot_view() -> Snapshot:
    return reveal(load_map(DATA / "spot-45.yaml"), (15, 20), view=5)


@pytest.fixture
def injection_view() -> Snapshot:
    return reveal(load_map(DATA / "injection.yaml"), (3, 8), view=7, walked=[(3, 2)])
