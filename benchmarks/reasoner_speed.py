"""Milliseconds a question for the ``rules`` reasoner on the built-in environments.

For each environment, a frontier agent walks each shipped episode; every 10th step the
agent's snapshot is saved, then ``predict_region`` is timed on each saved snapshot (best
of 5 repeats a snapshot, to damp a busy machine). Prints the median and the 90th
percentile a question. A benchmark, not a test: these machines are shared and noisy.

    .venv/bin/python benchmarks/reasoner_speed.py
"""

from __future__ import annotations

import statistics
import time

from signnav.agent.memory import Snapshot
from signnav.buildings.catalog import ENV_NAMES, load_env, load_env_episodes
from signnav.policies import PolicySetup, Task, make_policy
from signnav.reasoning import make_reasoner
from signnav.world.env import NavEnv


def snapshots(name: str, every: int = 10) -> list[tuple[Snapshot, str]]:
    grid_map = load_env(name)
    out: list[tuple[Snapshot, str]] = []
    for ep in load_env_episodes(name).episodes:
        env = NavEnv(grid_map)
        obs, _ = env.reset(options={"start": ep.start, "goal": ep.command})
        policy = make_policy("frontier", PolicySetup())
        policy.reset(Task(goal=env.goal, command=env.command, shape=grid_map.shape,
                          view=env.view, horizon=env.horizon))
        for step in range(env.horizon):
            action = policy.act(obs)
            if action is None:
                break
            if step % every == 0:
                memory = policy.memory  # type: ignore[attr-defined]
                snap = memory.snapshot()
                out.append((Snapshot(occupancy=snap.occupancy.copy(), kinds=snap.kinds.copy(),
                                     labels=dict(snap.labels), explored=snap.explored.copy(),
                                     visited=snap.visited.copy(), position=snap.position,
                                     view=snap.view), env.goal))
            obs, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                break
    return out


def main() -> None:
    print(f"{'env':16s} {'questions':>9s} {'median ms':>10s} {'p90 ms':>8s}")
    for name in ENV_NAMES:
        reasoner = make_reasoner("rules")
        times = []
        for snap, goal in snapshots(name):
            best = float("inf")
            for _ in range(5):
                t0 = time.perf_counter()
                reasoner.predict_region(snap, goal)
                best = min(best, time.perf_counter() - t0)
            times.append(best * 1000)
        times.sort()
        p90 = times[int(0.9 * (len(times) - 1))]
        print(f"{name:16s} {len(times):9d} {statistics.median(times):10.3f} {p90:8.3f}")


if __name__ == "__main__":
    main()
