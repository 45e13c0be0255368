"""Draw the two floor-plan PNGs the generalisation suite imports (0.05 m a pixel).

Architect-style line drawings: white floor, black walls 4-8 px thick, door gaps 18 px
(0.9 m) from each room into its corridor. Run from the repository root:
``python scripts/draw_floorplans.py`` (writes src/signnav/data/generalisation/plans/).
"""

from __future__ import annotations

from pathlib import Path

from PIL import Image, ImageDraw

OUT = Path("src/signnav/data/generalisation/plans")
WALL = 4
DOOR = 18


def rooms(d: ImageDraw.ImageDraw, a0: int, a1: int, b0: int, b1: int, size: int, door: int,
          *, vertical: bool = False) -> None:
    """Rooms side by side from ``a0`` to ``a1`` (each ``size`` long), ``b0..b1`` deep, each
    with a door gap in its wall at ``door``; along x, or along y when ``vertical``."""
    a = a0
    while a + size // 2 <= a1:
        ae = min(a + size, a1)
        mid = (a + ae) // 2
        box, gap = [a, b0, ae, b1], [mid - DOOR // 2, door - WALL, mid + DOOR // 2, door + WALL]
        if vertical:
            box, gap = [box[1], box[0], box[3], box[2]], [gap[1], gap[0], gap[3], gap[2]]
        d.rectangle(box, fill=255, outline=0, width=WALL)
        d.rectangle(gap, fill=255)
        a = ae


def office() -> Image.Image:
    """A ring corridor between an outer and an inner band of rooms round an open hall."""
    img = Image.new("L", (1400, 900), 255)
    d = ImageDraw.Draw(img)
    d.rectangle([20, 20, 1380, 880], outline=0, width=8)
    for box in ([20, 20, 130, 130], [1270, 20, 1380, 130], [20, 770, 130, 880],
                [1270, 770, 1380, 880]):
        d.rectangle(box, fill=0)
    rooms(d, 130, 1270, 20, 130, 100, 130)     # outer band, top
    rooms(d, 130, 1270, 770, 880, 120, 770)    # outer band, bottom
    rooms(d, 130, 770, 20, 130, 110, 130, vertical=True)      # outer band, left
    rooms(d, 130, 770, 1270, 1380, 90, 1270, vertical=True)   # outer band, right
    rooms(d, 280, 600, 170, 280, 110, 170)     # inner band, top (west of the hall door)
    rooms(d, 680, 1120, 170, 280, 110, 170)    # inner band, top (east)
    rooms(d, 280, 1120, 620, 730, 105, 730)    # inner band, bottom
    rooms(d, 170, 730, 170, 280, 112, 170, vertical=True)     # inner band, left
    rooms(d, 170, 730, 1120, 1230, 112, 1230, vertical=True)  # inner band, right
    d.rectangle([280, 280, 1120, 620], outline=0, width=WALL)  # the hall ...
    d.rectangle([600, 170, 680, 284], fill=255)                # ... opens north
    d.line([600, 170, 600, 280], fill=0, width=WALL)
    d.line([680, 170, 680, 280], fill=0, width=WALL)
    return img


def wings() -> Image.Image:
    """A main corridor with three wings crossing it, rooms on both sides of every one;
    the floor outside the corridors and rooms is solid (service space)."""
    img = Image.new("L", (1600, 900), 0)
    d = ImageDraw.Draw(img)
    main0, main1 = 420, 460
    wings_x = (300, 800, 1300)
    d.rectangle([24, main0, 1576, main1], fill=255)
    for wx in wings_x:
        d.rectangle([wx, 24, wx + 40, 876], fill=255)
    for wx in wings_x:  # rooms both sides of each wing, above and below the main corridor
        for y0, y1 in ((20, main0), (main1, 880)):
            rooms(d, y0, y1, wx - 120, wx, 95, wx, vertical=True)
            rooms(d, y0, y1, wx + 40, wx + 160, 95, wx + 40, vertical=True)
    edges = [20, *[x for wx in wings_x for x in (wx - 120, wx + 160)], 1580]
    for a, b in zip(edges[::2], edges[1::2], strict=True):  # rooms along the main corridor
        if b - a < 80:
            continue
        rooms(d, a, b, main0 - 130, main0, 100, main0)
        rooms(d, a, b, main1, main1 + 130, 100, main1)
    return img


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    office().save(OUT / "office-plan.png", optimize=True)
    wings().save(OUT / "wings-plan.png", optimize=True)


if __name__ == "__main__":
    main()
