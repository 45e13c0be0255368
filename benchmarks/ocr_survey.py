"""Where the camera reader loses to the labels handed over: every plate of a building,
from how many free cells ``truth`` hands it over and from how many a fresh reader reads it.

For every free cell of each ``--env``: the four 1280 x 720 cameras (the default rig) at
the cell's centre; the labels some camera shows (``--perception truth``), and what a
fresh :class:`~signnav.perception.reader.PlateReader` (rapidocr, the whole map's cell
kinds known, as a lidar that has seen it all) reads and where it places it. Prints per
label the count of cells each way (and the first few cells it is read from), then every
reading that is wrong: an id at a cell whose label is another (misread or misplaced; a
sign placed at a free cell that carries none, as a sign on the wall beside a corridor's
mouth is, one cell off its own). A survey, not an episode: it shows plates never
readable, misread ids and misplaced readings, building by building::

    .venv/bin/python benchmarks/ocr_survey.py --env small-h-shape --env small-plaza
"""

from __future__ import annotations

import argparse
import collections

import numpy as np


def survey(env: str) -> None:
    from signnav.buildings.catalog import load_env
    from signnav.perception.engines import make_engine
    from signnav.perception.reader import PlateReader
    from signnav.world.camera import CameraRig
    from signnav.world.cells import Action

    m = load_env(env)
    rig = CameraRig(m, fov=90, range_cells=16, size=(1280, 720), cameras=4)
    engine = make_engine("rapidocr")
    shown: dict[tuple[tuple[int, int], str], set[tuple[int, int]]] = collections.defaultdict(set)
    read: dict[tuple[tuple[int, int], str], set[tuple[int, int]]] = collections.defaultdict(set)
    wrong = []
    for r, c in zip(*np.nonzero(m.free), strict=True):
        cell = (int(r), int(c))
        frames = rig.frames(cell, Action.UP)
        for item in rig.labels_seen(frames):
            where = np.asarray(item["cell"])
            at = (int(where[0]), int(where[1]))
            for kind in ("room", "sign"):
                if item[kind]:
                    shown[(at, kind)].add(cell)
        for reading in PlateReader(engine).read(frames, m.kinds):
            label = m.labels.get(reading.cell)
            kind = "room" if reading.room else "sign"
            ok = label is not None and (label.room == reading.room if reading.room
                                        else label.sign is not None)
            if ok:
                read[(reading.cell, kind)].add(cell)
            else:
                wrong.append((cell, reading))
    print(env)
    for key in sorted(shown):
        label = m.labels[key[0]]
        text = (label.room if key[1] == "room" else label.sign) or ""
        cells = sorted(read[key])
        print(f"  {key[1]:4s} {key[0]!s:9s} {text[:44]:44s} shown from {len(shown[key]):2d} "
              f"cells, read from {len(cells):2d} {cells[:5]}")
    print(f"  wrong readings: {len(wrong)}")
    for cell, reading in wrong:
        really = [c for c, lab in m.labels.items() if reading.room and lab.room == reading.room]
        print(f"    from {cell}: {(reading.room or reading.sign or '')[:40]!r} placed at "
              f"{reading.cell}, its label at {really or 'none'} ({reading.distance_m:.1f} m, "
              f"{reading.angle_deg:.0f} deg, confidence {reading.confidence:.2f})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", action="append", help="repeatable (default: the three "
                        "small buildings)")
    args = parser.parse_args()
    for env in args.env or ["small-hallways", "small-h-shape", "small-plaza"]:
        survey(env)


if __name__ == "__main__":
    main()
