"""How each method uses answers of a known quality: the simulated model at accuracy P.

Runs ``ours``, ``signnav:rules=false`` (the model's answers alone) and ``signnav`` (the
model fused with signnav's own reading of signs and numbering) with
``--llm simulated:accuracy=P`` for P in 0.25 (chance: one of four regions), 0.5, 0.7,
0.9 and 1.0, plus ``frontier`` and ``signnav`` with ``rules`` as references, and writes
a Markdown table and a plot. The simulated model is a measuring device that reads the
true map (signnav.reasoning.simulated); no robot has one.

    .venv/bin/python benchmarks/answer_quality.py                       # the seven
    .venv/bin/python benchmarks/answer_quality.py --suite generalisation --split test

Each P is run with ``--seeds`` seeds of the simulated answers (default 5) and the table
gives the mean over them: which answers come out wrong is random, and on the seven one
seed's SPL at P = 0.5 moves by +-0.06 from seed to seed, more than the differences
between methods; the spread of the per-seed means is printed beside each mean.
"""

from __future__ import annotations

import argparse
import statistics
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from signnav.evaluation.runner import run_episode
from signnav.evaluation.suite import EnvSpec, load_spec, suite_envs
from signnav.reasoning import make_reasoner

ACCURACIES = (0.25, 0.5, 0.7, 0.9, 1.0)
MODEL_METHODS = ("ours", "signnav:rules=false", "signnav")
REFERENCES = (("frontier", "rules"), ("signnav", "rules"))


def run_env(job: tuple[EnvSpec, str, str]) -> tuple[str, str, str, list[float], int, int]:
    spec, method, llm = job
    grid_map, episodes = load_spec(spec)
    spls: list[float] = []
    calls = steps = 0
    for i, episode in enumerate(episodes.episodes):
        rec = run_episode(grid_map, episode, method=method, reasoner=make_reasoner(llm),
                          env_name=spec.name, index=i, keep_path=False)
        spls.append(rec.spl)
        calls += rec.llm_calls
        steps += rec.steps
    return spec.name, method, llm, spls, calls, steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", default="paper")
    parser.add_argument("--split", default=None)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seeds", type=int, default=5,
                        help="seeds of the simulated answers per accuracy (mean reported)")
    parser.add_argument("--out", default="docs/answer-quality",
                        help="writes OUT.md and OUT.png")
    args = parser.parse_args()
    envs = suite_envs(args.suite, split=args.split)
    seeds = range(args.seeds)
    combos = [(m, f"simulated:accuracy={p}:seed={s}") for p in ACCURACIES
              for m in MODEL_METHODS for s in seeds]
    combos += list(REFERENCES)
    jobs = [(e, m, llm) for m, llm in combos for e in envs]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(pool.map(run_env, jobs))
    wall = time.perf_counter() - t0

    def cell(method: str, llm: str) -> tuple[float, float, float]:
        """Mean SPL over the seeds, its spread (std of the per-seed means; 0 for one
        seed or a reference), and questions per step."""
        llms = [f"{llm}:seed={s}" for s in seeds] if llm.startswith("simulated") else [llm]
        means = []
        for name in llms:
            spls = [s for r in results if r[1] == method and r[2] == name for s in r[3]]
            means.append(statistics.fmean(spls))
        rows = [r for r in results if r[1] == method and r[2] in llms]
        spread = statistics.pstdev(means) if len(means) > 1 else 0.0
        return (statistics.fmean(means), spread,
                sum(r[4] for r in rows) / max(1, sum(r[5] for r in rows)))

    title = args.suite + (f" ({args.split} split)" if args.split else "")
    n = sum(len(r[3]) for r in results if r[1] == "frontier")
    lines = [f"Answer quality on the {title} suite: {len(envs)} buildings, {n} episodes, "
             f"SPL as the mean over {args.seeds} seeds of the simulated answers, +- the "
             f"spread of the per-seed means (questions per step). Command: `.venv/bin/python "
             f"benchmarks/answer_quality.py --suite {args.suite}"
             + (f" --split {args.split}" if args.split else "")
             + (f" --seeds {args.seeds}" if args.seeds != 5 else "")
             + (f" --out {args.out}" if args.out != "docs/answer-quality" else "")
             + f"` ({wall:.0f} s).", "",
             "| method | " + " | ".join(f"P = {p:g}" for p in ACCURACIES) + " |",
             "|---|" + "---:|" * len(ACCURACIES)]
    for m in MODEL_METHODS:
        cells = [cell(m, f"simulated:accuracy={p}") for p in ACCURACIES]
        lines.append(f"| `{m}` | " + " | ".join(f"{s:.3f} +- {d:.3f} ({q:.3f})"
                                                for s, d, q in cells) + " |")
    for m, llm in REFERENCES:
        s, _, q = cell(m, llm)
        lines.append(f"| `{m}` with `{llm}` (reference) | " +
                     " | ".join([f"{s:.3f} ({q:.3f})"] * len(ACCURACIES)) + " |")
    table = "\n".join(lines)
    print(table)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix(".md").write_text(table + "\n", encoding="utf-8")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
    for m in MODEL_METHODS:
        ax.plot(ACCURACIES, [cell(m, f"simulated:accuracy={p}")[0] for p in ACCURACIES],
                marker="o", label=m)
    for m, llm in REFERENCES:
        ax.axhline(cell(m, llm)[0], linestyle="--", linewidth=1, color="grey")
        ax.annotate(f"{m} ({llm})", (ACCURACIES[0], cell(m, llm)[0]), fontsize=7,
                    xytext=(0, 2), textcoords="offset points")
    ax.set_xlabel("accuracy P of the simulated model's region answers")
    ax.set_ylabel("SPL")
    ax.set_title(f"Answer quality ({title})")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(out.with_suffix(".png"))
    print(f"wrote {out.with_suffix('.md')} and {out.with_suffix('.png')}")


if __name__ == "__main__":
    main()
