"""What an episode costs with the camera and the OCR reader, and where the time goes.

Runs episodes with ``--sensor camera --perception ocr`` (rapidocr) in this process, one
after another, and prints per episode its wall time, steps, milliseconds a step, how many
frames the reader looked at (the rest had no plate that could be read newly), how many
crops it read, and the reader's own times (preview candidates, crop render, glyphs,
detection + recognition); then the medians. ``--json`` writes the rows; ``--compare``
sets two such files side by side (the same episodes before and after a change, each run
on its own tree) with the ratio of the medians:

    PYTHONPATH=/tmp/before/src .venv/bin/python benchmarks/ocr_speed.py --json /tmp/a.json
    .venv/bin/python benchmarks/ocr_speed.py --json /tmp/b.json
    .venv/bin/python benchmarks/ocr_speed.py --compare /tmp/a.json /tmp/b.json

The default set is the first episode of frontier, ours and signnav on large-offices and
large-l-shape (the first one's wall time includes building the camera rig of its map;
later episodes on the same map reuse it, as a benchmark worker does).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path
from typing import Any

KEYS = ("wall_s", "steps", "ms_per_step", "looked_at", "reads", "readings")


def run(envs: list[str], methods: list[str], episodes: int, sensor: str) -> list[dict[str, Any]]:
    from signnav.buildings.catalog import load_env, load_env_episodes
    from signnav.evaluation.runner import run_episode
    from signnav.perception.engines import make_engine

    make_engine("rapidocr")  # loaded once per process, as a benchmark worker does
    rows = []
    for env in envs:
        grid_map, eps = load_env(env), load_env_episodes(env)
        for method in methods:
            for ep in range(min(episodes, len(eps))):
                t0 = time.perf_counter()
                rec = run_episode(grid_map, eps[ep], method=method, env_name=env, index=ep,
                                  sensor=sensor, perception="ocr")
                wall = time.perf_counter() - t0
                p = rec.extra["perception"]
                row = {"env": env, "method": method, "episode": ep, "wall_s": round(wall, 3),
                       "steps": rec.steps, "spl": round(rec.spl, 4),
                       "ms_per_step": round(1000 * wall / max(1, rec.steps), 2),
                       "looked_at": p["frames"] - p.get("idle_frames", 0),
                       "frames": p["frames"], "reads": p["reads"],
                       "readings": p["readings"],
                       **{k: p[k] for k in ("find_s", "render_s", "glyph_s", "ocr_s")}}
                rows.append(row)
                print(f"{env} {method} #{ep}: {wall:.1f} s, {rec.steps} steps, "
                      f"{row['ms_per_step']} ms/step, looked at {row['looked_at']}/"
                      f"{row['frames']} frames, {row['reads']} crops read, "
                      f"find {p['find_s']:.2f} s, crops {p['render_s']:.2f} s, "
                      f"glyphs {p['glyph_s']:.2f} s, OCR {p['ocr_s']:.2f} s", flush=True)
    return rows


def medians(rows: list[dict[str, Any]]) -> dict[str, float]:
    return {k: statistics.median(float(r[k]) for r in rows) for k in KEYS if rows}


def compare(a_path: Path, b_path: Path) -> None:
    a, b = (json.loads(p.read_text()) for p in (a_path, b_path))
    key = lambda r: (r["env"], r["method"], r["episode"])  # noqa: E731
    both = sorted(set(map(key, a["rows"])) & set(map(key, b["rows"])))
    ra = {key(r): r for r in a["rows"]}
    rb = {key(r): r for r in b["rows"]}
    print(f"before: {a_path} ({a.get('load', '?')}); after: {b_path} ({b.get('load', '?')})\n")
    print("| episode | wall s before | after | ratio | steps before | after "
          "| frames looked at before | after | crops read before | after |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for k in both:
        x, y = ra[k], rb[k]
        print(f"| {k[0]} {k[1]} #{k[2]} | {x['wall_s']:.1f} | {y['wall_s']:.1f} | "
              f"{x['wall_s'] / max(y['wall_s'], 1e-9):.1f}x | {x['steps']} | {y['steps']} | "
              f"{x['looked_at']} | {y['looked_at']} | {x['reads']} | {y['reads']} |")
    ma = medians([ra[k] for k in both])
    mb = medians([rb[k] for k in both])
    print("\nmedians: " + "; ".join(
        f"{k} {ma[k]:g} -> {mb[k]:g}" + (f" ({ma[k] / mb[k]:.1f}x)" if mb[k] else "")
        for k in KEYS))
    total_a = sum(ra[k]["wall_s"] for k in both)
    total_b = sum(rb[k]["wall_s"] for k in both)
    print(f"total wall: {total_a:.1f} s -> {total_b:.1f} s ({total_a / total_b:.1f}x)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--env", action="append", help="repeatable (default: large-offices, "
                    "large-l-shape)")
    ap.add_argument("--methods", default="frontier,ours,signnav")
    ap.add_argument("--episodes", type=int, default=1, help="the first N of each env")
    ap.add_argument("--sensor", default="camera")
    ap.add_argument("--json", type=Path, help="write the rows here")
    ap.add_argument("--compare", nargs=2, type=Path, metavar=("BEFORE", "AFTER"))
    args = ap.parse_args()
    if args.compare:
        compare(*args.compare)
        return
    load = f"load average at start {os.getloadavg()[0]:.1f}"
    print(load, file=sys.stderr)
    rows = run(args.env or ["large-offices", "large-l-shape"], args.methods.split(","),
               args.episodes, args.sensor)
    m = medians(rows)
    print("medians: " + "; ".join(f"{k} {v:g}" for k, v in m.items()))
    load_end = f"load average at end {os.getloadavg()[0]:.1f}"
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"rows": rows, "load": f"{load}, {load_end}"},
                                        indent=1) + "\n")


if __name__ == "__main__":
    main()
