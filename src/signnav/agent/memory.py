"""What the agent has seen: occupancy, cell kinds and labels, folded in from observations.

A label item may carry a ``confidence`` (0-1, what a camera reader gives; an item without
one is sure). Readings of one cell are fused over frames: readings that agree add up as
independent evidence (noisy-or: ``1 - (1 - a)(1 - b)``), readings that disagree compete,
and the text with the most evidence is the cell's label; its confidence is its evidence
less the strongest rival's. A label that changes counts as new (the reasoner is asked
again).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from signnav.text.rooms import room_matches
from signnav.vocabulary import Direction, Seen
from signnav.world.cells import Cell
from signnav.world.frontier import frontier_window
from signnav.world.grid import Label, reach_groups

__all__ = ["BLOCK", "AgentMemory", "BlockSums", "SeenAs", "Snapshot"]

#: Side of the blocks the memory counts explored and frontier cells in: a 4000 x 4000
#: campus is 63 x 63 of them, so a question about a large region reads thousands of
#: counts, not millions of cells; a view of 31 x 31 cells touches at most four.
BLOCK = 64


def goal_cells(labels: Mapping[Cell, Label], goal: str) -> list[Cell]:
    """Cells of ``labels`` whose room id matches ``goal`` (see :func:`room_matches`)."""
    return [c for c, lab in labels.items() if _names(lab, goal)]


@dataclass(frozen=True, slots=True)
class Snapshot:
    """What the agent knows when it asks a question. Treat the arrays as read-only.

    Attributes:
        occupancy: (rows, cols) ``int8`` of :class:`~signnav.vocabulary.Seen` codes.
        kinds: (rows, cols) ``int8``: ``Seen.UNKNOWN`` where not seen, else a ``CellKind``.
        labels: Seen room ids and signs keyed by cell.
        explored: (rows, cols) ``bool``: cells the agent has seen.
        visited: (rows, cols) ``bool``: cells the agent has stood on.
        position: The agent's cell.
        view: The agent's window size k, when known (0 before the first observation).
        confidence: How sure the agent is of each label that was read with doubt (a
            cell not in it is sure).
        readings: Every text read with doubt on a cell and the evidence for it
            (``(kind, text) -> 0-1``, kind ``room`` or ``sign``), so that a reader may
            weigh what the readings say rather than take the likeliest one.
    """

    occupancy: NDArray[np.int8]
    kinds: NDArray[np.int8]
    labels: Mapping[Cell, Label]
    explored: NDArray[np.bool_]
    visited: NDArray[np.bool_]
    position: Cell
    view: int = 0
    confidence: Mapping[Cell, float] = field(default_factory=dict)
    readings: Mapping[Cell, Mapping[tuple[str, str], float]] = field(default_factory=dict)

    @property
    def shape(self) -> tuple[int, int]:
        return (int(self.occupancy.shape[0]), int(self.occupancy.shape[1]))

    def goal_cells(self, goal: str) -> list[Cell]:
        """Seen cells whose room id matches ``goal``."""
        return goal_cells(self.labels, goal)


class BlockSums:
    """Counts of marked cells in square blocks of a grid, with the sums of their rows and
    columns: what a method asks of a large region (how many cells of it are explored, and
    where their centre is) in a pass over its blocks, not its cells. Cells are added as
    they are marked, never removed (what has been seen stays seen)."""

    def __init__(self, shape: tuple[int, int], block: int) -> None:
        self.shape = shape
        self.block = block
        grid = (-(-shape[0] // block), -(-shape[1] // block))
        self.count = np.zeros(grid, dtype=np.int64)
        self.sum_r = np.zeros(grid, dtype=np.int64)
        self.sum_c = np.zeros(grid, dtype=np.int64)

    def add(self, rows: NDArray[np.intp], cols: NDArray[np.intp]) -> None:
        """Mark the cells ``(rows[i], cols[i])`` (each once: not marked before)."""
        if not len(rows):
            return
        at = (rows // self.block, cols // self.block)
        np.add.at(self.count, at, 1)
        np.add.at(self.sum_r, at, rows)
        np.add.at(self.sum_c, at, cols)


class AgentMemory:
    """Seen grids of one episode, the agent's only picture of the world.

    Besides the seen grids it keeps what the methods ask of them every step, updated
    only where an observation changed something (the view's cells and their
    neighbours), so a step costs what the agent sees, not what the building holds:
    :attr:`explored`, the :attr:`frontier` cells (known free cells next to unknown
    ones), and :attr:`explored_blocks`, the explored cells counted in blocks of
    :data:`BLOCK` cells a side. The arrays are read-only to everyone else: write through
    :meth:`update`, :meth:`mark_occupied` or :meth:`reveal`, which keep them in step.
    """

    def __init__(self, shape: tuple[int, int]) -> None:
        if not (isinstance(shape, tuple | list) and len(shape) == 2 and all(
                isinstance(n, int | np.integer) and not isinstance(n, bool) and n >= 1
                for n in shape)):
            raise TypeError(f"AgentMemory(): shape must be (rows, cols), two whole numbers "
                            f">= 1, got {shape!r}")
        shape = (int(shape[0]), int(shape[1]))
        self.shape = shape
        self._occ = np.full(shape, Seen.UNKNOWN, dtype=np.int8)
        self._kinds = np.full(shape, Seen.UNKNOWN, dtype=np.int8)
        self._visited = np.zeros(shape, dtype=bool)
        self._explored = np.zeros(shape, dtype=bool)
        self._frontier = np.zeros(shape, dtype=bool)
        self.occupancy = _read_only(self._occ)
        self.kinds = _read_only(self._kinds)
        self.visited = _read_only(self._visited)
        self.explored = _read_only(self._explored)
        self.frontier = _read_only(self._frontier)
        self.explored_blocks = BlockSums(shape, BLOCK)
        #: Frontier cells a block (the same blocks): which blocks to look in for them.
        self.frontier_blocks = np.zeros(self.explored_blocks.count.shape, dtype=np.int64)
        #: Number of frontier cells.
        self.frontier_count = 0
        self.labels: dict[Cell, Label] = {}
        self.position: Cell = (0, 0)
        #: Increases each time a label not seen before comes into view.
        self.labels_version = 0
        #: Every cell whose label was set or changed, in order (a label may change as
        #: doubtful readings are fused; its cell is then listed again).
        self.label_log: list[Cell] = []
        #: How many signs and how many room labels have been seen.
        self.signs_seen = 0
        self.rooms_seen = 0
        #: The window size k of the observations folded in.
        self.view = 0
        #: Fused evidence of each text read with doubt: cell -> (kind, text) -> 0-1.
        self.evidence: dict[Cell, dict[tuple[str, str], float]] = {}
        #: The confidence of each label read with doubt.
        self.confidence: dict[Cell, float] = {}
        self._goals: dict[str, tuple[int, list[Cell]]] = {}
        #: Unknown cells counted in square blocks, by block side (kept once asked for).
        self._unknown: dict[int, NDArray[np.int64]] = {}

    def update(self, obs: Mapping[str, object]) -> bool:
        """Fold one observation in; return whether it showed a label not seen before."""
        pos = np.asarray(obs["position"], dtype=np.int64)
        occ = np.asarray(obs["occupancy"], dtype=np.int8)
        kinds = np.asarray(obs["kinds"], dtype=np.int8)
        k = occ.shape[0]
        self.view = k
        h = k // 2
        r0, c0 = int(pos[0]) - h, int(pos[1]) - h
        rows, cols = self.shape
        # Clip the window to the map.
        wr0, wc0 = max(0, -r0), max(0, -c0)
        wr1, wc1 = min(k, rows - r0), min(k, cols - c0)
        seen = occ[wr0:wr1, wc0:wc1] != Seen.UNKNOWN
        dst = (slice(r0 + wr0, r0 + wr1), slice(c0 + wc0, c0 + wc1))
        self._write(dst, seen, occ[wr0:wr1, wc0:wc1], kinds[wr0:wr1, wc0:wc1])
        self.position = (int(pos[0]), int(pos[1]))
        self._visited[self.position] = True
        new = False
        labels = cast("Sequence[Mapping[str, Any]]", obs.get("labels", ()))
        for item in labels:
            cell = (int(item["cell"][0]), int(item["cell"][1]))
            if not (item["room"] or item["sign"]):
                continue  # a label read as no text at all (OCR-like noise can) tells nothing
            conf = item.get("confidence")
            if conf is None or conf >= 1.0:
                if cell not in self.labels:
                    self._set(cell, Label(room=item["room"] or None, sign=item["sign"] or None,
                                          facing=(item.get("facing") or None)
                                          if item["sign"] else None))
                    new = True
                continue
            new |= self._fuse(cell, str(item["room"] or ""), str(item["sign"] or ""),
                              float(conf), item.get("facing") or None)
        if new:
            self.labels_version += 1
        return new

    def mark_occupied(self, cell: Cell) -> None:
        """Learn that an unknown ``cell`` is occupied (a move into it bumped)."""
        r, c = cell
        if self._occ[r, c] != Seen.UNKNOWN:
            return
        dst = (slice(r, r + 1), slice(c, c + 1))
        self._write(dst, np.ones((1, 1), dtype=bool), np.ones((1, 1), dtype=np.int8),
                    np.full((1, 1), Seen.UNKNOWN, dtype=np.int8), keep_kinds=True)

    def reveal(self, seen: NDArray[np.bool_], occupancy: NDArray[np.int8],
               kinds: NDArray[np.int8], labels: Mapping[Cell, Label] = {}) -> None:
        """Know the ``seen`` cells as ``occupancy`` and ``kinds`` say (grids of the map's
        shape), and their ``labels``: what is known before an episode starts (a
        ``--seen`` mask, a test's set-up). It is folded in as one large observation."""
        dst = (slice(0, self.shape[0]), slice(0, self.shape[1]))
        self._write(dst, np.asarray(seen, dtype=bool), np.asarray(occupancy, dtype=np.int8),
                    np.asarray(kinds, dtype=np.int8))
        for cell, label in labels.items():
            if seen[cell] and cell not in self.labels:
                self._set(cell, label)

    def _write(self, dst: tuple[slice, slice], seen: NDArray[np.bool_],
               occ: NDArray[np.int8], kinds: NDArray[np.int8], keep_kinds: bool = False
               ) -> None:
        """Write the ``seen`` cells of a window at ``dst`` and bring the derived grids up
        to date there (and one cell round it, for the frontier)."""
        rs, cs = dst
        new = seen & ~self._explored[dst]
        self._occ[dst][seen] = occ[seen]
        if not keep_kinds:
            self._kinds[dst][seen] = kinds[seen]
        self._explored[dst] |= seen
        nr, nc = np.nonzero(new)
        self.explored_blocks.add(nr + rs.start, nc + cs.start)
        for b, unknown in self._unknown.items():
            np.subtract.at(unknown, ((nr + rs.start) // b, (nc + cs.start) // b), 1)
        # Frontier status can change on the window's cells and on their neighbours.
        rows, cols = self.shape
        r0, r1 = max(0, rs.start - 1), min(rows, rs.stop + 1)
        c0, c1 = max(0, cs.start - 1), min(cols, cs.stop + 1)
        old = self._frontier[r0:r1, c0:c1]
        now = frontier_window(self._occ, r0, r1, c0, c1)
        changed = old != now
        if changed.any():
            fr, fc = np.nonzero(changed)
            delta = np.where(now[fr, fc], 1, -1)
            b = self.explored_blocks.block
            np.add.at(self.frontier_blocks, ((fr + r0) // b, (fc + c0) // b), delta)
            self.frontier_count += int(delta.sum())
            self._frontier[r0:r1, c0:c1] = now

    def unknown_blocks(self, block: int) -> NDArray[np.int64]:
        """Unknown cells counted in square blocks of ``block`` cells a side (the last row
        and column of blocks hold the grid's remainder; cells past the grid count as
        known). Worked out once, then kept up to date as cells are seen."""
        unknown = self._unknown.get(block)
        if unknown is None:
            rows, cols = self.shape
            br, bc = -(-rows // block), -(-cols // block)
            padded = np.zeros((br * block, bc * block), dtype=np.int64)
            padded[:rows, :cols] = ~self._explored
            unknown = self._unknown[block] = padded.reshape(br, block, bc, block).sum(axis=(1, 3))
        return _read_only(unknown)

    def frontier_cells(self) -> NDArray[np.intp]:
        """The frontier cells as flat indices (``r * cols + c``), in row-major order,
        gathered from the blocks that hold any."""
        b = self.explored_blocks.block
        cols = self.shape[1]
        out = []
        for br, bc in np.argwhere(self.frontier_blocks > 0):
            r, c = np.nonzero(self._frontier[br * b:(br + 1) * b, bc * b:(bc + 1) * b])
            out.append((r + br * b) * cols + c + bc * b)
        if not out:
            return np.zeros(0, dtype=np.intp)
        return np.sort(np.concatenate(out))

    def explored_in(self, r0: int, r1: int, c0: int, c1: int) -> tuple[int, int, int]:
        """Explored cells in rows ``[r0, r1)`` and columns ``[c0, c1)``: how many, and the
        sums of their rows and of their columns (exact integers). Whole blocks are read
        from :attr:`explored_blocks`; the cells of the blocks the rectangle cuts are
        counted directly, and only in blocks that hold any explored cell."""
        blocks = self.explored_blocks
        b = blocks.block
        if r0 >= r1 or c0 >= c1:
            return 0, 0, 0
        # Block rows and columns the rectangle covers whole, and the ones it cuts.
        br0, br1 = -(-r0 // b), r1 // b
        bc0, bc1 = -(-c0 // b), c1 // b
        n = sr = sc = 0
        if br0 < br1 and bc0 < bc1:
            n += int(blocks.count[br0:br1, bc0:bc1].sum())
            sr += int(blocks.sum_r[br0:br1, bc0:bc1].sum())
            sc += int(blocks.sum_c[br0:br1, bc0:bc1].sum())
        # The cut blocks: every block the rectangle touches but does not cover.
        tr0, tr1 = r0 // b, -(-r1 // b)
        tc0, tc1 = c0 // b, -(-c1 // b)
        touched = blocks.count[tr0:tr1, tc0:tc1] > 0
        if br0 < br1 and bc0 < bc1:
            touched[br0 - tr0:br1 - tr0, bc0 - tc0:bc1 - tc0] = False
        for i, j in np.argwhere(touched):
            qr0, qr1 = max(r0, (tr0 + i) * b), min(r1, (tr0 + i + 1) * b)
            qc0, qc1 = max(c0, (tc0 + j) * b), min(c1, (tc0 + j + 1) * b)
            rr, cc = np.nonzero(self._explored[qr0:qr1, qc0:qc1])
            n += len(rr)
            sr += int(rr.sum()) + qr0 * len(rr)
            sc += int(cc.sum()) + qc0 * len(cc)
        return n, sr, sc

    def _set(self, cell: Cell, label: Label) -> None:
        old = self.labels.get(cell)
        self.labels[cell] = label
        self.label_log.append(cell)
        self.signs_seen += label.sign is not None and (old is None or old.sign is None)
        self.rooms_seen += label.room is not None and (old is None or old.room is None)

    def _fuse(self, cell: Cell, room: str, sign: str, conf: float,
              facing: str | None = None) -> bool:
        """Fold one reading of ``cell`` in; whether its label changed."""
        if cell in self.labels and cell not in self.evidence:
            return False  # known for sure
        evidence = self.evidence.setdefault(cell, {})
        conf = min(max(conf, 0.0), 0.999)
        for kind, text in (("room", room), ("sign", sign)):
            if text:
                old = evidence.get((kind, text), 0.0)
                evidence[(kind, text)] = 1.0 - (1.0 - old) * (1.0 - conf)
        best: dict[str, str | None] = {"room": None, "sign": None}
        sure = 1.0
        for kind in ("room", "sign"):
            scores = sorted(((v, t) for (k, t), v in evidence.items() if k == kind),
                            reverse=True)
            if scores:
                best[kind] = scores[0][1]
                rival = scores[1][0] if len(scores) > 1 else 0.0
                sure = min(sure, max(0.0, scores[0][0] - rival))
        if best["room"] is None and best["sign"] is None:
            return False
        label = Label(room=best["room"], sign=best["sign"],
                      facing=cast("Direction | None", facing) if best["sign"] else None)
        self.confidence[cell] = sure
        if self.labels.get(cell) == label:
            return False
        self._set(cell, label)
        return True

    def snapshot(self) -> Snapshot:
        return Snapshot(
            occupancy=self.occupancy,
            kinds=self.kinds,
            labels=self.labels,
            explored=self.explored,
            visited=self.visited,
            position=self.position,
            view=self.view,
            confidence=self.confidence,
            readings=self.evidence,
        )

    def goal_cells(self, goal: str) -> list[Cell]:
        """Seen cells whose room id matches ``goal`` (kept up to date from the cells
        labelled since the last call, not by reading every label again)."""
        done, cells = self._goals.get(goal, (0, []))
        if done < len(self.label_log):
            fresh = list(dict.fromkeys(self.label_log[done:]))
            changed = set(fresh)
            cells = [c for c in cells if c not in changed] + \
                [c for c in fresh if _names(self.labels[c], goal)]
            self._goals[goal] = (len(self.label_log), cells)
        return cells

    def goal_reach(self, goal: str) -> list[Cell]:
        """Cells that reach a seen goal label as far as the agent knows (unknown counts
        as free): the cells :meth:`goal_mask` marks, as a list."""
        cols = self.shape[1]
        flat, _ = reach_groups(SeenAs(self.occupancy, Seen.OCCUPIED, negate=True),
                               [self.goal_cells(goal)])
        return [divmod(int(i), cols) for i in np.unique(flat)]

    def goal_mask(self, goal: str) -> NDArray[np.bool_]:
        """Cells that reach a seen goal label as far as the agent knows (unknown counts as free)."""
        mask = np.zeros(self.shape, dtype=bool)
        for cell in self.goal_reach(goal):
            mask[cell] = True
        return mask

    def known_free(self) -> SeenAs:
        """Known free cells, as a view (a search reads only the part it needs)."""
        return SeenAs(self.occupancy, Seen.FREE)

    def not_occupied(self) -> SeenAs:
        """Cells not known to be occupied (unknown counts as traversable), as a view."""
        return SeenAs(self.occupancy, Seen.OCCUPIED, negate=True)


class SeenAs:
    """The cells of a seen-occupancy grid that hold ``code`` (or, with ``negate``, that
    do not), worked out only for the part asked for: ``view[r0:r1, c0:c1]``,
    ``view[rows, cols]`` or ``view[cell]`` (a :class:`~signnav.world.grid.CellMask`)."""

    __slots__ = ("code", "grid", "negate")

    def __init__(self, grid: NDArray[np.int8], code: int, *, negate: bool = False) -> None:
        self.grid = grid
        self.code = code
        self.negate = negate

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(self.grid.shape)

    def __getitem__(self, key: Any) -> Any:
        part = self.grid[key]
        return part != self.code if self.negate else part == self.code

    def __array__(self, dtype: Any = None, copy: Any = None) -> NDArray[np.bool_]:
        """The whole grid's answer (what a caller needing an array gets; a pass over
        every cell)."""
        whole: NDArray[np.bool_] = self[:, :]
        return whole if dtype is None else whole.astype(dtype)


def _names(label: Label, goal: str) -> bool:
    return label.room is not None and room_matches(label.room, goal)


def _read_only(array: NDArray[Any]) -> NDArray[Any]:
    """A view of ``array`` that cannot be written through (the owner writes the original)."""
    view = array.view()
    view.flags.writeable = False
    return view
