"""``signnav-robot/1``: the deployment config file behind ``signnav deploy`` (docs/robot.md).

It names the map and anchors it to the world (frame), says how the robot is calibrated,
which policy drives it, the speed and step limits, and how to reach each kind of robot.
Credentials are never in the file: it names the environment variables that hold them.
Paths in it are relative to the file.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, field_validator

from signnav.errors import ConfigError, MapFormatError, SignnavError
from signnav.policies.base import DEFAULT_METHOD
from signnav.robot.calibration import Calibration
from signnav.robot.frame import GridFrame, Pose2D
from signnav.robot.loop import DeployLimits
from signnav.robot.sim import SimFaults
from signnav.world.cells import Cell
from signnav.world.files import check_number, check_seed, read_text
from signnav.world.grid import GridMap
from signnav.world.levels import MultiLevelMap
from signnav.world.nav2 import MAX_RESOLUTION_M, MIN_RESOLUTION_M
from signnav.world.observation import fit_view, parse_sensor
from signnav.world.yamlio import YamlDoc, yaml_problem

__all__ = ["FORMAT", "DeployConfig", "load_config", "loads_config"]

FORMAT = "signnav-robot/1"


class _Strict(BaseModel):
    # No NaN and no infinity anywhere: a pose, a frame, a limit or a timeout from the
    # config is a finite number or refused where it enters (an untrusted pose must never
    # reach the robot).
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class FrameSpec(_Strict):
    resolution: float | None = Field(default=None, gt=0)  # metres a cell
    origin: tuple[float, float] | None = None  # lower-left corner of the grid, metres
    heading_deg: float | None = None  # direction of the grid's column axis


class CalibrationSpec(_Strict):
    cell: tuple[int, int] | None = None  # where the robot stands at the start
    floor: int | None = None  # its floor, in a building of levels (default: the lowest)
    facing: str | float = "right"  # a grid direction or a yaw in degrees (map frame)
    file: str | None = None  # a saved calibration (signnav-calibration/1)
    identity: bool = False  # the robot's pose is already in the map frame (nav2 + AMCL)

    @field_validator("facing", mode="before")
    @classmethod
    def _finite_facing(cls, value: Any) -> Any:
        if isinstance(value, bool) or (not isinstance(value, str) and not (
                isinstance(value, int | float) and math.isfinite(value))):
            raise ValueError(f"must be up, down, left, right or a finite yaw in degrees "
                             f"(got {value!r})")
        return value


class PolicySpec(_Strict):
    method: str = DEFAULT_METHOD
    llm: str = "rules"
    llm_options: dict[str, Any] = {}
    sensor: str = "window"
    perception: str = "truth"  # or ocr[:engine=NAME]: the robot's cameras read
    view: int | None = None


class LimitsSpec(_Strict):
    max_step_m: float | None = Field(default=None, gt=0)
    relocalise_m: float | None = Field(default=None, gt=0)
    move_timeout_s: float = Field(default=30.0, gt=0)
    ride_timeout_s: float = Field(default=120.0, gt=0)
    timeout_s: float = Field(default=1800.0, gt=0)
    max_steps: int | None = Field(default=None, ge=1)
    max_failed_moves: int = Field(default=5, ge=1)


class SimSpec(_Strict):
    seed: int = 0
    speed_mps: float = Field(default=0.5, gt=0)
    odom_start: tuple[float, float, float] = (0.0, 0.0, 0.0)  # x, y, yaw in degrees
    drift_m: float = Field(default=0.0, ge=0)
    yaw_drift_deg: float = Field(default=0.0, ge=0)
    noise_m: float = Field(default=0.0, ge=0)
    fail: float = Field(default=0.0, ge=0, lt=1)
    partial: float = Field(default=0.0, ge=0, lt=1)
    fault_after: int | None = Field(default=None, ge=1)
    # In a building of levels: which links it takes, and how long they take.
    stairs: bool = True
    lift: bool = True
    stairs_s: float = Field(default=15.0, gt=0)  # seconds a floor on the stairs
    lift_s: float = Field(default=4.0, gt=0)  # seconds a floor in the lift
    lift_wait_s: float = Field(default=20.0, ge=0)  # mean wait for the lift to come

    def faults(self) -> SimFaults:
        return SimFaults(drift_m=self.drift_m, yaw_drift_rad=math.radians(self.yaw_drift_deg),
                         noise_m=self.noise_m, fail=self.fail, partial=self.partial,
                         fault_after=self.fault_after)

    def start(self) -> Pose2D:
        x, y, yaw = self.odom_start
        return Pose2D(x, y, math.radians(yaw))


class SpotCameraSpec(_Strict):
    image: str  # an image source of the robot's image service
    depth: str | None = None  # its depth source (a *_depth_in_visual_frame one)


class SpotSpec(_Strict):
    hostname: str | None = None  # the robot's address; else $SPOT_HOSTNAME
    username_env: str = "BOSDYN_CLIENT_USERNAME"
    password_env: str = "BOSDYN_CLIENT_PASSWORD"
    client_name: str = "signnav"
    max_speed_mps: float = Field(default=0.5, gt=0)
    max_turn_rad_s: float = Field(default=0.8, gt=0)
    settle_timeout_s: float = Field(default=10.0, gt=0)
    # The image sources --perception ocr reads; default Spot's five body cameras.
    cameras: tuple[SpotCameraSpec, ...] = tuple(
        SpotCameraSpec(image=f"{n}_fisheye_image", depth=f"{n}_depth_in_visual_frame")
        for n in ("frontleft", "frontright", "left", "right", "back"))


class Ros2CameraSpec(_Strict):
    image: str = "/camera/image_raw"  # sensor_msgs/msg/Image
    info: str = "/camera/camera_info"  # sensor_msgs/msg/CameraInfo
    depth: str | None = "/camera/depth/image_raw"  # registered to the image
    mount: tuple[float, float, float] = (0.0, 0.0, 0.0)  # on the base: x, y, yaw in degrees
    height_m: float = Field(default=1.3, gt=0, le=10)


class Ros2Spec(_Strict):
    host: str = "localhost"
    port: int = Field(default=9090, ge=1, le=65535)
    action: str = "/navigate_to_pose"
    action_type: str = "nav2_msgs/action/NavigateToPose"
    pose_source: Literal["amcl", "tf"] = "amcl"
    pose_topic: str = "/amcl_pose"
    tf_topic: str = "/tf"
    map_frame: str = "map"
    base_frame: str = "base_link"
    connect_timeout_s: float = Field(default=5.0, gt=0)
    cameras: tuple[Ros2CameraSpec, ...] = ()  # read with --perception ocr


class RobotsSpec(_Strict):
    sim: SimSpec = SimSpec()
    spot: SpotSpec = SpotSpec()
    ros2: Ros2Spec = Ros2Spec()


class ConfigFile(_Strict):
    format: Literal["signnav-robot/1"] = "signnav-robot/1"
    map: str
    frame: FrameSpec = FrameSpec()
    calibration: CalibrationSpec = CalibrationSpec()
    policy: PolicySpec = PolicySpec()
    limits: LimitsSpec = LimitsSpec()
    log: str | None = None
    robot: RobotsSpec = RobotsSpec()


class DeployConfig:
    """A checked config: the map and its frame loaded, paths resolved."""

    def __init__(self, spec: ConfigFile, *, base: Path, source: str) -> None:
        self.spec = spec
        self.base = base
        self.source = source
        self.map_name, self.map = _load_map(spec.map, base, source)
        self.floor = self._check_floor(spec.calibration.floor, "calibration.floor")
        f = spec.frame
        try:
            self.frame = GridFrame.from_map(
                self.map, resolution=f.resolution, origin=f.origin,
                heading=math.radians(f.heading_deg) if f.heading_deg is not None else None)
        except ConfigError as exc:
            raise ConfigError(f"{source}: frame: {exc}") from None
        parse_sensor(spec.policy.sensor)
        from signnav.perception import parse_perception

        try:
            parse_perception(spec.policy.perception)
        except ConfigError as exc:
            raise ConfigError(f"{source}: policy.perception: {exc}") from None
        from signnav.policies.base import method_spec

        method_spec(spec.policy.method)
        self.limits = DeployLimits(**spec.limits.model_dump())
        self._check_numbers()
        self.log = str(base / spec.log) if spec.log else None
        cal = spec.calibration
        if cal.file is not None and cal.identity:
            raise ConfigError(f"{source}: calibration: give file or identity, not both")
        if cal.file is None and not cal.identity and cal.cell is None:
            raise ConfigError(f"{source}: calibration needs cell: [row, col] (where the robot "
                              "stands at the start), file: or identity: true")
        self.saved: Calibration | None = None
        if cal.file is not None:
            self.saved = Calibration.load(base / cal.file)
        elif cal.identity:
            self.saved = Calibration.identity()

    def _check_numbers(self) -> None:
        """Seeds, windows, sizes and hosts, checked where they enter (one line each)."""
        spec, source = self.spec, self.source
        check_seed(spec.robot.sim.seed, f"{source}: robot.sim.seed", ConfigError)
        if spec.frame.resolution is not None:
            check_number(spec.frame.resolution, f"{source}: frame.resolution (metres a cell)",
                         ConfigError, low=MIN_RESOLUTION_M, high=MAX_RESOLUTION_M)
        if spec.policy.view is not None:
            try:
                fit_view(spec.policy.view, self.map.shape)
            except ConfigError as exc:
                raise ConfigError(f"{source}: policy.{exc}") from None
        check_host(spec.robot.ros2.host, spec.robot.ros2.port, f"{source}: robot.ros2.host")
        if spec.robot.spot.hostname is not None:
            check_host(spec.robot.spot.hostname, None, f"{source}: robot.spot.hostname")

    @property
    def cell(self) -> Cell | None:
        cell = self.spec.calibration.cell
        if cell is None and self.saved is not None:
            cell = self.saved.cell
        return (int(cell[0]), int(cell[1])) if cell is not None else None

    def _check_floor(self, floor: int | None, what: str) -> int | None:
        if floor is None:
            return None
        if not isinstance(self.map, MultiLevelMap):
            raise ConfigError(f"{self.source}: {what} {floor}: map {self.map_name!r} has one "
                              "floor")
        if self.map.level_of_floor(floor) is None:
            have = ", ".join(str(f) for f in self.map.floors)
            raise ConfigError(f"{self.source}: {what} {floor} is not a floor of map "
                              f"{self.map_name!r} (its floors: {have})")
        return floor

    def check_floor(self, floor: int | None, what: str = "--floor") -> int | None:
        """``floor`` (else the config's ``calibration.floor``) checked to be a floor of
        the building; a one-line error otherwise."""
        return self._check_floor(floor, what) if floor is not None else self.floor

    def level_map(self, floor: int | None = None) -> GridMap:
        """The map of ``floor`` (a building's start level when ``None``; a single floor's
        map itself)."""
        if not isinstance(self.map, MultiLevelMap):
            return self.map
        level = self.map.level_of_floor(floor) if floor is not None else None
        return self.map.map_of(level if level is not None else self.map.start_level or 0)

    def check_cell(self, cell: Cell | tuple[int, int], what: str,
                   floor: int | None = None) -> Cell:
        """``cell`` if it is a free cell of the map (of ``floor``, in a building), else a
        one-line error."""
        c = (int(cell[0]), int(cell[1]))
        m = self.level_map(floor if floor is not None else self.floor)
        if not m.in_bounds(c):
            raise ConfigError(f"{self.source}: {what} {list(c)} is outside the "
                              f"{m.shape[0]} x {m.shape[1]} map {self.map_name!r}")
        if not m.free[c]:
            on = f" on floor {floor}" if floor is not None else ""
            raise ConfigError(f"{self.source}: {what} {list(c)}{on} is a wall or door of map "
                              f"{self.map_name!r}; the robot must stand on a free cell")
        return c

    def public(self) -> dict[str, Any]:
        """The config as logged: the backend's key dropped and URL credentials masked
        (credentials belong in the environment, but a config may hold them)."""
        from signnav.secrets import public_options, public_spec

        data = self.spec.model_dump(mode="json")
        policy = data["policy"]
        policy["llm"] = public_spec(policy["llm"])
        policy["llm_options"] = public_options(policy["llm_options"])
        return data


def check_host(host: str, port: int | None, what: str) -> str:
    """``host`` if it is a host name or an IP address a URL can carry (an IPv6 one in
    brackets or bare); else a one-line :class:`ConfigError` naming ``what``."""
    import ipaddress
    from urllib.parse import urlsplit

    bare = host[1:-1] if host.startswith("[") and host.endswith("]") else host
    try:
        ipaddress.IPv6Address(bare)
        netloc = f"[{bare}]"
    except ValueError:
        netloc = host
    try:
        parts = urlsplit(f"ws://{netloc}" + (f":{port}" if port is not None else ""))
        parts.port  # noqa: B018 - parsing the port is the check
        ok = bool(parts.hostname) and not any(c in host for c in "/@?# \t\n")
    except ValueError:
        ok = False
    if not ok:
        raise ConfigError(f"{what} {host!r} is no host name or IP address; give e.g. "
                          "robot.local, 192.168.1.20 or ::1")
    return host


def _load_map(name: str, base: Path, source: str) -> tuple[str, GridMap | MultiLevelMap]:
    from signnav.buildings.catalog import ENV_NAMES
    from signnav.buildings.catalog import resolve_building as resolve_map

    if name in ENV_NAMES:
        return resolve_map(name)
    path = base / name
    if not path.exists():
        raise MapFormatError(f"{source}: map {name!r} is neither a built-in environment nor "
                             f"a file ({path} does not exist)")
    try:
        return resolve_map(str(path))
    except SignnavError as exc:
        raise MapFormatError(f"{source}: map: {exc}") from None


def loads_config(text: str, *, source: str = "<string>", base: Path | None = None
                 ) -> DeployConfig:
    try:
        doc = YamlDoc(text, source)
    except yaml.YAMLError as exc:
        raise ConfigError(yaml_problem(exc, source)) from None
    if not isinstance(doc.data, dict):
        raise ConfigError(f"{source}: a {FORMAT} config is a mapping with at least 'map'")
    spec = doc.validate(ConfigFile, ConfigError)
    return DeployConfig(spec, base=base or Path.cwd(), source=source)


def load_config(path: str | Path) -> DeployConfig:
    p = Path(path)
    text = read_text(p, "the robot config", ConfigError)
    return loads_config(text, source=str(p), base=p.parent)
