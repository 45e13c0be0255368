"""How well the camera pipeline reads plates: accuracy against distance and angle, per
font and engine, and what a frame costs.

A plate hangs on a door in a straight wall (the building's style, with its font set in
turn to each of the fonts of signnav.world.plates); the camera stands ``d`` metres from
the plate's centre at ``a`` degrees from square, looking at it. Each view is read by the
product's own pipeline (plate candidates in the preview, crops rendered, the engine's
detection and batched recognition, signnav.perception.reader), so a plate too small or
too oblique to be read counts as not read. Scored:

* room plates: the id read exactly, and the reading placed at the plate's door;
* signs: the directions the rules parser finds in the text read equal the ones it finds
  in the true text ("direction right"), and so do the (rooms, direction) pairs ("sign
  right"); also over the views that show the whole sign (a wide sign seen from 1 m at
  45 degrees runs off the frame, and the reader leaves a plate it sees in part).

Two sets of plates: ``tune`` (fixed ids and one-clause signs, what the reader was tuned
on) and ``test`` (the default: ids of several formats and signs of one to three clauses
in the generator's styles, drawn from ``--seed``; fixed before the tuning was done).

Also timed, per frame: the preview render, candidate finding, the crop render,
detection plus recognition (a 1280 x 720 camera, the default). Writes a Markdown table,
a JSON file and a plot (docs/pictures/ocr-accuracy.png).

    .venv/bin/python benchmarks/ocr_reading.py                       # rapidocr
    .venv/bin/python benchmarks/ocr_reading.py --engines rapidocr,tesseract
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import re
import statistics
import time
from pathlib import Path

import numpy as np

from signnav.perception.engines import make_engine
from signnav.perception.reader import PlateReader
from signnav.text.signs import compose_clause, compose_sign_text, parse_sign
from signnav.world.camera import CAMERA_Z_M, CameraRig
from signnav.world.cells import CellKind
from signnav.world.grid import GridMap, Label
from signnav.world.plates import FONT_FILES, building_style, mount_plates

ROOMS = ("607", "218", "600A", "45-621", "4-102", "1134", "B-12", "333")
SIGNS = ("Rooms 601-615 to the right", "Rooms 220-241 to the left",
         "Rooms 101-116 upwards", "Rooms 318-329 downwards", "Room 615 to the right",
         "Rooms 4-102 to 4-118 to the left")
SIGN_STYLES = ("words", "short", "arrows", "compass", "unicode")
ARROWS = re.compile(r"<-|->|\^|(?<!\w)v(?!\w)|[←→↑↓]")


def test_room(rng: np.random.Generator) -> str:
    """A room id in one of the formats buildings use."""
    n = int(rng.integers(100, 1000))
    kind = int(rng.integers(0, 6))
    if kind == 0:
        return str(int(rng.integers(1000, 3000)))
    if kind == 1:
        return f"{n}{'ABCD'[int(rng.integers(0, 4))]}"
    if kind == 2:
        return f"{int(rng.integers(1, 10))}-{n}"
    if kind == 3:
        return f"{'ABCNSEW'[int(rng.integers(0, 7))]}{n}"
    return str(n)


def test_sign(rng: np.random.Generator) -> str:
    """A sign of one to three clauses in one of the generator's styles."""
    style = SIGN_STYLES[int(rng.integers(0, len(SIGN_STYLES)))]
    dirs = list(rng.permutation(["left", "right", "up", "down"]))
    clauses = []
    base = int(rng.integers(1, 10)) * 100
    for k in range(int(rng.integers(1, 4))):
        lo = base + 20 * k + int(rng.integers(1, 8))
        hi = lo + int(rng.integers(4, 15))
        rooms = f"{lo}-{hi}" if rng.random() < 0.8 else f"{lo}, {hi}"
        clauses.append(compose_clause(rooms, dirs[k], style))
    return compose_sign_text(clauses, style)  # type: ignore[arg-type]


def plates_for(which: str, seed: int, n: int) -> list[tuple[str, str]]:
    """``n`` (room id, sign) pairs of set ``which``."""
    if which == "tune":
        return [(ROOMS[i % len(ROOMS)], SIGNS[i % len(SIGNS)]) for i in range(n)]
    rng = np.random.default_rng(seed)
    return [(test_room(rng), test_sign(rng)) for _ in range(n)]
DOOR = (2, 20)


def wall_map(room: str | None, sign: str | None, name: str) -> GridMap:
    """A straight corridor wall with the labelled door at :data:`DOOR` (two more doors
    along it make the corridor side the plate's side)."""
    kinds = np.full((40, 41), CellKind.WALL, dtype=np.int8)
    kinds[0:2, :] = CellKind.FREE
    kinds[0:2, 12] = kinds[0:2, 28] = CellKind.WALL
    kinds[3:, :] = CellKind.FREE
    for c in (5, 20, 35):
        kinds[2, c] = CellKind.DOOR
    labels = {}
    if room:
        labels[DOOR] = Label(room=room)
    if sign:
        kinds[2, 19:23] = CellKind.WALL
        labels[(3, 20)] = Label(sign=sign)
    return GridMap(name=name, kinds=kinds, labels=labels)


def rig_for(room: str | None, sign: str | None, font: str, size: tuple[int, int]
            ) -> CameraRig:
    m = wall_map(room, sign, f"bench-{font}")
    style = dataclasses.replace(building_style(m.name), font=font, gloss=0.25)
    plates = [dataclasses.replace(p, style=style) for p in mount_plates(m)]
    return CameraRig(m, fov=90, range_cells=24, size=size, cameras=1, plates=plates)


def view(rig: CameraRig, distance_m: float, angle_deg: float) -> tuple[float, float, float]:
    """The camera pose ``distance_m`` from the plate's centre, ``angle_deg`` off square."""
    plate = rig.plates[0]
    (r, c), _ = plate.face
    along = plate.u0 + plate.width_m / rig.cell_m / 2
    px, py = c + along, r + 1.0  # the plate's centre on the face (faces look down)
    d = distance_m / rig.cell_m
    a = math.radians(angle_deg)
    x, y = px + d * math.sin(a), py + d * math.cos(a)
    return x, y, math.atan2(py - y, px - x)


def directions(text: str) -> set[str]:
    return {c.direction for c in parse_sign(text) if c.direction}


def clauses(text: str) -> set[tuple[str, str]]:
    return {(",".join(r.text for r in c.rooms), c.direction) for c in parse_sign(text)}


def whole_in_view(rig: CameraRig, x: float, y: float, yaw: float) -> bool:
    """Whether the camera at (x, y, yaw) has the whole of the rig's plate in its frame."""
    plate = rig.plates[0]
    (r, c), _ = plate.face
    half = math.radians(rig.fov) / 2
    f = (rig.width / 2) / math.tan(half)
    ok = True
    for along in (plate.u0, plate.u0 + plate.width_m / rig.cell_m):
        px, py = c + along, r + 1.0
        bearing = math.atan2(py - y, px - x) - yaw
        bearing = (bearing + math.pi) % (2 * math.pi) - math.pi
        ok &= abs(bearing) < half
        depth = math.hypot(px - x, py - y) * rig.cell_m * math.cos(bearing)
        top = rig.height / 2 - f * (plate.z_m + plate.height_m / 2 - CAMERA_Z_M) / depth
        bottom = rig.height / 2 - f * (plate.z_m - plate.height_m / 2 - CAMERA_Z_M) / depth
        ok &= top > 0 and bottom < rig.height
    return bool(ok)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--engines", default="rapidocr")
    ap.add_argument("--distances", default="1,2,3,4,5")
    ap.add_argument("--angles", default="0,30,45,60")
    ap.add_argument("--per-cell", type=int, default=2, help="plates a (font, d, a)")
    ap.add_argument("--set", default="test", choices=("tune", "test"),
                    help="the plates: tune (what the reader was tuned on) or test")
    ap.add_argument("--seed", type=int, default=2026, help="of the test set")
    ap.add_argument("--out", default="docs/pictures/ocr-accuracy.png")
    ap.add_argument("--json", default="benchmarks/results/ocr_reading.json")
    args = ap.parse_args()
    distances = [float(v) for v in args.distances.split(",")]
    angles = [float(v) for v in args.angles.split(",")]
    fonts = list(FONT_FILES)
    rows: list[dict[str, object]] = []
    timing: dict[str, list[float]] = {"preview": [], "find": [], "crop": [], "glyphs": [],
                                      "ocr": []}
    cases = plates_for(args.set, args.seed,
                       len(fonts) * len(distances) * len(angles) * args.per_cell)
    for engine_name in args.engines.split(","):
        engine = make_engine(engine_name)
        for fi, font in enumerate(fonts):
            for di, dist in enumerate(distances):
                for ai, ang in enumerate(angles):
                    for k in range(args.per_cell):
                        i = ((fi * len(distances) + di) * len(angles) + ai) * args.per_cell + k
                        for kind in ("room", "sign"):
                            room = cases[i][0] if kind == "room" else None
                            sign = cases[i][1] if kind == "sign" else None
                            rig = rig_for(room, sign, font, (1280, 720))
                            x, y, yaw = view(rig, dist, ang)
                            t0 = time.perf_counter()
                            frame = rig.frame_at(x, y, yaw)
                            _ = frame.preview  # drawn when first asked for: time it here
                            t1 = time.perf_counter()
                            reader = PlateReader(engine)
                            readings = reader.read([frame], rig.map.kinds)
                            st = reader.stats
                            timing["preview"].append(t1 - t0)
                            timing["find"].append(st.find_s)
                            if st.reads:
                                timing["crop"].append(st.render_s)
                                timing["glyphs"].append(st.glyph_s)
                                timing["ocr"].append(st.ocr_s)
                            got = next((r for r in readings if (r.room if room else r.sign)),
                                       None)
                            ok = placed = full = False
                            text = got.text if got else ""
                            if room and got is not None:
                                ok = full = got.room == room
                                placed = got.cell == DOOR
                            elif sign and got is not None:
                                ok = directions(got.sign or "") == directions(sign)
                                full = clauses(got.sign or "") == clauses(sign)
                                placed = True
                            rows.append({"engine": engine_name, "font": font, "kind": kind,
                                         "distance_m": dist, "angle_deg": ang,
                                         "truth": room or sign, "read": text,
                                         "right": ok, "all_right": full, "placed": placed,
                                         "whole": whole_in_view(rig, x, y, yaw),
                                         "read_any": got is not None})
    report(rows, timing, distances, angles, fonts, args)


def rate(rows: list[dict[str, object]], key: str = "right") -> str:
    if not rows:
        return "-"
    return f"{sum(bool(r[key]) for r in rows) / len(rows):.2f}"


def report(rows: list[dict[str, object]], timing: dict[str, list[float]],
           distances: list[float], angles: list[float], fonts: list[str],
           args: argparse.Namespace) -> None:
    engines = sorted({str(r["engine"]) for r in rows})
    print("## Room ids read exactly (rows: distance m; columns: angle from square)\n")
    for engine in engines:
        print(f"### {engine}\n")
        print("| distance \\ angle | " + " | ".join(f"{a:g} deg" for a in angles) + " |")
        print("|---" * (len(angles) + 1) + "|")
        for d in distances:
            cells = [rate([r for r in rows if r["engine"] == engine and r["kind"] == "room"
                           and r["distance_m"] == d and r["angle_deg"] == a]) for a in angles]
            print(f"| {d:g} | " + " | ".join(cells) + " |")
        print()
    print("## Within 4 m and 45 degrees, per font\n")
    print("| engine | font | room id exact | placed at its door | sign direction right "
          "| sign right | sign direction right, seen whole |")
    print("|---|---|---|---|---|---|---|")
    for engine in engines:
        for font in [*fonts, "all"]:
            near = [r for r in rows if r["engine"] == engine and float(r["distance_m"]) <= 4
                    and float(r["angle_deg"]) <= 45 and (font == "all" or r["font"] == font)]
            rooms = [r for r in near if r["kind"] == "room"]
            signs = [r for r in near if r["kind"] == "sign"]
            read = [r for r in rooms if r["read_any"]]
            whole = [r for r in signs if r["whole"]]
            print(f"| {engine} | {font} | {rate(rooms)} | {rate(read, 'placed')} | "
                  f"{rate(signs)} | {rate(signs, 'all_right')} | {rate(whole)} |")
    near = [r for r in rows if float(r["distance_m"]) <= 4 and float(r["angle_deg"]) <= 45]
    for engine in engines:
        whole = [r for r in near if r["engine"] == engine and r["kind"] == "sign" and r["whole"]]
        words = [r for r in whole if not ARROWS.search(str(r["truth"]))]
        arrows = [r for r in whole if ARROWS.search(str(r["truth"]))]
        print(f"\n{engine}, signs seen whole: in words {rate(words)} (n = {len(words)}), "
              f"with arrows {rate(arrows)} (n = {len(arrows)})")
    print(f"\n(n = {sum(r['kind'] == 'room' for r in near)} room plates, "
          f"{sum(r['kind'] == 'sign' for r in near)} signs of which "
          f"{sum(r['kind'] == 'sign' and bool(r['whole']) for r in near)} seen whole, "
          f"set {args.set})")
    print("\n## Milliseconds a frame (median; crop and OCR over frames that read)\n")
    for key, values in timing.items():
        if values:
            print(f"- {key}: {1000 * statistics.median(values):.1f} ms (n={len(values)})")
    total = [p + f for p, f in zip(timing["preview"], timing["find"], strict=True)]
    print(f"- a frame that reads nothing new (preview + find): "
          f"{1000 * statistics.median(total):.1f} ms")
    if timing["ocr"]:
        one = statistics.median(total) + statistics.median(timing["crop"]) + \
            statistics.median(timing["glyphs"]) + statistics.median(timing["ocr"])
        print(f"- a frame that reads one plate (preview + find + crop + glyphs + OCR): "
              f"{1000 * one:.1f} ms")
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    Path(args.json).write_text(json.dumps({"rows": rows, "timing_s": timing}, indent=1) + "\n")
    plot(rows, distances, angles, fonts, engines, Path(args.out))


def plot(rows: list[dict[str, object]], distances: list[float], angles: list[float],
         fonts: list[str], engines: list[str], out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(engines), 2, figsize=(11, 4 * len(engines)), squeeze=False)
    for e, engine in enumerate(engines):
        ax = axes[e][0]
        for font in fonts:
            ys = [float(rate([r for r in rows if r["engine"] == engine and r["font"] == font
                              and r["kind"] == "room" and r["distance_m"] == d
                              and float(r["angle_deg"]) <= 45])) for d in distances]
            ax.plot(distances, ys, marker="o", label=font)
        ax.set_xlabel("distance (m), angles 0-45 deg")
        ax.set_ylabel("room id read exactly")
        ax.set_ylim(-0.05, 1.05)
        ax.set_title(f"{engine}: room ids against distance")
        ax.legend(fontsize=8)
        ax = axes[e][1]
        for font in fonts:
            ys = [float(rate([r for r in rows if r["engine"] == engine and r["font"] == font
                              and r["kind"] == "room" and r["angle_deg"] == a
                              and float(r["distance_m"]) <= 4])) for a in angles]
            ax.plot(angles, ys, marker="o", label=font)
        ax.set_xlabel("angle from square (deg), distances 1-4 m")
        ax.set_ylim(-0.05, 1.05)
        ax.set_title(f"{engine}: room ids against viewing angle")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"\nwrote {out}")


if __name__ == "__main__":
    main()
