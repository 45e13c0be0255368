"""The seven built-in environments: sizes, checks, rebuilds, episodes, frontier."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import signnav.policies  # noqa: F401  (registers the policies)
from signnav.buildings.build import build_env
from signnav.buildings.catalog import (
    ENV_NAMES,
    env_info,
    list_envs,
    load_env,
    load_env_episodes,
    make_env,
    resolve_map,
)
from signnav.buildings.checks import check_reachable, check_signs
from signnav.buildings.episodes import diameter
from signnav.errors import UnknownNameError
from signnav.evaluation.runner import run_episode
from signnav.planning.bfs import shortest_length
from signnav.world.episodes import save_episodes
from signnav.world.mapfile import dumps_map

PAPER_SIZES = {
    "small-h-shape": (11, 7),
    "small-hallways": (7, 11),
    "small-plaza": (13, 7),
    "large-h-shape": (132, 122),
    "large-l-shape": (93, 244),
    "large-offices": (127, 211),
    "noisy-polycam": (251, 137),
}


def test_names_in_paper_order() -> None:
    assert tuple(PAPER_SIZES) == ENV_NAMES
    assert [i.name for i in list_envs()] == list(ENV_NAMES)


@pytest.mark.parametrize("name", ENV_NAMES)
def test_env_has_paper_size_and_passes_checks(name: str) -> None:
    m = load_env(name)
    assert m.shape == PAPER_SIZES[name]
    assert check_reachable(m) == []
    assert check_signs(m) == []
    assert len(m.rooms) >= 10 and len(m.signs) >= 3


@pytest.mark.parametrize("name", ENV_NAMES)
def test_env_defaults_follow_the_paper(name: str) -> None:
    info = env_info(name)
    assert info.view == (3 if info.group == "small" else 31)
    assert (info.rows, info.cols) == PAPER_SIZES[name]
    assert dataclasses.asdict(info)["group"] in ("small", "large", "noisy")


def test_alphanumeric_ids_and_paper_anomaly() -> None:
    offices = load_env("large-offices").rooms
    assert {"600A", "600B", "600C", "617"} <= set(offices)
    assert any(r[-1].isalpha() for r in load_env("noisy-polycam").rooms)
    assert all(r.startswith("45-") for r in load_env("noisy-polycam").rooms)
    assert all(r.startswith("4-") for r in load_env("large-l-shape").rooms)


@pytest.mark.parametrize("name", ENV_NAMES)
def test_rebuild_matches_shipped_files(name: str, tmp_path: pytest.TempPathFactory) -> None:
    from signnav.buildings.catalog import data_dir

    built = build_env(name)
    assert dumps_map(built.map) == (data_dir() / f"{name}.map.yaml").read_text(encoding="utf-8")
    out = tmp_path / "e.yaml"  # type: ignore[operator]
    save_episodes(built.episodes, out)
    assert out.read_text() == (data_dir() / f"{name}.episodes.yaml").read_text()


@pytest.mark.parametrize("name", ENV_NAMES)
def test_episodes_are_far_enough(name: str) -> None:
    m = load_env(name)
    eps = load_env_episodes(name)
    assert len(eps) == 10 and eps.map == name
    assert len({e.goal for e in eps.episodes}) == 10
    diam = diameter(m.free, m.defaults.start)  # type: ignore[arg-type]
    large = env_info(name).group != "small"
    for e in eps.episodes:
        assert m.is_free(e.start)
        length = shortest_length(m.free, e.start, m.goal_mask(e.goal))
        assert length is not None
        assert length > (m.defaults.view or 3) // 2
        if large:
            assert length >= diam / 4


@pytest.mark.parametrize("name", ENV_NAMES)
def test_frontier_succeeds_on_every_shipped_episode(name: str) -> None:
    m = load_env(name)
    for i, e in enumerate(load_env_episodes(name).episodes):
        rec = run_episode(m, e, method="frontier", env_name=name, index=i, keep_path=False)
        assert rec.success, (name, i, rec.reason, rec.steps)


def test_unknown_env_lists_valid_names() -> None:
    with pytest.raises(UnknownNameError, match="small-h-shape"):
        load_env("small-h-shap")


def test_resolve_map_accepts_names_and_files(tmp_path: pytest.TempPathFactory) -> None:
    name, m = resolve_map("small-plaza")
    assert name == "small-plaza" and m.shape == (13, 7)
    path = tmp_path / "m.yaml"  # type: ignore[operator]
    path.write_text(dumps_map(m))
    name2, m2 = resolve_map(str(path))
    assert name2 == "small-plaza" and np.array_equal(m2.kinds, m.kinds)
    with pytest.raises(UnknownNameError):
        resolve_map("no-such-thing")


def test_make_env_uses_map_defaults() -> None:
    env = make_env("large-offices")
    assert env.view == 31 and env.horizon == load_env("large-offices").defaults.horizon
