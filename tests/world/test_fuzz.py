"""The world's loaders, fuzzed: maps (YAML text and bytes), floor-plan images, nav2 maps and
episode files give a valid result or one clear error, in bounded time (see
``tests.helpers.FUZZ``)."""

from __future__ import annotations

import io
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from PIL import Image

from signnav.errors import EpisodeFormatError, MapFormatError
from signnav.world.episodes import load_episodes
from signnav.world.floorplan import load_floorplan
from signnav.world.mapfile import dumps_map, load_map, loads_map
from signnav.world.nav2 import load_nav2
from tests.helpers import FUZZ, hostile_text, numbers
from tests.helpers import to_yaml as _yaml


# -- the map loader -----------------------------------------------------------------------
@st.composite
def map_docs(draw: st.DrawFn) -> str:
    """Map documents near the valid ones: mostly right, each part possibly wrong."""
    rows = draw(st.integers(0, 12))
    cols = draw(st.integers(0, 12))
    alphabet = draw(st.sampled_from(["#.D", "#.DX", "#. \t", "#.D\u00e9"]))
    grid = "\n".join(draw(st.text(alphabet=alphabet, min_size=cols, max_size=cols + 1))
                     for _ in range(rows))
    doc: dict[str, Any] = {"format": draw(st.sampled_from(["signnav-map/1", "signnav-map/2",
                                                           ""])),
                           "name": draw(st.one_of(st.text(max_size=20), numbers)),
                           "grid": grid}
    if draw(st.booleans()):
        doc["labels"] = draw(st.lists(st.fixed_dictionaries(
            {"cell": st.lists(st.integers(-3, 14), min_size=0, max_size=3)},
            optional={"room": st.one_of(st.text(max_size=40), numbers),
                      "sign": st.one_of(st.text(max_size=60), numbers)}), max_size=6))
    if draw(st.booleans()):
        doc["defaults"] = draw(st.fixed_dictionaries(
            {}, optional={"view": numbers, "horizon": numbers,
                          "start": st.lists(st.integers(-3, 14), max_size=3)}))
    if draw(st.booleans()):
        doc["legend"] = draw(st.dictionaries(st.text(max_size=2),
                                             st.sampled_from(["wall", "free", "door", "x"]),
                                             max_size=3))
    if draw(st.booleans()):
        doc[draw(st.text(max_size=8))] = draw(numbers)
    return _yaml(doc)


def _map_ok_or_error(text: str) -> None:
    try:
        grid_map = loads_map(text, source="fuzz.yaml")
    except MapFormatError as exc:
        assert str(exc).startswith("fuzz.yaml:") and "\n" not in str(exc)
        return
    assert loads_map(dumps_map(grid_map)).shape == grid_map.shape  # a valid map round-trips


@FUZZ
@given(text=st.one_of(hostile_text, map_docs()))
def test_map_loader(text: str) -> None:
    _map_ok_or_error(text)


@FUZZ
@given(data=st.one_of(st.binary(max_size=2000),
                      map_docs().map(lambda t: t.encode("utf-16")),
                      map_docs().map(lambda t: t.encode("latin-1", "replace"))))
def test_map_loader_on_bytes(data: bytes, tmp_path: Path) -> None:
    path = tmp_path / "bytes.yaml"
    path.write_bytes(data)
    try:
        load_map(path)
    except MapFormatError as exc:
        assert "\n" not in str(exc)


# -- images: floor plans and nav2 maps ----------------------------------------------------
@st.composite
def images(draw: st.DrawFn) -> bytes:
    """A small image file: a real PNG/PGM of random pixels, or broken bytes."""
    kind = draw(st.sampled_from(["png", "pgm", "junk", "truncated"]))
    h, w = draw(st.integers(1, 24)), draw(st.integers(1, 24))
    mode = draw(st.sampled_from(["L", "RGB", "RGBA", "P", "1", "I;16"]))
    pixels = draw(st.binary(min_size=h * w, max_size=h * w))
    arr = np.frombuffer(pixels, dtype=np.uint8).reshape(h, w)
    img = Image.fromarray(arr, mode="L")
    if mode != "L":
        img = img.convert(mode)
    buf = io.BytesIO()
    if kind == "junk":
        return draw(st.binary(max_size=200))
    img.save(buf, format="PNG" if kind != "pgm" else "PPM" if mode == "RGB" else "PNG")
    data = buf.getvalue()
    return data[: len(data) // 2] if kind == "truncated" else data


@FUZZ
@given(image=images(), sidecar=st.one_of(st.none(), hostile_text, st.fixed_dictionaries(
    {"format": st.just("signnav-floorplan/1")},
    optional={"threshold": numbers, "factor": numbers,
              "labels": st.lists(st.fixed_dictionaries(
                  {}, optional={"pixel": st.lists(st.integers(-5, 30), max_size=3),
                                "cell": st.lists(st.integers(-5, 30), max_size=3),
                                "room": st.one_of(st.text(max_size=10), numbers)}),
                  max_size=4)}).map(_yaml)),
       factor=st.integers(-1, 6))
def test_floorplan_loader(image: bytes, sidecar: str | None, factor: int,
                          tmp_path: Path) -> None:
    (tmp_path / "plan.png").write_bytes(image)
    side = None
    if sidecar is not None:
        side = tmp_path / "plan.yaml"
        side.write_text(sidecar, encoding="utf-8")
    try:
        grid_map = load_floorplan(tmp_path / "plan.png", sidecar=side, factor=factor)
    except MapFormatError as exc:
        assert "\n" not in str(exc)
        return
    assert grid_map.kinds.ndim == 2 and grid_map.kinds.size > 0


@FUZZ
@given(image=images(), doc=st.fixed_dictionaries(
    {"image": st.sampled_from(["m.png", "missing.png", "", "m.png\x00"])},
    optional={"resolution": numbers, "origin": st.one_of(
        numbers, st.lists(st.one_of(st.floats(allow_nan=True), st.integers()), max_size=4)),
        "negate": numbers, "occupied_thresh": numbers, "free_thresh": numbers,
        "mode": st.sampled_from(["trinary", "scale", "raw", "other", ""])}))
def test_nav2_loader(image: bytes, doc: dict[str, Any], tmp_path: Path) -> None:
    (tmp_path / "m.png").write_bytes(image)
    (tmp_path / "m.yaml").write_text(_yaml(doc), encoding="utf-8")
    try:
        grid_map = load_nav2(tmp_path / "m.yaml")
    except MapFormatError as exc:
        assert "\n" not in str(exc)
        return
    frame = grid_map.meta["frame"]
    assert frame["resolution"] > 0 and all(math.isfinite(v) for v in frame["origin"])
    nav = grid_map.meta["nav2"]
    assert 0 <= nav["free_thresh"] < nav["occupied_thresh"] <= 1 and nav["negate"] in (0, 1)


# -- the episodes loader ------------------------------------------------------------------
episode_objects = st.fixed_dictionaries(
    {"start": st.one_of(st.lists(st.integers(-2, 10), max_size=3), numbers),
     "goal": st.one_of(st.text(max_size=12), numbers),
     "command": st.one_of(st.text(max_size=40), numbers)},
    optional={"view": numbers, "horizon": numbers, "seed": numbers, "extra": numbers})


@FUZZ
@given(text=st.one_of(
    hostile_text,
    st.lists(episode_objects, max_size=5).map(
        lambda eps: _yaml({"format": "signnav-episodes/1", "episodes": eps})),
    st.lists(episode_objects, max_size=5).map(
        lambda eps: "\n".join(json.dumps(e, default=str) for e in eps)),
), suffix=st.sampled_from([".yaml", ".jsonl"]))
def test_episodes_loader(text: str, suffix: str, tmp_path: Path) -> None:
    path = tmp_path / f"e.episodes{suffix}"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    try:
        episodes = load_episodes(path)
    except EpisodeFormatError as exc:
        assert "\n" not in str(exc) and str(path) in str(exc)
        return
    assert len(episodes.lines) == len(episodes)


@pytest.mark.parametrize("depth", [100, 5000, 100000])
def test_deep_yaml_everywhere(depth: int, tmp_path: Path) -> None:
    deep = "[" * depth + "]" * depth
    try:  # free-form meta may nest a little; too deep is one MapFormatError
        loads_map(f"format: signnav-map/1\nname: x\ngrid: '#'\nmeta: {{a: {deep}}}\n")
    except MapFormatError as exc:
        assert depth > 100 and "nest" in str(exc)
    (tmp_path / "e.yaml").write_text(f"format: signnav-episodes/1\nepisodes: {deep}\n",
                                     encoding="utf-8")
    with pytest.raises(EpisodeFormatError):
        load_episodes(tmp_path / "e.yaml")

