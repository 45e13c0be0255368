"""Explicit registries: one for each kind of plug-in (methods, reasoning backends, sensors,
executors, robots, building layouts), one registration each, one spec parser for all.

A plug-in registers once, with its name, its options dataclass (fields, types and ranges:
:mod:`signnav.options`), a line for people and what it needs::

    @METHODS.register("ours", config=ConfidenceConfig, needs=("reasoner",),
                      summary="the paper's confidence grid")
    def _make(setup: PolicySetup, config: ConfidenceConfig) -> Policy: ...

A spec string ``NAME[:KEY=VALUE]...`` is parsed once, by :meth:`Registry.parse`, into a
typed :class:`Spec` (the name, the options converted, the config built) that is passed
down; :attr:`Spec.text` is its one canonical spelling (``ours:alpha=0.50`` and
``ours:alpha=0.5`` are the same method, ``ours:alpha=0.5``).
"""

from __future__ import annotations

import dataclasses
import difflib
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any, Generic, TypeVar

from signnav.errors import ConfigError, UnknownNameError
from signnav.secrets import public_spec

__all__ = ["Entry", "Registry", "Spec", "closest", "format_value", "parse_value", "split_spec"]

F = TypeVar("F", bound=Callable[..., object])


def parse_value(text: str) -> Any:
    """An option value from text: an int, a float, true/false, else the string itself."""
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text.lower(), text)


def format_value(value: Any) -> str:
    """An option value as a spec writes it: ``0.5`` (never ``0.50``), ``1`` for ``1.0``,
    ``true``/``false``, ``none``."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "none"
    if isinstance(value, float):
        text = repr(value)
        return text[:-2] if text.endswith(".0") else text
    return str(value)


def split_spec(spec: str, what: str = "option") -> tuple[str, dict[str, Any]]:
    """A spec ``NAME[:KEY=VALUE]...`` as (name, options), for every kind of plug-in:
    ``ours:query=every-step:alpha=0.8`` is ``("ours", {"query": "every-step", "alpha":
    0.8})``. Values that read as numbers or booleans become them (:func:`parse_value`);
    dashes in keys read as underscores; a key given twice is an error."""
    name, *parts = spec.split(":")
    options: dict[str, Any] = {}
    for part in parts:
        key, sep, value = part.partition("=")
        if not sep or not key.strip():
            raise ConfigError(f"{what} must be KEY=VALUE, got {public_spec(':' + part)[1:]!r} "
                              f"in {public_spec(spec)!r}")
        key = key.strip().replace("-", "_")
        if key in options:
            raise ConfigError(f"{what} {key!r} is given twice in {public_spec(spec)!r}")
        options[key] = parse_value(value.strip())
    return name.strip(), options


def closest(name: str, candidates: list[str], n: int = 3) -> list[str]:
    """The candidates closest to ``name`` (for "did you mean" messages)."""
    return difflib.get_close_matches(name, candidates, n=n, cutoff=0.0)


@dataclass(frozen=True, slots=True)
class Entry(Generic[F]):
    """One registered plug-in.

    Attributes:
        name: What specs call it.
        factory: What builds it (its arguments depend on the kind of plug-in).
        config: Its options dataclass (fields, types, ranges, docs), or ``None``.
        summary: One line for people (``signnav methods``).
        needs: What it must be given: ``"reasoner"`` (a method that asks one),
            ``"reader"`` (a method that reads signs itself), ``"ground_truth"`` (the
            oracle), ...
    """

    name: str
    factory: F
    config: type | None = None
    summary: str = ""
    needs: frozenset[str] = frozenset()


@dataclass(frozen=True, slots=True)
class Spec:
    """A spec string parsed: which plug-in, with which options.

    Attributes:
        kind: The registry's kind ("method", "reasoner", ...).
        name: The plug-in's name.
        options: The options the spec gave, converted to their types, in its order.
        config: The plug-in's options dataclass built from them (``None`` when it has
            none, or when the spec was only checked).
    """

    kind: str
    name: str
    options: Mapping[str, Any] = field(default_factory=dict)
    config: Any = None

    @property
    def text(self) -> str:
        """The canonical spelling: the name, then each option as given, in canonical form."""
        return ":".join([self.name, *(f"{k}={format_value(v)}" for k, v in self.options.items())])

    def __str__(self) -> str:
        return self.text


class Registry(Generic[F]):
    """A named table of plug-ins of one kind. ``what`` names one in messages: ``{name}``
    is replaced by its name (``"method {name!r}"`` -> ``method 'ours'``)."""

    def __init__(self, kind: str, what: str = "{kind} {name!r}", *,
                 entry_points: str | None = None) -> None:
        self.kind = kind
        self._what = what
        self._entries: dict[str, Entry[F]] = {}
        self._group = entry_points
        self._discovered = entry_points is None

    def _discover(self) -> None:
        """Import the modules that packages outside signnav name in this registry's
        entry-point group (each registers its plug-ins on import), once, when a name is
        first looked up or listed."""
        if self._discovered:
            return
        self._discovered = True
        from importlib.metadata import entry_points

        for point in entry_points(group=self._group or ""):
            try:
                point.load()
            except Exception as exc:  # a broken plug-in is one line, not a traceback
                raise ConfigError(f"the {self.kind} plug-in {point.name!r} ({point.value}) "
                                  f"cannot be loaded: {type(exc).__name__}: {exc}") from None

    def describe(self, name: str) -> str:
        """How messages name the plug-in ``name``."""
        return self._what.format(kind=self.kind, name=name)

    def add(self, name: str, factory: F, *, config: type | None = None, summary: str = "",
            needs: Iterable[str] = ()) -> F:
        """Register ``factory`` as ``name``; a name is registered once."""
        if name in self._entries:
            raise ValueError(f"{self.kind} {name!r} is already registered")
        if config is not None and not dataclasses.is_dataclass(config):
            raise TypeError(f"the config of {self.kind} {name!r} is not a dataclass")
        self._entries[name] = Entry(name, factory, config, summary, frozenset(needs))
        return factory

    def register(self, name: str, *, config: type | None = None, summary: str = "",
                 needs: Iterable[str] = ()) -> Callable[[F], F]:
        """Decorator form of :meth:`add`."""

        def deco(factory: F) -> F:
            return self.add(name, factory, config=config, summary=summary, needs=needs)

        return deco

    def entry(self, name: str) -> Entry[F]:
        """The entry registered as ``name``; an unknown name lists the valid ones."""
        if name not in self._entries:
            self._discover()
        try:
            return self._entries[name]
        except KeyError:
            valid = ", ".join(sorted(self._entries))
            raise UnknownNameError(
                f"unknown {self.kind} {name!r}; choose one of: {valid}"
            ) from None

    def get(self, name: str) -> F:
        """The factory registered as ``name``; an unknown name lists the valid ones."""
        return self.entry(name).factory

    def parse(self, spec: str | Spec, *, build: bool = True, **options: Any) -> Spec:
        """``spec`` (``NAME[:KEY=VALUE]...``) checked against its plug-in: the name must be
        registered, each option one of its config's, of the right type and in range.
        ``options`` are further options given apart from the spec (keyword arguments,
        ``--llm-option``); the spec's win only where both give one. With ``build`` the
        config dataclass is built too (its own checks run)."""
        from signnav.options import build_config, check_options

        if isinstance(spec, Spec):
            return spec
        name, given = split_spec(spec, f"{self.kind} option")
        entry = self.entry(name)
        what = self.describe(name)
        if entry.config is None:
            if given or options:
                raise ConfigError(f"{what} takes no options (got "
                                  f"{', '.join(sorted({*given, *options}))})")
            return Spec(self.kind, name)
        converted = check_options(entry.config, given, what)
        if not build:
            check_options(entry.config, options, what)
            return Spec(self.kind, name, converted)
        config: Any = build_config(entry.config, {**options, **converted}, what)
        return Spec(self.kind, name, converted, config)

    def entries(self) -> list[Entry[F]]:
        return [self._entries[n] for n in self.names()]

    def names(self) -> list[str]:
        self._discover()
        return sorted(self._entries)

    def __contains__(self, name: object) -> bool:
        if name not in self._entries:
            self._discover()
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())
