"""``signnav report``: a benchmark folder as one self-contained HTML page.

The page holds Table I, the plots of :mod:`signnav.visualisation.bench_plots`, a replay
animation of the best, median and worst episode (by SPL) of each environment for each
method that asks a reasoner, the run's settings, the package versions and the git commit.
Images are inlined as ``data:`` URIs: the page loads nothing from anywhere.

Replays re-run the recorded episodes with everything the folder recorded: the map, the
episode and its seed, the method with its options, the episode settings of
``bench.json`` (sensor, perception, window, step limit) and, for the questions, the answers each
one got then (:mod:`signnav.reasoning.tape`). So a replay asks no model and sends
nothing anywhere, and shows what happened in the benchmark. Only ``requery`` (``signnav
report --requery``) asks a backend again: one the user builds, never one configured by
the folder. A replay that does not match its record (a changed method or map, a model
asked again that now answers otherwise) says so under its animation.
"""

from __future__ import annotations

import base64
import datetime as dt
import html
import json
import os
import platform
import subprocess
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

from signnav.errors import ConfigError, SignnavError
from signnav.evaluation.bench import MANIFEST_FILE, RESULTS_FILE, Manifest, read_results
from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.runner import EpisodeSettings
from signnav.evaluation.suite import EnvSpec, builtin_env, load_spec
from signnav.evaluation.tables import METHOD_TITLES, Summary, summarise, table_markdown
from signnav.policies.base import needs_reasoner
from signnav.reasoning.base import OFFLINE_BACKENDS, Reasoner
from signnav.reasoning.tape import ReplayReasoner, TapeMismatch, tape_questions
from signnav.registry import split_spec
from signnav.words import count
from signnav.world.files import MAX_RESULTS_BYTES, read_bytes

#: Builds the backend ``--requery`` asks (from the user's own settings), once a replay.
Requery = Callable[[], Reasoner]

__all__ = ["BenchFolder", "Replay", "Requery", "bench_settings", "build_report", "load_bench",
           "pick_episodes", "replay_differences", "replay_episode", "replay_reasoner",
           "write_report"]

_PACKAGES = ("signnav", "numpy", "scipy", "matplotlib", "pillow", "pyastar2d", "pydantic",
             "typer", "rich", "gymnasium", "openai", "imageio", "imageio-ffmpeg")


@dataclass(frozen=True, slots=True)
class BenchFolder:
    """A benchmark folder's records, what it benchmarked, and where its maps are."""

    folder: Path
    records: list[EpisodeRecord]
    specs: dict[str, EnvSpec]
    methods: list[str]
    llm: str
    llm_config: dict[str, object] = field(default_factory=dict)
    settings: EpisodeSettings = field(default_factory=EpisodeSettings)

    def summary(self) -> Summary:
        return summarise(self.records, list(self.specs.values()), self.methods)


def load_bench(folder: str | Path) -> BenchFolder:
    """Read a ``signnav bench --out`` folder, strictly: anything a report cannot show
    truthfully (no results, a truncated line, an environment it cannot load) is a
    :class:`ConfigError` that says what to do."""
    path = Path(folder)
    if not path.is_dir():
        raise ConfigError(f"{path}: no such folder (give a signnav bench --out folder)")
    results = path / RESULTS_FILE
    if not os.path.lexists(results):
        raise ConfigError(f"{path}: no {RESULTS_FILE} here (is it a signnav bench --out?)")
    data = read_bytes(results, "the results file", ConfigError, max_bytes=MAX_RESULTS_BYTES)
    if data and not data.endswith(b"\n"):
        line = data.count(b"\n") + 1
        raise ConfigError(f"{results}:{line}: truncated line (an interrupted run?); rerun "
                          "the same signnav bench command to finish it, or delete the line")
    read = read_results(results)
    if any("truncated" in note for note in read.dropped):
        raise ConfigError(f"{read.dropped[0]}; rerun the same signnav bench command to "
                          "finish it, or delete the line")
    if not read.records:
        raise ConfigError(f"{results}: no episode records yet (run signnav bench first)")
    manifest = Manifest.read(path)
    specs = {e.name: e for e in manifest.envs} if manifest else {}
    for name in dict.fromkeys(r.env for r in read.records):
        if name in specs:
            continue
        try:
            specs[name] = builtin_env(name)
        except (SignnavError, KeyError, ValueError, ImportError):
            raise ConfigError(f"{results}: records of unknown environment {name!r} (not in "
                              f"{MANIFEST_FILE} and not built in)") from None
    methods = list(manifest.methods) if manifest else []
    methods += [m for m in dict.fromkeys(r.method for r in read.records) if m not in methods]
    llm = manifest.llm if manifest else next((r.llm for r in read.records if r.llm), "rules")
    config = dict(manifest.llm_config) if manifest else {}
    return BenchFolder(folder=path, records=read.records, specs=specs, methods=methods,
                       llm=llm, llm_config=config,
                       settings=manifest.settings if manifest else EpisodeSettings())


def pick_episodes(records: list[EpisodeRecord]) -> list[tuple[str, EpisodeRecord]]:
    """The best, median and worst episode by SPL (fewer steps first among equals;
    fewer labels when there are fewer than three episodes)."""
    if not records:
        return []
    ranked = sorted(records, key=lambda r: (-r.spl, r.steps, r.episode))
    picks = [("best", ranked[0]), ("median", ranked[len(ranked) // 2]), ("worst", ranked[-1])]
    out: list[tuple[str, EpisodeRecord]] = []
    for label, rec in picks:
        if all(rec is not r for _, r in out):
            out.append((label, rec))
    return out


@dataclass(frozen=True, slots=True)
class Replay:
    label: str
    record: EpisodeRecord
    gif: bytes
    matches: bool
    note: str


def replay_reasoner(bench: BenchFolder, record: EpisodeRecord,
                    requery: Requery | None = None) -> tuple[Reasoner | None, str]:
    """The backend a replay of ``record`` asks, and how it answers, in words.

    ``None`` (with the reason) when the replay cannot be made without asking a model:
    the record holds no answers and its backend is a model.
    """
    if requery is not None:
        backend = requery()
        return backend, f"asked {backend.name} again (--requery)"
    if record.answers:
        return ReplayReasoner(record.answers), (
            "answered from the record "
            f"({count(tape_questions(record.answers), 'recorded answer')})")
    base, inline = split_spec(bench.llm, "backend option")
    if base in OFFLINE_BACKENDS:  # computed here, nothing sent: as good as a record
        from signnav.reasoning import make_reasoner

        # A latency changes no answer; one read from a folder could stall the report.
        options = {k: v for k, v in {**inline, **bench.llm_config}.items()
                   if k != "latency_ms"}
        return make_reasoner(base, **options), f"asked {base} again (offline)"
    return None, (f"not replayed: the record holds no answers (an older signnav wrote it) "
                  f"and {base} is a model; give --requery to ask your own {base} again")


def replay_episode(bench: BenchFolder, record: EpisodeRecord, *, label: str = "",
                   max_frames: int = 48, target_px: int = 420,
                   requery: Requery | None = None) -> Replay:
    """Re-run ``record``'s episode with a capture and animate it as a GIF (see the
    module docstring for what it is re-run with)."""
    from signnav.visualisation.animation import render_animation
    from signnav.visualisation.capture import capture_episode

    spec = bench.specs[record.env]
    grid_map, episodes = load_spec(spec)
    if not 0 <= record.episode < len(episodes):
        raise ConfigError(f"{bench.folder / RESULTS_FILE}: {record.env} has no episode "
                          f"{record.episode} (it has {len(episodes)})")
    reasoner, how = (None, "") if not needs_reasoner(record.method) else \
        replay_reasoner(bench, record, requery)
    if reasoner is None and how:
        return Replay(label=label, record=record, gif=b"", matches=False, note=how)
    try:
        again, capture = capture_episode(
            grid_map, episodes[record.episode], method=record.method, reasoner=reasoner,
            max_frames=max_frames, env_name=record.env, index=record.episode,
            seed=record.seed, keep_answers=False, **bench.settings.kwargs())
    except TapeMismatch as exc:
        return Replay(label=label, record=record, gif=b"", matches=False,
                      note=f"replay differs from the record: {exc}")
    problems = replay_differences(record, again)
    if isinstance(reasoner, ReplayReasoner) and reasoner.left:
        problems.append(f"{count(reasoner.left, 'recorded answer')} not asked for")
    note = ("replay matches the record" if not problems else
            "replay differs from the record: " + "; ".join(problems))
    if how:
        note += f"; {how}"
    if capture.steps == 0:  # started at the goal, or it cannot be reached
        return Replay(label=label, record=record, gif=b"", matches=not problems,
                      note=note + "; no steps to show")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "replay.gif"
        render_animation(capture.frames(again.path, capture.select(max_frames),
                                        again.extra.get("levels") or None), out,
                         total=capture.steps, target_px=target_px,
                         title=f"{record.method} #{record.episode}")
        gif = out.read_bytes()
    return Replay(label=label, record=record, gif=gif, matches=not problems, note=note)


def replay_differences(record: EpisodeRecord, again: EpisodeRecord) -> list[str]:
    """What a replay ``again`` did otherwise than its ``record``, in words."""
    out = []
    if (again.success, again.steps) != (record.success, record.steps):
        out.append(f"{again.steps} steps ({'reached' if again.success else again.reason}) "
                   f"against {record.steps} ({'reached' if record.success else record.reason})")
    elif record.path and again.path != record.path:
        n = next(i for i, (a, b) in enumerate(zip(again.path, record.path, strict=False))
                 if a != b)
        out.append(f"the path leaves the recorded one at step {n}")
    if again.llm_calls != record.llm_calls:
        out.append(f"{again.llm_calls} questions against {record.llm_calls}")
    return out


# -- the page ---------------------------------------------------------------------------
def _data_uri(data: bytes, mime: str) -> str:
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def _md_table_html(markdown: str) -> str:
    """The Markdown Table I as an HTML table (``**x**`` is bold)."""
    lines = [ln for ln in markdown.strip().splitlines() if ln.startswith("|")]
    rows = [[c.strip() for c in ln.strip("|").split("|")] for ln in lines]
    head, body = rows[0], rows[2:]

    def cell(text: str, tag: str) -> str:
        bold = text.startswith("**") and text.endswith("**") and len(text) > 4
        inner = html.escape(text[2:-2] if bold else text)
        return f"<{tag}>{'<b>' + inner + '</b>' if bold else inner}</{tag}>"

    out = ["<table class='t1'><thead><tr>", *(cell(h, "th") for h in head), "</tr></thead>",
           "<tbody>"]
    for row in body:
        out += ["<tr>", *(cell(c, "td") for c in row), "</tr>"]
    out.append("</tbody></table>")
    return "".join(out)


def _versions() -> dict[str, str]:
    found = {"python": platform.python_version()}
    for name in _PACKAGES:
        try:
            found[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            continue
    return found


def _git_commit() -> str:
    """The commit of the signnav source tree this runs from, or why there is none."""
    here = Path(__file__).resolve().parent
    try:
        head = subprocess.run(["git", "-C", str(here), "rev-parse", "HEAD"], check=True,
                              capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(here), "status", "--porcelain", "--", "."],
                               check=True, capture_output=True, text=True,
                               timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown (signnav is not running from a git checkout)"
    return head + (" (with uncommitted changes)" if dirty else "")


_CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,Roboto,sans-serif;margin:2em auto;
max-width:1200px;padding:0 1em;color:#222}
h1{font-size:1.5em}h2{font-size:1.2em;margin-top:2em;border-bottom:1px solid #ddd}
table.t1{border-collapse:collapse;font-size:.85em}
table.t1 th,table.t1 td{border:1px solid #ccc;padding:3px 7px;text-align:center}
table.t1 td:nth-child(-n+2){text-align:left}
img{max-width:100%}
.grid{display:flex;flex-wrap:wrap;gap:14px}
.card{border:1px solid #ddd;border-radius:6px;padding:8px;background:#fafafa;max-width:440px}
.card p{margin:.3em 0;font-size:.85em}.bad{color:#b00}
pre{background:#f4f4f4;padding:8px;font-size:.8em;overflow-x:auto}
.wide{overflow-x:auto}
table.settings th{text-align:left;vertical-align:top}
table.settings td{text-align:left}
table.settings code{white-space:pre-wrap;word-break:break-word}
"""


def build_report(folder: str | Path, *, replays: bool = True, max_frames: int = 48,
                 target_px: int = 420, requery: Requery | None = None) -> str:
    """The HTML page of a benchmark folder (see the module docstring)."""
    from signnav.visualisation.bench_plots import PLOTS, bench_plots

    bench = load_bench(folder)
    summary = bench.summary()
    plots = bench_plots(summary, bench.records)
    parts = [
        "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>",
        "<meta name='viewport' content='width=device-width, initial-scale=1'>",
        f"<title>signnav benchmark: {html.escape(str(bench.folder))}</title>",
        f"<style>{_CSS}</style></head><body>",
        f"<h1>signnav benchmark report: {html.escape(bench.folder.name or str(bench.folder))}"
        "</h1>",
        f"<p>{count(len(bench.records), 'episode')} of {count(len(summary.methods), 'method')} "
        f"on {count(len(summary.envs), 'environment')}, reasoner "
        f"<code>{html.escape(bench.llm)}</code>. SPL is success weighted by path length "
        "(Anderson et al. 2018). Table I gives the mean ± population standard deviation "
        "over episodes, as the paper does; the plots give the mean with its 95% confidence "
        "interval.</p>",
        "<h2>Table I: SPL and success rate</h2>",
        f"<div class='wide'>{_md_table_html(table_markdown(summary))}</div>",
        "<h2>Plots</h2>",
    ]
    for stem, data in plots.items():
        parts.append(f"<p><img alt='{html.escape(PLOTS[stem])}' "
                     f"src='{_data_uri(data, 'image/png')}'></p>")
    if replays:
        parts.append("<h2>Replays</h2><p>The best, median and worst episode (by SPL) of each "
                     "environment for each method that asks a reasoner, re-run with the "
                     "settings below and " + ("a backend asked again (--requery)"
                                              if requery is not None else
                                              "the answers each question got in the "
                                              "benchmark (no model is asked)") +
                     ". Top or left: what the agent had seen (unknown grey, walls black, "
                     "doors brown, signs blue, room ids red, path orange, agent green, "
                     "subgoal magenta); bottom or right: its belief, the probability that the "
                     "goal is in each cell on one scale across the replay (yellow high).</p>")
        parts += _replay_sections(bench, summary, max_frames=max_frames, target_px=target_px,
                                  requery=requery)
    parts += ["<h2>Settings</h2>", _settings_table(bench, requery is not None),
              "<h2>Software</h2>", "<table class='t1'><tbody>",
              *(f"<tr><td>{html.escape(k)}</td><td>{html.escape(v)}</td></tr>"
                for k, v in _versions().items()),
              f"<tr><td>git commit</td><td>{html.escape(_git_commit())}</td></tr>",
              f"<tr><td>platform</td><td>{html.escape(platform.platform())}</td></tr>",
              f"<tr><td>written</td><td>{dt.datetime.now(dt.UTC):%Y-%m-%d %H:%M UTC}</td></tr>",
              "</tbody></table></body></html>"]
    return "\n".join(parts) + "\n"


def bench_settings(bench: BenchFolder, requery: bool = False) -> dict[str, object]:
    """Everything a replay is made with, as the report's Settings list it."""
    episodes: dict[str, int] = {}
    for r in bench.records:
        episodes[r.env] = max(episodes.get(r.env, 0), r.episode + 1)
    return {
        "folder": str(bench.folder),
        "llm": bench.llm,
        "llm_config": bench.llm_config,
        **bench.settings.to_dict(),
        "methods": bench.methods,
        "envs": [{**s.to_dict(), "episodes": episodes.get(s.name, 0)}
                 for s in bench.specs.values()],
        "replays": ("asked the backend of this command line again (--requery)" if requery
                    else "answered from the answers recorded in results.jsonl"),
    }


def _settings_table(bench: BenchFolder, requery: bool) -> str:
    rows = []
    for key, value in bench_settings(bench, requery).items():
        shown = value if isinstance(value, str) else json.dumps(value, indent=1)
        if key in ("view", "horizon") and value is None:
            shown = "each episode's own"
        rows.append(f"<tr><th>{html.escape(key)}</th><td><code>"
                    f"{html.escape(str(shown), quote=False)}</code></td></tr>")
    return "<table class='t1 settings'><tbody>" + "".join(rows) + "</tbody></table>"


def _replay_sections(bench: BenchFolder, summary: Summary, *, max_frames: int,
                     target_px: int, requery: Requery | None) -> list[str]:
    parts: list[str] = []
    reasoning = [m for m in summary.methods if needs_reasoner(m)]
    if not reasoning:
        return ["<p>No method of this benchmark asks a reasoner: nothing to replay.</p>"]
    for env in summary.envs:
        parts.append(f"<h3>{html.escape(env.title or env.name)} "
                     f"<small>({html.escape(env.name)})</small></h3><div class='grid'>")
        for method in reasoning:
            recs = [r for r in bench.records if r.env == env.name and r.method == method]
            for label, rec in pick_episodes(recs):
                rp = replay_episode(bench, rec, label=label, max_frames=max_frames,
                                    target_px=target_px, requery=requery)
                title = METHOD_TITLES.get(method.partition(":")[0], method)
                image = (f"<img alt='replay of {html.escape(method)} episode {rec.episode}' "
                         f"src='{_data_uri(rp.gif, 'image/gif')}'>" if rp.gif else "")
                parts.append(
                    "<div class='card'>"
                    f"<p><b>{html.escape(title)}</b>, {label}: episode {rec.episode}, "
                    f"SPL {rec.spl:.2f}, {rec.steps} steps (shortest {rec.shortest}), "
                    f"{count(rec.llm_calls, 'question')}, "
                    f"{'reached' if rec.success else html.escape(rec.reason)}</p>{image}"
                    f"<p class='note{'' if rp.matches else ' bad'}'>"
                    f"{html.escape(rp.note)}</p>"
                    "</div>")
        parts.append("</div>")
    return parts


def write_report(folder: str | Path, out: str | Path, *, replays: bool = True,
                 max_frames: int = 48, target_px: int = 420,
                 requery: Requery | None = None) -> Path:
    """Write :func:`build_report` of ``folder`` to ``out``."""
    text = build_report(folder, replays=replays, max_frames=max_frames, target_px=target_px,
                        requery=requery)
    path = Path(out)
    path.write_text(text, encoding="utf-8")
    return path
