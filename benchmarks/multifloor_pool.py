"""A larger pool of buildings of several floors to tune on: the multi-floor suite's
`tune` recipes generated again with other seeds (another carving of rooms, other
unsigned floors and signs, other episodes), each also with its lift taken out where it
has stairs (a building of stair cores only). No `test` recipe is touched.

The suite's `tune` split has 36 episodes; one of them can move a family's SPL by 0.05.
Use this pool, with the split, to tell a gain from noise before looking at `test`::

    .venv/bin/python benchmarks/multifloor_pool.py [--methods signnav,ours] [--seeds 4]
        [--workers 2] [--episodes]

It prints, for each method, SPL and SR per family and overall, the questions a step, and
the extra steps split as `multifloor_diagnose.py` splits them (on floors without the
goal, on the goal's floor, the rest); with ``--episodes`` one line an episode.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from collections import defaultdict
from concurrent.futures import ProcessPoolExecutor
from functools import cache
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from multifloor_diagnose import diagnose

from signnav.buildings.multifloor import (
    MultiFloorBuilding,
    generate_multifloor,
    load_multifloor_recipe,
    multifloor_dir,
)
from signnav.evaluation.runner import run_episode
from signnav.evaluation.suite import suite_envs

#: Seeds of the pool: the recipe's own seed plus this times k, k = 1 ... --seeds.
SEED_STEP = 7717


def pool(seeds: int) -> list[tuple[str, str, int, bool]]:
    """(recipe, family, k, stairs only) of every building of the pool."""
    out = []
    for spec in suite_envs("multifloor", "tune"):
        recipe = load_multifloor_recipe(multifloor_dir() / "recipes" / f"{spec.name}.yaml")
        for k in range(1, seeds + 1):
            out.append((spec.name, spec.group or "", k, False))
            if recipe.cores.stairs is not None and recipe.cores.lift is not None:
                out.append((spec.name, spec.group or "", k, True))
    return out


@cache
def building(name: str, k: int, stairs_only: bool) -> MultiFloorBuilding:
    recipe = load_multifloor_recipe(multifloor_dir() / "recipes" / f"{name}.yaml")
    cores = recipe.cores.model_copy(update={"lift": None}) if stairs_only else recipe.cores
    episodes = recipe.episodes.model_copy(update={"seed": recipe.episodes.seed + 31 * k})
    recipe = recipe.model_copy(update={"seed": recipe.seed + SEED_STEP * k, "cores": cores,
                                       "episodes": episodes,
                                       "name": f"{name}-k{k}{'-s' if stairs_only else ''}"})
    return generate_multifloor(recipe)


def run_one(job: tuple[str, str, int, bool, int, str]) -> dict[str, object]:
    name, family, k, stairs_only, i, method = job
    b = building(name, k, stairs_only)
    ep = b.episodes.episodes[i]
    rec = run_episode(b.map, ep, method=method, env_name=b.map.name, index=i)
    d = diagnose(b.map, rec.path, rec.extra["levels"], rec.goal)
    return {"name": b.map.name, "family": family, "i": i, "method": method,
            "spl": rec.spl, "success": rec.success, "steps": rec.steps,
            "shortest": rec.shortest or 0, "q": rec.llm_calls, "goal": rec.goal,
            "wrong": d["wrong"], "goal_floor": d["goal_floor"], "visits": d["visits"]}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--methods", default="signnav,ours")
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--episodes", action="store_true", help="One line an episode.")
    args = ap.parse_args(argv)
    methods = args.methods.split(",")
    jobs = []
    for name, family, k, stairs_only in pool(args.seeds):
        count = len(building(name, k, stairs_only).episodes.episodes)
        jobs += [(name, family, k, stairs_only, i, m) for i in range(count) for m in methods]
    with ProcessPoolExecutor(args.workers) as ex:
        rows = list(ex.map(run_one, jobs, chunksize=4))
    if args.episodes:
        for r in rows:
            print(f"{r['name']} #{r['i']} {r['goal']} {r['method']:8s} SPL {r['spl']:.2f} "
                  f"{r['steps']}/{r['shortest']} wrong {r['wrong']} goal-floor "
                  f"{r['goal_floor']} q {r['q']} | {r['visits']}")
    by: dict[tuple[str, str], list[dict[str, object]]] = defaultdict(list)
    for r in rows:
        by[(str(r["method"]), str(r["family"]))].append(r)
        by[(str(r["method"]), "all")].append(r)
    print(f"{len(rows) // len(methods)} episodes on "
          f"{len(pool(args.seeds))} buildings")
    print("| method | family | SPL | SR | q/step | extra | other floors | goal floor |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for (method, family), rs in sorted(by.items(), key=lambda kv: (kv[0][0], kv[0][1] == "all",
                                                                    kv[0][1])):
        spl = statistics.fmean(float(r["spl"]) for r in rs)  # type: ignore[arg-type]
        sr = statistics.fmean(float(bool(r["success"])) for r in rs)
        steps = sum(int(r["steps"]) for r in rs)  # type: ignore[call-overload]
        extra = steps - sum(int(r["shortest"]) for r in rs)  # type: ignore[call-overload]
        q = sum(int(r["q"]) for r in rs) / max(1, steps)  # type: ignore[call-overload]
        wrong = sum(int(r["wrong"]) for r in rs)  # type: ignore[call-overload]
        goal_floor = sum(int(r["goal_floor"]) for r in rs)  # type: ignore[call-overload]
        print(f"| {method} | {family} | {spl:.3f} | {sr:.2f} | {q:.3f} | {extra} | {wrong} "
              f"| {goal_floor} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
