"""One picture grammar for every picture signnav draws: ``--figure``, ``--animation``,
``--picture``, the deploy picture, ``map render`` and the report's replays.

The same colours mean the same things everywhere (walls black, free white, unknown grey,
doors brown, signs blue, room ids red, the goal room gold, the path orange, the agent
green, drawn above its subgoal's magenta X); a belief is drawn as a probability over cells
(normalised to sum 1) on one logarithmic scale across a figure's panels, with a labelled
colour bar; signs are numbered and their text given in a key (it never fits on the map);
room ids are drawn at a size readable at the picture's dpi, and where they would overlap
each other some are left out, and the legend says how many.
"""

from __future__ import annotations

import textwrap
from collections.abc import Iterable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from signnav.world.cells import Cell, CellKind

if TYPE_CHECKING:
    from matplotlib.artist import Artist
    from matplotlib.axes import Axes
    from matplotlib.colors import Normalize

    from signnav.world.grid import Label

__all__ = ["BELIEF_CMAP", "BELIEF_LABELS", "COLOURS", "MARKS", "MIN_ID_PT", "belief_norm",
           "draw_marks", "draw_room_ids", "draw_signs", "hex_colour", "legend_handles",
           "sign_key", "written"]


def written(text: str) -> str:
    """``text`` for a matplotlib title, legend or tick label, drawn as written: each ``$``
    escaped, so a map name, goal or method spec holding ``$\\frac{$`` is never parsed as
    mathtext (which would raise). Text drawn with ``parse_math=False`` needs no escaping."""
    return text.replace("$", r"\$")

#: RGB of each cell kind, and of what is not known yet.
COLOURS: dict[CellKind, tuple[int, int, int]] = {
    CellKind.FREE: (255, 255, 255),
    CellKind.WALL: (0, 0, 0),
    CellKind.DOOR: (139, 90, 43),
}
#: RGB of a cell not seen yet.
UNKNOWN_GREY = (150, 150, 150)
#: RGB of the marks drawn over the cells.
MARKS: dict[str, tuple[int, int, int]] = {
    "sign": (31, 95, 214), "room": (176, 16, 26), "path": (255, 140, 0),
    "agent": (0, 170, 60), "subgoal": (220, 0, 220), "goal": (255, 205, 0),
    "start": (0, 110, 40),
}
BELIEF_CMAP = "viridis"
#: What the colour bar of each kind of belief says (the grid is normalised to sum 1).
BELIEF_LABELS = {
    "goal belief": "P(goal in cell), log scale",
    "confidence": "confidence share of a cell, log scale",
}
#: A belief is drawn over this many orders of magnitude below its peak.
BELIEF_DECADES = 3.0
#: Room ids are never drawn smaller than this (points): 13 px high at 150 dpi.
MIN_ID_PT = 6.5
MAX_ID_PT = 11.0


def hex_colour(rgb: tuple[int, int, int]) -> str:
    return "#{:02x}{:02x}{:02x}".format(*rgb)


def belief_norm(grids: Iterable[NDArray[np.floating]]) -> Normalize:
    """One logarithmic colour scale for ``grids`` (each normalised to sum 1): from the
    highest probability any of them gives a cell down :data:`BELIEF_DECADES` decades."""
    from matplotlib.colors import LogNorm

    from signnav.visualisation.capture import normalised

    peak = max((float(normalised(g).max()) for g in grids), default=0.0)
    peak = peak if peak > 0 else 1.0
    return LogNorm(vmin=peak * 10 ** -BELIEF_DECADES, vmax=peak, clip=True)


def id_font(cell_pt: float) -> float:
    """The room-id size (points) for cells ``cell_pt`` points wide: about 1.5 cells high,
    never below :data:`MIN_ID_PT` (readable) nor above :data:`MAX_ID_PT`."""
    return float(np.clip(1.5 * cell_pt, MIN_ID_PT, MAX_ID_PT))


def draw_room_ids(ax: Axes, rooms: Sequence[tuple[Cell, str]], *, font: float,
                  cell_pt: float, goal: str | None = None,
                  near: Cell | None = None) -> tuple[int, int]:
    """Room ids in red at their cells, the goal's bold; where ids would overlap, the
    goal's and those nearest ``near`` are kept. Returns (drawn, of)."""
    if not rooms:
        return (0, 0)
    # An id is about 0.64 em a character wide and 1.2 em high, with its white box and
    # some air 0.3 em more each way; in cells, with a fifth to spare (the axes end up a
    # little smaller than planned once the layout has placed everything).
    em = 1.2 * font / max(cell_pt, 1e-9)

    def key(item: tuple[Cell, str]) -> tuple[int, float]:
        (r, c), room = item
        d = 0.0 if near is None else abs(r - near[0]) + abs(c - near[1])
        return (0 if goal is not None and room == goal else 1, d)

    placed: list[tuple[float, float, float, float]] = []
    drawn = 0
    for (r, c), room in sorted(rooms, key=key):
        is_goal = goal is not None and room == goal
        size = font * (1.25 if is_goal else 1.0)
        half_w = (0.32 * len(room) + 0.3) * em * (size / font)
        half_h = 0.75 * em * (size / font)
        box = (c - half_w, c + half_w, r - half_h, r + half_h)
        if any(box[0] < b[1] and b[0] < box[1] and box[2] < b[3] and b[2] < box[3]
               for b in placed):
            continue
        placed.append(box)
        drawn += 1
        # An id under the agent's dot is drawn just above its cell instead.
        r_text, va = (r - 0.5, "bottom") if near is not None and (r, c) == tuple(near) \
            else (r, "center")
        ax.text(c, r_text, room, fontsize=size, ha="center", va=va,
                color=hex_colour(MARKS["room"]), fontweight="bold" if is_goal else "normal",
                zorder=5, parse_math=False,
                bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none",
                      "alpha": 0.8})
    return (drawn, len(rooms))


def sign_key(labels: Mapping[Cell, Label]) -> list[tuple[int, Cell, str]]:
    """The signs among ``labels`` numbered 1, 2, ... in reading order (top to bottom,
    left to right), with their text."""
    signs = sorted((cell, str(lab.sign)) for cell, lab in labels.items()
                   if lab.sign is not None)
    return [(i + 1, cell, text) for i, (cell, text) in enumerate(signs)]


def draw_signs(ax: Axes, signs: Sequence[tuple[int, Cell, str]], *, cell_pt: float) -> None:
    """Signs as numbered blue dots (their text is in the key)."""
    if not signs:
        return
    size_pt = float(np.clip(1.1 * cell_pt, 11.0, 16.0))  # a digit inside stays readable
    pts = np.asarray([cell for _, cell, _ in signs], dtype=float)
    ax.scatter(pts[:, 1], pts[:, 0], s=size_pt ** 2, c=hex_colour(MARKS["sign"]),
               edgecolors="white", linewidths=0.6, zorder=4)
    for n, (r, c), _ in signs:
        ax.text(c, r, str(n), fontsize=max(5.0, size_pt * 0.62), ha="center", va="center",
                color="white", fontweight="bold", zorder=4.5, parse_math=False)


def key_text(signs: Sequence[tuple[int, Cell, str]], width: int = 110) -> str:
    """The signs' key: ``1: Rooms 101-109 left`` a line (long texts wrapped)."""
    lines = []
    for n, _, text in signs:
        lines += textwrap.wrap(f"{n}: {' '.join(text.split())}", width=width,
                               subsequent_indent="    ") or [f"{n}:"]
    return "\n".join(lines)


def draw_marks(ax: Axes, *, path: Sequence[Cell], agent: Cell | None,
               subgoal: Cell | None, cell_pt: float, start: Cell | None = None) -> None:
    """The path so far (orange), where it started, the subgoal (magenta X) and the
    agent (green dot), the agent above the subgoal (a dot on its X stays visible)."""
    lw = float(np.clip(0.35 * cell_pt, 1.0, 2.5))
    if len(path) > 1:
        pts = np.asarray(path, dtype=float)
        ax.plot(pts[:, 1], pts[:, 0], color=hex_colour(MARKS["path"]), linewidth=lw,
                solid_capstyle="round", zorder=3)
    mark = float(np.clip(1.3 * cell_pt, 6.0, 14.0))
    if start is not None:
        ax.scatter([start[1]], [start[0]], s=mark ** 2, marker="s", facecolors="none",
                   edgecolors=hex_colour(MARKS["start"]), linewidths=1.2, zorder=6)
    if subgoal is not None:
        ax.scatter([subgoal[1]], [subgoal[0]], s=(mark * 1.35) ** 2, marker="X",
                   c=hex_colour(MARKS["subgoal"]), edgecolors="white", linewidths=0.6,
                   zorder=7)
    if agent is not None:
        ax.scatter([agent[1]], [agent[0]], s=(mark * 0.75) ** 2, c=hex_colour(MARKS["agent"]),
                   edgecolors="black", linewidths=0.7, zorder=8)


def legend_handles(*, unknown: bool = True, subgoal: bool = True, start: bool = False,
                   goal_cells: bool = False, ids: tuple[int, int] | None = None,
                   signs: bool = True, goal: bool = True) -> list[Artist]:
    """The legend of a map picture: every colour and mark it uses, and how many of the
    room ids it could draw."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    def patch(rgb: tuple[int, int, int], label: str) -> Patch:
        return Patch(facecolor=hex_colour(rgb), edgecolor="#555555", linewidth=0.5,
                     label=label)

    def dot(rgb: tuple[int, int, int], label: str, marker: str = "o", **kw: Any) -> Line2D:
        kw.setdefault("markerfacecolor", hex_colour(rgb))
        return Line2D([], [], linestyle="none", marker=marker, markersize=8, label=label,
                      **kw)

    out: list[Artist] = [patch(COLOURS[CellKind.FREE], "free"),
                         patch(COLOURS[CellKind.WALL], "wall"),
                         patch(COLOURS[CellKind.DOOR], "door")]
    if unknown:
        out.append(patch(UNKNOWN_GREY, "not seen yet"))
    if goal_cells:
        out.append(patch(MARKS["goal"], "goal room"))
    if signs:
        out.append(dot(MARKS["sign"], "sign (numbered: see the key)",
                       markeredgecolor="white"))
    if ids is not None:
        drawn, total = ids
        notes = (["goal bold"] if goal else []) + (
            [f"{drawn} of {total} drawn, the rest would overlap"] if drawn < total else [])
        label = "room id" + (f" ({'; '.join(notes)})" if notes else "")
        out.append(Line2D([], [], linestyle="none", marker="$101$", markersize=14,
                          color=hex_colour(MARKS["room"]), label=label))
    out.append(Line2D([], [], color=hex_colour(MARKS["path"]), linewidth=2, label="path"))
    if start:
        out.append(dot(MARKS["start"], "start", marker="s",
                       markeredgecolor=hex_colour(MARKS["start"]), markerfacecolor="none"))
    out.append(dot(MARKS["agent"], "agent", markeredgecolor="black"))
    if subgoal:
        out.append(dot(MARKS["subgoal"], "subgoal or frontier it heads for", marker="X",
                       markeredgecolor="white"))
    return out
