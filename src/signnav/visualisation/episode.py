"""A picture of one episode: the map (Fig. 2 style) with the path taken drawn over it."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from signnav.visualisation.render import SIGN_COLOUR, figure_inches, map_image
from signnav.world.cells import Cell
from signnav.world.grid import GridMap

__all__ = ["render_episode"]


def render_episode(
    grid_map: GridMap,
    path: Sequence[Cell],
    out: str | Path,
    *,
    goal: str | None = None,
    title: str | None = None,
    dpi: int = 120,
) -> Path:
    """Write a PNG of ``grid_map`` with ``path`` (start green, end red, goal cells gold)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib import pyplot as plt

    rows, cols = grid_map.shape
    scale = 0.5 if max(rows, cols) <= 20 else 0.06
    fig, ax = plt.subplots(figsize=figure_inches(rows, cols, scale, dpi), dpi=dpi)
    try:
        image = map_image(grid_map).copy()
        if goal is not None:
            image[grid_map.goal_mask(goal)] = (255, 215, 0)
        ax.imshow(image, interpolation="nearest")
        signs = np.array(list(grid_map.signs), dtype=float).reshape(-1, 2)
        if len(signs):
            ax.scatter(signs[:, 1], signs[:, 0], s=12, c=SIGN_COLOUR, zorder=3)
        if path:
            pts = np.array(path, dtype=float)
            ax.plot(pts[:, 1], pts[:, 0], color="#d62728", linewidth=1.2, alpha=0.8, zorder=4)
            ax.scatter([pts[0, 1]], [pts[0, 0]], s=40, c="#2ca02c", zorder=5, label="start")
            ax.scatter([pts[-1, 1]], [pts[-1, 0]], s=40, c="#d62728", zorder=5, label="end")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(title or grid_map.name, fontsize=9)
        fig.tight_layout()
        out = Path(out)
        fig.savefig(out)
    finally:
        plt.close(fig)
    return out
