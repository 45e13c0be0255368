"""``signnav map annotate``: a real floor plan (a drawn plan or a nav2/ROS SLAM map)
turned into a building with rooms, doors, numbers, signs and episodes.

:mod:`.source` reads the plan, :mod:`.scale` judges its scale, :mod:`.segment` finds its
floor, rooms and corridors, :mod:`.walk` numbers them, :mod:`.pipeline` puts it together.
"""

from __future__ import annotations

from signnav.buildings.annotate.pipeline import (
    HORIZON_PER_CELL,
    NUMBERINGS,
    AnnotateOptions,
    annotate,
    annotate_file,
)
from signnav.buildings.annotate.scale import ScaleEstimate, estimate_scale
from signnav.buildings.annotate.source import PlanSource, UnknownGrey, read_plan
from signnav.buildings.annotate.walk import Numbering

__all__ = ["HORIZON_PER_CELL", "NUMBERINGS", "AnnotateOptions", "Numbering", "PlanSource",
           "ScaleEstimate", "UnknownGrey", "annotate", "annotate_file", "estimate_scale",
           "read_plan"]
