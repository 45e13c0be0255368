"""``signnav deploy --robot sim`` on every shipped episode of built-in environments.

Runs the deployment loop (the same code path as ``signnav deploy --config
examples/robot-small-h-shape.yaml --episode I --seed I --robot sim``) on each episode, once with a
perfect simulated robot and once with the example config's faults (odometry drift,
settling noise, failed and partial moves), and prints one Markdown row per
(environment, faults): episodes reached, mean decisions, waypoints sent, moves not
reached, refused waypoints, simulated minutes, and the largest distance between where
the robot really ended and where its odometry said (drift the loop cannot see).

    .venv/bin/python benchmarks/deploy_sim.py                         # small-h-shape, large-offices
    .venv/bin/python benchmarks/deploy_sim.py --env noisy-polycam --method signnav
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

import yaml

from signnav.buildings.catalog import load_env_episodes
from signnav.robot.config import loads_config
from signnav.robot.session import make_robot, run_deployment

EXAMPLE = Path(__file__).parents[1] / "examples" / "robot-small-h-shape.yaml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", action="append", help="built-in environment (repeatable)")
    parser.add_argument("--method", default=None, help="override policy.method")
    args = parser.parse_args()
    envs = args.env or ["small-h-shape", "large-offices"]
    base = yaml.safe_load(EXAMPLE.read_text(encoding="utf-8"))
    print("| env | faults | reached | decisions | waypoints | not reached | refused "
          "| sim min | max drift m |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for env in envs:
        episodes = load_env_episodes(env)
        for faults in (False, True):
            doc = dict(base, map=env, log=None)
            doc["calibration"] = {"cell": list(episodes[0].start), "facing": "right"}
            sim = dict(base["robot"]["sim"])
            if not faults:
                sim = {k: v for k, v in sim.items() if k in ("seed", "speed_mps", "odom_start")}
            doc["robot"] = {"sim": sim}
            cfg = loads_config(yaml.safe_dump(doc), source=f"{env} config",
                               base=EXAMPLE.parent)
            rows = []
            for i, ep in enumerate(episodes):  # --episode I --seed I
                robot, clock = make_robot(cfg, "sim", cell=ep.start, seed=i)
                result = run_deployment(cfg, "sim", ep.command, cell=ep.start, robot=robot,
                                        clock=clock, method=args.method)
                drift = robot.true_pose.distance(robot.odom)  # type: ignore[attr-defined]
                rows.append((result, drift))
            n = len(rows)
            print(f"| {env} | {'on' if faults else 'off'} "
                  f"| {sum(r.success for r, _ in rows)}/{n} "
                  f"| {statistics.mean(r.steps for r, _ in rows):.1f} "
                  f"| {statistics.mean(r.moves for r, _ in rows):.1f} "
                  f"| {statistics.mean(r.failed_moves for r, _ in rows):.1f} "
                  f"| {statistics.mean(r.refused for r, _ in rows):.1f} "
                  f"| {statistics.mean(r.elapsed_s for r, _ in rows) / 60:.1f} "
                  f"| {max(d for _, d in rows):.2f} |")


if __name__ == "__main__":
    main()
