"""How long `map annotate` takes on a 3000 x 1200 pixel plan (issue 22: <= 10 s).

The plan is drawn (:mod:`signnav.buildings.annotate.drawn`): two rows of offices along a
corridor, a wing with offices, wards with wide openings, at 0.045 m a pixel, then padded
to 3000 x 1200 pixels; its scale is estimated, not given. Prints the median of
``--repeat`` runs (each run in this process, after one warm-up).

    python benchmarks/annotate_speed.py [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
from PIL import Image

from signnav.buildings.annotate import AnnotateOptions, annotate_file
from signnav.buildings.annotate.drawn import draw_plan


def plan_image(width: int = 3000, height: int = 1200) -> np.ndarray:
    drawn = draw_plan(pixel_m=0.045, rooms_a_side=22, wing=True, wards=3).image
    h, w = drawn.shape
    canvas = np.full((height, width), 255, dtype=np.uint8)
    canvas[:min(h, height), :min(w, width)] = drawn[:height, :width]
    return canvas


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "plan.png"
        img = plan_image()
        Image.fromarray(img).save(path)
        options = AnnotateOptions(episodes=10)
        annotate_file(path, options)  # warm-up (imports, caches)
        times = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            b = annotate_file(path, options)
            times.append(time.perf_counter() - t0)
    scale = b.map.meta["generator"]["scale"]["estimated"]
    print(f"{img.shape[1]} x {img.shape[0]} px plan: {len(b.map.rooms)} rooms, scale "
          f"estimated {scale:.4f} m a pixel (drawn at 0.045); annotate median "
          f"{statistics.median(times):.2f} s over {args.repeat} runs "
          f"({', '.join(f'{t:.2f}' for t in times)})")


if __name__ == "__main__":
    main()
