"""One validator for every option table: method options and backend options.

``build_config(Config, options, what)`` checks option names against the fields of a
frozen dataclass and converts each value to the field's type (``int``, ``float``,
``bool``, ``str``, ``Literal[...]``, ``X | None``), so ``ours:alpha=abc`` or
``--llm-option max_retries=lots`` is one :class:`~signnav.errors.ConfigError` naming the
option, what it takes and what it got, never a ``TypeError`` deep in a run.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from collections.abc import Iterable, Mapping
from functools import cache
from typing import Any, Literal, TypeVar, Union

from signnav.errors import ConfigError

__all__ = ["build_config", "check_options", "option_names"]

T = TypeVar("T")

_TRUE = {"true", "yes", "on", "1"}
_FALSE = {"false", "no", "off", "0"}
_SHOWN = 60  # a value is echoed at most this long in a message


def _show(value: object) -> str:
    text = repr(value)
    return text if len(text) <= _SHOWN else text[: _SHOWN - 3] + "..."


@cache
def _hints(config_cls: type) -> dict[str, Any]:
    return typing.get_type_hints(config_cls)


def option_names(config_cls: type) -> list[str]:
    """The option names ``config_cls`` takes (its init fields), sorted."""
    return sorted(f.name for f in dataclasses.fields(config_cls) if f.init)


def _describe(tp: Any) -> str:
    origin = typing.get_origin(tp)
    if origin is Literal:
        return "one of " + ", ".join(str(a) for a in typing.get_args(tp))
    if origin in (Union, types.UnionType):
        return " or ".join("none" if a is type(None) else _describe(a)
                           for a in typing.get_args(tp))
    names = {int: "a whole number", float: "a number", bool: "true or false",
             str: "text"}
    return names.get(tp, getattr(tp, "__name__", str(tp)))


class _Mismatch(Exception):
    pass


def _convert(value: Any, tp: Any) -> Any:
    origin = typing.get_origin(tp)
    if origin in (Union, types.UnionType):
        args = typing.get_args(tp)
        empty = value is None or (isinstance(value, str) and value.lower() in ("none", "null"))
        if empty and type(None) in args:
            return None
        for arg in args:
            if arg is type(None):
                continue
            try:
                return _convert(value, arg)
            except _Mismatch:
                continue
        raise _Mismatch
    if origin is Literal:
        choices = typing.get_args(tp)
        for choice in choices:
            if value == choice or (isinstance(value, str | int | float)
                                   and not isinstance(value, bool) and str(value) == str(choice)):
                return choice
        raise _Mismatch
    if tp is bool:
        if isinstance(value, bool):
            return value
        if isinstance(value, int) and value in (0, 1):
            return bool(value)
        if isinstance(value, str) and value.strip().lower() in _TRUE | _FALSE:
            return value.strip().lower() in _TRUE
        raise _Mismatch
    if tp is int:
        if isinstance(value, bool):
            raise _Mismatch
        if isinstance(value, int):
            return value
        if isinstance(value, float) and math.isfinite(value) and value.is_integer():
            return int(value)
        if isinstance(value, str):
            try:
                return int(value.strip())
            except ValueError:
                raise _Mismatch from None
        raise _Mismatch
    if tp is float:
        if isinstance(value, bool):
            raise _Mismatch
        try:
            number = float(value.strip() if isinstance(value, str) else value)
        except (TypeError, ValueError, OverflowError):
            raise _Mismatch from None
        if not math.isfinite(number):
            raise _Mismatch
        return number
    if tp is str:
        if isinstance(value, str):
            return value
        if isinstance(value, int | float) and not isinstance(value, bool):
            return str(value)
        raise _Mismatch
    if tp is Any or tp is object:
        return value
    if isinstance(tp, type) and isinstance(value, tp):
        return value
    raise _Mismatch


def check_options(config_cls: type, options: Mapping[str, Any], what: str, *,
                  also: Iterable[str] = ()) -> dict[str, Any]:
    """``options`` checked and converted to ``config_cls``'s field types (a new dict).

    ``also`` names further valid options that the caller handles itself (they are
    listed in the message about an unknown one).
    """
    fields = {f.name: f for f in dataclasses.fields(config_cls) if f.init}
    unknown = sorted(set(options) - set(fields))
    if unknown:
        valid = ", ".join(sorted({*fields, *also})) or "none"
        noun = "option" if len(unknown) == 1 else "options"
        raise ConfigError(f"unknown {noun} {', '.join(map(repr, unknown))} for {what}; "
                          f"valid: {valid}")
    hints = _hints(config_cls)
    converted: dict[str, Any] = {}
    for key, value in options.items():
        tp = hints.get(key, Any)
        try:
            converted[key] = _convert(value, tp)
        except _Mismatch:
            raise ConfigError(f"option {key!r} of {what} must be {_describe(tp)}, "
                              f"got {_show(value)}") from None
    return converted


def build_config(config_cls: type[T], options: Mapping[str, Any], what: str, *,
                 also: Iterable[str] = ()) -> T:
    """An instance of the dataclass ``config_cls`` from ``options``, checked.

    Unknown keys list the valid ones; each value is converted to its field's type;
    the dataclass's own ``__post_init__`` checks (ranges) run as usual. A required
    field left out is a :class:`ConfigError` too. Every failure is one line.
    """
    if not dataclasses.is_dataclass(config_cls):
        raise TypeError(f"{config_cls!r} is not a dataclass")
    values = check_options(config_cls, options, what, also=also)
    missing = [f.name for f in dataclasses.fields(config_cls)
               if f.init and f.name not in values
               and f.default is dataclasses.MISSING
               and f.default_factory is dataclasses.MISSING]
    if missing:
        raise ConfigError(f"{what} needs option(s) {', '.join(missing)}")
    try:
        return config_cls(**values)
    except ConfigError:
        raise
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"{what}: {exc}") from None
