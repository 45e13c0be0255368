"""Calibration: the fixed transform from the grid's map frame to the robot's odometry frame.

The robot stands at a known cell facing a known grid direction (or yaw); its odometry
then reads ``odom_T_body``, and the grid frame puts the same body at ``grid_T_body`` (the
cell's centre and that yaw). So ``odom_T_grid = odom_T_body * inverse(grid_T_body)``,
and any cell's pose in the grid's map frame is a goal in the odometry frame:
``odom_T_goal = odom_T_grid * grid_T_goal``.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from signnav.errors import ConfigError, RobotError
from signnav.robot.frame import GridFrame, Pose2D
from signnav.world.cells import Action, Cell
from signnav.world.files import check_number

__all__ = ["CALIBRATION_FORMAT", "Calibration", "facing_yaw"]

CALIBRATION_FORMAT = "signnav-calibration/1"


def facing_yaw(frame: GridFrame, facing: str | float) -> float:
    """World yaw of a facing: a grid direction (up, down, left, right) or degrees."""
    if isinstance(facing, str):
        try:
            return frame.yaw_of(Action[facing.strip().upper()])
        except KeyError:
            raise ConfigError(f"facing must be up, down, left, right or a yaw in degrees "
                              f"(got {facing!r})") from None
    return math.radians(check_number(facing, "facing (up, down, left, right or a yaw in "
                                             "degrees)"))


@dataclass(frozen=True, slots=True, kw_only=True)
class Calibration:
    """``odom_T_grid``, and where it was taken (``cell``, ``facing``) for the record."""

    odom_T_grid: Pose2D
    cell: Cell | None = None
    facing: str | float | None = None

    def __post_init__(self) -> None:
        if not self.odom_T_grid.is_finite():
            raise ConfigError(f"calibration odom_T_grid must be finite (got "
                              f"{self.odom_T_grid}); re-calibrate")

    @classmethod
    def identity(cls) -> Calibration:
        """The robot's pose is already in the grid's map frame (e.g. nav2 with AMCL)."""
        return cls(odom_T_grid=Pose2D(0.0, 0.0, 0.0))

    @classmethod
    def from_stance(cls, frame: GridFrame, cell: Cell, facing: str | float,
                    odom_T_body: Pose2D) -> Calibration:
        """Calibrate from the robot standing at ``cell``, facing ``facing``, whose
        odometry reads ``odom_T_body``."""
        if not frame.contains(cell):
            raise ConfigError(f"calibration cell {list(cell)} is outside the "
                              f"{frame.rows} x {frame.cols} grid")
        if not odom_T_body.is_finite():
            raise RobotError(f"the robot's pose at calibration is not finite "
                             f"({odom_T_body.to_list()}): its odometry cannot be trusted; "
                             "nothing was sent to it")
        x, y = frame.cell_centre(cell)
        grid_T_body = Pose2D(x, y, facing_yaw(frame, facing))
        return cls(odom_T_grid=odom_T_body * grid_T_body.inverse(), cell=cell, facing=facing)

    def to_odom(self, grid_pose: Pose2D) -> Pose2D:
        """A pose of the grid's map frame in the odometry frame."""
        return self.odom_T_grid * grid_pose

    def to_grid(self, odom_pose: Pose2D) -> Pose2D:
        """A pose of the odometry frame in the grid's map frame."""
        return self.odom_T_grid.inverse() * odom_pose

    # -- files ---------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        return {"format": CALIBRATION_FORMAT, "odom_T_grid": self.odom_T_grid.to_list(),
                "cell": list(self.cell) if self.cell is not None else None,
                "facing": self.facing}

    @classmethod
    def from_dict(cls, d: Any, where: str = "calibration") -> Calibration:
        if not isinstance(d, dict) or d.get("format") != CALIBRATION_FORMAT:
            raise ConfigError(f"{where}: not a {CALIBRATION_FORMAT} file")
        cell = d.get("cell")
        try:
            parsed = (int(cell[0]), int(cell[1])) if cell is not None else None
        except (TypeError, ValueError, IndexError):
            raise ConfigError(f"{where}: cell must be [row, col] (got {cell!r})") from None
        facing = d.get("facing")
        if facing is not None and not isinstance(facing, str):
            check_number(facing, f"{where}: facing (a direction or degrees)")
        return cls(odom_T_grid=Pose2D.from_list(d.get("odom_T_grid"), f"{where}: odom_T_grid"),
                   cell=parsed, facing=facing)

    def save(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict(), indent=2) + "\n", encoding="utf-8")

    @classmethod
    def load(cls, path: str | Path) -> Calibration:
        p = Path(path)
        from signnav.world.files import loads_json, read_text

        data = loads_json(read_text(p, "calibration", ConfigError), f"{p}: calibration",
                          ConfigError)
        return cls.from_dict(data, str(p))
