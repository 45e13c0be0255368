"""One picture grammar: the same extent in both rows of a figure, one labelled colour bar of
a normalised belief, a complete legend, readable room ids, the agent above its subgoal,
nothing cut off; the episode picture and map render in the same colours."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from matplotlib import pyplot as plt
from matplotlib.figure import Figure
from matplotlib.text import Text
from PIL import Image

from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.visualisation.animation import render_animation
from signnav.visualisation.capture import Frame, capture_episode, normalised
from signnav.visualisation.figure import frames_figure
from signnav.visualisation.raster import AGENT, SUBGOAL, belief_index, belief_scale, seen_index
from signnav.visualisation.render import build_map_figure
from signnav.visualisation.style import MIN_ID_PT


def _frames(env: str, index: int, method: str, steps: list[int] | None = None) -> list[Frame]:
    record, capture = capture_episode(load_env(env), load_env_episodes(env)[index],
                                      method=method, keep=steps or [], index=index)
    return capture.frames(record.path, steps or capture.available()[:: max(1, capture.steps // 3)])


@pytest.fixture(scope="module")
def offices() -> list[Frame]:
    record, capture = capture_episode(load_env("large-offices"),
                                      load_env_episodes("large-offices")[2], method="signnav",
                                      keep=[30, 120], index=2)
    return capture.frames(record.path, [30, 120, record.steps])  # the last step is kept


def _texts(fig: Figure) -> list[Text]:
    return [t for t in fig.findobj(Text) if t.get_text().strip() and t.get_visible()]


def _nothing_cut_off(fig: Figure) -> None:
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()  # type: ignore[attr-defined]
    box = fig.bbox
    for t in _texts(fig):
        ext = t.get_window_extent(renderer)
        assert ext.x0 >= box.x0 - 1 and ext.x1 <= box.x1 + 1, t.get_text()[:60]
        assert ext.y0 >= box.y0 - 1 and ext.y1 <= box.y1 + 1, t.get_text()[:60]


def test_both_rows_show_the_same_part_of_the_map(offices: list[Frame]) -> None:
    fig = frames_figure(offices, title="signnav on large-offices")
    try:
        grid_axes = [ax for ax in fig.axes if ax.images]
        assert len(grid_axes) == 2 * len(offices)
        seen, belief = grid_axes[0::2], grid_axes[1::2]
        for a, b in zip(seen, belief, strict=True):
            assert a.get_xlim() == b.get_xlim() and a.get_ylim() == b.get_ylim()
    finally:
        plt.close(fig)


def test_one_labelled_colour_bar_of_a_normalised_belief(offices: list[Frame]) -> None:
    fig = frames_figure(offices)
    try:
        beliefs = [ax.images[0] for ax in fig.axes if ax.images
                   and ax.images[0].get_array().ndim == 2]
        assert len(beliefs) == len(offices)
        norms = {(im.norm.vmin, im.norm.vmax) for im in beliefs}
        assert len(norms) == 1  # one scale across the panels
        for im in beliefs:
            assert float(np.asarray(im.get_array()).max()) <= 1.0  # probabilities
        bars = [ax for ax in fig.axes if ax.get_ylabel().startswith("P(goal in cell)")]
        assert len(bars) == 1
    finally:
        plt.close(fig)


def test_the_legend_names_every_colour_and_mark(offices: list[Frame]) -> None:
    fig = frames_figure(offices)
    try:
        (legend,) = fig.legends
        labels = " | ".join(t.get_text() for t in legend.get_texts())
        for word in ("free", "wall", "door", "not seen yet", "sign", "room id", "path",
                     "agent", "subgoal"):
            assert word in labels, word
        assert legend.get_texts()[0].get_fontsize() >= 9  # readable at a README's width
        _nothing_cut_off(fig)
    finally:
        plt.close(fig)


def test_room_ids_are_readable_and_the_agent_is_above_its_subgoal(offices: list[Frame]) -> None:
    fig = frames_figure(offices)
    try:
        ids = [t for t in _texts(fig) if t.get_color() == "#b0101a"]
        assert ids and min(t.get_fontsize() for t in ids) >= MIN_ID_PT
        seen = next(ax for ax in fig.axes if ax.images)
        marks = {c.get_zorder(): c for c in seen.collections}
        assert max(marks) == 8  # the agent, above the subgoal (7)
    finally:
        plt.close(fig)


def test_small_building_ids_are_all_drawn_and_big() -> None:
    frames = _frames("small-hallways", 1, "ours")
    fig = frames_figure(frames)
    try:
        ids = [t for t in _texts(fig) if t.get_color() == "#b0101a"]
        assert ids and min(t.get_fontsize() for t in ids) >= 10
        (legend,) = fig.legends
        assert not any("drawn" in t.get_text() for t in legend.get_texts())  # none left out
        _nothing_cut_off(fig)
    finally:
        plt.close(fig)


@pytest.mark.parametrize("env", ["small-h-shape", "large-offices"])
def test_the_episode_picture_has_the_grammar(env: str) -> None:
    grid_map = load_env(env)
    path = [(5, 3), (5, 4), (5, 5)] if env == "small-h-shape" else [(15, 104), (15, 105)]
    title = f"deploy sim on {env}: room 14, reached, 4 moves and a long title that must wrap"
    fig = build_map_figure(grid_map, path=path, goal="14" if env == "small-h-shape" else "682",
                           title=title)
    try:
        (legend,) = fig.legends
        labels = " | ".join(t.get_text() for t in legend.get_texts())
        for word in ("wall", "door", "goal room", "sign", "room id", "path", "start", "agent"):
            assert word in labels, word
        _nothing_cut_off(fig)
    finally:
        plt.close(fig)


def test_the_animation_shares_one_scale_and_rings_the_agent(tmp_path: Path) -> None:
    frames = _frames("small-plaza", 3, "signnav")
    grids = [f.grid for f in frames if f.grid is not None]
    levels = belief_scale(grids)
    assert levels[1] == pytest.approx(max(float(normalised(g).max()) for g in grids))
    assert belief_index(grids[0], levels=levels).shape == grids[0].shape
    frame = next(f for f in frames if f.subgoal == f.position) if any(
        f.subgoal == f.position for f in frames) else frames[-1]
    img = seen_index(frame, 8)
    r, c = frame.position
    assert img[r * 8 + 4, c * 8 + 4] == AGENT
    if frame.subgoal == frame.position:
        assert (img == SUBGOAL).any()  # a ring around the agent
    gif = render_animation(frames, tmp_path / "a.gif", total=len(frames), target_px=420)
    with Image.open(gif) as im:
        # sized to its content: as wide as the two panels, no margin of white
        rows, cols = frames[0].occupancy.shape
        assert im.size[0] <= 2 * cols * (420 // (2 * cols if rows > cols else cols)) + 8


def test_animation_captions_wrap_inside_the_frame() -> None:
    from dataclasses import replace

    from signnav.visualisation.animation import compose_frame
    from signnav.visualisation.raster import WHITE

    frame = replace(_frames("small-plaza", 3, "ours")[0], asked=True,
                    failure="openai:m: no valid answer after 2 tries: " + "words " * 40)
    img = compose_frame(frame, total=4, title="ours on small-plaza", scale=24,
                        side_by_side=True, belief=True, note_lines=3)
    head = img[: 14 * 4 + 4]
    assert (head[:, -3:] == WHITE).all()  # no caption runs off the right edge
    assert (head[14:, :] != WHITE).any()  # and there is one
