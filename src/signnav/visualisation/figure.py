"""The paper's Fig. 3 for any episode: at each chosen step, the agent's seen grid above
its belief as a heat map with a colour bar (matplotlib, Agg backend, no display).

The top row fuses the seen occupancy and semantic grids: walls black, free white, unknown
grey, doors brown, signs as blue dots (their text too on small maps), room ids in red,
the path so far, the agent and its current subgoal or frontier. The bottom row is what
the method believes: the confidence grid for ``ours``, the belief over the goal's cell
for ``signnav``; a method without a belief gets the top row only.
"""

from __future__ import annotations

import textwrap
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from signnav.visualisation.capture import Frame
from signnav.visualisation.raster import AGENT, PALETTE, PATH, SUBGOAL, seen_rgb

__all__ = ["BELIEF_TITLES", "render_frames_figure"]

BELIEF_TITLES = {"confidence": "confidence grid", "goal belief": "belief over the goal's cell"}
_SMALL = 40  # maps up to this many cells a side get their text drawn in full


def _hex(slot: int) -> str:
    """The palette colour of ``slot`` as ``#rrggbb`` (the same colours as animations)."""
    r, g, b = (int(v) for v in PALETTE[slot])
    return f"#{r:02x}{g:02x}{b:02x}"


def render_frames_figure(frames: Sequence[Frame], out: str | Path, *, title: str = "",
                         goal: str | None = None, dpi: int = 150) -> Path:
    """Write the figure of ``frames`` (one column each) to ``out`` (PNG) and return it."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib import pyplot as plt

    if not frames:
        raise ValueError("no frames to draw")
    rows, cols = frames[0].occupancy.shape
    belief = any(f.grid is not None for f in frames)
    window = crop_window(frames)
    r0, r1, c0, c1 = window
    small = max(r1 - r0, c1 - c0) <= _SMALL
    # Panels about 5 inches wide, or narrower so that none is over 6 inches tall.
    panel_w = 3.2 if small else min(5.0, 6.0 * (c1 - c0) / (r1 - r0),
                                    6.0 * cols / rows if belief else 5.0)
    seen_h = panel_w * (r1 - r0) / (c1 - c0)
    belief_h = panel_w * rows / cols if belief else 0.0
    n = len(frames)
    nrows = 2 if belief else 1
    width, height = panel_w * n * 1.12 + 0.4, seen_h + belief_h + 0.45 * nrows + 1.0
    fig, axes = plt.subplots(
        nrows, n, squeeze=False, dpi=dpi, figsize=(width, height),
        gridspec_kw={"height_ratios": [seen_h, belief_h] if belief else [seen_h]})
    # A fixed layout (tight_layout would draw the whole figure once more to measure it).
    fig.subplots_adjust(left=0.2 / width, right=1.0 - 0.2 / width, bottom=0.55 / height,
                        top=1.0 - 0.6 / height, wspace=0.12, hspace=0.45 * nrows / height * 2)
    try:
        # Room ids sized to the cells, within a readable range.
        font = float(np.clip(72.0 * panel_w / (c1 - c0) * 1.8, 3.5, 7.0))
        for j, frame in enumerate(frames):
            _seen_panel(axes[0][j], frame, window=window, small=small, font=font, goal=goal)
            if belief:
                _belief_panel(fig, axes[1][j], frame,
                              window=None if window == (0, rows, 0, cols) else window)
        if title:
            fig.suptitle(title, fontsize=10)
        fig.text(0.5, 0.005, "agent: green dot; subgoal or frontier: magenta X; path: orange; "
                 "signs: blue dots; room ids: red; unknown: grey"
                 + ("; the white box is the seen panel's window" if window != (0, rows, 0, cols)
                    else ""), ha="center", va="bottom", fontsize=6.5, color="#444444")
        path = Path(out)
        fig.savefig(path, dpi=dpi)
    finally:
        plt.close(fig)
    return path


def crop_window(frames: Sequence[Frame], margin: int = 6) -> tuple[int, int, int, int]:
    """Rows r0:r1 and columns c0:c1 holding everything seen, walked and aimed at in
    ``frames`` (plus a margin); the whole map when that is most of it anyway."""
    rows, cols = frames[0].occupancy.shape
    last = max(frames, key=lambda f: f.step)
    seen = np.argwhere(last.occupancy != -1)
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


def _seen_panel(ax: object, frame: Frame, *, window: tuple[int, int, int, int], small: bool,
                font: float, goal: str | None) -> None:
    from matplotlib.axes import Axes

    assert isinstance(ax, Axes)
    r0, r1, c0, c1 = window
    # The path and the marks are drawn as artists here; the raster gives the cells only.
    cells = seen_rgb(frame, marks=False)[r0:r1, c0:c1]
    ax.imshow(cells, interpolation="nearest", extent=(c0 - 0.5, c1 - 0.5, r1 - 0.5, r0 - 0.5))
    pts = np.asarray(frame.path, dtype=float)
    ax.plot(pts[:, 1], pts[:, 0], color=_hex(PATH), linewidth=1.4 if small else 1.0,
            zorder=3)
    signs = [(c, lab.sign) for c, lab in frame.labels.items() if lab.sign is not None]
    rooms = [(c, lab.room) for c, lab in frame.labels.items() if lab.room is not None]
    if signs:
        s = np.asarray([c for c, _ in signs], dtype=float)
        ax.scatter(s[:, 1], s[:, 0], s=60 if small else 14, c="#1f5fd6", edgecolors="white",
                   linewidths=0.5, zorder=4)
        if small:
            for (r, c), text in signs:
                ax.text(c, r - 0.6, textwrap.shorten(str(text), 40), fontsize=4.5,
                        ha="center", va="bottom", color="#1f5fd6", zorder=6,
                        bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none",
                              "alpha": 0.8})
    for (r, c), room in rooms:
        if not (r0 <= r < r1 and c0 <= c < c1):
            continue
        is_goal = goal is not None and str(room) == goal
        ax.text(c, r, str(room), fontsize=font * (1.4 if is_goal else 1.0),
                ha="center", va="center", color="#b0101a", zorder=5,
                fontweight="bold" if is_goal else "normal",
                bbox={"boxstyle": "round,pad=0.08", "fc": "white", "ec": "none",
                      "alpha": 0.85})
    r, c = frame.position
    ax.scatter([c], [r], s=70 if small else 30, c=_hex(AGENT), edgecolors="black",
               linewidths=0.6, zorder=7, label="agent")
    if frame.subgoal is not None:
        ax.scatter([frame.subgoal[1]], [frame.subgoal[0]], s=90 if small else 45,
                   marker="X", c=_hex(SUBGOAL), edgecolors="white", linewidths=0.5,
                   zorder=7, label="subgoal")
    ask = " (asked)" if frame.asked else ""
    ax.set_title(f"Step {frame.step}{ask}", fontsize=9)
    if frame.answer:
        ax.set_xlabel(textwrap.fill(frame.answer, 60), fontsize=6)
    ax.set_xticks([])
    ax.set_yticks([])


def _belief_panel(fig: object, ax: object, frame: Frame,
                  window: tuple[int, int, int, int] | None) -> None:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    assert isinstance(ax, Axes) and isinstance(fig, Figure)
    ax.set_xticks([])
    ax.set_yticks([])
    if frame.grid is None:
        ax.set_axis_off()
        return
    image = ax.imshow(frame.grid, cmap="viridis", interpolation="nearest", vmin=0.0,
                      vmax=max(float(frame.grid.max()), 1e-9))
    r, c = frame.position
    ax.scatter([c], [r], s=22, c=_hex(AGENT), edgecolors="white", linewidths=0.5, zorder=3)
    if frame.subgoal is not None:
        ax.scatter([frame.subgoal[1]], [frame.subgoal[0]], s=30, marker="X",
                   c=_hex(SUBGOAL), edgecolors="white", linewidths=0.4, zorder=3)
    if window is not None:
        from matplotlib.patches import Rectangle

        r0, r1, c0, c1 = window
        ax.add_patch(Rectangle((c0 - 0.5, r0 - 0.5), c1 - c0, r1 - r0, fill=False,
                               edgecolor="white", linewidth=0.8, linestyle="--", zorder=4))
    ax.set_title(BELIEF_TITLES.get(frame.kind, frame.kind), fontsize=8)
    bar = fig.colorbar(image, ax=ax, fraction=0.046, pad=0.02)
    bar.ax.tick_params(labelsize=6)
