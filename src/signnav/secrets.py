"""Credentials in option tables, specs and URLs: what must never be written, printed or
sent anywhere the user did not send it.

An API key may reach signnav as an option (``--llm-option api_key=...``), inside a
backend spec (``--llm openai:api_key=...``), inside a URL (``http://user:KEY@host/v1``)
or from the environment. Three rules, each written once here:

* **What is stored or shown** of an option table is :func:`public_options`, of a spec
  :func:`public_spec`: keys dropped, URL credentials masked.
* **What is printed** passes a :class:`Redactor` of every secret known, which finds a
  secret however it is written: plain, JSON-escaped (``\\u0073k-...``), URL-encoded
  (``%73k-...``), HTML-escaped (``&#115;k-...``), or any mix.
* **Where a key goes**: settings read from a file someone may have handed over (a
  results folder's ``bench.json``, a robot config) never pair the user's own key (from
  the environment or the command line) with an endpoint the file names:
  :func:`withhold_user_key` gives such settings no key but their own.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Mapping
from typing import Any
from urllib.parse import SplitResult, urlsplit, urlunsplit

__all__ = ["KEY_VARIABLES", "MASK", "NO_KEY", "SECRET_OPTIONS", "URL_OPTIONS", "Redactor",
           "argv_secrets", "environment_secrets", "public_options", "public_spec",
           "redact_url", "url_secrets", "withhold_user_key"]

MASK = "***"
SECRET_OPTIONS = frozenset({"api_key"})
URL_OPTIONS = frozenset({"base_url", "azure_endpoint"})
#: What a backend sends when it has no key for a server (local servers ignore it; the
#: SDK wants one): never a secret.
NO_KEY = "sk-no-key-needed"
#: Environment variables that hold a key or password signnav may read.
KEY_VARIABLES = ("SIGNNAV_OPENAI_API_KEY", "OPENAI_API_KEY", "AZURE_OPENAI_API_KEY",
                 "OPENAI_ADMIN_KEY", "BOSDYN_CLIENT_PASSWORD")
#: Environment variables that hold an endpoint (which may carry ``user:password@``).
URL_VARIABLES = ("SIGNNAV_OPENAI_BASE_URL", "OPENAI_BASE_URL", "AZURE_OPENAI_ENDPOINT")
_SHORTEST = 6  # a "secret" shorter than this is no key; masking it would mask words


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
    netloc = parts.netloc if parts is not None else url.partition("://")[2].partition("/")[0]
    if "@" not in netloc:
        return []
    userinfo = netloc.rpartition("@")[0]
    user, _, password = userinfo.partition(":")
    # ``http://KEY@host`` carries the key as the user name.
    from urllib.parse import unquote

    found = [s for s in (password or user, userinfo) if s]
    return found + [unquote(s) for s in found if unquote(s) != s]


def redact_url(url: str) -> str:
    """``url`` with the credentials of its ``user:password@`` part masked."""
    parts = _split(url)
    if parts is None:
        return _USERINFO.sub(f"//{MASK}@", url)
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


_SPEC_KEY = re.compile(r":\s*api[_-]key\s*=[^:]*", re.IGNORECASE)
_USERINFO = re.compile(r"//[^/@\s]*@")


def public_spec(spec: str) -> str:
    """A backend spec (``openai:api_key=sk-...:model=m``) safe to store and show: its
    ``api_key`` part dropped, any URL credentials in it masked. Done on the text, so a
    spec that does not even parse is safe to put in an error message."""
    return _USERINFO.sub(f"//{MASK}@", _SPEC_KEY.sub("", spec))


def withhold_user_key(options: Mapping[str, Any]) -> dict[str, Any]:
    """Backend options read from a file someone else may have written, made safe to use.

    When they name an endpoint (``base_url``, ``azure_endpoint``) but no key of their
    own, the backend is given :data:`NO_KEY`, so that it does not fall back on the
    user's key (``OPENAI_API_KEY``...) and send it to a server the file chose. A local
    server works as before; one that wants a key says so (HTTP 401), and the user names
    the endpoint themselves (``--base-url``, ``SIGNNAV_OPENAI_BASE_URL``).
    """
    out = dict(options)
    if any(k in out for k in URL_OPTIONS) and not any(out.get(k) for k in SECRET_OPTIONS):
        out["api_key"] = NO_KEY
    return out


def environment_secrets(environ: Mapping[str, str] | None = None) -> list[str]:
    """The keys and URL passwords the environment holds for signnav."""
    env = os.environ if environ is None else environ
    found = [env[name] for name in KEY_VARIABLES if env.get(name)]
    for name in URL_VARIABLES:
        found += url_secrets(env.get(name))
    return found


_ARG_KEY = re.compile(r"api[_-]key\s*=\s*([^:\s]+)", re.IGNORECASE)


def argv_secrets(argv: Iterable[str]) -> list[str]:
    """The keys and URL passwords a command line carries: ``--api-key KEY``,
    ``api_key=KEY`` anywhere (``--llm-option``, an inline spec) and ``user:pass@`` in
    any URL."""
    args = list(argv)
    found: list[str] = []
    for i, arg in enumerate(args):
        if arg == "--api-key" and i + 1 < len(args):
            found.append(args[i + 1])
        elif arg.startswith("--api-key="):
            found.append(arg.partition("=")[2])
        found += _ARG_KEY.findall(arg)
        if "@" in arg:
            for part in re.findall(r"\w+://[^\s]+", arg):
                found += url_secrets(part)
    return found


def _char(c: str) -> str:
    """Every way one character of a secret may be written in text signnav passes on."""
    code = ord(c)
    forms = [re.escape(c), rf"\\u{code:04x}", rf"\\x{code:02x}", f"%{code:02x}",
             f"&#{code};", f"&#x{code:x};", f"&#x{code:02x};"]
    if not c.isalnum():
        forms.append(rf"\\{re.escape(c)}")  # JSON's \/ and friends
    return "(?:" + "|".join(dict.fromkeys(forms)) + ")"


class Redactor:
    """Masks secrets in text, in every form JSON, URLs and HTML may write them.

    ``Redactor(["sk-abc123"])("got \\u0073k-abc123")`` is ``"got ***"``. Secrets
    shorter than six characters are ignored (they are no keys, and masking them would
    mask words); :data:`NO_KEY` is no secret.
    """

    def __init__(self, secrets: Iterable[str]) -> None:
        unique = sorted({s for s in secrets if len(s) >= _SHORTEST and s != NO_KEY},
                        key=len, reverse=True)
        self.secrets = tuple(unique)
        self._pattern = re.compile("|".join("".join(_char(c) for c in s) for s in unique),
                                   re.IGNORECASE) if unique else None

    def __bool__(self) -> bool:
        return self._pattern is not None

    def __call__(self, text: str) -> str:
        if self._pattern is None or not text:
            return text
        return self._pattern.sub(MASK, text)
