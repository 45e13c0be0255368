"""Planners as pure functions: A*, breadth-first search, frontiers."""

from signnav.planning.astar import astar, astar_reference
from signnav.planning.bfs import BfsResult, bfs, bfs_distances, nearest_path, shortest_length
from signnav.planning.frontier import frontier_cells

__all__ = [
    "BfsResult",
    "astar",
    "astar_reference",
    "bfs",
    "bfs_distances",
    "frontier_cells",
    "nearest_path",
    "shortest_length",
]
