"""Perception: what the agent makes of its camera frames (``--perception``).

* ``truth`` (the default): the labels the simulator hands over, exact (with the camera
  sensor, every plate some camera shows, however far or oblique);
* ``ocr[:engine=rapidocr|tesseract]``: the frames are read by a real OCR engine
  (:mod:`signnav.perception.engines`) through :class:`~signnav.perception.reader.PlateReader`,
  and the labels the agent gets are what was read, each with its confidence, never the
  ground truth.

A :class:`Perception` sits between the sensor (the simulator or a robot) and the
policy: ``reset`` once an episode, then ``perceive(obs)`` each step returns the
observation the policy sees. ``ocr`` also says from how far it reads a plate:
``read_from``, (nearest, farthest) in cells (:func:`reading_band`), so that a method
whose search ends without the goal read can go and stand where a door's plate is read
(:class:`~signnav.policies.parts.DoorLookout`); ``truth`` reads whatever is in view and
says nothing.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Literal, Protocol

from signnav.agent.memory import AgentMemory
from signnav.errors import ConfigError
from signnav.options import option
from signnav.perception.candidates import PLATE_Z_M
from signnav.perception.engines import ENGINES, make_engine
from signnav.perception.reader import MIN_LINE_PX, PlateReader, Reading
from signnav.registry import Registry
from signnav.world.camera import CameraFrame

__all__ = [
    "PERCEPTIONS",
    "OcrOptions",
    "OcrPerception",
    "Perception",
    "PerceptionSpec",
    "TruthPerception",
    "make_perception",
    "parse_perception",
    "reading_band",
]

LOG = logging.getLogger(__name__)

#: The smallest text a door plate is set in that the reader is meant to read (metres,
#: a glyph's height): the simulator's styles set 7-9 cm, as signage guidance asks for
#: text read from a few metres.
PLATE_TEXT_M = 0.07


def reading_band(frame: CameraFrame) -> tuple[float, float]:
    """(nearest, farthest) distance, in cells, from which a camera like ``frame``'s reads
    a plate square in front of it: near enough that text :data:`PLATE_TEXT_M` tall shows
    :data:`~signnav.perception.reader.MIN_LINE_PX` tall, far enough that a plate hanging
    as high as plates hang (:data:`~signnav.perception.candidates.PLATE_Z_M`) shows whole
    in the picture's height (no nearer than a cell)."""
    focal = frame.focal
    vertical = float(frame.height) / 2 / focal  # the tangent of half the vertical field
    near_m = max(0.0, PLATE_Z_M[1] - float(frame.z_m)) / vertical
    far_m = min(float(frame.range_m), focal * PLATE_TEXT_M / MIN_LINE_PX)
    cell = float(frame.cell_m)
    return max(1.0, near_m / cell), far_m / cell


@dataclass(frozen=True, slots=True, kw_only=True)
class PerceptionSpec:
    """``truth`` or ``ocr`` with an engine; ``str(spec)`` is its canonical text."""

    kind: Literal["truth", "ocr"] = "truth"
    engine: str = "rapidocr"

    def __str__(self) -> str:
        return "truth" if self.kind == "truth" else f"ocr:engine={self.engine}"


@dataclass(frozen=True, slots=True, kw_only=True)
class OcrOptions:
    """Options of ``ocr``.

    Attributes:
        engine: The OCR engine that reads the frames (:data:`~signnav.perception.engines.ENGINES`).
    """

    engine: str = option("rapidocr", doc="the OCR engine that reads the frames")


def _ocr(options: OcrOptions) -> PerceptionSpec:
    ENGINES.get(options.engine)  # an unknown engine lists the valid ones
    return PerceptionSpec(kind="ocr", engine=options.engine)


#: What the agent makes of its camera frames, one registration each (``--perception``).
PERCEPTIONS: Registry[Callable[[Any], PerceptionSpec]] = Registry("perception")
PERCEPTIONS.add("truth", lambda options: PerceptionSpec(),
                summary="the labels the simulator hands over, exact (the default)")
PERCEPTIONS.add("ocr", _ocr, config=OcrOptions,
                summary="the camera frames read by an OCR engine; needs --sensor camera")


def parse_perception(spec: str | PerceptionSpec | None) -> PerceptionSpec:
    """``truth``, ``ocr`` or ``ocr:engine=NAME`` as a :class:`PerceptionSpec`."""
    if spec is None:
        return PerceptionSpec()
    if isinstance(spec, PerceptionSpec):
        return spec
    parsed = PERCEPTIONS.parse(str(spec).strip())
    return PERCEPTIONS.get(parsed.name)(parsed.config)


class Perception(Protocol):
    """Turns what the sensor gives into what the policy sees."""

    spec: PerceptionSpec

    def reset(self, shape: tuple[int, int]) -> None: ...

    def perceive(self, obs: dict[str, Any]) -> dict[str, Any]: ...

    def stats(self) -> dict[str, Any]: ...


class TruthPerception:
    """The simulator's labels as they are."""

    spec = PerceptionSpec()

    def reset(self, shape: tuple[int, int]) -> None:
        return None

    def perceive(self, obs: dict[str, Any]) -> dict[str, Any]:
        return obs

    def stats(self) -> dict[str, Any]:
        return {}


class OcrPerception:
    """Labels read off the camera frames by an OCR engine (see the module docstring).

    A frame the reader cannot use (empty, black, all glare) and a step with no frames
    are skipped and logged, never an error: a running deployment goes on without them.
    """

    def __init__(self, spec: PerceptionSpec) -> None:
        self.spec = spec
        self.reader = PlateReader(make_engine(spec.engine))
        self._seen = AgentMemory((1, 1))
        #: Every reading of the episode, in order (for pictures and the benchmarks).
        self.readings: list[Reading] = []
        self.last: list[Reading] = []
        self.skipped_steps = 0

    def reset(self, shape: tuple[int, int]) -> None:
        self.reader.reset()
        self._seen = AgentMemory(shape)
        self.readings = []
        self.last = []
        self.skipped_steps = 0

    def perceive(self, obs: dict[str, Any]) -> dict[str, Any]:
        out = {k: v for k, v in obs.items() if k != "labels"}
        out["labels"] = ()
        self._seen.update(out)
        frames = obs.get("frames")
        if not frames:
            self.skipped_steps += 1
            LOG.warning("no camera frames this step: nothing read")
            self.last = []
            return out
        skipped = len(self.reader.stats.skipped_frames)
        self.last = self.reader.read(frames, self._seen.kinds)
        for why in self.reader.stats.skipped_frames[skipped:]:
            LOG.warning("skipped a reading: %s", why)
        self.readings.extend(self.last)
        out["labels"] = tuple(r.as_label() for r in self.last)
        out["read_from"] = reading_band(frames[0])
        return out

    def stats(self) -> dict[str, Any]:
        return {**self.reader.stats.to_dict(), "skipped_steps": self.skipped_steps,
                "skipped_frames": len(self.reader.stats.skipped_frames)}


def make_perception(spec: str | PerceptionSpec | None, *,
                    sensor: Mapping[str, Any] | Any = None) -> Perception:
    """The perception ``spec`` names; ``ocr`` needs frames, so the camera sensor."""
    parsed = parse_perception(spec)
    if parsed.kind == "truth":
        return TruthPerception()
    if sensor is not None and not getattr(sensor, "camera", False):
        raise ConfigError(f"--perception {parsed} reads camera frames: use it with "
                          f"--sensor camera (got --sensor {sensor})")
    return OcrPerception(parsed)
