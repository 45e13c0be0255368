"""How each method copes with text read the way OCR reads it: SPL against the error rate Q
of ``--text-noise ocr:rate=Q:seed=S`` (signnav.text.ocr: confused, dropped and doubled
characters, lost spaces, arrows and pictograms, truncated lines; drawn once per label and
episode).

    .venv/bin/python benchmarks/text_noise.py                          # the seven
    .venv/bin/python benchmarks/text_noise.py --suite generalisation --split test \\
        --out docs/text-noise-generalisation-test

Every method runs every episode at each Q with ``--seeds`` seeds of the noise (default 2);
the table gives the mean SPL over them (and the success rate). ``oracle`` reads the true
map, so text noise cannot touch it; it is left out unless named in ``--methods``.
"""

from __future__ import annotations

import argparse
import statistics
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from signnav.evaluation.runner import run_episode
from signnav.evaluation.suite import EnvSpec, load_spec, suite_envs
from signnav.policies import POLICIES
from signnav.policies.base import needs_reasoner
from signnav.reasoning import make_reasoner

RATES = (0.0, 0.05, 0.1, 0.2, 0.3, 0.5)


def run_env(job: tuple[EnvSpec, str, float, int]) -> tuple[str, str, float, int, list[float],
                                                            list[bool]]:
    spec, method, rate, seed = job
    grid_map, episodes = load_spec(spec)
    spls: list[float] = []
    wins: list[bool] = []
    noise = f"ocr:rate={rate:g}:seed={seed}" if rate > 0 else None
    for i, episode in enumerate(episodes.episodes):
        reasoner = make_reasoner("rules") if needs_reasoner(method) else None
        rec = run_episode(grid_map, episode, method=method, reasoner=reasoner,
                          env_name=spec.name, index=i, keep_path=False, text_noise=noise)
        spls.append(rec.spl)
        wins.append(rec.success)
    return spec.name, method, rate, seed, spls, wins


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", default="paper")
    parser.add_argument("--split", default=None)
    parser.add_argument("--methods", default=None,
                        help="comma-separated (default: every registered method but oracle)")
    parser.add_argument("--rates", default=",".join(f"{q:g}" for q in RATES))
    parser.add_argument("--seeds", type=int, default=2, help="noise seeds per rate")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", default="docs/text-noise", help="writes OUT.md and OUT.png")
    args = parser.parse_args()
    methods = args.methods.split(",") if args.methods else \
        [m for m in POLICIES.names() if m != "oracle"]
    rates = [float(q) for q in args.rates.split(",")]
    envs = suite_envs(args.suite, split=args.split)
    jobs = [(e, m, q, s) for q in rates for m in methods for e in envs
            for s in (range(args.seeds) if q > 0 else range(1))]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(pool.map(run_env, jobs))
    wall = time.perf_counter() - t0

    def cell(method: str, rate: float) -> tuple[float, float]:
        """Mean SPL over the seeds (each seed's mean over every episode) and SR."""
        seeds = sorted({r[3] for r in results if r[1] == method and r[2] == rate})
        means = [statistics.fmean([x for r in results if r[1] == method and r[2] == rate
                                   and r[3] == s for x in r[4]]) for s in seeds]
        wins = [w for r in results if r[1] == method and r[2] == rate for w in r[5]]
        return statistics.fmean(means), sum(wins) / len(wins)

    title = args.suite + (f" ({args.split} split)" if args.split else "")
    n = sum(len(r[4]) for r in results if r[1] == methods[0] and r[2] == rates[0])
    command = ("`.venv/bin/python benchmarks/text_noise.py"
               + (f" --suite {args.suite}" if args.suite != "paper" else "")
               + (f" --split {args.split}" if args.split else "")
               + (f" --methods {args.methods}" if args.methods else "")
               + (f" --rates {args.rates}" if args.rates != parser.get_default("rates") else "")
               + (f" --seeds {args.seeds}" if args.seeds != 2 else "")
               + (f" --out {args.out}" if args.out != "docs/text-noise" else "") + "`")
    lines = [f"Text noise on the {title} suite: {len(envs)} buildings, {n} episodes a method "
             f"and rate, `--text-noise ocr:rate=Q:seed=S` for {args.seeds} seeds S a rate; "
             f"SPL (success rate). Command: {command} ({wall:.0f} s).", "",
             "| method | " + " | ".join(f"Q = {q:g}" for q in rates) + " |",
             "|---|" + "---:|" * len(rates)]
    for m in methods:
        lines.append(f"| `{m}` | " + " | ".join(
            f"{s:.3f} ({w:.2f})" for s, w in (cell(m, q) for q in rates)) + " |")
    table = "\n".join(lines)
    print(table)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix(".md").write_text(table + "\n", encoding="utf-8")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
    for m in methods:
        ax.plot(rates, [cell(m, q)[0] for q in rates], marker="o", label=m)
    ax.set_xlabel("OCR error rate Q a character (--text-noise ocr:rate=Q)")
    ax.set_ylabel("SPL")
    ax.set_title(f"Text noise ({title})")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(out.with_suffix(".png"))
    print(f"wrote {out.with_suffix('.md')} and {out.with_suffix('.png')}")


if __name__ == "__main__":
    main()
