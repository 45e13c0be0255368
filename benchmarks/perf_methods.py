"""Milliseconds per decision step, per method: on the built-in environments, and as maps grow.

Run from the repository root (serially, in this process, so no pool skews the clock)::

    .venv/bin/python benchmarks/perf_methods.py                  # both parts, every method
    .venv/bin/python benchmarks/perf_methods.py --methods frontier,ours --episodes 3
    .venv/bin/python benchmarks/perf_methods.py --skip-builtin --sizes 50,100,200,500
    .venv/bin/python benchmarks/perf_methods.py --json perf.json

Part 1 runs every episode of each built-in environment with the ``rules`` reasoner.
Part 2 scales the ``large-h-shape`` recipe to square buildings of 50 x 50 up to
500 x 500 (the same layout, room sizes and signage in proportion) and runs the first
episodes of each. Every number quoted is a median over episodes; ``ms/step`` is the
policy's decision time per step as :func:`signnav.evaluation.runner.run_episode`
measures it (the simulator's own step is not in it).
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from dataclasses import dataclass
from typing import Any

from signnav.buildings.build import recipe_path
from signnav.buildings.catalog import ENV_NAMES, load_env, load_env_episodes
from signnav.buildings.generate import generate
from signnav.buildings.recipe import Recipe, load_recipe
from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.runner import run_episode
from signnav.policies import POLICIES
from signnav.policies.base import needs_reasoner
from signnav.world.episodes import EpisodeSet
from signnav.world.grid import GridMap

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
            count: int | None) -> Row:
    records: list[EpisodeRecord] = []
    walls: list[float] = []
    for i in range(min(count or len(episodes), len(episodes))):
        reasoner = None
        if needs_reasoner(method):
            from signnav.reasoning import make_reasoner

            reasoner = make_reasoner("rules")
        t0 = time.perf_counter()
        records.append(run_episode(grid_map, episodes[i], method=method, reasoner=reasoner,
                                   env_name=name, index=i, keep_path=False))
        walls.append(time.perf_counter() - t0)
    return Row(env=name, shape=grid_map.shape, method=method, episodes=len(records),
               ms_per_step=statistics.median(r.ms_per_step for r in records),
               steps=statistics.median(r.steps for r in records),
               episode_s=statistics.median(walls),
               sr=sum(r.success for r in records) / len(records))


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
    parser.add_argument("--skip-builtin", action="store_true")
    parser.add_argument("--skip-scaling", action="store_true")
    parser.add_argument("--json", help="also write the numbers to this file")
    args = parser.parse_args(argv)
    methods = args.methods.split(",") if args.methods else POLICIES.names()
    for m in methods:
        POLICIES.get(m)
    result: dict[str, Any] = {"python": platform.python_version(),
                              "machine": platform.machine(), "methods": methods}
    if not args.skip_builtin:
        rows = [measure(name, load_env(name), load_env_episodes(name), m, args.episodes)
                for name in ENV_NAMES for m in methods]
        sys.stdout.write(markdown(rows, methods, "built-in environments, rules") + "\n")
        sys.stdout.flush()
        result["builtin"] = [r.to_dict() for r in rows]
    if not args.skip_scaling:
        rows = []
        for n in (int(s) for s in args.sizes.split(",")):
            t0 = time.perf_counter()
            building = generate(scaled_recipe(n))
            gen_s = time.perf_counter() - t0
            print(f"generated {n}x{n} in {gen_s:.2f} s", file=sys.stderr)
            rows += [measure(f"h-shape-{n}", building.map, building.episodes, m,
                             args.scaling_episodes) for m in methods]
        sys.stdout.write(markdown(rows, methods, "generated H-shape buildings, rules") + "\n")
        result["scaling"] = [r.to_dict() for r in rows]
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(result, fh, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
