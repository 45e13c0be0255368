"""Typed options for every plug-in: methods, backends, sensors, executors, robots.

A plug-in's options are a frozen, keyword-only dataclass. Each field may declare its range
and a line on what it does with :func:`option`::

    @dataclass(frozen=True, slots=True, kw_only=True)
    class ConfidenceConfig:
        alpha: float = option(0.9, gt=0, lt=1, doc="decay of the confidence grid")

        def __post_init__(self) -> None:
            check_fields(self)

``build_config(Config, options, what)`` checks option names against the fields, converts
each value to its field's type (``int``, ``float``, ``bool``, ``str``, ``Literal[...]``,
``X | None``) and checks the declared ranges, so ``ours:alpha=abc`` or ``--llm-option
max_retries=lots`` is one :class:`~signnav.errors.ConfigError` naming the option, what it
takes and what it got, never a ``TypeError`` deep in a run. A field whose type is itself
such a dataclass (``belief: BeliefParams``) lends its fields as options of the outer one
(``signnav:way_floor=0.3``). :func:`describe_options` lists them for people.
"""

from __future__ import annotations

import dataclasses
import math
import re
import types
import typing
from collections.abc import Iterable, Mapping
from functools import cache
from typing import Any, Literal, TypeVar, Union

from signnav.errors import ConfigError

__all__ = ["REQUIRED", "OptionInfo", "build_config", "check_fields", "check_options",
           "describe_options", "option", "option_names"]

T = TypeVar("T")

_TRUE = {"true", "yes", "on", "1"}
_FALSE = {"false", "no", "off", "0"}
_SHOWN = 60  # a value is echoed at most this long in a message


def option(default: T, *, doc: str = "", gt: float | None = None, ge: float | None = None,
           lt: float | None = None, le: float | None = None) -> T:
    """A dataclass field with a default, a line on what it does, and its range (checked
    by :func:`check_fields` and :func:`build_config`; ``None`` is always allowed for an
    optional field)."""
    bounds = {k: v for k, v in (("gt", gt), ("ge", ge), ("lt", lt), ("le", le)) if v is not None}
    field: T = dataclasses.field(default=default, metadata={"doc": doc, "bounds": bounds})
    return field


def _show(value: object) -> str:
    text = repr(value)
    return text if len(text) <= _SHOWN else text[: _SHOWN - 3] + "..."


@cache
def _hints(config_cls: type) -> dict[str, Any]:
    return typing.get_type_hints(config_cls)


def _nested(tp: Any) -> type | None:
    """The options dataclass ``tp`` names, if it is one."""
    return tp if isinstance(tp, type) and dataclasses.is_dataclass(tp) else None


@cache
def _options(config_cls: type) -> dict[str, tuple[str | None, dataclasses.Field[Any], Any]]:
    """Every option of ``config_cls``: name -> (nested field it lives in or ``None``, its
    field, its type). The outer class's own fields come first and win."""
    hints = _hints(config_cls)
    own: dict[str, tuple[str | None, dataclasses.Field[Any], Any]] = {
        f.name: (None, f, hints.get(f.name, Any)) for f in dataclasses.fields(config_cls)
        if f.init}
    out = dict(own)
    for name, (_, _f, tp) in own.items():
        inner = _nested(tp)
        if inner is not None:
            for key, (_, field, sub) in _options(inner).items():
                out.setdefault(key, (name, field, sub))
    return {k: v for k, v in out.items() if _nested(v[2]) is None}


def option_names(config_cls: type) -> list[str]:
    """The option names ``config_cls`` takes (nested ones included), sorted."""
    return sorted(_options(config_cls))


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


def _to_bool(value: Any) -> bool:
    if isinstance(value, bool):
        return value
    if isinstance(value, int) and value in (0, 1):
        return bool(value)
    if isinstance(value, str) and value.strip().lower() in _TRUE | _FALSE:
        return value.strip().lower() in _TRUE
    raise _Mismatch


def _to_int(value: Any) -> int:
    if isinstance(value, bool):
        raise _Mismatch
    if isinstance(value, int):
        return value
    if isinstance(value, float) and math.isfinite(value) and value.is_integer():
        return int(value)
    if not isinstance(value, str):
        raise _Mismatch
    try:
        return int(value.strip())
    except ValueError:
        raise _Mismatch from None


def _to_float(value: Any) -> float:
    if isinstance(value, bool):
        raise _Mismatch
    try:
        number = float(value.strip() if isinstance(value, str) else value)
    except (TypeError, ValueError, OverflowError):
        raise _Mismatch from None
    if not math.isfinite(number):
        raise _Mismatch
    return number


def _to_str(value: Any) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, int | float) and not isinstance(value, bool):
        return str(value)
    raise _Mismatch


_SCALARS: dict[Any, Any] = {bool: _to_bool, int: _to_int, float: _to_float, str: _to_str}


def _convert(value: Any, tp: Any) -> Any:
    origin = typing.get_origin(tp)
    if origin in (Union, types.UnionType):
        args = typing.get_args(tp)
        empty = value is None or (isinstance(value, str) and value.lower() in ("none", "null"))
        if empty and type(None) in args:
            return None
        for arg in (a for a in args if a is not type(None)):
            try:
                return _convert(value, arg)
            except _Mismatch:
                continue
        raise _Mismatch
    if origin is Literal:
        for choice in typing.get_args(tp):
            if value == choice or (isinstance(value, str | int | float)
                                   and not isinstance(value, bool) and str(value) == str(choice)):
                return choice
        raise _Mismatch
    if tp in _SCALARS:
        return _SCALARS[tp](value)
    if tp is Any or tp is object or (isinstance(tp, type) and isinstance(value, tp)):
        return value
    raise _Mismatch


_SYMBOL = {"gt": ">", "ge": ">=", "lt": "<", "le": "<="}


def _range_text(bounds: Mapping[str, float]) -> str:
    """``in (0, 1]``, ``>= 1`` and the like."""
    lo = [(k, v) for k, v in bounds.items() if k in ("gt", "ge")]
    hi = [(k, v) for k, v in bounds.items() if k in ("lt", "le")]
    if lo and hi:
        (lk, lv), (hk, hv) = lo[0], hi[0]
        return f"in {'(' if lk == 'gt' else '['}{lv:g}, {hv:g}{')' if hk == 'lt' else ']'}"
    return " and ".join(f"{_SYMBOL[k]} {v:g}" for k, v in bounds.items())


def _in_range(value: float, bounds: Mapping[str, float]) -> bool:
    # Compared as the number it is (Python compares an int with a float exactly): a
    # whole number too large for a float is still in or out of range, never an error.
    tests = {"gt": value > bounds.get("gt", -math.inf), "ge": value >= bounds.get("ge", -math.inf),
             "lt": value < bounds.get("lt", math.inf), "le": value <= bounds.get("le", math.inf)}
    return all(tests[k] for k in bounds)


def _check_range(name: str, value: Any, field: dataclasses.Field[Any], what: str) -> None:
    bounds = field.metadata.get("bounds") or {}
    if bounds and isinstance(value, int | float) and not isinstance(value, bool) \
            and not _in_range(value, bounds):
        of = f" of {what}" if what else ""
        raise ConfigError(f"option {name!r}{of} must be {_range_text(bounds)}, "
                          f"got {_show(value)}")


def check_fields(config: Any, what: str = "") -> None:
    """Raise a :class:`ConfigError` for the first field of ``config`` (a dataclass built
    directly) outside its declared range or not one of its ``Literal`` choices. Call it
    from ``__post_init__``."""
    cls: type = type(config)
    hints = _hints(cls)
    for field in dataclasses.fields(config):
        value = getattr(config, field.name)
        tp = hints.get(field.name, Any)
        if typing.get_origin(tp) is Literal and value not in typing.get_args(tp):
            of = f" of {what}" if what else ""
            raise ConfigError(f"option {field.name!r}{of} must be {_describe(tp)}, "
                              f"got {_show(value)}")
        _check_range(field.name, value, field, what)


def check_options(config_cls: type, options: Mapping[str, Any], what: str, *,
                  also: Iterable[str] = ()) -> dict[str, Any]:
    """``options`` checked and converted to ``config_cls``'s field types, and checked
    against the declared ranges (a new dict, in the order given).

    ``also`` names further valid options that the caller handles itself (they are
    listed in the message about an unknown one).
    """
    known = _options(config_cls)
    unknown = sorted(set(options) - set(known))
    if unknown:
        valid = ", ".join(sorted({*known, *also})) or "none"
        noun = "option" if len(unknown) == 1 else "options"
        raise ConfigError(f"unknown {noun} {', '.join(map(repr, unknown))} for {what}; "
                          f"valid: {valid}")
    converted: dict[str, Any] = {}
    for key, value in options.items():
        _, field, tp = known[key]
        try:
            converted[key] = _convert(value, tp)
        except _Mismatch:
            raise ConfigError(f"option {key!r} of {what} must be {_describe(tp)}, "
                              f"got {_show(value)}") from None
        _check_range(key, converted[key], field, what)
    return converted


def build_config(config_cls: type[T], options: Mapping[str, Any], what: str, *,
                 also: Iterable[str] = ()) -> T:
    """An instance of the dataclass ``config_cls`` from ``options``, checked.

    Unknown keys list the valid ones; each value is converted to its field's type and
    checked against its range; options of a nested options dataclass build it. A
    required field left out is a :class:`ConfigError` too. Every failure is one line.
    """
    if not dataclasses.is_dataclass(config_cls):
        raise TypeError(f"{config_cls!r} is not a dataclass")
    values = check_options(config_cls, options, what, also=also)
    known = _options(config_cls)
    top: dict[str, Any] = {k: v for k, v in values.items() if known[k][0] is None}
    hints = _hints(config_cls)
    for name in {known[k][0] for k in values} - {None}:
        assert name is not None
        inner = _nested(hints[name])
        assert inner is not None
        top[name] = build_config(inner, {k: v for k, v in values.items() if known[k][0] == name},
                                 what)
    missing = [f.name for f in dataclasses.fields(config_cls)
               if f.init and f.name not in top
               and f.default is dataclasses.MISSING
               and f.default_factory is dataclasses.MISSING]
    if missing:
        raise ConfigError(f"{what} needs option(s) {', '.join(missing)}")
    try:
        return config_cls(**top)
    except ConfigError:
        raise
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"{what}: {exc}") from None


#: The default of an option that must be given.
REQUIRED = "(required)"


@dataclasses.dataclass(frozen=True, slots=True)
class OptionInfo:
    """One option as ``signnav methods`` lists it."""

    name: str
    default: Any
    takes: str  # what values it takes ("a number in (0, 1)")
    doc: str


def _docstring_lines(config_cls: type) -> dict[str, str]:
    """``name: text`` entries of the ``Attributes:`` section of a Google-style docstring."""
    doc = config_cls.__doc__ or ""
    out: dict[str, str] = {}
    name = None
    for line in doc.split("Attributes:", 1)[1].splitlines() if "Attributes:" in doc else []:
        match = re.match(r"\s{4,8}(\w+(?:, \w+)*): (.*)", line)
        if match:
            names, text = match.groups()
            for n in names.split(", "):
                out[n] = text
            name = names
        elif name and line.strip():
            for n in name.split(", "):
                out[n] += " " + line.strip()
    return out


def describe_options(config_cls: type) -> list[OptionInfo]:
    """Every option of ``config_cls`` with its default, what it takes and a line on it."""
    infos = []
    docs: dict[str, str] = {}
    for cls in (config_cls, *filter(None, (_nested(t) for t in _hints(config_cls).values()))):
        docs = {**_docstring_lines(cls), **docs}
    for name, (_, field, tp) in _options(config_cls).items():
        default = field.default if field.default is not dataclasses.MISSING else REQUIRED
        bounds = field.metadata.get("bounds") or {}
        args = typing.get_args(tp)
        optional = typing.get_origin(tp) in (Union, types.UnionType) and type(None) in args
        inner = next((a for a in args if a is not type(None)), tp) if optional else tp
        takes = _describe(inner) + (f" {_range_text(bounds)}" if bounds else "") + \
            (", or none" if optional else "")
        doc = field.metadata.get("doc") or docs.get(name, "")
        infos.append(OptionInfo(name, default, takes, " ".join(doc.split())))
    return infos
