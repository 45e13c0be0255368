"""Seconds to draw what the agent knew and believed, on the largest built-in map.

1. ``signnav run --figure``: the figure of a ``noisy-polycam`` (251 x 137) episode of
   ``ours`` at three steps and at the default steps (the episode's run, with its capture,
   is timed apart from the drawing).
2. ``signnav report``: the HTML report of a ``noisy-polycam`` bench of ``ours`` and
   ``frontier`` (first 3 episodes each; three replays of ``ours``, each about 400-900
   steps, re-run and animated).
3. ``signnav run --animation``: GIFs of the longest ``noisy-polycam`` episodes, over
   1,000 steps (``frontier``, no belief panel) and close to it (``ours`` asking at every
   step, so every frame is a question step and the two panels are drawn), with the
   default bound of 120 frames; the file size is printed.

Each figure is the best of ``--repeat`` runs (default 3), to damp a busy machine. A
benchmark, not a test.

    .venv/bin/python benchmarks/pictures_speed.py
"""

from __future__ import annotations

import argparse
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.evaluation.bench import run_bench
from signnav.evaluation.suite import builtin_env
from signnav.visualisation.animation import render_animation
from signnav.visualisation.capture import capture_episode, even_steps
from signnav.visualisation.figure import render_frames_figure
from signnav.visualisation.report import write_report

ENV = "noisy-polycam"


def best(repeat: int, fn: Callable[[], object]) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    grid_map, episodes = load_env(ENV), load_env_episodes(ENV)
    rows, cols = grid_map.shape
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        # 1. Figures.
        record, capture = capture_episode(grid_map, episodes[0], method="ours")
        run_s = best(args.repeat, lambda: capture_episode(grid_map, episodes[0],
                                                          method="ours"))
        three = even_steps(capture.available(), 3)
        four = even_steps(capture.available(), 4)
        for steps in (three, four):
            frames = capture.frames(record.path, steps)
            fig_s = best(args.repeat, lambda f=frames: render_frames_figure(
                f, tmp / "fig.png", title="ours", goal=record.goal))
            print(f"figure  {ENV} ({rows} x {cols}) ours episode 0 ({record.steps} steps) "
                  f"at steps {steps}: draw {fig_s:.2f} s, run with capture {run_s:.2f} s, "
                  f"together {fig_s + run_s:.2f} s")
        # 2. Report.
        bench = tmp / "bench"
        t0 = time.perf_counter()
        run_bench(bench, envs=[builtin_env(ENV)], methods=["frontier", "ours"], episodes=3)
        bench_s = time.perf_counter() - t0
        report_s = best(args.repeat, lambda: write_report(bench, tmp / "report.html"))
        size = (tmp / "report.html").stat().st_size / 1e6
        print(f"report  {ENV} bench of frontier and ours, 3 episodes each (bench itself "
              f"{bench_s:.1f} s): report {report_s:.2f} s, {size:.2f} MB")
        # 3. Animations.
        out = tmp / "anim.gif"
        for method, index in (("frontier", 2), ("ours:query=every-step", 2)):

            def animate(m: str = method, i: int = index) -> tuple[int, int]:
                rec, cap = capture_episode(grid_map, episodes[i], method=m)
                render_animation(cap.frames(rec.path, cap.select(120)), out,
                                 total=cap.steps, title=m)
                return rec.steps, len(cap.select(120))

            steps_n, frames_n = animate()
            anim_s = best(args.repeat, animate)
            print(f"animate {ENV} {method} episode {index} ({steps_n} steps, {frames_n} "
                  f"frames): {anim_s:.2f} s run and draw, GIF {out.stat().st_size / 1e6:.2f} MB")


if __name__ == "__main__":
    main()
