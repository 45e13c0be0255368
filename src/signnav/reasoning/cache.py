"""A response cache on disk, keyed by backend, model and the exact request.

A rerun of a benchmark then costs nothing and gives the same answers. One JSON file a
response, named by the SHA-256 of the key; written atomically. The key and the stored
record hold no credentials: callers pass only the backend name, the model, the
messages and the request options.

An entry is read like any file from elsewhere (:mod:`signnav.world.files`: a regular
file of at most 4 MB, JSON nested at most 128 deep): one that is not (a FIFO, a device,
a folder, broken JSON, a response without text) is ignored with a
:class:`CacheWarning`, and the next answer replaces it.
"""

from __future__ import annotations

import hashlib
import json
import os
import warnings
from pathlib import Path
from typing import Any

from signnav.errors import SignnavError
from signnav.world.files import MAX_CACHE_ENTRY_BYTES, loads_json, read_bytes

__all__ = ["CacheWarning", "ResponseCache", "default_cache_dir"]


class CacheWarning(UserWarning):
    """A response-cache entry could not be used; it is ignored and will be replaced."""


class _Corrupt(SignnavError):
    pass


def default_cache_dir() -> Path:
    """``$SIGNNAV_CACHE_DIR``, else ``$XDG_CACHE_HOME/signnav/responses`` (~/.cache)."""
    env = os.environ.get("SIGNNAV_CACHE_DIR")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "signnav" / "responses"


class ResponseCache:
    """Responses keyed by request: ``get(request)`` / ``put(request, response)``."""

    def __init__(self, directory: str | Path) -> None:
        self.directory = Path(directory)

    @staticmethod
    def key(request: dict[str, Any]) -> str:
        blob = json.dumps(request, sort_keys=True, ensure_ascii=True, separators=(",", ":"))
        return hashlib.sha256(blob.encode()).hexdigest()

    def _path(self, key: str) -> Path:
        return self.directory / key[:2] / f"{key}.json"

    def get(self, request: dict[str, Any]) -> dict[str, Any] | None:
        """The stored response to ``request``; ``None`` when there is none, or when the
        entry cannot be used (then with a :class:`CacheWarning`)."""
        path = self._path(self.key(request))
        if not os.path.lexists(path):
            return None
        try:
            data = loads_json(read_bytes(path, "response cache entry", _Corrupt,
                                         max_bytes=MAX_CACHE_ENTRY_BYTES),
                              f"{path}: response cache entry", _Corrupt)
            response = data.get("response") if isinstance(data, dict) else None
            # A response is the model's text, or why it gave no valid answer.
            if not (isinstance(response, dict) and (isinstance(response.get("text"), str)
                                                    or isinstance(response.get("invalid"),
                                                                  str))):
                raise _Corrupt(f"{path}: response cache entry holds no response text")
        except _Corrupt as exc:
            warnings.warn(CacheWarning(f"{exc}; it is ignored and will be replaced"),
                          stacklevel=2)
            return None
        return response

    def put(self, request: dict[str, Any], response: dict[str, Any]) -> None:
        path = self._path(self.key(request))
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(json.dumps({"request": request, "response": response},
                                      ensure_ascii=False), encoding="utf-8")
            os.replace(tmp, path)
        except OSError:
            pass  # a cache that cannot be written only costs a rerun
