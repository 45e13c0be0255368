"""The paper's Fig. 3 for any episode: at each chosen step, what the agent had seen above
what it believed (matplotlib, Agg backend, constrained layout, no display).

Both rows show the same part of the map: all of it, or (early in an episode on a large
map) the window holding everything seen, walked and aimed at in the figure's steps, with
the share of the belief that lies outside it said. The top row is the seen grid in the
grammar of :mod:`signnav.visualisation.style` (room ids, numbered signs, the path, the
agent above its subgoal) with what the step's question got underneath; the bottom row
is the belief as a probability over cells (the confidence grid of ``ours``, the belief
over the goal's cell of ``signnav``, each normalised to sum 1) on one logarithmic scale
for the whole figure, with its colour bar. A method without a belief gets the top row
only. The key below gives the signs' text; the legend every colour and mark.
"""

from __future__ import annotations

import textwrap
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from signnav.visualisation.capture import Frame, normalised
from signnav.visualisation.raster import seen_rgb
from signnav.visualisation.style import (
    BELIEF_CMAP,
    BELIEF_LABELS,
    belief_norm,
    draw_marks,
    draw_room_ids,
    draw_signs,
    id_font,
    key_text,
    legend_handles,
    sign_key,
)
from signnav.vocabulary import Seen

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.colors import Normalize
    from matplotlib.figure import Figure
    from matplotlib.image import AxesImage

__all__ = ["BELIEF_TITLES", "crop_window", "frames_figure", "render_frames_figure"]

BELIEF_TITLES = {"confidence": "confidence grid", "goal belief": "belief over the goal's cell"}
#: The widest a figure is drawn (inches): at a README's width (about 830 px) its legend
#: and the room ids of a small building stay about 10 px high.
MAX_WIDTH_IN = 11.0
_PANEL_MAX_H = 4.2  # inches


def render_frames_figure(frames: Sequence[Frame], out: str | Path, *, title: str = "",
                         goal: str | None = None, dpi: int = 150) -> Path:
    """Write the figure of ``frames`` (one column each) to ``out`` and return its path."""
    from matplotlib import pyplot as plt

    fig = frames_figure(frames, title=title, goal=goal, dpi=dpi)
    try:
        path = Path(out)
        fig.savefig(path, dpi=dpi)
    finally:
        plt.close(fig)
    return path


def frames_figure(frames: Sequence[Frame], *, title: str = "", goal: str | None = None,
                  dpi: int = 150) -> Figure:
    """The figure of ``frames`` (the caller closes it)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib import pyplot as plt

    if not frames:
        raise ValueError("no frames to draw")
    grids = [f.grid for f in frames if f.grid is not None]
    belief = bool(grids)
    window = crop_window(frames)
    r0, r1, c0, c1 = window
    n = len(frames)
    panel_w = min(3.4, (MAX_WIDTH_IN - (1.0 if belief else 0.2)) / n)
    panel_h = panel_w * (r1 - r0) / (c1 - c0)
    if panel_h > _PANEL_MAX_H:
        panel_w, panel_h = panel_w * _PANEL_MAX_H / panel_h, _PANEL_MAX_H
    cell_pt = 72.0 * panel_w / (c1 - c0)
    font = id_font(cell_pt)
    signs_of = _sign_keys(frames)
    signs = [s for lv in sorted(signs_of) for s in signs_of[lv]]
    key = key_text(signs, width=int(14 * panel_w * n))
    key_h = 0.14 * (key.count("\n") + 1) + 0.05 if signs else 0.0
    heights = [panel_h] + ([panel_h] if belief else []) + ([key_h] if signs else [])
    # Room for the title, the step titles, the captions under the panels, the belief
    # row's titles and the legend (constrained layout places them in it).
    captions = max(len(_caption(f, panel_w)) for f in frames)
    extra = 0.5 + 0.3 + 0.13 * captions + 0.1 + (0.3 if belief else 0.0) + 0.45
    fig = plt.figure(figsize=(panel_w * n + (1.0 if belief else 0.2), sum(heights) + extra),
                     dpi=dpi, layout="constrained")
    grid = fig.add_gridspec(len(heights), n, height_ratios=heights)
    try:
        norm = belief_norm(grids) if belief else None
        ids = (0, 0)
        belief_axes: list[Axes] = []
        image: AxesImage | None = None
        for j, frame in enumerate(frames):
            ax = fig.add_subplot(grid[0, j])
            drawn = _seen_panel(ax, frame, window=window, font=font, cell_pt=cell_pt,
                                panel_w=panel_w, goal=goal,
                                signs=signs_of.get(frame.level, []))
            ids = drawn  # the legend counts the last panel's (it has seen the most)
            if j == 0:
                ax.set_ylabel("what it had seen", fontsize=9)
            if belief:
                bax = fig.add_subplot(grid[1, j])
                belief_axes.append(bax)
                assert norm is not None
                image = _belief_panel(bax, frame, window=window, norm=norm,
                                      cell_pt=cell_pt) or image
                if j == 0:
                    kind = next(f.kind for f in frames if f.grid is not None)
                    bax.set_ylabel(f"what it believed:\n{BELIEF_TITLES.get(kind, kind)}",
                                   fontsize=9)
        if image is not None:
            kind = next(f.kind for f in frames if f.grid is not None)
            bar = fig.colorbar(image, ax=belief_axes, shrink=0.9, pad=0.01, aspect=25)
            bar.set_label(BELIEF_LABELS.get(kind, f"{kind}, normalised, log scale"),
                          fontsize=8)
            bar.ax.tick_params(labelsize=7)
        if signs:
            kax = fig.add_subplot(grid[-1, :])
            kax.set_axis_off()
            kax.text(0.0, 1.0, "Signs: " + key, transform=kax.transAxes, ha="left", va="top",
                     fontsize=8, family="DejaVu Sans", parse_math=False, wrap=False)
        fig.legend(handles=legend_handles(ids=ids if ids[1] else None, signs=bool(signs)),
                   loc="outside lower center", ncol=5, fontsize=9, frameon=False,
                   handlelength=1.4, columnspacing=1.2)
        if title:
            fig.suptitle(textwrap.fill(title, int(11 * fig.get_figwidth())), fontsize=11,
                         parse_math=False)
    except BaseException:
        plt.close(fig)
        raise
    return fig


def _sign_keys(frames: Sequence[Frame]) -> dict[int, list[tuple[int, tuple[int, int], str]]]:
    """The numbered signs of each level the frames show (those its last frame there had
    seen), numbered on from level to level; in a building each text says its floor."""
    last: dict[int, Frame] = {}
    for f in frames:
        if f.level not in last or f.step > last[f.level].step:
            last[f.level] = f
    out: dict[int, list[tuple[int, tuple[int, int], str]]] = {}
    n = 0
    for lv in sorted(last):
        f = last[lv]
        out[lv] = [(n + i, cell, f"({f.where}) {text}" if f.where else text)
                   for i, cell, text in sign_key(f.labels)]
        n += len(out[lv])
    return out


def crop_window(frames: Sequence[Frame], margin: int = 6) -> tuple[int, int, int, int]:
    """Rows r0:r1 and columns c0:c1 holding everything seen, walked and aimed at in
    ``frames`` (plus a margin); the whole map when that is most of it anyway."""
    rows, cols = frames[0].occupancy.shape
    last = max(frames, key=lambda f: f.step)
    seen = np.argwhere(last.occupancy != Seen.UNKNOWN)
    marks = [c for f in frames for c in [*f.path, *([f.subgoal] if f.subgoal else [])]]
    pts = np.concatenate([seen.reshape(-1, 2), np.asarray(marks, dtype=np.int64).reshape(-1, 2)])
    if not len(pts):
        return (0, rows, 0, cols)
    r0, c0 = (pts.min(axis=0) - margin).tolist()
    r1, c1 = (pts.max(axis=0) + margin + 1).tolist()
    r0, c0, r1, c1 = max(0, r0), max(0, c0), min(rows, r1), min(cols, c1)
    if (r1 - r0) * (c1 - c0) > 0.6 * rows * cols:
        return (0, rows, 0, cols)
    return (int(r0), int(r1), int(c0), int(c1))


def _frame_axes(ax: Axes, window: tuple[int, int, int, int]) -> None:
    r0, r1, c0, c1 = window
    ax.set_xlim(c0 - 0.5, c1 - 0.5)
    ax.set_ylim(r1 - 0.5, r0 - 0.5)
    ax.set_xticks([])
    ax.set_yticks([])


def _seen_panel(ax: Axes, frame: Frame, *, window: tuple[int, int, int, int], font: float,
                cell_pt: float, panel_w: float, goal: str | None,
                signs: Sequence[tuple[int, tuple[int, int], str]]) -> tuple[int, int]:
    r0, r1, c0, c1 = window
    ax.imshow(seen_rgb(frame, marks=False)[r0:r1, c0:c1], interpolation="nearest",
              extent=(c0 - 0.5, c1 - 0.5, r1 - 0.5, r0 - 0.5))
    seen = set(frame.labels)
    draw_signs(ax, [s for s in signs if s[1] in seen], cell_pt=cell_pt)
    rooms = [(c, str(lab.room)) for c, lab in frame.labels.items()
             if lab.room is not None and r0 <= c[0] < r1 and c0 <= c[1] < c1]
    drawn = draw_room_ids(ax, rooms, font=font, cell_pt=cell_pt, goal=goal,
                          near=frame.position)
    draw_marks(ax, path=frame.path, agent=frame.position, subgoal=frame.subgoal,
               cell_pt=cell_pt)
    _frame_axes(ax, window)
    ax.set_title(f"Step {frame.step}" + (f", {frame.where}" if frame.where else "")
                 + (" (asked)" if frame.asked else ""), fontsize=10)
    lines = _caption(frame, panel_w)
    if lines:
        ax.set_xlabel("\n".join(lines), fontsize=7, parse_math=False,
                      color="#b0101a" if frame.failure or frame.fallback else "#333333")
    return drawn


def _caption(frame: Frame, panel_w: float) -> list[str]:
    """What the step's question got (or the last answer), wrapped to the panel's width
    (7-point text: about 17 characters an inch), at most four lines."""
    note = frame.note or (f"last answer: {frame.answer}" if frame.answer else "")
    return textwrap.wrap(note, max(24, int(17 * panel_w)), max_lines=4, placeholder=" ...")


def _belief_panel(ax: Axes, frame: Frame, *, window: tuple[int, int, int, int],
                  norm: Normalize, cell_pt: float) -> AxesImage | None:
    r0, r1, c0, c1 = window
    _frame_axes(ax, window)
    if frame.grid is None:
        ax.set_axis_off()
        return None
    p = normalised(frame.grid)
    image = ax.imshow(np.maximum(p[r0:r1, c0:c1], norm.vmin or 0.0), cmap=BELIEF_CMAP,
                      norm=norm, interpolation="nearest",
                      extent=(c0 - 0.5, c1 - 0.5, r1 - 0.5, r0 - 0.5))
    draw_marks(ax, path=[], agent=frame.position, subgoal=frame.subgoal, cell_pt=cell_pt)
    outside = 1.0 - float(p[r0:r1, c0:c1].sum())
    rows, cols = p.shape
    if (r0, r1, c0, c1) != (0, rows, 0, cols):
        ax.set_title(f"{100 * outside:.0f}% of it lies outside this view", fontsize=8)
    return image
