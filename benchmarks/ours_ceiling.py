"""How high can the paper's method (``ours``, Algorithm 1) go with a perfect reasoner?

``ours`` turns each answer (up, down, left or right of the agent) into a half-plane of
the confidence grid and steers to the centroid of the argmax cells. This script keeps
the method exactly as it is and swaps the reasoner for oracles that know where the goal
is, to separate what the reasoner loses from what the half-plane update itself costs:

* ``rules``: signnav's offline reasoner (what ``signnav bench`` uses);
* ``oracle-line``: the true answer to the paper's question, the region that holds the
  goal along the axis it is farther on (the goal cell nearest the agent);
* ``oracle-specific``: of the regions that hold the goal, the one with the fewest cells
  the agent has not seen (the most specific true answer).

Each reasoner runs with the default query policy (``on-new-information``) and with
``every-step``, on all seven built-in environments (70 episodes). Prints overall and
per-environment SPL and the questions per step. The oracles read the ground-truth map:
they exist only in this script, as an upper bound, and are no method of signnav's.

    .venv/bin/python benchmarks/ours_ceiling.py            # about a minute on 2 cores
    .venv/bin/python benchmarks/ours_ceiling.py --workers 1
"""

from __future__ import annotations

import argparse
import statistics
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from signnav.agent.memory import Snapshot
from signnav.buildings.catalog import ENV_NAMES, load_env, load_env_episodes
from signnav.evaluation.runner import run_episode
from signnav.reasoning import make_reasoner
from signnav.reasoning.base import (
    ActionChoice,
    HistoryItem,
    Reasoner,
    Region,
    RegionPrediction,
    Usage,
)
from signnav.reasoning.rules import region_of
from signnav.text.goals import extract_goal
from signnav.world.grid import GridMap

REASONERS = ("rules", "oracle-line", "oracle-specific")
QUERIES = ("on-new-information", "every-step")


class OracleRegion:
    """Answers the region question from the ground truth (see the module docstring)."""

    name = "oracle"

    def __init__(self, grid_map: GridMap, mode: str) -> None:
        self.grid_map = grid_map
        self.mode = mode
        self.usage = Usage()
        self._goal = ""
        self._cells: list[tuple[int, int]] = []

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        self.usage.calls += 1
        if goal != self._goal:
            rows, cols = np.nonzero(self.grid_map.goal_mask(goal))
            self._cells = [(int(r), int(c)) for r, c in zip(rows, cols, strict=True)]
            self._goal = goal
        r, c = snapshot.position
        gr, gc = min(self._cells, key=lambda g: abs(g[0] - r) + abs(g[1] - c))
        region = region_of(gr - r, gc - c)
        if self.mode == "specific":
            unseen = ~snapshot.explored
            holding: list[tuple[int, Region]] = []
            if gr < r:
                holding.append((int(unseen[:r].sum()), "up"))
            if gr > r:
                holding.append((int(unseen[r + 1:].sum()), "down"))
            if gc < c:
                holding.append((int(unseen[:, :c].sum()), "left"))
            if gc > c:
                holding.append((int(unseen[:, c + 1:].sum()), "right"))
            if holding:
                region = min(holding)[1]
        return RegionPrediction(region=region, reasoning="oracle", pattern="",
                                target=(gr, gc), evidence="sign")

    def choose_action(self, snapshot: Snapshot, goal: str, history: Sequence[HistoryItem],
                      **_: object) -> ActionChoice:
        raise NotImplementedError("the oracle only answers the region question")

    def extract_goal(self, command: str) -> str:
        return extract_goal(command)


def run_env(job: tuple[str, str, str]) -> tuple[str, str, str, list[float], int, int]:
    """SPLs of ``ours`` on one environment, and its questions and steps."""
    reasoner_name, query, env = job
    grid_map = load_env(env)
    spls: list[float] = []
    calls = steps = 0
    for i, episode in enumerate(load_env_episodes(env).episodes):
        reasoner: Reasoner = make_reasoner("rules") if reasoner_name == "rules" else \
            OracleRegion(grid_map, reasoner_name.removeprefix("oracle-"))
        rec = run_episode(grid_map, episode, method="ours", reasoner=reasoner,
                          options={"query": query}, env_name=env, index=i, keep_path=False)
        spls.append(rec.spl)
        calls += rec.llm_calls
        steps += rec.steps
    return reasoner_name, query, env, spls, calls, steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    jobs = [(r, q, e) for r in REASONERS for q in QUERIES for e in ENV_NAMES]
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(pool.map(run_env, jobs))
    short = [e.split("-", 1)[1] if e.startswith("small") else e for e in ENV_NAMES]
    print("| reasoner | query | SPL | questions/step | " + " | ".join(short) + " |")
    print("|---|---|---:|---:|" + "---:|" * len(ENV_NAMES))
    for r in REASONERS:
        for q in QUERIES:
            rows = [x for x in results if x[0] == r and x[1] == q]
            spls = [s for x in rows for s in x[3]]
            calls = sum(x[4] for x in rows)
            steps = sum(x[5] for x in rows)
            per = {x[2]: statistics.fmean(x[3]) for x in rows}
            cells = " | ".join(f"{per[e]:.2f}" for e in ENV_NAMES)
            print(f"| {r} | {q} | **{statistics.fmean(spls):.3f}** | {calls / steps:.3f} "
                  f"| {cells} |")


if __name__ == "__main__":
    main()
