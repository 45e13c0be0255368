"""More imported floor plans to tune on: six annotations of the suite's plans that are not
in the generalisation suite (other numberings, sign styles and seeds; none is a `test`
building's combination), 8 episodes each.

The `imported` family has only two `tune` buildings, too few to find why a method fails
on real walls. These six were made after the `test` split was fixed and looked at, to
diagnose on the `tune` side of the line; they are not a score to report.

    .venv/bin/python benchmarks/imported_tuning.py [--methods frontier,ours,signnav]
"""

from __future__ import annotations

import argparse
import statistics
from concurrent.futures import ProcessPoolExecutor

from signnav.buildings.annotate import AnnotateOptions, Numbering, annotate_file
from signnav.buildings.generalisation import suite_dir
from signnav.buildings.generate import Building
from signnav.evaluation.runner import run_episode
from signnav.reasoning import make_reasoner
from signnav.text.signs import SignStyle
from signnav.world.episodes import EpisodeSet
from signnav.world.grid import GridMap

#: name, plan (in the suite's plans/), numbering, first number, prefix, sign style, seed.
PLANS: tuple[tuple[str, str, Numbering, int, str, SignStyle, int], ...] = (
    ("willow-sequential", "willow-2010-02-18-0.10.yaml", "sequential", 101, "", "words", 13001),
    ("willow-compass", "willow-2010-02-18-0.10.yaml", "odd-even", 201, "", "compass", 13002),
    ("office-sequential", "office-plan.png", "sequential", 101, "", "compound", 13003),
    ("office-wings", "office-plan.png", "wings", 1, "5-", "prefix", 13004),
    ("wings-odd-even", "wings-plan.png", "odd-even", 101, "", "words", 13005),
    ("wings-wings", "wings-plan.png", "wings", 1, "", "compass", 13006),
)


def building(index: int) -> Building:
    """The annotated plan ``PLANS[index]`` with its 8 episodes."""
    name, plan, numbering, start, prefix, style, seed = PLANS[index]
    options = AnnotateOptions(numbering=numbering, start=start, prefix=prefix, seed=seed,
                              episodes=8, sign_style=style)
    return annotate_file(suite_dir() / "plans" / plan, options, name=name)


def score(grid_map: GridMap, episodes: EpisodeSet, method: str, llm: str
          ) -> tuple[list[float], list[bool]]:
    """SPL and success of ``method`` on each of ``episodes``."""
    spls, wins = [], []
    for i, episode in enumerate(episodes.episodes):
        rec = run_episode(grid_map, episode, method=method, reasoner=make_reasoner(llm),
                          env_name=grid_map.name, index=i, keep_path=False)
        spls.append(rec.spl)
        wins.append(rec.success)
    return spls, wins


def arguments(doc: str) -> argparse.Namespace:
    """--methods, --llm and --workers."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--methods", default="frontier,ours,signnav")
    parser.add_argument("--llm", default="rules")
    parser.add_argument("--workers", type=int, default=2)
    return parser.parse_args()


def run(job: tuple[int, str, str]) -> tuple[str, str, list[float], list[bool]]:
    index, method, llm = job
    plan = building(index)
    return (PLANS[index][0], method, *score(plan.map, plan.episodes, method, llm))


def main() -> None:
    args = arguments(__doc__)
    methods = args.methods.split(",")
    jobs = [(i, m, args.llm) for m in methods for i in range(len(PLANS))]
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(pool.map(run, jobs))
    print("| plan | " + " | ".join(methods) + " |")
    print("|---|" + "---:|" * len(methods))
    for name, *_ in PLANS:
        cells = [statistics.fmean(r[2]) for m in methods for r in results
                 if r[0] == name and r[1] == m]
        print(f"| {name} | " + " | ".join(f"{c:.2f}" for c in cells) + " |")
    alls = [[s for r in results if r[1] == m for s in r[2]] for m in methods]
    srs = [[w for r in results if r[1] == m for w in r[3]] for m in methods]
    print("| all (SR) | " + " | ".join(f"{statistics.fmean(a):.3f} ({statistics.fmean(w):.2f})"
                                     for a, w in zip(alls, srs, strict=True)) + " |")


if __name__ == "__main__":
    main()
