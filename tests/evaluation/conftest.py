"""Small buildings written as map and episode files, for benchmarks that finish fast."""

from __future__ import annotations

import sys
import types
from pathlib import Path

import pytest

from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.suite import EnvSpec, file_env
from signnav.world.episodes import Episode, EpisodeSet, save_episodes


def write_building(folder: Path, name: str, *, width: int, episodes: int,
                   group: str | None = None) -> Path:
    """A corridor ``width`` cells long with a door every other cell on both sides.

    Rooms are numbered 101, 102, ... along the south side and 201, ... along the north;
    episode ``i`` starts at the west end and goes to the ``i``-th room from the east.
    """
    rows = [
        "#" * width,
        "#" + "".join("D" if c % 2 == 0 else "#" for c in range(1, width - 1)) + "#",
        "#" + "." * (width - 2) + "#",
        "#" + "." * (width - 2) + "#",
        "#" + "".join("D" if c % 2 == 0 else "#" for c in range(1, width - 1)) + "#",
        "#" * width,
    ]
    doors = [c for c in range(1, width - 1) if c % 2 == 0]
    labels = [f'  - {{cell: [4, {c}], room: "{101 + i}"}}' for i, c in enumerate(doors)]
    labels += [f'  - {{cell: [1, {c}], room: "{201 + i}"}}' for i, c in enumerate(doors)]
    text = "\n".join([
        "format: signnav-map/1",
        f"name: {name}",
        "grid: |",
        *("  " + r for r in rows),
        "labels:",
        *labels,
        "defaults: {view: 3, horizon: 400, start: [2, 1]}",
        *([f"meta: {{group: {group}}}"] if group else []),
    ]) + "\n"
    path = folder / f"{name}.yaml"
    path.write_text(text, encoding="utf-8")
    eps = []
    for i in range(episodes):
        side = 101 if i % 2 == 0 else 201
        room = str(side + len(doors) - 1 - i // 2)
        eps.append(Episode(start=(2 + i % 2, 1), goal=room, command=f"Go to room {room}",
                           seed=1000 + i))
    save_episodes(EpisodeSet(eps, map=name), folder / f"{name}.episodes.yaml")
    return path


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
    import signnav.buildings  # the real package first: its __init__ imports the catalog
    from signnav.world.episodes import load_episodes
    from signnav.world.mapfile import load_map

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


def comparable(records: list[EpisodeRecord]) -> list[dict[str, object]]:
    """Records without their wall-clock fields, in job order.

    The timing fields are ``ms_per_step`` and a backend's ``extra["usage"]["latency_s"]``.
    """
    rows = []
    for r in sorted(records, key=lambda r: (r.env, r.method, r.episode)):
        d = r.to_dict()
        d.pop("ms_per_step")
        usage = d["extra"].get("usage")
        if isinstance(usage, dict):
            d["extra"] = {**d["extra"], "usage": {k: v for k, v in usage.items()
                                                  if k != "latency_s"}}
        rows.append(d)
    return rows
