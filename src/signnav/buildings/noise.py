"""A seeded scan-noise model: what a floor looks like after a phone scan (Polycam).

Applied to a clean floor, in order: ragged wall edges (cells flipped either way along
wall boundaries), small gaps knocked in walls, clutter blobs in rooms and corridors,
speckle obstacles, and narrowed doorways (wall nubs beside doors). The protected cells
(labelled doors, their corridor cells, sign sites, the start) never change, and a repair
pass reopens the clean floor's shortest path to any room the noise cut off.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from signnav.planning.bfs import bfs, bfs_distances
from signnav.world.cells import DELTAS, Cell, CellKind
from signnav.world.grid import reach_groups

__all__ = ["NoiseModel", "apply_noise"]


@dataclass(frozen=True, slots=True, kw_only=True)
class NoiseModel:
    """Noise levels. Rates are per eligible cell; counts are per map."""

    ragged: float = 0.08
    speckle: float = 0.004
    blobs: int = 40
    blob_size: tuple[int, int] = (2, 6)
    gaps: int = 12
    narrow: float = 0.3


def _boundary(kinds: NDArray[np.int8]) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """(wall cells touching free ones, free cells touching walls), 4-connected."""
    wall = kinds == CellKind.WALL
    free = kinds == CellKind.FREE
    cross = ndimage.generate_binary_structure(2, 1)
    return (wall & ndimage.binary_dilation(free, cross),
            free & ndimage.binary_dilation(wall, cross))


def apply_noise(kinds: NDArray[np.int8], model: NoiseModel, rng: np.random.Generator, *,
                protect: Iterable[Cell], rooms: dict[str, list[Cell]], start: Cell
                ) -> NDArray[np.int8]:
    """A noisy copy of ``kinds`` in which every room in ``rooms`` stays reachable."""
    clean = kinds.copy()
    out = kinds.copy()
    rows, cols = out.shape
    keep = np.zeros(out.shape, dtype=bool)
    keep[0, :] = keep[-1, :] = keep[:, 0] = keep[:, -1] = True
    for r, c in protect:
        keep[max(0, r - 1):r + 2, max(0, c - 1):c + 2] = True
    keep |= clean == CellKind.DOOR
    keep.ravel()[reach_groups(clean == CellKind.FREE, list(rooms.values()))[0]] = True

    # ragged edges: walls bulge into free space and free space bites into walls
    wall_edge, free_edge = _boundary(out)
    bulge = free_edge & (rng.random(out.shape) < model.ragged) & ~keep
    bite = wall_edge & (rng.random(out.shape) < model.ragged / 2) & ~keep
    out[bulge] = CellKind.WALL
    out[bite] = CellKind.FREE

    # gaps: short openings in thin interior walls
    thin = (clean == CellKind.WALL) & ~keep
    thin &= (np.roll(clean, 1, 0) == CellKind.FREE) & (np.roll(clean, -1, 0) == CellKind.FREE) | \
            (np.roll(clean, 1, 1) == CellKind.FREE) & (np.roll(clean, -1, 1) == CellKind.FREE)
    cand = np.argwhere(thin)
    if len(cand):
        for i in rng.choice(len(cand), size=min(model.gaps, len(cand)), replace=False):
            r, c = cand[i]
            out[r, c] = CellKind.FREE

    # clutter blobs on free cells (furniture, scan holes)
    free_cells = np.argwhere((out == CellKind.FREE) & ~keep)
    for _ in range(model.blobs):
        if not len(free_cells):
            break
        r, c = free_cells[int(rng.integers(len(free_cells)))]
        h = int(rng.integers(model.blob_size[0], model.blob_size[1] + 1))
        w = int(rng.integers(model.blob_size[0], model.blob_size[1] + 1))
        blob = np.zeros(out.shape, dtype=bool)
        blob[r:r + h, c:c + w] = rng.random((min(h, rows - r), min(w, cols - c))) < 0.75
        out[blob & (out == CellKind.FREE) & ~keep] = CellKind.WALL

    # speckle
    speck = (out == CellKind.FREE) & (rng.random(out.shape) < model.speckle) & ~keep
    out[speck] = CellKind.WALL

    # narrowed doorways: nubs of wall next to the corridor cell in front of doors
    for r, c in np.argwhere(clean == CellKind.DOOR):
        if rng.random() >= model.narrow:
            continue
        for dr, dc in DELTAS:
            fr, fc = r + int(dr), c + int(dc)
            if not (0 <= fr < rows and 0 <= fc < cols) or clean[fr, fc] != CellKind.FREE:
                continue
            # the two cells beside the front cell, along the wall
            for sr, sc in ((int(dc), int(dr)), (-int(dc), -int(dr))):
                nr, nc = fr + sr, fc + sc
                if 0 <= nr < rows and 0 <= nc < cols and not keep[nr, nc] \
                        and rng.random() < 0.5:
                    out[nr, nc] = CellKind.WALL

    out[keep] = clean[keep]
    _repair(out, clean, rooms, start)
    return out


def _repair(out: NDArray[np.int8], clean: NDArray[np.int8], rooms: dict[str, list[Cell]],
            start: Cell) -> None:
    """Reopen the clean shortest path to every room the noise cut off from ``start``."""
    clean_free = clean == CellKind.FREE
    clean_bfs = None
    reach, bounds = reach_groups(clean_free, list(rooms.values()))
    reached = bfs_distances(out == CellKind.FREE, [start]) >= 0
    for lo, hi in itertools.pairwise(bounds):
        goal = np.unique(reach[lo:hi])  # flat, in row-major order
        if reached.ravel()[goal].any():
            continue
        if clean_bfs is None:
            clean_bfs = bfs(clean_free, [start])
        dist = clean_bfs.dist.ravel()[goal]
        if (dist < 0).all():
            continue
        # the nearest, the first in row-major order among equally near ones
        best = int(goal[np.where(dist >= 0, dist, np.iinfo(np.int32).max).argmin()])
        for cell in clean_bfs.path_to(divmod(best, clean.shape[1])):
            out[cell] = CellKind.FREE
        reached = bfs_distances(out == CellKind.FREE, [start]) >= 0
