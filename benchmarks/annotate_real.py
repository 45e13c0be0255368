"""Issue 22's per-plan table: `map annotate` on the real plans of ``../shared/maps/``.

For each plan (the Willow Garage SLAM map, the AWS hospital SLAM map, the Stage hospital
drawing, GPL-2.0 and read from there), annotated with default options (the Stage drawing
without ``--pixel``: its scale is estimated), prints

* rooms found, and how many of them have a door with a number on it;
* free floor of the plan that is not connected to the building's main part (m2, and in
  cells of the final grid), which the annotation removes, and the unreachable free cells
  ``signnav map check`` finds afterwards;
* the estimated scale against the stated one (0.1, 0.05 and 0.045 m a pixel: the Stage
  world file gives its bitmap 140 m x 60 m);
* rooms outside the building. The building's footprint is judged apart from the
  annotation: the walls closed over gaps up to two entrances wide (a disc of radius
  ``ENTRANCE_M``) and their holes filled; a room is outside when more than half its floor
  lies off that footprint. A SLAM map's walls are open where the laser never saw them
  (Willow's outer corridors have one wall): when the footprint holds less than 90% of the
  annotated floor, the count means nothing and is shown as ``-`` (judge the picture);
* seconds to annotate (this process, after imports).

    python benchmarks/annotate_real.py [--maps ../shared/maps] [--out DIR]

With ``--out`` the annotated maps are written there too (``NAME.yaml``), for
``signnav map render NAME.yaml --rooms`` and ``signnav bench --env NAME.yaml``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
from scipy import ndimage

from signnav.buildings.annotate import AnnotateOptions, read_plan
from signnav.buildings.annotate.pipeline import _floor_grid, _scale, annotate
from signnav.buildings.annotate.segment import ENTRANCE_M
from signnav.buildings.checks import check_floor
from signnav.world.cells import CellKind
from signnav.world.mapfile import save_map

ROOT = Path(__file__).resolve().parents[1]
#: (name, path under the maps folder, the scale its source states, m a pixel)
PLANS = [("willow", "nav2/willow-2010-02-18-0.10.yaml", 0.1),
         ("hospital-aws", "real/hospital-aws.yaml", 0.05),
         ("hospital-stage", "real/hospital-stage.png", 0.045)]


def footprint(wall: np.ndarray, pixel_m: float) -> np.ndarray:
    """The pixels inside the building: walls closed over gaps up to two entrances wide,
    filled."""
    r = max(1, round(ENTRANCE_M / pixel_m))
    disc = np.hypot(*np.ogrid[-r:r + 1, -r:r + 1]) <= r
    pad = np.pad(wall, r + 1)
    closed = ndimage.binary_closing(pad, disc)[r + 1:-r - 1, r + 1:-r - 1]
    filled: np.ndarray = ndimage.binary_fill_holes(closed)
    return filled


def measure(name: str, path: Path, stated: float, out: Path | None) -> dict[str, object]:
    options = AnnotateOptions()
    source = read_plan(path)
    t0 = time.perf_counter()
    building = annotate(source, options, name=name)
    seconds = time.perf_counter() - t0
    m = building.map
    gen = m.meta["generator"]
    pixel_m = float(gen["pixel_m"])
    # the grid's place in the plan, as annotate found it (same inputs, same result)
    _used, _est, _notes = _scale(source, options.door_width)
    grid, _dropped = _floor_grid(source, pixel_m, options)
    f = grid.factor
    assert m.kinds.shape == grid.free.shape
    inside = footprint(source.wall, pixel_m)
    h, w = inside.shape

    def share_inside(mask: np.ndarray) -> float:
        cells = np.argwhere(mask)
        ys = np.clip(grid.top + cells[:, 0] * f + f // 2, 0, h - 1)
        xs = np.clip(grid.left + cells[:, 1] * f + f // 2, 0, w - 1)
        return float(inside[ys, xs].mean()) if len(cells) else 1.0

    floor = m.kinds != CellKind.WALL
    covered = share_inside(floor)
    rooms_out: int | None = None
    if covered >= 0.9:
        rooms_out = sum(1 for r in range(1, int(grid.rooms.max()) + 1)
                        if ((grid.rooms == r) & floor).any()
                        and share_inside((grid.rooms == r) & floor) < 0.5)
    cell_m2 = (pixel_m * f) ** 2
    dropped = gen["dropped_m2"]
    cut_m2 = float(dropped["detached"]) + float(dropped["cut off"])
    report = check_floor(m)
    segmented = sum(1 for r in range(1, int(grid.rooms.max()) + 1) if (grid.rooms == r).any())
    doors = {lab.room for cell, lab in m.labels.items()
             if lab.room is not None and m.kinds[cell] == CellKind.DOOR}
    est = gen["scale"]["estimated"]
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        save_map(m, out / f"{name}.yaml")
    return {"plan": name, "rooms": len(m.rooms), "numbered": len(doors),
            "segmented": segmented, "problems": report.problems(), "cut_m2": cut_m2,
            "cut_cells": cut_m2 / cell_m2,
            "outside_m2": float(dropped["outside"]), "unreachable": report.unreachable,
            "stated": stated, "estimated": est,
            "error": None if est is None else est / stated - 1.0,
            "rooms_outside": rooms_out, "covered": covered, "seconds": seconds,
            "grid": f"{m.kinds.shape[0]} x {m.kinds.shape[1]}"}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", type=Path, default=ROOT.parent / "shared" / "maps")
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    print("| plan | grid | rooms segmented / numbered (a door with its id) | floor not "
          "connected, removed (m2 / final cells) | unreachable cells after (`map check`) | "
          "scale stated / estimated | rooms outside (floor in the footprint) | annotate (s) |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    problems = []
    for name, rel, stated in PLANS:
        path = args.maps / rel
        if not path.is_file():
            print(f"| {name} | not at {path} |")
            continue
        r = measure(name, path, stated, args.out)
        err = "-" if r["error"] is None else f"{r['error']:+.0%}"
        outside = "-" if r["rooms_outside"] is None else r["rooms_outside"]
        print(f"| {r['plan']} | {r['grid']} | {r['segmented']} / {r['numbered']} | "
              f"{r['cut_m2']:.0f} / {r['cut_cells']:.0f} | {r['unreachable']} | "
              f"{r['stated']:g} / {r['estimated']:.3g} ({err}) | {outside} "
              f"({r['covered']:.0%}) | "
              f"{r['seconds']:.1f} |", flush=True)
        problems += [f"{name}: {p}" for p in r["problems"]]  # type: ignore[attr-defined]
    for line in problems:
        print(f"map check: {line}")


if __name__ == "__main__":
    main()
