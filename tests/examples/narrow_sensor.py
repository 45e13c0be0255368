"""An example sensor, ``narrow``: a cone of the window, narrower and shorter than the
default one, under a name of its own. A sensor's factory turns its options into a
:class:`~signnav.world.observation.SensorSpec` (docs/extending.md)."""

from __future__ import annotations

from dataclasses import dataclass

from signnav.options import check_fields, option
from signnav.world.observation import SENSORS, SensorSpec


@dataclass(frozen=True, slots=True, kw_only=True)
class NarrowOptions:
    """Options of the ``narrow`` sensor.

    Attributes:
        fov: The cone's full angle, degrees.
    """

    fov: float = option(60.0, gt=0, le=120)

    def __post_init__(self) -> None:
        check_fields(self)


def make_narrow(options: NarrowOptions) -> SensorSpec:
    return SensorSpec(kind="cone", fov=options.fov, range=6.0)


SENSORS.add("narrow", make_narrow, config=NarrowOptions,
            summary="a 60-degree cone that sees 6 cells (an example)")
