"""Method option strings, fuzzed: a policy or one clear error."""

from __future__ import annotations

from typing import Any

from hypothesis import given
from hypothesis import strategies as st

from signnav.errors import SignnavError
from signnav.policies.base import make_policy, method_spec
from signnav.reasoning import make_reasoner
from tests.helpers import FUZZ, option_value

method_specs = st.builds(
    lambda name, opts: ":".join([name, *opts]),
    st.sampled_from(["frontier", "frontier-sampled", "oracle", "ours", "navgpt", "llm-only",
                     "signnav", "nope", ""]),
    st.lists(st.one_of(
        st.builds(lambda k, v: f"{k}={v}", st.sampled_from(
            ["alpha", "query", "steps_per_query", "new_rooms", "history", "max_questions",
             "trust", "rules", "x", ""]), option_value),
        st.text(max_size=8)), max_size=3))


@FUZZ
@given(spec=st.one_of(method_specs, st.text(max_size=40)))
def test_method_option_strings(spec: str) -> None:
    try:
        parsed = method_spec(spec)
        policy = make_policy(spec, _setup())
        assert parsed.name in spec and all(isinstance(k, str) and k for k in parsed.options)
        assert method_spec(parsed.text) == parsed  # the canonical text names the same method
        assert hasattr(policy, "act")
    except SignnavError as exc:
        assert "\n" not in str(exc)


def _setup() -> Any:
    from signnav.policies.base import PolicySetup

    return PolicySetup(reasoner=make_reasoner("rules"))

