"""Episode animations: the seen grid and the belief at each kept step, as a GIF or MP4.

Frames are drawn with numpy as indices into one fixed palette
(:mod:`signnav.visualisation.raster`) and captioned with Pillow, so a GIF needs no colour
quantisation and a long episode takes seconds; :meth:`EpisodeCapture.select` bounds the
frame count. GIFs need only Pillow; MP4s need ``imageio`` and ``imageio-ffmpeg`` (the
``pictures`` extra).
"""

from __future__ import annotations

import textwrap
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError
from signnav.visualisation.capture import Frame
from signnav.visualisation.raster import (
    CAPTION,
    NOTE,
    PALETTE,
    ROOM,
    TEXT,
    WHITE,
    belief_index,
    rgb,
    seen_index,
)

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
    if suffix == ".mp4":
        try:
            import imageio  # noqa: F401
            import imageio_ffmpeg  # noqa: F401
        except ImportError:
            raise ConfigError("MP4 animations need imageio and imageio-ffmpeg: pip install "
                              "'signnav[pictures]' (or write a .gif)") from None
    return path


def _scale(shape: tuple[int, int], side_by_side: bool, target: int) -> int:
    rows, cols = shape
    long_cells = max(rows, 2 * cols) if side_by_side else max(2 * rows, cols)
    return int(np.clip(target // max(long_cells, 1), 1, 24))


def compose_frame(frame: Frame, *, total: int, title: str, scale: int, side_by_side: bool,
                  belief: bool) -> NDArray[np.uint8]:
    """One animation frame as palette indices: a caption over the seen grid and the belief."""
    from PIL import Image, ImageDraw, ImageFont

    seen = seen_index(frame, scale)
    panels = [seen]
    if belief:
        grid = frame.grid if frame.grid is not None else np.zeros(frame.occupancy.shape)
        panels.append(belief_index(grid, scale))
    h, w = seen.shape
    n = len(panels)
    width = max(w * n + _GAP * (n - 1) if side_by_side else w, 320)
    height = (h if side_by_side else h * n + _GAP * (n - 1)) + _CAPTION_H
    canvas = np.full((height, width), WHITE, dtype=np.uint8)
    for i, p in enumerate(panels):
        if side_by_side:
            canvas[_CAPTION_H:, i * (w + _GAP):i * (w + _GAP) + w] = p
        else:
            top = _CAPTION_H + i * (h + _GAP)
            canvas[top:top + h, :w] = p
    image = Image.fromarray(canvas, mode="L")
    draw = ImageDraw.Draw(image)
    draw.fontmode = "1"  # no anti-aliasing: the text stays in palette colours
    font = ImageFont.load_default(size=11)
    peak = f", belief peak {float(frame.grid.max()):.2f}" if frame.grid is not None else ""
    head = f"{title}  step {frame.step}/{total}, {frame.questions} questions{peak}"
    chars = max(20, width // 6)
    draw.text((4, 2), textwrap.shorten(head, width=chars), fill=TEXT, font=font)
    note = frame.note
    if note or frame.answer:  # a failed answer and a fallback step in red
        line = note or "last answer: " + frame.answer
        draw.text((4, 17), textwrap.shorten(line, width=chars),
                  fill=ROOM if frame.failure or frame.fallback else
                  CAPTION if note else NOTE, font=font)
    out: NDArray[np.uint8] = np.asarray(image)
    return out


def render_animation(frames: Sequence[Frame], out: str | Path, *, total: int,
                     title: str = "", fps: float = 6.0, target_px: int = 720) -> Path:
    """Write ``frames`` as an animation (``.gif`` or ``.mp4``) and return the path.

    ``total`` is the episode's step count (for the captions); the longer side of the
    picture is about ``target_px`` pixels; the last frame is held for a second.
    """
    path = check_animation_path(out)
    if not frames:
        raise ConfigError("the episode has no steps to animate")
    shape = frames[0].occupancy.shape
    side_by_side = shape[0] > shape[1]
    belief = any(f.grid is not None for f in frames)
    scale = _scale(shape, side_by_side, target_px)
    images = [compose_frame(f, total=total, title=title, scale=scale,
                            side_by_side=side_by_side, belief=belief) for f in frames]
    if path.suffix.lower() == ".gif":
        _write_gif(path, images, fps)
    else:
        import imageio.v3 as iio

        hold = max(1, round(fps))  # the last frame stays up about a second
        stack = np.stack([_even(rgb(im)) for im in [*images, *[images[-1]] * hold]])
        iio.imwrite(path, stack, extension=".mp4", plugin="FFMPEG", fps=fps,
                    codec="libx264", macro_block_size=1, pixelformat="yuv420p")
    return path


def _write_gif(path: Path, images: list[NDArray[np.uint8]], fps: float) -> None:
    from PIL import Image

    palette = PALETTE.ravel().tolist()
    pics = []
    for im in images:
        pic = Image.fromarray(im, mode="L").convert("P")
        pic.putpalette(palette)
        pics.append(pic)
    durations = [round(1000.0 / fps)] * len(pics)
    durations[-1] = max(1000, durations[-1])  # hold the last frame
    pics[0].save(path, format="GIF", save_all=True, append_images=pics[1:],
                 duration=durations, loop=0, optimize=False, disposal=1)


def _even(image: NDArray[np.uint8]) -> NDArray[np.uint8]:
    """Padded with white to even sides (yuv420p needs them)."""
    h, w = image.shape[:2]
    out = np.full((h + h % 2, w + w % 2, 3), 255, np.uint8)
    out[:h, :w] = image
    return out
