"""Frontier cells: known free cells 4-adjacent to unknown ones (defined in
:mod:`signnav.world.frontier`, below the memory that keeps them and the planners).

Reference: B. Yamauchi, "A frontier-based approach for autonomous exploration", CIRA 1997.
"""

from signnav.world.frontier import frontier_cells, frontier_window

__all__ = ["frontier_cells", "frontier_window"]
