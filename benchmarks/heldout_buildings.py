"""Buildings for judging signnav where nobody tuned it: written here, independently of
the building generator (signnav.buildings): their own layouts, room numbering schemes
and sign phrasings, taken from how real buildings number rooms and word their signs.

    .venv/bin/python benchmarks/heldout_buildings.py --out runs/heldout        # write them
    signnav bench --env runs/heldout/*.yaml ...                                # or:
    .venv/bin/python benchmarks/heldout_buildings.py --out runs/heldout --bench

Families (two buildings each, drawn with different seeds):

* ``campus``: a hall with four wings, ids ``A-101`` ... (wing letter, floor, number; odd
  on one side, even on the other); no signs, as in the real university building of
  issue 21; ``campus-signed``: the same with a hall sign naming the wings
  ("Wing A ←  |  Wing B →");
* ``hotel``: one long double-loaded corridor off a lift lobby, 3xx numbers, the lobby
  sign written outward ("← 301–325    326–350 →");
* ``ward``: an L-shaped hospital floor, signs with noise clauses ("Toilets ←") and
  "straight ahead" (half of them with a facing, half without);
* ``office``: a ring round a core, floor-dot ids ``2.01`` ... clockwise, words and
  bilingual signs;
* ``blocks``: a spine with side branches, each its own block (``B2-07``), signs naming
  blocks ("Block B2 ↑").

Every sign is true (each room under the direction whose first step shortens the way to
it). The maps are signnav-map/1 files with their episodes beside them.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from signnav.planning.bfs import bfs_distances
from signnav.world.cells import CellKind
from signnav.world.episodes import Episode, EpisodeSet, save_episodes
from signnav.world.grid import GridMap, Label, MapDefaults, reach_mask
from signnav.world.mapfile import save_map

Cell = tuple[int, int]
STEP = {"up": (-1, 0), "down": (1, 0), "left": (0, -1), "right": (0, 1)}
ARROW = {"up": "↑", "down": "↓", "left": "←", "right": "→"}
WORD = {"up": "north", "down": "south", "left": "to the left", "right": "to the right"}
FRENCH = {"up": "vers le nord", "down": "vers le sud", "left": "à gauche", "right": "à droite"}


@dataclass
class Floor:
    """A floor being drawn: walls everywhere, then corridors, doors and labels."""

    rows: int
    cols: int
    kinds: NDArray[np.int8] = field(init=False)
    rooms: dict[Cell, str] = field(default_factory=dict)
    order: list[str] = field(default_factory=list)  # ids in numbering order
    signs: dict[Cell, tuple[str, str | None]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.kinds = np.full((self.rows, self.cols), CellKind.WALL, dtype=np.int8)

    def open(self, r0: int, c0: int, r1: int, c1: int) -> None:
        self.kinds[r0:r1, c0:c1] = CellKind.FREE

    def door(self, cell: Cell, rid: str, depth: int, away: tuple[int, int]) -> None:
        """A door on ``cell`` (a wall beside a corridor) into a room ``depth`` deep."""
        if self.kinds[cell] != CellKind.WALL:
            return
        self.kinds[cell] = CellKind.DOOR
        self.rooms[cell] = rid
        self.order.append(rid)
        r, c = cell
        for k in range(1, depth + 1):
            for w in (-1, 0, 1):
                rr = r + away[0] * k + (w if away[0] == 0 else 0)
                cc = c + away[1] * k + (w if away[1] == 0 else 0)
                if (0 < rr < self.rows - 1 and 0 < cc < self.cols - 1 and k < depth
                        and self.kinds[rr, cc] == CellKind.WALL
                        and not self._near_free(rr, cc, cell)):
                    self.kinds[rr, cc] = CellKind.FREE

    def _near_free(self, r: int, c: int, door: Cell) -> bool:
        """A room's inside never touches a corridor (only its door does)."""
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                rr, cc = r + dr, c + dc
                if (rr, cc) == door or not (0 <= rr < self.rows and 0 <= cc < self.cols):
                    continue
                if self.kinds[rr, cc] == CellKind.FREE and self._corridor[rr, cc]:
                    return True
        return False

    def seal(self) -> None:
        """Freeze the corridors drawn so far (room insides may not join them)."""
        self._corridor = self.kinds == CellKind.FREE

    def line_of_doors(self, cells: Sequence[Cell], ids: Sequence[str], away: tuple[int, int],
                      depth: int = 4) -> None:
        for cell, rid in zip(cells, ids, strict=False):
            self.door(cell, rid, depth, away)

    def to_map(self, name: str, lobby: Cell, view: int = 31, horizon: int = 3000) -> GridMap:
        labels = {c: Label(room=r) for c, r in self.rooms.items()}
        for c, (text, facing) in self.signs.items():
            labels[c] = Label(sign=text, facing=facing)  # type: ignore[arg-type]
        return GridMap(name=name, kinds=self.kinds, labels=labels,
                       defaults=MapDefaults(view=view, horizon=horizon, start=lobby),
                       meta={"group": "large", "heldout": True})


# -- truthful signs, in this file's own phrasings -----------------------------------------

def _ways(grid: GridMap, sign: Cell) -> dict[str, list[str]]:
    """The rooms a true sign at ``sign`` sends each way: each room under the shortening
    first step that goes on shortening the path furthest in a straight line."""
    free = grid.free
    out: dict[str, list[str]] = {d: [] for d in STEP}
    for room, cells in grid.rooms.items():
        dist = bfs_distances(free, [c for c in np.argwhere(reach_mask(free, list(cells)))
                                    .tolist()])  # type: ignore[misc]
        here = dist[sign]
        if here <= 0:
            continue
        best, run = None, -1
        for d, (dr, dc) in STEP.items():
            n, (r, c), prev = 0, (sign[0] + dr, sign[1] + dc), here
            while 0 <= r < free.shape[0] and 0 <= c < free.shape[1] and 0 <= dist[r, c] < prev:
                n, prev, (r, c) = n + 1, dist[r, c], (r + dr, c + dc)
            if n > run:
                best, run = d, n
        if best is not None and run > 0:
            out[best].append(room)
    return out


def _spans(group: Sequence[str], order: Sequence[str]) -> list[str]:
    """``group`` as runs of consecutive ids (in ``order``): "301–325", "330"."""
    members = set(group)
    parts: list[str] = []
    run: list[str] = []
    for rid in [*order, None]:
        if rid is not None and rid in members:
            run.append(rid)
            continue
        if run:
            parts.append(f"{run[0]}–{run[-1]}" if len(run) >= 3 else ", ".join(run))
            run = []
    return parts


def write_sign(grid: GridMap, order: Sequence[str], sign: Cell, style: str,
               rng: np.random.Generator, facing: str | None = None) -> str:
    ways = {d: g for d, g in _ways(grid, sign).items() if g}
    first = {d: min(order.index(r) for r in g) for d, g in ways.items()}
    dirs = sorted(ways, key=first.__getitem__)
    clauses: list[str] = []
    for d in dirs:
        rooms = ", ".join(_spans(ways[d], order))
        if style == "outward":
            clauses.append(f"{ARROW[d]} {rooms}" if d in ("left", "up") else f"{rooms} {ARROW[d]}")
        elif style == "words":
            clauses.append(f"Rooms {rooms} {WORD[d]}")
        elif style == "bilingual":
            clauses.append(f"Salles {rooms} {FRENCH[d]} / Rooms {rooms} {WORD[d]}")
        elif style == "ahead":
            word = "straight ahead" if d == facing else ARROW[d]
            clauses.append(f"Rooms {rooms} {word}")
        else:  # "pictograms"
            clauses.append(f"{ARROW[d]} Rms. {rooms}")
    if style == "ahead" or rng.random() < 0.5:
        noise = [f"{n} {ARROW[str(rng.choice(list(STEP)))]}" for n in
                 rng.choice(["Toilets", "Lifts", "Fire exit", "Reception", "Stairs"],
                            size=int(rng.integers(1, 3)), replace=False)]
        clauses = [*noise, *clauses] if rng.random() < 0.5 else [*clauses, *noise]
    joiner = "    " if style == "outward" else "  |  "
    return joiner.join(clauses)


# -- the families ---------------------------------------------------------------------------

def campus(seed: int, signed: bool) -> tuple[Floor, Cell, list[Cell]]:
    """A hall with four wings; ids wing-floor-number, odd and even on facing sides."""
    rng = np.random.default_rng(seed)
    arm = int(rng.integers(40, 56))
    hall = 9
    size = 2 * arm + hall + 4
    f = Floor(size, size)
    mid = size // 2
    h0, h1 = mid - hall // 2, mid + hall // 2 + 1
    f.open(h0, h0, h1, h1)
    f.open(2, mid - 1, h0, mid + 2)         # north wing, 3 wide
    f.open(h1, mid - 1, size - 2, mid + 2)  # south
    f.open(mid - 1, 2, mid + 2, h0)         # west
    f.open(mid - 1, h1, mid + 2, size - 2)  # east
    f.seal()
    letters = list("ABCD")
    rng.shuffle(letters)
    wings = {"north": letters[0], "south": letters[1], "west": letters[2], "east": letters[3]}
    for wing, letter in wings.items():
        # doors every 3 cells from the hall outwards, odd on one side, even on the other
        if wing in ("north", "south"):
            sgn = -1 if wing == "north" else 1
            start = h0 - 2 if wing == "north" else h1 + 1
            rows = [start + sgn * 3 * k for k in range((arm - 3) // 3)]
            side_a = [(r, mid - 2) for r in rows]
            side_b = [(r, mid + 2) for r in rows]
            away_a, away_b = (0, -1), (0, 1)
        else:
            sgn = -1 if wing == "west" else 1
            start = h0 - 2 if wing == "west" else h1 + 1
            cols = [start + sgn * 3 * k for k in range((arm - 3) // 3)]
            side_a = [(mid - 2, c) for c in cols]
            side_b = [(mid + 2, c) for c in cols]
            away_a, away_b = (-1, 0), (1, 0)
        n = len(side_a)
        odd = [f"{letter}-1{2 * k + 1:02d}" for k in range(n)]
        even = [f"{letter}-1{2 * k + 2:02d}" for k in range(n)]
        f.line_of_doors(side_a, odd, away_a)
        f.line_of_doors(side_b, even, away_b)
    lobby = (mid, mid)
    if signed:
        ways = {"north": "↑", "south": "↓", "west": "←", "east": "→"}
        f.signs[(h0, mid - 3)] = ("  |  ".join(f"Wing {wings[w]} {ways[w]}" for w in
                                               sorted(wings, key=wings.__getitem__)), None)
    starts = [lobby, (mid, h0 - 10), (mid, h1 + 10), (h0 - 10, mid), (h1 + 10, mid)]
    return f, lobby, starts


def hotel(seed: int) -> tuple[Floor, Cell, list[Cell]]:
    """One long double-loaded corridor off a lift lobby in its middle."""
    rng = np.random.default_rng(seed)
    length = int(rng.integers(130, 180))
    f = Floor(30, length + 4)
    f.open(12, 2, 15, length + 2)  # the corridor, 3 wide
    lob = 2 + length // 2 + int(rng.integers(-15, 16))
    f.open(15, lob - 3, 24, lob + 4)  # the lift lobby below it
    f.seal()
    cols = [c for c in range(4, length + 1, 3) if not lob - 5 <= c <= lob + 5]
    top = [(11, c) for c in cols]
    bottom = [(15, c) for c in cols if not lob - 5 <= c <= lob + 5]
    base = int(rng.choice([300, 400, 500]))
    f.line_of_doors(top, [str(base + 2 * k + 1) for k in range(len(top))], (-1, 0), 6)
    f.line_of_doors(bottom, [str(base + 2 * k + 2) for k in range(len(bottom))], (1, 0), 6)
    f.order.sort(key=int)
    lobby = (20, lob)
    starts = [lobby, (13, 4), (13, length), (13, lob)]
    f.signs[(13, lob)] = ("", None)  # at the lobby's mouth; written once the map exists
    return f, lobby, starts


def ward(seed: int) -> tuple[Floor, Cell, list[Cell]]:
    """An L-shaped hospital floor: a long corridor turning a corner into a second one."""
    rng = np.random.default_rng(seed)
    a, b = int(rng.integers(90, 130)), int(rng.integers(70, 100))
    f = Floor(b + 12, a + 12)
    f.open(5, 5, 8, a + 5)          # the first arm, along row 5-7
    f.open(5, a + 2, b + 5, a + 5)  # the second, down the right
    f.open(8, 10, 16, 18)           # the lobby off the first arm's start
    f.seal()
    top = [(4, c) for c in range(22, a + 1, 3)]
    below = [(8, c) for c in range(22, a - 2, 3)]
    right = [(r, a + 5) for r in range(10, b + 3, 3)]
    left = [(r, a + 1) for r in range(12, b + 3, 3)]
    base = int(rng.choice([100, 200, 300]))
    n = 1
    for cells, away in ((top, (-1, 0)), (below, (1, 0)), (right, (0, 1)), (left, (0, -1))):
        ids = [str(base + n + k) for k in range(len(cells))]
        n += len(cells)
        f.line_of_doors(cells, ids, away, 5)
    lobby = (12, 14)
    for cell in ((6, 20), (6, a + 3), (b // 2 + 5, a + 3)):
        f.signs[cell] = ("", None)
    starts = [lobby, (6, a // 2), (b + 3, a + 3), (6, a + 3)]
    return f, lobby, starts


def office(seed: int) -> tuple[Floor, Cell, list[Cell]]:
    """A ring corridor round a core; floor-dot ids numbered clockwise from the lifts."""
    rng = np.random.default_rng(seed)
    w, h = int(rng.integers(70, 100)), int(rng.integers(45, 65))
    f = Floor(h, w)
    f.open(6, 6, 9, w - 6)
    f.open(h - 9, 6, h - 6, w - 6)
    f.open(6, 6, h - 6, 9)
    f.open(6, w - 9, h - 6, w - 6)
    f.open(9, w // 2 - 3, 16, w // 2 + 4)  # the lift lobby inside the ring, on top
    f.seal()
    floor = int(rng.integers(2, 6))
    ring = ([(5, c) for c in range(w // 2 + 5, w - 8, 3)]
            + [(r, w - 6) for r in range(9, h - 8, 3)]
            + [(h - 6, c) for c in range(w - 10, 8, -3)]
            + [(r, 5) for r in range(h - 10, 8, -3)]
            + [(5, c) for c in range(9, w // 2 - 4, 3)])
    away = {5: (-1, 0), h - 6: (1, 0)}
    for k, cell in enumerate(ring):
        d = away.get(cell[0], (0, 1) if cell[1] == w - 6 else (0, -1))
        f.door(cell, f"{floor}.{k + 1:02d}", 4, d)
    lobby = (13, w // 2)
    f.signs[(9, w // 2)] = ("", None)
    f.signs[(7, 7)] = ("", None)
    f.signs[(h - 8, w - 8)] = ("", None)
    starts = [lobby, (h - 8, w // 2), (h // 2, 7), (h // 2, w - 8)]
    return f, lobby, starts


def blocks(seed: int) -> tuple[Floor, Cell, list[Cell]]:
    """A spine with three or four side branches, each branch a block of its own."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 5))
    gap, arm = 32, int(rng.integers(35, 50))
    f = Floor(arm + 20, n * gap + 20)
    f.open(arm + 8, 4, arm + 11, n * gap + 16)  # the spine along the bottom
    f.open(arm + 11, 4, arm + 18, 12)           # the entrance hall below its start
    branch_cols = [16 + gap * i + int(rng.integers(0, 8)) for i in range(n)]
    for c in branch_cols:
        f.open(4, c, arm + 8, c + 3)
    f.seal()
    names = [f"B{i + 1}" for i in range(n)]
    rng.shuffle(names)
    for c, name in zip(branch_cols, names, strict=True):
        rows = list(range(arm + 5, 6, -3))
        f.line_of_doors([(r, c - 1) for r in rows], [f"{name}-{2 * k + 1:02d}" for k in
                                                     range(len(rows))], (0, -1))
        f.line_of_doors([(r, c + 3) for r in rows], [f"{name}-{2 * k + 2:02d}" for k in
                                                     range(len(rows))], (0, 1))
    lobby = (arm + 14, 8)
    signs = [(arm + 9, 8)] + [(arm + 9, c - 2) for c in branch_cols[:-1]]
    for cell in signs:
        f.signs[cell] = ("", None)
    starts = [lobby, (arm + 9, n * gap // 2), (arm + 9, n * gap + 14)]
    return f, lobby, starts


# -- putting a building together ------------------------------------------------------------

def _block_sign(grid: GridMap, sign: Cell) -> str:
    """A sign naming blocks: each block under the way to most of its rooms."""
    votes: dict[str, dict[str, int]] = {}
    for d, rooms in _ways(grid, sign).items():
        for r in rooms:
            votes.setdefault(r.split("-")[0], {}).setdefault(d, 0)
            votes[r.split("-")[0]][d] += 1
    parts = [f"Block {b} {ARROW[max(v, key=v.__getitem__)]}" for b, v in sorted(votes.items())]
    return "  |  ".join(parts)


def build(name: str, family: Callable[..., tuple[Floor, Cell, list[Cell]]], seed: int,
          style: str, episodes: int, **kw: object) -> tuple[GridMap, EpisodeSet]:
    rng = np.random.default_rng([seed, 99])
    floor, lobby, starts = family(seed, **kw)
    grid = floor.to_map(name, lobby)
    if floor.signs:
        labels = dict(grid.labels)
        for i, cell in enumerate(floor.signs):
            facing = None
            if style == "ahead" and i % 2 == 0:
                dist = bfs_distances(grid.free, [lobby])
                back = [d for d, (dr, dc) in STEP.items()
                        if dist[cell[0] - dr, cell[1] - dc] == dist[cell] - 1]
                facing = back[0] if back and dist[cell] > 0 else None
            text = (_block_sign(grid, cell) if style == "blocks" else
                    floor.signs[cell][0] or write_sign(grid, floor.order, cell, style, rng,
                                                       facing))
            if text:
                labels[cell] = Label(sign=text, facing=facing)  # type: ignore[arg-type]
            else:
                labels.pop(cell, None)
        grid = GridMap(name=grid.name, kinds=grid.kinds, labels=labels,
                       defaults=grid.defaults, meta=grid.meta)
    return grid, _episodes(grid, starts, episodes, rng)


def _episodes(grid: GridMap, starts: list[Cell], count: int, rng: np.random.Generator
              ) -> EpisodeSet:
    rooms = sorted(grid.rooms)
    out: list[Episode] = []
    commands = ["Go to room {}", "Find room {}", "Take me to {}", "Navigate to room {}"]
    tries = 0
    while len(out) < count and tries < 10_000:
        tries += 1
        start = starts[len(out) % len(starts)] if len(out) < len(starts) else None
        if start is None or not grid.free[start]:
            free = np.argwhere(grid.free)
            start = tuple(int(v) for v in free[int(rng.integers(len(free)))])  # type: ignore[assignment]
        goal = rooms[int(rng.integers(len(rooms)))]
        dist = bfs_distances(grid.free, [start])
        reach = reach_mask(grid.free, list(grid.rooms[goal]))
        if not reach.any() or dist[reach].max() < 0:
            continue
        d = int(dist[reach & (dist >= 0)].min())
        if d < 0.3 * dist.max():
            continue
        out.append(Episode(start=start, goal=goal,  # type: ignore[arg-type]
                           command=commands[len(out) % len(commands)].format(goal)))
    return EpisodeSet(out, map=grid.name)


BUILDINGS: list[tuple[str, Callable[..., tuple[Floor, Cell, list[Cell]]], int, str, dict]] = [
    ("campus-1", campus, 11, "none", {"signed": False}),
    ("campus-2", campus, 12, "none", {"signed": False}),
    ("campus-signed-1", campus, 13, "wings", {"signed": True}),
    ("campus-signed-2", campus, 14, "wings", {"signed": True}),
    ("hotel-1", hotel, 21, "outward", {}),
    ("hotel-2", hotel, 22, "words", {}),
    ("ward-1", ward, 31, "ahead", {}),
    ("ward-2", ward, 32, "ahead", {}),
    ("office-1", office, 41, "bilingual", {}),
    ("office-2", office, 42, "pictograms", {}),
    ("blocks-1", blocks, 51, "blocks", {}),
    ("blocks-2", blocks, 52, "blocks", {}),
]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="runs/heldout")
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--bench", action="store_true",
                        help="then run signnav bench on them (frontier, ours, signnav)")
    parser.add_argument("--bench-args", default="", help="more arguments for signnav bench")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, family, seed, style, kw in BUILDINGS:
        grid, eps = build(name, family, seed, style, args.episodes, **kw)
        path = out / f"{name}.yaml"
        save_map(grid, path)
        save_episodes(eps, out / f"{name}.episodes.yaml")
        paths.append(path)
        print(f"{path}: {grid.shape[0]} x {grid.shape[1]}, {len(grid.rooms)} rooms, "
              f"{len(grid.signs)} signs, {len(eps.episodes)} episodes")
    if args.bench:
        cmd = [sys.executable, "-m", "signnav.cli", "bench"]
        for p in paths:
            cmd += ["--env", str(p)]
        cmd += ["--methods", "frontier,ours,signnav", "--out", str(out / "bench"),
                *args.bench_args.split()]
        subprocess.run(cmd, check=True)


if __name__ == "__main__":
    main()
