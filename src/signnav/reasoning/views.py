"""Partial views of a map: what an agent at a cell would know (for ``predict`` and the
reasoning test set).

A view is the line-of-sight window at the agent's cell, plus the windows along any cells
it walked, plus any cells marked seen. The result is the same :class:`Snapshot` the
agent's memory gives the policies.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np
from numpy.typing import NDArray

from signnav.agent.memory import AgentMemory, Snapshot
from signnav.errors import ConfigError
from signnav.world.cells import Cell
from signnav.world.grid import GridMap
from signnav.world.observation import fit_view, visible_window

__all__ = ["parse_seen_mask", "reveal", "walk"]


def walk(waypoints: Sequence[Cell]) -> list[Cell]:
    """The cells of straight (row- or column-aligned) segments joining ``waypoints``."""
    out: list[Cell] = []
    for i, (r, c) in enumerate(waypoints):
        if i == 0:
            out.append((r, c))
            continue
        pr, pc = waypoints[i - 1]
        if pr != r and pc != c:
            raise ConfigError(f"walked segment {[pr, pc]} -> {[r, c]} is not straight; "
                              "add a corner waypoint")
        n = max(abs(r - pr), abs(c - pc))
        for k in range(1, n + 1):
            out.append((pr + (r - pr) * k // n, pc + (c - pc) * k // n))
    return out


def _observe(grid_map: GridMap, at: Cell, view: int) -> dict[str, object]:
    k = view
    h = k // 2
    rows, cols = grid_map.shape
    r0, c0 = at[0] - h, at[1] - h
    window = np.full((k, k), 1, dtype=np.int8)
    inside = np.zeros((k, k), dtype=bool)
    sr0, sc0 = max(0, r0), max(0, c0)
    sr1, sc1 = min(rows, r0 + k), min(cols, c0 + k)
    window[sr0 - r0:sr1 - r0, sc0 - c0:sc1 - c0] = grid_map.kinds[sr0:sr1, sc0:sc1]
    inside[sr0 - r0:sr1 - r0, sc0 - c0:sc1 - c0] = True
    visible = visible_window(window > 0, inside)
    kinds = np.where(visible, window, -1).astype(np.int8)
    occupancy = np.where(visible, (window > 0).astype(np.int8), -1).astype(np.int8)
    labels = []
    for (r, c), lab in grid_map.labels.items():
        if 0 <= r - r0 < k and 0 <= c - c0 < k and visible[r - r0, c - c0]:
            labels.append({"cell": (r, c), "room": lab.room or "", "sign": lab.sign or "",
                           "facing": lab.facing or ""})
    return {"occupancy": occupancy, "kinds": kinds, "position": np.array(at), "labels": labels}


def reveal(
    grid_map: GridMap,
    at: Cell,
    *,
    view: int,
    walked: Iterable[Cell] = (),
    seen: NDArray[np.bool_] | None = None,
) -> Snapshot:
    """What an agent standing at ``at`` knows after walking ``walked`` (in order).

    Args:
        grid_map: The ground truth.
        at: The agent's cell (free).
        view: Window size k (odd).
        walked: Cells it stood on before, each revealing its window.
        seen: Extra cells it knows (e.g. from a ``--seen`` file), with their labels.
    """
    k = fit_view(view, grid_map.shape)
    if not grid_map.is_free(at):
        raise ConfigError(f"cell {list(at)} is not a free cell of map {grid_map.name!r}")
    memory = AgentMemory(grid_map.shape)
    if seen is not None:
        if seen.shape != grid_map.shape:
            raise ConfigError(f"the seen mask is {seen.shape[0]} x {seen.shape[1]} but the map "
                              f"is {grid_map.shape[0]} x {grid_map.shape[1]}")
        memory.reveal(seen, grid_map.occupied.astype(np.int8), grid_map.kinds,
                      {c: lab for c, lab in grid_map.labels.items() if seen[c]})
    for cell in [*walked, at]:
        if not grid_map.is_free(cell):
            raise ConfigError(f"walked cell {list(cell)} is not free in map {grid_map.name!r}")
        memory.update(_observe(grid_map, cell, k))
    return memory.snapshot()


def parse_seen_mask(text: str, shape: tuple[int, int], *, source: str = "<seen>") -> \
        NDArray[np.bool_]:
    """A seen mask from text: one line a row, ``?`` (or space) unseen, any other character seen."""
    lines = [ln for ln in text.splitlines() if ln.strip() != "" or ln == ""]
    while lines and lines[-1] == "":
        lines.pop()
    if len(lines) != shape[0]:
        raise ConfigError(f"{source}: has {len(lines)} rows but the map has {shape[0]}; "
                          "give one line a row, '?' for unseen cells")
    mask = np.zeros(shape, dtype=bool)
    for r, line in enumerate(lines):
        if len(line) != shape[1]:
            raise ConfigError(f"{source}: row {r} has {len(line)} cells but the map has "
                              f"{shape[1]} columns")
        mask[r] = [ch not in "? " for ch in line]
    return mask
