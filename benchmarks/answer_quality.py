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
import json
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
                          env_name=spec.name, index=i, keep_path=False, keep_answers=False)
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
                        help="writes OUT.md, OUT.png and OUT.json (the per-episode results)")
    parser.add_argument("--replot", action="store_true",
                        help="redraw OUT.md and OUT.png from OUT.json, running nothing")
    args = parser.parse_args()
    out = Path(args.out)
    if args.replot:
        saved = json.loads(out.with_suffix(".json").read_text(encoding="utf-8"))
        args.suite, args.split, args.seeds = saved["suite"], saved["split"], saved["seeds"]
        n_envs, wall = saved["envs"], saved["wall_s"]
        results = [tuple(r) for r in saved["results"]]
        seeds = range(saved["seeds"])
    else:
        envs = suite_envs(args.suite, split=args.split)
        n_envs = len(envs)
        seeds = range(args.seeds)
        combos = [(m, f"simulated:accuracy={p}:seed={s}") for p in ACCURACIES
                  for m in MODEL_METHODS for s in seeds]
        combos += list(REFERENCES)
        jobs = [(e, m, llm) for m, llm in combos for e in envs]
        t0 = time.perf_counter()
        with ProcessPoolExecutor(args.workers) as pool:
            results = list(pool.map(run_env, jobs))
        wall = time.perf_counter() - t0
        out.parent.mkdir(parents=True, exist_ok=True)
        out.with_suffix(".json").write_text(json.dumps(
            {"suite": args.suite, "split": args.split, "seeds": args.seeds, "envs": n_envs,
             "wall_s": wall, "results": results}) + "\n", encoding="utf-8")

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
    lines = [f"Answer quality on the {title} suite: {n_envs} buildings, {n} episodes, "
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
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix(".md").write_text(table + "\n", encoding="utf-8")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from signnav.visualisation.bench_plots import method_colour

    methods = [*MODEL_METHODS, *(m for m, _ in REFERENCES)]
    fig, ax = plt.subplots(figsize=(7.5, 4.2), dpi=120, layout="constrained")
    for m in MODEL_METHODS:
        cells = [cell(m, f"simulated:accuracy={p}") for p in ACCURACIES]
        ax.errorbar(ACCURACIES, [c[0] for c in cells], yerr=[c[1] for c in cells],
                    marker="o", capsize=3, color=method_colour(m, methods),
                    label=f"{m} (a simulated model)")
    for (m, llm), style in zip(REFERENCES, (":", "--"), strict=True):
        ax.axhline(cell(m, llm)[0], linestyle=style, linewidth=1.2, color="#666666",
                   label=f"{m} with {llm} (no model)")
    ax.set_xlabel("accuracy P of the simulated model's region answers (0.25: chance)")
    ax.set_ylabel(f"SPL, mean of {len(seeds)} seeds (bars: their spread)")
    ax.set_title(f"Answer quality ({title})", fontsize=10)
    ax.set_ylim(0, 1)
    ax.set_xticks(ACCURACIES)
    ax.grid(alpha=0.3)
    fig.legend(loc="outside right upper", fontsize=8, frameon=False)
    fig.savefig(out.with_suffix(".png"))
    print(f"wrote {out.with_suffix('.md')}, {out.with_suffix('.png')} and "
          f"{out.with_suffix('.json')}")


if __name__ == "__main__":
    main()
