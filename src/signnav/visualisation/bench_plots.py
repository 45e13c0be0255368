"""Plots of a benchmark folder, each a PNG (matplotlib, Agg backend, constrained layout):

* ``spl_sr``: SPL and success rate per environment and method, the mean with its 95%
  confidence interval (a percentile bootstrap for SPL, the Wilson interval for the
  success rate), both inside [0, 1]; per group when there are many environments;
* ``steps``: steps taken against the shortest path, one point an episode (failures as
  crosses), on log axes when the episodes span orders of magnitude;
* ``questions``: questions to the reasoner per step, for the methods that ask one
  (a log axis when they differ by orders of magnitude).

Labels name the group and the environment; legends sit outside the data; a method has
one colour in every plot.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from signnav.evaluation.metrics import EpisodeRecord, bootstrap_ci, wilson_ci
from signnav.evaluation.suite import EnvSpec, group_title
from signnav.evaluation.tables import METHOD_TITLES, Summary
from signnav.policies.base import needs_reasoner
from signnav.visualisation.style import written
from signnav.words import count

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["MANY_ENVS", "PLOTS", "asking_methods", "bar_positions", "bench_plots", "intervals",
           "log_scale", "method_colour", "write_bench_plots"]

#: File stem and title of each plot (a plot with nothing to show is left out).
PLOTS = {
    "spl_sr": "SPL and success rate (mean and 95% confidence interval)",
    "steps": "Steps taken against the shortest path, one point an episode",
    "questions": "Questions to the reasoner per step",
}
#: More environments than this are plotted per group (bars would be too thin to read).
MANY_ENVS = 14
#: Data spanning more than this ratio get a log axis.
LOG_SPAN = 20.0
_DPI = 110


def _title(method: str) -> str:
    name, _, options = method.partition(":")
    return written(METHOD_TITLES.get(name, name) + (f" ({options})" if options else ""))


def method_colour(method: str, methods: Sequence[str]) -> tuple[float, float, float, float]:
    """The colour of ``method`` in every plot: the paper's methods keep theirs whatever
    else is benchmarked; a method with options takes its method's when that method is
    not benchmarked itself (the first such variant does); others take the next free
    colours in their order."""
    from matplotlib import colormaps

    palette = colormaps["tab10"]
    known = list(METHOD_TITLES)

    def own(m: str) -> str | None:
        """The paper's method whose colour ``m`` takes, if any."""
        base = m.partition(":")[0]
        if base not in known:
            return None
        if m == base:
            return base
        if base in methods:
            return None
        first = next(x for x in methods if x.partition(":")[0] == base)
        return base if first == m else None

    base = own(method)
    if base is not None:
        return tuple(palette(known.index(base) % 10))  # type: ignore[return-value]
    others = [m for m in dict.fromkeys(methods) if own(m) is None]
    slot = len(known) + (others.index(method) if method in others else 0)
    return tuple(palette(slot % 10))  # type: ignore[return-value]


def log_scale(values: Sequence[float]) -> bool:
    """Whether positive ``values`` span orders of magnitude (then a log axis reads better)."""
    pos = [v for v in values if v > 0 and math.isfinite(v)]
    return len(pos) >= 2 and max(pos) / min(pos) > LOG_SPAN


def _env_label(env: EnvSpec) -> str:
    title = env.title or env.name
    return written(title if env.group == "other" else f"{group_title(env.group)}\n{title}")


def _png(fig: Figure, dpi: int = _DPI) -> bytes:
    from matplotlib import pyplot as plt

    buf = io.BytesIO()
    try:
        fig.savefig(buf, format="png", dpi=dpi)
    finally:
        plt.close(fig)
    return buf.getvalue()


def bar_positions(records: Sequence[EpisodeRecord], envs: Sequence[EnvSpec]
            ) -> list[tuple[str, list[str]]]:
    """The bars' x positions: one an environment, or one a group when there are many."""
    names = [e.name for e in envs if any(r.env == e.name for r in records)]
    if len(names) <= MANY_ENVS:
        by_name = {e.name: e for e in envs}
        return [(_env_label(by_name[n]), [n]) for n in names]
    groups: dict[str, list[str]] = {}
    for e in envs:
        if e.name in names:
            groups.setdefault(e.group, []).append(e.name)
    return [(f"{group_title(g)}\n({count(len(ns), 'environment')})", ns)
            for g, ns in groups.items()]


Interval = tuple[float, float, float]  # mean, low, high


def intervals(records: Sequence[EpisodeRecord], positions: Sequence[tuple[str, list[str]]],
              methods: Sequence[str]) -> tuple[dict[tuple[int, str], Interval],
                                               dict[tuple[int, str], Interval]]:
    """SPL and success rate of each (position, method): the mean and its 95% interval
    (percentile bootstrap for SPL, Wilson for the success rate), inside [0, 1]."""
    spl: dict[tuple[int, str], Interval] = {}
    sr: dict[tuple[int, str], Interval] = {}
    for i, (_, names) in enumerate(positions):
        for m in methods:
            rs = [r for r in records if r.method == m and r.env in names]
            if not rs:
                continue
            values = [r.spl for r in rs]
            spl[(i, m)] = (float(np.mean(values)), *bootstrap_ci(values, seed=i))
            wins = sum(r.success for r in rs)
            sr[(i, m)] = (wins / len(rs), *wilson_ci(wins, len(rs)))
    return spl, sr


def asking_methods(records: Sequence[EpisodeRecord], methods: Sequence[str]) -> list[str]:
    """The methods that asked a reasoner (the questions plot shows only these)."""
    return [m for m in methods if needs_reasoner(m)
            and any(r.llm_calls for r in records if r.method == m)]


def _bars(ax: Axes, positions: list[tuple[str, list[str]]], methods: Sequence[str],
          value: dict[tuple[int, str], tuple[float, float, float]], *, log: bool = False
          ) -> None:
    """Grouped bars (one group a position, one bar a method) with asymmetric error bars
    where ``value[(i, method)]`` is (mean, low, high)."""
    width = 0.8 / max(1, len(methods))
    x = np.arange(len(positions))
    for j, m in enumerate(methods):
        mean = np.array([value.get((i, m), (np.nan,) * 3)[0] for i in range(len(positions))])
        lo = np.array([value.get((i, m), (np.nan,) * 3)[1] for i in range(len(positions))])
        hi = np.array([value.get((i, m), (np.nan,) * 3)[2] for i in range(len(positions))])
        err = np.vstack([np.clip(mean - lo, 0, None), np.clip(hi - mean, 0, None)])
        ax.bar(x + (j - (len(methods) - 1) / 2) * width, mean, width * 0.92,
               yerr=None if np.isnan(lo).all() else np.nan_to_num(err), capsize=2,
               color=method_colour(m, methods), label=_title(m),
               error_kw={"elinewidth": 0.8, "ecolor": "#333333"})
    ax.set_xticks(x, [label for label, _ in positions], fontsize=8)
    ax.set_xlim(-0.5, len(positions) - 0.5)
    if log:
        ax.set_yscale("log")
    ax.grid(axis="y", alpha=0.3)
    ax.set_axisbelow(True)


def _legend(fig: Figure, ax: Axes, where: str = "outside lower center",
            ncol: int = 4) -> None:
    """The legend of ``ax``, outside every axes (constrained layout makes room)."""
    handles, _ = ax.get_legend_handles_labels()
    if handles:
        fig.legend(handles=handles, loc=where,  # type: ignore[call-overload]
                   ncol=min(len(handles), ncol), fontsize=8, frameon=False)


def bench_plots(summary: Summary, records: Sequence[EpisodeRecord], *,
                dpi: int = _DPI) -> dict[str, bytes]:
    """The plots of :data:`PLOTS` that have something to show, as PNG bytes by stem."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib import pyplot as plt

    methods = [m for m in summary.methods if any(r.method == m for r in records)]
    positions = bar_positions(records, summary.envs)
    out: dict[str, bytes] = {}
    if not methods or not positions:
        return out

    def recs(i: int, m: str) -> list[EpisodeRecord]:
        names = positions[i][1]
        return [r for r in records if r.method == m and r.env in names]

    # SPL and SR with 95% intervals.
    width = min(16.0, max(6.5, (0.28 * len(methods) + 0.45) * len(positions) * 2 + 1.5))
    fig, axes = plt.subplots(1, 2, figsize=(width, 4.2), layout="constrained", sharey=True)
    spl, sr = intervals(records, positions, methods)
    for ax, (values, label) in zip(axes, ((spl, "SPL (95% CI: bootstrap)"),
                                          (sr, "success rate (95% CI: Wilson)")),
                                   strict=True):
        _bars(ax, positions, methods, values)
        ax.set_ylim(0.0, 1.02)
        ax.set_title(label, fontsize=9)
    axes[0].set_ylabel("mean over episodes")
    sizes = sorted({len(recs(i, m)) for i in range(len(positions)) for m in methods} - {0})
    each = count(sizes[0], "episode") if len(sizes) == 1 else \
        f"{sizes[0]}-{sizes[-1]} episodes"
    fig.suptitle(f"SPL and success rate: mean and 95% confidence interval, {each} a bar",
                 fontsize=10)
    _legend(fig, axes[0])
    out["spl_sr"] = _png(fig, dpi)

    # Steps against the shortest path.
    done = [r for r in records if r.shortest is not None and r.method in methods]
    if done:
        fig, ax = plt.subplots(figsize=(7.0, 4.6), layout="constrained")
        xs = [float(r.shortest or 0) for r in done]
        ys = [float(r.steps) for r in done]
        log = log_scale(xs + ys)
        for m in methods:
            colour = method_colour(m, methods)
            for ok, marker, size, tail in ((True, "o", 24, ""), (False, "x", 30, " (failed)")):
                pts = [(float(r.shortest or 0), float(r.steps)) for r in done
                       if r.method == m and r.success == ok]
                if pts:
                    p = np.asarray(pts)
                    ax.scatter(p[:, 0], p[:, 1], s=size, marker=marker, color=colour,
                               alpha=0.75, linewidths=1.2 if not ok else 0.4,
                               edgecolors="white" if ok else None, label=_title(m) + tail,
                               zorder=3)
        # Each axis is sized to its own data; the diagonal runs across both.
        if log:
            ax.set_xscale("log")
            ax.set_yscale("log")
            pos_x = [v for v in xs if v > 0] or [1.0]
            pos_y = [v for v in ys if v > 0] or [1.0]
            xlim = (min(pos_x) / 1.3, max(pos_x) * 1.3)
            ylim = (min(pos_y) / 1.3, max(pos_y) * 1.3)
            from matplotlib.ticker import LogFormatter

            for axis in (ax.xaxis, ax.yaxis):
                axis.set_major_formatter(LogFormatter(labelOnlyBase=False,
                                                      minor_thresholds=(2, 0.5)))
        else:
            xlim = (0.0, max([*xs, 1.0]) * 1.06)
            ylim = (0.0, max([*ys, 1.0]) * 1.06)
        lo, hi = min(xlim[0], ylim[0]), max(xlim[1], ylim[1])
        ax.plot([lo, hi], [lo, hi], color="#888888", linewidth=0.9, linestyle="--",
                label="steps = shortest (SPL 1)", zorder=2)
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_xlabel("shortest path (steps)")
        ax.set_ylabel("steps taken")
        ax.grid(alpha=0.3, which="both" if log else "major")
        ax.set_title(PLOTS["steps"] + (" (log axes)" if log else ""), fontsize=10)
        _legend(fig, ax, "outside right upper", ncol=1)
        out["steps"] = _png(fig, dpi)

    # Questions per step, for the methods that ask.
    asking = asking_methods(records, methods)
    if asking:
        qps: dict[tuple[int, str], tuple[float, float, float]] = {}
        for i in range(len(positions)):
            for m in asking:
                rs = recs(i, m)
                steps = sum(r.steps for r in rs)
                if steps:
                    q = sum(r.llm_calls for r in rs) / steps
                    qps[(i, m)] = (q, math.nan, math.nan)
        log = log_scale([v[0] for v in qps.values()])
        width = min(16.0, max(6.5, (0.28 * len(asking) + 0.45) * len(positions) + 1.5))
        fig, ax = plt.subplots(figsize=(width, 3.6), layout="constrained")
        _bars(ax, positions, asking, qps, log=log)
        ax.set_ylabel("questions / step" + (" (log)" if log else ""))
        ax.set_title(PLOTS["questions"] + "; methods that ask one", fontsize=10)
        _legend(fig, ax)
        out["questions"] = _png(fig, dpi)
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
