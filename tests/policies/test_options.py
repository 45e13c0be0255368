"""Every method checks its options before any work, converts them, and has one name."""

from __future__ import annotations

import pytest

from signnav.errors import ConfigError
from signnav.policies import PolicySetup, make_policy, method_spec
from signnav.policies.belief import BeliefParams
from signnav.policies.signnav_method import SignnavConfig
from signnav.reasoning import make_reasoner


@pytest.mark.parametrize(("spec", "needle"), [
    ("ours:alpha=abc", "option 'alpha' of method 'ours' must be a number"),
    ("ours:steps_per_query=abc", "option 'steps_per_query' of method 'ours' must be a whole"),
    ("ours:query=sometimes", "must be one of every-step, on-new-information"),
    ("ours:alpha=2", "option 'alpha' of method 'ours' must be in (0, 1), got 2"),
    ("ours:new_rooms=0", "option 'new_rooms' of method 'ours' must be >= 1, got 0"),
    ("signnav:trust=1.5", "option 'trust' of method 'signnav' must be in (0, 1], got 1.5"),
    ("signnav:way_floor=-1", "option 'way_floor' of method 'signnav' must be >= 0"),
    ("frontier:x=1", "unknown option 'x' for method 'frontier'; valid: none"),
    ("frontier-sampled:x=1", "unknown option 'x' for method 'frontier-sampled'"),
    ("oracle:x=1", "unknown option 'x' for method 'oracle'"),
    ("navgpt:x=1", "unknown option 'x' for method 'navgpt'; valid: history"),
    ("llm-only:history=lots", "option 'history' of method 'llm-only' must be a whole number"),
    ("llm-only:history=-1", "option 'history' of method 'llm-only' must be >= 0"),
    ("ours:alpha=0.5:alpha=0.6", "method option 'alpha' is given twice in"),
])
def test_every_method_checks_its_options(spec: str, needle: str) -> None:
    with pytest.raises(ConfigError, match=needle.replace("(", r"\(").replace(")", r"\)")):
        method_spec(spec)  # before any work: where bench and run check a spec
    with pytest.raises(ConfigError):
        make_policy(spec, _setup())


def test_a_range_is_checked_when_a_config_is_built_directly() -> None:
    with pytest.raises(ConfigError, match=r"option 'max_questions' must be >= 1, got 0"):
        SignnavConfig(max_questions=0)
    with pytest.raises(ConfigError, match=r"option 'sign_outside' must be in \(0, 1\]"):
        BeliefParams(sign_outside=0.0)


def test_signnav_options_are_checked() -> None:
    with pytest.raises(ConfigError, match="option 'trust' of method 'signnav' must be"):
        make_policy("signnav:trust=abc", _setup())


def test_method_options_are_converted() -> None:
    spec = method_spec("ours:alpha=0.5:query=every-step")
    assert (spec.name, dict(spec.options)) == ("ours", {"alpha": 0.5, "query": "every-step"})
    assert spec.config.alpha == 0.5 and spec.config.query == "every-step"
    assert make_policy("navgpt:history=3", _setup()).history_size == 3  # type: ignore[attr-defined]
    assert make_policy("navgpt", _setup()).history_size == 50  # type: ignore[attr-defined]


@pytest.mark.parametrize(("spec", "text"), [
    ("ours", "ours"),
    ("ours:alpha=0.50", "ours:alpha=0.5"),
    ("ours:alpha=.5", "ours:alpha=0.5"),
    ("ours:query=every-step:alpha=0.8", "ours:query=every-step:alpha=0.8"),
    ("ours:steps-per-query=3", "ours:steps_per_query=3"),
    ("signnav:rules=0", "signnav:rules=false"),
    ("signnav:trust=1", "signnav:trust=1"),
    ("signnav:trust=1.0", "signnav:trust=1"),
])
def test_a_method_has_one_name(spec: str, text: str) -> None:
    assert method_spec(spec).text == text


def test_belief_parameters_are_options_of_signnav() -> None:
    spec = method_spec("signnav:way_floor=0.3:candidates=16")
    assert spec.config.belief == BeliefParams(way_floor=0.3, candidates=16)
    assert spec.config.belief.sign_outside == BeliefParams().sign_outside
    policy = make_policy(spec, _setup())
    assert policy.params.way_floor == 0.3  # type: ignore[attr-defined]


def _setup() -> PolicySetup:
    return PolicySetup(reasoner=make_reasoner("rules"))
