"""``ours``: the paper's confidence-grid method (Algorithm 1, Section IV).

Each step: fold the observation in; if the goal's label is seen, go there (A*); else ask
the reasoner for a region, decay the confidence grid (``C <- alpha * C``), add 1 to every
cell of the predicted region relative to the agent, reset explored cells to 0, take the
centroid of the argmax cells as the subgoal (snapped to a reachable cell when it falls
in a wall), fall back to the nearest frontier when the subgoal is the agent's own cell,
plan with A* on the seen grid (unknown cells traversable) and take the first step.

Query policies (:data:`QueryPolicy`):

* ``every-step``: ask at every step, as in the paper;
* ``on-new-information`` (default): ask again only when the seen labels changed (a new
  sign, or ``new_rooms`` new room numbers since the last question) or the current
  subgoal was reached or became unreachable; in between, the last answer is reused in
  the confidence update. On the seven buildings this asks about 30 times less often
  than ``every-step`` for the same SPL (docs/methods.md).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import NDArray

from signnav.agent.memory import AgentMemory
from signnav.errors import ReasonerError
from signnav.options import check_fields, option
from signnav.planning.astar import PLAN_BUDGET, astar
from signnav.policies.base import (
    POLICIES,
    BeliefView,
    PolicySetup,
    PolicyStats,
    Task,
    answer_caption,
    read_only,
)
from signnav.policies.parts import (
    Pilot,
    QuestionSchedule,
    blocked,
    first_action,
    follow,
    passable_optimistic,
)
from signnav.reasoning.base import Reasoner, Region, RegionPrediction
from signnav.vocabulary import Seen
from signnav.world.cells import Action, Cell
from signnav.world.env import Observation

if TYPE_CHECKING:
    from signnav.policies.level_choice import AskLevel

__all__ = ["ConfidenceConfig", "ConfidenceGrid", "ConfidenceGridPolicy", "QueryPolicy",
           "add_region", "region_span"]

QueryPolicy = Literal["every-step", "on-new-information"]


@dataclass(frozen=True, slots=True, kw_only=True)
class ConfidenceConfig:
    """Options of the paper's method.

    Attributes:
        alpha: Exponential decay of the confidence grid each update, in (0, 1).
        steps_per_query: Ask at most once every this many steps (the authors'
            simulation moved 3 cells a query; Algorithm 1 asks every step).
        query: When to ask the reasoner (see module docstring).
        new_rooms: With ``on-new-information``, this many room numbers not seen at the
            last question count as new information (any new sign always does).
        max_questions: With ``on-new-information``, questions per episode at most; then
            the last answer is reused (``every-step`` asks every step, as the paper).
    """

    alpha: float = option(0.9, gt=0, lt=1)
    steps_per_query: int = option(1, ge=1)
    query: QueryPolicy = "on-new-information"
    new_rooms: int = option(8, ge=1)
    max_questions: int = option(64, ge=1)

    def __post_init__(self) -> None:
        check_fields(self)


def region_span(region: Region, position: Cell) -> tuple[int, slice]:
    """The cells of ``region`` relative to ``position``: all of an axis's lines in a
    slice (axis 0: rows, for "up" and "down"; axis 1: columns)."""
    r, c = position
    return {"up": (0, slice(None, r)), "down": (0, slice(r + 1, None)),
            "left": (1, slice(None, c)), "right": (1, slice(c + 1, None))}[region]


def add_region(conf: NDArray[np.float64], region: Region, position: Cell) -> None:
    """Add 1 to every cell of ``region`` relative to ``position`` (in place)."""
    axis, span = region_span(region, position)
    if axis == 0:
        conf[span, :] += 1.0
    else:
        conf[:, span] += 1.0


#: The most blocks the exact table of :class:`ConfidenceGrid` holds (a few passes over
#: it a step: about a millisecond). On the shipped buildings it stays under 17,000 (the
#: scanned one's longest episodes); past it the grid goes on in its separable form.
TABLE_BUDGET = 2**16
#: Below this the separable form's scale is folded into its lines (so that the
#: increments 1 / scale stay far from overflow: after about 4,400 decays at alpha 0.9).
_SMALLEST_SCALE = 1e-190


class ConfidenceGrid:
    """The paper's confidence grid C, without a pass over every cell.

    Every update multiplies every cell by ``alpha`` and adds 1 to all the rows above or
    below the agent, or all the columns left or right of it; explored cells are 0. So
    two unexplored cells hold the same value whenever they lie in the same band of rows
    between updates' edges and the same band of columns: the grid is a table of values
    over bands of rows times bands of columns (:attr:`values`), and an update does to the
    table exactly what it does to every cell of each block, in the same order, so the
    values are bit for bit the dense grid's. A band is split where an update's edge falls
    inside it, and neighbouring bands whose values are all equal are joined again.

    The table's size follows the answers of the episode (rows visited with an up or down
    answer, times columns visited with a left or right one). Past :data:`TABLE_BUDGET`
    blocks it is dropped and the grid goes on in its separable form, kept all along:
    ``C[r, c] = scale * (rows[r] + cols[c])`` on unexplored cells, where the decay is the
    scalar ``scale`` and an update adds ``1 / scale`` to a slice of ``rows`` or ``cols``:
    the same sums, rounded differently, so values that differ only by answers hundreds
    of steps old (below the last bit of a double) may tie in one form and not the other.

    Zeroing the explored cells is the memory's record of what is explored: the argmax
    cells and their centroid come from the explored cells' counts and sums in blocks
    (:meth:`~signnav.agent.memory.AgentMemory.explored_in`).
    """

    def __init__(self, shape: tuple[int, int], alpha: float) -> None:
        self.shape = shape
        self.alpha = alpha
        #: The bands' edges on each axis: band i is ``[edges[i], edges[i + 1])``.
        self.edges = [np.array([0, shape[0]]), np.array([0, shape[1]])]
        #: The exact table (``None`` once it outgrew the budget).
        self.values: NDArray[np.float64] | None = np.zeros((1, 1))
        self.scale = 1.0
        self.lines = (np.zeros(shape[0]), np.zeros(shape[1]))
        self._sorted: list[_SortedLine | None] = [None, None]

    @property
    def exact(self) -> bool:
        """Whether the grid is still kept as the exact table."""
        return self.values is not None

    def update(self, region: Region, position: Cell) -> None:
        """``C <- alpha * C``, then 1 added to ``region`` relative to ``position``."""
        axis, span = region_span(region, position)
        self.scale *= self.alpha
        if self.scale < _SMALLEST_SCALE:
            for line in self.lines:
                line *= self.scale
            self.scale = 1.0
            self._sorted = [None, None]
        self.lines[axis][span] += 1.0 / self.scale
        self._sorted[axis] = None
        if self.values is None:
            return
        self.values *= self.alpha
        size = self.shape[axis]
        cut = min(max(int(span.stop if span.start is None else span.start), 0), size)
        if 0 < cut < size:
            self._split(axis, cut)
        at = int(np.searchsorted(self.edges[axis], cut))
        lo, hi = (0, at) if span.start is None else (at, len(self.edges[axis]) - 1)
        if axis == 0:
            self.values[lo:hi, :] += 1.0
        else:
            self.values[:, lo:hi] += 1.0
        self._join()
        if self.values.size > TABLE_BUDGET:
            self.values = None

    def _split(self, axis: int, cut: int) -> None:
        assert self.values is not None
        edges = self.edges[axis]
        i = int(np.searchsorted(edges, cut))
        if edges[i] == cut:
            return
        self.edges[axis] = np.insert(edges, i, cut)
        self.values = np.insert(self.values, i - 1, np.take(self.values, i - 1, axis=axis),
                                axis=axis)

    def _join(self) -> None:
        """Join neighbouring bands whose values are all equal."""
        assert self.values is not None
        for axis in (0, 1):
            v = self.values if axis == 0 else self.values.T
            same = np.all(v[1:] == v[:-1], axis=1)
            if same.any():
                drop = np.flatnonzero(same) + 1  # the second band of each equal pair
                self.values = np.delete(self.values, drop, axis=axis)
                self.edges[axis] = np.delete(self.edges[axis], drop)

    def dense(self, explored: NDArray[np.bool_]) -> NDArray[np.float64]:
        """C as a grid (for pictures: a pass over every cell)."""
        if self.values is not None:
            grid: NDArray[np.float64] = np.repeat(
                np.repeat(self.values, np.diff(self.edges[0]), axis=0),
                np.diff(self.edges[1]), axis=1)
        else:
            grid = self.scale * (self.lines[0][:, None] + self.lines[1][None, :])
        grid[explored] = 0.0
        return grid

    def argmax(self, memory: AgentMemory) -> tuple[list[tuple[int, int, int, int]], int, int, int]:
        """The unexplored cells of the largest value: the blocks ``(r0, r1, c0, c1)``
        holding them, and their number and sums of rows and of columns (``[]`` and zeros
        when every unexplored cell is 0, as the dense grid's argmax then is no cell)."""
        return (self._table_argmax if self.values is not None else self._line_argmax)(memory)

    def _table_argmax(self, memory: AgentMemory
                      ) -> tuple[list[tuple[int, int, int, int]], int, int, int]:
        assert self.values is not None
        values = self.values.ravel().copy()
        er, ec = self.edges
        bands = len(ec) - 1
        while True:
            peak = values.max()
            if peak <= 0.0:
                return [], 0, 0, 0
            top = np.flatnonzero(values == peak)
            found = _unexplored(memory, [(int(er[i]), int(er[i + 1]), int(ec[j]), int(ec[j + 1]))
                                         for i, j in (divmod(int(k), bands) for k in top)])
            if found[0]:
                return found
            values[top] = -np.inf  # explored through: the next value down

    def _line_argmax(self, memory: AgentMemory
                     ) -> tuple[list[tuple[int, int, int, int]], int, int, int]:
        """The separable form's argmax: first the largest value of an unexplored cell,
        found block by block of the memory's blocks, best bound first (a block's values
        are at most its largest row line plus its largest column line, which a block with
        no explored cell reaches; a block with some is worked out cell by cell) until no
        block left can hold more; then every pair of a row value and a column value whose
        sum is that value, and their unexplored cells. The same cells as walking the
        pairs from the largest sum down, without walking the explored ones."""
        peak = self._line_peak(memory)
        if peak <= 0.0:
            return [], 0, 0, 0
        rows, cols = (self._line(0), self._line(1))
        lo = _first_below(rows.values, cols.values, peak, strict=False)
        hi = _first_below(rows.values, cols.values, peak, strict=True)
        # Each row value's columns are the ones of column values lo..hi - 1: the row values
        # with the same lo and hi share them (their rows and columns taken as runs).
        ranks_r, ranks_c = rows.ranks(), cols.ranks()
        out: tuple[list[tuple[int, int, int, int]], int, int, int] = ([], 0, 0, 0)
        which = np.flatnonzero(lo < hi)
        spans = lo[which] * (len(cols.values) + 1) + hi[which]
        for span in np.unique(spans):
            values = which[spans == span]
            a, z = divmod(int(span), len(cols.values) + 1)
            row_runs = _runs(np.isin(ranks_r, values))
            col_runs = _runs((ranks_c >= a) & (ranks_c < z))
            found = _unexplored(memory, [(r0, r1, c0, c1) for r0, r1 in row_runs
                                         for c0, c1 in col_runs])
            out = (out[0] + found[0], out[1] + found[1], out[2] + found[2],
                   out[3] + found[3])
        return out

    def _line_peak(self, memory: AgentMemory) -> float:
        """The largest ``rows[r] + cols[c]`` over the unexplored cells (``-inf`` when every
        cell is explored)."""
        line_r, line_c = self.lines
        explored = memory.explored_blocks
        b = explored.block
        rows, cols = self.shape
        starts_r, starts_c = np.arange(0, rows, b), np.arange(0, cols, b)
        top_r = np.maximum.reduceat(line_r, starts_r)
        top_c = np.maximum.reduceat(line_c, starts_c)
        # Rounding keeps order, so a block's largest sum is its largest lines' sum.
        bound = top_r[:, None] + top_c[None, :]
        area = np.outer(np.diff(np.append(starts_r, rows)), np.diff(np.append(starts_c, cols)))
        bound[explored.count >= area] = -np.inf
        flat = bound.ravel()
        peak = -np.inf
        for k in np.argsort(-flat, kind="stable"):
            if not flat[k] > peak:
                break
            i, j = divmod(int(k), bound.shape[1])
            if not explored.count[i, j]:
                peak = float(flat[k])
                continue
            r0, c0 = i * b, j * b
            r1, c1 = min(rows, r0 + b), min(cols, c0 + b)
            values = line_r[r0:r1, None] + line_c[None, c0:c1]
            values[memory.explored[r0:r1, c0:c1]] = -np.inf
            peak = max(peak, float(values.max()))
        return peak

    def _line(self, axis: int) -> _SortedLine:
        line = self._sorted[axis]
        if line is None:
            line = self._sorted[axis] = _SortedLine(self.lines[axis])
        return line

    def nearest(self, memory: AgentMemory, rects: list[tuple[int, int, int, int]],
                target: Cell) -> Cell | None:
        """The unexplored cell of ``rects`` nearest ``target`` (squared distance; the first
        in row-major order among equally near ones), searched in a growing window."""
        rows, cols = self.shape
        tr, tc = target
        reach = 1
        while True:
            r0, r1 = max(0, tr - reach), min(rows, tr + reach + 1)
            c0, c1 = max(0, tc - reach), min(cols, tc + reach + 1)
            inside = np.zeros((r1 - r0, c1 - c0), dtype=bool)
            for a0, a1, b0, b1 in rects:
                q0, q1, p0, p1 = max(a0, r0), min(a1, r1), max(b0, c0), min(b1, c1)
                if q0 < q1 and p0 < p1:
                    inside[q0 - r0:q1 - r0, p0 - c0:p1 - c0] = True
            inside &= ~memory.explored[r0:r1, c0:c1]
            rr, cc = np.nonzero(inside)
            whole = (r0, r1, c0, c1) == (0, rows, 0, cols)
            if len(rr):
                d2 = (rr + r0 - tr) ** 2 + (cc + c0 - tc) ** 2
                i = int(np.argmin(d2))
                if whole or d2[i] <= reach * reach:
                    return (int(rr[i]) + r0, int(cc[i]) + c0)
            elif whole:
                return None
            reach *= 2


class _SortedLine:
    """A line's distinct values, largest first, and (on demand) each index's place
    among them."""

    def __init__(self, line: NDArray[np.float64]) -> None:
        self._order = np.argsort(-line, kind="stable")
        ordered = line[self._order]
        cuts = np.flatnonzero(np.diff(ordered)) + 1
        self._starts = np.concatenate([[0], cuts])
        self._ends = np.concatenate([cuts, [len(ordered)]])
        self.values = ordered[self._starts]
        self._ranks: NDArray[np.intp] | None = None

    def ranks(self) -> NDArray[np.intp]:
        """Each index's value as its place among the distinct values (0: the largest)."""
        if self._ranks is None:
            ranks = np.empty(len(self._order), dtype=np.intp)
            ranks[self._order] = np.repeat(np.arange(len(self.values)), self._ends - self._starts)
            self._ranks = ranks
        return self._ranks


def _first_below(high: NDArray[np.float64], low: NDArray[np.float64], value: float, *,
                 strict: bool) -> NDArray[np.intp]:
    """For each ``high[i]``, the first index ``j`` into ``low`` (sorted largest first) with
    ``high[i] + low[j]`` below ``value`` (``strict``) or at most ``value``; ``len(low)``
    when none is. Sums fall as ``j`` grows (rounding keeps order): a bisection, all
    ``i`` at once."""
    lo = np.zeros(len(high), dtype=np.intp)
    hi = np.full(len(high), len(low), dtype=np.intp)
    while True:
        active = lo < hi
        if not active.any():
            return lo
        mid = (lo + hi) // 2
        sums = high + low[np.minimum(mid, len(low) - 1)]
        below = (sums < value) if strict else (sums <= value)
        hi = np.where(active & below, mid, hi)
        lo = np.where(active & ~below, mid + 1, lo)


def _runs(mask: NDArray[np.bool_]) -> list[tuple[int, int]]:
    """The runs ``[a, b)`` of ``True`` in ``mask``."""
    edges = np.flatnonzero(np.diff(mask.astype(np.int8), prepend=0, append=0))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def _unexplored(memory: AgentMemory, rects: list[tuple[int, int, int, int]]
                ) -> tuple[list[tuple[int, int, int, int]], int, int, int]:
    """Of ``rects``, the ones with unexplored cells, and the number of those cells and
    the sums of their rows and of their columns (exact integers)."""
    kept: list[tuple[int, int, int, int]] = []
    n = sr = sc = 0
    for r0, r1, c0, c1 in rects:
        e_n, e_r, e_c = memory.explored_in(r0, r1, c0, c1)
        cells = (r1 - r0) * (c1 - c0)
        if e_n == cells:
            continue
        kept.append((r0, r1, c0, c1))
        n += cells - e_n
        sr += (c1 - c0) * ((r0 + r1 - 1) * (r1 - r0) // 2) - e_r
        sc += (r1 - r0) * ((c0 + c1 - 1) * (c1 - c0) // 2) - e_c
    return kept, n, sr, sc


class ConfidenceGridPolicy:
    """The paper's method: a confidence grid over the reasoner's regions, its centroid
    the subgoal; it holds a frontier explorer as its fallback."""

    def __init__(self, reasoner: Reasoner, config: ConfidenceConfig) -> None:
        self.reasoner = reasoner
        self.config = config
        self.stats = PolicyStats()
        self.pilot = Pilot()
        self.schedule = QuestionSchedule(config.new_rooms, config.max_questions)
        self.task: Task | None = None
        self.grid = ConfidenceGrid((1, 1), config.alpha)
        self._answer: RegionPrediction | None = None
        self._since_query = 0
        self._subgoal: Cell | None = None
        self._unreachable = False
        self._plan: list[Cell] = []
        self._recent: deque[Cell] = deque(maxlen=12)
        self._escape = False
        self._escape_started = False

    def level_chooser(self) -> AskLevel:
        """In a building of levels: search the level the reasoner answers to "which
        level", taken as it is (:class:`~signnav.policies.level_choice.AskLevel`)."""
        from signnav.policies.level_choice import AskLevel

        return AskLevel(self.reasoner)

    @property
    def memory(self) -> AgentMemory:
        return self.pilot.memory

    def reset(self, task: Task) -> None:
        self.task = task
        self.stats = PolicyStats()
        self.pilot.reset(task)
        self.schedule.reset()
        self.grid = ConfidenceGrid(task.shape, self.config.alpha)
        self._answer = None
        self._since_query = 0
        self._subgoal = None
        self._unreachable = False
        self._plan = []
        self._recent.clear()
        self._escape = False
        self._escape_started = False

    def act(self, obs: Observation) -> Action | None:
        assert self.task is not None, "call reset() before act()"
        return self.pilot.step(obs, self._explore)

    def belief_view(self) -> BeliefView | None:
        """The confidence grid C, the subgoal (its argmax centroid, or the frontier or
        seen goal the last step headed for instead) and the last answer."""
        return BeliefView(kind="confidence", grid=read_only(self.conf),
                          subgoal=self.pilot.heading(self._subgoal),
                          answer=answer_caption(self._answer))

    @property
    def conf(self) -> NDArray[np.float64]:
        """The confidence grid C (worked out from :attr:`grid`: a pass over every cell)."""
        return self.grid.dense(self.memory.explored)

    # -- Algorithm 1 ----------------------------------------------------------------------
    def _explore(self) -> Action | None:
        memory = self.memory
        self._recent.append(memory.position)
        if self._escape or self._stuck():
            # Answers that flip as the agent steps back and forth can hold the centroid
            # between two cells for ever; a frontier excursion breaks the loop (and keeps
            # the method complete). It ends when that frontier is reached.
            action = self.pilot.fall_back()
            self._escape = len(self.pilot.explorer.path) > 2
            self.stats.fallback_steps += 1
            self.stats.extra["escapes"] = self.stats.extra.get("escapes", 0) + (
                0 if self._escape_started else 1)
            self._escape_started = self._escape
            self._recent.clear()
            return action
        answer = self._region()
        if answer is None:  # the reasoner failed: frontier exploration for this step
            self.stats.fallback_steps += 1
            self._subgoal = None
            return self.pilot.fall_back()
        self.grid.update(answer.region, memory.position)
        subgoal = self._centroid_subgoal()
        if subgoal is None or subgoal == memory.position:
            self.stats.fallback_steps += 1
            self._subgoal = None
            return self.pilot.fall_back()
        path = self._plan_to(subgoal)
        # "Became unreachable": the last step had a plan, this one cannot make one.
        self._unreachable = path is None and self._subgoal is not None
        if path is None or len(path) < 2:
            self.stats.fallback_steps += 1
            self._subgoal = None
            return self.pilot.fall_back()
        self._subgoal = subgoal
        self._plan = path
        return first_action(path)

    def _stuck(self) -> bool:
        """Whether the last steps went back and forth over a couple of cells."""
        return len(self._recent) == self._recent.maxlen and len(set(self._recent)) <= 3

    def _needs_question(self) -> bool:
        config = self.config
        if self._answer is None or config.query == "every-step":
            return self._since_query >= config.steps_per_query or self._answer is None
        memory = self.memory
        # Also when the subgoal was reached, or can no longer be reached.
        used_up = self._unreachable or self._subgoal == memory.position
        return self._since_query >= config.steps_per_query and \
            self.schedule.due(memory, also=used_up)

    def _region(self) -> RegionPrediction | None:
        self._since_query += 1
        if not self._needs_question():
            return self._answer
        self._since_query = 0
        self.schedule.asking(self.memory)
        self.stats.llm_calls += 1
        try:
            assert self.task is not None
            self._answer = self.reasoner.predict_region(self.memory.snapshot(), self.task.goal)
        except ReasonerError as exc:
            self.stats.failed(exc)
            self._answer = None
        return self._answer

    def _centroid_subgoal(self) -> Cell | None:
        rects, n, sum_r, sum_c = self.grid.argmax(self.memory)
        if not n:
            return None
        # The argmax cells' mean row and column (exact sums, one division: as a mean of
        # the cells' indices would be).
        target = (round(sum_r / n), round(sum_c / n))
        if self.memory.occupancy[target] != Seen.OCCUPIED:
            return target
        # The centroid fell in a wall: snap to the nearest argmax cell (none is a wall:
        # argmax cells are unexplored).
        return self.grid.nearest(self.memory, rects, target)

    def _plan_to(self, subgoal: Cell) -> list[Cell] | None:
        """A* on the seen grid, unknown cells traversable; re-planned every step."""
        memory = self.memory
        if subgoal == self._subgoal:
            path = follow(self._plan, memory.position)
            if len(path) >= 2 and not blocked(path, memory.occupancy):
                return path
        return astar(passable_optimistic(memory.occupancy), memory.position, subgoal,
                     budget=PLAN_BUDGET)


@POLICIES.register("ours", config=ConfidenceConfig, needs=("reasoner",),
                   summary="the paper's confidence grid over the reasoner's regions "
                           "(Algorithm 1)")
def _make_ours(setup: PolicySetup, config: ConfidenceConfig) -> ConfidenceGridPolicy:
    assert setup.reasoner is not None
    return ConfidenceGridPolicy(setup.reasoner, config)
