"""SE(2) poses and the frame that anchors a grid to the world (Section V-C of the paper).

A :class:`GridFrame` follows the ROS ``map_server`` convention, so a map imported from
nav2 keeps its frame as is: ``origin`` is the pose of the *lower-left corner* of the
grid (x, y in metres, ``heading`` in radians: the direction of the grid's column axis),
``resolution`` is metres a cell, and row 0 is the *top* row. The centre of cell
``(r, c)`` is at ``u = (c + 0.5) * res`` along the columns and ``v = (rows - 1 - r +
0.5) * res`` up the rows, rotated by ``heading`` and shifted by ``origin``.

Yaws are counter-clockwise from the frame's x axis, as in ROS and the Spot SDK: with
``heading = 0`` a move ``right`` (column + 1) has yaw 0 and a move ``up`` (row - 1)
has yaw pi/2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError
from signnav.world.cells import ACTION_DELTAS, Action, Cell
from signnav.world.files import check_number
from signnav.world.grid import GridMap
from signnav.world.levels import MultiLevelMap

__all__ = ["GridFrame", "Pose2D", "wrap_angle"]


def wrap_angle(angle: float) -> float:
    """``angle`` in (-pi, pi]."""
    wrapped = math.remainder(angle, 2.0 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped


@dataclass(frozen=True, slots=True)
class Pose2D:
    """An SE(2) pose, or the transform ``a_T_b`` that maps points of frame b into frame a."""

    x: float
    y: float
    yaw: float

    def __mul__(self, other: Pose2D) -> Pose2D:
        """Composition: ``a_T_b * b_T_c = a_T_c``."""
        cos, sin = math.cos(self.yaw), math.sin(self.yaw)
        return Pose2D(self.x + cos * other.x - sin * other.y,
                      self.y + sin * other.x + cos * other.y,
                      wrap_angle(self.yaw + other.yaw))

    def inverse(self) -> Pose2D:
        """``b_T_a`` of ``a_T_b``."""
        cos, sin = math.cos(self.yaw), math.sin(self.yaw)
        return Pose2D(-cos * self.x - sin * self.y, sin * self.x - cos * self.y,
                      wrap_angle(-self.yaw))

    def distance(self, other: Pose2D) -> float:
        """Euclidean distance between the positions."""
        return math.hypot(self.x - other.x, self.y - other.y)

    def is_finite(self) -> bool:
        """Whether x, y and yaw are all finite numbers (a pose that can be trusted at all)."""
        return math.isfinite(self.x) and math.isfinite(self.y) and math.isfinite(self.yaw)

    def to_list(self) -> list[float]:
        return [round(self.x, 6), round(self.y, 6), round(self.yaw, 6)]

    @classmethod
    def from_list(cls, value: Any, what: str = "pose") -> Pose2D:
        """``[x, y, yaw]`` of three finite numbers (not strings, not booleans)."""
        if not isinstance(value, list | tuple) or len(value) != 3:
            raise ConfigError(f"{what} must be [x, y, yaw], three numbers (got {value!r})")
        x, y, yaw = (check_number(v, f"{what} {axis}") for v, axis in zip(
            value, ("x", "y", "yaw"), strict=True))
        return cls(x, y, yaw)


@dataclass(frozen=True, slots=True, kw_only=True)
class GridFrame:
    """Where a ``rows`` x ``cols`` grid lies in the world (the map frame)."""

    rows: int
    cols: int
    resolution: float = 1.0
    origin_x: float = 0.0
    origin_y: float = 0.0
    heading: float = 0.0

    def __post_init__(self) -> None:
        if not (self.resolution > 0 and math.isfinite(self.resolution)):
            raise ConfigError(f"frame resolution must be > 0 metres a cell, and finite "
                              f"(got {self.resolution!r})")
        if self.rows < 1 or self.cols < 1:
            raise ConfigError(f"a frame needs a grid of at least 1 x 1 (got {self.rows} x "
                              f"{self.cols})")
        for name in ("origin_x", "origin_y", "heading"):
            if not math.isfinite(getattr(self, name)):
                raise ConfigError(f"frame {name} must be a finite number (got "
                                  f"{getattr(self, name)!r})")

    @classmethod
    def from_map(cls, grid_map: GridMap | MultiLevelMap, *, resolution: float | None = None,
                 origin: tuple[float, float] | None = None,
                 heading: float | None = None) -> GridFrame:
        """The frame of ``grid_map`` (of every floor of a building): its ``meta.frame`` (a
        nav2 import has one), with any of ``resolution``, ``origin`` (x, y) and ``heading``
        (radians) overriding it.

        A map without ``meta.frame`` needs ``resolution`` (the origin and heading then
        default to 0).
        """
        meta = grid_map.meta.get("frame") or {}
        if resolution is None and "resolution" not in meta:
            raise ConfigError(f"map {grid_map.name!r} has no metric frame: give the frame's "
                              "resolution (metres a cell), origin and heading")
        res = float(resolution if resolution is not None else meta["resolution"])
        mo = [*meta.get("origin", [0.0, 0.0, 0.0]), 0.0, 0.0, 0.0]
        x0, y0 = origin if origin is not None else (float(mo[0]), float(mo[1]))
        yaw = heading if heading is not None else float(mo[2])
        rows, cols = grid_map.shape
        return cls(rows=rows, cols=cols, resolution=res, origin_x=float(x0),
                   origin_y=float(y0), heading=float(yaw))

    # -- cells and poses -------------------------------------------------------------------
    def _to_world(self, u: float, v: float) -> tuple[float, float]:
        cos, sin = math.cos(self.heading), math.sin(self.heading)
        return self.origin_x + cos * u - sin * v, self.origin_y + sin * u + cos * v

    def _to_grid(self, x: float, y: float) -> tuple[float, float]:
        cos, sin = math.cos(self.heading), math.sin(self.heading)
        dx, dy = x - self.origin_x, y - self.origin_y
        return cos * dx + sin * dy, -sin * dx + cos * dy

    def contains(self, cell: Cell) -> bool:
        return 0 <= cell[0] < self.rows and 0 <= cell[1] < self.cols

    def cell_centre(self, cell: Cell) -> tuple[float, float]:
        """World (x, y) of the centre of ``cell``."""
        r, c = cell
        return self._to_world((c + 0.5) * self.resolution,
                              (self.rows - 1 - r + 0.5) * self.resolution)

    def cell_pose(self, cell: Cell, direction: Action | None = None) -> Pose2D:
        """The pose at the centre of ``cell``, facing ``direction`` (default: the column axis)."""
        x, y = self.cell_centre(cell)
        yaw = self.yaw_of(direction) if direction is not None else wrap_angle(self.heading)
        return Pose2D(x, y, yaw)

    def cell_coords(self, x: float, y: float) -> tuple[float, float]:
        """Continuous (row, col) of a world point: integers at cell centres."""
        u, v = self._to_grid(x, y)
        return self.rows - 1 - (v / self.resolution - 0.5), u / self.resolution - 0.5

    def cell_of(self, x: float, y: float) -> Cell:
        """The cell containing the world point (x, y) (it may lie outside the grid)."""
        r, c = self.cell_coords(x, y)
        return (round(r), round(c))

    def yaw_of(self, direction: Action) -> float:
        """World yaw of a move in ``direction``."""
        dr, dc = ACTION_DELTAS[Action(direction)]
        return wrap_angle(self.heading + math.atan2(-dr, dc))

    def direction_of(self, yaw: float) -> Action:
        """The grid direction nearest to the world yaw ``yaw``."""
        rel = wrap_angle(yaw - self.heading)
        quadrant = round(rel / (math.pi / 2)) % 4  # 0 right, 1 up, 2 left, 3 down
        return (Action.RIGHT, Action.UP, Action.LEFT, Action.DOWN)[quadrant]

    def nearest_free(self, free: NDArray[np.bool_], x: float, y: float) -> tuple[Cell, float]:
        """The free cell whose centre is nearest to (x, y), and that distance in metres."""
        cells = _free_cells(free)
        if not len(cells):
            raise ConfigError("the map has no free cell")
        r, c = self.cell_coords(x, y)
        with np.errstate(over="ignore"):  # a point far beyond the map is inf away: lost
            d2 = (cells[:, 0] - r) ** 2 + (cells[:, 1] - c) ** 2
        i = int(np.argmin(d2))
        return (int(cells[i, 0]), int(cells[i, 1])), float(math.sqrt(d2[i])) * self.resolution

    def to_dict(self) -> dict[str, Any]:
        return {"resolution": self.resolution, "origin": [self.origin_x, self.origin_y],
                "heading_deg": round(math.degrees(self.heading), 9),
                "rows": self.rows, "cols": self.cols}


def _free_cells(free: NDArray[np.bool_]) -> NDArray[np.float64]:
    cells: NDArray[np.float64] = np.argwhere(free).astype(np.float64)
    return cells
