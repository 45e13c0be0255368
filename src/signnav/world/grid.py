"""The ground-truth world model: a grid of cell kinds plus labels on cells."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from signnav.text.rooms import room_matches
from signnav.vocabulary import DIRECTIONS, Direction
from signnav.world.cells import DELTAS, Cell, CellKind

__all__ = ["CellMask", "CellSet", "GridMap", "Label", "MapDefaults", "reach_groups", "reach_mask"]


#: Which int8 values (read as uint8) are :class:`CellKind` values.
_KIND_VALUES = np.zeros(256, dtype=bool)
_KIND_VALUES[np.array([k.value for k in CellKind], dtype=np.int8).view(np.uint8)] = True


@dataclass(frozen=True, slots=True)
class Label:
    """Text on a cell: a room id, a sign, or both. Signs may hang on walls.

    ``facing`` is the way a reader faces when reading the sign (map frame; ``None`` when
    the map does not say): "ahead" on it is that way, "behind" the other.
    """

    room: str | None = None
    sign: str | None = None
    facing: Direction | None = None

    def __post_init__(self) -> None:
        for name in ("room", "sign"):
            value = getattr(self, name)
            if value is not None and not isinstance(value, str):
                raise TypeError(f"Label(): {name} must be a str or None, got "
                                f"{type(value).__name__} {value!r}")
        if self.room is None and self.sign is None:
            raise ValueError("a label needs a room, a sign, or both")
        if self.facing is not None and (self.sign is None or self.facing not in DIRECTIONS):
            raise ValueError("a label's facing is one of up, down, left, right, and only a "
                             "sign has one")


@dataclass(frozen=True, slots=True, kw_only=True)
class MapDefaults:
    """Per-map defaults for episodes on it."""

    view: int | None = None
    horizon: int | None = None
    start: Cell | None = None


@dataclass(frozen=True, eq=False)
class GridMap:
    """A building floor: cell kinds, labels keyed by cell, defaults and free metadata.

    Attributes:
        name: Human-readable name.
        kinds: ``int8`` array of :class:`CellKind` values, shape (rows, cols).
        labels: Room ids and sign text keyed by ``(row, col)``.
        defaults: Episode defaults (view, horizon, start).
        meta: Free-form metadata, kept on save (e.g. a ROS metric frame).
    """

    name: str
    kinds: NDArray[np.int8]
    labels: Mapping[Cell, Label] = field(default_factory=dict)
    defaults: MapDefaults = field(default_factory=MapDefaults)
    meta: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.name, str):
            raise TypeError(f"GridMap(): name must be a str, got {type(self.name).__name__}")
        given = np.asarray(self.kinds)
        if given.dtype.kind not in "iu":  # a float 1.7 is no cell kind (not truncated to 1)
            raise TypeError(f"GridMap(): kinds must be an integer array of CellKind values, "
                            f"got dtype {given.dtype}")
        if not isinstance(self.defaults, MapDefaults):
            raise TypeError(f"GridMap(): defaults must be a MapDefaults, got "
                            f"{type(self.defaults).__name__}")
        if given.ndim == 2 and given.size and not np.isin(given, [k.value for k in CellKind]
                                                           ).all():
            raise ValueError("GridMap(): kinds must be CellKind values (0 free, 1 wall, "
                             "2 door)")
        kinds = given.astype(np.int8, copy=False)
        if kinds.ndim != 2 or kinds.size == 0:
            raise ValueError("a map needs a non-empty 2-D grid")
        if not _KIND_VALUES[kinds.view(np.uint8)].all():  # a table, not a sort of the grid
            raise ValueError("cell kinds must be CellKind values")
        kinds.setflags(write=False)
        object.__setattr__(self, "kinds", kinds)
        object.__setattr__(self, "labels", dict(sorted(self.labels.items())))
        for cell in self.labels:
            if not self.in_bounds(cell):
                raise ValueError(f"label at {list(cell)} is outside the {self.shape} grid")

    # -- geometry -------------------------------------------------------------------------
    @property
    def shape(self) -> tuple[int, int]:
        return (int(self.kinds.shape[0]), int(self.kinds.shape[1]))

    def in_bounds(self, cell: Cell) -> bool:
        rows, cols = self.shape
        return 0 <= cell[0] < rows and 0 <= cell[1] < cols

    @cached_property
    def occupied(self) -> NDArray[np.bool_]:
        """``True`` where the cell is a wall or a door."""
        occ: NDArray[np.bool_] = self.kinds != CellKind.FREE
        occ.setflags(write=False)
        return occ

    @cached_property
    def free(self) -> NDArray[np.bool_]:
        free = ~self.occupied
        free.setflags(write=False)
        return free

    def is_free(self, cell: Cell) -> bool:
        return self.in_bounds(cell) and bool(self.free[cell])

    # -- semantics ------------------------------------------------------------------------
    @cached_property
    def label_index(self) -> NDArray[np.int32]:
        """Index into :attr:`label_cells` of the label on each cell, ``-1`` where none."""
        index = np.full(self.shape, -1, dtype=np.int32)
        for i, cell in enumerate(self.labels):
            index[cell] = i
        index.setflags(write=False)
        return index

    @cached_property
    def label_cells(self) -> tuple[Cell, ...]:
        return tuple(self.labels)

    @cached_property
    def rooms(self) -> dict[str, tuple[Cell, ...]]:
        """Every room id and the cells that carry it (real buildings repeat ids)."""
        out: dict[str, list[Cell]] = {}
        for cell, label in self.labels.items():
            if label.room is not None:
                out.setdefault(label.room, []).append(cell)
        return {room: tuple(cells) for room, cells in out.items()}

    @cached_property
    def signs(self) -> dict[Cell, str]:
        return {c: lab.sign for c, lab in self.labels.items() if lab.sign}

    def room_cells(self, goal: str) -> list[Cell]:
        """Cells whose room id matches ``goal`` (see :func:`room_matches`)."""
        return [
            cell
            for room, cells in self.rooms.items()
            if room_matches(room, goal)
            for cell in cells
        ]

    def goal_mask(self, goal: str) -> NDArray[np.bool_]:
        """Cells an agent may stand on to have reached room ``goal``.

        A label on a free cell is reached by standing on it; a label on an occupied
        cell (a door, or a wall plaque) by standing on a free cell 4-adjacent to it.
        """
        return reach_mask(self.free, self.room_cells(goal))

    def has_room(self, goal: str) -> bool:
        return bool(self.room_cells(goal))


class CellMask(Protocol):
    """A boolean grid read a part at a time: a numpy array is one, and so is a view that
    works out only the part asked for (:class:`~signnav.agent.memory.SeenAs`), which is
    what lets a search cost what it reaches rather than the whole grid."""

    @property
    def shape(self) -> tuple[int, ...]: ...

    def __getitem__(self, key: Any) -> Any: ...


class CellSet:
    """A few marked cells of a grid of ``shape``, read as a :class:`CellMask` (only the
    part asked for is drawn): a search's targets without a grid of them."""

    def __init__(self, shape: tuple[int, int], cells: Sequence[Cell]) -> None:
        self.shape = shape
        self.cells = np.asarray(cells, dtype=np.intp).reshape(-1, 2)

    def __getitem__(self, key: tuple[slice, slice]) -> NDArray[np.bool_]:
        rs, cs = key
        r0, r1, _ = rs.indices(self.shape[0])
        c0, c1, _ = cs.indices(self.shape[1])
        out = np.zeros((max(0, r1 - r0), max(0, c1 - c0)), dtype=bool)
        r, c = self.cells[:, 0], self.cells[:, 1]
        inside = (r >= r0) & (r < r1) & (c >= c0) & (c < c1)
        out[r[inside] - r0, c[inside] - c0] = True
        return out


def reach_mask(free: NDArray[np.bool_], cells: Sequence[Cell]) -> NDArray[np.bool_]:
    """Free cells that reach any of ``cells``: the cell if free, else its free 4-neighbours."""
    mask = np.zeros(free.shape, dtype=bool)
    mask.ravel()[reach_groups(free, [cells])[0]] = True
    return mask


def reach_groups(free: CellMask, groups: Sequence[Sequence[Cell]]
                 ) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """The free cells that reach each group of ``cells`` (as :func:`reach_mask` says), for
    many groups at once: flat indices into ``free``, group by group, and where each
    group's run starts (``len(groups) + 1`` offsets; a group that nothing reaches has an
    empty run). A room a building has thousands of costs one array pass, not a grid each.
    """
    rows, cols = free.shape
    sizes = np.fromiter((len(g) for g in groups), dtype=np.intp, count=len(groups))
    if not sizes.sum():
        return np.zeros(0, dtype=np.intp), np.zeros(len(groups) + 1, dtype=np.intp)
    pts = np.array([c for g in groups for c in g], dtype=np.intp).reshape(-1, 2)
    owner = np.repeat(np.arange(len(groups), dtype=np.intp), sizes)
    on_free = free[pts[:, 0], pts[:, 1]]
    # The cell itself when free; else each of its 4-neighbours that is in bounds and free.
    cand = pts[:, None, :] + np.concatenate([np.zeros((1, 2), dtype=np.intp),
                                             DELTAS.astype(np.intp)])[None, :, :]
    inside = (cand[..., 0] >= 0) & (cand[..., 0] < rows) & (cand[..., 1] >= 0) & \
        (cand[..., 1] < cols)
    r = np.clip(cand[..., 0], 0, rows - 1)
    c = np.clip(cand[..., 1], 0, cols - 1)
    ok = inside & free[r, c]
    ok[:, 0] &= on_free
    ok[:, 1:] &= ~on_free[:, None]
    flat = (r * cols + c)[ok]
    who = np.broadcast_to(owner[:, None], ok.shape)[ok]
    order = np.argsort(who, kind="stable")
    counts = np.bincount(who, minlength=len(groups))
    offsets = np.zeros(len(groups) + 1, dtype=np.intp)
    np.cumsum(counts, out=offsets[1:])
    return flat[order], offsets
