"""The fixtures every test package may use (the plain helpers are in ``tests/helpers.py``)."""

from __future__ import annotations

import sys
import types
from collections.abc import Iterator
from pathlib import Path

import pytest

from signnav.agent.memory import Snapshot
from signnav.evaluation.suite import EnvSpec, file_env
from signnav.reasoning.views import reveal
from signnav.world.grid import GridMap
from signnav.world.mapfile import load_map
from tests.helpers import (
    CORRIDOR,
    DATA,
    REASONING_DATA,
    SHARED_REAL,
    FakeServer,
    Flaky,
    corridor_map,
    serve_chat,
    write_building,
)


@pytest.fixture
def data_dir() -> Path:
    return DATA


@pytest.fixture
def corridor_path() -> Path:
    return CORRIDOR


@pytest.fixture
def server() -> Iterator[FakeServer]:
    """A scripted OpenAI-compatible server on 127.0.0.1 (see :func:`serve_chat`)."""
    with serve_chat() as state:
        yield state


@pytest.fixture
def other_server() -> Iterator[FakeServer]:
    """A second server (the one a handed-over folder or config points at)."""
    with serve_chat() as state:
        yield state


@pytest.fixture
def spot_view() -> Snapshot:
    return reveal(load_map(REASONING_DATA / "spot-45.yaml"), (15, 20), view=5)


@pytest.fixture
def injection_view() -> Snapshot:
    return reveal(load_map(REASONING_DATA / "injection.yaml"), (3, 8), view=7, walked=[(3, 2)])


@pytest.fixture
def buildings(tmp_path: Path) -> list[EnvSpec]:
    """Three small file environments: two in group small, one in group large."""
    folder = tmp_path / "buildings"
    folder.mkdir()
    return [
        file_env(write_building(folder, "tiny-a", width=9, episodes=4, group="small")),
        file_env(write_building(folder, "tiny-b", width=13, episodes=3), group="small"),  # explicit
        file_env(write_building(folder, "wide-c", width=31, episodes=4, group="large")),
    ]


@pytest.fixture
def fake_catalog(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> list[str]:
    """A stand-in ``signnav.buildings.catalog`` with two environments (for --suite paper)."""
    folder = tmp_path / "catalog"
    folder.mkdir()
    paths = {"small-x": write_building(folder, "small-x", width=9, episodes=3),
             "noisy-y": write_building(folder, "noisy-y", width=15, episodes=2)}
    import signnav.buildings
    from signnav.world.episodes import load_episodes

    mod = types.ModuleType("signnav.buildings.catalog")
    mod.ENV_NAMES = tuple(paths)  # type: ignore[attr-defined]
    mod.env_info = lambda name: types.SimpleNamespace(  # type: ignore[attr-defined]
        name=name, group=name.split("-")[0])
    mod.load_env = lambda name: load_map(paths[name])  # type: ignore[attr-defined]
    mod.load_env_episodes = (  # type: ignore[attr-defined]
        lambda name: load_episodes(paths[name].with_name(f"{name}.episodes.yaml")))
    monkeypatch.setitem(sys.modules, "signnav.buildings.catalog", mod)
    monkeypatch.setattr(signnav.buildings, "catalog", mod, raising=False)
    from signnav.evaluation.suite import load_spec

    load_spec.cache_clear()
    return list(paths)


@pytest.fixture(scope="session")
def bench_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A small benchmark folder (two small built-in buildings, a baseline and two
    reasoning methods), made once per test session for the report and plot tests."""
    from signnav.evaluation.bench import run_bench
    from signnav.evaluation.suite import builtin_env

    folder = tmp_path_factory.mktemp("bench")
    run_bench(folder, envs=[builtin_env("small-h-shape"), builtin_env("small-plaza")],
              methods=["frontier", "ours", "signnav"], episodes=3)
    return folder


@pytest.fixture
def flaky() -> type[Flaky]:
    """:class:`tests.helpers.Flaky`: a backend that fails every other question."""
    return Flaky


@pytest.fixture(scope="session")
def settings_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A bench with a cone sensor, a 9 x 9 window, a step limit, a method option and a
    simulated reasoner with options (issue 27's target): its replays must all match."""
    from signnav.evaluation.bench import run_bench
    from signnav.evaluation.executors import JobConfig
    from signnav.evaluation.runner import EpisodeSettings
    from signnav.evaluation.suite import builtin_env

    folder = tmp_path_factory.mktemp("settings")
    run_bench(folder, envs=[builtin_env("small-h-shape"), builtin_env("small-plaza")],
              methods=["ours:alpha=0.8", "signnav"], episodes=3,
              config=JobConfig(llm="simulated:accuracy=0.7", llm_config={"seed": 4},
                               settings=EpisodeSettings(sensor="cone:fov=120:range=15",
                                                        view=9, horizon=300)))
    return folder


@pytest.fixture
def corridor() -> GridMap:
    """:func:`tests.helpers.corridor_map`: a corridor of doors 101-105 and a sign."""
    return corridor_map()


@pytest.fixture
def stage_plan() -> Path:
    """The drawn Stage hospital plan (GPL-2.0, not shipped; skipped when absent)."""
    path = SHARED_REAL / "hospital-stage.png"
    if not path.is_file():
        pytest.skip(f"the Stage hospital plan (GPL-2.0, not shipped) is not at {path}")
    return path
