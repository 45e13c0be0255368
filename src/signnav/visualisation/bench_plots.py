"""Plots of a benchmark folder: SPL and success rate per environment and method (mean
and standard deviation as error bars), steps against the shortest path per episode, and
questions per step per method. Each plot is a PNG (matplotlib, Agg backend)."""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.tables import METHOD_TITLES, Summary

__all__ = ["PLOTS", "bench_plots", "write_bench_plots"]

#: File stem and title of each plot.
PLOTS = {
    "spl_sr": "SPL and success rate per environment (mean, error bars: std)",
    "steps": "Steps taken against the shortest path, per episode",
    "questions": "Questions to the reasoner per step",
}


def _title(method: str) -> str:
    name, _, options = method.partition(":")
    return METHOD_TITLES.get(name, name) + (f" ({options})" if options else "")


def bench_plots(summary: Summary, records: Sequence[EpisodeRecord], *,
                dpi: int = 110) -> dict[str, bytes]:
    """The plots of :data:`PLOTS` as PNG bytes, keyed by file stem."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib import pyplot as plt
    from matplotlib.figure import Figure

    methods = summary.methods
    envs = summary.envs
    colours = plt.get_cmap("tab10")
    out: dict[str, bytes] = {}

    def png(fig: Figure) -> bytes:
        buf = io.BytesIO()
        try:
            fig.tight_layout()
            fig.savefig(buf, format="png", dpi=dpi)
        finally:
            plt.close(fig)
        return buf.getvalue()

    # SPL and SR: grouped bars, one group per environment, one bar per method.
    fig, axes = plt.subplots(1, 2, figsize=(max(6.0, 1.3 * len(envs) + 3.0) * 1.6, 3.6))
    width = 0.8 / max(1, len(methods))
    x = np.arange(len(envs))
    for ax, (attr, label) in zip(axes, (("spl", "SPL"), ("sr", "success rate")), strict=True):
        for i, m in enumerate(methods):
            rows = [summary.row(e.name, m) for e in envs]
            mean = [getattr(r.stats, f"{attr}_mean") if r else np.nan for r in rows]
            std = [getattr(r.stats, f"{attr}_std") if r else 0.0 for r in rows]
            ax.bar(x + (i - (len(methods) - 1) / 2) * width, mean, width, yerr=std,
                   capsize=2, color=colours(i % 10), label=_title(m),
                   error_kw={"elinewidth": 0.8})
        ax.set_xticks(x, [e.title or e.name for e in envs], rotation=20, fontsize=8)
        ax.set_ylim(0, 1.15)
        ax.set_ylabel(label)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(fontsize=7, ncol=2, loc="upper left")
    fig.suptitle(PLOTS["spl_sr"], fontsize=10)
    out["spl_sr"] = png(fig)

    # Steps against the shortest path: one point per episode, failures as crosses.
    fig, ax = plt.subplots(figsize=(5.8, 4.4))
    top = 1.0
    for i, m in enumerate(methods):
        recs = [r for r in records if r.method == m and r.shortest is not None]
        if not recs:
            continue
        ok = [r for r in recs if r.success]
        bad = [r for r in recs if not r.success]
        if ok:
            ax.scatter([r.shortest or 0 for r in ok], [r.steps for r in ok], s=14,
                       color=colours(i % 10), alpha=0.75, label=_title(m))
        if bad:
            ax.scatter([r.shortest or 0 for r in bad], [r.steps for r in bad], s=22,
                       marker="x", color=colours(i % 10), alpha=0.9,
                       label=f"{_title(m)} (failed)")
        top = max(top, *(float(r.steps) for r in recs), *(float(r.shortest or 0) for r in recs))
    ax.plot([0, top], [0, top], color="#888888", linewidth=0.8, linestyle="--",
            label="steps = shortest")
    ax.set_xlabel("shortest path (cells)")
    ax.set_ylabel("steps taken")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(PLOTS["steps"], fontsize=10)
    out["steps"] = png(fig)

    # Questions per step: one bar per method and environment.
    fig, ax = plt.subplots(figsize=(max(6.0, 1.3 * len(envs) + 3.0), 3.4))
    for i, m in enumerate(methods):
        rows = [summary.row(e.name, m) for e in envs]
        ax.bar(x + (i - (len(methods) - 1) / 2) * width,
               [r.stats.questions_per_step if r else np.nan for r in rows], width,
               color=colours(i % 10), label=_title(m))
    ax.set_xticks(x, [e.title or e.name for e in envs], rotation=20, fontsize=8)
    ax.set_ylabel("questions / step")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title(PLOTS["questions"], fontsize=10)
    out["questions"] = png(fig)
    return out


def write_bench_plots(summary: Summary, records: Sequence[EpisodeRecord],
                      folder: str | Path) -> list[Path]:
    """Write the plots as ``<stem>.png`` in ``folder`` and return their paths."""
    target = Path(folder)
    paths = []
    for stem, data in bench_plots(summary, records).items():
        path = target / f"{stem}.png"
        path.write_bytes(data)
        paths.append(path)
    return paths
