"""Credentials in option tables and URLs: what must never be written or printed.

An API key may reach signnav as an option (``--llm-option api_key=...``), inside a URL
(``http://user:KEY@host/v1``) or from the environment. :func:`public_options` is what
may be stored (a benchmark's ``bench.json``) or shown (a message); :func:`url_secrets`
lists what a backend must cut from any text it passes on (errors, answers, the cache).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any
from urllib.parse import SplitResult, urlsplit, urlunsplit

__all__ = ["MASK", "SECRET_OPTIONS", "URL_OPTIONS", "public_options", "redact_url",
           "url_secrets"]

MASK = "***"
SECRET_OPTIONS = frozenset({"api_key"})
URL_OPTIONS = frozenset({"base_url", "azure_endpoint"})


def _split(url: str) -> SplitResult | None:
    try:
        return urlsplit(url)
    except ValueError:  # e.g. an unbalanced "[" in the host
        return None


def url_secrets(url: str | None) -> list[str]:
    """The password (and a user name that may be a token) a URL carries, if any."""
    if not url:
        return []
    parts = _split(url)
    if parts is None or "@" not in parts.netloc:
        return []
    userinfo = parts.netloc.rpartition("@")[0]
    user, _, password = userinfo.partition(":")
    # ``http://KEY@host`` carries the key as the user name.
    return [s for s in (password or user, userinfo) if s]


def redact_url(url: str) -> str:
    """``url`` with the credentials of its ``user:password@`` part masked."""
    parts = _split(url)
    if parts is None:
        return MASK if "@" in url else url
    if "@" not in parts.netloc:
        return url
    userinfo, _, host = parts.netloc.rpartition("@")
    user, sep, _ = userinfo.partition(":")
    shown = f"{user}:{MASK}" if sep else MASK
    return urlunsplit(parts._replace(netloc=f"{shown}@{host}"))


def public_options(options: Mapping[str, Any]) -> dict[str, Any]:
    """Backend options safe to store and show: keys dropped, URL credentials masked."""
    public: dict[str, Any] = {}
    for key, value in options.items():
        if key in SECRET_OPTIONS:
            continue
        if key in URL_OPTIONS and isinstance(value, str):
            value = redact_url(value)
        public[key] = value
    return public
