"""The public API is exactly ``signnav.__all__``, and every name in it exists."""

from __future__ import annotations

import signnav


def test_all_names_exist_and_are_unique() -> None:
    for name in signnav.__all__:
        assert hasattr(signnav, name), name
    assert len(set(signnav.__all__)) == len(signnav.__all__)


def test_core_api_is_public() -> None:
    for name in ["GridMap", "NavEnv", "load_map", "run_episode", "make_policy", "Episode",
                 "EpisodeRecord", "aggregate", "AgentMemory", "SignnavError"]:
        assert name in signnav.__all__
