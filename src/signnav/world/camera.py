"""A pinhole camera in the grid world: first-person frames of walls, doors and plates.

The simulator's camera (``--sensor camera``, :class:`CameraRig`) casts one ray a pixel
column through the grid (a vectorised DDA, Amanatides & Woo 1987, as in the
ray-casting renderers of the 1990s): walls and doors are the occupied cells, each
column shows ceiling, the face it hits and floor, and the plates of
:mod:`signnav.world.plates` are drawn on their faces from their textures. A plate that
hangs in the open (a door's flag plate, a sign hung from the ceiling) is met where a ray
crosses the grid line it hangs on, and drawn over what lies behind it in the rows it
covers (its back blank); a frame in which one shows also carries each preview pixel's
depth (:attr:`CameraFrame.pixel_depth`, computed when first asked for), as a depth camera
gives. What a real
camera adds is modelled too, each depending on distance and viewing angle:

* **resolution and blur**: a pixel shows the mean of the plate over its footprint, as a
  sensor's pixel integrates the light on it: the footprint is as tall as distance
  calls for and wider by the foreshortening of an oblique plate, widened again by a
  defocus blur that grows away from the focus distance. It is sampled (anisotropic
  filtering, as graphics hardware does) from the mip level of the texture that the
  footprint's height calls for, bilinearly, at several points across its width;
* **exposure**: light falls off with distance; oblique faces get less of it;
* **glare**: a glossy plate washes out near the angle that reflects the ceiling lights;
* **noise**: Gaussian sensor noise, stronger where the picture is darker.

A frame is a :class:`CameraFrame`: its pose, intrinsics, its per-column depth (what a
depth camera or a lidar gives, cast at once), a preview (:data:`PREVIEW_WIDTH` pixels
wide) and the full-resolution image or any crop of it, each rendered when first asked
for (a camera that reads out a region of interest; a frame no one looks at costs only
its rays). A simulated frame also says where the map's plates show in it
(:class:`PlateView`, from their known geometry, plates in the open among them), so a
reader can tell a frame with nothing it could read newly without drawing it; a real
camera's frame knows no plates.
Rigs are built once per process and map (:func:`shared_rig`). The noise of a frame is
seeded by the view itself, so the same view always gives the same picture. ``range``
(cells) is how far the camera sees: beyond it a column shows nothing. Occupancy still
comes from the window (a robot has a lidar); only text comes through the camera.

Coordinates: ``x`` is the column and ``y`` the row (continuous, cell centres at ``+0.5``),
a yaw is the angle of the direction ``(cos, sin)`` in that frame (so 0 is right and
``pi / 2`` is down the map).
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np
from numpy.typing import NDArray

from signnav.world.cells import DELTAS, Action, Cell, CellKind
from signnav.world.grid import GridMap
from signnav.world.plates import (
    DOOR_TOP_M,
    TEXELS_PER_M,
    WALL_M,
    Plate,
    cell_metres,
    mount_plates,
    plate_texture,
)

__all__ = [
    "CAMERA_Z_M",
    "PREVIEW_WIDTH",
    "CameraFrame",
    "CameraRig",
    "ImageFrame",
    "PlateView",
    "RenderedFrame",
    "heading_yaw",
    "shared_rig",
]

#: Height of the camera (metres): a robot's body cameras and a person's chest.
CAMERA_Z_M = 1.3
#: The preview is this many pixels wide (at most the full width), whatever the camera's
#: resolution: candidates are found there, and only their crops are rendered in full.
PREVIEW_WIDTH = 320
#: Where the lens is focused (metres), and how strongly it blurs away from there: the
#: circle of confusion is ``DEFOCUS * f * |1/d - 1/FOCUS_M|`` pixels for focal ``f`` px.
FOCUS_M = 2.0
DEFOCUS = 0.004
#: The angle (degrees from a face's normal) at which the ceiling lights glare off a
#: glossy plate, and how wide that band is.
GLARE_DEG = 30.0
GLARE_WIDTH_DEG = 7.0
#: Sensor noise (grey levels, standard deviation): a floor, plus more in the dark.
NOISE_FLOOR = 2.0
NOISE_DARK = 7.0

_WALL_RGB = np.array([206, 200, 186], dtype=np.float32)
_DOOR_RGB = np.array([150, 104, 62], dtype=np.float32)
_FRAME_RGB = np.array([90, 90, 96], dtype=np.float32)
_FLOOR_RGB = np.array([120, 116, 108], dtype=np.float32)
_CEILING_RGB = np.array([228, 228, 224], dtype=np.float32)
_NOTHING_RGB = np.array([24, 24, 28], dtype=np.float32)


def heading_yaw(heading: Action | int) -> float:
    """The yaw of a grid heading (right is 0, down is ``pi / 2``)."""
    dr, dc = (int(v) for v in DELTAS[int(Action(heading))])
    return math.atan2(dr, dc)


def _seed(*parts: object) -> int:
    text = "\x1f".join(str(p) for p in parts)
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:8], "big")


# -- frames -----------------------------------------------------------------------------
@dataclass(eq=False, kw_only=True)
class CameraFrame:
    """One camera's picture and where it was taken.

    Attributes:
        camera: The camera's index on the body (0 faces the heading).
        x, y, yaw: Its pose in grid coordinates (cells; see the module docstring).
        fov: Horizontal field of view, degrees.
        width, height: Full resolution, pixels.
        cell_m: Metres a cell.
        range_m: How far it sees (metres); depth beyond is ``inf``.
        depth: (width * s,) float32: metres along the optical axis to what each preview
            column sees (``inf`` for nothing within range), ``s`` the preview scale
            (:attr:`preview`).
        z_m: The camera's height above the floor (metres): a robot's camera is where
            its body carries it; the simulator's is at :data:`CAMERA_Z_M`.
    """

    camera: int
    x: float
    y: float
    yaw: float
    fov: float
    width: int
    height: int
    cell_m: float
    range_m: float
    depth: NDArray[np.float32] = field(repr=False)
    z_m: float = CAMERA_Z_M

    @property
    def preview(self) -> NDArray[np.uint8]:
        """(height * s, width * s, 3) uint8 at the preview scale ``s``
        (:data:`PREVIEW_WIDTH` pixels wide)."""
        raise NotImplementedError

    @property
    def pixel_depth(self) -> NDArray[np.float32] | None:
        """(height * s, width * s) float32, the depth of each preview pixel, where it
        differs from its column's (a plate hanging in the open, above the wall the
        column's depth sees); ``None`` where the column's depth is every pixel's."""
        return None

    @property
    def plate_views(self) -> tuple[PlateView, ...] | None:
        """Where the map's plates show in this frame, from their known geometry (a
        simulated frame's; ``None`` for a real camera's, which knows no plates): what
        a reader may use to decide *when* a frame is worth reading, never what a plate
        says."""
        return None

    @property
    def focal(self) -> float:
        """Focal length in full-resolution pixels."""
        return _focal_length(self.width, self.fov)

    @property
    def scale(self) -> float:
        """Preview pixels a full-resolution pixel."""
        return float(self.preview.shape[1] / self.width)

    def ray(self, column: float) -> tuple[float, float]:
        """The grid direction through full-resolution ``column`` (not unit: its component
        along the optical axis is 1, so ``depth * ray`` is the point seen)."""
        s = (column - self.width / 2) / self.focal
        fx, fy = math.cos(self.yaw), math.sin(self.yaw)
        return fx - s * fy, fy + s * fx

    def crop(self, box: tuple[int, int, int, int]) -> NDArray[np.uint8]:
        """Full-resolution pixels of ``box`` = (x0, y0, x1, y1), clipped to the image."""
        raise NotImplementedError

    @cached_property
    def image(self) -> NDArray[np.uint8]:
        """The full-resolution image (rendered or decoded once)."""
        return self.crop((0, 0, self.width, self.height))


@dataclass(eq=False, kw_only=True)
class ImageFrame(CameraFrame):
    """A frame from a real camera: the full image is there already."""

    full: NDArray[np.uint8] = field(repr=False)
    small: NDArray[np.uint8] = field(repr=False)  # the preview, subsampled from ``full``

    @property
    def preview(self) -> NDArray[np.uint8]:
        return self.small

    def crop(self, box: tuple[int, int, int, int]) -> NDArray[np.uint8]:
        x0, y0, x1, y1 = _clip(box, self.width, self.height)
        return self.full[y0:y1, x0:x1]

    @classmethod
    def of(cls, image: NDArray[np.uint8], *, depth_m: NDArray[np.floating] | None,
           camera: int, x: float, y: float, yaw: float, fov: float, cell_m: float,
           range_m: float, z_m: float = CAMERA_Z_M) -> ImageFrame:
        """A frame of ``image`` (H, W, 3 or H, W) with per-column or per-pixel depth."""
        full = np.asarray(image)
        if full.ndim == 2:
            full = np.repeat(full[:, :, None], 3, axis=2)
        full = full[:, :, :3].astype(np.uint8, copy=False)
        h, w = full.shape[:2]
        step = max(1, round(w / min(w, PREVIEW_WIDTH)))
        preview = full[::step, ::step].copy()
        wp = preview.shape[1]
        column_depth: NDArray[np.floating[Any]]
        if depth_m is None:
            column_depth = np.full(w, np.inf, dtype=np.float32)
        else:
            d = np.asarray(depth_m, dtype=np.float32)
            if d.ndim == 2:  # per pixel: the nearest valid depth in each column's middle
                band = d[d.shape[0] // 3: 2 * d.shape[0] // 3]
                band = np.where(np.isfinite(band) & (band > 0), band, np.inf)
                d = band.min(axis=0)
            column_depth = np.interp(np.linspace(0, len(d) - 1, w), np.arange(len(d)), d) \
                if len(d) != w else d
        depth = np.asarray(column_depth[::step][:wp], dtype=np.float32)
        depth = np.where(depth > range_m, np.inf, depth).astype(np.float32)
        return cls(camera=camera, x=x, y=y, yaw=yaw, fov=fov, width=w, height=h,
                   cell_m=cell_m, range_m=range_m, small=preview, depth=depth, full=full,
                   z_m=z_m)


@dataclass(frozen=True, slots=True)
class PlateView:
    """Where one plate of the map shows in a simulated frame (:attr:`CameraFrame.plate_views`),
    from the plate's geometry, at its most readable: its ``box`` (x0, y0, x1, y1,
    full-resolution pixels: the columns that show it, the rows it spans at its nearest
    column), its height in pixels there, its distance (metres) at its nearest column
    and its angle from square (degrees) at its squarest."""

    plate: int
    box: tuple[int, int, int, int]
    height_px: float
    distance_m: float
    angle_deg: float


@dataclass(eq=False, kw_only=True)
class RenderedFrame(CameraFrame):
    """A simulated frame: the preview is rendered when first asked for (a frame no one
    reads costs only its depth), crops when asked (and the full image once)."""

    rig: CameraRig = field(repr=False)
    seed: int = 0
    #: Ground truth for the ``truth`` perception and the metrics, never for a reader:
    #: the plates any column of this camera sees.
    plates_seen: tuple[int, ...] = ()
    views: tuple[PlateView, ...] = ()
    preview_size: tuple[int, int] = (0, 0)  # (width, height) of the preview
    preview_scale: float = 1.0
    hits: _Hits | None = field(default=None, repr=False)

    @property
    def scale(self) -> float:
        return self.preview_scale

    @property
    def plate_views(self) -> tuple[PlateView, ...]:
        return self.views

    @cached_property
    def preview(self) -> NDArray[np.uint8]:
        wp, hp = self.preview_size
        return self.rig.render(self, self.preview_scale, (0, 0, wp, hp), hits=self.hits)

    @cached_property
    def pixel_depth(self) -> NDArray[np.float32] | None:
        if self.hits is None or self.hits.hang is None:
            return None
        return self.rig.pixel_depth(self, self.hits)

    def crop(self, box: tuple[int, int, int, int]) -> NDArray[np.uint8]:
        x0, y0, x1, y1 = _clip(box, self.width, self.height)
        if "image" in self.__dict__:
            return self.__dict__["image"][y0:y1, x0:x1]  # type: ignore[no-any-return]
        return self.rig.render(self, 1.0, (x0, y0, x1, y1))


def _clip(box: tuple[int, int, int, int], w: int, h: int) -> tuple[int, int, int, int]:
    x0, y0, x1, y1 = (int(v) for v in box)
    x0, x1 = max(0, min(x0, w)), max(0, min(x1, w))
    y0, y1 = max(0, min(y0, h)), max(0, min(y1, h))
    return x0, y0, max(x0, x1), max(y0, y1)


# -- the rig ----------------------------------------------------------------------------
def _focal_length(width: float, fov: float) -> float:
    """The focal length (pixels) of a pinhole camera ``width`` pixels wide with a
    horizontal field of view of ``fov`` degrees."""
    return float((width / 2) / math.tan(math.radians(fov) / 2))


def _directions(yaw: float, width: float, focal: float, c0: int, c1: int
                ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The grid directions of the columns ``c0..c1`` of a camera at ``yaw`` whose picture
    is ``width`` pixels wide at focal length ``focal`` (pixels)."""
    s = (np.arange(c0, c1, dtype=np.float64) + 0.5 - width / 2) / focal
    fx, fy = math.cos(yaw), math.sin(yaw)
    return fx - s * fy, fy + s * fx


@dataclass(frozen=True, slots=True)
class _Hits:
    depth: NDArray[np.float64]  # metres along the optical axis (inf: nothing)
    row: NDArray[np.int64]
    col: NDArray[np.int64]
    face: NDArray[np.int64]  # the Action the face looks towards (-1: nothing)
    u: NDArray[np.float64]  # left-to-right position on the face, 0-1
    cos: NDArray[np.float64]  # cosine between the ray and the face's normal
    #: The plates hanging in the open in front of that face, nearest first, up to
    #: :data:`HANG_LAYERS` (rows: layers; -1: none), where across each (0-1), whether
    #: its blank back, its depth (inf: none) and cosine.
    hang: NDArray[np.int64] | None = None
    hang_u: NDArray[np.float64] | None = None
    hang_back: NDArray[np.bool_] | None = None
    hang_depth: NDArray[np.float64] | None = None
    hang_cos: NDArray[np.float64] | None = None

    def part(self, a: int, b: int) -> _Hits:
        """The hits of rays ``a..b``."""
        def cut(v: NDArray[Any] | None) -> NDArray[Any] | None:
            return None if v is None else v[:, a:b]
        return _Hits(depth=self.depth[a:b], row=self.row[a:b], col=self.col[a:b],
                     face=self.face[a:b], u=self.u[a:b], cos=self.cos[a:b],
                     hang=cut(self.hang), hang_u=cut(self.hang_u),
                     hang_back=cut(self.hang_back), hang_depth=cut(self.hang_depth),
                     hang_cos=cut(self.hang_cos))


class CameraRig:
    """The cameras on the simulated body and what they see of ``grid_map``.

    Args:
        grid_map: The ground-truth map (its labels become plates).
        fov: Horizontal field of view of each camera, degrees.
        range_cells: How far a camera sees, in cells.
        size: (width, height) of a full frame, pixels.
        cameras: How many cameras, spread evenly round the body, camera 0 facing the
            heading and the others clockwise on the map.
        plates: The plates to draw (default :func:`mount_plates` of the map).
    """

    def __init__(self, grid_map: GridMap, *, fov: float, range_cells: float,
                 size: tuple[int, int], cameras: int,
                 plates: Sequence[Plate] | None = None) -> None:
        self.map = grid_map
        self.fov = float(fov)
        self.range_cells = float(range_cells)
        self.width, self.height = int(size[0]), int(size[1])
        self.cameras = int(cameras)
        self.cell_m = cell_metres(grid_map)
        self.plates = tuple(plates) if plates is not None else mount_plates(grid_map)
        rows, cols = grid_map.shape
        self._occupied = grid_map.occupied
        self._door = grid_map.kinds == CellKind.DOOR
        self._face_plate = np.full((rows, cols, 4), -1, dtype=np.int32)
        self._face_offset = np.zeros((rows, cols, 4), dtype=np.int32)
        # Each plate's run: the faces along its line it covers, at least one.
        runs = [max(1, math.ceil(p.u0 + p.width_m / self.cell_m - 1e-9)) for p in self.plates]
        for i, plate in enumerate(self.plates):
            if plate.hanging:
                continue
            for k in range(runs[i]):
                (r, c), d = plate.face
                r += k * int(DELTAS[plate.along, 0])
                c += k * int(DELTAS[plate.along, 1])
                if 0 <= r < rows and 0 <= c < cols:
                    self._face_plate[r, c, d] = i
                    self._face_offset[r, c, d] = k
        # Plates hanging in the open are on faces of free cells: their own table, each
        # face's plate, the face's place in its run, and whether it is the blank back
        # (backs first, so a double-sided plate's other side, a plate of its own, wins).
        self._hang_plate = np.full((rows, cols, 4), -1, dtype=np.int32)
        self._hang_offset = np.zeros((rows, cols, 4), dtype=np.int32)
        self._hang_back = np.zeros((rows, cols, 4), dtype=bool)
        hanging = [(i, p) for i, p in enumerate(self.plates) if p.hanging]
        for back in (True, False):
            for i, plate in hanging:
                run = runs[i]
                (r0, c0), d = plate.face
                for k in range(run):
                    r = r0 + k * int(DELTAS[plate.along, 0])
                    c = c0 + k * int(DELTAS[plate.along, 1])
                    face, offset = d, k
                    if back:  # the same line seen from the cell in front of it
                        r, c = r + int(DELTAS[d, 0]), c + int(DELTAS[d, 1])
                        face, offset = int(Action(d) ^ 1), run - 1 - k
                    if 0 <= r < rows and 0 <= c < cols:
                        self._hang_plate[r, c, face] = i
                        self._hang_offset[r, c, face] = offset
                        self._hang_back[r, c, face] = back
        # Per plate (by index), for the rays: its run of faces, left edge and width
        # (cells), top and height (metres).
        self._run = np.array(runs or [1], dtype=np.float64)
        self._u0 = np.array([p.u0 for p in self.plates] or [0.0])
        self._wide = np.array([p.width_m / self.cell_m for p in self.plates] or [1.0])
        self._top = np.array([p.z_m + p.height_m / 2 for p in self.plates] or [0.0])
        self._tall = np.array([p.height_m for p in self.plates] or [0.0])
        self._any_hanging = bool(hanging)
        self._textures = [_mips(plate_texture(p.lines, p.kind, p.style)) for p in self.plates]

    # -- frames --------------------------------------------------------------------------
    def yaws(self, heading: Action | int) -> list[float]:
        base = heading_yaw(heading)
        return [base + 2 * math.pi * i / self.cameras for i in range(self.cameras)]

    def frames(self, position: Cell, heading: Action | int) -> tuple[RenderedFrame, ...]:
        """One frame a camera, from the centre of ``position`` with the body facing
        ``heading``: depth and plate views cast at once (every camera's rays together),
        previews and full images when asked for."""
        r, c = position
        yaws = self.yaws(heading)
        scale, wp, _ = self._preview_shape()
        # Every camera's rays cast together (one pass of the grid for all of them: the
        # same sums for each ray as one camera at a time, in fewer numpy calls).
        f = _focal_length(self.width, self.fov) * scale
        rays = [_directions(yaw, self.width * scale, f, 0, wp) for yaw in yaws]
        hits = self._trace(c + 0.5, r + 0.5, np.concatenate([d for d, _ in rays]),
                           np.concatenate([e for _, e in rays]))
        return tuple(
            self.frame_at(c + 0.5, r + 0.5, yaw, camera=i, hits=hits.part(i * wp, (i + 1) * wp),
                          seed=_seed(self.map.name, r, c, int(heading), i))
            for i, yaw in enumerate(yaws))

    def _preview_shape(self) -> tuple[float, int, int]:
        """The preview's scale, width and height."""
        scale = min(self.width, PREVIEW_WIDTH) / self.width
        return scale, max(1, round(self.width * scale)), max(1, round(self.height * scale))

    def frame_at(self, x: float, y: float, yaw: float, *, camera: int = 0,
                 seed: int | None = None, hits: _Hits | None = None) -> RenderedFrame:
        """One frame from any pose (grid coordinates, yaw in radians): for benchmarks
        and pictures that place the camera between cell centres. ``hits``: what the
        preview's columns see, when already cast."""
        scale, wp, hp = self._preview_shape()
        frame = RenderedFrame(
            camera=camera, x=x, y=y, yaw=yaw, fov=self.fov, width=self.width,
            height=self.height, cell_m=self.cell_m, range_m=self.range_cells * self.cell_m,
            depth=np.zeros(0, dtype=np.float32), preview_size=(wp, hp), preview_scale=scale,
            rig=self, seed=seed if seed is not None else _seed(
                self.map.name, round(x, 4), round(y, 4), round(yaw, 4), camera))
        if hits is None:
            hits = self._cast(frame, scale, 0, wp)
        frame.hits = hits
        frame.depth = hits.depth.astype(np.float32)
        frame.views = self._plate_views(frame, hits, scale)
        frame.plates_seen = tuple(v.plate for v in frame.views)
        return frame

    def labels_seen(self, frames: Sequence[RenderedFrame]) -> tuple[dict[str, object], ...]:
        """The labels of the plates ``frames`` show, as observation items (sorted by cell;
        a cell with a room plate and a sign gives both in one item)."""
        items: dict[Cell, dict[str, str]] = {}
        for frame in frames:
            for i in frame.plates_seen:
                plate = self.plates[i]
                facing = self.map.labels[plate.label_cell].facing or ""
                item = items.setdefault(plate.label_cell,
                                        {"room": "", "sign": "", "facing": facing})
                item[plate.kind] = plate.text
        return tuple({"cell": np.array(cell, dtype=np.int64), **items[cell]}
                     for cell in sorted(items))

    def _plate_views(self, frame: CameraFrame, hits: _Hits, scale: float
                     ) -> tuple[PlateView, ...]:
        """The plates some column of ``hits`` (of ``frame`` at ``scale``) shows, in
        order of their index, and where (:class:`PlateView`)."""
        ok = np.isfinite(hits.depth)
        idx = self._face_plate[hits.row[ok], hits.col[ok], hits.face[ok]]
        views = []
        for i in np.unique(idx[idx >= 0]):
            plate = self.plates[int(i)]
            cols = np.flatnonzero(ok)[idx == i]
            pu = self._plate_u(hits, cols, plate, self._face_offset[
                hits.row[cols], hits.col[cols], hits.face[cols]])
            inside = (pu >= 0) & (pu <= 1)
            if not inside.any():
                continue
            on = cols[inside]
            view = self._view(frame, scale, int(i), on, hits.depth[on], hits.cos[on])
            if view is not None:
                views.append(view)
        if hits.hang is not None:
            views.extend(self._hanging_views(frame, hits, scale))
            views.sort(key=lambda v: v.plate)
        return tuple(views)

    def _hanging_views(self, frame: CameraFrame, hits: _Hits, scale: float
                       ) -> list[PlateView]:
        """The views of the plates hanging in the open that ``hits`` show: a plate shows
        where some of its rows are in the picture, its face (not its blank back) is
        towards the camera, and not all of those rows are behind a nearer plate in the
        open (a sign's blank back hides what is behind it)."""
        assert hits.hang is not None and hits.hang_depth is not None
        assert hits.hang_back is not None and hits.hang_cos is not None
        f = frame.focal
        hang, dist = hits.hang, hits.hang_depth
        there = (hang >= 0) & (dist < hits.depth[None, :])
        safe = np.where(there, dist, 1.0)
        which = np.maximum(hang, 0)
        top = np.where(there, self.height / 2 - f * (self._top[which] - CAMERA_Z_M) / safe,
                       np.inf)
        bottom = np.where(there, self.height / 2 - f * (
            self._top[which] - self._tall[which] - CAMERA_Z_M) / safe, -np.inf)
        shown = there & ~hits.hang_back & (bottom > 0) & (top < self.height)
        for k in range(1, hang.shape[0]):
            hidden = np.zeros(hang.shape[1], dtype=bool)
            for j in range(k):
                hidden |= there[j] & (top[j] <= np.maximum(top[k], 0)) \
                    & (bottom[j] >= np.minimum(bottom[k], self.height))
            shown[k] &= ~hidden
        views = []
        for i in np.unique(hang[shown]):
            layer, on = np.nonzero(shown & (hang == i))
            # (its nearest column is one shown, so the view is in the picture)
            view = self._view(frame, scale, int(i), on, dist[layer, on],
                              hits.hang_cos[layer, on])
            if view is not None:
                views.append(view)
        return views

    def _view(self, frame: CameraFrame, scale: float, i: int, on: NDArray[np.int64],
              depth: NDArray[np.float64], cos: NDArray[np.float64]) -> PlateView | None:
        """Where plate ``i`` shows in ``frame`` (at ``scale``), seen in columns ``on`` at
        ``depth`` along the axis and at ``cos`` to its face's normal; ``None`` where none
        of it is in the picture's rows (seen from its nearest column, where it shows
        tallest)."""
        plate = self.plates[i]
        f = frame.focal
        d = float(depth.min())
        top = self.height / 2 - f * (plate.z_m + plate.height_m / 2 - CAMERA_Z_M) / d
        bottom = self.height / 2 - f * (plate.z_m - plate.height_m / 2 - CAMERA_Z_M) / d
        if not (bottom > 0 and top < self.height):
            return None
        s = (on + 0.5 - frame.width * scale / 2) / (f * scale)  # the rays, off the axis
        return PlateView(
            plate=i,
            box=(math.floor(on.min() / scale), max(0, math.floor(top)),
                 min(self.width, math.ceil((on.max() + 1) / scale)),
                 min(self.height, math.ceil(bottom))),
            height_px=float(f * plate.height_m / d),
            distance_m=float((depth * np.sqrt(1 + s * s)).min()),
            angle_deg=math.degrees(math.acos(min(1.0, float(cos.max())))))

    # -- ray casting ---------------------------------------------------------------------
    def _cast(self, frame: CameraFrame, scale: float, c0: int, c1: int) -> _Hits:
        """What the columns ``c0..c1`` of ``frame`` at ``scale`` see."""
        dx, dy = _directions(frame.yaw, frame.width * scale, frame.focal * scale, c0, c1)
        return self._trace(frame.x, frame.y, dx, dy)

    def _trace(self, px: float, py: float, dx: NDArray[np.float64], dy: NDArray[np.float64]
               ) -> _Hits:
        """What the rays from (``px``, ``py``) along (``dx``, ``dy``) (one a column, of
        unit length along the optical axis) meet, within range: a vectorised DDA."""
        n = len(dx)
        rows, cols = self._occupied.shape
        mx = np.full(n, math.floor(px), dtype=np.int64)
        my = np.full(n, math.floor(py), dtype=np.int64)
        with np.errstate(divide="ignore"):
            ddx = np.where(dx != 0, np.abs(1.0 / dx), np.inf)
            ddy = np.where(dy != 0, np.abs(1.0 / dy), np.inf)
        sx = np.where(dx > 0, 1, -1)
        sy = np.where(dy > 0, 1, -1)
        side_x = np.where(dx > 0, (mx + 1 - px) * ddx, (px - mx) * ddx)
        side_y = np.where(dy > 0, (my + 1 - py) * ddy, (py - my) * ddy)
        t = np.full(n, np.inf)
        xside = np.zeros(n, dtype=bool)
        active = np.ones(n, dtype=bool)
        norm = np.hypot(dx, dy)
        limit = self.range_cells
        hanging = self._any_hanging
        hang = np.full((HANG_LAYERS, n), -1, dtype=np.int64)
        hang_t = np.full((HANG_LAYERS, n), np.inf)
        hang_u = np.zeros((HANG_LAYERS, n))
        hang_back = np.zeros((HANG_LAYERS, n), dtype=bool)
        hang_x = np.zeros((HANG_LAYERS, n), dtype=bool)
        for _ in range(int(2 * limit + 4)):
            if not active.any():
                break
            step_x = side_x < side_y
            tt = np.where(step_x, side_x, side_y)
            far = tt * norm > limit
            active &= ~far
            mx = np.where(active & step_x, mx + sx, mx)
            my = np.where(active & ~step_x, my + sy, my)
            side_x = np.where(active & step_x, side_x + ddx, side_x)
            side_y = np.where(active & ~step_x, side_y + ddy, side_y)
            inside = (mx >= 0) & (mx < cols) & (my >= 0) & (my < rows)
            blocked = ~inside | self._occupied[np.clip(my, 0, rows - 1), np.clip(mx, 0, cols - 1)]
            hit = active & blocked
            t = np.where(hit, tt, t)
            xside = np.where(hit, step_x, xside)
            if hanging:  # crossing into a free cell through a face a plate hangs on
                into = np.flatnonzero(active & ~blocked & (hang[-1] < 0))
                if len(into):
                    self._hang_hits(into, mx, my, step_x, sx, sy, tt, px, py, dx, dy,
                                    hang, hang_t, hang_u, hang_back, hang_x)
            active &= ~blocked
        found = np.isfinite(t)
        hx, hy = px + np.where(found, t, 0) * dx, py + np.where(found, t, 0) * dy
        face = np.where(xside, np.where(sx > 0, int(Action.LEFT), int(Action.RIGHT)),
                        np.where(sy > 0, int(Action.UP), int(Action.DOWN)))
        fracx = np.where(found, hx - np.floor(hx), 0.0)
        fracy = np.where(found, hy - np.floor(hy), 0.0)
        u = np.select([face == Action.LEFT, face == Action.RIGHT, face == Action.UP],
                      [fracy, 1 - fracy, 1 - fracx], fracx)
        inside = (mx >= 0) & (mx < cols) & (my >= 0) & (my < rows) & found
        cos = np.where(xside, np.abs(dx), np.abs(dy)) / norm
        if not hanging:
            return _Hits(depth=np.where(found, t * self.cell_m, np.inf),
                         row=np.where(inside, my, 0), col=np.where(inside, mx, 0),
                         face=np.where(inside, face, -1), u=u, cos=cos)
        return _Hits(depth=np.where(found, t * self.cell_m, np.inf),
                     row=np.where(inside, my, 0), col=np.where(inside, mx, 0),
                     face=np.where(inside, face, -1), u=u, cos=cos, hang=hang,
                     hang_u=hang_u, hang_back=hang_back,
                     hang_depth=np.where(hang >= 0, hang_t * self.cell_m, np.inf),
                     hang_cos=np.where(hang_x, np.abs(dx)[None, :], np.abs(dy)[None, :])
                     / norm[None, :])

    def _hang_hits(self, into: NDArray[np.int64], mx: NDArray[np.int64], my: NDArray[np.int64],
                   step_x: NDArray[np.bool_], sx: NDArray[np.int64], sy: NDArray[np.int64],
                   tt: NDArray[np.float64], px: float, py: float, dx: NDArray[np.float64],
                   dy: NDArray[np.float64], hang: NDArray[np.int64],
                   hang_t: NDArray[np.float64], hang_u: NDArray[np.float64],
                   hang_back: NDArray[np.bool_], hang_x: NDArray[np.bool_]) -> None:
        """Record, for the rays ``into`` that have just crossed into cell (``my``, ``mx``)
        at ``tt``, a plate hanging on the face they crossed, where they meet it."""
        rows, cols = self._occupied.shape
        r, c = my[into], mx[into]
        ok = (r >= 0) & (r < rows) & (c >= 0) & (c < cols)
        into, r, c = into[ok], r[ok], c[ok]
        xs = step_x[into]
        face = np.where(xs, np.where(sx[into] > 0, int(Action.LEFT), int(Action.RIGHT)),
                        np.where(sy[into] > 0, int(Action.UP), int(Action.DOWN)))
        idx = self._hang_plate[r, c, face]
        sel = idx >= 0
        if not sel.any():
            return
        into, r, c, face, idx, xs = into[sel], r[sel], c[sel], face[sel], idx[sel], xs[sel]
        t = tt[into]
        hx, hy = px + t * dx[into], py + t * dy[into]
        fx, fy = hx - np.floor(hx), hy - np.floor(hy)
        u = np.select([face == Action.LEFT, face == Action.RIGHT, face == Action.UP],
                      [fy, 1 - fy, 1 - fx], fx)
        back = self._hang_back[r, c, face]
        s = self._hang_offset[r, c, face] + u
        s = np.where(back, self._run[idx] - s, s)  # the back's place, on the front's axis
        pu = (s - self._u0[idx]) / self._wide[idx]
        on = (pu >= 0) & (pu < 1)
        into = into[on]
        layer = np.argmax(hang[:, into] < 0, axis=0)  # the first free layer
        hang[layer, into] = idx[on]
        hang_t[layer, into] = t[on]
        hang_u[layer, into] = pu[on]
        hang_back[layer, into] = back[on]
        hang_x[layer, into] = xs[on]

    def _plate_u(self, hits: _Hits, cols: NDArray[np.int64], plate: Plate,
                 offset: NDArray[np.int32]) -> NDArray[np.float64]:
        """Left-to-right position (0-1) on ``plate`` of the columns ``cols``."""
        width_cells = plate.width_m / self.cell_m
        result: NDArray[np.float64] = (offset + hits.u[cols] - plate.u0) / width_cells
        return result

    # -- rendering -----------------------------------------------------------------------
    def render(self, frame: CameraFrame, scale: float, box: tuple[int, int, int, int], *,
               hits: _Hits | None = None) -> NDArray[np.uint8]:
        """Pixels ``box`` (x0, y0, x1, y1, at ``scale`` of the full resolution) of
        ``frame``, as uint8 RGB; ``hits``, what the box's columns see, when already cast."""
        return self._render(frame, scale, box, hits)[0]

    def _render(self, frame: CameraFrame, scale: float, box: tuple[int, int, int, int],
                hits: _Hits | None = None) -> tuple[NDArray[np.uint8], _Hits]:
        x0, y0, x1, y1 = box
        if hits is None:
            hits = self._cast(frame, scale, x0, max(x0, x1))
        if x1 <= x0 or y1 <= y0:
            return np.zeros((max(0, y1 - y0), max(0, x1 - x0), 3), dtype=np.uint8), hits
        f = frame.focal * scale
        h = frame.height * scale
        d = hits.depth  # metres
        found = np.isfinite(d)
        dd = np.where(found, d, 1e9)
        ny, nx = y1 - y0, x1 - x0
        rows = np.arange(y0, y1, dtype=np.float64) + 0.5
        # Each pixel is drawn from a palette: ceiling and floor colours by row (their
        # distance, for light fall-off), wall, door and door-frame colours by column.
        below = rows - h / 2
        with np.errstate(divide="ignore", invalid="ignore"):
            floor_d = np.where(below > 0, CAMERA_Z_M * f / below, np.inf)
            ceil_d = np.where(below < 0, (WALL_M - CAMERA_Z_M) * f / -below, np.inf)
        light = (1.0 / (1.0 + (dd / 12.0) ** 2)) * (0.72 + 0.28 * hits.cos)
        door = found & self._door[hits.row, hits.col]
        edge = door & ((hits.u < 0.07) | (hits.u > 0.93))
        palette = np.concatenate([
            _CEILING_RGB[None, :] / (1.0 + (ceil_d[:, None] / 12.0) ** 2),
            _FLOOR_RGB[None, :] / (1.0 + (floor_d[:, None] / 12.0) ** 2),
            _WALL_RGB[None, :] * light[:, None],
            np.where(edge[:, None], _FRAME_RGB[None, :], _DOOR_RGB[None, :]) * light[:, None],
            _NOTHING_RGB[None, :],
        ]).astype(np.float32)
        r_top = h / 2 - f * (WALL_M - CAMERA_Z_M) / dd
        r_bot = h / 2 + f * CAMERA_Z_M / dd
        r_door = h / 2 - f * (DOOR_TOP_M + np.where(edge, 0.05, 0.0) - CAMERA_Z_M) / dd
        ri = np.arange(ny)[:, None]
        ci = np.arange(nx)[None, :]
        rr = rows[:, None]
        idx = np.where(rr < r_top[None, :], ri,
                       np.where(rr > r_bot[None, :], ny + ri,
                                np.where(door[None, :] & (rr > r_door[None, :]),
                                         2 * ny + nx + ci, 2 * ny + ci)))
        nothing = ~found[None, :] & (np.abs(below)[:, None] < 0.25 * h)
        idx = np.where(nothing, 2 * ny + 2 * nx, idx)
        img = palette[idx]
        z = CAMERA_Z_M + (h / 2 - rr) * dd[None, :] / f
        self._draw_plates(img, hits, z, light, f, scale, frame)
        if hits.hang is not None:
            self._draw_hanging(img, hits, rows, h, f, scale)
        rng = np.random.default_rng([frame_seed(frame), x0, y0, x1, y1, int(scale * 1000)])
        grey = img[:, :, 1]
        sigma = NOISE_FLOOR + NOISE_DARK * (1.0 - np.clip(grey * (1 / 200.0), 0, 1))
        noise = _noise_tile(rng, ny, nx)
        img += (noise * sigma)[:, :, None]
        return np.clip(img, 0, 255).astype(np.uint8), hits

    def _draw_plates(self, img: NDArray[np.float32], hits: _Hits, z: NDArray[np.float64],
                     light: NDArray[np.float64], f: float, scale: float,
                     frame: CameraFrame) -> None:
        found = np.isfinite(hits.depth)
        idx = np.where(found, self._face_plate[hits.row, hits.col, np.maximum(hits.face, 0)],
                       -1)
        for i in np.unique(idx[idx >= 0]):
            plate = self.plates[int(i)]
            cols = np.flatnonzero(idx == i)
            offset = self._face_offset[hits.row[cols], hits.col[cols], hits.face[cols]]
            pu = self._plate_u(hits, cols, plate, offset)
            zc = z[:, cols]
            pv = (plate.z_m + plate.height_m / 2 - zc) / plate.height_m
            on = (pu >= 0)[None, :] & (pu < 1)[None, :] & (pv >= 0) & (pv < 1)
            if not on.any():
                continue
            d = hits.depth[cols]
            cos = np.maximum(hits.cos[cols], 0.05)
            rgb = _sample_plate(self._textures[int(i)], pu, pv, on, d, cos, f, scale)
            jj, kk = np.nonzero(on)
            angle = np.degrees(np.arccos(np.clip(cos, 0, 1)))
            glare = plate.style.gloss * np.exp(-0.5 * ((angle - GLARE_DEG) / GLARE_WIDTH_DEG) ** 2)
            shade = light[cols][kk][:, None]
            g = glare[kk][:, None]
            img[jj, cols[kk]] = rgb * shade * (1 - g) + 250.0 * g


    def _draw_hanging(self, img: NDArray[np.float32], hits: _Hits, rows: NDArray[np.float64],
                      h: float, f: float, scale: float) -> None:
        """Draw the plates hanging in the open in front of what each column shows, the
        farthest first, so that a nearer one covers it where they overlap."""
        assert hits.hang is not None and hits.hang_depth is not None
        assert hits.hang_u is not None and hits.hang_back is not None
        assert hits.hang_cos is not None
        for layer in range(hits.hang.shape[0] - 1, -1, -1):
            hang = hits.hang[layer]
            for i in np.unique(hang[hang >= 0]):
                plate = self.plates[int(i)]
                cols = np.flatnonzero((hang == i) & (hits.hang_depth[layer] < hits.depth))
                if not len(cols):
                    continue
                d = hits.hang_depth[layer, cols]
                zc = CAMERA_Z_M + (h / 2 - rows[:, None]) * d[None, :] / f
                pv = (plate.z_m + plate.height_m / 2 - zc) / plate.height_m
                on = (pv >= 0) & (pv < 1)
                if not on.any():
                    continue
                cos = np.maximum(hits.hang_cos[layer, cols], 0.05)
                light = (1.0 / (1.0 + (d / 12.0) ** 2)) * (0.72 + 0.28 * cos)
                jj, kk = np.nonzero(on)
                back = hits.hang_back[layer, cols]
                rgb = np.empty((len(jj), 3), dtype=np.float32)
                front = ~back[kk]
                if front.any():
                    rgb[front] = _sample_plate(self._textures[int(i)], hits.hang_u[layer, cols],
                                               pv, on & ~back[None, :], d, cos, f, scale)
                rgb[~front] = np.asarray(plate.style.plate, dtype=np.float32)
                img[jj, cols[kk]] = rgb * light[kk][:, None]

    def pixel_depth(self, frame: CameraFrame, hits: _Hits) -> NDArray[np.float32] | None:
        """The depth of each preview pixel of ``frame`` (whose columns see ``hits``):
        the column's, but a hanging plate's where one shows in front of it; ``None``
        where none does (every pixel's depth is its column's)."""
        assert hits.hang is not None and hits.hang_depth is not None
        scale, _, rows = self._preview_shape()
        f, h = frame.focal * scale, frame.height * scale
        out = np.repeat(hits.depth[None, :], rows, axis=0)
        centre = np.arange(rows, dtype=np.float64)[:, None] + 0.5
        changed = False
        for layer in range(hits.hang.shape[0] - 1, -1, -1):
            hang, d = hits.hang[layer], hits.hang_depth[layer]
            ok = np.flatnonzero((hang >= 0) & (d < hits.depth))
            if not len(ok):
                continue
            top, tall = self._top[hang[ok]], self._tall[hang[ok]]
            z = CAMERA_Z_M + (h / 2 - centre) * d[ok][None, :] / f
            on = (z <= top[None, :]) & (z > (top - tall)[None, :])
            jj, kk = np.nonzero(on)
            out[jj, ok[kk]] = d[ok][kk]
            changed = changed or len(jj) > 0
        if not changed:
            return None
        return out.astype(np.float32)


#: Rigs built this process, newest last: (the map, its settings, the rig).
_RIGS: list[tuple[GridMap, tuple[float, float, tuple[int, int], int], CameraRig]] = []
#: How many rigs :func:`shared_rig` keeps (a benchmark's worker runs one map's
#: episodes one after another; a building of levels has a rig a level).
RIG_CACHE = 8


def shared_rig(grid_map: GridMap, *, fov: float, range_cells: float, size: tuple[int, int],
               cameras: int) -> CameraRig:
    """A :class:`CameraRig` of ``grid_map`` with these settings, built once per process
    and map: mounting and drawing a large building's plates takes a second or two, and
    every episode on it sees the same plates (a rig is not changed by rendering)."""
    settings = (float(fov), float(range_cells), (int(size[0]), int(size[1])), int(cameras))
    for i, (m, kept, rig) in enumerate(_RIGS):
        if m is grid_map and kept == settings:
            _RIGS.append(_RIGS.pop(i))
            return rig
    rig = CameraRig(grid_map, fov=fov, range_cells=range_cells, size=size, cameras=cameras)
    _RIGS.append((grid_map, settings, rig))
    del _RIGS[:-RIG_CACHE]
    return rig


def frame_seed(frame: CameraFrame) -> int:
    """The noise seed of a frame (0 for frames that are not rendered)."""
    return int(getattr(frame, "seed", 0)) & 0xFFFFFFFF


_NOISE: dict[str, NDArray[np.float32]] = {}


def _noise_tile(rng: np.random.Generator, ny: int, nx: int) -> NDArray[np.float32]:
    """Unit Gaussian noise for an ny x nx region: a window of one fixed tile at a place
    ``rng`` draws (as fresh as drawing it anew, for the eye and for a reader, and far
    cheaper)."""
    tile = _NOISE.get("tile")
    size = 1024
    if tile is None:
        tile = np.random.default_rng(20240607).standard_normal((size, size), dtype=np.float32)
        _NOISE["tile"] = tile
    if ny > size or nx > size:
        return rng.standard_normal((ny, nx), dtype=np.float32)
    oy = int(rng.integers(0, size - ny + 1))
    ox = int(rng.integers(0, size - nx + 1))
    return tile[oy:oy + ny, ox:ox + nx]


#: At most this many plates hanging in the open are drawn one behind another in a column.
HANG_LAYERS = 4
#: At most this many samples across a pixel's footprint on a plate.
MAX_TAPS = 8


def _sample_plate(mips: list[NDArray[np.float32]], pu: NDArray[np.float64],
                  pv: NDArray[np.float64], on: NDArray[np.bool_], d: NDArray[np.float64],
                  cos: NDArray[np.float64], f: float, scale: float) -> NDArray[np.float32]:
    """The colours of the pixels ``on`` (rows x columns) of one plate: ``pu`` (per
    column) and ``pv`` (per pixel) are where each pixel's centre falls on the plate
    (0-1), ``d`` and ``cos`` the depth (metres) and the cosine from square of each
    column, ``f`` the focal length (pixels) at ``scale``. Each pixel is the mean of the
    plate over its footprint (see the module docstring)."""
    texel_m = 1.0 / TEXELS_PER_M
    tall = d / f / texel_m  # texels a pixel, down the plate
    coc = DEFOCUS * f / scale * np.abs(1.0 / d - 1.0 / FOCUS_M) * scale  # pixels
    widen = np.sqrt(1.0 + coc ** 2)
    tall = tall * widen
    wide = tall / cos  # across the plate: foreshortened
    level = np.floor(np.log2(np.maximum(tall, 1.0))).astype(np.int64)
    level = np.clip(level, 0, len(mips) - 1)
    taps = np.clip(np.ceil(wide / np.exp2(level)), 1, MAX_TAPS).astype(np.int64)
    jj, kk = np.nonzero(on)
    tw0 = mips[0].shape[1]
    rgb = np.zeros((len(jj), 3), dtype=np.float32)
    lev, n = level[kk], taps[kk]
    for L in np.unique(lev):
        sel = np.flatnonzero(lev == L)
        tex = mips[int(L)]
        v = pv[jj[sel], kk[sel]]
        u = pu[kk[sel]]
        span = wide[kk[sel]] / tw0  # the footprint's width, in plate widths
        ns = n[sel]
        acc = np.zeros((len(sel), 3), dtype=np.float32)
        for k in range(int(ns.max())):
            use = k < ns
            off = ((k + 0.5) / np.maximum(ns, 1) - 0.5) * span
            acc[use] += _bilinear(tex, u[use] + off[use], v[use])
        rgb[sel] = acc / ns[:, None].astype(np.float32)
    return rgb


def _bilinear(tex: NDArray[np.float32], u: NDArray[np.float64], v: NDArray[np.float64]
              ) -> NDArray[np.float32]:
    """``tex`` at (``u``, ``v``) (0-1 across and down), bilinearly, clamped at its edges."""
    th, tw = tex.shape[:2]
    x = np.clip(u * tw - 0.5, 0, tw - 1)
    y = np.clip(v * th - 0.5, 0, th - 1)
    x0 = np.minimum(x.astype(np.int64), tw - 2) if tw > 1 else np.zeros(len(x), np.int64)
    y0 = np.minimum(y.astype(np.int64), th - 2) if th > 1 else np.zeros(len(y), np.int64)
    fx = (x - x0).astype(np.float32)[:, None]
    fy = (y - y0).astype(np.float32)[:, None]
    x1 = np.minimum(x0 + 1, tw - 1)
    y1 = np.minimum(y0 + 1, th - 1)
    top = tex[y0, x0] * (1 - fx) + tex[y0, x1] * fx
    bottom = tex[y1, x0] * (1 - fx) + tex[y1, x1] * fx
    out: NDArray[np.float32] = top * (1 - fy) + bottom * fy
    return out


def _mips(tex: NDArray[np.uint8]) -> list[NDArray[np.float32]]:
    """The texture and its box-filtered halvings down to a few texels."""
    levels = [tex.astype(np.float32)]
    while min(levels[-1].shape[:2]) >= 4 and len(levels) < 8:
        t = levels[-1]
        h, w = (t.shape[0] // 2) * 2, (t.shape[1] // 2) * 2
        t = t[:h, :w]
        levels.append(0.25 * (t[0::2, 0::2] + t[1::2, 0::2] + t[0::2, 1::2] + t[1::2, 1::2]))
    return levels
