"""What the agent knew and believed at each step of an episode, recorded for pictures.

:class:`EpisodeCapture` is an observer for :func:`signnav.evaluation.runner.run_episode`.
After each decision it records, in bounded memory, what the policy's memory holds (as
sparse changes of the seen grids and the labels seen so far), the number of questions
asked, and what the policy believes through the :class:`~signnav.policies.base.Believes`
interface (a policy without ``belief_view`` is drawn without a belief). Belief grids are
map-sized and change everywhere each step, so only some are kept: every ``stride``-th
(the stride doubles whenever more than ``max_frames`` are held), the steps asked for, the
question steps (evenly thinned past ``max_frames``), the first and the last.
:meth:`EpisodeCapture.frames` rebuilds full frames.

Step ``n`` (1-based) is the state after the agent's ``n``-th decision: what it knew and
believed when it made it, and the path including that move.

In a building of levels the policy's memory is that of the agent's level (see
:class:`~signnav.policies.floors.LevelByLevel`): the capture keeps the seen grids and
labels of each level apart, and each frame is of the level the agent decided on, with
its floor number (``Frame.floor``) and the path of its visit to that level (given the
level of each cell of the path, :meth:`EpisodeCapture.frames`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from signnav.agent.memory import AgentMemory
from signnav.errors import ConfigError
from signnav.policies.base import DEFAULT_METHOD, Believes, Policy
from signnav.vocabulary import Seen
from signnav.world.cells import Cell
from signnav.world.grid import Label
from signnav.world.levels import Move

if TYPE_CHECKING:
    from signnav.evaluation.metrics import EpisodeRecord
    from signnav.perception import Perception
    from signnav.reasoning.base import Reasoner
    from signnav.world.episodes import Episode
    from signnav.world.grid import GridMap
    from signnav.world.levels import MultiLevelMap

__all__ = ["CAMERA_PX", "CameraTap", "EpisodeCapture", "Frame", "belief_change",
           "capture_episode", "even_steps", "normalised", "parse_steps", "step_note"]


@dataclass(frozen=True, slots=True)
class Frame:
    """Everything drawn for one step of an episode (arrays are the frame's own copies).

    Attributes:
        step: The decision this frame shows (1-based).
        occupancy: Seen occupancy, -1 unknown, 0 free, 1 occupied.
        kinds: Seen cell kinds, -1 unknown, else a ``CellKind`` value.
        labels: Room ids and signs seen so far, keyed by cell.
        path: The cells the agent stood on, its move of this step included.
        kind: The belief's kind (``"confidence"``, ``"goal belief"``, ``"none"``).
        grid: The belief grid, or ``None`` for a method without one.
        subgoal: Where the decision headed, or ``None``.
        answer: The reasoner's last answer as a caption, or "".
        asked: Whether the policy asked its reasoner at this step.
        questions: Questions asked up to and including this step.
        failure: Why this step's question got no valid answer, or "" (it got one, or
            none was asked).
        fallback: Whether this step was decided by frontier exploration instead of the
            reasoner (its answer failed, or the method escaped a loop).
        moved: How much of the belief this step's answer moved (total variation between
            the normalised beliefs before and after, in [0, 1]), or ``None`` when no
            question was asked or the method keeps no belief grid.
        level: The level (index) the agent decided on; 0 on a single floor.
        floor: That level's floor number in a building of levels, else ``None``.
        camera: What the cameras showed at this step (or the last step before it that
            was kept), as palette indices (:func:`~signnav.visualisation.raster.camera_index`),
            what was read on it boxed; ``None`` without a :class:`CameraTap`.
    """

    step: int
    occupancy: NDArray[np.int8]
    kinds: NDArray[np.int8]
    labels: Mapping[Cell, Label]
    path: list[Cell]
    kind: str
    grid: NDArray[np.float32] | None
    subgoal: Cell | None
    answer: str
    asked: bool
    questions: int
    failure: str = ""
    fallback: bool = False
    moved: float | None = None
    level: int = 0
    floor: int | None = None
    camera: NDArray[np.uint8] | None = None

    @property
    def position(self) -> Cell:
        return self.path[-1]

    @property
    def where(self) -> str:
        """``"floor 2"`` in a building of levels, else ``""``."""
        return f"floor {self.floor}" if self.floor is not None else ""

    @property
    def note(self) -> str:
        """What this step's question got (:func:`step_note`)."""
        return step_note(asked=self.asked, answer=self.answer, failure=self.failure,
                         fallback=self.fallback, moved=self.moved)


@dataclass(frozen=True, slots=True)
class _Step:
    """The small per-step facts (kept for every step)."""

    changed: NDArray[np.intp]  # flat indices of seen-grid cells that changed
    occupancy: NDArray[np.int8]  # their new values
    kinds: NDArray[np.int8]
    labels: int  # labels seen so far
    kind: str
    subgoal: Cell | None
    answer: str
    asked: bool
    questions: int
    failure: str
    fallback: bool
    moved: float | None
    level: int = 0
    floor: int | None = None


class EpisodeCapture:
    """An observer recording what the agent knew and believed (see the module docstring).

    Args:
        max_frames: Bound on the stride-kept (and on the question-step) belief grids.
        keep: Steps whose belief grid is always kept (``--at-steps``).
        camera: A :class:`CameraTap` to take each step's camera pictures from (kept as
            the belief grids are, at :data:`CAMERA_PX` pixels high).
    """

    def __init__(self, *, max_frames: int = 120, keep: Iterable[int] = (),
                 camera: CameraTap | None = None) -> None:
        if max_frames < 2:
            raise ConfigError(f"max_frames must be at least 2, got {max_frames}")
        self.max_frames = max_frames
        self.keep = frozenset(keep)
        self.stride = 1
        self._steps: list[_Step] = []
        # A level's seen grids and labels (one level, 0, on a single floor).
        self._labels: dict[int, list[tuple[Cell, Label]]] = {}
        self._occ: dict[int, NDArray[np.int8]] = {}
        self._kinds: dict[int, NDArray[np.int8]] = {}
        self._strided: dict[int, NDArray[np.float32]] = {}
        self._asked: dict[int, NDArray[np.float32]] = {}
        self._kept: dict[int, NDArray[np.float32]] = {}
        self._last: tuple[int, NDArray[np.float32]] | None = None
        self._calls = 0
        self._failures = 0
        self._fallbacks = 0
        self.has_belief = False
        self.camera = camera
        self._pictures: dict[int, NDArray[np.uint8]] = {}

    @property
    def steps(self) -> int:
        """Decisions recorded."""
        return len(self._steps)

    def __call__(self, moves: int, policy: Policy, action: Move | None) -> None:
        memory = getattr(policy, "memory", None)
        if not isinstance(memory, AgentMemory):
            raise ConfigError(f"{type(policy).__name__} keeps no seen grid to draw; "
                              "choose a method that explores (not oracle)")
        n = len(self._steps) + 1
        level = int(getattr(policy, "level", 0))
        floor = getattr(policy, "floor", None)
        floor = int(floor) if isinstance(floor, int) else None
        if level not in self._occ:
            self._occ[level] = np.full(memory.shape, Seen.UNKNOWN, dtype=np.int8)
            self._kinds[level] = np.full(memory.shape, Seen.UNKNOWN, dtype=np.int8)
            self._labels[level] = []
        occ, kinds, labels = self._occ[level], self._kinds[level], self._labels[level]
        changed = np.flatnonzero((memory.occupancy != occ) | (memory.kinds != kinds))
        occ_new = memory.occupancy.ravel()[changed].copy()
        kinds_new = memory.kinds.ravel()[changed].copy()
        occ.ravel()[changed] = occ_new
        kinds.ravel()[changed] = kinds_new
        if len(memory.labels) > len(labels):
            labels.extend(list(memory.labels.items())[len(labels):])
        stats = policy.stats
        calls = stats.llm_calls
        asked, self._calls = calls > self._calls, calls
        failed, self._failures = stats.llm_failures > self._failures, stats.llm_failures
        fallback, self._fallbacks = stats.fallback_steps > self._fallbacks, stats.fallback_steps
        view = policy.belief_view() if isinstance(policy, Believes) else None
        grid = None if view is None or view.grid is None else \
            np.asarray(view.grid, dtype=np.float32)
        moved = None
        if asked and grid is not None and self._last is not None and self._last[0] == n - 1 \
                and self._steps[-1].level == level:
            moved = belief_change(self._last[1], grid)
        self._steps.append(_Step(
            changed=changed, occupancy=occ_new, kinds=kinds_new, labels=len(labels),
            kind=view.kind if view is not None else "none",
            subgoal=view.subgoal if view is not None else None,
            answer=view.answer if view is not None else "", asked=asked, questions=calls,
            failure=stats.last_failure if failed else "", fallback=fallback, moved=moved,
            level=level, floor=floor))
        self._picture(n)
        if grid is None:
            return
        self.has_belief = True
        grid = grid.copy()
        self._last = (n, grid)
        if n in self.keep or n == 1:
            self._kept[n] = grid
        if asked:
            self._asked[n] = grid
            if len(self._asked) > self.max_frames:  # thin evenly: every other one goes
                self._asked = dict(list(self._asked.items())[::2])
        if n % self.stride == 0:
            self._strided[n] = grid
            if len(self._strided) > self.max_frames:
                self.stride *= 2
                self._strided = {k: v for k, v in self._strided.items()
                                 if k % self.stride == 0}

    def _picture(self, n: int) -> None:
        """Keep step ``n``'s camera pictures (every step while few are held; then, as the
        belief grids, every other one goes, the steps asked for kept)."""
        if self.camera is None or self.camera.last is None:
            return
        from signnav.visualisation.raster import camera_index

        pictures, marks = self.camera.last
        self._pictures[n] = camera_index(pictures, marks, CAMERA_PX)
        if len(self._pictures) > 2 * self.max_frames:
            steps = sorted(self._pictures)
            self._pictures = {k: self._pictures[k] for i, k in enumerate(steps)
                              if i % 2 == 0 or k in self.keep or k == n}

    def _picture_at(self, n: int) -> NDArray[np.uint8] | None:
        kept = [k for k in self._pictures if k <= n]
        return self._pictures[max(kept)] if kept else None

    # -- reading back ---------------------------------------------------------------------
    def available(self) -> list[int]:
        """Steps a full frame can be built for."""
        if not self.has_belief:
            return list(range(1, len(self._steps) + 1))
        return sorted(self._grids())

    def question_steps(self) -> list[int]:
        return [i + 1 for i, s in enumerate(self._steps) if s.asked]

    def _grids(self) -> dict[int, NDArray[np.float32]]:
        grids = {**self._strided, **self._asked, **self._kept}
        if self._last is not None:
            grids[self._last[0]] = self._last[1]
        return grids

    def select(self, max_frames: int) -> list[int]:
        """At most ``max_frames`` steps for an animation: the last, the question steps
        (evenly thinned if they alone are too many), the rest evenly spaced."""
        avail = self.available()
        if not avail:
            return []
        last = avail[-1]
        asked = set(self.question_steps()) & set(avail)
        chosen = set(_thin(sorted(asked - {last}), max_frames - 1)) | {last}
        rest = [s for s in avail if s not in chosen]
        chosen |= set(_thin(rest, max_frames - len(chosen)))
        return sorted(chosen)

    def frames(self, path: Sequence[Cell], steps: Iterable[int],
               levels: Sequence[int] | None = None) -> list[Frame]:
        """Full frames of ``steps`` (each must be available); ``path`` is the episode's
        and ``levels`` (in a building of levels) the level of each of its cells: a
        frame's path is then that of the agent's visit to the frame's level."""
        if levels is not None and len(levels) != len(path):
            raise ValueError(f"levels has {len(levels)} entries for a path of {len(path)} cells")
        wanted = sorted(set(steps))
        grids = self._grids()
        total = len(self._steps)
        for n in wanted:
            if not 1 <= n <= total:
                raise ConfigError(f"step {n} is not in the episode (steps 1-{total})")
            if self.has_belief and n not in grids:
                raise ConfigError(f"step {n} was not kept; ask for it before the episode runs")
        if not wanted:
            return []
        shape = next(iter(self._occ.values())).shape if self._occ else (1, 1)
        occ = {lv: np.full(shape, Seen.UNKNOWN, dtype=np.int8) for lv in self._occ}
        kinds = {lv: np.full(shape, Seen.UNKNOWN, dtype=np.int8) for lv in self._occ}
        out: list[Frame] = []
        done = 0
        for n in wanted:
            for s in self._steps[done:n]:
                occ[s.level].ravel()[s.changed] = s.occupancy
                kinds[s.level].ravel()[s.changed] = s.kinds
            done = n
            s = self._steps[n - 1]
            out.append(Frame(
                step=n, occupancy=occ[s.level].copy(), kinds=kinds[s.level].copy(),
                labels=dict(self._labels[s.level][:s.labels]),
                path=_visit(path, levels, min(n, len(path) - 1), s.level), kind=s.kind,
                grid=grids.get(n), subgoal=s.subgoal, answer=s.answer, asked=s.asked,
                questions=s.questions, failure=s.failure, fallback=s.fallback,
                moved=s.moved, level=s.level, floor=s.floor, camera=self._picture_at(n)))
        return out


def _visit(path: Sequence[Cell], levels: Sequence[int] | None, end: int,
           level: int) -> list[Cell]:
    """``path[:end + 1]``, or (given each cell's level) the cells of the agent's last visit
    to ``level`` up to ``end``: from where it arrived to where it stood at ``end`` (or
    rode away)."""
    if levels is None:
        return list(path[:end + 1])
    stop = end
    while stop > 0 and levels[stop] != level:
        stop -= 1
    first = stop
    while first > 0 and levels[first - 1] == level:
        first -= 1
    return list(path[first:stop + 1])


def step_note(*, asked: bool, answer: str, failure: str = "", fallback: bool = False,
              moved: float | None = None) -> str:
    """What a step's question got, in words, for every picture and the terminal: the
    answer (and how much of the belief the step moved), a failed answer with its reason,
    and a step frontier exploration decided instead of the reasoner. "" for a step that
    asked nothing and fell back to nothing."""
    if asked and failure:
        return f"asked: NO VALID ANSWER ({failure}); frontier exploration this step"
    parts = []
    if asked:
        parts.append(f"asked: {answer}" if answer else "asked")
        if moved is not None:
            parts.append(f"the step moved {100 * moved:.0f}% of the belief")
    if fallback:
        parts.append("frontier exploration this step (fallback)")
    return "; ".join(parts)


def normalised(grid: NDArray[np.floating]) -> NDArray[np.float64]:
    """A belief grid as a probability over cells (sums to 1; all zero stays zero)."""
    g = np.clip(np.asarray(grid, dtype=np.float64), 0.0, None)
    total = float(g.sum())
    out: NDArray[np.float64] = g / total if total > 0 else g
    return out


def belief_change(before: NDArray[np.floating], after: NDArray[np.floating]) -> float:
    """How much of the belief moved: the total variation distance between the two grids
    as probabilities over cells (0: unchanged, 1: moved entirely elsewhere)."""
    return float(0.5 * np.abs(normalised(after) - normalised(before)).sum())


def _thin(items: Sequence[int], count: int) -> list[int]:
    """``count`` items of ``items`` evenly spread (the last one included), or all of them."""
    if count <= 0:
        return []
    if len(items) <= count:
        return list(items)
    idx = np.unique(np.round(np.linspace(len(items) - 1, 0, count)).astype(int))
    return [items[int(i)] for i in idx]


def even_steps(available: Sequence[int], count: int) -> list[int]:
    """About ``count`` evenly spaced steps of ``available``, the first and last included."""
    return sorted(set(_thin(list(available), count)) | ({available[0]} if available else set()))


def parse_steps(text: str) -> list[int]:
    """``"1,10,27"`` as sorted distinct steps; a one-line error otherwise."""
    try:
        steps = sorted({int(part) for part in text.split(",") if part.strip()})
    except ValueError:
        raise ConfigError(f"--at-steps must be step numbers such as 1,10,27, "
                          f"got {text!r}") from None
    if not steps or steps[0] < 1:
        raise ConfigError(f"--at-steps must be step numbers >= 1, such as 1,10,27, "
                          f"got {text!r}")
    return steps


def capture_episode(
    grid_map: GridMap | MultiLevelMap,
    episode: Episode,
    *,
    method: str = DEFAULT_METHOD,
    reasoner: Reasoner | None = None,
    max_frames: int = 120,
    keep: Iterable[int] = (),
    **run_options: Any,
) -> tuple[EpisodeRecord, EpisodeCapture]:
    """Run one episode (see :func:`~signnav.evaluation.runner.run_episode`) and record it."""
    from signnav.evaluation.runner import run_episode

    capture = EpisodeCapture(max_frames=max_frames, keep=keep)
    record = run_episode(grid_map, episode, method=method, reasoner=reasoner,
                         observer=capture, keep_path=True, **run_options)
    return record, capture


#: Camera pictures in animations are this many pixels high (each camera's, side by side).
CAMERA_PX = 120


class CameraTap:
    """A perception that hands over what ``inner`` makes of each step, and keeps what the
    cameras showed (each frame's preview) with the boxes of what was read on each (the
    readings of an :class:`~signnav.perception.OcrPerception`; with ``truth`` the
    pictures alone), for :class:`EpisodeCapture` to draw beside the map."""

    def __init__(self, inner: Perception) -> None:
        self.inner = inner
        self.spec = inner.spec
        self.last: tuple[list[NDArray[np.uint8]],
                         list[list[tuple[tuple[int, int, int, int], int]]]] | None = None

    def reset(self, shape: tuple[int, int]) -> None:
        self.inner.reset(shape)
        self.last = None

    def perceive(self, obs: dict[str, Any]) -> dict[str, Any]:
        from signnav.visualisation.raster import ROOM, SIGN

        out = self.inner.perceive(obs)
        frames = obs.get("frames") or ()
        if not frames:
            self.last = None
            return out
        readings = getattr(self.inner, "last", ())
        pictures, marks = [], []
        for frame in frames:
            k = frame.scale
            pictures.append(frame.preview)
            marks.append([((round(r.box[0] * k), round(r.box[1] * k), round(r.box[2] * k),
                            round(r.box[3] * k)), SIGN if r.sign else ROOM)
                          for r in readings if r.camera == frame.camera])
        self.last = (pictures, marks)
        return out

    def stats(self) -> dict[str, Any]:
        return self.inner.stats()
