"""``NavEnv``: the grid world as a Gymnasium environment.

Observation (a dict):
    ``occupancy``  (k, k) int8 :class:`~signnav.vocabulary.Seen` codes: -1 not in view, 0 free,
                   1 occupied;
    ``kinds``      (k, k) int8: -1 (``Seen.UNKNOWN``) not in view, else a ``CellKind`` value;
    ``position``   (2,) int64: the agent's (row, col);
    ``labels``     the labels in view: a tuple of ``{"cell", "room", "sign", "facing"}`` ("" when
                   absent; ``facing``: the way a reader faces the sign, see ``Label``);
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
one of its actions (``"left"``, ``1.5``, ``True``, ``7``) raises :class:`InvalidActionError`
(a ``gymnasium.error.InvalidAction``); both are signnav errors too, so the CLI prints
them in one line.

On a building of several levels (a :class:`~signnav.world.levels.MultiLevelMap`) the
agent sees and moves on its current level, and the observation also has:

    ``level``      int: the index of the agent's level (0 = the lowest; the task's
                   ``floors`` give each level's floor number);
    ``links``      the stairs and lifts in view: a tuple of ``{"cell", "kind", "levels"}``
                   (``kind`` is ``stairs`` or ``lift``, ``levels`` a 0/1 mask of the levels
                   the link serves).

Two more actions, :class:`~signnav.world.levels.LevelAction` ``ASCEND`` (4) and
``DESCEND`` (5), take the link on the agent's cell one stop up or down; a ride costs the
link's ``cost`` steps a floor (``steps`` and the reward count them). Off a link, or past
its top or bottom, they leave the agent where it is and cost a step, as a bump does.
The ``floor`` reset option (a floor number) says on which level the agent starts.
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
from signnav.text.floors import command_floors
from signnav.text.goals import extract_goal
from signnav.text.ocr import OcrNoise, corrupt, parse_text_noise
from signnav.vocabulary import DIRECTIONS, Seen
from signnav.world.cells import DELTAS, Action, Cell, CellKind
from signnav.world.grid import GridMap
from signnav.world.levels import LevelAction, MultiLevelMap, as_levels, is_level_action
from signnav.world.observation import GridSensor, SensorSpec, check_view, fit_view

__all__ = ["DEFAULT_HORIZON", "DEFAULT_VIEW", "InvalidActionError", "NavEnv", "Observation",
           "ResetNeededError", "link_items", "links_in_view", "resolve_goal"]

DEFAULT_VIEW = 3
DEFAULT_HORIZON = 500
_FACING_CHARS = "".join(sorted(set("".join(DIRECTIONS))))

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
        grid_map: The ground-truth map: one floor, or a building of levels.
        goal: The goal room id, or a command naming it ("Go to room 621").
        start: Start cell; default the map's ``defaults.start``, else a seeded random free cell.
        view: Window size k (odd); default the map's, else 3.
        horizon: Step limit T; default the map's, else 500.
        render_mode: ``"ansi"`` for a text picture, or ``None``.
        sensor: ``"window"`` (default), ``"cone:fov=120:range=15"`` or a ``SensorSpec``.
        text_noise: ``"ocr:rate=Q[:seed=S]"`` (or an ``OcrNoise``): every label comes
            through the agent's eyes corrupted as OCR corrupts text, each reading drawn
            anew (seeded by ``S`` and the reset seed) and carrying its ``confidence``,
            the chance that a reading of its length is right (see
            :mod:`signnav.text.ocr`); the goal and the success test keep the true
            labels. ``None``: text as it is.
    """

    metadata = {"render_modes": ["ansi"], "render_fps": 4}  # noqa: RUF012

    def __init__(
        self,
        grid_map: GridMap | MultiLevelMap,
        *,
        goal: str | None = None,
        start: Cell | None = None,
        view: int | None = None,
        horizon: int | None = None,
        render_mode: str | None = None,
        sensor: str | SensorSpec | None = None,
        text_noise: str | OcrNoise | None = None,
    ) -> None:
        if not isinstance(grid_map, GridMap | MultiLevelMap):
            raise TypeError(f"NavEnv(): grid_map must be a GridMap or a MultiLevelMap (load "
                            f"one with signnav.load_map), got {type(grid_map).__name__}")
        if goal is not None and not isinstance(goal, str):
            raise TypeError(f"NavEnv(): goal must be a room id or a command such as "
                            f"'Go to room 621' (a str), got {type(goal).__name__} {goal!r}")
        if start is not None:
            start = _parse_cell(start, "NavEnv(): start")
        self.building = as_levels(grid_map)
        #: Whether the map has levels (then observations say the level, and links move).
        self.multilevel = isinstance(grid_map, MultiLevelMap)
        self.level = self.building.start_level or 0
        self.text_noise = parse_text_noise(text_noise)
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
        rooms = sorted(self.building.rooms)
        self._default_command = goal if goal is not None else f"Go to room {rooms[0]}" if rooms \
            else None

        self.sensors = [GridSensor(level.map, view=self.view, sensor=sensor)
                        for level in self.building.levels]
        self._link_items = self._links_of_levels() if self.multilevel else []

        texts = [t for level in self.building.levels for lab in level.map.labels.values()
                 for t in (lab.room, lab.sign) if t]
        charset = set(string.printable) | {ch for t in texts for ch in t}
        if self._default_command:
            charset |= set(self._default_command)
        self._charset = "".join(sorted(charset))
        # (OCR-like noise can double characters: room for it)
        self._max_text = max([len(t) for t in texts] + [256]) * (2 if self.text_noise else 1)
        self.observation_space = self._make_space()
        self._n_actions = len(Action) + (len(LevelAction) if self.multilevel else 0)
        self.action_space = spaces.Discrete(self._n_actions)

        self.position: Cell = (0, 0)
        self.heading = Action.UP
        self._noise_rng: np.random.Generator | None = None
        self.goal = ""
        self.command = ""
        self.steps = 0
        self._was_reset = False
        self._goal_masks: NDArray[np.bool_] = np.zeros((len(self.building.levels),
                                                         *grid_map.shape), dtype=bool)

    @property
    def map(self) -> GridMap:
        """The map of the agent's level (the only one, on a single floor)."""
        return self.building.levels[self.level].map

    @property
    def sensor(self) -> GridSensor:
        """The sensor of the agent's level."""
        return self.sensors[self.level]

    def _links_of_levels(self) -> list[dict[Cell, dict[str, Any]]]:
        return link_items(self.building)

    def _make_space(self) -> spaces.Dict:
        k = self.view
        rows, cols = self.map.shape
        text = spaces.Text(max_length=self._max_text, min_length=0, charset=self._charset)
        extra: dict[str, spaces.Space[Any]] = {}
        if self.sensor.spec.camera:
            extra["frames"] = FramesSpace(self.sensor.spec.cameras)
        return spaces.Dict({
            **extra,
            "occupancy": spaces.Box(int(Seen.UNKNOWN), int(Seen.OCCUPIED), shape=(k, k),
                                    dtype=np.int8),
            "kinds": spaces.Box(int(Seen.UNKNOWN), int(max(CellKind)), shape=(k, k),
                                dtype=np.int8),
            "position": spaces.Box(0, max(rows, cols) - 1, shape=(2,), dtype=np.int64),
            "labels": spaces.Sequence(spaces.Dict({
                "cell": spaces.Box(0, max(rows, cols) - 1, shape=(2,), dtype=np.int64),
                "room": text,
                "sign": text,
                "facing": spaces.Text(max_length=5, min_length=0, charset=_FACING_CHARS),
                **({"confidence": spaces.Box(0.0, 1.0, shape=(), dtype=np.float64)}
                   if self.text_noise is not None else {}),
            }), stack=False),
            "goal": text,
            **({"level": spaces.Discrete(len(self.building.levels)),
                "links": spaces.Sequence(spaces.Dict({
                    "cell": spaces.Box(0, max(rows, cols) - 1, shape=(2,), dtype=np.int64),
                    "kind": spaces.Text(max_length=8, min_length=0,
                                        charset="".join(sorted(set("stairslift")))),
                    "levels": spaces.MultiBinary(len(self.building.levels)),
                }), stack=False)} if self.multilevel else {}),
        })

    # -- gymnasium API --------------------------------------------------------------------
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Observation, dict[str, Any]]:
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - {"start", "goal", "heading", "floor"}
        if unknown:
            raise ConfigError(f"unknown reset option(s) {sorted(unknown)}; use 'start', 'goal', "
                              "'heading' and 'floor'")
        self.level = self._start_level(options.get("floor"))
        self.heading = _parse_heading(options.get("heading", Action.UP))
        command = options.get("goal", self._default_command)
        if command is None:
            raise GoalError(f"map {self.map.name!r} has no rooms to go to")
        if not isinstance(command, str):
            raise TypeError(f"reset(): options['goal'] must be a room id or a command (a "
                            f"str), got {type(command).__name__} {command!r}")
        self.command = str(command)
        self.goal = self._resolve_goal(self.command)
        self._goal_masks = self.building.goal_mask(self.goal)
        if not set(self.command) <= set(self._charset) or len(self.command) > self._max_text:
            self._charset = "".join(sorted(set(self._charset) | set(self.command)))
            self._max_text = max(self._max_text, len(self.command))
            self.observation_space = self._make_space()

        start = options.get("start", self._default_start)
        if start is None:
            free = np.argwhere(self.map.free & ~self.goal_mask)
            if not len(free):
                raise ConfigError(f"map {self.map.name!r} has no free cell to start on")
            r, c = free[int(self.np_random.integers(len(free)))]
            start = (int(r), int(c))
        self.position = _parse_cell(start, "start")
        if not self.map.is_free(self.position):
            raise ConfigError(f"start {list(self.position)} is not a free cell of map "
                              f"{self.map.name!r}")
        self.steps = 0
        self._noise_rng = self.text_noise.rng(seed) if self.text_noise is not None else None
        self._was_reset = True
        return self._observe(), self._info()

    def step(self, action: np.int64 | int) -> tuple[Observation, SupportsFloat, bool, bool,
                                                   dict[str, Any]]:
        if not self._was_reset:
            raise ResetNeededError("Cannot call env.step() before calling env.reset()")
        if isinstance(action, np.ndarray) and action.shape == ():  # what Discrete samples
            action = action[()]
        if not _whole(action) or not 0 <= int(action) < self._n_actions:
            raise InvalidActionError(
                "step(): action must be 0-3 (up, down, left, right" + (
                    "), 4 (ascend) or 5 (descend" if self.multilevel else "")
                + f": a whole number or an Action), got {type(action).__name__} {action!r}")
        a = int(action)
        if is_level_action(a):
            return self._ride(LevelAction(a))
        r, c = self.position
        nr, nc = r + int(DELTAS[a, 0]), c + int(DELTAS[a, 1])
        if self.sensor.spec.directional and a != self.heading:
            self.heading = Action(a)  # turn in place: a step, no move
        else:
            self.heading = Action(a)
            if self.map.is_free((nr, nc)):
                self.position = (nr, nc)
        return self._advance(1)

    def _ride(self, action: LevelAction) -> tuple[Observation, SupportsFloat, bool, bool,
                                                  dict[str, Any]]:
        """Take the link on the agent's cell one stop up or down (a bump when none)."""
        ride = self.building.move(self.level, self.position, action)
        if ride is None:
            return self._advance(1)
        (self.level, self.position), cost = ride
        return self._advance(cost)

    def _advance(self, steps: int) -> tuple[Observation, SupportsFloat, bool, bool,
                                            dict[str, Any]]:
        self.steps += steps
        terminated = self.at_goal
        truncated = not terminated and self.steps >= self.horizon
        reward = 0.0 if terminated else -float(steps)
        return self._observe(), reward, terminated, truncated, self._info()

    def render(self) -> str | None:
        if self.render_mode != "ansi":
            return None
        chars = np.array(list(".#D"))[self.map.kinds]
        chars[self.goal_mask] = "G"
        if self.multilevel:
            for cell, item in self._link_items[self.level].items():
                chars[cell] = "L" if item["kind"] == "lift" else "S"
        chars[self.position] = "@"
        text = "\n".join("".join(row) for row in chars)
        return f"{self.building.levels[self.level].title}\n{text}" if self.multilevel else text

    # -- helpers --------------------------------------------------------------------------
    @property
    def at_goal(self) -> bool:
        return bool(self._goal_masks[self.level][self.position])

    @property
    def goal_mask(self) -> NDArray[np.bool_]:
        """Cells of the agent's level that reach the goal."""
        mask: NDArray[np.bool_] = self._goal_masks[self.level]
        return mask

    @property
    def goal_masks(self) -> NDArray[np.bool_]:
        """(levels, rows, cols): the cells of every level that reach the goal."""
        return self._goal_masks

    @property
    def floor(self) -> int:
        """The floor number of the agent's level."""
        return self.building.levels[self.level].floor

    def _start_level(self, floor: object) -> int:
        if floor is None:
            return self.building.start_level or 0
        level = self.building.level_of_floor(floor) if isinstance(floor, int) and \
            not isinstance(floor, bool) else None
        if level is None:
            have = ", ".join(str(f) for f in self.building.floors)
            raise ConfigError(f"floor {floor!r} is not a floor of map {self.building.name!r} "
                              f"(its floors: {have})")
        return level

    def _resolve_goal(self, command: str) -> str:
        if self.multilevel:
            return resolve_goal(self.building, command)
        return resolve_goal(self.map, command)

    def _observe(self) -> Observation:
        obs = self.sensor.observe(self.position, self.heading)
        if self._noise_rng is not None and self.text_noise is not None:
            obs["labels"] = tuple(_misread(item, self.text_noise.rate, self._noise_rng)
                                  for item in obs["labels"])
        obs["goal"] = self.command
        if self.multilevel:
            obs["level"] = self.level
            obs["links"] = self._links_in_view(obs)
        return obs

    def _links_in_view(self, obs: Observation) -> tuple[dict[str, Any], ...]:
        return links_in_view(self._link_items[self.level], self.position, obs["occupancy"])

    def _info(self) -> dict[str, Any]:
        info = {"position": self.position, "steps": self.steps, "goal": self.goal,
                "success": self.at_goal, "heading": self.heading.name.lower()}
        if self.multilevel:
            info |= {"level": self.level, "floor": self.floor}
        return info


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


def _misread(item: dict[str, Any], rate: float, rng: np.random.Generator) -> dict[str, Any]:
    """One reading of a label through OCR-like noise, with the confidence an OCR engine
    of that error rate reports for it: its characters' mean reliability, ``1 - rate``
    (engines report the mean of their characters' probabilities, as the camera reader
    does), not the chance that the whole text comes through exact, which would make a
    long sign read rightly count as hardly read."""
    room, sign = corrupt(item["room"], rate, rng), corrupt(item["sign"], rate, rng)
    return {**item, "room": room, "sign": sign,
            "confidence": float(min(max(1.0 - rate, 1e-3), 1.0 - 1e-3))}


def link_items(building: MultiLevelMap) -> list[dict[Cell, dict[str, Any]]]:
    """Per level, the observation item (``{"cell", "kind", "levels"}``) of each link cell
    on it."""
    out: list[dict[Cell, dict[str, Any]]] = [{} for _ in building.levels]
    n = len(building.levels)
    for link in building.links:
        served = np.zeros(n, dtype=np.int8)
        served[list(link.levels)] = 1
        for lv, cell in link.cells:
            out[lv][cell] = {"cell": np.array(cell, dtype=np.int64), "kind": link.kind,
                             "levels": served}
    return out


def links_in_view(items: dict[Cell, dict[str, Any]], position: Cell,
                  occupancy: NDArray[np.int8]) -> tuple[dict[str, Any], ...]:
    """The link cells of one level (:func:`link_items`) that the window ``occupancy``
    centred on ``position`` shows (each a fresh copy: an observation shares nothing with
    another)."""
    if not items:
        return ()
    k = occupancy.shape[0]
    h = k // 2
    r, c = position
    out = []
    for (lr, lc), item in items.items():
        wr, wc = lr - r + h, lc - c + h
        if 0 <= wr < k and 0 <= wc < k and occupancy[wr, wc] >= 0:
            out.append({"cell": item["cell"].copy(), "kind": item["kind"],
                        "levels": item["levels"].copy()})
    return tuple(out)


def resolve_goal(grid_map: GridMap | MultiLevelMap, command: str) -> str:
    """The room id ``command`` names, checked to be a room of ``grid_map``."""
    goal = extract_goal(command)
    if isinstance(grid_map, MultiLevelMap):
        missing = [f for f in command_floors(command) if f not in grid_map.floors]
        if missing:
            have = ", ".join(str(f) for f in grid_map.floors)
            raise GoalError(f"the command names floor {missing[0]}, which map "
                            f"{grid_map.name!r} does not have (its floors: {have})")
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
