"""``NavEnv``: the grid world as a Gymnasium environment.

Observation (a dict):
    ``occupancy``  (k, k) int8: -1 not in view, 0 free, 1 occupied;
    ``kinds``      (k, k) int8: -1 not in view, else a ``CellKind`` value;
    ``position``   (2,) int64: the agent's (row, col);
    ``labels``     the labels in view: a tuple of ``{"cell", "room", "sign"}`` ("" when absent);
    ``goal``       the command text ("Go to room 621").

With the camera sensor (``camera:...``) it also has ``frames``, one
:class:`~signnav.world.camera.CameraFrame` a camera, and ``labels`` holds the plates the
cameras show rather than the window's labels.

Reward -1 a step and 0 on the step that reaches the goal; ``terminated`` at the goal,
``truncated`` at the horizon. A move into an occupied cell leaves the agent in place and
still counts as a step.

The agent's heading is the direction of its last move (or turn); it starts as the
``heading`` reset option, else up. With the default ``window`` sensor it changes nothing.
With a directional sensor (``cone:...``, see :mod:`signnav.world.observation`) the agent
sees only what lies ahead, and an action in a direction other than the heading turns the
agent in place to face it, costing a step (any turn, 90 or 180 degrees, is one step);
the same action again then moves.

As Gymnasium's ``OrderEnforcing`` wrapper expects, ``step()`` before ``reset()`` raises
:class:`ResetNeededError` (a ``gymnasium.error.ResetNeeded``), and an action that is not
one of the four (``"left"``, ``1.5``, ``True``, ``7``) raises :class:`InvalidActionError`
(a ``gymnasium.error.InvalidAction``); both are signnav errors too, so the CLI prints
them in one line.
"""

from __future__ import annotations

import string
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.error import InvalidAction, ResetNeeded
from numpy.typing import NDArray

from signnav.errors import ConfigError, GoalError, SignnavError
from signnav.registry import closest
from signnav.text.goals import extract_goal
from signnav.world.cells import DELTAS, Action, Cell
from signnav.world.grid import GridMap
from signnav.world.observation import GridSensor, SensorSpec, check_view, fit_view

__all__ = ["DEFAULT_HORIZON", "DEFAULT_VIEW", "InvalidActionError", "NavEnv", "Observation",
           "ResetNeededError", "resolve_goal"]

DEFAULT_VIEW = 3
DEFAULT_HORIZON = 500

Observation = dict[str, Any]


class ResetNeededError(SignnavError, ResetNeeded):
    """``step()`` was called before ``reset()``."""


class InvalidActionError(ConfigError, InvalidAction):
    """``step()`` was given something that is not one of the four actions."""


def _whole(value: object) -> bool:
    return isinstance(value, int | np.integer) and not isinstance(value, bool | np.bool_)


def _parse_cell(value: object, what: str) -> Cell:
    """A (row, col) pair of whole numbers (a float is refused, not truncated)."""
    try:
        seq = list(value)  # type: ignore[call-overload]
    except TypeError:
        seq = []
    if len(seq) != 2 or not all(_whole(v) for v in seq):
        raise ConfigError(f"{what} must be a (row, col) pair of whole numbers (got "
                          f"{value!r})")
    return (int(seq[0]), int(seq[1]))


class NavEnv(gym.Env[Observation, np.int64]):
    """Navigate a partially observed building to a goal room.

    Args:
        grid_map: The ground-truth map.
        goal: The goal room id, or a command naming it ("Go to room 621").
        start: Start cell; default the map's ``defaults.start``, else a seeded random free cell.
        view: Window size k (odd); default the map's, else 3.
        horizon: Step limit T; default the map's, else 500.
        render_mode: ``"ansi"`` for a text picture, or ``None``.
        sensor: ``"window"`` (default), ``"cone:fov=120:range=15"`` or a ``SensorSpec``.
    """

    metadata = {"render_modes": ["ansi"], "render_fps": 4}  # noqa: RUF012

    def __init__(
        self,
        grid_map: GridMap,
        *,
        goal: str | None = None,
        start: Cell | None = None,
        view: int | None = None,
        horizon: int | None = None,
        render_mode: str | None = None,
        sensor: str | SensorSpec | None = None,
    ) -> None:
        if not isinstance(grid_map, GridMap):
            raise TypeError(f"NavEnv(): grid_map must be a GridMap (load one with "
                            f"signnav.load_map), got {type(grid_map).__name__}")
        if goal is not None and not isinstance(goal, str):
            raise TypeError(f"NavEnv(): goal must be a room id or a command such as "
                            f"'Go to room 621' (a str), got {type(goal).__name__} {goal!r}")
        if start is not None:
            start = _parse_cell(start, "NavEnv(): start")
        self.map = grid_map
        self.view = fit_view(check_view(view if view is not None
                                        else grid_map.defaults.view or DEFAULT_VIEW),
                             grid_map.shape)
        self.horizon = (horizon if horizon is not None
                        else grid_map.defaults.horizon or DEFAULT_HORIZON)
        if isinstance(self.horizon, bool) or not isinstance(self.horizon, int) or self.horizon < 1:
            raise ConfigError(f"horizon must be a whole number >= 1 (got {self.horizon!r})")
        if render_mode not in (None, "ansi"):
            raise ConfigError(f"render_mode must be 'ansi' or None (got {render_mode!r})")
        self.render_mode = render_mode
        self._default_start = start if start is not None else grid_map.defaults.start
        rooms = sorted(grid_map.rooms)
        self._default_command = goal if goal is not None else f"Go to room {rooms[0]}" if rooms \
            else None

        self.sensor = GridSensor(grid_map, view=self.view, sensor=sensor)

        texts = [t for lab in grid_map.labels.values() for t in (lab.room, lab.sign) if t]
        charset = set(string.printable) | {ch for t in texts for ch in t}
        if self._default_command:
            charset |= set(self._default_command)
        self._charset = "".join(sorted(charset))
        self._max_text = max([len(t) for t in texts] + [256])
        self.observation_space = self._make_space()
        self.action_space = spaces.Discrete(len(Action))

        self.position: Cell = (0, 0)
        self.heading = Action.UP
        self.goal = ""
        self.command = ""
        self.steps = 0
        self._goal_mask: NDArray[np.bool_] = np.zeros(grid_map.shape, dtype=bool)
        self._was_reset = False

    def _make_space(self) -> spaces.Dict:
        k = self.view
        rows, cols = self.map.shape
        text = spaces.Text(max_length=self._max_text, min_length=0, charset=self._charset)
        extra: dict[str, spaces.Space[Any]] = {}
        if self.sensor.spec.camera:
            extra["frames"] = FramesSpace(self.sensor.spec.cameras)
        return spaces.Dict({
            **extra,
            "occupancy": spaces.Box(-1, 1, shape=(k, k), dtype=np.int8),
            "kinds": spaces.Box(-1, 2, shape=(k, k), dtype=np.int8),
            "position": spaces.Box(0, max(rows, cols) - 1, shape=(2,), dtype=np.int64),
            "labels": spaces.Sequence(spaces.Dict({
                "cell": spaces.Box(0, max(rows, cols) - 1, shape=(2,), dtype=np.int64),
                "room": text,
                "sign": text,
            }), stack=False),
            "goal": text,
        })

    # -- gymnasium API --------------------------------------------------------------------
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Observation, dict[str, Any]]:
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - {"start", "goal", "heading"}
        if unknown:
            raise ConfigError(f"unknown reset option(s) {sorted(unknown)}; use 'start', 'goal' "
                              "and 'heading'")
        self.heading = _parse_heading(options.get("heading", Action.UP))
        command = options.get("goal", self._default_command)
        if command is None:
            raise GoalError(f"map {self.map.name!r} has no rooms to go to")
        if not isinstance(command, str):
            raise TypeError(f"reset(): options['goal'] must be a room id or a command (a "
                            f"str), got {type(command).__name__} {command!r}")
        self.command = str(command)
        self.goal = self._resolve_goal(self.command)
        self._goal_mask = self.map.goal_mask(self.goal)
        if not set(self.command) <= set(self._charset) or len(self.command) > self._max_text:
            self._charset = "".join(sorted(set(self._charset) | set(self.command)))
            self._max_text = max(self._max_text, len(self.command))
            self.observation_space = self._make_space()

        start = options.get("start", self._default_start)
        if start is None:
            free = np.argwhere(self.map.free & ~self._goal_mask)
            if not len(free):
                raise ConfigError(f"map {self.map.name!r} has no free cell to start on")
            r, c = free[int(self.np_random.integers(len(free)))]
            start = (int(r), int(c))
        self.position = _parse_cell(start, "start")
        if not self.map.is_free(self.position):
            raise ConfigError(f"start {list(self.position)} is not a free cell of map "
                              f"{self.map.name!r}")
        self.steps = 0
        self._was_reset = True
        return self._observe(), self._info()

    def step(self, action: np.int64 | int) -> tuple[Observation, SupportsFloat, bool, bool,
                                                   dict[str, Any]]:
        if not self._was_reset:
            raise ResetNeededError("Cannot call env.step() before calling env.reset()")
        if isinstance(action, np.ndarray) and action.shape == ():  # what Discrete samples
            action = action[()]
        if not _whole(action) or not 0 <= int(action) < len(Action):
            raise InvalidActionError(f"step(): action must be 0-3 (up, down, left, right: "
                                     f"a whole number or an Action), got "
                                     f"{type(action).__name__} {action!r}")
        a = int(action)
        r, c = self.position
        nr, nc = r + int(DELTAS[a, 0]), c + int(DELTAS[a, 1])
        if self.sensor.spec.directional and a != self.heading:
            self.heading = Action(a)  # turn in place: a step, no move
        else:
            self.heading = Action(a)
            if self.map.is_free((nr, nc)):
                self.position = (nr, nc)
        self.steps += 1
        terminated = bool(self._goal_mask[self.position])
        truncated = not terminated and self.steps >= self.horizon
        reward = 0.0 if terminated else -1.0
        return self._observe(), reward, terminated, truncated, self._info()

    def render(self) -> str | None:
        if self.render_mode != "ansi":
            return None
        chars = np.array(list(".#D"))[self.map.kinds]
        chars[self._goal_mask] = "G"
        chars[self.position] = "@"
        return "\n".join("".join(row) for row in chars)

    # -- helpers --------------------------------------------------------------------------
    @property
    def at_goal(self) -> bool:
        return bool(self._goal_mask[self.position])

    @property
    def goal_mask(self) -> NDArray[np.bool_]:
        return self._goal_mask

    def _resolve_goal(self, command: str) -> str:
        return resolve_goal(self.map, command)

    def _observe(self) -> Observation:
        obs = self.sensor.observe(self.position, self.heading)
        obs["goal"] = self.command
        return obs

    def _info(self) -> dict[str, Any]:
        return {"position": self.position, "steps": self.steps, "goal": self.goal,
                "success": self.at_goal, "heading": self.heading.name.lower()}


class FramesSpace(spaces.Space[tuple[Any, ...]]):
    """The ``frames`` of a camera observation: one CameraFrame a camera (rendered on
    demand, so it has no fixed array shape)."""

    def __init__(self, cameras: int) -> None:
        super().__init__()
        self.cameras = cameras

    def contains(self, x: Any) -> bool:
        from signnav.world.camera import CameraFrame

        return isinstance(x, tuple) and len(x) == self.cameras and \
            all(isinstance(f, CameraFrame) for f in x)

    def sample(self, mask: Any = None, probability: Any = None) -> tuple[Any, ...]:
        raise NotImplementedError("camera frames are rendered from a map, not sampled")

    @property
    def is_np_flattenable(self) -> bool:
        return False


def resolve_goal(grid_map: GridMap, command: str) -> str:
    """The room id ``command`` names, checked to be a room of ``grid_map``."""
    goal = extract_goal(command)
    if not grid_map.has_room(goal):
        near = ", ".join(closest(goal, sorted(grid_map.rooms))) or "none"
        raise GoalError(f"map {grid_map.name!r} has no room {goal!r}; closest ids: {near}")
    return goal


def _parse_heading(value: object) -> Action:
    """A heading as an :class:`Action`: the action itself, its index, or its name."""
    if isinstance(value, str):
        try:
            return Action[value.strip().upper()]
        except KeyError:
            pass
    elif isinstance(value, int | np.integer) and not isinstance(value, bool) \
            and 0 <= int(value) < len(Action):
        return Action(int(value))
    raise ConfigError(f"heading must be up, down, left or right (got {value!r})")
