"""Milliseconds per decision step in a building of levels: 4 floors of 250 x 250 cells.

Run from the repository root (serially, in this process)::

    .venv/bin/python benchmarks/multifloor_speed.py
    .venv/bin/python benchmarks/multifloor_speed.py --methods frontier,ours,signnav --episodes 6
    .venv/bin/python benchmarks/multifloor_speed.py --floors 4 --size 250 --json speed.json

The building is generated (:mod:`signnav.buildings.multifloor`): an H-shaped floor plate
stretched to ``size`` x ``size``, repeated on ``floors`` floors, a lift at the lobby and
stairs at two wing ends, rooms numbered in the thousands (4205 = floor 4, wing 2), signs
at a share of the junctions, a quarter of the floors unsigned. ``ms/step`` is the median
over episodes of the policy's decision time per step as
:func:`signnav.evaluation.runner.run_episode` measures it (the simulator's step is not in
it), the issue's target being at most 2 ms for ``signnav``.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time

from signnav.buildings.multifloor import MultiFloorRecipe, generate_multifloor
from signnav.evaluation.runner import run_episode


def recipe(size: int, floors: int, episodes: int) -> MultiFloorRecipe:
    """The benchmark's building: an H of ``size`` x ``size`` on ``floors`` floors."""
    west = max(6, size // 10)
    return MultiFloorRecipe.model_validate({
        "format": "signnav-multifloor/1",
        "name": f"tower-{floors}x{size}",
        "title": f"H-Shape tower, {floors} floors of {size} x {size}",
        "size": [size, size],
        "seed": 2424,
        "floors": {"count": floors},
        "layout": {"kind": "h", "params": {"west": west, "east": size - west - 4,
                                           "bar": size // 2 - 2, "width": 4,
                                           "lobby_half": [3, 6]}},
        "rooms": {"depth": max(6, size // 12), "min_depth": 5, "width": [7, 10]},
        "numbering": {"scheme": "thousands"},
        "cores": {"lift": {"cost": 5}, "stairs": {"cost": 12, "at": [2, 3]}},
        "signs": {"density": 0.7, "unsigned": 0.25},
        "defaults": {"view": 31, "horizon": 40 * size},
        "episodes": {"count": episodes, "seed": 24, "min_fraction": 0.25},
    })


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", type=int, default=250)
    ap.add_argument("--floors", type=int, default=4)
    ap.add_argument("--episodes", type=int, default=6)
    ap.add_argument("--methods", default="frontier,ours,signnav,oracle")
    ap.add_argument("--json", default=None, help="Also write the rows as JSON here.")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    building = generate_multifloor(recipe(args.size, args.floors, args.episodes))
    built_s = time.perf_counter() - t0
    print(f"{building.map.name}: {len(building.map.levels)} floors of "
          f"{building.map.shape[0]} x {building.map.shape[1]}, {len(building.map.rooms)} rooms, "
          f"{len(building.map.links)} links; built in {built_s:.1f} s "
          f"({platform.python_version()}, {platform.machine()})")
    rows = []
    print(f"{'method':10} {'ms/step':>8} {'steps':>7} {'SR':>5} {'SPL':>5} {'s/episode':>10}")
    for method in args.methods.split(","):
        ms, steps, spl, ok, wall = [], [], [], [], []
        for i, ep in enumerate(building.episodes.episodes):
            t = time.perf_counter()
            rec = run_episode(building.map, ep, method=method, index=i, keep_path=False)
            wall.append(time.perf_counter() - t)
            ms.append(rec.ms_per_step)
            steps.append(rec.steps)
            spl.append(rec.spl)
            ok.append(1.0 if rec.success else 0.0)
        row = {"method": method, "ms_per_step_median": round(statistics.median(ms), 3),
               "steps_median": statistics.median(steps), "sr": statistics.mean(ok),
               "spl": round(statistics.mean(spl), 3),
               "episode_s_median": round(statistics.median(wall), 2)}
        rows.append(row)
        print(f"{method:10} {row['ms_per_step_median']:8.3f} {row['steps_median']:7.0f} "
              f"{row['sr']:5.2f} {row['spl']:5.2f} {row['episode_s_median']:10.2f}", flush=True)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"building": building.map.name, "floors": args.floors, "size": args.size,
                       "rows": rows}, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
