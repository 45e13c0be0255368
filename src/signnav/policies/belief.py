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
frontiers worth heading for are the ones with the most belief within sight of them per
step it costs to get there. The belief is summed in blocks about a third of the view
radius wide, so ranking costs a single whole-grid pass (counting unknown cells a block)
plus work on the small block grid.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass
from typing import Literal, cast

import numpy as np
from numpy.typing import NDArray

from signnav.planning.frontier import frontier_cells
from signnav.reasoning.base import Region, RegionPrediction, SignReading
from signnav.world.cells import Cell

__all__ = [
    "EMPTY",
    "NEAREST_FLOOR",
    "OTHER_BLOCK",
    "PATTERN_FLOOR",
    "SIGN_OUTSIDE",
    "SUPERSEDED_OUTSIDE",
    "SUPERSEDED_REGAIN",
    "THEN_OUTSIDE",
    "WAY_FLOOR",
    "WAY_SPREAD",
    "Bump",
    "Candidate",
    "Cone",
    "Evidence",
    "HalfPlane",
    "Mixture",
    "Way",
    "goal_belief",
    "model_evidence",
    "model_outside",
    "rank_frontiers",
    "reading_evidence",
    "superseded",
]

#: Likelihood of a cell on the wrong side of a sign that names the goal.
SIGN_OUTSIDE = 0.02
#: Likelihood of a cell on the wrong side of a compound clause's second heading ("right
#: northward": north of the sign): the corridor may bend, so it is softer.
THEN_OUTSIDE = 0.15
#: The same for a sign that a later sign on its way supersedes (:func:`superseded`):
#: the way started there, but where it goes the later sign says.
SUPERSEDED_OUTSIDE = 0.1
#: Over what fraction of the grid's rows + columns a superseded sign's wrong side
#: regains belief with the distance across the sign's direction (:class:`HalfPlane`).
SUPERSEDED_REGAIN = 0.45
#: Floor of a sign's way (:class:`Way`): cells far aside from the sign's line keep this
#: much against 1 + this on the line. The way may turn at the next junction.
WAY_FLOOR = 0.5
#: Spread of a sign's way across its line, as a fraction of the view radius: about a
#: corridor and the doors on both sides of it.
WAY_SPREAD = 0.5
#: Floor of the numbering bump: the pattern is a hint, never a wall.
PATTERN_FLOOR = 0.35
#: Floor of the bump around the seen room whose number is nearest the goal's (as wide
#: as the goal is probably far from it): a weaker hint than the pattern.
NEAREST_FLOOR = 0.6
#: How much a room of another numbering block lowers the belief right next to it (the
#: effect fades over about the view radius).
OTHER_BLOCK = 0.8
#: The same while the signs that name the goal also send other blocks its way: they do
#: not tell the blocks apart, the rooms seen do, but the way may pass other blocks.
OTHER_BLOCK_MIXED = 0.6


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
    cells near it (across the line, over :data:`WAY_SPREAD` of the view radius) gain
    belief over :data:`WAY_FLOOR`."""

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
    floor: float = PATTERN_FLOOR
    #: Spread (cells); ``None``: broad, 8% of the grid's rows + columns.
    sigma: float | None = None


@dataclass(frozen=True, slots=True)
class Evidence:
    """The factors of a belief."""

    planes: tuple[HalfPlane, ...] = ()
    bumps: tuple[Bump, ...] = ()
    elsewhere: tuple[Cell, ...] = ()
    cones: tuple[Cone, ...] = ()
    #: How much each room of ``elsewhere`` lowers the belief right next to it.
    elsewhere_weight: float = 0.8
    ways: tuple[Way, ...] = ()
    mixtures: tuple[Mixture, ...] = ()

    def __add__(self, other: Evidence) -> Evidence:
        weight = self.elsewhere_weight if self.elsewhere else other.elsewhere_weight
        return Evidence(self.planes + other.planes, self.bumps + other.bumps,
                        self.elsewhere + other.elsewhere, self.cones + other.cones, weight,
                        self.ways + other.ways, self.mixtures + other.mixtures)


EMPTY = Evidence()


def model_outside(trust: float) -> float:
    """The wrong-side likelihood of a region answer from a backend right with probability
    ``trust``: a wrong answer is one of the three other regions, so the likelihood ratio
    of "not in the region" to "in it" is ``(1 - trust) / (3 trust)``. An answer at chance
    (``trust`` 0.25) changes nothing."""
    t = min(max(trust, 1e-6), 1.0)
    return float(min(1.0, max(SIGN_OUTSIDE, (1.0 - t) / (3.0 * t))))


_OPPOSITE: dict[Region, Region] = {"up": "down", "down": "up", "left": "right", "right": "left"}


def _beyond(a: SignReading, b: SignReading) -> bool:
    """Whether sign ``b`` lies on the way ``a`` sends the goal: beyond ``a`` in its
    direction (by more than a cell)."""
    (ar, ac), (br, bc) = a.cell, b.cell
    return {"up": br < ar - 1, "down": br > ar + 1,
            "left": bc < ac - 1, "right": bc > ac + 1}[a.direction]


def superseded(signs: Sequence[SignReading]) -> list[bool]:
    """Which signs a later sign on the same way supersedes.

    A sign says where the way to the goal *starts*, not which side of the sign the goal
    is on: a hall's only exit may point up to a goal below it, round a block. A sign
    that also names the goal and lies beyond sign ``a`` in ``a``'s direction is the
    next sign on that way and says where it goes from there, so ``a``'s side of the
    plane is only a soft hint (:data:`SUPERSEDED_OUTSIDE`). A sign that sends the goal
    straight back toward ``a`` leaves ``a`` standing: the goal is between the two."""
    return [any(b is not a and _beyond(a, b) and b.direction != _OPPOSITE[a.direction]
                for b in signs) for a in signs]


def reading_evidence(answer: RegionPrediction) -> Evidence:
    """The evidence of a reading of signs and numbering (the rules backend's answer).
    Each sign's way (:class:`Way`) goes along its line. A sign that a later one on its
    way supersedes (:func:`superseded`) keeps a soft half-plane and loses its compound
    heading and its way: the later sign says where the way goes on."""
    planes: list[HalfPlane] = []
    ways: list[Way] = []
    signs = [s for s in answer.signs if s.sure]
    # an unsure sign spreads the belief over its readings
    mixtures = tuple(Mixture(s.cell, tuple((cast("Region", w.heading), w.then, w.weight)
                                           for w in s.readings))
                     for s in answer.signs if not s.sure)
    for sign, done in zip(signs, superseded(signs), strict=True):
        planes.append(HalfPlane(sign.cell, sign.direction,
                                SUPERSEDED_OUTSIDE if done else SIGN_OUTSIDE,
                                SUPERSEDED_REGAIN if done else None))
        if done:
            continue
        ways.append(Way(sign.cell, sign.direction))
        if sign.then is not None and sign.then != sign.direction:
            planes.append(HalfPlane(sign.cell, sign.then, THEN_OUTSIDE))
    bumps: tuple[Bump, ...] = \
        (Bump(answer.pattern_target),) if answer.pattern_target is not None else ()
    if answer.nearest_room is not None:
        (nr, nc), far = answer.nearest_room
        bumps += (Bump((float(nr), float(nc)), NEAREST_FLOOR, 3.0 + far),)
    # Signs say more than numbering blocks: while a sign names the goal's block alone,
    # rooms of other blocks do not count (a corridor of 6xx rooms may be the way to
    # 720, and the sign knows); a sign that sends several blocks the same way does not
    # tell them apart, and then the blocks seen do.
    if not signs:
        weight = OTHER_BLOCK
    elif any(s.other_blocks for s in signs):
        weight = OTHER_BLOCK_MIXED
    else:
        weight = 0.0
    return Evidence(tuple(planes), bumps, tuple(answer.elsewhere), elsewhere_weight=weight,
                    ways=tuple(ways), mixtures=mixtures)


def model_evidence(answer: RegionPrediction, position: Cell, trust: float) -> Evidence:
    """The evidence of a model's answer asked at ``position``: its region as a soft cone
    from that cell (the four answers split the plane along the diagonals, and
    :func:`model_outside` is the likelihood ratio of exactly that split; on the seven
    buildings with simulated answers a cone and a half-plane score within noise of
    each other), its target (when it gives one) as a bump, and any sign readings or
    pattern it reports, as for a reading."""
    if answer.confidence is not None:  # a backend's own confidence never raises trust
        trust = min(trust, answer.confidence)
    own = reading_evidence(answer)
    outside = model_outside(trust)
    bumps = own.bumps
    if answer.target is not None and answer.pattern_target is None:
        bumps += (Bump((float(answer.target[0]), float(answer.target[1]))),)
    return Evidence(own.planes, bumps, own.elsewhere, (Cone(position, answer.region, outside),),
                    own.elsewhere_weight, own.ways, own.mixtures)


def _plane(values: NDArray[np.float64], at: float, direction: Region,
           outside: float) -> NDArray[np.float64]:
    """A half-plane's likelihood along its axis: 1 beyond ``at`` in ``direction``."""
    beyond = values < at if direction in ("up", "left") else values > at
    return np.where(beyond, 1.0, outside)


def _way(values: NDArray[np.float64], at: float, radius: float) -> NDArray[np.float64]:
    """A way's likelihood across its line: :data:`WAY_FLOOR` far aside, 1 + that on it."""
    s2 = 2.0 * max(1.0, WAY_SPREAD * radius) ** 2
    return WAY_FLOOR + np.exp(-((values - at) ** 2) / s2)


def _factors(
    rr: NDArray[np.float64], cc: NDArray[np.float64], evidence: Evidence, radius: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Row and column likelihoods of the half-planes and the ways."""
    row_f = np.ones(len(rr))
    col_f = np.ones(len(cc))
    for w in evidence.ways:
        if w.direction in ("up", "down"):
            col_f = col_f * _way(cc, w.cell[1], radius)
        else:
            row_f = row_f * _way(rr, w.cell[0], radius)
    for p in evidence.planes:
        if p.outside >= 1.0 or p.regain is not None:
            continue
        if p.direction in ("up", "down"):
            row_f = row_f * _plane(rr, p.cell[0], p.direction, p.outside)
        else:
            col_f = col_f * _plane(cc, p.cell[1], p.direction, p.outside)
    return row_f, col_f


def _mixture(rr: NDArray[np.float64], cc: NDArray[np.float64], mix: Mixture,
             radius: float) -> NDArray[np.float64]:
    """The 2-D factor of an unsure sign: each reading's half-plane, way and second
    heading as a sure sign's (:func:`reading_evidence`), weighted by its probability,
    plus the probability left over, which changes nothing."""
    out = np.full((len(rr), len(cc)), max(0.0, 1.0 - sum(w for *_, w in mix.readings)))
    for direction, then, weight in mix.readings:
        row_f, col_f = np.ones(len(rr)), np.ones(len(cc))
        for d, outside in ((direction, SIGN_OUTSIDE), (then, THEN_OUTSIDE)):
            if d is None or (d is then and then == direction):
                continue
            if d in ("up", "down"):
                row_f = row_f * _plane(rr, mix.cell[0], d, outside)
            else:
                col_f = col_f * _plane(cc, mix.cell[1], d, outside)
        if direction in ("up", "down"):
            col_f = col_f * _way(cc, mix.cell[1], radius)
        else:
            row_f = row_f * _way(rr, mix.cell[0], radius)
        # the way is 1 + WAY_FLOOR on its line: scaled to a sure sign's average
        out += weight * row_f[:, None] * col_f[None, :] / (1.0 + WAY_FLOOR)
    return out


def _combine(unknown: NDArray[np.float64], rr: NDArray[np.float64], cc: NDArray[np.float64],
             shape: tuple[int, int], evidence: Evidence, radius: float) -> NDArray[np.float64]:
    row_f, col_f = _factors(rr, cc, evidence, radius)
    belief: NDArray[np.float64] = unknown * (row_f[:, None] * col_f[None, :])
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
        belief = belief * (factor if vertical else factor.T)
    for mix in evidence.mixtures:
        belief = belief * _mixture(rr, cc, mix, radius)
    for cone in evidence.cones:
        if cone.outside >= 1.0:
            continue
        dr = rr[:, None] - cone.cell[0]
        dc = cc[None, :] - cone.cell[1]
        inside = {"left": (dc < 0) & (-dc >= np.abs(dr)),
                  "right": (dc > 0) & (dc >= np.abs(dr)),
                  "up": (dr < 0) & (-dr > np.abs(dc)),
                  "down": (dr > 0) & (dr > np.abs(dc))}[cone.direction]
        belief = belief * np.where(inside, 1.0, cone.outside)
    if evidence.bumps:
        broad = max(3.0, 0.08 * (shape[0] + shape[1]))
        for b in evidence.bumps:
            sigma = broad if b.sigma is None else b.sigma
            g_r = np.exp(-((rr - b.centre[0]) ** 2) / (2 * sigma**2))
            g_c = np.exp(-((cc - b.centre[1]) ** 2) / (2 * sigma**2))
            belief = belief * (b.floor + g_r[:, None] * g_c[None, :])
    return belief


def _elsewhere(
    belief: NDArray[np.float64],
    rr: NDArray[np.float64],
    cc: NDArray[np.float64],
    cells: Sequence[Cell],
    radius: float,
    weight: float = OTHER_BLOCK,
) -> NDArray[np.float64]:
    """``belief`` lowered around ``cells`` (rooms of another numbering block), each cell
    by the room nearest it: the rooms of one block say one thing (this part of the
    building is that block's), so they are not multiplied as independent evidence (ten
    rooms along a corridor then pushed the belief beside them below even a sign's wrong
    side, and far out to both sides of the corridor)."""
    if not len(cells):
        return belief
    pts = np.asarray(cells, dtype=np.float64)
    s2 = 2.0 * radius**2
    near_r = np.exp(-((rr[None, :] - pts[:, 0:1]) ** 2) / s2)  # (n, rows)
    near_c = np.exp(-((cc[None, :] - pts[:, 1:2]) ** 2) / s2)  # (n, cols)
    factor = 1.0 - weight * np.max(near_r[:, :, None] * near_c[:, None, :], axis=0)
    result: NDArray[np.float64] = belief * factor
    return result


def goal_belief(occupancy: NDArray[np.int8], evidence: Evidence = EMPTY,
                radius: float = 15.0) -> NDArray[np.float64]:
    """Unnormalised belief that the goal's label is on each cell (0 on known cells).

    ``radius``: the view radius: how far the lowering around rooms of another block
    reaches, and (times :data:`WAY_SPREAD`) how wide a sign's way is.
    """
    rows, cols = occupancy.shape
    rr = np.arange(rows, dtype=np.float64)
    cc = np.arange(cols, dtype=np.float64)
    unknown = (occupancy == -1).astype(np.float64)
    belief = _combine(unknown, rr, cc, occupancy.shape, evidence, radius)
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


Rule = Literal["path", "ratio"]


def rank_frontiers(
    occupancy: NDArray[np.int8],
    evidence: Evidence,
    position: Cell,
    view: int,
    count: int = 32,
    exclude: Collection[Cell] = (),
    rule: Rule = "path",
) -> list[Candidate]:
    """The ``count`` best frontier cells, best first; empty when no frontier sees any
    belief. ``rule`` ``path``: the shortest expected remaining path, travel plus the
    expected distance (rows + columns) from the frontier to the goal under the belief,
    save the share of the belief in sight of the frontier (found there, the goal is
    reached): ``travel + (1 - share) * beyond``; ``ratio``: the most belief in sight per
    step of travel. Travel is the Manhattan distance here (the policy re-ranks the best
    few by path length). The belief is :func:`goal_belief`'s, with the view radius as
    ``radius``. Cells in ``exclude`` (aims already used up) are left out before the
    best are taken."""
    frontier = frontier_cells(occupancy)
    frontier[position] = False
    for cell in exclude:
        frontier[cell] = False
    fr, fc = np.nonzero(frontier)
    if not len(fr):
        return []
    radius = max(2, view // 2)
    # Belief a block: unknown cells counted a block, times the factors at the block's
    # centre (a window of radius r is about r / 3 blocks wide).
    block = max(1, radius // 3)
    rows, cols = occupancy.shape
    br, bc = -(-rows // block), -(-cols // block)
    padded = np.zeros((br * block, bc * block), dtype=np.int32)
    padded[:rows, :cols] = occupancy == -1
    unknown = padded.reshape(br, block, bc, block).sum(axis=(1, 3)).astype(np.float64)
    centre = (block - 1) / 2.0
    rr = np.arange(br, dtype=np.float64) * block + centre
    cc = np.arange(bc, dtype=np.float64) * block + centre
    coarse = _combine(unknown, rr, cc, occupancy.shape, evidence, float(radius))
    coarse = _elsewhere(coarse, rr, cc, evidence.elsewhere, float(radius),
                        evidence.elsewhere_weight)
    ii = np.zeros((br + 1, bc + 1))
    ii[1:, 1:] = coarse.cumsum(0).cumsum(1)  # integral image: box sums in four lookups
    k = -(-radius // block)
    fbr, fbc = fr // block, fc // block
    r0, r1 = np.clip(fbr - k, 0, br), np.clip(fbr + k + 1, 0, br)
    c0, c1 = np.clip(fbc - k, 0, bc), np.clip(fbc + k + 1, 0, bc)
    mass = ii[r1, c1] - ii[r0, c1] - ii[r1, c0] + ii[r0, c0]
    manhattan = np.abs(fr - position[0]) + np.abs(fc - position[1])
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
    if rule == "path":
        score = -(manhattan[live] + (1.0 - share) * beyond)
    else:
        score = mass[live] / (manhattan[live] + radius)
    n = min(count, len(score))
    part = np.argpartition(-score, n - 1)[:n] if len(score) > n else np.arange(len(score))
    top = part[np.argsort(-score[part], kind="stable")]
    return [Candidate((int(fr_l[i]), int(fc_l[i])), float(mass[live][i]), float(beyond[i]),
                      float(share[i])) for i in top]

