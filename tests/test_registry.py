"""One registry and one spec parser for every kind of plug-in."""

from __future__ import annotations

import sys
import types
from dataclasses import dataclass, field
from typing import Literal

import pytest

from signnav.errors import ConfigError, UnknownNameError
from signnav.options import REQUIRED, build_config, check_fields, describe_options, option
from signnav.registry import Registry, Spec, format_value, split_spec


@dataclass(frozen=True, slots=True, kw_only=True)
class Inner:
    """Inner knobs.

    Attributes:
        depth: How deep.
    """

    depth: int = option(2, ge=1)


@dataclass(frozen=True, slots=True, kw_only=True)
class Knobs:
    """Options of the test plug-in.

    Attributes:
        rate: How fast it goes, in (0, 1).
        mode: Which way.
    """

    rate: float = option(0.5, gt=0, lt=1)
    mode: Literal["a", "b"] = "a"
    inner: Inner = field(default_factory=Inner)

    def __post_init__(self) -> None:
        check_fields(self)


def _table() -> Registry[object]:
    table: Registry[object] = Registry("gadget")
    table.add("plain", lambda: "plain", summary="no options")
    table.add("tuned", lambda: "tuned", config=Knobs, summary="with knobs", needs=("x",))
    return table


def test_a_spec_is_parsed_once_into_a_typed_config() -> None:
    spec = _table().parse("tuned:rate=0.25:depth=3")
    assert spec == Spec("gadget", "tuned", {"rate": 0.25, "depth": 3},
                        Knobs(rate=0.25, inner=Inner(depth=3)))
    assert _table().parse(spec) is spec
    assert _table().parse("plain") == Spec("gadget", "plain")


@pytest.mark.parametrize(("text", "needle"), [
    ("nope", "unknown gadget 'nope'; choose one of: plain, tuned"),
    ("plain:x=1", "gadget 'plain' takes no options"),
    ("tuned:rate=2", "option 'rate' of gadget 'tuned' must be in (0, 1), got 2"),
    ("tuned:depth=0", "option 'depth' of gadget 'tuned' must be >= 1, got 0"),
    ("tuned:mode=c", "option 'mode' of gadget 'tuned' must be one of a, b"),
    ("tuned:rate=0.1:rate=0.2", "gadget option 'rate' is given twice in"),
    ("tuned:rate", "gadget option must be KEY=VALUE"),
    ("tuned:bogus=1", "unknown option 'bogus' for gadget 'tuned'; valid: depth, mode, rate"),
])
def test_every_mistake_is_one_clear_error(text: str, needle: str) -> None:
    with pytest.raises((ConfigError, UnknownNameError),
                       match=needle.replace("(", r"\(").replace(")", r"\)")):
        _table().parse(text)


def test_the_canonical_text_is_one_name_for_one_plugin() -> None:
    table = _table()
    assert table.parse("tuned:rate=0.50").text == table.parse("tuned:rate=.5").text == \
        "tuned:rate=0.5"
    assert table.parse("tuned:mode=b:rate=0.5").text == "tuned:mode=b:rate=0.5"  # as given
    assert [format_value(v) for v in (1.0, 0.1, True, None, "x", 3)] == \
        ["1", "0.1", "true", "none", "x", "3"]
    assert split_spec("a:b-c=1") == ("a", {"b_c": 1})


def test_a_name_is_registered_once() -> None:
    with pytest.raises(ValueError, match="already registered"):
        _table().add("plain", lambda: None)


def test_direct_construction_checks_ranges_and_choices_too() -> None:
    with pytest.raises(ConfigError, match="option 'rate' must be in"):
        Knobs(rate=1.0)
    with pytest.raises(ConfigError, match="option 'mode' must be one of a, b"):
        Knobs(mode="c")  # type: ignore[arg-type]
    assert build_config(Knobs, {"depth": "4"}, "x") == Knobs(inner=Inner(depth=4))


def test_options_are_described_for_people() -> None:
    infos = {o.name: o for o in describe_options(Knobs)}
    assert list(infos) == ["rate", "mode", "depth"]
    assert (infos["rate"].default, infos["rate"].takes) == (0.5, "a number in (0, 1)")
    assert infos["rate"].doc == "How fast it goes, in (0, 1)."
    assert infos["depth"].doc == "How deep." and infos["mode"].takes == "one of a, b"

    @dataclass(frozen=True)
    class Needs:
        name: str

    assert describe_options(Needs)[0].default is REQUIRED


def test_plugins_outside_signnav_register_through_entry_points(
        monkeypatch: pytest.MonkeyPatch) -> None:
    table: Registry[object] = Registry("gadget", entry_points="signnav.test-gadgets")
    module = types.ModuleType("fake_gadgets")
    module.register = lambda: table.add("outside", lambda: "outside")  # type: ignore[attr-defined]

    class Point:
        name, value = "outside", "fake_gadgets:register"

        def load(self) -> object:
            return module.register()  # type: ignore[attr-defined]

    import importlib.metadata as metadata

    monkeypatch.setitem(sys.modules, "fake_gadgets", module)
    monkeypatch.setattr(metadata, "entry_points",
                        lambda group: [Point()] if group == "signnav.test-gadgets" else [])
    assert table.names() == ["outside"]
    assert table.get("outside")() == "outside"
