"""Every method checks its options before any work, and converts them."""

from __future__ import annotations

import pytest

from signnav.errors import ConfigError
from signnav.policies import make_policy
from signnav.policies.base import split_method
from signnav.reasoning import make_reasoner


@pytest.mark.parametrize(("spec", "needle"), [
    ("ours:alpha=abc", "option 'alpha' of method 'ours' must be a number"),
    ("ours:steps_per_query=abc", "option 'steps_per_query' of method 'ours' must be a whole"),
    ("ours:query=sometimes", "must be one of every-step, on-new-information"),
    ("ours:alpha=2", "alpha must be in (0, 1)"),
    ("frontier:x=1", "unknown option 'x' for method 'frontier'; valid: none"),
    ("frontier-sampled:x=1", "unknown option 'x' for method 'frontier-sampled'"),
    ("oracle:x=1", "unknown option 'x' for method 'oracle'"),
    ("navgpt:x=1", "unknown option 'x' for method 'navgpt'; valid: history"),
    ("llm-only:history=lots", "option 'history' of method 'llm-only' must be a whole number"),
])
def test_every_method_checks_its_options(spec: str, needle: str) -> None:
    with pytest.raises(ConfigError, match=needle.replace("(", r"\(").replace(")", r"\)")):
        split_method(spec)  # before any work: where bench and run check a spec
        make_policy(spec)


def test_signnav_options_are_checked() -> None:
    with pytest.raises(ConfigError, match="option 'trust' of method 'signnav' must be"):
        make_policy("signnav:trust=abc", _setup())


def test_method_options_are_converted() -> None:
    assert split_method("ours:alpha=0.5:query=every-step") == \
        ("ours", {"alpha": 0.5, "query": "every-step"})
    assert make_policy("navgpt:history=3", _setup()).history_size == 3  # type: ignore[attr-defined]
    assert make_policy("navgpt", _setup()).history_size == 50  # type: ignore[attr-defined]


def _setup() -> object:
    from signnav.policies.base import PolicySetup

    return PolicySetup(reasoner=make_reasoner("rules"))

