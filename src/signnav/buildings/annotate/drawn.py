"""Plans drawn procedurally at a known scale, to check annotation where the answer is
known: a double-loaded corridor (offices both sides, doors ``door_m`` wide), optionally
a second corridor at right angles, wards with wide openings, and a grey outside as a
SLAM map's unknown space. Used by the tests and the annotate benchmark.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = ["DrawnPlan", "draw_plan"]


@dataclass(frozen=True, slots=True)
class DrawnPlan:
    """A drawn plan's grey image and what it holds."""

    image: NDArray[np.uint8]
    pixel_m: float
    rooms: int


def draw_plan(*, pixel_m: float = 0.05, rooms_a_side: int = 8, room_m: tuple[float, float]
              = (4.0, 5.0), corridor_m: float = 2.0, door_m: float = 0.9, wall_m: float = 0.15,
              wing: bool = False, wards: int = 0, ward_opening_m: float = 2.5,
              unknown_grey: int | None = None, margin_m: float = 3.0) -> DrawnPlan:
    """A plan image (0 walls, 255 floor, the outside white or ``unknown_grey``)."""
    def px(m: float) -> int:
        return max(1, round(m / pixel_m))

    rw, rd = room_m
    length = rooms_a_side * rw + (wards * (rw * 2) if wards else 0)
    width = 2 * rd + corridor_m
    wing_len = 3 * rw * 2 if wing else 0.0
    h = px(width + wing_len + 2 * margin_m)
    w = px(length + 2 * margin_m)
    inside = np.zeros((h, w), dtype=bool)
    wall = np.zeros((h, w), dtype=bool)
    x0, y0 = px(margin_m), px(margin_m)
    t = px(wall_m)

    def box(r0: int, c0: int, r1: int, c1: int) -> None:
        inside[r0:r1, c0:c1] = True
        wall[r0:r1, c0:c0 + t] = wall[r0:r1, c1 - t:c1] = True
        wall[r0:r0 + t, c0:c1] = wall[r1 - t:r1, c0:c1] = True

    cor_top, cor_bot = y0 + px(rd), y0 + px(rd + corridor_m)
    count = 0
    for i in range(rooms_a_side):
        c0, c1 = x0 + px(i * rw), x0 + px((i + 1) * rw) + t
        mid = (c0 + c1) // 2
        for r0, r1, door_row in ((y0, cor_top + t, cor_top), (cor_bot, cor_bot + px(rd) + t,
                                                             cor_bot)):
            box(r0, c0, r1, c1)
            wall[door_row:door_row + t, mid - px(door_m) // 2:mid + px(door_m) // 2] = False
            count += 1
    end = x0 + px(rooms_a_side * rw)
    for j in range(wards):
        c0, c1 = end + px(2 * j * rw), end + px(2 * (j + 1) * rw) + t
        mid = (c0 + c1) // 2
        box(y0, c0, cor_top + t, c1)
        wall[cor_top:cor_top + t, mid - px(ward_opening_m) // 2:mid + px(ward_opening_m) // 2] \
            = False
        box(cor_bot, c0, cor_bot + px(rd) + t, c1)
        wall[cor_bot:cor_bot + t, mid - px(door_m) // 2:mid + px(door_m) // 2] = False
        count += 2
    right = x0 + px(length) + t
    # the corridor, open onto every door
    inside[cor_top:cor_bot + t, x0:right] = True
    wall[cor_top:cor_bot + t, x0:x0 + t] = wall[cor_top:cor_bot + t, right - t:right] = True
    if wing:
        # a corridor south from the middle, offices on its east side
        cm = x0 + px(length / 2)
        c0, c1 = cm - px(corridor_m / 2), cm + px(corridor_m / 2)
        r0, r1 = cor_bot + px(rd) + t, cor_bot + px(rd) + px(wing_len)
        wall[cor_bot + px(rd):cor_bot + px(rd) + t, c0 + t:c1 - t] = False
        # the room the wing crosses opens through to it
        inside[cor_bot:r1, c0:c1] = True
        wall[cor_bot:r1, c0:c0 + t] = wall[cor_bot:r1, c1 - t:c1] = True
        wall[r1 - t:r1, c0:c1] = True
        wall[cor_bot:cor_bot + t, c0 + t:c1 - t] = False
        for k in range(3):
            rr0, rr1 = r0 + px(k * rw * 2), r0 + px((k + 1) * rw * 2) + t
            box(rr0, c1 - t, rr1, c1 + px(rd))
            midr = (rr0 + rr1) // 2
            wall[midr - px(door_m) // 2:midr + px(door_m) // 2, c1 - t:c1] = False
            count += 1
    img = np.full((h, w), 255, dtype=np.uint8)
    if unknown_grey is not None:
        img[~inside] = unknown_grey
    img[wall] = 0
    return DrawnPlan(image=img, pixel_m=pixel_m, rooms=count)
