"""A larger pool to tune on: 15 new episodes on every tune-side building (the seven
built-ins, the generalisation suite's `tune` split and the six plans of
`imported_tuning.py`), 555 episodes, with fixed seeds.

The shipped sets have 5 to 10 episodes a building, and one episode can move a family's
SPL by 0.1: mechanisms that scored +-0.03 on them were within noise. This pool draws
more episodes on the same buildings (no `test` building is touched): a start anywhere in
the reachable free space, a goal room at least 0.3 of the building's diameter away. Use
it, with the shipped sets, to tell a gain from noise before looking at `test`.

    .venv/bin/python benchmarks/tune_pool.py [--methods frontier,ours,signnav] [--llm rules]
"""

from __future__ import annotations

import statistics
import sys
from concurrent.futures import ProcessPoolExecutor
from functools import cache
from pathlib import Path

import numpy as np

from signnav.buildings.episodes import diameter
from signnav.evaluation.suite import load_spec, suite_envs
from signnav.planning.bfs import bfs
from signnav.world.episodes import Episode, EpisodeSet
from signnav.world.grid import GridMap

sys.path.insert(0, str(Path(__file__).resolve().parent))
from imported_tuning import PLANS, arguments, building, score

EPISODES = 15
SEED = 5000


def draw(grid_map: GridMap, start0: tuple[int, int], count: int, seed: int) -> EpisodeSet:
    """``count`` episodes: a start anywhere reachable from ``start0``, a goal room (each
    once) at least 0.3 of the diameter away by the shortest path."""
    rng = np.random.default_rng(seed)
    free = grid_map.free
    reach = bfs(free, [start0]).dist >= 0
    cells = np.argwhere(reach & free)
    far_enough = 0.3 * diameter(free, start0)
    rooms = sorted(grid_map.rooms)
    rows, cols = free.shape
    used: set[str] = set()
    episodes: list[Episode] = []
    for _ in range(count * 40):
        if len(episodes) == count:
            break
        r0, c0 = cells[rng.integers(len(cells))]
        start = (int(r0), int(c0))
        dist = bfs(free, [start]).dist
        far = []
        for room in rooms:
            if room in used:
                continue
            near = [dist[r + dr, c + dc] for r, c in grid_map.rooms[room]
                    for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1))
                    if 0 <= r + dr < rows and 0 <= c + dc < cols and dist[r + dr, c + dc] >= 0]
            if near and min(near) >= far_enough:
                far.append(room)
        if not far:
            continue
        goal = far[int(rng.integers(len(far)))]
        used.add(goal)
        episodes.append(Episode(start=start, goal=goal, command=f"Go to room {goal}"))
    return EpisodeSet(episodes, map=grid_map.name)


@cache
def buildings() -> list[tuple[str, str]]:
    """(key, group) of every building of the pool."""
    out = [(f"paper:{e.name}", "the seven") for e in suite_envs("paper")]
    out += [(f"tune:{e.name}", e.group) for e in suite_envs("generalisation", split="tune")]
    out += [(f"plans:{p[0]}", "imported plans") for p in PLANS]
    return out


def pool_building(key: str) -> tuple[GridMap, EpisodeSet]:
    """The map and the pool's episodes of building ``key``."""
    index = [k for k, _ in buildings()].index(key)
    kind, name = key.split(":", 1)
    if kind == "plans":
        b = building(next(i for i, p in enumerate(PLANS) if p[0] == name))
        grid_map, shipped = b.map, b.episodes
    else:
        specs = suite_envs("paper") if kind == "paper" else \
            suite_envs("generalisation", split="tune")
        grid_map, shipped = load_spec(next(e for e in specs if e.name == name))
    return grid_map, draw(grid_map, shipped.episodes[0].start, EPISODES, SEED + index)


def run(job: tuple[str, str, str]) -> tuple[str, str, list[float], list[bool]]:
    key, method, llm = job
    grid_map, episodes = pool_building(key)
    return (key, method, *score(grid_map, episodes, method, llm))


def main() -> None:
    args = arguments(__doc__)
    methods = args.methods.split(",")
    groups = dict(buildings())
    jobs = [(key, m, args.llm) for m in methods for key in groups]
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(pool.map(run, jobs))
    order = list(dict.fromkeys(groups.values()))
    print(f"SPL on the tune pool ({EPISODES} new episodes a tune-side building), --llm {args.llm}")
    print("| group | " + " | ".join(methods) + " |")
    print("|---|" + "---:|" * len(methods))
    for group in order:
        cells = [statistics.fmean(s for k, m2, spls, _ in results if m2 == m
                                  and groups[k] == group for s in spls) for m in methods]
        print(f"| {group} | " + " | ".join(f"{c:.3f}" for c in cells) + " |")
    tune = [statistics.fmean(s for k, m2, spls, _ in results if m2 == m
                             and groups[k] not in ("the seven", "imported plans") for s in spls)
            for m in methods]
    print("| tune split, all families | " + " | ".join(f"{c:.3f}" for c in tune) + " |")
    alls = [[s for _, m2, spls, _ in results if m2 == m for s in spls] for m in methods]
    srs = [[w for _, m2, _, wins in results if m2 == m for w in wins] for m in methods]
    print("| all (SR) | " + " | ".join(f"{statistics.fmean(a):.3f} ({statistics.fmean(w):.3f})"
                                     for a, w in zip(alls, srs, strict=True)) + " |")


if __name__ == "__main__":
    main()
