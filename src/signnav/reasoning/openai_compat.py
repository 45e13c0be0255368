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

The key is kept out of ``repr``, error messages, logs and the response cache. Answers
are structured with a JSON-schema ``response_format`` where the server accepts it
(``response_format="auto"`` falls back to ``json_object``, then to plain text, when the
server rejects it), then parsed and validated either way.
"""

from __future__ import annotations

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
)
from signnav.reasoning.prompts import Messages
from signnav.secrets import MASK, redact_url, url_secrets

__all__ = ["OpenAIOptions", "OpenAIReasoner"]

ResponseFormat = Literal["auto", "json_schema", "json_object", "text"]
_FORMATS: tuple[ResponseFormat, ...] = ("json_schema", "json_object", "text")
_NO_KEY = "sk-no-key-needed"  # local servers ignore the key but the SDK wants one
_KEY_VARIABLES = ("SIGNNAV_OPENAI_API_KEY", "OPENAI_API_KEY", "AZURE_OPENAI_API_KEY")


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
        sleep: Callable[[float], None] | None = None,
    ) -> None:
        super().__init__(config, **({"sleep": sleep} if sleep is not None else {}))
        self.__key = _Secret(api_key)
        # The key, any credentials inside the URLs and the keys in the environment are
        # cut from whatever this backend passes on: messages, answers (a server may echo
        # them), the cache.
        known = {os.environ.get(name, "") for name in _KEY_VARIABLES}
        self.__secrets = [_Secret(v) for v in sorted(
            {api_key, *url_secrets(base_url), *url_secrets(azure_endpoint), *known}
            - {"", _NO_KEY}, key=len, reverse=True)]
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
        for secret in self.__secrets:
            text = text.replace(secret.value, MASK)
        return text

    def _sdk(self) -> Any:
        if self._client is None:
            try:
                import openai
            except ImportError:
                raise PermanentError("the openai package is not installed; "
                                     "pip install 'signnav[openai]'") from None
            if self.azure_endpoint:
                self._client = openai.AzureOpenAI(
                    api_key=self.__key.value, azure_endpoint=self.azure_endpoint,
                    api_version=self.api_version or "2024-10-21", max_retries=0,
                    timeout=self.config.timeout_s)
            else:
                self._client = openai.OpenAI(api_key=self.__key.value, base_url=self.base_url,
                                             max_retries=0, timeout=self.config.timeout_s)
        return self._client

    def _complete(self, messages: Messages, schema: dict[str, Any], schema_name: str) -> \
            Completion:
        import openai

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
                response = client.chat.completions.create(**kwargs)
            except openai.APITimeoutError:
                raise TransientError(f"timed out after {self.config.timeout_s:g} s") from None
            except openai.APIConnectionError as exc:
                raise TransientError(f"cannot reach the server "
                                     f"({self._redact(str(exc))})") from None
            except openai.APIStatusError as exc:
                status = exc.status_code
                detail = self._redact(str(exc))[:200]
                if self.response_format == "auto" and self._format != "text" and (
                        status in (400, 422)
                        or (status == 500 and "response_format" in str(exc))):
                    # The server rejects this response_format (llama.cpp's server says
                    # so with a 500): try a plainer one, and remember it.
                    self._format = _FORMATS[_FORMATS.index(self._format) + 1]
                    continue
                if status in (408, 409, 429) or status >= 500:
                    raise TransientError(f"HTTP {status}: {detail}") from None
                raise PermanentError(f"HTTP {status}: {detail}") from None
            except (openai.OpenAIError, ValueError, TypeError, KeyError) as exc:
                # A 200 whose body is not a chat completion (HTML, bad JSON): an invalid
                # answer, asked again like any other.
                return Completion(text="", problem="the server's reply is not a chat "
                                  f"completion ({self._redact(str(exc))[:120]})")
            completion = _completion(response, self._redact)
            text, problem = self._redact(completion.text), self._redact(completion.problem)
            if (text, problem) != (completion.text, completion.problem):
                completion = Completion(text=text, prompt_tokens=completion.prompt_tokens,
                                        completion_tokens=completion.completion_tokens,
                                        problem=problem)
            return completion


def _completion(response: Any, redact: Callable[[str], str]) -> Completion:
    try:
        text = response.choices[0].message.content or ""
    except (AttributeError, IndexError, KeyError, TypeError):
        shown = redact(" ".join(str(response).split()))
        shown = shown if len(shown) <= 120 else shown[:117] + "..."
        return Completion(text="", problem="the server's reply is not a chat completion "
                          f"(no choices[0].message.content in {shown!r})")
    usage = getattr(response, "usage", None)
    prompt = getattr(usage, "prompt_tokens", 0) or 0
    completion = getattr(usage, "completion_tokens", 0) or 0
    return Completion(text=str(text), prompt_tokens=int(prompt), completion_tokens=int(completion))


@dataclass(frozen=True, slots=True, kw_only=True)
class OpenAIOptions:
    """The ``openai`` backend's own options (the rest are :class:`ChatConfig`'s)."""

    base_url: str | None = None
    api_key: str | None = None
    azure_endpoint: str | None = None
    api_version: str | None = None
    response_format: ResponseFormat = "auto"


_WHAT = "the openai backend"


@REASONERS.register("openai", config=backend_config(OpenAIOptions),
                    summary="any OpenAI-compatible chat-completions server (OpenAI, Azure, "
                            "vLLM, llama.cpp, Ollama); the key from OPENAI_API_KEY")
def _make_openai(**options: Any) -> OpenAIReasoner:
    own, opts = backend_options(OpenAIOptions, options, _WHAT)
    sleep = opts.pop("sleep", None)  # tests inject a clock
    base_url = own.base_url or _env("SIGNNAV_OPENAI_BASE_URL", "OPENAI_BASE_URL")
    azure = own.azure_endpoint or _env("AZURE_OPENAI_ENDPOINT")
    api_version = own.api_version or _env("OPENAI_API_VERSION")
    names = ("SIGNNAV_OPENAI_API_KEY", "AZURE_OPENAI_API_KEY", "OPENAI_API_KEY") if azure \
        else ("SIGNNAV_OPENAI_API_KEY", "OPENAI_API_KEY")
    api_key = own.api_key or _env(*names)
    if not api_key:
        if base_url is None or azure:
            raise ConfigError("the openai reasoner needs an API key: set OPENAI_API_KEY "
                              "(AZURE_OPENAI_API_KEY for Azure), or give --base-url for a "
                              "local server")
        api_key = _NO_KEY
    opts.setdefault("model", _env("SIGNNAV_OPENAI_MODEL", "OPENAI_MODEL") or "gpt-4o-mini")
    config = build_config(ChatConfig, opts, _WHAT, also=option_names(OpenAIOptions))
    return OpenAIReasoner(config, api_key=api_key, base_url=base_url,
                          azure_endpoint=azure, api_version=api_version,
                          response_format=own.response_format, sleep=sleep)
