"""Drawing a building's fixed episodes: realistic starts, goals far enough to explore for.

Starts are the lobby (elevators), junctions and wing ends, or a corridor cell; goals are
rooms whose shortest path from the start is at least ``min_fraction`` of the map's
diameter and longer than the view radius (so the goal is never in sight at the start).
"""

from __future__ import annotations

import numpy as np

from signnav.buildings.layouts import Plan
from signnav.errors import ConfigError
from signnav.planning.bfs import bfs_distances
from signnav.world.cells import Cell
from signnav.world.episodes import Episode, EpisodeSet
from signnav.world.grid import GridMap, reach_groups

__all__ = ["diameter", "draw_episodes"]

_COMMANDS = ("Go to room {}", "Navigate to room {}", "Find room {}", "Take me to room {}")


def diameter(free: np.ndarray, start: Cell) -> int:
    """Longest shortest path within ``start``'s component (double-sweep lower bound)."""
    d = bfs_distances(free, [start])
    far = np.unravel_index(int(d.argmax()), d.shape)
    d2 = bfs_distances(free, [(int(far[0]), int(far[1]))])
    return int(d2.max())


def draw_episodes(grid_map: GridMap, plan: Plan, *, count: int, seed: int,
                  min_fraction: float, corridor: np.ndarray | None = None) -> EpisodeSet:
    """``count`` episodes; corridor starts are drawn from ``corridor`` (default: the cells
    of the plan's segments), as an annotated floor plan has no segments."""
    rng = np.random.default_rng(seed)
    free = grid_map.free
    start0 = plan.lobby
    reach = bfs_distances(free, [start0]) >= 0
    diam = diameter(free, start0)
    view = grid_map.defaults.view or 3
    min_len = max(min_fraction * diam, view // 2 + 2)
    if corridor is None:
        corridor = np.zeros(free.shape, dtype=bool)
        for seg in plan.segments:
            r = seg.rect
            corridor[r.r0:r.r1, r.c0:r.c1] = True
    corridor = corridor & free & reach
    corridor_cells = [(int(r), int(c)) for r, c in np.argwhere(corridor)]
    landmarks = [c for c in (start0, *plan.sign_sites, *plan.starts) if free[c] and reach[c]]
    rooms = sorted(grid_map.rooms)
    room_reach, bounds = reach_groups(free, [grid_map.rooms[room] for room in rooms])
    has = bounds[1:] > bounds[:-1]
    prefixed = all("-" in r for r in rooms)
    used: set[str] = set()
    episodes: list[Episode] = []
    for i in range(count * 50):
        if len(episodes) == count:
            break
        kind = i % 3 if i < count else int(rng.integers(3))
        if kind == 0:
            start = start0
        elif kind == 1:
            start = landmarks[int(rng.integers(len(landmarks)))]
        else:
            start = corridor_cells[int(rng.integers(len(corridor_cells)))]
        d = bfs_distances(free, [start]).ravel()[room_reach].astype(np.float64)
        d[d < 0] = np.inf
        nearest = np.full(len(rooms), np.inf)  # each room's path length from the start
        if has.any():
            nearest[has] = np.minimum.reduceat(d, bounds[:-1][has])
        far = [room for room, n in zip(rooms, nearest, strict=True)
               if room not in used and np.isfinite(n) and n >= min_len]
        if not far:
            continue
        goal = far[int(rng.integers(len(far)))]
        used.add(goal)
        said = goal.rsplit("-", 1)[-1] if prefixed and rng.random() < 0.5 else goal
        command = _COMMANDS[int(rng.integers(len(_COMMANDS)))].format(said)
        episodes.append(Episode(start=start, goal=said, command=command))
    if len(episodes) < count:
        raise ConfigError(f"map {grid_map.name!r}: only {len(episodes)} of {count} episodes "
                          f"have a goal at least {min_len:.0f} steps away (each a room of "
                          "its own); lower min_fraction or draw fewer episodes")
    return EpisodeSet(episodes, map=grid_map.name)
