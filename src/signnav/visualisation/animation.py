"""Episode animations: the seen grid and the belief at each kept step, as a GIF or MP4.

Frames are drawn with numpy as indices into one fixed palette
(:mod:`signnav.visualisation.raster`) and captioned with Pillow, so a GIF needs no colour
quantisation and a long episode takes seconds; :meth:`EpisodeCapture.select` bounds the
frame count. Each frame says what the step's question got (a failed answer and a
fallback step in red), draws the belief as a probability over cells on one log scale
for the whole animation with its colour bar, and carries the legend; a frame is as wide
as its panels. In a building of levels a frame shows the agent's level, its floor first
in the caption ("FLOOR 2: ..."). GIFs need only Pillow; MP4s need ``imageio`` and
``imageio-ffmpeg`` (the ``pictures`` extra).
"""

from __future__ import annotations

import contextlib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError, OutputError
from signnav.visualisation.capture import Frame
from signnav.visualisation.raster import (
    AGENT,
    CAPTION,
    NOTE,
    PALETTE,
    PATH,
    ROOM,
    SIGN,
    SUBGOAL,
    TEXT,
    WHITE,
    belief_bar,
    belief_index,
    belief_scale,
    rgb,
    seen_index,
)
from signnav.words import count
from signnav.world.cells import CellKind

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


#: The legend of every animation frame: palette slot and words.
_LEGEND = ((0, "unknown"), (1 + int(CellKind.FREE), "free"), (1 + int(CellKind.WALL), "wall"),
           (1 + int(CellKind.DOOR), "door"), (SIGN, "sign"), (ROOM, "room id"),
           (PATH, "path"), (AGENT, "agent"), (SUBGOAL, "subgoal"))
_LINE = 14  # pixels a line of 11-pixel text


def _font() -> Any:
    from PIL import ImageFont

    return ImageFont.load_default(size=11)


def _wrap(text: str, width: int, font: Any, max_lines: int = 3) -> list[str]:
    """``text`` in lines that fit ``width`` pixels (the last one cut with "...")."""
    from PIL import Image, ImageDraw

    measure = ImageDraw.Draw(Image.new("L", (1, 1)))
    width = int(width * 0.94)  # un-antialiased text inks a few per cent wider than measured
    lines: list[str] = []
    for word in text.split():
        if lines and measure.textlength(f"{lines[-1]} {word}", font=font) <= width:
            lines[-1] = f"{lines[-1]} {word}"
        else:
            lines.append(word)
    if len(lines) > max_lines:
        lines = lines[:max_lines]
        while lines[-1] and measure.textlength(lines[-1] + " ...", font=font) > width:
            lines[-1] = lines[-1].rsplit(" ", 1)[0] if " " in lines[-1] else lines[-1][:-1]
        lines[-1] += " ..."
    return lines


def _legend_rows(width: int, font: Any, belief: bool) -> list[list[tuple[int, str]]]:
    """The legend's entries in rows that fit ``width`` pixels."""
    from PIL import Image, ImageDraw

    measure = ImageDraw.Draw(Image.new("L", (1, 1)))
    rows: list[list[tuple[int, str]]] = [[]]
    used = 4
    for slot, words in _LEGEND:
        w = 14 + int(1.06 * measure.textlength(words, font=font)) + 10
        if rows[-1] and used + w > width:
            rows.append([])
            used = 4
        rows[-1].append((slot, words))
        used += w
    return rows


def compose_frame(frame: Frame, *, total: int, title: str, scale: int, side_by_side: bool,
                  belief: bool, levels: tuple[float, float] | None = None,
                  note_lines: int = 2, bar_label: str = "") -> NDArray[np.uint8]:
    """One animation frame as palette indices: a caption (what the step's question got)
    over the seen grid and the belief, a colour bar of the belief's scale and a legend.
    Sized to its content: as wide as the panels (a caption wraps to fit)."""
    from PIL import Image, ImageDraw

    font = _font()
    seen = seen_index(frame, scale)
    panels = [seen]
    if belief:
        grid = frame.grid if frame.grid is not None else np.zeros(frame.occupancy.shape)
        panels.append(belief_index(grid, scale, levels=levels))
    h, w = seen.shape
    n = len(panels)
    camera = frame.camera
    cam_h = camera.shape[0] + _GAP if camera is not None else 0
    width = max(w * n + _GAP * (n - 1) if side_by_side else w, 160,
                camera.shape[1] if camera is not None else 0)
    legend = _legend_rows(width, font, belief)
    head_h = _LINE * (1 + note_lines) + 4
    bar_h = (_LINE + 10) if belief else 0
    body_h = h if side_by_side else h * n + _GAP * (n - 1)
    height = head_h + body_h + bar_h + cam_h + _LINE * len(legend) + 4
    canvas = np.full((height, width), WHITE, dtype=np.uint8)
    for i, p in enumerate(panels):
        if side_by_side:
            canvas[head_h:head_h + h, i * (w + _GAP):i * (w + _GAP) + w] = p
        else:
            top = head_h + i * (h + _GAP)
            canvas[top:top + h, :w] = p
    y = head_h + body_h + 3
    if belief:  # the colour bar under the belief panel
        x0 = (w + _GAP) if side_by_side else 0
        bar_w = min(w, width - x0)
        canvas[y:y + 6, x0 + 2:x0 + bar_w - 2] = belief_bar(bar_w - 4, 6)
    image = Image.fromarray(canvas, mode="L")
    draw = ImageDraw.Draw(image)
    draw.fontmode = "1"  # no anti-aliasing: the text stays in palette colours
    # In a building the floor comes first: a narrow frame cuts the line's end.
    head = ((f"{frame.where.upper()}: " if frame.where else "")
            + f"{title}  step {frame.step}/{total}, {count(frame.questions, 'question')}")
    draw.text((3, 1), _wrap(head, width - 6, font, 1)[0], fill=TEXT, font=font)
    note = frame.note or ("last answer: " + frame.answer if frame.answer else "")
    colour = ROOM if frame.failure or frame.fallback else CAPTION if frame.note else NOTE
    for i, line in enumerate(_wrap(note, width - 6, font, note_lines) if note else []):
        draw.text((3, 1 + _LINE * (i + 1)), line, fill=colour, font=font)
    if belief and levels is not None:
        label = bar_label or f"P(goal in cell), log: {levels[0]:.0e} to {levels[1]:.0e}"
        if 1.06 * draw.textlength(label, font=font) > width - 4:  # narrow: the range only
            label = f"log: {levels[0]:.0e} to {levels[1]:.0e}"
        x0 = (w + _GAP) if side_by_side else 0
        x = max(2, min(x0 + 2, width - 2 - int(1.06 * draw.textlength(label, font=font))))
        draw.text((x, y + 7), label, fill=NOTE, font=font)
    if camera is not None:  # what the cameras saw, under the map
        top = head_h + body_h + bar_h + _GAP // 2
        canvas[top:top + camera.shape[0], :camera.shape[1]] = camera
        image.paste(Image.fromarray(canvas[top:top + camera.shape[0]], mode="L"), (0, top))
    y = head_h + body_h + bar_h + cam_h + 2
    for row in legend:
        x = 4
        for slot, words in row:
            draw.rectangle((x, y + 2, x + 9, y + 11), fill=slot, outline=NOTE)
            draw.text((x + 13, y), words, fill=NOTE, font=font)
            x += 14 + int(1.06 * draw.textlength(words, font=font)) + 10
        y += _LINE
    out: NDArray[np.uint8] = np.asarray(image)
    return out


def render_animation(frames: Sequence[Frame], out: str | Path, *, total: int,
                     title: str = "", fps: float = 6.0, target_px: int = 720) -> Path:
    """Write ``frames`` as an animation (``.gif`` or ``.mp4``) and return the path.

    ``total`` is the episode's step count (for the captions); the longer side of the
    panels is about ``target_px`` pixels; the last frame is held for a second. Every
    frame has the same size (captions get the lines the longest needs, at most three)
    and the belief one scale for the whole animation. What was written is read back
    (every frame decoded): a file cut short by a full disk or a file-size limit is
    removed, and is a one-line :class:`OutputError`.
    """
    path = check_animation_path(out)
    if not frames:
        raise ConfigError("the episode has no steps to animate")
    frames = _same_camera(frames)
    shape = frames[0].occupancy.shape
    side_by_side = shape[0] > shape[1]
    grids = [f.grid for f in frames if f.grid is not None]
    belief = bool(grids)
    levels = belief_scale(grids) if belief else None
    kind = next((f.kind for f in frames if f.grid is not None), "")
    bar_label = "" if levels is None else (
        f"{'P(goal in cell)' if kind == 'goal belief' else 'confidence share'}, log: "
        f"{levels[0]:.0e} to {levels[1]:.0e}")
    scale = _scale(shape, side_by_side, target_px)
    cols = shape[1]
    width = max((cols * scale) * (2 if side_by_side and belief else 1)
                + (_GAP if side_by_side and belief else 0), 160,
                frames[0].camera.shape[1] if frames[0].camera is not None else 0)
    font = _font()
    notes = [f.note or ("last answer: " + f.answer if f.answer else "") for f in frames]
    note_lines = max([len(_wrap(t, width - 6, font)) for t in notes if t] or [1])
    images = [compose_frame(f, total=total, title=title, scale=scale,
                            side_by_side=side_by_side, belief=belief, levels=levels,
                            note_lines=note_lines, bar_label=bar_label) for f in frames]
    try:
        if path.suffix.lower() == ".gif":
            _write_gif(path, images, fps)
        else:
            import imageio.v3 as iio

            hold = max(1, round(fps))  # the last frame stays up about a second
            stack = np.stack([_even(rgb(im)) for im in [*images, *[images[-1]] * hold]])
            iio.imwrite(path, stack, extension=".mp4", plugin="FFMPEG", fps=fps,
                        codec="libx264", macro_block_size=1, pixelformat="yuv420p")
        _check_written(path, len(images))
    except (OSError, RuntimeError, ValueError) as exc:
        with contextlib.suppress(OSError):
            path.unlink()
        raise OutputError(f"{path}: the animation could not be written whole "
                          f"({' '.join(str(exc).split())[:160]}); nothing is kept (a full "
                          "disk, or a file-size limit?)") from None
    return path


def _same_camera(frames: Sequence[Frame]) -> list[Frame]:
    """``frames`` with camera strips of one size (an animation's frames are): a step
    without pictures gets a blank strip, a narrower strip is padded."""
    import dataclasses

    strips = [f.camera for f in frames if f.camera is not None]
    if not strips:
        return list(frames)
    h = max(c.shape[0] for c in strips)
    w = max(c.shape[1] for c in strips)
    out = []
    for f in frames:
        strip = np.full((h, w), WHITE, dtype=np.uint8)
        if f.camera is not None:
            strip[:f.camera.shape[0], :f.camera.shape[1]] = f.camera
        out.append(dataclasses.replace(f, camera=strip))
    return out


def _check_written(path: Path, frames: int) -> None:
    """Read ``path`` back: at least ``frames`` frames must decode (ValueError if not)."""
    if path.suffix.lower() == ".gif":
        from PIL import Image

        with Image.open(path) as img:  # identical neighbours are merged: fewer frames
            for i in range(getattr(img, "n_frames", 1)):
                img.seek(i)
                img.load()
        return
    import imageio_ffmpeg

    decoded, _ = imageio_ffmpeg.count_frames_and_secs(str(path))
    if decoded < frames:
        raise ValueError(f"{decoded} of its {frames} frames decode")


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
