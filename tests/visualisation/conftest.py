"""A small benchmark folder (two small built-in buildings, a baseline and two reasoning
methods), made once per test session for the report and plot tests."""

from __future__ import annotations

from pathlib import Path

import pytest

from signnav.evaluation.bench import run_bench
from signnav.evaluation.executors import JobConfig
from signnav.evaluation.runner import EpisodeSettings
from signnav.evaluation.suite import builtin_env


@pytest.fixture(scope="session")
def bench_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("bench")
    run_bench(folder, envs=[builtin_env("small-h-shape"), builtin_env("small-plaza")],
              methods=["frontier", "ours", "signnav"], episodes=3)
    return folder


@pytest.fixture(scope="session")
def settings_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A bench with a cone sensor, a 9 x 9 window, a step limit, a method option and a
    simulated reasoner with options (issue 27's target): its replays must all match."""
    folder = tmp_path_factory.mktemp("settings")
    run_bench(folder, envs=[builtin_env("small-h-shape"), builtin_env("small-plaza")],
              methods=["ours:alpha=0.8", "signnav"], episodes=3,
              config=JobConfig(llm="simulated:accuracy=0.7", llm_config={"seed": 4},
                               settings=EpisodeSettings(sensor="cone:fov=120:range=15",
                                                        view=9, horizon=300)))
    return folder
