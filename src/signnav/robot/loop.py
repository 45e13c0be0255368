"""The deployment loop: the simulator's policies driving a real (or simulated) robot.

Each step (Section V-C of the paper): read the robot's odometry pose, take it to the
grid through the calibration and re-localise to the nearest free cell of the map; stop
if that cell reaches the goal; build the observation around it with the simulator's own
sensor code (:class:`~signnav.world.observation.GridSensor`); let the policy act; turn
the action into the next waypoint (the neighbouring cell's centre, with the yaw of the
move) and send it. With a directional sensor an action away from the heading is a turn
in place (the same cell, the new yaw), as in the simulator.

A pose that cannot be trusted (not finite, or farther than ``relocalise_m`` from every
free cell) stops the robot with a :class:`RobotError` before anything is sent from it; so
does a robot call that fails in a way its adapter did not foresee. A waypoint that is
not a free cell of the map, or lies farther than ``max_step_m`` from the robot, is
refused and not sent; the robot stays, and the policy learns that the
move did not happen (as a move into a wall in the simulator). The robot is stopped when
the loop ends, whatever ends it: the goal, the step limit, the timeout, too many failed
moves, Ctrl-C or any exception. Every pose, command and outcome is one JSON line of the
log; :func:`replay_path` reads the cells back for the episode figures.

In a building of levels (a :class:`~signnav.world.levels.MultiLevelMap`, one frame for
every floor) the loop knows the robot's level and observes on it; a link is a waypoint of
its own: when the policy asks to go up or down on a stairs or lift cell, the loop asks
the robot to ride (:class:`~signnav.robot.base.LinkRider`) to the link's cell on the next
floor it serves, with ``ride_timeout_s``; a ride not made (the lift did not come) leaves
the robot on its floor and counts as a failed move. The robot says which links it can
take: the policy is shown only those (the others are floor like any other), and a goal
the robot cannot reach with them is a one-line error before anything moves.

With ``perception="ocr"`` the text comes from the robot's own cameras, not from the
map's annotations: each step the loop asks the robot for its images
(:class:`~signnav.robot.camera.CameraRobot`), places them in the grid through the
calibration (:func:`~signnav.robot.camera.image_frame`) and reads them with the
simulator's reader (:class:`~signnav.perception.OcrPerception`); occupancy still comes
from the map (the robot localises in it). A camera that gives no image or a broken one,
or an image service that fails, is a ``skipped-reading`` event of the log: the robot
goes on with the text it has. Each reading is a ``read`` event. (On another floor the
reader starts afresh: what it read is in the policy's memory of that floor.)
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any, Literal, TypeVar

from signnav.errors import ConfigError, RobotError
from signnav.perception import Perception, PerceptionSpec, make_perception, parse_perception
from signnav.policies.base import Policy, Task, build_policy
from signnav.registry import Spec
from signnav.robot.base import LinkRider, MoveResult, Robot, rides
from signnav.robot.calibration import Calibration
from signnav.robot.camera import CameraRobot, Capture, image_frame
from signnav.robot.frame import GridFrame, Pose2D
from signnav.world.cells import ACTION_DELTAS, Action, Cell
from signnav.world.env import (
    DEFAULT_HORIZON,
    DEFAULT_VIEW,
    link_items,
    links_in_view,
    resolve_goal,
)
from signnav.world.grid import GridMap
from signnav.world.levels import LevelAction, MultiLevelMap, as_levels, is_level_action
from signnav.world.observation import (
    CAMERA_DEFAULTS,
    GridSensor,
    SensorSpec,
    check_view,
    fit_view,
    parse_sensor,
)

if TYPE_CHECKING:
    from signnav.reasoning.base import Reasoner

__all__ = ["DeployLimits", "DeployLog", "DeployResult", "StopReason", "deploy", "replay_floors",
           "replay_path"]

StopReason = Literal["reached", "exhausted", "steps", "timeout", "failed-moves"]
_T = TypeVar("_T")


@dataclass(frozen=True, slots=True, kw_only=True)
class DeployLimits:
    """Speed and step limits. Distances in metres, times in seconds.

    ``max_step_m`` and ``relocalise_m`` default to 1.5 and 0.75 cells of the frame.
    ``max_steps`` defaults to the map's horizon. ``ride_timeout_s`` bounds a ride on
    stairs or a lift, waiting for the lift included.
    """

    max_step_m: float | None = None
    relocalise_m: float | None = None
    move_timeout_s: float = 30.0
    ride_timeout_s: float = 120.0
    timeout_s: float = 1800.0
    max_steps: int | None = None
    max_failed_moves: int = 5

    def __post_init__(self) -> None:
        for name in ("max_step_m", "relocalise_m", "move_timeout_s", "ride_timeout_s",
                     "timeout_s"):
            value = getattr(self, name)
            if value is not None and not (value > 0 and math.isfinite(value)):
                raise ConfigError(f"limits.{name} must be > 0 (got {value!r})")
        if self.max_steps is not None and self.max_steps < 1:
            raise ConfigError(f"limits.max_steps must be >= 1 (got {self.max_steps})")
        if self.max_failed_moves < 1:
            raise ConfigError(f"limits.max_failed_moves must be >= 1 (got "
                              f"{self.max_failed_moves})")


class DeployLog:
    """JSON lines, one an event, each with the clock's ``t``, written as they happen.

    A log file is created at the first event, so a deployment that fails before it
    starts (an unreachable robot) leaves none behind.
    """

    def __init__(self, path: str | Path | None = None, *, stream: IO[str] | None = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.events: list[dict[str, Any]] = []
        self._fh: IO[str] | None = stream
        self._path = Path(path) if path is not None else None
        self._own = False
        self.clock = clock

    def _open(self) -> IO[str] | None:
        if self._fh is None and self._path is not None and not self._own:
            try:
                self._fh = self._path.open("a", encoding="utf-8")  # closed by close()
            except OSError as exc:
                raise ConfigError(f"{self._path}: cannot write the log "
                                  f"({exc.strerror or exc})") from None
            self._own = True
        return self._fh

    def write(self, event: str, **fields: Any) -> None:
        record = {"t": round(self.clock(), 4), "event": event, **fields}
        self.events.append(record)
        fh = self._open()
        if fh is not None:
            fh.write(json.dumps(record, ensure_ascii=False) + "\n")
            fh.flush()

    def close(self) -> None:
        if self._own and self._fh is not None:
            self._fh.close()
            self._fh = None


@dataclass(slots=True, kw_only=True)
class DeployResult:
    """How a deployment went."""

    goal: str
    reason: StopReason
    steps: int  # decisions taken (moves, turns, rides and refused waypoints)
    path: list[Cell]  # the re-localised cell before each decision, and the last one
    levels: list[int] = field(default_factory=list)  # the level of each path cell
    rides: int = 0  # rides on stairs or lifts made (a building of levels)
    moves: int = 0  # waypoints sent (rides included)
    failed_moves: int = 0  # sent waypoints not reached
    refused: int = 0  # waypoints refused
    elapsed_s: float = 0.0
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def success(self) -> bool:
        return self.reason == "reached"

    def to_dict(self) -> dict[str, Any]:
        out = {"goal": self.goal, "success": self.success, "reason": self.reason,
               "steps": self.steps, "moves": self.moves, "failed_moves": self.failed_moves,
               "refused": self.refused, "elapsed_s": round(self.elapsed_s, 3),
               "path": [list(c) for c in self.path]}
        if self.levels:
            out |= {"levels": list(self.levels), "rides": self.rides}
        return {**out, **self.extra}


def deploy(
    robot: Robot,
    grid_map: GridMap | MultiLevelMap,
    command: str,
    *,
    frame: GridFrame,
    calibration: Calibration,
    method: str | Spec | Policy = "ours",
    reasoner: Reasoner | None = None,
    options: Mapping[str, Any] | None = None,
    sensor: str | SensorSpec | None = None,
    perception: str | PerceptionSpec | Perception | None = None,
    view: int | None = None,
    limits: DeployLimits | None = None,
    log: DeployLog | None = None,
    clock: Callable[[], float] = time.monotonic,
    seed: int = 0,
    floor: int | None = None,
) -> DeployResult:
    """Drive ``robot`` to the room ``command`` names with ``method`` (a registered method
    spec, or a :class:`Policy`); stop it at the end.

    In a building of levels the robot starts on ``floor`` (a floor number; default the
    building's start level) and rides the stairs and lifts it can take.

    ``perception`` is ``truth`` (the default: the map's annotations, as the paper's Spot
    deployment) or ``ocr[:engine=NAME]`` (the robot's camera images read; the robot must
    be a :class:`~signnav.robot.camera.CameraRobot`).

    The robot must already be ready (inside ``with robot:``). Raises :class:`RobotError`
    for a fault (re-raised after the robot is stopped), ``KeyboardInterrupt`` likewise.
    """
    limits = limits or DeployLimits()
    log = log or DeployLog(clock=clock)
    if frame.rows != grid_map.shape[0] or frame.cols != grid_map.shape[1]:
        raise ConfigError(f"the frame is {frame.rows} x {frame.cols} cells but map "
                          f"{grid_map.name!r} is {grid_map.shape[0]} x {grid_map.shape[1]}")
    multi = isinstance(grid_map, MultiLevelMap)
    goal = resolve_goal(grid_map, command)
    building = as_levels(grid_map)
    level = _start_level(building, floor, multi)
    takes = rides(robot)
    if multi and any(link.kind not in takes for link in building.links):
        # The links it cannot take are floor like any other, to the policy as to the plan.
        usable = MultiLevelMap(name=building.name, levels=building.levels,
                               links=tuple(lk for lk in building.links if lk.kind in takes),
                               defaults=building.defaults, start_level=building.start_level,
                               meta=building.meta)
    else:
        usable = building
    goal_masks = building.goal_mask(goal)
    # As NavEnv does: an even or non-positive window is an error, one larger than the map
    # is cut to what already sees all of it (not allocated as asked).
    k = fit_view(check_view(view if view is not None
                            else grid_map.defaults.view or DEFAULT_VIEW), grid_map.shape)
    spec = parse_sensor(sensor)
    reader = _reader(robot, perception)
    # With the robot's cameras, the map gives occupancy only: no frames rendered from it.
    eyes = [GridSensor(lv.map, view=k, sensor=SensorSpec() if reader and spec.camera
                       else spec) for lv in building.levels]
    range_m = (spec.range if spec.camera else float(CAMERA_DEFAULTS["range"])) \
        * frame.resolution
    links_seen = link_items(usable) if multi else []
    max_steps = limits.max_steps or grid_map.defaults.horizon or DEFAULT_HORIZON
    max_step_m = limits.max_step_m or 1.5 * frame.resolution
    relocalise_m = limits.relocalise_m or 0.75 * frame.resolution
    name, policy, reasoner = build_policy(method, reasoner=reasoner,
                                          ground_truth=usable if multi else grid_map,
                                          options=options)
    if multi:
        from signnav.policies.floors import knows_levels, level_by_level

        if not knows_levels(policy):
            policy = level_by_level(method, policy, reasoner, usable, options)

    t0 = clock()
    deadline = t0 + limits.timeout_s
    result = DeployResult(goal=goal, reason="steps", steps=0, path=[])
    log.write("start", robot=robot.name, map=grid_map.name, goal=goal, command=command,
              method=name, sensor=str(spec),
              perception=str(reader.spec) if reader else "truth", view=k,
              frame=frame.to_dict(),
              calibration=calibration.to_dict(), max_steps=max_steps, max_step_m=max_step_m,
              timeout_s=limits.timeout_s,
              **({"floor": building.levels[level].floor, "takes": list(takes)} if multi
                 else {}))
    why = "finished"
    try:
        cell, here = _localise(robot, frame, calibration, building.map_of(level),
                               relocalise_m, log, building.levels[level].floor if multi
                               else None)
        if multi:
            _check_reachable(building, usable, level, cell, goal, goal_masks, robot, takes)
        read_level = level
        if reader is not None:
            reader.reset(building.map_of(level).shape)
        policy.reset(Task(goal=goal, command=command, shape=grid_map.shape, view=k,
                          horizon=max_steps, seed=seed,
                          floors=building.floors if multi else ()))
        failed_in_a_row = 0
        while True:
            result.path.append(cell)
            if multi:
                result.levels.append(level)
            if goal_masks[level][cell]:
                result.reason = "reached"
                break
            if result.steps >= max_steps:
                result.reason = "steps"
                break
            if clock() >= deadline:
                result.reason = "timeout"
                break
            heading = frame.direction_of(here.yaw)
            obs = eyes[level].observe(cell, heading)
            if reader is not None:
                if level != read_level:
                    reader.reset(building.map_of(level).shape)
                    read_level = level
                obs = _read(robot, reader, obs, frame, calibration, range_m, log,
                            result.steps + 1)
            obs["goal"] = command
            if multi:
                obs["level"] = level
                obs["links"] = links_in_view(links_seen[level], cell, obs["occupancy"])
            act = policy.act(obs)
            result.steps += 1
            if act is None:
                result.reason = "exhausted"
                break
            outcome: MoveResult | None = None
            if is_level_action(act):
                outcome, level = _ride(robot, usable, level, cell, LevelAction(act), heading,
                                       frame, calibration, limits, deadline, clock, log,
                                       result)
            else:
                outcome = _walk(robot, usable.map_of(level), cell, here, Action(act),
                                heading, eyes[level].spec.directional, frame, calibration,
                                limits, max_step_m, deadline, clock, log, result)
            if outcome is not None:
                if outcome.reached:
                    failed_in_a_row = 0
                else:
                    result.failed_moves += 1
                    failed_in_a_row += 1
                    if failed_in_a_row >= limits.max_failed_moves:
                        cell, here = _localise(robot, frame, calibration,
                                               building.map_of(level), relocalise_m, log,
                                               building.levels[level].floor if multi
                                               else None)
                        result.path.append(cell)
                        if multi:
                            result.levels.append(level)
                        result.reason = "failed-moves"
                        break
            cell, here = _localise(robot, frame, calibration, building.map_of(level),
                                   relocalise_m, log,
                                   building.levels[level].floor if multi else None)
    except KeyboardInterrupt:
        why = "interrupted"
        raise
    except BaseException as exc:
        why = f"{type(exc).__name__}: {exc}"
        raise
    finally:
        try:
            robot.stop()
        finally:
            result.elapsed_s = clock() - t0
            log.write("stop", why=why)
            if why == "finished":
                log.write("end", **result.to_dict())
    return result


def _reader(robot: Robot, perception: str | PerceptionSpec | Perception | None
            ) -> Perception | None:
    """The perception that reads the robot's cameras, or ``None`` for the map's text."""
    if perception is None:
        return None
    spec = parse_perception(perception) if isinstance(perception, str | PerceptionSpec) \
        else perception.spec
    if spec.kind == "truth":
        return None
    if not isinstance(robot, CameraRobot):  # (before an engine is loaded for nothing)
        raise ConfigError(f"--perception {spec} reads the robot's cameras, and the "
                          f"{robot.name} robot has none")
    return make_perception(spec) if isinstance(perception, str | PerceptionSpec) \
        else perception


def _read(robot: Robot, reader: Perception, obs: dict[str, Any], frame: GridFrame,
          calibration: Calibration, range_m: float, log: DeployLog, step: int
          ) -> dict[str, Any]:
    """``obs`` with the text the robot's cameras show now; every camera that gave no
    usable image is a ``skipped-reading`` event, never a fault."""
    assert isinstance(robot, CameraRobot)
    try:
        capture = robot.images()
        if not isinstance(capture, Capture):
            raise RobotError(f"images() gave {type(capture).__name__}, not a Capture")
    except KeyboardInterrupt:
        raise
    except Exception as exc:  # the image service failed: read nothing this step
        capture = Capture(skipped=(f"{robot.name} images: {type(exc).__name__}: "
                                   f"{' '.join(str(exc).split())[:200]}",))
    skipped = list(capture.skipped)
    frames = []
    for i, shot in enumerate(capture.images):
        try:
            frames.append(image_frame(shot, camera=i, frame=frame, calibration=calibration,
                                      range_m=range_m))
        except Exception as exc:  # a broken image: skip it, read the others
            why = " ".join(str(exc).split())[:200]
            skipped.append(why if isinstance(exc, RobotError) else
                           f"camera {getattr(shot, 'name', i)}: {type(exc).__name__}: {why}")
    obs["frames"] = tuple(frames)
    before = dict(reader.stats())
    seen = reader.perceive(obs)
    after = reader.stats()
    bad_frames = int(after.get("skipped_frames", 0)) - int(before.get("skipped_frames", 0))
    if bad_frames > 0:
        skipped.append(f"{bad_frames} frame(s) empty, black or all glare")
    for why in skipped:
        log.write("skipped-reading", step=step, why=why)
    for item in seen.get("labels", ()):
        log.write("read", step=step, cell=[int(v) for v in item["cell"]],
                  room=item.get("room", ""), sign=item.get("sign", ""),
                  confidence=round(float(item.get("confidence", 1.0)), 4))
    return seen


def _start_level(building: MultiLevelMap, floor: int | None, multi: bool) -> int:
    if floor is None:
        return building.start_level or 0
    level = building.level_of_floor(floor) if multi else None
    if level is None:
        have = ", ".join(str(f) for f in building.floors)
        raise ConfigError(f"floor {floor} is not a floor of map {building.name!r} (its "
                          f"floors: {have})")
    return level


def _check_reachable(building: MultiLevelMap, usable: MultiLevelMap, level: int, cell: Cell,
                     goal: str, goal_masks: Any, robot: Robot, takes: tuple[str, ...]) -> None:
    """A one-line error when the robot cannot get to the goal with the links it takes
    (while the building has a way there)."""
    from signnav.planning.levels import level_shortest_length

    if level_shortest_length(usable.free, usable.links, (level, cell), goal_masks) is not None:
        return
    if level_shortest_length(building.free, building.links, (level, cell),
                             goal_masks) is None:
        return  # no way there at all: the policy finds out, as in the simulator
    floors = ", ".join(str(building.levels[lv].floor) for lv in building.room_levels(goal))
    can = " and ".join(takes) if takes else "neither stairs nor lifts"
    raise ConfigError(f"room {goal} is on floor {floors}, and {robot.name} takes {can}: no "
                      f"way there from floor {building.levels[level].floor} that it can take")


def _walk(robot: Robot, level_map: GridMap, cell: Cell, here: Pose2D, action: Action,
          heading: Action, directional: bool, frame: GridFrame, calibration: Calibration,
          limits: DeployLimits, max_step_m: float, deadline: float,
          clock: Callable[[], float], log: DeployLog,
          result: DeployResult) -> MoveResult | None:
    """Send the waypoint of ``action`` (a move, or a turn in place); ``None`` when it was
    refused and not sent."""
    turn = directional and action != heading
    dr, dc = ACTION_DELTAS[action]
    target = cell if turn else (cell[0] + dr, cell[1] + dc)
    waypoint = frame.cell_pose(target, action)
    refusal = _refusal(level_map, target, waypoint, here, max_step_m)
    if refusal:
        result.refused += 1
        log.write("refused", step=result.steps, action=action.name.lower(),
                  cell=list(target), why=refusal)
        return None
    odom_goal = calibration.to_odom(waypoint)
    if not odom_goal.is_finite():  # never send what cannot be trusted
        raise RobotError(f"the waypoint for cell {list(target)} is not finite "
                         f"({odom_goal.to_list()}); re-calibrate")
    log.write("command", step=result.steps, action=action.name.lower(),
              turn=turn, cell=list(target), grid=waypoint.to_list(),
              odom=odom_goal.to_list())
    timeout = min(limits.move_timeout_s, max(deadline - clock(), 1e-3))
    result.moves += 1
    outcome = _robot_call(robot, "go_to", robot.go_to, odom_goal, timeout)
    if not isinstance(outcome, MoveResult):
        raise RobotError(f"{robot.name}: go_to() gave "
                         f"{type(outcome).__name__}, not a MoveResult")
    log.write("moved", step=result.steps, reached=outcome.reached,
              detail=outcome.detail)
    return outcome


def _ride(robot: Robot, building: MultiLevelMap, level: int, cell: Cell, action: LevelAction,
          heading: Action, frame: GridFrame, calibration: Calibration, limits: DeployLimits,
          deadline: float, clock: Callable[[], float], log: DeployLog,
          result: DeployResult) -> tuple[MoveResult | None, int]:
    """Ride the link on ``cell`` one stop up or down: the outcome (``None`` when there is
    no such ride and nothing was sent) and the level the robot is on after it."""
    where = action.name.lower()
    ride = building.move(level, cell, action)
    link = building.link_at(level, cell)
    if ride is None or link is None or not isinstance(robot, LinkRider):
        result.refused += 1
        log.write("refused", step=result.steps, action=where, cell=list(cell),
                  why=f"no stairs or lift here that {robot.name} takes goes {where[:-1]}"
                      if link is None else f"the {link.kind} goes no further {where[:-1]}")
        return None, level
    (to_level, to_cell), _ = ride
    a, b = building.levels[level].floor, building.levels[to_level].floor
    waypoint = frame.cell_pose(to_cell, heading)
    odom_goal = calibration.to_odom(waypoint)
    if not odom_goal.is_finite():
        raise RobotError(f"the {link.kind}'s cell {list(to_cell)} on floor {b} is not "
                         f"finite ({odom_goal.to_list()}); re-calibrate")
    log.write("ride", step=result.steps, action=where, kind=link.kind, from_floor=a,
              to_floor=b, cell=list(to_cell), grid=waypoint.to_list(),
              odom=odom_goal.to_list())
    timeout = min(limits.ride_timeout_s, max(deadline - clock(), 1e-3))
    result.moves += 1
    outcome = _robot_call(robot, "ride", robot.ride, link.kind, a, b, odom_goal, timeout)
    if not isinstance(outcome, MoveResult):
        raise RobotError(f"{robot.name}: ride() gave {type(outcome).__name__}, "
                         "not a MoveResult")
    log.write("rode", step=result.steps, reached=outcome.reached, detail=outcome.detail,
              floor=b if outcome.reached else a)
    if not outcome.reached:
        return outcome, level
    result.rides += 1
    return outcome, to_level


def _localise(robot: Robot, frame: GridFrame, calibration: Calibration, grid_map: GridMap,
              limit_m: float, log: DeployLog, floor: int | None = None
              ) -> tuple[Cell, Pose2D]:
    """The robot's nearest free cell and its pose in the grid's map frame.

    Raises :class:`RobotError` for a pose that cannot be trusted: not a :class:`Pose2D`,
    not finite (in the robot's frame or, through the calibration, in the map's), or
    farther than ``limit_m`` from every free cell (written so that NaN fails it too).
    """
    odom = _robot_call(robot, "pose", robot.pose)
    if not isinstance(odom, Pose2D):
        raise RobotError(f"{robot.name}: pose() gave {type(odom).__name__}, not a Pose2D")
    here = calibration.to_grid(odom) if odom.is_finite() else odom
    if not here.is_finite():
        log.write("untrusted-pose", odom=[repr(v) for v in (odom.x, odom.y, odom.yaw)])
        raise RobotError(f"{robot.name}: the robot's pose is not finite "
                         f"({', '.join(repr(v) for v in (odom.x, odom.y, odom.yaw))}); "
                         "stopped: no waypoint is sent from a pose that cannot be trusted")
    cell, off = frame.nearest_free(grid_map.free, here.x, here.y)
    log.write("pose", odom=odom.to_list(), grid=here.to_list(), cell=list(cell),
              offset_m=round(off, 4) if math.isfinite(off) else repr(off),
              **({"floor": floor} if floor is not None else {}))
    if not off <= limit_m:
        raise RobotError(f"robot is lost: it is {off:.2f} m from the nearest free cell "
                         f"{list(cell)} (limit {limit_m:.2f} m); re-calibrate")
    return cell, here


def _robot_call(robot: Robot, what: str, call: Callable[..., _T], *args: Any) -> _T:
    """``call(*args)``, with a failure its adapter did not foresee (a ``TypeError`` from a
    message handler, say) turned into one :class:`RobotError` that stops the run."""
    try:
        return call(*args)
    except (RobotError, KeyboardInterrupt):
        raise
    except Exception as exc:
        raise RobotError(f"{robot.name}: {what}() failed: {type(exc).__name__}: "
                         f"{' '.join(str(exc).split())[:200]}") from exc


def _refusal(grid_map: GridMap, target: Cell, waypoint: Pose2D, here: Pose2D,
             max_step_m: float) -> str:
    """Why the waypoint must not be sent ("" when it may)."""
    if not grid_map.in_bounds(target):
        return "outside the map"
    if not grid_map.free[target]:
        return "not a free cell of the map"
    far = waypoint.distance(here)
    if far > max_step_m:
        return f"{far:.2f} m away, farther than max_step_m {max_step_m:.2f}"
    return ""


def _log_events(log_path: str | Path) -> list[tuple[int, dict[str, Any]]]:
    """The events of a deployment log with their line numbers, from its last ``start``."""
    from signnav.world.files import MAX_LOG_BYTES, loads_json, read_text

    events: list[tuple[int, dict[str, Any]]] = []
    lines = read_text(log_path, "the log", ConfigError, max_bytes=MAX_LOG_BYTES).splitlines()
    for n, line in enumerate(lines, start=1):
        event = loads_json(line, f"{log_path}:{n}: the line", ConfigError)
        if not isinstance(event, dict):
            raise ConfigError(f"{log_path}:{n}: not a JSON object")
        if event.get("event") == "start":
            events = []
        events.append((n, event))
    return events


def replay_path(log_path: str | Path) -> list[Cell]:
    """The cells a logged deployment visited, from its ``pose`` events, in order.

    Repeated cells (a turn, a refused or failed move) appear once a decision, as in the
    episode records of the simulator.
    """
    cells: list[Cell] = []
    for n, event in _log_events(log_path):
        if event.get("event") == "pose":
            cell = event.get("cell")
            if not (isinstance(cell, list) and len(cell) == 2
                    and all(isinstance(v, int) and not isinstance(v, bool) for v in cell)):
                raise ConfigError(f"{log_path}:{n}: a pose event's cell must be [row, col]")
            cells.append((cell[0], cell[1]))
    return cells


def replay_floors(log_path: str | Path) -> list[int]:
    """The floor number of each cell :func:`replay_path` reads (a deployment in a building
    of levels logs one with every pose; ``[]`` when it logged none)."""
    floors: list[int] = []
    for n, event in _log_events(log_path):
        if event.get("event") == "pose" and "floor" in event:
            floor = event["floor"]
            if not isinstance(floor, int) or isinstance(floor, bool):
                raise ConfigError(f"{log_path}:{n}: a pose event's floor must be a whole "
                                  "number")
            floors.append(floor)
    return floors
