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
from signnav.world.grid import Label, reach_mask

__all__ = ["AgentMemory", "Snapshot"]


def goal_cells(labels: Mapping[Cell, Label], goal: str) -> list[Cell]:
    """Cells of ``labels`` whose room id matches ``goal`` (see :func:`room_matches`)."""
    return [c for c, lab in labels.items() if lab.room and room_matches(lab.room, goal)]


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


class AgentMemory:
    """Seen grids of one episode, the agent's only picture of the world."""

    def __init__(self, shape: tuple[int, int]) -> None:
        if not (isinstance(shape, tuple | list) and len(shape) == 2 and all(
                isinstance(n, int | np.integer) and not isinstance(n, bool) and n >= 1
                for n in shape)):
            raise TypeError(f"AgentMemory(): shape must be (rows, cols), two whole numbers "
                            f">= 1, got {shape!r}")
        shape = (int(shape[0]), int(shape[1]))
        self.shape = shape
        self.occupancy = np.full(shape, Seen.UNKNOWN, dtype=np.int8)
        self.kinds = np.full(shape, Seen.UNKNOWN, dtype=np.int8)
        self.visited = np.zeros(shape, dtype=bool)
        self.labels: dict[Cell, Label] = {}
        self.position: Cell = (0, 0)
        #: Increases each time a label not seen before comes into view.
        self.labels_version = 0
        #: How many signs and how many room labels have been seen.
        self.signs_seen = 0
        self.rooms_seen = 0
        #: The window size k of the observations folded in.
        self.view = 0
        #: Fused evidence of each text read with doubt: cell -> (kind, text) -> 0-1.
        self.evidence: dict[Cell, dict[tuple[str, str], float]] = {}
        #: The confidence of each label read with doubt.
        self.confidence: dict[Cell, float] = {}

    @property
    def explored(self) -> NDArray[np.bool_]:
        result: NDArray[np.bool_] = self.occupancy != Seen.UNKNOWN
        return result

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
        self.occupancy[dst][seen] = occ[wr0:wr1, wc0:wc1][seen]
        self.kinds[dst][seen] = kinds[wr0:wr1, wc0:wc1][seen]
        self.position = (int(pos[0]), int(pos[1]))
        self.visited[self.position] = True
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

    def _set(self, cell: Cell, label: Label) -> None:
        old = self.labels.get(cell)
        self.labels[cell] = label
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

    def goal_mask(self, goal: str) -> NDArray[np.bool_]:
        """Cells that reach a seen goal label as far as the agent knows (unknown counts as free)."""
        mask: NDArray[np.bool_] = reach_mask(self.occupancy != Seen.OCCUPIED,
                                                goal_cells(self.labels, goal))
        return mask
