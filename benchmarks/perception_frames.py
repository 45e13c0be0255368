"""Example camera frames with what the OCR pipeline found and read drawn on them.

Renders the four cameras of an agent standing in a built-in building, reads them with
the product's pipeline, and draws each candidate's box (green when read, grey when not
worth reading) with the text read and its confidence:

    .venv/bin/python benchmarks/perception_frames.py --env large-offices --at 15,33 \\
        --heading right --out docs/pictures/camera-large-offices.png
"""

from __future__ import annotations

import argparse

import numpy as np
from PIL import Image, ImageDraw

from signnav.buildings.catalog import load_env
from signnav.perception.candidates import find_candidates
from signnav.perception.engines import make_engine
from signnav.perception.reader import PlateReader
from signnav.world.camera import CameraRig
from signnav.world.cells import Action
from signnav.world.observation import parse_sensor


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--env", default="large-offices")
    ap.add_argument("--at", default="15,33")
    ap.add_argument("--heading", default="right")
    ap.add_argument("--sensor", default="camera")
    ap.add_argument("--engine", default="rapidocr")
    ap.add_argument("--out", default="docs/pictures/camera-large-offices.png")
    args = ap.parse_args()
    grid_map = load_env(args.env)
    spec = parse_sensor(args.sensor)
    rig = CameraRig(grid_map, fov=spec.fov, range_cells=spec.range, size=spec.size,
                    cameras=spec.cameras)
    r, c = (int(v) for v in args.at.split(","))
    frames = rig.frames((r, c), Action[args.heading.upper()])
    reader = PlateReader(make_engine(args.engine))
    readings = reader.read(frames, grid_map.kinds)
    tiles = []
    for frame in frames:
        img = Image.fromarray(frame.image)
        draw = ImageDraw.Draw(img)
        read_boxes = {rd.box: rd for rd in readings if rd.camera == frame.camera}
        for cand in find_candidates(frame):
            rd = read_boxes.get(cand.box)
            colour = (0, 200, 0) if rd else (150, 150, 150)
            draw.rectangle(cand.box, outline=colour, width=3)
            if rd:
                label = f"{rd.room or rd.sign} ({rd.confidence:.2f})"
                draw.text((cand.box[0], max(0, cand.box[1] - 14)), label, fill=(0, 160, 0))
        draw.text((8, 8), f"camera {frame.camera}", fill=(255, 255, 0))
        tiles.append(np.asarray(img))
    top = np.concatenate(tiles[:2], axis=1)
    bottom = np.concatenate(tiles[2:4], axis=1) if len(tiles) >= 4 else np.zeros_like(top)
    Image.fromarray(np.concatenate([top, bottom], axis=0)).resize(
        (top.shape[1] // 2, top.shape[0])).save(args.out)
    for rd in readings:
        print(f"camera {rd.camera}: {rd.text!r} -> room={rd.room} sign={rd.sign} "
              f"conf={rd.confidence:.2f} at {list(rd.cell)} ({rd.distance_m:.1f} m, "
              f"{rd.angle_deg:.0f} deg)")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
