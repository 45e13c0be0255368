"""Episode animations: the seen grid and the belief at each kept step, as a GIF or MP4.

Frames are drawn with numpy (:mod:`signnav.visualisation.raster`) and captioned with
Pillow, so a long episode takes seconds; :meth:`EpisodeCapture.select` bounds the frame
count. GIFs are written with ``imageio`` (the ``pictures`` extra), MP4s also need
``imageio-ffmpeg``.
"""

from __future__ import annotations

import textwrap
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError
from signnav.visualisation.capture import Frame
from signnav.visualisation.raster import belief_rgb, colormap_lut, seen_rgb

__all__ = ["ANIMATION_SUFFIXES", "check_animation_path", "compose_frame", "render_animation"]

ANIMATION_SUFFIXES = (".gif", ".mp4")
_CAPTION_H = 34
_GAP = 4


def check_animation_path(out: str | Path) -> Path:
    """``out`` if its suffix is one we write and its writer is installed; else a one-line
    error saying what to do."""
    path = Path(out)
    suffix = path.suffix.lower()
    if suffix not in ANIMATION_SUFFIXES:
        raise ConfigError(f"--animation must end in {' or '.join(ANIMATION_SUFFIXES)}, "
                          f"got {str(out)!r}")
    try:
        import imageio  # noqa: F401
    except ImportError:
        raise ConfigError("animations need imageio: pip install 'signnav[pictures]'") from None
    if suffix == ".mp4":
        try:
            import imageio_ffmpeg  # noqa: F401
        except ImportError:
            raise ConfigError("MP4 animations need imageio-ffmpeg: pip install "
                              "'signnav[pictures]' (or write a .gif)") from None
    return path


def _scale(shape: tuple[int, int], side_by_side: bool, target: int) -> int:
    rows, cols = shape
    long_cells = max(rows, 2 * cols) if side_by_side else max(2 * rows, cols)
    return int(np.clip(target // max(long_cells, 1), 1, 12))


def compose_frame(frame: Frame, *, total: int, title: str, scale: int, side_by_side: bool,
                  belief: bool, lut: NDArray[np.uint8]) -> NDArray[np.uint8]:
    """One animation frame: a caption over the seen grid and the belief."""
    from PIL import Image, ImageDraw, ImageFont

    seen = seen_rgb(frame, scale)
    panels = [seen]
    if belief:
        grid = frame.grid if frame.grid is not None else np.zeros(frame.occupancy.shape)
        panels.append(belief_rgb(grid, scale, lut=lut))
    h, w = seen.shape[:2]
    if side_by_side:
        body = np.full((h, w * len(panels) + _GAP * (len(panels) - 1), 3), 255, np.uint8)
        for i, p in enumerate(panels):
            body[:, i * (w + _GAP):i * (w + _GAP) + w] = p
    else:
        body = np.full((h * len(panels) + _GAP * (len(panels) - 1), w, 3), 255, np.uint8)
        for i, p in enumerate(panels):
            body[i * (h + _GAP):i * (h + _GAP) + h] = p
    width = max(body.shape[1], 320)
    canvas = Image.new("RGB", (width, body.shape[0] + _CAPTION_H), "white")
    canvas.paste(Image.fromarray(body), (0, _CAPTION_H))
    draw = ImageDraw.Draw(canvas)
    font = ImageFont.load_default(size=11)
    peak = f", peak {float(frame.grid.max()):.2f}" if frame.grid is not None else ""
    head = f"{title}  step {frame.step}/{total}, {frame.questions} questions{peak}"
    ask = "asked: " if frame.asked else "last answer: "
    line2 = textwrap.shorten(ask + frame.answer, width=max(20, width // 6)) if frame.answer \
        else ""
    draw.text((4, 2), textwrap.shorten(head, width=max(20, width // 6)), fill=(0, 0, 0),
              font=font)
    draw.text((4, 17), line2, fill=(200, 0, 120) if frame.asked else (60, 60, 60), font=font)
    return np.asarray(canvas)


def render_animation(frames: Sequence[Frame], out: str | Path, *, total: int,
                     title: str = "", fps: float = 6.0, target_px: int = 720) -> Path:
    """Write ``frames`` as an animation (``.gif`` or ``.mp4``) and return the path.

    ``total`` is the episode's step count (for the captions); the longer side of the
    picture is about ``target_px`` pixels; the last frame is held for a second.
    """
    path = check_animation_path(out)
    if not frames:
        raise ConfigError("the episode has no steps to animate")
    import imageio.v3 as iio

    shape = frames[0].occupancy.shape
    side_by_side = shape[0] > shape[1]
    belief = any(f.grid is not None for f in frames)
    scale = _scale(shape, side_by_side, target_px)
    lut = colormap_lut()
    images = [compose_frame(f, total=total, title=title, scale=scale,
                            side_by_side=side_by_side, belief=belief, lut=lut) for f in frames]
    hold = max(1, round(fps))  # the last frame stays up about a second
    images += [images[-1]] * hold
    if path.suffix.lower() == ".gif":
        iio.imwrite(path, np.stack(images), extension=".gif", duration=1000.0 / fps, loop=0)
    else:
        stack = np.stack([_even(im) for im in images])
        iio.imwrite(path, stack, extension=".mp4", plugin="FFMPEG", fps=fps,
                    codec="libx264", macro_block_size=1, pixelformat="yuv420p")
    return path


def _even(image: NDArray[np.uint8]) -> NDArray[np.uint8]:
    """Padded with white to even sides (yuv420p needs them)."""
    h, w = image.shape[:2]
    out = np.full((h + h % 2, w + w % 2, 3), 255, np.uint8)
    out[:h, :w] = image
    return out
