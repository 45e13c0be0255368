"""Explicit registries: ``register(name)`` and ``make(name, ...)``, no hidden globals."""

from __future__ import annotations

import difflib
from collections.abc import Callable, Iterator
from typing import Any, Generic, TypeVar

from signnav.errors import UnknownNameError

__all__ = ["Registry", "closest", "format_value", "join_spec", "parse_value", "split_spec"]

F = TypeVar("F", bound=Callable[..., object])


def parse_value(text: str) -> Any:
    """An option value from text: an int, a float, true/false, else the string itself."""
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text.lower(), text)


def split_spec(spec: str, what: str = "option") -> tuple[str, dict[str, Any]]:
    """A spec ``NAME[:KEY=VALUE]...`` as (name, options), for methods and backends alike:
    ``ours:query=every-step:alpha=0.8`` is ``("ours", {"query": "every-step", "alpha":
    0.8})``. Values that read as numbers or booleans become them (:func:`parse_value`);
    dashes in keys read as underscores. A key given twice (``alpha=0.5:alpha=0.6``, or
    ``max-labels`` and ``max_labels``) is a :class:`~signnav.errors.ConfigError`: which
    one was meant cannot be known."""
    from signnav.errors import ConfigError
    from signnav.secrets import public_spec

    name, *parts = spec.split(":")
    options: dict[str, Any] = {}
    for part in parts:
        key, sep, value = part.partition("=")
        if not sep or not key.strip():
            raise ConfigError(f"{what} must be KEY=VALUE, got {public_spec(':' + part)[1:]!r} "
                              f"in {public_spec(spec)!r}")
        key = key.strip().replace("-", "_")
        if key in options:
            raise ConfigError(f"{what} {key!r} is given twice in {public_spec(spec)!r}; give "
                              "it once")
        options[key] = parse_value(value.strip())
    return name, options


def format_value(value: Any) -> str:
    """An option value as :func:`parse_value` reads it back, in one spelling: ``0.50``
    and ``0.5`` are ``0.5``, a whole float is written without its ``.0``, booleans are
    ``true``/``false``."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    return repr(value) if isinstance(value, float) else str(value)


def join_spec(name: str, options: dict[str, Any]) -> str:
    """The one spelling of the spec ``name`` with ``options`` (keys sorted, values by
    :func:`format_value`), so that two specs of one method or backend compare equal."""
    return ":".join([name, *(f"{k}={format_value(v)}" for k, v in sorted(options.items()))])


def closest(name: str, candidates: list[str], n: int = 3) -> list[str]:
    """The candidates closest to ``name`` (for "did you mean" messages)."""
    return difflib.get_close_matches(name, candidates, n=n, cutoff=0.0)


class Registry(Generic[F]):
    """A named table of factories of one kind (policies, reasoners, environments)."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self._entries: dict[str, F] = {}

    def register(self, name: str) -> Callable[[F], F]:
        """Decorator registering ``factory`` under ``name``; a name is registered once."""

        def deco(factory: F) -> F:
            if name in self._entries:
                raise ValueError(f"{self.kind} {name!r} is already registered")
            self._entries[name] = factory
            return factory

        return deco

    def get(self, name: str) -> F:
        """The factory registered as ``name``; an unknown name lists the valid ones."""
        try:
            return self._entries[name]
        except KeyError:
            valid = ", ".join(sorted(self._entries))
            raise UnknownNameError(
                f"unknown {self.kind} {name!r}; choose one of: {valid}"
            ) from None

    def names(self) -> list[str]:
        return sorted(self._entries)

    def __contains__(self, name: object) -> bool:
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())
