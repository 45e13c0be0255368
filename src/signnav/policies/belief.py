"""Where the goal can be: a belief over unknown cells built from any reasoner's evidence,
and the frontiers worth heading for.

The goal's label has not been seen, so it is on an unknown cell. The belief multiplies
soft factors, each from one piece of evidence a reasoner gave:

* a **half-plane**: a sign that names the goal says the way to it starts in one direction
  from the sign, so cells on the wrong side keep only a small likelihood (a truthful sign
  is almost never wrong). A compound clause ("right northward") is two half-planes: the
  first leg and the heading beyond.
* a **cone**: a model's answer "left" is the left quarter of the plane (split along the
  diagonals) from the agent's cell at the time of the question; cells outside keep a
  likelihood that is higher the less the model is trusted (:func:`model_outside`).
* a **way**: a sign's way starts along the sign's line and more often goes on than
  turns, so cells near the line through the sign in its direction (its row for "left" or
  "right", its column for "up" or "down") gain belief over a floor (a corridor's worth
  across: half the view radius).
* a **bump**: where the numbering pattern (or a model's target estimate) puts the goal;
  a broad Gaussian over a floor, since a pattern is a hint, never a wall; and one round
  the seen room whose number is nearest the goal's, as wide as the goal is probably far
  from it (rooms with near numbers are near each other).
* **elsewhere**: rooms numbered in another block than the goal (a 7xx room when the goal
  is 800C: buildings number wings and floors by blocks) lower the belief around them, each
  cell by the nearest such room (they are one piece of evidence, not many).

Half-planes, ways and bumps are separable by rows and columns, so the belief is cheap. The
frontier worth heading for is the one with the shortest expected remaining search: the
travel to it, then, unless the goal is in sight of it, the expected distance on to the
goal and the sweep of the belief still to do once there (:func:`rank_frontiers`). The
belief is summed in blocks about a third of the view
radius wide, so ranking costs a single whole-grid pass (counting unknown cells a block)
plus work on the small block grid.
"""

from __future__ import annotations

import weakref
from collections.abc import Collection, Sequence
from dataclasses import dataclass
from typing import Literal, cast

import numpy as np
from numpy.typing import NDArray

from signnav.agent.memory import AgentMemory, SeenAs
from signnav.options import check_fields, option
from signnav.planning.bfs import lengths_to
from signnav.planning.frontier import frontier_cells
from signnav.reasoning.base import Region, RegionPrediction
from signnav.vocabulary import STEPS, Direction, Seen
from signnav.world.cells import Cell, in_cone

#: The most blocks :func:`rank_frontiers` weighs the belief in (256 x 256): a building
#: larger than that (1000 x 1000 cells with a view of 31) is ranked on coarser blocks, so
#: a rank costs the same on a campus; the best frontiers are re-ranked by path length
#: anyway. Every shipped building is far below it (the largest has 34,387 cells).
RANK_BLOCKS = 256 * 256

__all__ = [
    "DEFAULT",
    "EMPTY",
    "BeliefParams",
    "Bump",
    "Candidate",
    "Cone",
    "Evidence",
    "HalfPlane",
    "Mixture",
    "Way",
    "best_frontier",
    "goal_belief",
    "model_evidence",
    "model_outside",
    "rank_frontiers",
    "reading_evidence",
    "search_left",
    "turns_to",
    "view_radius",
]

_TUNE = "chosen on the tune side (docs/methods.md, signnav's method)"


@dataclass(frozen=True, slots=True, kw_only=True)
class BeliefParams:
    """Every number the goal belief, the frontier ranking and signnav's trust in a model
    use, in one place. Each field says what it does, then where its value was chosen
    (docs/methods.md gives the runs and their commands; a value marked "set by hand" was
    never tuned). Every field is an option of ``signnav`` (``signnav:way_floor=0.3``), so
    an ablation is an option string."""

    sign_outside: float = option(0.02, gt=0, le=1, doc=(
        "likelihood of a cell on the wrong side of a sign that names the goal (a truthful "
        "sign is almost never wrong); set by hand, never zero"))
    then_outside: float = option(0.15, gt=0, le=1, doc=(
        "the same for a compound clause's second heading ('right northward': the corridor "
        "may bend); set by hand"))
    superseded_outside: float = option(0.1, gt=0, le=1, doc=(
        "the same for a sign a later one on its way supersedes; " + _TUNE +
        ", 'A later sign on the way supersedes the first'"))
    superseded_regain: float = option(0.45, gt=0, doc=(
        "over what fraction of the grid's rows + columns a superseded sign's wrong side "
        "regains belief aside; " + _TUNE + ", 'a superseded sign's wrong side regains'"))
    way_floor: float = option(0.5, ge=0, doc=(
        "a sign's way: cells far aside from its line keep this against 1 + this on it; "
        + _TUNE + " before look 9 at test"))
    way_spread: float = option(0.5, gt=0, doc=(
        "a sign's way: its width across the line, a fraction of the view radius (a "
        "corridor and its doors); " + _TUNE + " before look 9 at test"))
    pattern_floor: float = option(0.35, ge=0, doc=(
        "floor of the numbering pattern's bump (a hint, never a wall); set by hand"))
    pattern_spread: float = option(0.08, gt=0, doc=(
        "width of the pattern's bump (and a model's target's), a fraction of the grid's "
        "rows + columns; set by hand"))
    pattern_min_sigma: float = option(3.0, gt=0, doc=(
        "the pattern's bump is at least this many cells wide; set by hand"))
    nearest_floor: float = option(0.6, ge=0, doc=(
        "floor of the bump round the seen room numbered nearest the goal; " + _TUNE +
        ", not-kept table (0.9 / 1.5 tried)"))
    nearest_sigma: float = option(3.0, gt=0, doc=(
        "that bump is this many cells wider than the goal is probably far from the room; "
        "set by hand"))
    other_block: float = option(0.8, ge=0, le=1, doc=(
        "how much a room of another numbering block lowers the belief next to it (fading "
        "over a view radius); set by hand (look 10 at test made the rooms of one block "
        "one piece of evidence)"))
    other_block_mixed: float = option(0.6, ge=0, le=1, doc=(
        "the same while the signs naming the goal also send other blocks its way; "
        + _TUNE + ", 'What a sign says about blocks' (0.8 / 0.4 also tried)"))
    min_radius: int = option(2, ge=1, doc=(
        "the view radius (half the window) is at least this many cells; set by hand"))
    blocks_per_radius: int = option(3, ge=1, doc=(
        "the belief is summed in blocks of a view radius / this, to rank frontiers in "
        "one pass (a view radius is about 3 blocks wide); set by hand (windows of 4 / 5 / "
        "6 blocks tried and not kept, docs/methods.md)"))
    candidates: int = option(32, ge=1, doc=(
        "frontier cells re-ranked by their path length; set by hand"))
    beyond_weight: float = option(0.5, ge=0, doc=(
        "steps of travel a step of expected distance from a frontier to the goal costs; "
        "set by hand with the first version (docs/methods.md item 2)"))
    search_weight: float = option(0.5, ge=0, doc=(
        "rank=search: the search still to do once at the belief is this times the "
        "belief's effective area (the exponential of its entropy, in cells) over the "
        "view's width: 0.5, the expected time to find a thing placed at random in an area "
        "swept once (half the sweep); not tuned (0.25 / 1 / 2 measured, docs/methods.md)"))
    search_reach: float = option(1.5, gt=0, doc=(
        "the path search to the candidates goes this many times the farthest one's "
        "Manhattan distance (plus 2); set by hand"))
    unreached_cost: float = option(3.0, gt=0, doc=(
        "a candidate that search does not reach counts as this many times that distance "
        "away (a last resort); set by hand"))
    trust_fused: float = option(0.3, gt=0, le=1, doc=(
        "prior trust in a model's region answers, fused with the reader (a model reads "
        "the same signs, so it is discounted); set by hand (docs/methods.md item 1)"))
    trust_alone: float = option(1 / 3, gt=0, le=1, doc=(
        "the same with rules=false (barely better than chance); chosen on the seven and "
        "tune with simulated answers, 0.4 tried (docs/methods.md, 'Answers of known "
        "quality')"))
    trust_weight: float = option(2.0, gt=0, doc=(
        "the prior trust counts as this many answers when agreements update it; set by "
        "hand"))

    def __post_init__(self) -> None:
        check_fields(self)


#: The values above.
DEFAULT = BeliefParams()


def view_radius(view: int, params: BeliefParams = DEFAULT) -> int:
    """The view radius of a ``view`` x ``view`` window (half of it), at least
    ``params.min_radius``: how far a belief reaches round what was seen."""
    return max(params.min_radius, view // 2)


@dataclass(frozen=True, slots=True)
class HalfPlane:
    """Cells beyond ``cell`` in ``direction`` keep their belief; the others are scaled by
    ``outside``."""

    cell: Cell
    direction: Region
    outside: float
    #: When set, cells on the wrong side regain belief with their distance across the
    #: sign's direction, over this fraction of the grid's rows + columns: a way that
    #: starts there can come back round a block, the more easily the farther aside.
    regain: float | None = None


@dataclass(frozen=True, slots=True)
class Way:
    """The line through ``cell`` in ``direction``: a sign's way starts along it, and
    cells near it (across the line, over ``way_spread`` of the view radius) gain belief
    over ``way_floor`` (:class:`BeliefParams`)."""

    cell: Cell
    direction: Region


@dataclass(frozen=True, slots=True)
class Cone:
    """A model's region answer asked at ``cell``: cells in the ``direction`` cone (the
    four answers split the plane along the diagonals, the way a 4-way answer does)
    keep their belief; the others are scaled by ``outside``."""

    cell: Cell
    direction: Region
    outside: float


@dataclass(frozen=True, slots=True)
class Mixture:
    """A sign that is not sure which way it sends the goal: each reading (a direction,
    a compound clause's second heading, its probability) is the half-plane and way a
    sure sign would be, and the belief is spread over them; the probability left over
    (the clause may say nothing) leaves the belief as it was."""

    cell: Cell
    readings: tuple[tuple[Region, Region | None, float], ...]


@dataclass(frozen=True, slots=True)
class Bump:
    """A broad Gaussian around ``centre`` (row, col) over a floor."""

    centre: tuple[float, float]
    floor: float = DEFAULT.pattern_floor
    #: Spread (cells); ``None``: broad, ``pattern_spread`` of the grid's rows + columns.
    sigma: float | None = None


@dataclass(frozen=True, slots=True)
class Evidence:
    """The factors of a belief."""

    planes: tuple[HalfPlane, ...] = ()
    bumps: tuple[Bump, ...] = ()
    elsewhere: tuple[Cell, ...] = ()
    cones: tuple[Cone, ...] = ()
    #: How much each room of ``elsewhere`` lowers the belief right next to it.
    elsewhere_weight: float = DEFAULT.other_block
    ways: tuple[Way, ...] = ()
    mixtures: tuple[Mixture, ...] = ()

    def __add__(self, other: Evidence) -> Evidence:
        weight = self.elsewhere_weight if self.elsewhere else other.elsewhere_weight
        return Evidence(self.planes + other.planes, self.bumps + other.bumps,
                        self.elsewhere + other.elsewhere, self.cones + other.cones, weight,
                        self.ways + other.ways, self.mixtures + other.mixtures)


EMPTY = Evidence()


def model_outside(trust: float, params: BeliefParams = DEFAULT) -> float:
    """The wrong-side likelihood of a region answer from a backend right with probability
    ``trust``: a wrong answer is one of the three other regions, so the likelihood ratio
    of "not in the region" to "in it" is ``(1 - trust) / (3 trust)``. An answer at chance
    (``trust`` 0.25) changes nothing."""
    t = min(max(trust, 1e-6), 1.0)
    return float(min(1.0, max(params.sign_outside, (1.0 - t) / (3.0 * t))))


def reading_evidence(answer: RegionPrediction, params: BeliefParams = DEFAULT) -> Evidence:
    """The evidence of a reading of signs and numbering (the rules backend's answer).
    Each sign's way (:class:`Way`) goes along its line. A sign the reader marked
    superseded (a later one on its way names the goal too) keeps a soft half-plane
    (``superseded_outside``) and loses its compound heading and its way: the later sign
    says where the way goes on."""
    planes: list[HalfPlane] = []
    ways: list[Way] = []
    signs = [s for s in answer.signs if s.sure]
    # an unsure sign spreads the belief over its readings
    mixtures = tuple(Mixture(s.cell, tuple((cast("Region", w.heading), w.then, w.weight)
                                           for w in s.readings))
                     for s in answer.signs if not s.sure)
    for sign in signs:
        done = sign.superseded
        planes.append(HalfPlane(sign.cell, sign.direction,
                                params.superseded_outside if done else params.sign_outside,
                                params.superseded_regain if done else None))
        if done:
            continue
        ways.append(Way(sign.cell, sign.direction))
        if sign.then is not None and sign.then != sign.direction:
            planes.append(HalfPlane(sign.cell, sign.then, params.then_outside))
    bumps: tuple[Bump, ...] = \
        (Bump(answer.pattern_target, params.pattern_floor),) \
        if answer.pattern_target is not None else ()
    if answer.nearest_room is not None:
        (nr, nc), far = answer.nearest_room
        bumps += (Bump((float(nr), float(nc)), params.nearest_floor, params.nearest_sigma + far),)
    # Signs say more than numbering blocks: while a sign names the goal's block alone,
    # rooms of other blocks do not count (a corridor of 6xx rooms may be the way to
    # 720, and the sign knows); a sign that sends several blocks the same way does not
    # tell them apart, and then the blocks seen do.
    if not signs:
        weight = params.other_block
    elif any(s.other_blocks for s in signs):
        weight = params.other_block_mixed
    else:
        weight = 0.0
    return Evidence(tuple(planes), bumps, tuple(answer.elsewhere), elsewhere_weight=weight,
                    ways=tuple(ways), mixtures=mixtures)


def model_evidence(answer: RegionPrediction, position: Cell, trust: float,
                   params: BeliefParams = DEFAULT) -> Evidence:
    """The evidence of a model's answer asked at ``position``: its region as a soft cone
    from that cell (the four answers split the plane along the diagonals, and
    :func:`model_outside` is the likelihood ratio of exactly that split; on the seven
    buildings with simulated answers a cone and a half-plane score within noise of
    each other), its target (when it gives one) as a bump, and any sign readings or
    pattern it reports, as for a reading."""
    if answer.confidence is not None:  # a backend's own confidence never raises trust
        trust = min(trust, answer.confidence)
    own = reading_evidence(answer, params)
    outside = model_outside(trust, params)
    bumps = own.bumps
    if answer.target is not None and answer.pattern_target is None:
        bumps += (Bump((float(answer.target[0]), float(answer.target[1])), params.pattern_floor),)
    return Evidence(own.planes, bumps, own.elsewhere, (Cone(position, answer.region, outside),),
                    own.elsewhere_weight, own.ways, own.mixtures)


def _plane(values: NDArray[np.float64], at: float, direction: Region,
           outside: float) -> NDArray[np.float64]:
    """A half-plane's likelihood along its axis: 1 beyond ``at`` in ``direction``."""
    beyond = values < at if direction in ("up", "left") else values > at
    return np.where(beyond, 1.0, outside)


def _way(values: NDArray[np.float64], at: float, radius: float,
         params: BeliefParams) -> NDArray[np.float64]:
    """A way's likelihood across its line: ``way_floor`` far aside, 1 + that on it."""
    s2 = 2.0 * max(1.0, params.way_spread * radius) ** 2
    return params.way_floor + np.exp(-((values - at) ** 2) / s2)


def _factors(
    rr: NDArray[np.float64], cc: NDArray[np.float64], evidence: Evidence, radius: float,
    params: BeliefParams,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Row and column likelihoods of the half-planes and the ways."""
    row_f = np.ones(len(rr))
    col_f = np.ones(len(cc))
    for w in evidence.ways:
        if w.direction in ("up", "down"):
            col_f = col_f * _way(cc, w.cell[1], radius, params)
        else:
            row_f = row_f * _way(rr, w.cell[0], radius, params)
    for p in evidence.planes:
        if p.outside >= 1.0 or p.regain is not None:
            continue
        if p.direction in ("up", "down"):
            row_f = row_f * _plane(rr, p.cell[0], p.direction, p.outside)
        else:
            col_f = col_f * _plane(cc, p.cell[1], p.direction, p.outside)
    return row_f, col_f


def _mixture(rr: NDArray[np.float64], cc: NDArray[np.float64], mix: Mixture,
             radius: float, params: BeliefParams) -> NDArray[np.float64]:
    """The 2-D factor of an unsure sign: each reading's half-plane, way and second
    heading as a sure sign's (:func:`reading_evidence`), weighted by its probability,
    plus the probability left over, which changes nothing."""
    out = np.full((len(rr), len(cc)), max(0.0, 1.0 - sum(w for *_, w in mix.readings)))
    for direction, then, weight in mix.readings:
        row_f, col_f = np.ones(len(rr)), np.ones(len(cc))
        for d, outside in ((direction, params.sign_outside), (then, params.then_outside)):
            if d is None or (d is then and then == direction):
                continue
            if d in ("up", "down"):
                row_f = row_f * _plane(rr, mix.cell[0], d, outside)
            else:
                col_f = col_f * _plane(cc, mix.cell[1], d, outside)
        if direction in ("up", "down"):
            col_f = col_f * _way(cc, mix.cell[1], radius, params)
        else:
            row_f = row_f * _way(rr, mix.cell[0], radius, params)
        # the way is 1 + way_floor on its line: scaled to a sure sign's average
        out += weight * row_f[:, None] * col_f[None, :] / (1.0 + params.way_floor)
    return out


def _factor_grids(rr: NDArray[np.float64], cc: NDArray[np.float64], shape: tuple[int, int],
                  evidence: Evidence, radius: float, params: BeliefParams
                  ) -> list[NDArray[np.float64]]:
    """The grids :func:`_combine` multiplies the unknown cells by, in that order (the
    separable half-planes and ways first, as one grid)."""
    row_f, col_f = _factors(rr, cc, evidence, radius, params)
    grids = [row_f[:, None] * col_f[None, :]]
    for p in evidence.planes:  # the half-planes that regain belief aside: not separable
        if p.regain is None or p.outside >= 1.0:
            continue
        length = max(1.0, p.regain * (shape[0] + shape[1]))
        vertical = p.direction in ("up", "down")
        # ``along``: the sign's direction's axis; ``aside``: the other one.
        (along, at), (aside, off) = ((rr, p.cell[0]), (cc, p.cell[1])) if vertical else \
            ((cc, p.cell[1]), (rr, p.cell[0]))
        wrong = along >= at if p.direction in ("up", "left") else along <= at
        out = p.outside + (1.0 - p.outside) * (1.0 - np.exp(-np.abs(aside - off) / length))
        factor = np.where(wrong[:, None], out[None, :], 1.0)
        grids.append(factor if vertical else factor.T)
    for mix in evidence.mixtures:
        grids.append(_mixture(rr, cc, mix, radius, params))
    for cone in evidence.cones:
        if cone.outside >= 1.0:
            continue
        dr = rr[:, None] - cone.cell[0]
        dc = cc[None, :] - cone.cell[1]
        grids.append(np.where(in_cone(cone.direction, dr, dc), 1.0, cone.outside))
    if evidence.bumps:
        broad = max(params.pattern_min_sigma, params.pattern_spread * (shape[0] + shape[1]))
        for b in evidence.bumps:
            sigma = broad if b.sigma is None else b.sigma
            g_r = np.exp(-((rr - b.centre[0]) ** 2) / (2 * sigma**2))
            g_c = np.exp(-((cc - b.centre[1]) ** 2) / (2 * sigma**2))
            grids.append(b.floor + g_r[:, None] * g_c[None, :])
    return grids


def _combine(unknown: NDArray[np.float64], rr: NDArray[np.float64], cc: NDArray[np.float64],
             shape: tuple[int, int], evidence: Evidence, radius: float,
             params: BeliefParams) -> NDArray[np.float64]:
    return _chain(unknown, _factor_grids(rr, cc, shape, evidence, radius, params))


def _chain(unknown: NDArray[np.float64], grids: Sequence[NDArray[np.float64]]
           ) -> NDArray[np.float64]:
    """``unknown`` times each of ``grids`` in turn (the same arrays as one product each,
    or the same flat entries of each: a product of doubles is the same, entry by entry)."""
    belief = unknown
    for grid in grids:
        belief = belief * grid
    return belief


def _elsewhere(
    belief: NDArray[np.float64],
    rr: NDArray[np.float64],
    cc: NDArray[np.float64],
    cells: Sequence[Cell],
    radius: float,
    weight: float,
) -> NDArray[np.float64]:
    """``belief`` lowered around ``cells`` (rooms of another numbering block), each cell
    by the room nearest it: the rooms of one block say one thing (this part of the
    building is that block's), so they are not multiplied as independent evidence (ten
    rooms along a corridor then pushed the belief beside them below even a sign's wrong
    side, and far out to both sides of the corridor). ``rr`` and ``cc`` (the rows' and
    columns' coordinates) increase.

    The factor is ``1 - weight * m``, ``m`` the largest ``near_r[n, r] * near_c[n, c]``
    over the rooms ``n`` (Gaussians of the distance, over the view radius). Rooms along a
    corridor share a row or a column: the rooms of one column have one ``near_c``, and a
    product by a factor >= 0 keeps order (rounding too), so ``max(a_n * b) = max(a_n) *
    b`` exactly; so it is one product a column of rooms, or a row (each room goes with
    the one of the two it shares with more rooms: the largest over every room is the
    largest over the groups, however they are made). Each product is worked out only
    where it can exceed :data:`_NEGLIGIBLE`, below which it leaves the factor at exactly
    1.0: so the factor is the one the products over every cell give, bit for bit."""
    factor = _elsewhere_factor(belief.shape, rr, cc, cells, radius, weight)
    if factor is None:
        return belief
    result: NDArray[np.float64] = belief * factor
    return result


def _elsewhere_factor(shape: tuple[int, int], rr: NDArray[np.float64],
                      cc: NDArray[np.float64], cells: Sequence[Cell], radius: float,
                      weight: float) -> NDArray[np.float64] | None:
    """The grid :func:`_elsewhere` multiplies the belief by (``None``: no rooms)."""
    if not len(cells):
        return None
    pts = np.asarray(cells, dtype=np.float64).reshape(-1, 2)
    s2 = 2.0 * radius**2
    _, row_of, row_n = np.unique(pts[:, 0], return_inverse=True, return_counts=True)
    _, col_of, col_n = np.unique(pts[:, 1], return_inverse=True, return_counts=True)
    by_col = col_n[col_of.ravel()] >= row_n[row_of.ravel()]
    peak = np.zeros(shape)
    _nearest_rooms(peak, rr, cc, pts[by_col, 0], pts[by_col, 1], s2)
    _nearest_rooms(peak.T, cc, rr, pts[~by_col, 1], pts[~by_col, 0], s2)
    factor: NDArray[np.float64] = 1.0 - weight * peak
    return factor


#: A product of two nearness factors this small lowers no cell: ``1 - w * x`` is exactly
#: 1.0 for every weight ``w <= 1`` (x is far below half the spacing of doubles below 1).
_NEGLIGIBLE = 2.0**-64


def _nearest_rooms(peak: NDArray[np.float64], along: NDArray[np.float64],
                   across: NDArray[np.float64], at: NDArray[np.float64],
                   key: NDArray[np.float64], s2: float) -> None:
    """``peak[i, j]`` raised to the largest ``exp(-(along[i] - at[n])^2 / s2) *
    exp(-(across[j] - key[n])^2 / s2)`` over rooms ``n`` grouped by ``key`` (in place),
    wherever that can exceed :data:`_NEGLIGIBLE`."""
    if not len(at):
        return
    keys, group = np.unique(key, return_inverse=True)
    group = group.ravel()
    lines = np.exp(-((across[None, :] - keys[:, None]) ** 2) / s2)  # (groups, across)
    # A room's factor along: below 2^-64 farther than ``reach`` (with a margin), so it is
    # worked out on the window of ``along`` within reach, and 0 (as good) beyond.
    reach = float(np.sqrt(s2 * 64.0 * np.log(2.0))) * 1.01 + 1.0
    lo = np.searchsorted(along, at - reach, side="left")
    hi = np.searchsorted(along, at + reach, side="right")
    width = int((hi - lo).max()) if len(lo) else 0
    most = np.zeros((len(keys), len(along)))
    if width:
        idx = lo[:, None] + np.arange(width)[None, :]
        inside = idx < hi[:, None]
        idx = np.minimum(idx, len(along) - 1)
        near = np.exp(-((along[idx] - at[:, None]) ** 2) / s2)
        np.maximum.at(most, (np.broadcast_to(group[:, None], idx.shape)[inside], idx[inside]),
                      near[inside])
    top_most, top_line = most.max(axis=1), lines.max(axis=1)
    for g in np.flatnonzero(top_most * top_line > _NEGLIGIBLE):
        a = np.flatnonzero(most[g] * top_line[g] > _NEGLIGIBLE)
        b = np.flatnonzero(lines[g] * top_most[g] > _NEGLIGIBLE)
        if not len(a) or not len(b):
            continue
        box = (slice(int(a[0]), int(a[-1]) + 1), slice(int(b[0]), int(b[-1]) + 1))
        np.maximum(peak[box], np.multiply.outer(most[g, box[0]], lines[g, box[1]]),
                   out=peak[box])


def goal_belief(occupancy: NDArray[np.int8], evidence: Evidence = EMPTY,
                radius: float = 15.0, params: BeliefParams = DEFAULT) -> NDArray[np.float64]:
    """Unnormalised belief that the goal's label is on each cell (0 on known cells).

    ``radius``: the view radius: how far the lowering around rooms of another block
    reaches, and (times ``params.way_spread``) how wide a sign's way is.
    """
    rows, cols = occupancy.shape
    rr = np.arange(rows, dtype=np.float64)
    cc = np.arange(cols, dtype=np.float64)
    unknown = (occupancy == Seen.UNKNOWN).astype(np.float64)
    belief = _combine(unknown, rr, cc, occupancy.shape, evidence, radius, params)
    return _elsewhere(belief, rr, cc, evidence.elsewhere, radius, evidence.elsewhere_weight)


@dataclass(frozen=True, slots=True)
class Candidate:
    """A frontier cell worth heading for: the belief in sight of it, the expected
    distance (rows + columns) from it to the goal under the belief, and the share of
    the belief in sight of it."""

    cell: Cell
    mass: float
    beyond: float
    share: float = 0.0


Rule = Literal["path", "ratio", "search"]


@dataclass(slots=True)
class _Coarse:
    """A coarse belief kept for one memory, and what it was worked out from."""

    key: tuple[object, ...]  # the evidence, the blocks and the numbers
    unknown: NDArray[np.int64]  # the unknown cells counted a block, then
    grids: list[NDArray[np.float64]]  # the factors, in order (the lowering last)
    belief: NDArray[np.float64]


#: The coarse belief last worked out for each memory (dropped with the memory).
_COARSE: weakref.WeakKeyDictionary[AgentMemory, _Coarse] = weakref.WeakKeyDictionary()


def _coarse_belief(memory: AgentMemory, block: int, rr: NDArray[np.float64],
                   cc: NDArray[np.float64], evidence: Evidence, radius: int,
                   params: BeliefParams) -> NDArray[np.float64]:
    """The belief summed a block, as :func:`_combine` and :func:`_elsewhere` give it.
    While the evidence is the one it was last worked out for, only the blocks whose
    unknown cells changed since (the views' blocks) are worked out again, with the same
    factors in the same order, so the same doubles."""
    unknown = memory.unknown_blocks(block)
    key = (evidence, block, radius, params, memory.shape)
    kept = _COARSE.get(memory)
    if kept is not None and kept.key == key:
        changed = np.flatnonzero(unknown.ravel() != kept.unknown.ravel())
        if len(changed):
            kept.belief.ravel()[changed] = _chain(unknown.ravel()[changed].astype(np.float64),
                                                  [g.ravel()[changed] for g in kept.grids])
            kept.unknown = unknown.copy()
        return kept.belief
    grids = _factor_grids(rr, cc, memory.shape, evidence, float(radius), params)
    lowering = _elsewhere_factor((len(rr), len(cc)), rr, cc, evidence.elsewhere,
                                 float(radius), evidence.elsewhere_weight)
    if lowering is not None:
        grids.append(lowering)
    grids = [np.ascontiguousarray(g) for g in grids]
    belief = _chain(unknown.astype(np.float64), grids)
    _COARSE[memory] = _Coarse(key, unknown.copy(), grids, belief)
    return belief


def search_left(coarse: NDArray[np.float64], counts: NDArray[np.float64] | NDArray[np.int64],
                total: float, view: int, params: BeliefParams = DEFAULT) -> float:
    """The steps a search still takes once the agent is at the belief: the belief's
    effective area in cells (the exponential of its entropy over cells, each block's
    belief ``coarse`` spread evenly over its ``counts`` unknown cells; ``total`` is the
    belief's sum) swept by a view ``view`` cells wide, times ``params.search_weight``
    (half the sweep: a thing placed at random is found half-way on average). Flat
    over ``A`` unknown cells it is ``A / (2 view)``; gathered on a few cells, near 0."""
    held = (coarse > 0) & (counts > 0)
    p = coarse[held] / total
    entropy = float(-(p * np.log(p / counts[held])).sum())
    return params.search_weight * float(np.exp(entropy)) / max(view, 1)


def turns_to(facing: Direction | None, dr: NDArray[np.int64], dc: NDArray[np.int64]
             ) -> NDArray[np.int64]:
    """The fewest turns an agent facing ``facing`` makes to travel ``(dr, dc)`` cells
    (each entry, on an open floor: each leg of a Manhattan path is one heading): one
    between the two legs of a Manhattan path, and one more when neither leg is ahead."""
    legs = (dr != 0).astype(np.int64) + (dc != 0)
    out: NDArray[np.int64] = np.maximum(legs - 1, 0)
    if facing is None:
        return out
    sr, sc = STEPS[facing]
    ahead = (dr * sr > 0) | (dc * sc > 0)
    out = out + ((legs > 0) & ~ahead)
    return out


def rank_frontiers(
    occupancy: NDArray[np.int8],
    evidence: Evidence,
    position: Cell,
    view: int,
    count: int | None = None,
    exclude: Collection[Cell] = (),
    rule: Rule = "search",
    params: BeliefParams = DEFAULT,
    memory: AgentMemory | None = None,
    facing: Direction | None = None,
    turning: bool = False,
) -> list[Candidate]:
    """The ``count`` best frontier cells, best first; empty when no frontier sees any
    belief. ``rule`` ``search``: the shortest expected remaining search, travel plus,
    save the share of the belief in sight of the frontier (found there, the goal is
    reached), the expected distance (rows + columns) from the frontier to the goal under
    the belief and the search still to do once there (:func:`search_left`):
    ``travel + (1 - share) * beyond``, with ``beyond`` the two together; ``path``: the
    same without the search left (the expected remaining path); ``ratio``: the most
    belief in sight per step of travel. Travel is the Manhattan distance here (the policy
    re-ranks the best few by path length). The belief is :func:`goal_belief`'s, with the
    view radius as ``radius``. Cells in ``exclude`` (aims already used up) are left out
    before the best are taken.

    ``memory``: the memory ``occupancy`` is of, when there is one: its frontier cells and
    its unknown cells counted in blocks are kept up to date as it sees, and read here
    instead of a pass over every cell (the same numbers).

    ``turning``: each turn costs a step (a sensor that sees only ahead); the travel then
    counts the fewest turns an agent facing ``facing`` makes on the way
    (:func:`turns_to`)."""
    rows, cols = occupancy.shape
    if memory is not None:
        flat = memory.frontier_cells()
    else:
        flat = np.flatnonzero(frontier_cells(occupancy))
    drop = [position[0] * cols + position[1], *(r * cols + c for r, c in exclude)]
    flat = flat[~np.isin(flat, np.asarray(drop, dtype=flat.dtype))]
    fr, fc = flat // cols, flat % cols
    if not len(fr):
        return []
    count = params.candidates if count is None else count
    radius = view_radius(view, params)
    # Belief a block: unknown cells counted a block, times the factors at the block's
    # centre (a window of radius r is about r / 3 blocks wide), at most RANK_BLOCKS of them.
    block = max(1, radius // params.blocks_per_radius,
                int(np.ceil(np.sqrt(rows * cols / RANK_BLOCKS))))
    br, bc = -(-rows // block), -(-cols // block)
    centre = (block - 1) / 2.0
    rr = np.arange(br, dtype=np.float64) * block + centre
    cc = np.arange(bc, dtype=np.float64) * block + centre
    if memory is not None:
        coarse = _coarse_belief(memory, block, rr, cc, evidence, radius, params)
        counts = memory.unknown_blocks(block)
    else:
        padded = np.zeros((br * block, bc * block), dtype=np.int32)
        padded[:rows, :cols] = occupancy == Seen.UNKNOWN
        unknown = padded.reshape(br, block, bc, block).sum(axis=(1, 3)).astype(np.float64)
        counts = unknown
        coarse = _combine(unknown, rr, cc, occupancy.shape, evidence, float(radius), params)
        coarse = _elsewhere(coarse, rr, cc, evidence.elsewhere, float(radius),
                            evidence.elsewhere_weight)
    k = -(-radius // block)
    fbr, fbc = fr // block, fc // block
    r0, r1 = np.clip(fbr - k, 0, br), np.clip(fbr + k + 1, 0, br)
    c0, c1 = np.clip(fbc - k, 0, bc), np.clip(fbc + k + 1, 0, bc)
    # The integral image (box sums in four lookups), only the rows of it the boxes read:
    # the columns' running sums, then each needed row's running sum along it (the same
    # sums in the same order as the whole image's).
    need = np.unique(np.concatenate([r0, r1]))
    need = need[need > 0]
    ii = np.zeros((len(need) + 1, bc + 1))
    ii[1:, 1:] = coarse.cumsum(0)[need - 1].cumsum(1)
    at = np.zeros(br + 1, dtype=np.intp)
    at[need] = np.arange(1, len(need) + 1)
    r0, r1 = at[r0], at[r1]
    mass = ii[r1, c1] - ii[r0, c1] - ii[r1, c0] + ii[r0, c0]
    manhattan = np.abs(fr - position[0]) + np.abs(fc - position[1])
    if turning:
        manhattan = manhattan + turns_to(facing, fr - position[0], fc - position[1])
    total = float(coarse.sum())
    live = np.flatnonzero(mass > 0)
    if not len(live) or total <= 0:
        return []
    # The expected distance (rows + cols) from each frontier to the goal's cell under
    # the belief, from the belief's row and column marginals.
    fr_l, fc_l = fr[live], fc[live]
    beyond = (np.abs(fr_l[:, None] - rr[None, :]) @ (coarse.sum(axis=1) / total)
              + np.abs(fc_l[:, None] - cc[None, :]) @ (coarse.sum(axis=0) / total))
    share = mass[live] / total
    if rule == "search":
        # Once there, the goal is still to be found: the search left is the same for
        # every frontier, so it is what a share of the belief in sight saves. The sweep
        # is as wide as what is counted in sight (2 r + 1: a 3-cell window's radius is 2).
        beyond = beyond + search_left(coarse, counts, total, 2 * radius + 1, params)
    if rule != "ratio":
        score = -(manhattan[live] + (1.0 - share) * beyond)
    else:
        score = mass[live] / (manhattan[live] + radius)
    n = min(count, len(score))
    part = np.argpartition(-score, n - 1)[:n] if len(score) > n else np.arange(len(score))
    top = part[np.argsort(-score[part], kind="stable")]
    return [Candidate((int(fr_l[i]), int(fc_l[i])), float(mass[live][i]), float(beyond[i]),
                      float(share[i])) for i in top]


def best_frontier(occupancy: NDArray[np.int8], evidence: Evidence, position: Cell, view: int,
                  *, exclude: Collection[Cell] = (), params: BeliefParams = DEFAULT,
                  rule: Rule = "search", memory: AgentMemory | None = None,
                  facing: Direction | None = None, turning: bool = False) -> Cell | None:
    """The frontier worth heading for: the best ones by ``rule`` (:func:`rank_frontiers`),
    re-ranked with the length of the path to them through known free space (walls make
    Manhattan distance optimistic in a building): ``search`` and ``path``, that length
    plus the candidate's ``beyond`` (the expected distance on from it to the goal, and
    for ``search`` the search left once there), save the share of the belief in sight;
    ``ratio``, their belief in sight per step of that length plus ``beyond_weight`` of
    the expected distance on. ``None`` when no frontier sees any belief.

    ``memory``: the memory ``occupancy`` is of, if any (see :func:`rank_frontiers`). The
    path search stops at the first wave after which no candidate it has not reached can
    score better than the best it has (each one's Manhattan distance, and the wave, bound
    its path length from below), so it costs what lies round the agent out to the best
    candidate, not out to the farthest."""
    cands = rank_frontiers(occupancy, evidence, position, view or 3, exclude=exclude,
                           rule=rule, params=params, memory=memory, facing=facing,
                           turning=turning)
    choice = cands[0].cell if cands else None
    if len(cands) > 1:
        radius = view_radius(view, params)
        dr = np.array([c.cell[0] - position[0] for c in cands], dtype=np.int64)
        dc = np.array([c.cell[1] - position[1] for c in cands], dtype=np.int64)
        manhattan = np.abs(dr) + np.abs(dc)
        # the fewest turns to each (a path is at least that many steps longer), 0 when
        # turns cost nothing
        turns = turns_to(facing, dr, dc) if turning else np.zeros(len(cands), dtype=np.int64)
        far = int(manhattan.max())
        reach = int(params.search_reach * far) + 2
        mass = np.array([c.mass for c in cands])
        beyond = np.array([c.beyond for c in cands])
        share = np.array([c.share for c in cands])

        def scores(d: NDArray[np.float64]) -> NDArray[np.float64]:
            """Each candidate's score at path lengths ``d`` (and its turns): ``search``
            and ``path``, travel and then the expected way on, saved where the goal is
            in sight; ``ratio``, belief per step."""
            d = d + turns
            if rule != "ratio":
                out: NDArray[np.float64] = -(d + (1.0 - share) * beyond)
            else:
                out = mass / (d + radius + params.beyond_weight * beyond)
            return out

        order = np.arange(len(cands))

        def enough(wave: int, lengths: NDArray[np.int64]) -> bool:
            """Whether no candidate not reached yet can beat the best one reached: a path
            is at least the Manhattan distance long, and longer than ``wave``, and both
            rules' scores fall as the path grows."""
            reached = lengths >= 0
            if not reached.any():
                return False
            now = np.where(reached, scores(lengths.astype(np.float64)), -np.inf)
            w = int(np.argmax(now))  # the first of the best, as the loop below takes
            bound = scores(np.maximum(manhattan, wave + 1).astype(np.float64))
            beats = ~reached & ((bound > now[w]) | ((bound == now[w]) & (order < w)))
            return not bool(beats.any())

        # Path lengths through known free space, searched only until no candidate left
        # can beat the best one reached (the choice is the one a search out to ``reach``
        # gives).
        found = lengths_to(SeenAs(occupancy, Seen.FREE), position, [c.cell for c in cands],
                           reach, enough=enough)
        # A frontier cell the bounded search through known free space does not reach
        # (often one seen through a gap in a scanned wall) is a last resort: heading for
        # one no path reaches fails and spends it.
        reached = found >= 0
        d = np.where(reached, found, params.unreached_cost * far).astype(np.float64)
        score = scores(d)
        if reached.any():
            score[~reached] = -np.inf
        choice = cands[int(np.argmax(score))].cell  # the first of the best
    return choice
