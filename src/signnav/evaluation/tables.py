"""Benchmark summaries and the paper's Table I (SPL and SR, mean +- std, 2 d.p.).

:func:`summarise` folds episode records into per-environment rows, per-group "Overall"
rows (over all episodes of the group, as the paper does) and one overall row per method;
:func:`table_markdown` and :func:`table_latex` render it. Order is that of the given
environments, then the given methods, whatever order the records finished in.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from typing import Any

from signnav.evaluation.metrics import Aggregate, EpisodeRecord, aggregate
from signnav.evaluation.suite import EnvSpec, env_title, group_order, group_title

__all__ = [
    "METHOD_TITLES",
    "PRIVILEGED",
    "Summary",
    "SummaryRow",
    "summarise",
    "table_latex",
    "table_markdown",
]

METHOD_TITLES = {
    "navgpt": "NavGPT",
    "llm-only": "LLM Only",
    "frontier": "Frontier Exploration",
    "frontier-sampled": "Frontier (sampled)",
    "ours": "Ours",
    "signnav": "SignNav",
    "oracle": "Oracle",
}
# Methods that see the ground truth: shown, but never bolded as the best of a row.
PRIVILEGED = frozenset({"oracle"})


@dataclass(frozen=True, slots=True, kw_only=True)
class SummaryRow:
    """The aggregate of one method over a set of episodes (an environment, a group, all)."""

    method: str
    stats: Aggregate
    env: str | None = None  # None: a group's or the overall row
    group: str | None = None  # None: the overall row

    def to_dict(self) -> dict[str, Any]:
        head: dict[str, Any] = {}
        if self.env is not None:
            head["env"] = self.env
        if self.group is not None:
            head["group"] = self.group
        return {**head, "method": self.method, **self.stats.to_dict()}


@dataclass(frozen=True, slots=True, kw_only=True)
class Summary:
    envs: list[EnvSpec]
    methods: list[str]
    rows: list[SummaryRow]
    groups: list[SummaryRow]
    overall: list[SummaryRow]

    def to_dict(self) -> dict[str, Any]:
        return {
            "rows": [r.to_dict() for r in self.rows],
            "groups": [r.to_dict() for r in self.groups],
            "overall": [r.to_dict() for r in self.overall],
            "envs": [e.to_dict() for e in self.envs],
            "methods": list(self.methods),
        }

    def row(self, env: str, method: str) -> SummaryRow | None:
        return next((r for r in self.rows if r.env == env and r.method == method), None)

    def group_row(self, group: str, method: str) -> SummaryRow | None:
        return next((r for r in self.groups if r.group == group and r.method == method), None)


def summarise(records: Iterable[EpisodeRecord], envs: Sequence[EnvSpec],
              methods: Sequence[str]) -> Summary:
    """Rows for every (env, method) that has records, in the order of ``envs``/``methods``.

    Records of environments or methods not listed are kept, after the listed ones
    (environments in group ``other``), in name order.
    """
    recs = list(records)
    env_list = list(envs)
    known = {e.name for e in env_list}
    for name in sorted({r.env for r in recs} - known):
        env_list.append(EnvSpec(name=name, group="other", title=env_title(name, "other")))
    method_list = list(methods) + sorted({r.method for r in recs} - set(methods))
    by_key: dict[tuple[str, str], list[EpisodeRecord]] = {}
    for r in sorted(recs, key=lambda r: r.episode):
        by_key.setdefault((r.env, r.method), []).append(r)
    rows = [SummaryRow(env=e.name, group=e.group, method=m, stats=aggregate(by_key[e.name, m]))
            for e in env_list for m in method_list if (e.name, m) in by_key]
    groups = []
    for group in group_order(env_list):
        members = [e.name for e in env_list if e.group == group]
        for m in method_list:
            pooled = [r for name in members for r in by_key.get((name, m), [])]
            if pooled:
                groups.append(SummaryRow(group=group, method=m, stats=aggregate(pooled)))
    overall = []
    for m in method_list:
        pooled = [r for e in env_list for r in by_key.get((e.name, m), [])]
        if pooled:
            overall.append(SummaryRow(method=m, stats=aggregate(pooled)))
    used_envs = [e for e in env_list if any(r.env == e.name for r in rows)]
    used_methods = [m for m in method_list if any(r.method == m for r in overall)]
    return Summary(envs=used_envs, methods=used_methods, rows=rows, groups=groups,
                   overall=overall)


# -- rendering --------------------------------------------------------------------------
@dataclass(frozen=True, slots=True)
class _Line:
    group: str  # the group title on the group's first line, else ""
    label: str
    overall: bool
    cells: list[SummaryRow | None]


def _lines(summary: Summary) -> list[list[_Line]]:
    """The table body as blocks, one per group, then an "All" block when groups differ."""
    blocks = []
    for group in group_order(summary.envs):
        envs = [e for e in summary.envs if e.group == group]
        if not envs:
            continue
        block = [_Line("", e.title or e.name, False,
                       [summary.row(e.name, m) for m in summary.methods]) for e in envs]
        block.append(_Line("", "Overall", True,
                           [summary.group_row(group, m) for m in summary.methods]))
        blocks.append([replace(block[0], group=group_title(group)), *block[1:]])
    if len(blocks) > 1:
        by_method = {r.method: r for r in summary.overall}
        blocks.append([_Line("All", "Overall", True,
                             [by_method.get(m) for m in summary.methods])])
    return blocks


def _best(line: _Line, methods: list[str], attr: str) -> set[int]:
    """Columns holding the row's best value (2 d.p.; ties all bold) among unprivileged methods."""
    values = {i: round(getattr(c.stats, attr), 2) for i, c in enumerate(line.cells)
              if c is not None and methods[i] not in PRIVILEGED}
    if len(set(values.values())) < 2:  # one contender, or all tie: nothing stands out
        return set()
    top = max(values.values())
    return {i for i, v in values.items() if v == top}


def _cell(row: SummaryRow | None, which: str, pm: str) -> str:
    if row is None:
        return "–"
    s = row.stats
    mean, std = (s.spl_mean, s.spl_std) if which == "spl" else (s.sr_mean, s.sr_std)
    return f"{mean:.2f}{pm}{std:.2f}"


def _title(method: str) -> str:
    name, _, options = method.partition(":")
    title = METHOD_TITLES.get(name, name)
    return f"{title} ({options.replace(':', ', ')})" if options else title


def table_markdown(summary: Summary) -> str:
    """Table I as a Markdown table (one SPL and one SR column per method)."""
    methods = summary.methods
    head = ["Group", "Env."] + [f"{_title(m)} {k}" for m in methods for k in ("SPL", "SR")]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * 2 + ":---:|" * (2 * len(methods))]
    for block in _lines(summary):
        for line in block:
            bold_spl, bold_sr = _best(line, methods, "spl_mean"), _best(line, methods, "sr_mean")
            cells = [line.group, f"**{line.label}**" if line.overall else line.label]
            for i, row in enumerate(line.cells):
                for which, bold in (("spl", bold_spl), ("sr", bold_sr)):
                    text = _cell(row, which, " ± ")
                    cells.append(f"**{text}**" if i in bold else text)
            out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


_TEX_ESCAPES = {"&": r"\&", "%": r"\%", "_": r"\_", "#": r"\#", "$": r"\$", "{": r"\{",
                "}": r"\}"}


def _tex(text: str) -> str:
    return "".join(_TEX_ESCAPES.get(ch, ch) for ch in text)


def table_latex(summary: Summary) -> str:
    """Table I as a LaTeX ``table*`` (needs the booktabs and multirow packages)."""
    methods = summary.methods
    n = len(methods)
    out = [
        "% Generated by signnav bench; needs \\usepackage{booktabs,multirow}",
        "\\begin{table*}[ht]",
        "\\centering",
        "\\caption{SPL and Success rate (mean $\\pm$ std, 2 d.p.)}",
        "\\begin{tabular}{ll" + "cc" * n + "}",
        "\\toprule",
        "Group & Env. & " + " & ".join(f"\\multicolumn{{2}}{{c}}{{{_tex(_title(m))}}}"
                                         for m in methods) + " \\\\",
        "".join(f"\\cmidrule(lr){{{3 + 2 * i}-{4 + 2 * i}}}" for i in range(n)),
        " &  & " + " & ".join(["SPL & SR"] * n) + " \\\\",
    ]
    for block in _lines(summary):
        out.append("\\midrule")
        for j, line in enumerate(block):
            bold_spl, bold_sr = _best(line, methods, "spl_mean"), _best(line, methods, "sr_mean")
            group = (f"\\multirow{{{len(block)}}}{{*}}{{{_tex(block[0].group)}}}"
                     if j == 0 else "")
            label = f"\\textbf{{{_tex(line.label)}}}" if line.overall else _tex(line.label)
            cells = [group, label]
            for i, row in enumerate(line.cells):
                for which, bold in (("spl", bold_spl), ("sr", bold_sr)):
                    text = _cell(row, which, " $\\pm$ ").replace("–", "--")
                    cells.append(f"\\textbf{{{text}}}" if i in bold else text)
            out.append(" & ".join(cells) + " \\\\")
    out += ["\\bottomrule", "\\end{tabular}", "\\label{tab:combined_spl_sr}", "\\end{table*}"]
    return "\n".join(out) + "\n"
