"""``build_config``: every option table's one validator."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import pytest

from signnav.errors import ConfigError
from signnav.options import build_config


# -- 4. options ---------------------------------------------------------------------------
@dataclass(frozen=True, slots=True, kw_only=True)
class _Example:
    rate: float = 0.5
    count: int = 1
    on: bool = False
    mode: Literal["a", "b"] = "a"
    name: str | None = None


def test_build_config_converts_and_checks_every_field_type() -> None:
    got = build_config(_Example, {"rate": "0.25", "count": "3", "on": "true", "mode": "b",
                                  "name": "none"}, "x")
    assert got == _Example(rate=0.25, count=3, on=True, mode="b", name=None)
    assert build_config(_Example, {"count": 2.0, "name": 7}, "x") == _Example(count=2, name="7")
    for options, needle in [({"rate": "abc"}, "option 'rate' of x must be a number, got 'abc'"),
                            ({"rate": "nan"}, "must be a number"),
                            ({"count": "1.5"}, "must be a whole number"),
                            ({"count": True}, "must be a whole number"),
                            ({"on": "maybe"}, "must be true or false"),
                            ({"mode": "c"}, "must be one of a, b"),
                            ({"bogus": 1}, "unknown option 'bogus' for x; valid: count, mode")]:
        with pytest.raises(ConfigError, match=needle.replace("(", r"\(")):
            build_config(_Example, options, "x")

