"""Deployment on a robot (Section V-C of the paper): the grid anchored to the world.

* :mod:`~signnav.robot.frame`: SE(2) poses and the :class:`GridFrame` (cell <-> pose);
* :mod:`~signnav.robot.calibration`: ``odom_T_grid`` from a known stance;
* :mod:`~signnav.robot.base`: the :class:`Robot` protocol;
* :mod:`~signnav.robot.sim`, :mod:`~signnav.robot.spot`, :mod:`~signnav.robot.ros2`:
  a simulated robot with faults, Boston Dynamics Spot, ROS 2 / nav2 via rosbridge;
* :mod:`~signnav.robot.loop`: the deployment loop; :mod:`~signnav.robot.config` and
  :mod:`~signnav.robot.session`: the ``signnav-robot/1`` config behind ``signnav deploy``.

The Spot and ROS 2 modules import their SDKs only when used (``signnav[spot]``,
``signnav[ros]``).
"""

from __future__ import annotations

from signnav.robot.base import MoveResult, Robot
from signnav.robot.calibration import Calibration
from signnav.robot.frame import GridFrame, Pose2D
from signnav.robot.loop import DeployLimits, DeployLog, DeployResult, deploy, replay_path
from signnav.robot.sim import SimClock, SimFaults, SimulatedRobot

__all__ = [
    "Calibration",
    "DeployLimits",
    "DeployLog",
    "DeployResult",
    "GridFrame",
    "MoveResult",
    "Pose2D",
    "Robot",
    "SimClock",
    "SimFaults",
    "SimulatedRobot",
    "deploy",
    "replay_path",
]
