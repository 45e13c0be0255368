"""A small benchmark folder (two small built-in buildings, a baseline and two reasoning
methods), made once per test session for the report and plot tests."""

from __future__ import annotations

from pathlib import Path

import pytest

from signnav.evaluation.bench import run_bench
from signnav.evaluation.suite import builtin_env


@pytest.fixture(scope="session")
def bench_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("bench")
    run_bench(folder, envs=[builtin_env("small-h-shape"), builtin_env("small-plaza")],
              methods=["frontier", "ours", "signnav"], episodes=3)
    return folder
