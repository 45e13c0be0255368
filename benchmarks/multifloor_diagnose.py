"""Where the steps of a multi-floor episode go: per episode, each visit to a floor and
what it cost against the shortest way.

Run from the repository root (serially, in this process)::

    .venv/bin/python benchmarks/multifloor_diagnose.py --split tune --methods signnav,ours
    .venv/bin/python benchmarks/multifloor_diagnose.py --split tune --building mf-block-t

For each episode (the suite's, as ``signnav bench --suite multifloor`` runs them) it prints
SPL, the steps and the shortest length, and one item a visit to a floor: the floor, the
steps spent there, and how the visit ended (``ride`` up or down, ``goal``, ``end``).
The steps are split into:

* ``wrong``: steps on floors that are not the goal's, beyond the way from where the
  agent arrived there to the floor's nearest stairs or lift (a wrong floor searched, or
  a search for stairs or a lift longer than the way to them);
* ``goal-floor``: steps on the goal's floor beyond its shortest way from where the agent
  arrived to the goal (the single-floor search);
* ``rides``: rides beyond the shortest way's.

The summary line sums them over the episodes, for each method: where the SPL is lost.
"""

from __future__ import annotations

import argparse
import sys
from collections import defaultdict

import numpy as np

from signnav.evaluation.runner import run_episode
from signnav.evaluation.suite import load_spec, suite_envs
from signnav.planning.levels import level_distances, wave_distances
from signnav.world.levels import MultiLevelMap


def visits(levels: list[int]) -> list[tuple[int, int, int]]:
    """(level, first index, last index) of each run of one level in ``levels``."""
    out: list[tuple[int, int, int]] = []
    start = 0
    for i in range(1, len(levels) + 1):
        if i == len(levels) or levels[i] != levels[start]:
            out.append((levels[start], start, i - 1))
            start = i
    return out


def diagnose(building: MultiLevelMap, path: list[tuple[int, int]], levels: list[int],
             goal: str) -> dict[str, object]:
    """The steps of one episode split as the module doc says."""
    goal_masks = building.goal_mask(goal)
    goal_levels = set(building.room_levels(goal))
    sources = [(int(lv), (int(r), int(c))) for lv, r, c in np.argwhere(goal_masks)]
    to_goal = level_distances(building.free, building.links, sources)
    wrong = goal_floor = 0
    items = []
    for lv, a, b in visits(levels):
        steps = b - a  # moves on the level (a ride's cost is counted apart)
        ended = "goal" if b == len(levels) - 1 and lv in goal_levels else (
            "end" if b == len(levels) - 1 else ("up" if levels[b + 1] > lv else "down"))
        arrive = path[a]
        if lv in goal_levels:
            # shortest from arrival to the goal on this floor (via other floors counts too)
            best = int(to_goal[lv][arrive])
            extra = steps - best if ended == "goal" else steps
            goal_floor += max(0, extra)
        else:
            # on a floor without the goal: beyond the way from where it arrived to the
            # nearest stairs or lift of the floor
            here = wave_distances(building.free[lv], {arrive: 0})
            exits = [int(here[cell]) for link in building.links
                     if (cell := link.cell_on(lv)) is not None and here[cell] >= 0]
            extra = steps - min(exits, default=0)
            wrong += max(0, extra)
        items.append(f"{building.levels[lv].floor}:{steps}{ended[0]}")
    return {"visits": " ".join(items), "wrong": wrong, "goal_floor": goal_floor}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--split", default="tune", choices=["tune", "test"])
    ap.add_argument("--methods", default="signnav,ours")
    ap.add_argument("--building", action="append", default=None,
                    help="Only this building (repeatable).")
    args = ap.parse_args(argv)
    methods = args.methods.split(",")
    totals: dict[str, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    for spec in suite_envs("multifloor", args.split):
        if args.building and spec.name not in args.building:
            continue
        building, episodes = load_spec(spec)
        assert isinstance(building, MultiLevelMap)
        for i, ep in enumerate(episodes.episodes):
            goal_floors = [building.levels[lv].floor for lv in building.room_levels(ep.goal)]
            line = [f"{spec.name} #{i} {ep.goal} floor {ep.floor}->{goal_floors}"]
            for method in methods:
                rec = run_episode(building, ep, method=method, env_name=spec.name, index=i)
                d = diagnose(building, rec.path, rec.extra["levels"], rec.goal)
                t = totals[method]
                t["spl"] += rec.spl
                t["n"] += 1
                t["steps"] += rec.steps
                t["shortest"] += rec.shortest or 0
                t["wrong"] += float(d["wrong"])  # type: ignore[arg-type]
                t["goal_floor"] += float(d["goal_floor"])  # type: ignore[arg-type]
                line.append(f"  {method:8s} SPL {rec.spl:.2f} {rec.steps:4d}/{rec.shortest:<4d} "
                            f"wrong {d['wrong']:4d} goal-floor {d['goal_floor']:4d} "
                            f"q {rec.llm_calls:2d} | {d['visits']}")
            print("\n".join(line), flush=True)
    for method, t in totals.items():
        n = t["n"] or 1
        extra = t["steps"] - t["shortest"]
        print(f"{method}: SPL {t['spl'] / n:.3f} over {int(t['n'])} episodes; extra steps "
              f"{int(extra)}: wrong floors {int(t['wrong'])}, goal floor "
              f"{int(t['goal_floor'])}, rides and the rest "
              f"{int(extra - t['wrong'] - t['goal_floor'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
