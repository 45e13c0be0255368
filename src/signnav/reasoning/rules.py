"""``rules``: the embedded, deterministic, offline reasoner (the default backend).

Evidence in order of strength:

1. the goal's own label is in view: its direction;
2. a sign that names the goal (a range, a list or the id, with a direction): the
   nearest such sign's direction;
3. the numbering of the rooms seen so far (see :mod:`signnav.reasoning.numbering`):
   the direction of the extrapolated goal cell, along the axis it moves most;
4. nothing: toward the largest unexplored region that has a frontier.

Per-label work (parsing signs and ids) is cached; the label-derived arrays are rebuilt
only when the set of seen labels changed, so a question costs tens of microseconds
plus a few whole-grid numpy operations for the fallback.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import cast

import numpy as np
from numpy.typing import NDArray

from signnav.agent.memory import Snapshot
from signnav.errors import ConfigError
from signnav.planning.bfs import nearest_path
from signnav.planning.frontier import frontier_cells
from signnav.reasoning.base import (
    REASONERS,
    ActionChoice,
    ActionStyle,
    HistoryItem,
    Region,
    RegionPrediction,
    SignReading,
    Usage,
)
from signnav.reasoning.numbering import NumberingFit, fit_numbering
from signnav.reasoning.signs import read_for, superseded
from signnav.text.goals import extract_goal
from signnav.text.rooms import RoomId, parse_room
from signnav.text.signs import Heading, RoomSpec, SignClause, SignWay, parse_sign, repairs
from signnav.vocabulary import STEPS, Direction, Seen
from signnav.world.cells import ACTION_DELTAS, ACTIONS, Action, Cell, action_between, in_cone
from signnav.world.grid import Label, reach_mask

__all__ = ["RulesReasoner", "other_place", "region_of"]

def region_of(dr: float, dc: float) -> Region:
    """The region of a displacement: the axis that moves more (ties go to columns)."""
    if abs(dc) >= abs(dr):
        return "right" if dc > 0 else "left"
    return "down" if dr > 0 else "up"


@dataclass(frozen=True, slots=True)
class _Seen:
    """What the seen labels say about one goal; rebuilt when the labels change."""

    goal_cells: tuple[Cell, ...]
    signs: tuple[SignReading, ...]  # the signs naming the goal, and what each says
    cells: NDArray[np.float64]  # numbered labels usable for the pattern
    keys: NDArray[np.float64]
    odd: NDArray[np.bool_]
    other_block: tuple[Cell, ...]  # rooms numbered in another hundred than the goal
    ring: int | None = None  # numbers round the floor's ring, when signs show it wraps


def _index(labels: Snapshot, goal: RoomId) -> _Seen:
    """What ``labels`` say about ``goal``."""
    goal_cells: list[Cell] = []
    signs: list[SignReading] = []
    numbered: list[tuple[Cell, RoomId]] = []
    named: list[RoomSpec] = []  # the rooms every sign seen names
    goal_clauses: list[SignClause] = []  # the clauses that name the goal
    for cell, label in labels.labels.items():
        if label.room:
            room = parse_room(label.room)
            if room.matches(goal):
                goal_cells.append(cell)
            if room.number is not None:
                numbered.append((cell, room))
        if label.sign and goal.number is not None:
            named.extend(spec for clause in parse_sign(label.sign) for spec in clause.rooms)
        if label.sign and (read := _read_sign(labels, cell, label, goal)) is not None:
            if (clause := read_for(label.sign, goal, cell, labels.occupancy,
                                   label.facing)) is not None:
                goal_clauses.append(clause)
            ways, mixes = read
            likeliest = max(ways, key=lambda w: w.weight)
            sure = len(ways) == 1 and ways[0].weight >= 1.0 - 1e-9
            signs.append(SignReading(
                cell=cell, direction=cast("Region", likeliest.heading), then=likeliest.then,
                rooms=label.sign, other_blocks=mixes, ways=() if sure else ways))
    numbered = _uncontradicted(numbered, labels)
    # A later sure sign on a sure sign's way supersedes it (an unsure one spreads the
    # belief and supersedes nothing).
    done = iter(superseded([s for s in signs if s.sure]))
    signs = [replace(s, superseded=next(done)) if s.sure else s for s in signs]
    # A block's numbering is evidence about that block only: the pattern is fitted to
    # the rooms that can be of the goal's block and floor (and of its number's width,
    # while two such are seen), never to another block's; those say the goal is not
    # near them.
    width = len(str(goal.number)) if goal.number is not None else 0
    same = [(c, r) for c, r in numbered if r.same_place(goal)]
    place = [(c, r) for c, r in same if not other_place(r, goal)]
    family = [(c, r) for c, r in place if len(str(r.number)) == width]
    if len(family) < 2:
        family = place
    if len(family) < 2:
        # Hundreds in one block are often one floor's wings numbered on (6xx, then 7xx):
        # with fewer than two of the goal's hundred seen, the block's other hundreds
        # show which way its numbers run. Another block's or floor's never do.
        family = same
    others = [(c, r) for c, r in numbered if other_place(r, goal)]
    other = [c for c, _ in others] + _runs_on(others, goal, labels.shape)
    return _Seen(
        goal_cells=tuple(goal_cells),
        signs=tuple(signs),
        cells=np.array([c for c, _ in family], dtype=np.float64).reshape(-1, 2),
        keys=np.array([r.key for _, r in family], dtype=np.float64),
        odd=np.array([r.odd for _, r in family], dtype=bool),
        other_block=tuple(other),
        ring=_ring(goal, goal_clauses, named),
    )


def _place(room: RoomId) -> tuple[str, int, int]:
    """What the rooms of one run along a corridor share: block, the number's width and
    its hundred (``B-214`` and ``B-231``; not ``B-21`` or ``B-2140``)."""
    assert room.number is not None
    return (room.block, len(str(room.number)), room.number // 100)


def _uncontradicted(numbered: list[tuple[Cell, RoomId]], labels: Snapshot
                    ) -> list[tuple[Cell, RoomId]]:
    """``numbered`` without the rooms read with doubt that their neighbours contradict:
    a number OCR damaged (a digit dropped or doubled, a block's dash lost: ``45-8006``
    among 800A ... 800F) reads as another block, width or hundred than every room within
    a view of it, while two or more of those agree with each other. Such a reading is
    doubted, not believed: it would say the goal is not near here, or bend the
    numbering. A room read without doubt, or with no such neighbours, stands (a run of
    numbers may really turn from 6xx to 7xx at a corner)."""
    doubted = [i for i, (cell, _) in enumerate(numbered) if cell in labels.readings]
    if not doubted or len(numbered) < 3:
        return numbered
    cells = np.array([c for c, _ in numbered], dtype=np.int64)
    places = [_place(r) for _, r in numbered]
    radius = max(labels.view, 3)
    drop: set[int] = set()
    for i in doubted:
        near = np.flatnonzero(np.abs(cells - cells[i]).max(axis=1) <= radius)
        others = [places[j] for j in near if j != i]
        if len(others) >= 2 and places[i] not in others and \
                max(others.count(p) for p in set(others)) >= 2:
            drop.add(i)
    return [x for i, x in enumerate(numbered) if i not in drop]


#: Of the texts read on a sign with doubt, the latest this many are weighed: all of them
#: but on a sign the agent lingers by (each view is read afresh, and every reading that
#: names the goal is a vote; eight, as before, left out the many good readings of a sign
#: seen from a corridor the agent walked up and down).
_READINGS = 32


def _read_sign(labels: Snapshot, cell: Cell, label: Label, goal: RoomId
               ) -> tuple[tuple[SignWay, ...], bool] | None:
    """What the sign at ``cell`` says about ``goal``: its clause's readings, and whether
    the clause also sends other blocks' rooms the same way; ``None`` when it names the
    goal with no reading. A sign read with doubt (OCR) is every recent text read on it,
    each weighed by its evidence: readings that name the goal vote for their ways (a
    text that names it not, or with no way, is a misreading that says nothing). The
    evidence is the reading's doubt: the ways' probabilities sum to the evidence for
    them (at most 1), so a sign read once and unsurely is an unsure sign whose belief
    keeps the rest as it was, and only readings as good as certain make it sure."""
    assert label.sign is not None
    doubted = [(t, v) for (kind, t), v in labels.readings.get(cell, {}).items()
               if kind == "sign"][-_READINGS:]
    # a text read with doubt may have said what its repairs say (a range that lost its
    # dash), each as likely as the text layer says; a sure one says what it says
    texts = [(t, v * p) for text, v in doubted for t, p in repairs(text)] \
        or [(label.sign, 1.0)]
    votes: dict[tuple[Heading, Direction | None], float] = {}
    total = 0.0
    mixes = False
    for text, weight in texts:
        clause = read_for(text, goal, cell, labels.occupancy, label.facing)
        if clause is None:
            continue
        total += weight
        mixes = mixes or _mixes_blocks(clause, goal)
        for w in clause.ways:
            votes[(w.heading, w.then)] = votes.get((w.heading, w.then), 0.0) + weight * w.weight
    if total <= 0:
        return None
    scale = max(total, 1.0)  # readings of one sign with more evidence than 1 share it
    ways = tuple(SignWay(h, t, round(v / scale, 9)) for (h, t), v in votes.items())
    return ways, mixes


def other_place(room: RoomId, goal: RoomId) -> bool:
    """Whether ``room`` is of another numbering block than ``goal``, so the goal is
    probably not near it: another block (both ids have one: ``D-101`` for ``A-111``),
    another dotted floor (``3.05`` for ``2.14``), or, as buildings number wings and
    floors in hundreds (1xx, 2xx; 700s, 800s), another hundred than a goal of 100 or
    more."""
    if room.number is None or goal.number is None:
        return False
    if goal.block and room.block and room.block != goal.block:
        return True
    if goal.floor is not None and room.floor is not None and room.floor != goal.floor:
        return True
    return goal.number >= 100 and room.number // 100 != goal.number // 100


def _spans(specs: Sequence[RoomSpec], goal: RoomId) -> list[tuple[int, int]]:
    """The numbers (low, high) of the ids and ranges in ``specs`` that can be of the
    goal's block and floor."""
    out = []
    for spec in specs:
        if spec.prefix or spec.block or spec.low.number is None or spec.high.number is None:
            continue
        if spec.low.same_place(goal) and spec.high.same_place(goal):
            out.append((spec.low.number, spec.high.number))
    return out


def _ring(goal: RoomId, clauses: Sequence[SignClause], named: Sequence[RoomSpec]
          ) -> int | None:
    """How many numbers round the floor's ring, when a sign shows its numbering wraps:
    a clause that names the goal, the lowest number any sign seen names, together with
    the highest ("Rooms 1.11, 1.51-1.63 to the left" where the signs name 1.11-1.63),
    and not the numbers between, says that one way from the sign the numbers run up to
    the last and on to the first: round a ring (a courtyard's corridor), where the
    first room is next to the last. ``None`` otherwise."""
    if goal.number is None or not clauses:
        return None
    every = _spans(named, goal)
    if not every:
        return None
    first = min(lo for lo, _ in every)
    last = max(hi for _, hi in every)
    if goal.number != first or last - first < 4:
        return None
    for clause in clauses:
        spans = sorted(_spans(clause.rooms, goal))
        if len(spans) < 2 or spans[0][0] != first or max(hi for _, hi in spans) != last:
            continue
        # not one run from the first to the last: some numbers between go another way
        covered = spans[0][1]
        for lo, hi in spans[1:]:
            if lo > covered + 2:
                return last - first + 2  # the first follows the last as the next does
            covered = max(covered, hi)
    return None


def _round_ring(goal: RoomId, seen: _Seen) -> RoomId:
    """``goal`` with the number it has round the floor's ring (its own, or one ring on:
    1.11 as 1.65 after 1.63) nearest the numbers seen, when the signs show a ring."""
    if seen.ring is None or goal.number is None or not len(seen.keys):
        return goal
    on = goal.number + seen.ring
    if np.abs(seen.keys - on).min() < np.abs(seen.keys - goal.key).min():
        return replace(goal, number=on)
    return goal


#: Cells between the places :func:`_runs_on` puts along another block's line (the belief
#: lowered round each spreads over a view radius, so a place every few cells is a line).
_RUN_STEP = 3.0
#: A block's line is taken along a row (a column) when it moves across it at most this
#: share of its length (odd and even numbers face each other across a corridor).
_AXIS_SLANT = 0.35


def _runs_on(others: Sequence[tuple[Cell, RoomId]], goal: RoomId, shape: tuple[int, int]
             ) -> list[Cell]:
    """Where the rooms of other lettered blocks seen (``others``) say more of those
    blocks' rooms are, though unseen: a block (1B-101 ... 1B-112 of ``1C-106``'s
    building) numbers its rooms along its wing's corridor, so the numbers of its hundred
    above the highest seen lie on beyond it, the way its numbers increase, out to where
    the wing ends (not known: the grid's edge), and the numbers below the lowest seen
    beyond that (as many as there are below it: 1B-102 is next to its block's start). A
    block's numbering is evidence about that block only, and its line says the goal is
    not there either, as its rooms do.

    Each block with two numbers seen gives places every :data:`_RUN_STEP` cells along
    the line from its lowest to its highest number (along a row or a column, the
    corridor's middle, when it is nearly so), as far as its numbers take at the cells a
    number it was seen to take. Only lettered blocks: hundreds run into one another
    round corners (6xx, then 7xx, the rules reader fits the goal's hundred by them), and
    a dotted floor is another floor."""
    groups: dict[tuple[str, int], list[tuple[Cell, float]]] = {}
    for cell, room in others:
        assert room.number is not None
        if not room.block or not goal.block or room.block == goal.block:
            continue
        groups.setdefault((room.block, room.number // 100), []).append(
            (cell, room.key))
    rows, cols = shape
    out: list[Cell] = []
    for (_, hundred), members in groups.items():
        lo = min(members, key=lambda m: m[1])
        hi = max(members, key=lambda m: m[1])
        span = hi[1] - lo[1]
        if span <= 0:
            continue
        dr, dc = hi[0][0] - lo[0][0], hi[0][1] - lo[0][1]
        length = float(np.hypot(dr, dc))
        if length < 1.0:
            continue
        pitch = min(4.0, max(0.5, length / span))  # cells a number
        ur, uc = dr / length, dc / length
        across_r = across_c = None
        if abs(dr) <= _AXIS_SLANT * abs(dc):  # along a row: the corridor's middle
            ur, uc = 0.0, float(np.sign(dc))
            across_r = _middle([m[0][0] for m in members])
        elif abs(dc) <= _AXIS_SLANT * abs(dr):
            ur, uc = float(np.sign(dr)), 0.0
            across_c = _middle([m[0][1] for m in members])
        base = hundred * 100
        # the numbers above the highest seen (to its hundred's end) and below the lowest
        for (r0, c0), sign, numbers in ((hi[0], 1.0, base + 99 - hi[1]),
                                        (lo[0], -1.0, lo[1] - (base + 1))):
            reach = numbers * pitch
            t = _RUN_STEP
            while t <= reach:
                r = across_r if across_r is not None else r0 + sign * ur * t
                c = across_c if across_c is not None else c0 + sign * uc * t
                if not (0 <= r < rows and 0 <= c < cols):
                    break
                out.append((round(r), round(c)))
                t += _RUN_STEP
    return out


def _middle(values: Sequence[int]) -> float:
    """The middle of ``values``' range (of doors on both walls: the corridor's middle)."""
    return (min(values) + max(values)) / 2.0


def _mixes_blocks(clause: SignClause, goal: RoomId) -> bool:
    """Whether ``clause`` also names rooms of another numbering block than ``goal``'s
    (:func:`other_place`)."""
    for spec in clause.rooms:
        if spec.prefix:
            continue
        if spec.block:
            if spec.block != goal.block:
                return True
            continue
        if any(other_place(end, goal) for end in (spec.low, spec.high)):
            return True
    return False


#: Cells a room number when the pattern does not say: doors about three cells apart,
#: odd and even numbers on facing walls.
_PITCH = 1.5


def _nearest_room(seen: _Seen, goal: RoomId, fit: NumberingFit | None
                  ) -> tuple[Cell, float] | None:
    """The label cell of the seen room whose number is nearest the goal's, and how far
    from it the goal probably is: the numbers between them times the cells a number
    (from the pattern's slope when there is one)."""
    if goal.number is None or not len(seen.keys):
        return None
    k = int(np.abs(seen.keys - goal.key).argmin())
    pitch = _PITCH
    if fit is not None:
        slope = float(np.hypot(*fit.gradient))  # numbers a cell
        if slope > 0:
            pitch = min(4.0, max(0.5, 1.0 / slope))
    cell = (int(seen.cells[k][0]), int(seen.cells[k][1]))
    return cell, float(abs(seen.keys[k] - goal.key)) * pitch


class RulesReasoner:
    """Deterministic reasoning from signs, numbering and the explored area."""

    name = "rules"
    answers_are_readings = True  # see signnav.reasoning.base.answers_are_readings

    def __init__(self) -> None:
        self.usage = Usage()
        self._key: tuple[int, int, str] | None = None
        self._seen: _Seen | None = None

    # -- the three questions ---------------------------------------------------------------
    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        self.usage.calls += 1
        g = parse_room(goal)
        seen = self._seen_for(snapshot, g)
        pr, pc = snapshot.position

        if seen.goal_cells:
            cell = min(seen.goal_cells, key=lambda c: abs(c[0] - pr) + abs(c[1] - pc))
            return RegionPrediction(
                region=region_of(cell[0] - pr, cell[1] - pc),
                reasoning=f"room {goal} is in view at {list(cell)}",
                pattern="", target=cell, evidence="sign")

        # round a ring the goal's number is the one nearest the numbers seen
        along = _round_ring(g, seen)
        fit = fit_numbering(seen.cells, seen.keys, seen.odd, (pr, pc), along,
                            snapshot.occupancy) if g.number is not None else None
        pattern = fit.describe() if fit is not None else ""
        pattern_target = fit.target if fit is not None else None
        near_room = _nearest_room(seen, along, fit)
        # Which side the goal is on, and where: the nearest sign that names it (until
        # the agent is well past it), refined by the numbering when the two agree; else
        # the numbering; else the largest unexplored region.
        # (An unsure sign, "ahead" on a sign that does not say which way it faces, is
        # evidence with its doubt for the belief, not an answer.)
        live = [sg for sg in seen.signs
                if sg.sure and _beyond(sg.cell, sg.direction, (pr, pc)) <= _STALE]
        # A sign a later live one on its way supersedes only says where the way started:
        # the one further along the way is the more specific answer.
        live = [sg for sg, done in zip(live, superseded(live, margin=0, between=False),
                                       strict=True) if not done] or live
        if live:
            nearest = min(live, key=lambda s: abs(s.cell[0] - pr) + abs(s.cell[1] - pc))
            cell, direction = nearest.cell, nearest.direction
            why = f"the sign at {list(cell)} ({_quote(nearest.rooms)}) sends room {goal} " \
                  f"{_words(direction)}"
            estimate = self._ray_end(snapshot, (pr, pc), direction)
            if fit is not None:
                t = _clip(fit.target, snapshot.shape)
                if _beyond(cell, direction, t) > 0:
                    why += f"; the numbering puts it near {list(t)}"
                    estimate = t
            return RegionPrediction(region=direction, reasoning=why, pattern=pattern,
                                    target=estimate, evidence="sign", signs=seen.signs,
                                    pattern_target=pattern_target, nearest_room=near_room,
                                    elsewhere=seen.other_block)
        if fit is not None:
            dr, dc = fit.step
            if max(abs(dr), abs(dc)) < 1.0:
                dr, dc = fit.target[0] - pr, fit.target[1] - pc
            region = region_of(dr, dc)
            estimate = _clip(fit.target, snapshot.shape)
            return RegionPrediction(
                region=region,
                reasoning=f"from {fit.n} room numbers seen nearby, {pattern}; room {goal} "
                          f"should be near {list(estimate)}, {_words(region)}",
                pattern=pattern, target=estimate, evidence="pattern", signs=seen.signs,
                pattern_target=pattern_target, nearest_room=near_room,
                                    elsewhere=seen.other_block)
        region, why = self._explore_region(snapshot)
        return RegionPrediction(region=region, reasoning=why, pattern="", evidence="none",
                                signs=seen.signs, pattern_target=pattern_target,
                                nearest_room=near_room, elsewhere=seen.other_block)

    def choose_action(
        self,
        snapshot: Snapshot,
        goal: str,
        history: Sequence[HistoryItem],
        *,
        style: ActionStyle | None = None,
        view: int | None = None,
    ) -> ActionChoice:
        """The first step toward the predicted region (toward the goal once it is seen).

        ``style`` and ``view`` select a model backend's prompt; rules has none.
        """
        pred = self.predict_region(snapshot, goal)
        occ = snapshot.occupancy
        pos = snapshot.position
        rows, cols = snapshot.shape
        path: list[Cell] | None = None
        goal_cells = snapshot.goal_cells(goal)
        if goal_cells:
            # Unknown cells count as open on the way to a seen goal, as in the policies.
            open_ = occ != Seen.OCCUPIED
            path = nearest_path(open_, pos, reach_mask(open_, goal_cells))
            if path is not None and len(path) >= 2:
                return ActionChoice(action_between(path[0], path[1]), pred.reasoning)
        targets = frontier_cells(occ)
        rr, cc = np.ogrid[:rows, :cols]
        half = {"up": rr < pos[0], "down": rr > pos[0],
                "left": cc < pos[1], "right": cc > pos[1]}[pred.region]
        in_region = targets & half
        if in_region.any():
            path = nearest_path(occ == Seen.FREE, pos, in_region)
        if path is None and targets.any():
            path = nearest_path(occ == Seen.FREE, pos, targets)
        if path is not None and len(path) >= 2:
            return ActionChoice(action_between(path[0], path[1]),
                                f"{pred.reasoning}; heading {_words(pred.region)}")
        # No frontier to head for: step the region's way if it is open, else any open way.
        order = [ACTIONS[pred.region], *Action]
        for action in order:
            d = ACTION_DELTAS[action]
            nr, nc = pos[0] + d[0], pos[1] + d[1]
            if 0 <= nr < rows and 0 <= nc < cols and occ[nr, nc] != Seen.OCCUPIED:
                return ActionChoice(action, f"{pred.reasoning}; stepping {action.name.lower()}")
        return ActionChoice(ACTIONS[pred.region], pred.reasoning)

    def extract_goal(self, command: str) -> str:
        return extract_goal(command)

    # -- helpers ---------------------------------------------------------------------------
    def _seen_for(self, snapshot: Snapshot, goal: RoomId) -> _Seen:
        # Labels only grow during an episode, so (dict identity, size, goal) names the set
        # (and, for text read with doubt, how many readings there are).
        key = (id(snapshot.labels), len(snapshot.labels) + sum(
            len(r) for r in snapshot.readings.values()), goal.text)
        if key != self._key or self._seen is None:
            self._seen = _index(snapshot, goal)
            self._key = key
        return self._seen

    def _ray_end(self, snapshot: Snapshot, start: Cell, direction: Region) -> Cell:
        """The last cell before a known wall going ``direction`` from ``start`` (unknown
        cells count as open), or the map edge."""
        dr, dc = STEPS[direction]
        r, c = start
        rows, cols = snapshot.shape
        # the cells on the way, up to the map's edge, in one read
        room = {"up": r, "down": rows - 1 - r, "left": c, "right": cols - 1 - c}[direction]
        k = np.arange(1, max(room, 0) + 1)
        walls = np.flatnonzero(snapshot.occupancy[r + dr * k, c + dc * k] == Seen.OCCUPIED)
        steps = int(walls[0]) if len(walls) else len(k)
        return (r + dr * steps, c + dc * steps)

    def _explore_region(self, snapshot: Snapshot) -> tuple[Region, str]:
        """The cone (left/right/up/down, split along the diagonals) holding the most
        unknown cells, among the cones with a frontier cell."""
        occ = snapshot.occupancy
        rows, cols = occ.shape
        # What is known is small next to a campus: the cones' unknown cells are their
        # areas less the known cells in them, and the frontier is found among the known.
        known_r, known_c = np.nonzero(occ != Seen.UNKNOWN)
        scores = _cone_unknown(snapshot.shape, snapshot.position, known_r, known_c)
        free = occ[known_r, known_c] == Seen.FREE
        fr, fc = known_r[free], known_c[free]
        near = np.zeros(len(fr), dtype=bool)
        for sr, sc in STEPS.values():
            nr, nc = fr + sr, fc + sc
            ok = np.flatnonzero((nr >= 0) & (nr < rows) & (nc >= 0) & (nc < cols))
            near[ok] |= occ[nr[ok], nc[ok]] == Seen.UNKNOWN
        pr, pc = snapshot.position
        dr, dc = fr[near] - pr, fc[near] - pc
        candidates = [reg for reg in scores if in_cone(reg, dr, dc).any()]
        if not candidates:
            return "up", "no signs or room numbers name the goal and no frontier is left"
        best = max(candidates, key=lambda reg: scores[reg])
        return best, (f"no sign or numbering says where the room is; {_words(best)} has the "
                      f"largest unexplored region with a frontier ({scores[best]:.0f} cells)")

def _cone_unknown(shape: tuple[int, int], position: Cell, known_r: NDArray[np.intp],
                  known_c: NDArray[np.intp]) -> dict[Region, float]:
    """The unknown cells in each of the four cones around ``position`` (split along the
    diagonals; ties on a diagonal go to left/right; the agent's own row counts to no
    cone's left side, as it always has), given the known cells: each cone's area less
    the known cells in it (whole numbers, so exactly what a sum over the cells gives)."""
    rows, cols = shape
    pr, pc = position
    adr = np.abs(np.arange(rows) - pr)
    adc = np.abs(np.arange(cols) - pc)
    area = {"left": int(np.maximum(0, pc - adr[adr >= 1] + 1).sum()),
            "right": int(np.maximum(0, cols - pc - np.maximum(adr, 1)).sum()),
            "up": int(np.maximum(0, pr - adc).sum()),
            "down": int(np.maximum(0, rows - pr - adc - 1).sum())}
    dr, dc = known_r - pr, known_c - pc
    kdr, kdc = np.abs(dr), np.abs(dc)
    inside = {"left": (kdr >= 1) & (dc <= -kdr), "right": dc >= np.maximum(kdr, 1),
              "up": dr <= -kdc - 1, "down": dr >= kdc + 1}
    regions: tuple[Region, ...] = ("left", "right", "up", "down")
    return {reg: float(area[reg] - int(np.count_nonzero(inside[reg]))) for reg in regions}


_STALE = 40  # cells past a sign (in its direction) after which it is stale


def _beyond(sign: Cell, direction: Region, cell: tuple[float, float]) -> float:
    """How far ``cell`` lies past ``sign`` in ``direction`` (negative: before it)."""
    dr, dc = STEPS[direction]
    return (cell[0] - sign[0]) * dr + (cell[1] - sign[1]) * dc


def _clip(point: tuple[float, float], shape: tuple[int, int]) -> Cell:
    return (int(min(max(round(point[0]), 0), shape[0] - 1)),
            int(min(max(round(point[1]), 0), shape[1] - 1)))


def _words(region: Region) -> str:
    return {"left": "to the left", "right": "to the right", "up": "upward",
            "down": "downward"}[region]


def _quote(text: str, limit: int = 80) -> str:
    t = " ".join(text.split())
    return repr(t if len(t) <= limit else t[: limit - 3] + "...")


@REASONERS.register("rules", summary="the embedded reader: signs, room numbering and the "
                                      "explored area; offline, deterministic (the default)")
def _make_rules(**config: object) -> RulesReasoner:
    if config:
        raise ConfigError(f"the rules backend takes no options (got {', '.join(sorted(config))})")
    return RulesReasoner()
