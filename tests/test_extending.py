"""docs/extending.md's worked examples, run: a method, a reasoning backend, a building
family, a sensor and a robot adapter, each one file under ``tests/examples/`` registered
the way the built-in ones are; and the page shows each file as it is."""

from __future__ import annotations

import importlib
import re
import shutil
import sys
from collections.abc import Iterator
from pathlib import Path
from types import ModuleType

import pytest

from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.buildings.checks import check_building
from signnav.buildings.generate import generate
from signnav.buildings.layouts import LAYOUTS
from signnav.buildings.recipe import loads_recipe
from signnav.errors import ConfigError
from signnav.evaluation.runner import run_episode
from signnav.policies import POLICIES
from signnav.reasoning import REASONERS, make_reasoner
from signnav.registry import Registry
from signnav.robot.config import load_config
from signnav.robot.session import ROBOTS, run_deployment
from signnav.world.observation import SENSORS, SensorSpec, parse_sensor
from tests.helpers import ROBOT_EXAMPLE, ROOT, cli

EXAMPLES = ROOT / "tests" / "examples"
DOC = ROOT / "docs" / "extending.md"


@pytest.fixture
def example(monkeypatch: pytest.MonkeyPatch) -> Iterator[object]:
    """``example("name")`` imports ``tests/examples/name.py`` afresh; whatever it registers
    is gone after the test (every registry is restored)."""
    for registry in (POLICIES, REASONERS, LAYOUTS, SENSORS, ROBOTS):
        monkeypatch.setattr(registry, "_entries", dict(registry._entries))

    def load(name: str) -> ModuleType:
        module = f"tests.examples.{name}"
        sys.modules.pop(module, None)
        return importlib.import_module(module)

    yield load
    for name in list(sys.modules):
        if name.startswith("tests.examples."):
            del sys.modules[name]


def _listed(registry: Registry[object], name: str) -> bool:
    return name in registry.names()


def test_a_method_is_one_file_and_one_registration(example, capsys) -> None:  # type: ignore[no-untyped-def]
    example("toward_region")
    assert _listed(POLICIES, "toward-region")
    grid_map = load_env("small-h-shape")
    for i, episode in enumerate(load_env_episodes("small-h-shape")[:3]):
        record = run_episode(grid_map, episode, method="toward-region:max_questions=4",
                             index=i)
        assert record.success and record.method == "toward-region:max_questions=4"
        assert 0 < record.llm_calls <= 4 and record.llm == "rules"
    with pytest.raises(ConfigError, match="option 'max_questions' of method 'toward-region'"):
        POLICIES.parse("toward-region:max_questions=0")
    code, out, err = cli(capsys, "methods")
    assert code == 0 and "toward-region: the nearest frontier on the side" in out
    code, out, err = cli(capsys, "run", "--env", "small-h-shape", "--episode", "0",
                         "--method", "toward-region")
    assert code == 0 and "reached" in out, err


def test_a_backend_is_one_file_and_one_registration(example, capsys) -> None:  # type: ignore[no-untyped-def]
    example("fixed_backend")
    backend = make_reasoner("fixed:region=right")
    assert backend.name == "fixed:region=right"
    grid_map = load_env("small-plaza")
    episode = load_env_episodes("small-plaza")[0]
    record = run_episode(grid_map, episode, method="signnav", reasoner=backend)
    assert record.success and record.llm == "fixed:region=right" and record.llm_calls >= 1
    with pytest.raises(ConfigError, match="option 'region' of the fixed backend must be one"):
        make_reasoner("fixed:region=sideways")
    code, out, _ = cli(capsys, "backends")
    assert code == 0 and "fixed: always the same region" in out
    code, out, err = cli(capsys, "run", "--env", "small-plaza", "--episode", "0",
                         "--method", "ours", "--llm", "fixed:region=up", "--json")
    assert code == 0 and '"llm": "fixed:region=up"' in out, err


def test_a_building_family_is_a_layout_and_a_recipe(example) -> None:  # type: ignore[no-untyped-def]
    module = example("comb_layout")
    building = generate(loads_recipe(module.RECIPE, source="comb-small"))
    check_building(building.map)  # every room reachable, every sign true
    assert len(building.episodes) == 4 and building.map.shape == (16, 23)
    assert len(building.map.rooms) >= 20 and building.map.signs
    for i, episode in enumerate(building.episodes):
        assert run_episode(building.map, episode, method="signnav", index=i).success


def test_a_sensor_is_one_registration(example, corridor_path: Path) -> None:  # type: ignore[no-untyped-def]
    example("narrow_sensor")
    assert parse_sensor("narrow:fov=40") == SensorSpec(kind="cone", fov=40.0, range=6.0)
    with pytest.raises(ConfigError, match="option 'fov' of sensor 'narrow' must be in"):
        parse_sensor("narrow:fov=200")
    grid_map = load_env("small-hallways")
    record = run_episode(grid_map, load_env_episodes("small-hallways")[0], method="frontier",
                         sensor="narrow", view=5)
    assert record.success


def test_a_robot_adapter_is_a_robot_and_one_registration(example, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    example("teleport_robot")
    config = load_config(shutil.copy(ROBOT_EXAMPLE, tmp_path / "robot.yaml"))
    result = run_deployment(config, "teleport", "Go to room 10", log_path=tmp_path / "log")
    assert result.success and result.moves > 0 and result.path[0] != result.path[-1]


def test_the_page_shows_each_example_as_it_is() -> None:
    text = DOC.read_text(encoding="utf-8")
    blocks = dict(re.findall(r"```python\n# (tests/examples/\w+\.py)\n(.*?)```", text, re.S))
    files = sorted(p.name for p in EXAMPLES.glob("*.py") if p.name != "__init__.py")
    assert sorted(Path(k).name for k in blocks) == files
    for path, code in blocks.items():
        assert code == (ROOT / path).read_text(encoding="utf-8"), f"{path} differs from the page"
