"""The evaluation loop: reset, act, step, record. It only resets, acts and measures."""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from signnav.errors import ConfigError
from signnav.evaluation.metrics import EndReason, EpisodeRecord, spl
from signnav.perception import Perception, PerceptionSpec, make_perception, parse_perception
from signnav.planning.bfs import shortest_length
from signnav.planning.levels import level_shortest_length
from signnav.policies.base import DEFAULT_METHOD, Policy, Task, build_policy, needs_reasoner
from signnav.policies.floors import knows_levels, level_by_level
from signnav.reasoning.base import GroundTruthReasoner
from signnav.reasoning.tape import AnswerTape
from signnav.registry import Spec
from signnav.text.ocr import OcrNoise, parse_text_noise
from signnav.world.env import NavEnv
from signnav.world.episodes import Episode
from signnav.world.files import check_seed
from signnav.world.grid import GridMap
from signnav.world.levels import Move, MultiLevelMap
from signnav.world.observation import SensorSpec, check_view, parse_sensor

if TYPE_CHECKING:
    from signnav.reasoning.base import Reasoner

__all__ = ["EpisodeSettings", "Observer", "run_episode"]


@dataclass(frozen=True, slots=True, kw_only=True)
class EpisodeSettings:
    """What changes an episode besides its map, its start and goal, the method (whose
    options are in its spec) and the reasoner: the window, the step limit, the sensor
    model, the perception and the text noise. A benchmark runs every job with one of
    these, records it in ``bench.json``, and a report replays with it; a setting added
    here reaches all three.

    ``view`` and ``horizon`` of ``None`` are the episode's own (else the map's).
    """

    view: int | None = None
    horizon: int | None = None
    sensor: str = "window"
    perception: str = "truth"
    text_noise: str = "none"

    def __post_init__(self) -> None:
        object.__setattr__(self, "sensor", str(parse_sensor(self.sensor)))
        object.__setattr__(self, "perception", str(parse_perception(self.perception)))
        noise = parse_text_noise(self.text_noise)
        object.__setattr__(self, "text_noise", str(noise) if noise is not None else "none")
        if self.view is not None:
            check_view(self.view)
        if self.horizon is not None and self.horizon < 1:
            raise ConfigError(f"--horizon must be at least 1, got {self.horizon}")

    def kwargs(self) -> dict[str, Any]:
        """Keyword arguments of :func:`run_episode`."""
        return {"view": self.view, "horizon": self.horizon, "sensor": self.sensor,
                "perception": self.perception, "text_noise": self.text_noise}

    def to_dict(self) -> dict[str, Any]:
        return {"sensor": self.sensor, "perception": self.perception, "view": self.view,
                "horizon": self.horizon, "text_noise": self.text_noise}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> EpisodeSettings:
        """Read back :meth:`to_dict` (a folder written before a setting existed has its
        default)."""
        view, horizon = d.get("view"), d.get("horizon")
        return cls(view=None if view is None else int(view),
                   horizon=None if horizon is None else int(horizon),
                   sensor=str(d.get("sensor", "window")),
                   perception=str(d.get("perception", "truth")),
                   text_noise=str(d.get("text_noise", "none")))

    def flags(self, other: EpisodeSettings | None = None) -> str:
        """These settings as command-line flags (only those differing from ``other``)."""
        words = []
        for key, value in self.to_dict().items():
            if other is not None and other.to_dict()[key] == value:
                continue
            shown = "(the episode's own)" if value is None else str(value)
            words.append(f"--{key.replace('_', '-')} {shown}")
        return " ".join(words)


#: Called after each decision with the steps taken before it, the policy and its action
#: (``None`` when the policy gave up); for pictures. Its time is not counted per step.
Observer = Callable[[int, Policy, Move | None], None]


def run_episode(
    grid_map: GridMap | MultiLevelMap,
    episode: Episode,
    *,
    method: str | Spec | Policy = DEFAULT_METHOD,
    reasoner: Reasoner | None = None,
    options: Mapping[str, Any] | None = None,
    view: int | None = None,
    horizon: int | None = None,
    seed: int | None = None,
    env_name: str | None = None,
    index: int = 0,
    keep_path: bool = True,
    observer: Observer | None = None,
    sensor: str | SensorSpec | None = None,
    perception: str | PerceptionSpec | Perception | None = None,
    keep_answers: bool = True,
    text_noise: str | OcrNoise | None = None,
) -> EpisodeRecord:
    """Run one episode of ``method`` and measure it.

    View and horizon come from the arguments, else the episode, else the map's defaults.
    The seed comes from the argument, else the episode, else ``index``. ``sensor`` is the
    sensor model (default ``window``; see :mod:`signnav.world.observation`) and
    ``perception`` what the policy makes of it (``truth``, the default, or ``ocr``, which
    needs the camera sensor; see :mod:`signnav.perception`). With ``keep_answers`` the
    record holds what every question got (:class:`~signnav.reasoning.tape.AnswerTape`),
    so the episode can be replayed without asking anyone again. ``text_noise`` corrupts
    the labels the agent reads (``ocr:rate=Q[:seed=S]``, see :mod:`signnav.text.ocr`;
    default none).

    Raises ``TypeError``/``ValueError`` naming the argument for one that cannot be used
    (a reasoner given by name, a negative seed), before anything runs.

    On a building of levels the episode starts on the episode's ``floor`` (else the
    map's), a method that rides no links itself runs a level at a time
    (:class:`~signnav.policies.floors.LevelByLevel`), the shortest length counts each ride
    at its link's cost, and the record's ``extra["levels"]`` holds the level of each cell
    of its path.
    """
    _check_arguments(grid_map, episode, method, reasoner, options, seed, env_name, index,
                     observer, perception)
    view = view if view is not None else episode.view
    horizon = horizon if horizon is not None else episode.horizon
    seed = seed if seed is not None else episode.seed if episode.seed is not None else index
    env = NavEnv(grid_map, view=view, horizon=horizon, sensor=sensor,
                 text_noise=None if text_noise == "none" else text_noise)
    eyes = perception if perception is not None and not isinstance(
        perception, str | PerceptionSpec) else make_perception(perception,
                                                               sensor=env.sensor.spec)
    eyes.reset(grid_map.shape)
    options_: dict[str, Any] = {"start": episode.start, "goal": episode.command}
    if episode.floor is not None:
        options_["floor"] = episode.floor
    obs, _ = env.reset(seed=seed, options=options_)
    tape: AnswerTape | None = None
    if keep_answers and isinstance(method, str | Spec) and needs_reasoner(method):
        if reasoner is None:
            from signnav.reasoning import make_reasoner

            reasoner = make_reasoner("rules")
        reasoner = tape = AnswerTape(reasoner)
    name, policy, reasoner = build_policy(method, reasoner=reasoner, ground_truth=grid_map,
                                          options=options)
    if env.multilevel and not knows_levels(policy):
        policy = level_by_level(method, policy, reasoner, grid_map, options)
    if isinstance(reasoner, GroundTruthReasoner):
        reasoner.attach(grid_map, env.goal, seed)  # a measuring device reads the true map
    task = Task(goal=env.goal, command=env.command, shape=grid_map.shape, view=env.view,
                horizon=env.horizon, seed=seed, floors=env.building.floors if env.multilevel
                else ())
    start = env.position
    if env.multilevel:
        building = env.building
        shortest = level_shortest_length(building.free, building.links, (env.level, start),
                                         env.goal_masks)
    else:
        shortest = shortest_length(env.map.free, start, env.goal_mask)
    path = [start]
    levels = [env.level]
    usage0 = _usage(reasoner)
    reason: EndReason
    decide_s = 0.0
    perceive_s = 0.0
    if shortest is None:
        reason = "unreachable"
    elif env.at_goal:
        reason = "reached"
    else:
        policy.reset(task)
        while True:
            t0 = time.perf_counter()
            seen = eyes.perceive(obs)
            t1 = time.perf_counter()
            perceive_s += t1 - t0
            action = policy.act(seen)
            decide_s += time.perf_counter() - t1
            if observer is not None:
                observer(env.steps, policy, action)
            if action is None:
                reason = "exhausted"
                break
            obs, _, terminated, truncated, _info = env.step(action)
            path.append(env.position)
            levels.append(env.level)
            if terminated:
                reason = "reached"
                break
            if truncated:
                reason = "horizon"
                break
    success = reason == "reached"
    steps = env.steps
    stats = policy.stats
    extra = dict(stats.extra)
    if env.multilevel:
        extra["levels"] = levels if keep_path else []
    usage1 = _usage(reasoner)
    if usage1:
        extra["usage"] = {k: usage1[k] - usage0.get(k, 0) for k in usage1}
    if eyes.spec.kind != "truth":
        extra["perception"] = {"spec": str(eyes.spec), **eyes.stats(),
                               "ms_per_step": round(1000.0 * perceive_s / max(1, steps), 3)}
    return EpisodeRecord(
        env=env_name or grid_map.name,
        method=name,
        episode=index,
        seed=seed,
        start=start,
        goal=env.goal,
        success=success,
        steps=steps,
        shortest=shortest,
        spl=spl(success, shortest, steps),
        reason=reason,
        path=path if keep_path else [],
        llm=getattr(reasoner, "name", "") if reasoner is not None else "",
        llm_calls=stats.llm_calls,
        llm_failures=stats.llm_failures,
        fallback_steps=stats.fallback_steps,
        ms_per_step=1000.0 * decide_s / steps if steps else 0.0,
        extra=extra,
        answers=tape.to_json() if tape is not None else {},
    )


def _check_arguments(grid_map: object, episode: object, method: object, reasoner: object,
                     options: object, seed: object, env_name: object, index: object,
                     observer: object, perception: object) -> None:
    """The checks of :func:`run_episode`'s arguments (view, horizon and sensor are
    checked by :class:`NavEnv`)."""
    def whole(value: object) -> bool:
        return isinstance(value, int) and not isinstance(value, bool)

    if not isinstance(grid_map, GridMap | MultiLevelMap):
        raise TypeError(f"run_episode(): grid_map must be a GridMap or a MultiLevelMap "
                        f"(signnav.load_map), got {type(grid_map).__name__}")
    if not isinstance(episode, Episode):
        raise TypeError(f"run_episode(): episode must be an Episode, got "
                        f"{type(episode).__name__}")
    if not isinstance(method, str | Spec | Policy):
        raise TypeError(f"run_episode(): method must be a method spec such as 'ours' (a str "
                        f"or a Spec) or a Policy, got {type(method).__name__}")
    # Duck-typed, as the policies use it: a backend answers at least one question.
    if reasoner is not None and not any(hasattr(reasoner, q) for q in (
            "predict_region", "choose_action", "extract_goal")):
        hint = (f" (build it: signnav.reasoning.make_reasoner({reasoner!r}))"
                if isinstance(reasoner, str) else "")
        raise TypeError(f"run_episode(): reasoner must be a Reasoner or None, got "
                        f"{type(reasoner).__name__}{hint}")
    if options is not None and not isinstance(options, Mapping):
        raise TypeError(f"run_episode(): options must be a mapping of method options, got "
                        f"{type(options).__name__}")
    if seed is not None:
        check_seed(seed, "run_episode(): seed")
    if not (whole(index) and index >= 0):  # type: ignore[operator]
        raise ValueError(f"run_episode(): index must be a whole number >= 0, got {index!r}")
    if env_name is not None and not isinstance(env_name, str):
        raise TypeError(f"run_episode(): env_name must be a str, got "
                        f"{type(env_name).__name__}")
    if observer is not None and not callable(observer):
        raise TypeError(f"run_episode(): observer must be callable, got "
                        f"{type(observer).__name__}")
    if perception is not None and not isinstance(perception, str | PerceptionSpec) and \
            not callable(getattr(perception, "reset", None)):
        raise TypeError(f"run_episode(): perception must be a spec such as 'truth' or "
                        f"'ocr', a PerceptionSpec or a Perception, got "
                        f"{type(perception).__name__}")


def _usage(reasoner: Reasoner | None) -> dict[str, float]:
    """The backend's cumulative counters (calls, tokens, latency), if it keeps them."""
    usage = getattr(reasoner, "usage", None)
    if usage is None:
        return {}
    fields = ("calls", "failures", "cache_hits", "prompt_tokens", "completion_tokens",
              "latency_s")
    return {f: getattr(usage, f) for f in fields if hasattr(usage, f)}
