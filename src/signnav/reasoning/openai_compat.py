"""``openai``: any OpenAI-compatible chat-completions server, via the official SDK.

OpenAI, Azure OpenAI, and local servers (vLLM, llama.cpp's server, Ollama's OpenAI
endpoint, LM Studio). Settings come from keyword arguments (the CLI's flags) or the
environment:

====================  ==============================================================
option                environment (first one set wins)
====================  ==============================================================
``base_url``          ``SIGNNAV_OPENAI_BASE_URL``, ``OPENAI_BASE_URL``
``api_key``           ``SIGNNAV_OPENAI_API_KEY``, ``OPENAI_API_KEY``
                      (``AZURE_OPENAI_API_KEY`` with Azure)
``model``             ``SIGNNAV_OPENAI_MODEL``, ``OPENAI_MODEL`` (default gpt-4o-mini)
``azure_endpoint``    ``AZURE_OPENAI_ENDPOINT`` (then ``model`` is the deployment)
``api_version``       ``OPENAI_API_VERSION`` (Azure only; default 2024-10-21)
====================  ==============================================================

A URL that does not parse, or is not ``http(s)://HOST``, is a one-line error naming
the option or the variable it came from. The key is kept out of ``repr``, error
messages, logs and the response cache, and is masked in whatever the server sends back
(however escaped). Answers are structured with a JSON-schema ``response_format`` where
the server accepts it (``response_format="auto"`` falls back to ``json_object``, then to
plain text, when the server rejects it), then parsed and validated either way.

Every reply is read through :mod:`signnav.reasoning.http`: within ``timeout_s`` in all
(a deadline, whatever the server trickles), at most ``max_response_bytes`` on the wire
and once decompressed, nested at most 128 deep, and no redirect followed; it is then
validated at the edge (:func:`~signnav.reasoning.chat.completion_of`).
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal

from signnav.errors import ConfigError
from signnav.options import build_config, option_names
from signnav.reasoning.base import REASONERS
from signnav.reasoning.chat import (
    ChatConfig,
    ChatReasoner,
    Completion,
    PermanentError,
    TransientError,
    backend_config,
    backend_options,
    completion_of,
)
from signnav.reasoning.prompts import Messages
from signnav.secrets import NO_KEY, Redactor, environment_secrets, redact_url, url_secrets

__all__ = ["OpenAIOptions", "OpenAIReasoner"]

ResponseFormat = Literal["auto", "json_schema", "json_object", "text"]
_FORMATS: tuple[ResponseFormat, ...] = ("json_schema", "json_object", "text")


class _Secret:
    """A string that does not show itself in repr, str or vars()."""

    __slots__ = ("value",)

    def __init__(self, value: str) -> None:
        self.value = value

    def __repr__(self) -> str:
        return "<secret>"

    __str__ = __repr__


def _env(*names: str) -> str | None:
    for name in names:
        value = os.environ.get(name)
        if value:
            return value
    return None


class OpenAIReasoner(ChatReasoner):
    """A reasoner backed by an OpenAI-compatible chat-completions endpoint."""

    backend = "openai"

    def __init__(
        self,
        config: ChatConfig,
        *,
        api_key: str,
        base_url: str | None = None,
        azure_endpoint: str | None = None,
        api_version: str | None = None,
        response_format: ResponseFormat = "auto",
        max_response_bytes: int | None = None,
        sleep: Callable[[float], None] | None = None,
    ) -> None:
        super().__init__(config, **({"sleep": sleep} if sleep is not None else {}))
        self.__key = _Secret(api_key)
        # The key, any credentials inside the URLs and the keys in the environment are
        # cut from whatever this backend passes on: messages, answers (a server may echo
        # them, escaped or not), the cache.
        self.__redactor = Redactor([api_key, *url_secrets(base_url),
                                    *url_secrets(azure_endpoint), *environment_secrets()])
        from signnav.reasoning.http import MAX_RESPONSE_BYTES, ResponseLimits

        # (The HTTP layer is imported here, not with the module: no backend loads its
        # client until it is built.)
        self.limits = ResponseLimits(deadline_s=config.timeout_s,
                                     max_bytes=max_response_bytes or MAX_RESPONSE_BYTES)
        self.base_url = base_url
        self.azure_endpoint = azure_endpoint
        self.api_version = api_version
        self.response_format = response_format
        self._format: ResponseFormat = "json_schema" if response_format == "auto" \
            else response_format
        self._client: Any = None

    def __repr__(self) -> str:
        where = redact_url(self.azure_endpoint or self.base_url or "api.openai.com")
        return f"OpenAIReasoner(model={self.config.model!r}, endpoint={where!r})"

    def _cache_identity(self) -> dict[str, Any]:
        endpoint = self.azure_endpoint or self.base_url
        return {**super()._cache_identity(),
                "endpoint": redact_url(endpoint) if endpoint else endpoint}

    def _redact(self, text: str) -> str:
        return self.__redactor(text)

    def _sdk(self) -> Any:
        if self._client is None:
            try:
                import openai
            except ImportError:
                raise PermanentError("the openai package is not installed; "
                                     "pip install 'signnav[openai]'") from None
            from signnav.reasoning.http import bounded_client

            http = bounded_client(self.limits)
            if self.azure_endpoint:
                self._client = openai.AzureOpenAI(
                    api_key=self.__key.value, azure_endpoint=self.azure_endpoint,
                    api_version=self.api_version or "2024-10-21", max_retries=0,
                    timeout=self.config.timeout_s, http_client=http)
            else:
                self._client = openai.OpenAI(api_key=self.__key.value, base_url=self.base_url,
                                             max_retries=0, timeout=self.config.timeout_s,
                                             http_client=http)
        return self._client

    def _no_key_sent(self) -> str:
        """What to do when a server wants a key this backend did not send."""
        if self.__key.value != NO_KEY:
            return ""
        return ("; signnav sent it no key: set OPENAI_API_KEY, and name the server "
                "yourself (--base-url or SIGNNAV_OPENAI_BASE_URL): a key never goes to a "
                "URL read from a results folder or a config file")

    def _complete(self, messages: Messages, schema: dict[str, Any], schema_name: str) -> \
            Completion:
        import openai

        from signnav.reasoning.http import ResponseRefused

        client = self._sdk()
        while True:
            kwargs: dict[str, Any] = {
                "model": self.config.model, "messages": messages,
                "temperature": self.config.temperature, "max_tokens": self.config.max_tokens,
                "timeout": self.config.timeout_s,
            }
            if self._format == "json_schema":
                kwargs["response_format"] = {"type": "json_schema", "json_schema": {
                    "name": schema_name, "schema": schema, "strict": False}}
            elif self._format == "json_object":
                # "schema" is llama.cpp's extension (a grammar from the schema); servers
                # that refuse it send us on to plain text.
                kwargs["response_format"] = {"type": "json_object", "schema": schema}
            try:
                raw = client.chat.completions.with_raw_response.create(**kwargs)
                body = raw.http_response.content
            except ResponseRefused as exc:
                return Completion(text="", problem=self._redact(str(exc)))
            except openai.APITimeoutError:
                raise TransientError("timed out: no complete reply within the "
                                     f"{self.config.timeout_s:g} s deadline") from None
            except openai.APIConnectionError as exc:
                raise TransientError(f"cannot reach the server "
                                     f"({self._redact(str(exc))})") from None
            except openai.APIStatusError as exc:
                status = exc.status_code
                detail = self._redact(" ".join(str(exc).split()))[:200]
                if 300 <= status < 400:
                    where = redact_url(exc.response.headers.get("location", "elsewhere"))
                    raise PermanentError(f"HTTP {status}: the server redirects to "
                                         f"{self._redact(where)[:120]}; signnav follows no "
                                         "redirect (a key goes only to the URL you gave): "
                                         "give that URL as --base-url") from None
                if self.response_format == "auto" and self._format != "text" and (
                        status in (400, 422)
                        or (status == 500 and "response_format" in str(exc))):
                    # The server rejects this response_format (llama.cpp's server says
                    # so with a 500): try a plainer one, and remember it.
                    self._format = _FORMATS[_FORMATS.index(self._format) + 1]
                    continue
                if status in (408, 409, 429) or status >= 500:
                    raise TransientError(f"HTTP {status}: {detail}") from None
                more = self._no_key_sent() if status in (401, 403) else ""
                raise PermanentError(f"HTTP {status}: {detail}{more}") from None
            except (openai.OpenAIError, ValueError, TypeError, KeyError) as exc:
                # A 200 whose body is not a chat completion (HTML, bad JSON): an invalid
                # answer, asked again like any other.
                return Completion(text="", problem="the server's reply is not a chat "
                                  f"completion ({self._redact(str(exc))[:120]})")
            completion = completion_of(body)
            return dataclasses.replace(completion, text=self._redact(completion.text),
                                       problem=self._redact(completion.problem))


@dataclass(frozen=True, slots=True, kw_only=True)
class OpenAIOptions:
    """The ``openai`` backend's own options (the rest are :class:`ChatConfig`'s)."""

    base_url: str | None = None
    api_key: str | None = None
    azure_endpoint: str | None = None
    api_version: str | None = None
    response_format: ResponseFormat = "auto"
    max_response_bytes: int | None = None  # bytes of a reply read; None: 2,000,000


_WHAT = "the openai backend"


@REASONERS.register("openai", config=backend_config(OpenAIOptions),
                    summary="any OpenAI-compatible chat-completions server (OpenAI, Azure, "
                            "vLLM, llama.cpp, Ollama); the key from OPENAI_API_KEY")
def _make_openai(**options: Any) -> OpenAIReasoner:
    own, opts = backend_options(OpenAIOptions, options, _WHAT)
    sleep = opts.pop("sleep", None)  # tests inject a clock
    base_url = _url(own.base_url, "option 'base_url' (--base-url)",
                    "SIGNNAV_OPENAI_BASE_URL", "OPENAI_BASE_URL")
    azure = _url(own.azure_endpoint, "option 'azure_endpoint'", "AZURE_OPENAI_ENDPOINT")
    api_version = own.api_version or _env("OPENAI_API_VERSION")
    names = ("SIGNNAV_OPENAI_API_KEY", "AZURE_OPENAI_API_KEY", "OPENAI_API_KEY") if azure \
        else ("SIGNNAV_OPENAI_API_KEY", "OPENAI_API_KEY")
    api_key = own.api_key or _env(*names)
    if not api_key:
        if base_url is None or azure:
            raise ConfigError("the openai reasoner needs an API key: set OPENAI_API_KEY "
                              "(AZURE_OPENAI_API_KEY for Azure), or give --base-url for a "
                              "local server")
        api_key = NO_KEY
    opts.setdefault("model", _env("SIGNNAV_OPENAI_MODEL", "OPENAI_MODEL") or "gpt-4o-mini")
    config = build_config(ChatConfig, opts, _WHAT, also=option_names(OpenAIOptions))
    return OpenAIReasoner(config, api_key=api_key, base_url=base_url,
                          azure_endpoint=azure, api_version=api_version,
                          response_format=own.response_format,
                          max_response_bytes=own.max_response_bytes, sleep=sleep)


def _url(given: str | None, what: str, *variables: str) -> str | None:
    """The endpoint given, else the first of ``variables`` set, checked where it enters:
    a one-line error names the option or the variable."""
    from signnav.reasoning.http import check_url

    if given:
        return check_url(given, what)
    for name in variables:
        value = os.environ.get(name)
        if value:
            return check_url(value, f"${name}")
    return None
