"""The numbering pattern of the rooms seen so far.

Room ids are parsed by :mod:`signnav.text.rooms`. The pattern is a robust
local linear fit of the id's number against the label's (row, col), with a separate
offset for odd and even numbers when the two sit on opposite sides of a corridor.
Extrapolating the fit to the goal's number estimates where the goal is.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from signnav.text.rooms import RoomId
from signnav.vocabulary import Seen

__all__ = ["NumberingFit", "fit_numbering"]


@dataclass(frozen=True, slots=True)
class NumberingFit:
    """A local numbering model and where it puts the goal.

    Attributes:
        target: Estimated (row, col) of the goal (floats, unclipped).
        step: Displacement agent -> goal along the numbering trend (rows, cols).
        gradient: d(number)/d(row), d(number)/d(col).
        parity_axis: 0 or 1 when odd and even numbers sit on opposite sides along that
            axis, else ``None``; ``odd_side`` is the mean coordinate of odd ids on it.
        r2: Fraction of the numbers' variance the fit explains.
        n: How many labels the fit used.
    """

    target: tuple[float, float]
    step: tuple[float, float]
    gradient: tuple[float, float]
    parity_axis: int | None
    odd_side: float
    even_side: float
    r2: float
    n: int

    def describe(self) -> str:
        """The pattern in words, e.g. "numbers increase to the right; odd numbers up"."""
        gr, gc = self.gradient
        parts = []
        if abs(gc) >= abs(gr):
            parts.append("numbers increase to the " + ("right" if gc > 0 else "left"))
            if abs(gr) > 0.3 * abs(gc):
                parts.append("and " + ("downward" if gr > 0 else "upward"))
        else:
            parts.append("numbers increase " + ("downward" if gr > 0 else "upward"))
            if abs(gc) > 0.3 * abs(gr):
                parts.append("and to the " + ("right" if gc > 0 else "left"))
        text = " ".join(parts)
        if self.parity_axis is not None:
            if self.parity_axis == 0:
                odd = "up" if self.odd_side < self.even_side else "down"
                even = "down" if odd == "up" else "up"
            else:
                odd = "left" if self.odd_side < self.even_side else "right"
                even = "right" if odd == "left" else "left"
            text += f"; odd numbers on the {odd} side, even on the {even} side"
        return text


_LOCAL = 12  # labels the local fit uses


def fit_numbering(
    cells: NDArray[np.float64],
    keys: NDArray[np.float64],
    odd: NDArray[np.bool_],
    agent: tuple[int, int],
    goal: RoomId,
    occupancy: NDArray[np.int8] | None = None,
) -> NumberingFit | None:
    """Fit the numbering of the labels nearest ``agent`` and extrapolate to ``goal``.

    First along a wall line: labels sharing a row (or a column, within one cell) form a
    series, as doors along a corridor do (two labels with known free cells between them
    face each other across a corridor and are not one series); the series whose numbers
    are closest to the goal's (and of the goal's parity, when a series holds one parity)
    is extrapolated.
    With no such series the numbers are fitted as a plane over (row, col).

    Args:
        cells: (m, 2) label cells.
        keys: (m,) :attr:`RoomId.key` of each label.
        odd: (m,) whether each label's number is odd.
        agent: The agent's cell.
        goal: The goal id (must have a number).
        occupancy: The seen occupancy (-1/0/1), to tell walls from corridors.

    Returns ``None`` when the labels show no usable trend.
    """
    if goal.number is None or len(keys) < 2:
        return None
    a = np.asarray(agent, dtype=np.float64)
    if len(keys) > _LOCAL:
        d = np.abs(cells - a).sum(axis=1)
        idx = np.argpartition(d, _LOCAL - 1)[:_LOCAL]
        cells, keys, odd = cells[idx], keys[idx], odd[idx]
    line = _fit_lines(cells, keys, odd, a, goal, occupancy)
    if line is not None:
        return line
    fit = _fit(cells, keys, odd, a, goal)
    if fit is None:
        return None
    # One trimming pass: drop labels far off the trend (e.g. a 617 among 600A-600C).
    resid, model = fit
    scale = max(2.0, 3.0 * float(np.median(np.abs(resid))))
    keep = np.abs(resid) <= scale
    if keep.sum() >= 3 and not keep.all():
        refit = _fit(cells[keep], keys[keep], odd[keep], a, goal)
        if refit is not None:
            model = refit[1]
    return model


# The line fits below run on at most _LOCAL labels: plain Python floats are several times
# faster than numpy calls on arrays that small.


def _groups(coord: list[float]) -> list[list[int]]:
    """Indices of labels whose ``coord`` values chain within one cell of each other."""
    order = sorted(range(len(coord)), key=coord.__getitem__)
    out: list[list[int]] = []
    run = [order[0]] if order else []
    for prev, cur in itertools.pairwise(order):
        if coord[cur] - coord[prev] > 1.0:
            if len(run) >= 2:
                out.append(run)
            run = []
        run.append(cur)
    if len(run) >= 2:
        out.append(run)
    return out


def _wall_runs(
    idx: list[int],
    cells: list[tuple[float, float]],
    along: int,
    perp: int,
    occupancy: NDArray[np.int8],
) -> list[list[int]]:
    """Split a line of labels where known free cells lie between neighbours."""
    order = sorted(idx, key=lambda i: cells[i][along])
    runs: list[list[int]] = [[order[0]]]
    for prev, cur in itertools.pairwise(order):
        lo, hi = int(cells[prev][along]) + 1, int(cells[cur][along])
        if hi > lo:
            fixed = int(cells[prev][perp])
            between = occupancy[fixed, lo:hi] if perp == 0 else occupancy[lo:hi, fixed]
            if (between == Seen.FREE).any():
                runs.append([])
        runs[-1].append(cur)
    return [r for r in runs if len(r) >= 2]


def _fit_lines(
    cells_a: NDArray[np.float64],
    keys_a: NDArray[np.float64],
    odd_a: NDArray[np.bool_],
    agent: NDArray[np.float64],
    goal: RoomId,
    occupancy: NDArray[np.int8] | None,
) -> NumberingFit | None:
    cells = [(float(r), float(c)) for r, c in cells_a]
    keys = [float(k) for k in keys_a]
    odd = [bool(o) for o in odd_a]
    agent_rc = (float(agent[0]), float(agent[1]))
    best: tuple[float, NumberingFit] | None = None
    g = goal.key
    for perp in (0, 1):  # perp 0: labels share a row, the series runs along columns
        along = 1 - perp
        groups = _groups([c[perp] for c in cells])
        if occupancy is not None:
            groups = [run for idx in groups
                      for run in _wall_runs(idx, cells, along, perp, occupancy)]
        for idx in groups:
            t = [cells[i][along] for i in idx]
            k = [keys[i] for i in idx]
            n = len(idx)
            if max(t) - min(t) < 1.0 or max(k) == min(k):
                continue
            tm, km = sum(t) / n, sum(k) / n
            stt = sum((x - tm) ** 2 for x in t)
            stk = sum((x - tm) * (y - km) for x, y in zip(t, k, strict=True))
            skk = sum((y - km) ** 2 for y in k)
            slope = stk / stt
            icpt = km - slope * tm
            sse = sum((y - km - slope * (x - tm)) ** 2 for x, y in zip(t, k, strict=True))
            r2 = 1.0 - sse / skk if skk > 0 else 0.0
            if abs(slope) < 1e-9 or r2 < 0.5:
                continue
            gap = max(0.0, min(k) - g, g - max(k))
            parities = {odd[i] for i in idx}
            one_parity = len(parities) == 1
            if one_parity and odd[idx[0]] != goal.odd and not goal.suffix:
                gap += 1.5  # the other side of the corridor
            if occupancy is None and not one_parity and n == 2:
                # An odd and an even label in line are usually two doors facing each
                # other across a corridor, not a series along a wall.
                gap += 50.0
            line_at = sum(cells[i][perp] for i in idx) / n
            cost = gap + 0.01 * abs(line_at - agent_rc[perp])
            if best is not None and cost >= best[0]:
                continue
            t_goal = (g - icpt) / slope
            step = [0.0, 0.0]
            step[along] = t_goal - agent_rc[along]
            target = [0.0, 0.0]
            target[along] = t_goal
            target[perp] = line_at
            grad = [0.0, 0.0]
            grad[along] = slope
            best = (cost, NumberingFit(
                target=(target[0], target[1]), step=(step[0], step[1]),
                gradient=(grad[0], grad[1]), parity_axis=None, odd_side=0.0,
                even_side=0.0, r2=r2, n=n))
    return None if best is None else best[1]


def _fit(
    cells: NDArray[np.float64],
    keys: NDArray[np.float64],
    odd: NDArray[np.bool_],
    agent: NDArray[np.float64],
    goal: RoomId,
) -> tuple[NDArray[np.float64], NumberingFit] | None:
    m = len(keys)
    # Two labels off one wall line are usually doors facing across a corridor: no trend.
    if m < 3 or np.ptp(keys) == 0:
        return None
    mean = cells.mean(axis=0)
    x = cells - mean
    use_parity = int(odd.sum()) >= 1 and int((~odd).sum()) >= 1 and m >= 4
    parity_axis: int | None = None
    sides = (0.0, 0.0)
    if use_parity:
        # An axis on which odd and even labels separate cleanly is the corridor's width:
        # parity, not the trend, explains it.
        for ax in (0, 1):
            o, e = cells[odd, ax], cells[~odd, ax]
            if o.max() < e.min() or e.max() < o.min():
                spread = max(np.ptp(o), np.ptp(e))
                if abs(o.mean() - e.mean()) > spread:
                    parity_axis = ax
                    sides = (float(o.mean()), float(e.mean()))
    columns = [np.ones(m)]
    axes: list[int] = []
    for ax in (0, 1):
        if ax != parity_axis and np.ptp(cells[:, ax]) >= 1.0:
            columns.append(x[:, ax])
            axes.append(ax)
    if not axes:
        return None
    if use_parity:
        columns.append(odd.astype(np.float64))
    design = np.stack(columns, axis=1)
    coef, *_ = np.linalg.lstsq(design, keys, rcond=None)
    resid = keys - design @ coef
    grad = np.zeros(2)
    for i, ax in enumerate(axes):
        grad[ax] = coef[1 + i]
    norm2 = float(grad @ grad)
    var = float(((keys - keys.mean()) ** 2).sum())
    r2 = 1.0 - float((resid**2).sum()) / var if var > 0 else 0.0
    if norm2 < 1e-9 or r2 < 0.3:
        return None
    parity_coef = float(coef[-1]) if use_parity else 0.0
    at_agent = float(coef[0] + grad @ (agent - mean) + (parity_coef if goal.odd else 0.0))
    step = (goal.key - at_agent) * grad / norm2
    target = agent + step
    if parity_axis is not None:
        target[parity_axis] = sides[0] if goal.odd else sides[1]
    return resid, NumberingFit(
        target=(float(target[0]), float(target[1])),
        step=(float(step[0]), float(step[1])),
        gradient=(float(grad[0]), float(grad[1])),
        parity_axis=parity_axis,
        odd_side=sides[0],
        even_side=sides[1],
        r2=r2,
        n=m,
    )
