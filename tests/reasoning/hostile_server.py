"""A hostile OpenAI-compatible server on 127.0.0.1: it answers each request with raw
bytes a scripted behaviour writes to the socket (trickled headers or bodies, bodies far
larger than they should be, gzip bombs, deep nesting, malformed fields, echoed keys,
redirects), and records what each request carried."""

from __future__ import annotations

import contextlib
import gzip
import json
import socket
import socketserver
import threading
import time
import zlib
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

Behaviour = Callable[[socket.socket, dict[str, str], bytes], None]


def chat(content: str, usage: Any = None, *, raw_usage: str | None = None) -> bytes:
    """A chat-completion body answering ``content`` (``raw_usage``: usage as raw JSON)."""
    body = {"id": "x", "object": "chat.completion", "created": 0, "model": "m",
            "choices": [{"index": 0, "finish_reason": "stop",
                         "message": {"role": "assistant", "content": content}}]}
    if usage is not None:
        body["usage"] = usage
    text = json.dumps(body)
    if raw_usage is not None:
        text = text[:-1] + f', "usage": {raw_usage}}}'
    return text.encode()


GOOD = json.dumps({"reasoning": "the sign says up", "pattern": "", "region": "up"})


def head(status: int = 200, length: int | None = None, **headers: str) -> bytes:
    lines = [f"HTTP/1.1 {status} X", "Content-Type: application/json", "Connection: close"]
    if length is not None:
        lines.append(f"Content-Length: {length}")
    lines += [f"{k.replace('_', '-')}: {v}" for k, v in headers.items()]
    return ("\r\n".join(lines) + "\r\n\r\n").encode()


def reply(body: bytes, status: int = 200, **headers: str) -> Behaviour:
    def send(sock: socket.socket, request: dict[str, str], data: bytes) -> None:
        sock.sendall(head(status, len(body), **headers) + body)
    return send


def trickle_headers(every_s: float = 0.3) -> Behaviour:
    """A status line, then one byte of a header at a time, never finishing."""
    def send(sock: socket.socket, request: dict[str, str], data: bytes) -> None:
        sock.sendall(b"HTTP/1.1 200 OK\r\n")
        while True:
            sock.sendall(b"X")
            time.sleep(every_s)
    return send


def trickle_body(every_s: float = 0.3) -> Behaviour:
    """Headers promising a body, then one byte of it at a time."""
    def send(sock: socket.socket, request: dict[str, str], data: bytes) -> None:
        body = chat(GOOD)
        sock.sendall(head(200, len(body)))
        for byte in body:
            sock.sendall(bytes([byte]))
            time.sleep(every_s)
    return send


def huge(total: int = 1_500_000_000, *, claim: bool = True) -> Behaviour:
    """A body of ``total`` bytes (1.5 GB), sent as fast as the client reads it."""
    def send(sock: socket.socket, request: dict[str, str], data: bytes) -> None:
        sock.sendall(head(200, total if claim else None))
        chunk = b'{"choices": [' + b" " * (1 << 20)
        sent = 0
        while sent < total:
            sock.sendall(chunk)
            sent += len(chunk)
    return send


_BOMBS: dict[tuple[int, str], bytes] = {}


def bomb_bytes(size: int, encoding: str = "gzip") -> bytes:
    """``size`` bytes of spaces compressed (a 2.6 GB bomb is ~2.6 MB of gzip)."""
    if (size, encoding) not in _BOMBS:
        z = zlib.compressobj(9, zlib.DEFLATED, 16 + zlib.MAX_WBITS if encoding == "gzip"
                             else zlib.MAX_WBITS)
        block = b" " * (1 << 22)
        parts = [z.compress(b'{"choices": [')]
        for _ in range(size // len(block)):
            parts.append(z.compress(block))
        parts.append(z.flush())
        _BOMBS[(size, encoding)] = b"".join(parts)
    return _BOMBS[(size, encoding)]


def bomb(size: int = 2_600_000_000, encoding: str = "gzip") -> Behaviour:
    data = bomb_bytes(size, encoding)
    return reply(data, Content_Encoding=encoding)


def gzipped(body: bytes) -> Behaviour:
    return reply(gzip.compress(body), Content_Encoding="gzip")


@dataclass
class HostileServer:
    url: str
    behaviours: list[Behaviour] = field(default_factory=list)
    requests: list[dict[str, str]] = field(default_factory=list)
    bodies: list[bytes] = field(default_factory=list)

    def script(self, *behaviours: Behaviour) -> None:
        self.behaviours[:] = list(behaviours)

    @property
    def authorizations(self) -> list[str]:
        return [r.get("authorization", "") for r in self.requests]


def _read_request(sock: socket.socket) -> tuple[dict[str, str], bytes]:
    data = b""
    while b"\r\n\r\n" not in data:
        chunk = sock.recv(65536)
        if not chunk:
            return {}, b""
        data += chunk
    head_part, _, body = data.partition(b"\r\n\r\n")
    lines = head_part.decode("latin-1").split("\r\n")
    headers = {"request-line": lines[0]}
    for line in lines[1:]:
        name, _, value = line.partition(":")
        headers[name.strip().lower()] = value.strip()
    length = int(headers.get("content-length", 0))
    while len(body) < length:
        chunk = sock.recv(65536)
        if not chunk:
            break
        body += chunk
    return headers, body


@dataclass
class _Running:
    server: socketserver.ThreadingTCPServer
    state: HostileServer


def start() -> _Running:
    state = HostileServer(url="")

    class Handler(socketserver.BaseRequestHandler):
        def handle(self) -> None:
            sock: socket.socket = self.request
            headers, body = _read_request(sock)
            if not headers:
                return
            state.requests.append(headers)
            state.bodies.append(body)
            behaviour = state.behaviours.pop(0) if state.behaviours else \
                reply(b'{"error": "no reply scripted"}', 500)
            with contextlib.suppress(OSError):  # the client gave up, as it should
                behaviour(sock, headers, body)

    server = socketserver.ThreadingTCPServer(("127.0.0.1", 0), Handler)
    server.daemon_threads = True
    server.block_on_close = False
    state.url = f"http://127.0.0.1:{server.server_address[1]}/v1"
    threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.05},
                     daemon=True).start()
    return _Running(server, state)


def serve() -> Iterator[HostileServer]:
    running = start()
    try:
        yield running.state
    finally:
        running.server.shutdown()
        running.server.server_close()
