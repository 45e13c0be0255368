"""The HTTP transport of the model clients: every reply read within bounds.

The ``openai`` backend talks to its server through the official SDK; this module is
the SDK's ``httpx2`` transport (:class:`BoundedTransport`, handed to the SDK as its
``http_client`` by :func:`bounded_client`), so that no server, however hostile or
broken, can hang or exhaust signnav:

* **a total deadline** for each request (connecting, sending, waiting for the headers
  and reading the body), not a timeout per read: every socket operation gets the time
  that is *left*, so a server trickling a byte a second ends at the deadline;
* **a size cap** on the body as it arrives (the ``Content-Length`` a server claims is
  not trusted), and on what it decompresses to: only ``gzip`` and ``deflate`` are asked
  for and decoded, each capped, so a 2 MB gzip bomb stops at the cap;
* **a nesting limit** checked on the body before anything parses it
  (:func:`~signnav.world.files.json_depth`);
* **no redirects**: a key goes only to the URL the user gave.

A reply past a bound raises :class:`ResponseRefused` (a deadline passed is an
``httpx2.ReadTimeout``, which the SDK reports as a timeout); the backend turns either
into one line and a counted fallback.
"""

from __future__ import annotations

import contextlib
import math
import threading
import time
import urllib.request
import zlib
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import Any

import httpcore2
import httpx2

from signnav.errors import ConfigError
from signnav.world.files import MAX_JSON_DEPTH, check_number, json_depth

__all__ = ["MAX_RESPONSE_BYTES", "BoundedTransport", "ResponseLimits", "ResponseRefused",
           "bounded_client", "check_url"]

#: The most bytes of one reply read (and decompressed): a chat completion of the
#: answers signnav asks for (256 tokens by default) is a few KB.
MAX_RESPONSE_BYTES = 2_000_000


def check_url(url: str, what: str) -> str:
    """``url`` if it is an ``http(s)://HOST[:PORT]/...`` URL that parses, as the HTTP
    client will parse it; else a one-line :class:`ConfigError` naming ``what`` (the
    option or the environment variable it came from), with no credentials shown."""
    from urllib.parse import urlsplit

    from signnav.secrets import Redactor, redact_url, url_secrets

    shown = redact_url(url)
    shown = repr(shown if len(shown) <= 80 else shown[:77] + "...")
    hide = Redactor(url_secrets(url))
    try:
        parts = urlsplit(url)
        port = parts.port  # a port that is no number, or out of range
        httpx2.URL(url)
    except (ValueError, httpx2.InvalidURL) as exc:
        raise ConfigError(f"{what} {shown} is not a URL ({hide(str(exc))[:100]}); give "
                          "http://HOST:PORT/v1") from None
    if parts.scheme not in ("http", "https") or not parts.hostname:
        raise ConfigError(f"{what} {shown} is not an http:// or https:// URL with a host; "
                          "give http://HOST:PORT/v1")
    if port == 0:
        raise ConfigError(f"{what} {shown} has port 0; give the server's port")
    return url


class ResponseRefused(Exception):
    """A reply signnav does not read: too large, nested too deeply, or encoded in a way
    it does not decode. The message says which, in one line."""


@dataclass(frozen=True, slots=True, kw_only=True)
class ResponseLimits:
    """The bounds of one request.

    Attributes:
        deadline_s: Seconds from the start of a request to the last byte of its reply.
        max_bytes: Bytes of the reply's body, on the wire and once decompressed.
        max_depth: How deeply the body's JSON may nest.
    """

    deadline_s: float
    max_bytes: int = MAX_RESPONSE_BYTES
    max_depth: int = MAX_JSON_DEPTH

    def __post_init__(self) -> None:
        check_number(self.deadline_s, "option 'timeout_s'", low=0, high=86_400, low_open=True)
        check_number(self.max_bytes, "option 'max_response_bytes'", low=1_000,
                     high=1 << 30, integer=True)


# -- the deadline, seen by every socket operation of this thread's request ---------------
_local = threading.local()


def _remaining(timeout: float | None) -> float:
    """The socket timeout for one operation: what is left of the request's deadline (at
    most ``timeout``); past the deadline, a timeout error."""
    deadline: float | None = getattr(_local, "deadline", None)
    if deadline is None:
        return timeout if timeout is not None else math.inf
    left = deadline - time.monotonic()
    if left <= 0:
        raise httpcore2.ReadTimeout("the reply did not come within the deadline")
    return left if timeout is None else min(timeout, left)


@contextlib.contextmanager
def _deadline(at: float) -> Iterator[None]:
    _local.deadline = at
    try:
        yield
    finally:
        _local.deadline = None


class _DeadlineStream(httpcore2.NetworkStream):
    def __init__(self, stream: httpcore2.NetworkStream) -> None:
        self._stream = stream

    def read(self, max_bytes: int, timeout: float | None = None) -> bytes:
        return self._stream.read(max_bytes, _remaining(timeout))

    def write(self, buffer: bytes, timeout: float | None = None) -> None:
        self._stream.write(buffer, _remaining(timeout))

    def close(self) -> None:
        self._stream.close()

    def start_tls(self, ssl_context: Any, server_hostname: str | None = None,
                  timeout: float | None = None) -> httpcore2.NetworkStream:
        return _DeadlineStream(self._stream.start_tls(ssl_context, server_hostname,
                                                      _remaining(timeout)))

    def get_extra_info(self, info: str) -> Any:
        return self._stream.get_extra_info(info)


class _DeadlineBackend(httpcore2.NetworkBackend):
    def __init__(self) -> None:
        self._backend = httpcore2.SyncBackend()

    def connect_tcp(self, host: str, port: int, timeout: float | None = None,
                    local_address: str | None = None,
                    socket_options: Iterable[Any] | None = None) -> httpcore2.NetworkStream:
        return _DeadlineStream(self._backend.connect_tcp(
            host, port, _remaining(timeout), local_address, socket_options))

    def connect_unix_socket(self, path: str, timeout: float | None = None,
                            socket_options: Iterable[Any] | None = None
                            ) -> httpcore2.NetworkStream:  # pragma: no cover - not used
        return _DeadlineStream(self._backend.connect_unix_socket(path, _remaining(timeout),
                                                                 socket_options))

    def sleep(self, seconds: float) -> None:  # pragma: no cover - retries are ours
        time.sleep(seconds)


# httpcore's errors as the httpx ones the SDK knows (most specific first).
_ERRORS: tuple[tuple[type[Exception], type[httpx2.TransportError]], ...] = (
    (httpcore2.ConnectTimeout, httpx2.ConnectTimeout),
    (httpcore2.ReadTimeout, httpx2.ReadTimeout),
    (httpcore2.WriteTimeout, httpx2.WriteTimeout),
    (httpcore2.PoolTimeout, httpx2.PoolTimeout),
    (httpcore2.TimeoutException, httpx2.TimeoutException),
    (httpcore2.ProxyError, httpx2.ProxyError),
    (httpcore2.ConnectError, httpx2.ConnectError),
    (httpcore2.ReadError, httpx2.ReadError),
    (httpcore2.WriteError, httpx2.WriteError),
    (httpcore2.NetworkError, httpx2.NetworkError),
    (httpcore2.RemoteProtocolError, httpx2.RemoteProtocolError),
    (httpcore2.LocalProtocolError, httpx2.LocalProtocolError),
    (httpcore2.ProtocolError, httpx2.ProtocolError),
)


@contextlib.contextmanager
def _httpx_errors() -> Iterator[None]:
    try:
        yield
    except Exception as exc:
        for mine, theirs in _ERRORS:
            if isinstance(exc, mine):
                raise theirs(str(exc) or type(exc).__name__) from None
        raise


class _Decoder:
    """The body as it arrives, decompressed (``gzip``, ``deflate``) and capped."""

    def __init__(self, encoding: str, cap: int) -> None:
        self.cap = cap
        self.raw = 0
        self.parts: list[bytes] = []
        self.size = 0
        name = encoding.strip().lower()
        if name in ("", "identity"):
            self._z: Any = None
        elif name in ("gzip", "x-gzip"):
            self._z = zlib.decompressobj(16 + zlib.MAX_WBITS)
        elif name == "deflate":
            self._z = zlib.decompressobj(zlib.MAX_WBITS)  # zlib-wrapped, as RFC 9110 says
        else:
            raise ResponseRefused(f"the reply is encoded as {encoding!r}, which signnav does "
                                  "not decode (it asks for gzip or deflate)")

    def feed(self, chunk: bytes) -> None:
        self.raw += len(chunk)
        if self.raw > self.cap:
            raise ResponseRefused(f"the reply is larger than {self.cap:,} bytes; signnav "
                                  "reads no more of it")
        if self._z is None:
            self._add(chunk)
            return
        try:
            # Never ask for more than the cap allows: a bomb stops here, not in memory.
            self._add(self._z.decompress(chunk, self.cap + 1 - self.size))
            if self._z.unconsumed_tail:
                self._add(b"\0")  # there is more than the cap
        except zlib.error as exc:
            raise ResponseRefused(f"the reply's compressed body is broken ({exc})") from None

    def _add(self, data: bytes) -> None:
        self.size += len(data)
        if self.size > self.cap:
            raise ResponseRefused(f"the reply decompresses to more than {self.cap:,} bytes; "
                                  "signnav reads no more of it")
        self.parts.append(data)

    def body(self) -> bytes:
        if self._z is not None:
            try:
                self._add(self._z.flush())
            except zlib.error as exc:
                raise ResponseRefused(f"the reply's compressed body is broken ({exc})") \
                    from None
        return b"".join(self.parts)


def _proxy_for(url: httpx2.URL) -> str | None:
    """The proxy the environment names for ``url`` (``HTTPS_PROXY``, ``NO_PROXY``...)."""
    proxies = urllib.request.getproxies_environment()
    bypass: Any = getattr(urllib.request, "proxy_bypass_environment")  # noqa: B009 (untyped)
    if not proxies or bypass(url.host, proxies):
        return None
    return proxies.get(url.scheme) or proxies.get("all")


class BoundedTransport(httpx2.BaseTransport):
    """An ``httpx2`` transport that reads every reply within :class:`ResponseLimits`.

    Connections go direct, or through the HTTP(S) proxy the environment names for the
    host (``HTTPS_PROXY``, ``HTTP_PROXY``, ``ALL_PROXY``, ``NO_PROXY``), with the same
    bounds; TLS is verified as ``httpx2`` does by default.
    """

    def __init__(self, limits: ResponseLimits, *, verify: bool = True) -> None:
        self.limits = limits
        self._ssl = httpx2.create_ssl_context(verify=verify)
        self._backend = _DeadlineBackend()
        self._pools: dict[str | None, httpcore2.ConnectionPool] = {}

    def _pool(self, url: httpx2.URL) -> httpcore2.ConnectionPool:
        proxy = _proxy_for(url)
        pool = self._pools.get(proxy)
        if pool is None:
            if proxy is None:
                pool = httpcore2.ConnectionPool(ssl_context=self._ssl,
                                                network_backend=self._backend)
            else:
                where = httpx2.URL(proxy if "://" in proxy else f"http://{proxy}")
                if where.scheme not in ("http", "https"):
                    raise ConfigError(f"the proxy for {url.host} is {where.scheme}://, which "
                                      "signnav does not use; give an http:// or https:// one")
                pool = httpcore2.HTTPProxy(
                    proxy_url=httpcore2.URL(scheme=where.raw_scheme, host=where.raw_host,
                                            port=where.port, target=where.raw_path),
                    ssl_context=self._ssl, network_backend=self._backend)
            self._pools[proxy] = pool
        return pool

    def handle_request(self, request: httpx2.Request) -> httpx2.Response:
        limits = self.limits
        request.headers["Accept-Encoding"] = "gzip, deflate"
        core = httpcore2.Request(
            method=request.method,
            url=httpcore2.URL(scheme=request.url.raw_scheme, host=request.url.raw_host,
                              port=request.url.port, target=request.url.raw_path),
            headers=request.headers.raw, content=request.read(),
            extensions=request.extensions)
        with _deadline(time.monotonic() + limits.deadline_s), _httpx_errors():
            reply = self._pool(request.url).handle_request(core)
            try:
                headers = httpx2.Headers(reply.headers)
                decoder = _Decoder(headers.get("content-encoding", ""), limits.max_bytes)
                assert isinstance(reply.stream, Iterable)
                for chunk in reply.stream:
                    decoder.feed(chunk)
                body = decoder.body()
            finally:
                closer = getattr(reply.stream, "close", None)
                if closer is not None:
                    closer()
        depth = json_depth(body)
        if depth > limits.max_depth:
            raise ResponseRefused(f"the reply nests {depth} levels deep; signnav reads at most "
                                  f"{limits.max_depth}")
        for name in ("content-encoding", "content-length", "transfer-encoding"):
            headers.pop(name, None)
        return httpx2.Response(reply.status, headers=headers, content=body,
                               extensions={k: v for k, v in reply.extensions.items()
                                           if k != "network_stream"})

    def close(self) -> None:
        for pool in self._pools.values():
            pool.close()
        self._pools.clear()


def bounded_client(limits: ResponseLimits) -> httpx2.Client:
    """The ``httpx2.Client`` a model SDK is given: the bounded transport, no redirects
    followed, and proxies taken from the environment by the transport itself."""
    return httpx2.Client(transport=BoundedTransport(limits), follow_redirects=False,
                         trust_env=False, timeout=httpx2.Timeout(limits.deadline_s))
