"""Table I: groups, Overall rows, mean +- std to 2 d.p., the best of a row in bold."""

from __future__ import annotations

from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.suite import EnvSpec
from signnav.evaluation.tables import summarise, table_latex, table_markdown

ENVS = [EnvSpec(name="small-h-shape", group="small", title="H-Shape"),
        EnvSpec(name="small-plaza", group="small", title="Plaza"),
        EnvSpec(name="noisy-polycam", group="noisy", title="Polycam")]


def rec(env: str, method: str, episode: int, spl: float) -> EpisodeRecord:
    return EpisodeRecord(env=env, method=method, episode=episode, seed=episode, start=(0, 0),
                         goal="1", success=spl > 0, steps=10, shortest=5, spl=spl,
                         reason="reached" if spl > 0 else "horizon", ms_per_step=1.0)


RECORDS = [
    rec("small-h-shape", "frontier", 0, 0.5), rec("small-h-shape", "frontier", 1, 1.0),
    rec("small-h-shape", "ours", 0, 1.0), rec("small-h-shape", "ours", 1, 1.0),
    rec("small-plaza", "frontier", 0, 0.0), rec("small-plaza", "ours", 0, 0.25),
    rec("noisy-polycam", "frontier", 0, 0.4), rec("noisy-polycam", "ours", 0, 0.2),
    rec("noisy-polycam", "oracle", 0, 1.0),
]


def test_group_overall_pools_the_episodes_of_the_group() -> None:
    s = summarise(RECORDS, ENVS, ["frontier", "ours", "oracle"])
    small = s.group_row("small", "frontier")
    assert small is not None and small.stats.episodes == 3
    assert abs(small.stats.spl_mean - 0.5) < 1e-12  # (0.5 + 1 + 0) / 3, not a mean of means
    assert [r.method for r in s.overall] == ["frontier", "ours", "oracle"]
    assert [(r.env, r.method) for r in s.rows][:2] == [("small-h-shape", "frontier"),
                                                      ("small-h-shape", "ours")]


def test_markdown_table() -> None:
    md = table_markdown(summarise(RECORDS, ENVS, ["frontier", "ours", "oracle"]))
    lines = md.splitlines()
    assert lines[0] == ("| Group | Env. | Frontier Exploration SPL | Frontier Exploration SR "
                        "| Ours SPL | Ours SR | Oracle SPL | Oracle SR |")
    # SR ties at 1.00 for every contender: nothing stands out, nothing is bold
    assert lines[2] == ("| Small | H-Shape | 0.75 ± 0.25 | 1.00 ± 0.00 | **1.00 ± 0.00** "
                        "| 1.00 ± 0.00 | – | – |")
    assert lines[3] == ("|  | Plaza | 0.00 ± 0.00 | 0.00 ± 0.00 | **0.25 ± 0.00** "
                        "| **1.00 ± 0.00** | – | – |")
    assert lines[4].startswith("|  | **Overall** | 0.50 ± 0.41 |")
    # the oracle sees the map: shown, never the bold best
    assert lines[5] == ("| Noisy | Polycam | **0.40 ± 0.00** | 1.00 ± 0.00 | 0.20 ± 0.00 "
                        "| 1.00 ± 0.00 | 1.00 ± 0.00 | 1.00 ± 0.00 |")
    assert lines[7].startswith("| All | **Overall** |")
    assert len(lines) == 8


def test_latex_table() -> None:
    tex = table_latex(summarise(RECORDS, ENVS, ["frontier", "ours", "oracle"]))
    assert "\\begin{tabular}{llcccccc}" in tex
    assert "\\multicolumn{2}{c}{Frontier Exploration} & \\multicolumn{2}{c}{Ours}" in tex
    assert "\\cmidrule(lr){3-4}\\cmidrule(lr){5-6}" in tex
    assert ("\\multirow{3}{*}{Small} & H-Shape & 0.75 $\\pm$ 0.25 & 1.00 $\\pm$ 0.00 & "
            "\\textbf{1.00 $\\pm$ 0.00}") in tex
    assert " & \\textbf{Overall} & " in tex and tex.count("\\midrule") == 3


def test_unlisted_envs_and_methods_come_last_in_name_order() -> None:
    extra = [rec("zeta", "b", 0, 1.0), rec("alpha", "a", 0, 1.0)]
    s = summarise(RECORDS + extra, ENVS[:1], ["ours"])
    assert [e.name for e in s.envs] == ["small-h-shape", "alpha", "noisy-polycam",
                                        "small-plaza", "zeta"]
    assert [e.group for e in s.envs] == ["small", "other", "other", "other", "other"]
    assert s.methods == ["ours", "a", "b", "frontier", "oracle"]
