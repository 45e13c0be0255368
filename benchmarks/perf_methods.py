"""Milliseconds per decision step, per method: on the built-in environments, and as maps grow.

Run from the repository root (serially, in this process, so no pool skews the clock)::

    .venv/bin/python benchmarks/perf_methods.py                  # both parts, every method
    .venv/bin/python benchmarks/perf_methods.py --methods frontier,ours --episodes 3
    .venv/bin/python benchmarks/perf_methods.py --skip-builtin --sizes 50,100,200,500
    .venv/bin/python benchmarks/perf_methods.py --json perf.json
    .venv/bin/python benchmarks/perf_methods.py --skip-builtin --methods frontier,ours,signnav \
        --sizes 100,500,1000,2000,4000 --scaling-episodes 1 --peak-memory --plot scaling.png

Part 1 runs every episode of each built-in environment with the ``rules`` reasoner.
Part 2 scales the ``large-h-shape`` recipe to square buildings of 50 x 50 up to
500 x 500 (the same layout, room sizes and signage in proportion; any side with
``--sizes``) and runs the first episodes of each. Every number quoted is a median over
episodes; ``ms/step`` is the policy's decision time per step as
:func:`signnav.evaluation.runner.run_episode` measures it (the simulator's own step is
not in it). With ``--peak-memory`` each (size, method) also runs its first episode in a
fresh process that loads the building from its map file and reports its peak resident
memory (loading included); ``--plot`` draws ms per step and peak memory against cells,
log-log, and the slope of each method's line is printed. ``--repeats N`` runs each
episode N times and takes its median ms per step (the same steps each time), for a
machine others load.
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from signnav.buildings.build import recipe_path
from signnav.buildings.catalog import ENV_NAMES, load_env, load_env_episodes
from signnav.buildings.generate import generate
from signnav.buildings.recipe import Recipe, load_recipe
from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.runner import run_episode
from signnav.policies import POLICIES
from signnav.policies.base import needs_reasoner
from signnav.world.episodes import EpisodeSet, load_episodes, save_episodes
from signnav.world.grid import GridMap
from signnav.world.mapfile import load_map, save_map

SIZES = (50, 100, 200, 300, 400, 500)


@dataclass(frozen=True, slots=True)
class Row:
    env: str
    shape: tuple[int, int]
    method: str
    episodes: int
    ms_per_step: float  # median over episodes
    steps: float  # median
    episode_s: float  # median wall time of a whole episode
    sr: float

    def to_dict(self) -> dict[str, Any]:
        return {"env": self.env, "rows": self.shape[0], "cols": self.shape[1],
                "method": self.method, "episodes": self.episodes,
                "ms_per_step_median": self.ms_per_step, "steps_median": self.steps,
                "episode_s_median": self.episode_s, "sr": self.sr}


def scaled_recipe(n: int) -> Recipe:
    """``large-h-shape`` (132 x 122) stretched to an ``n`` x ``n`` building."""
    base = load_recipe(recipe_path("large-h-shape"))
    f = n / 132
    west = max(4, round(14 * f))
    params = {"west": west, "east": n - west - 4, "bar": n // 2 - 2, "width": 4,
              "lobby_half": [3, 6]}
    rooms = base.rooms.model_copy(update={"depth": max(6, round(12 * f)),
                                          "min_depth": min(6, max(4, round(6 * f)))})
    # Room numbers 1001.., 3001.., 5001..: a wing of a 500 x 500 building has over 100.
    numbering = [b.model_copy(update={"start": 1001 + 2000 * i})
                 for i, b in enumerate(base.numbering)]
    return base.model_copy(update={
        "name": f"h-shape-{n}x{n}",
        "title": f"H-Shape {n}x{n}",
        "size": (n, n),
        "layout": base.layout.model_copy(update={"params": params}),
        "rooms": rooms,
        "numbering": numbering,
        "defaults": base.defaults.model_copy(update={"horizon": 20 * n}),
        # a 50 x 50 building has too few far-apart rooms for ten distinct episodes
        "episodes": base.episodes.model_copy(update={"count": 10 if n >= 100 else 6,
                                                     "min_fraction": 0.15}),
    })


def measure(name: str, grid_map: GridMap, episodes: EpisodeSet, method: str,
            count: int | None, repeats: int = 1) -> Row:
    """The median figures of the first ``count`` episodes; each episode is run
    ``repeats`` times and counts with its median ms per step and wall time (the same
    steps each time: same seed, same result)."""
    records: list[EpisodeRecord] = []
    walls: list[float] = []
    per_step: list[float] = []
    for i in range(min(count or len(episodes), len(episodes))):
        runs: list[tuple[float, float]] = []
        for _ in range(max(1, repeats)):
            reasoner = None
            if needs_reasoner(method):
                from signnav.reasoning import make_reasoner

                reasoner = make_reasoner("rules")
            t0 = time.perf_counter()
            record = run_episode(grid_map, episodes[i], method=method, reasoner=reasoner,
                                 env_name=name, index=i, keep_path=False)
            runs.append((record.ms_per_step, time.perf_counter() - t0))
        records.append(record)
        per_step.append(statistics.median(ms for ms, _ in runs))
        walls.append(statistics.median(s for _, s in runs))
    return Row(env=name, shape=grid_map.shape, method=method, episodes=len(records),
               ms_per_step=statistics.median(per_step),
               steps=statistics.median(r.steps for r in records),
               episode_s=statistics.median(walls),
               sr=sum(r.success for r in records) / len(records))


def _reasoner_for(method: str) -> Any:
    if not needs_reasoner(method):
        return None
    from signnav.reasoning import make_reasoner

    return make_reasoner("rules")


def one_episode(map_path: str, episodes_path: str, method: str) -> dict[str, Any]:
    """Episode 0 of ``method`` on the building in the files, in this (fresh) process:
    its record's figures and the process's peak resident memory, loading included."""
    t0 = time.perf_counter()
    grid_map = load_map(map_path)
    load_s = time.perf_counter() - t0
    episodes = load_episodes(episodes_path)
    loaded = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    record = run_episode(grid_map, episodes[0], method=method, reasoner=_reasoner_for(method),
                         env_name=grid_map.name, index=0, keep_path=False)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB on Linux
    return {"method": method, "peak_mb": peak / 1024, "loaded_mb": loaded / 1024,
            "map_load_s": load_s,
            "steps": record.steps, "ms_per_step": record.ms_per_step}


def peak_memory(building_map: GridMap, episodes: EpisodeSet, methods: list[str]
                ) -> dict[str, dict[str, Any]]:
    """:func:`one_episode` of each method, each in a process of its own."""
    out: dict[str, dict[str, Any]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        map_path, ep_path = Path(tmp) / "b.map.yaml", Path(tmp) / "b.episodes.yaml"
        save_map(building_map, map_path)
        save_episodes(episodes, ep_path)
        for m in methods:
            done = subprocess.run([sys.executable, __file__, "--one-episode", str(map_path),
                                   str(ep_path), m], capture_output=True, text=True,
                                  check=True)
            out[m] = json.loads(done.stdout.strip().splitlines()[-1])
    return out


def slope(cells: list[float], values: list[float]) -> float:
    """The least-squares slope of log(values) against log(cells)."""
    xs, ys = [math.log(c) for c in cells], [math.log(v) for v in values]
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys, strict=True)) / \
        sum((x - mx) ** 2 for x in xs)


def plot(rows: list[Row], memory: dict[int, dict[str, dict[str, Any]]], methods: list[str],
         path: str) -> None:
    """ms per step (and, when measured, peak memory) against cells, log-log."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = 2 if memory else 1
    fig, axes = plt.subplots(1, panels, figsize=(5.2 * panels, 4.2), layout="constrained",
                             squeeze=False)
    for m in methods:
        mine = [r for r in rows if r.method == m]
        cells = [r.shape[0] * r.shape[1] for r in mine]
        axes[0, 0].loglog(cells, [r.ms_per_step for r in mine], "o-",
                          label=f"{m} (slope {slope(cells, [r.ms_per_step for r in mine]):.2f})"
                          if len(mine) > 1 else m)
        if memory:
            sizes = sorted(memory)
            axes[0, 1].loglog([n * n for n in sizes], [memory[n][m]["peak_mb"] for n in sizes],
                              "o-", label=m)
    axes[0, 0].set(xlabel="cells", ylabel="median ms per decision step",
                   title="decision step against building size")
    axes[0, 0].legend(fontsize=8)
    if memory:
        axes[0, 1].set(xlabel="cells", ylabel="peak resident MB (one episode, a process)",
                       title="peak memory of one episode")
        axes[0, 1].axhline(2048, color="grey", linestyle=":", linewidth=1, label="2 GB")
        axes[0, 1].legend(fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def markdown(rows: list[Row], methods: list[str], what: str) -> str:
    """Two tables: decision ms per step (with median steps), and whole-episode ms."""
    head = "| " + " | ".join(["env", "size", *methods]) + " |"
    rule = "|---|---|" + "---:|" * len(methods)
    envs = list(dict.fromkeys(r.env for r in rows))
    step = [f"median ms per decision step ({what}); in brackets: median steps", "", head,
            rule]
    whole = [f"median ms per whole episode, simulator included ({what})", "", head, rule]
    for env in envs:
        mine = {r.method: r for r in rows if r.env == env}
        shape = next(iter(mine.values())).shape
        lead = f"| {env} | {shape[0]}x{shape[1]} | "
        step.append(lead + " | ".join(f"{mine[m].ms_per_step:.3f} ({mine[m].steps:.0f})"
                                      if m in mine else "–" for m in methods) + " |")
        whole.append(lead + " | ".join(f"{1000 * mine[m].episode_s:.0f}"
                                       if m in mine else "–" for m in methods) + " |")
    return "\n".join(step) + "\n\n" + "\n".join(whole) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--methods", help="comma-separated (default: every registered one)")
    parser.add_argument("--episodes", type=int, default=None,
                        help="episodes per built-in environment (default: all 10)")
    parser.add_argument("--scaling-episodes", type=int, default=3,
                        help="episodes per generated building (default: 3)")
    parser.add_argument("--sizes", default=",".join(map(str, SIZES)),
                        help="side lengths of the generated buildings")
    parser.add_argument("--repeats", type=int, default=1,
                        help="run each episode this many times and take its median ms per "
                             "step (on a loaded machine; default 1)")
    parser.add_argument("--skip-builtin", action="store_true")
    parser.add_argument("--skip-scaling", action="store_true")
    parser.add_argument("--json", help="also write the numbers to this file")
    parser.add_argument("--peak-memory", action="store_true",
                        help="also the peak memory of one episode a (size, method), each in "
                             "a fresh process")
    parser.add_argument("--plot", help="draw the scaling figures (log-log) into this PNG")
    parser.add_argument("--one-episode", nargs=3, metavar=("MAP", "EPISODES", "METHOD"),
                        help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.one_episode:
        print(json.dumps(one_episode(*args.one_episode)))
        return 0
    methods = args.methods.split(",") if args.methods else POLICIES.names()
    for m in methods:
        POLICIES.get(m)
    result: dict[str, Any] = {"python": platform.python_version(),
                              "machine": platform.machine(), "methods": methods}
    if not args.skip_builtin:
        rows = [measure(name, load_env(name), load_env_episodes(name), m, args.episodes,
                        args.repeats) for name in ENV_NAMES for m in methods]
        sys.stdout.write(markdown(rows, methods, "built-in environments, rules") + "\n")
        sys.stdout.flush()
        result["builtin"] = [r.to_dict() for r in rows]
    if not args.skip_scaling:
        # One untimed episode a method first (imports, first calls), or the smallest
        # building's figures carry the process's start-up.
        warm = generate(scaled_recipe(50))
        for m in methods:
            measure("warm-up", warm.map, warm.episodes, m, 1)
        rows = []
        memory: dict[int, dict[str, dict[str, Any]]] = {}
        generated: dict[int, float] = {}
        for n in (int(s) for s in args.sizes.split(",")):
            t0 = time.perf_counter()
            building = generate(scaled_recipe(n))
            generated[n] = time.perf_counter() - t0
            print(f"generated {n}x{n} in {generated[n]:.2f} s", file=sys.stderr)
            for m in methods:
                rows.append(measure(f"h-shape-{n}", building.map, building.episodes, m,
                                    args.scaling_episodes, args.repeats))
                print(f"  {m}: {rows[-1].ms_per_step:.3f} ms/step", file=sys.stderr)
            if args.peak_memory:
                memory[n] = peak_memory(building.map, building.episodes, methods)
                print("  peak MB: " + ", ".join(f"{m} {v['peak_mb']:.0f}"
                                                 for m, v in memory[n].items()),
                      file=sys.stderr)
            del building
        sys.stdout.write(markdown(rows, methods, "generated H-shape buildings, rules") + "\n")
        if len(generated) > 1:
            cells = [n * n for n in generated]
            slopes = {m: slope(cells, [r.ms_per_step for r in rows if r.method == m])
                      for m in methods}
            sys.stdout.write("log-log slope of median ms per decision step against cells, "
                             f"{min(generated)}x{min(generated)} to "
                             f"{max(generated)}x{max(generated)}: " +
                             ", ".join(f"{m} {v:.2f}" for m, v in slopes.items()) + "\n\n")
        if memory:
            sys.stdout.write("peak resident memory of one episode (MB, a fresh process that "
                             "loads the map file; episode 0)\n\n| size | " +
                             " | ".join(methods) + " |\n|---|" + "---:|" * len(methods) +
                             "\n" + "".join(f"| {n}x{n} | " + " | ".join(
                                 f"{memory[n][m]['peak_mb']:.0f}" for m in methods) + " |\n"
                                 for n in memory) + "\n")
            sys.stdout.write("loading the map file (signnav-map/1 text): " + ", ".join(
                f"{n}x{n} {statistics.median(v['map_load_s'] for v in memory[n].values()):.1f} s"
                for n in memory) + " (median over the processes)\n")
        sys.stdout.write("generation: " + ", ".join(f"{n}x{n} {s:.1f} s"
                                                    for n, s in generated.items()) + "\n")
        result["scaling"] = [r.to_dict() for r in rows]
        result["generation_s"] = {str(n): s for n, s in generated.items()}
        result["peak_memory"] = {str(n): v for n, v in memory.items()}
        if args.plot:
            plot(rows, memory, methods, args.plot)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(result, fh, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
