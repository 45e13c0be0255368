"""``signnav bench`` (run a benchmark, resumably) and ``signnav bench-report`` (merge shards)."""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TaskID,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

from signnav.cli.app import app
from signnav.cli.common import PerceptionOption, SensorOption, TextNoiseOption, reasoner_options
from signnav.errors import ConfigError
from signnav.evaluation.bench import (
    RESULTS_FILE,
    SUMMARY_FILE,
    TABLE_MD_FILE,
    TABLE_TEX_FILE,
    report,
    run_bench,
)
from signnav.evaluation.executors import (
    EXECUTORS,
    JobConfig,
    check_ray_address,
    make_executor,
    resolve_ray_address,
)
from signnav.evaluation.metrics import EpisodeRecord
from signnav.evaluation.runner import EpisodeSettings
from signnav.evaluation.suite import parse_shard, resolve_env, suite_envs
from signnav.evaluation.tables import METHOD_TITLES, table_markdown
from signnav.policies import POLICIES
from signnav.policies.base import method_spec
from signnav.registry import Spec
from signnav.safe_text import safe_markup, safe_text
from signnav.words import count


def _methods(text: str | None) -> list[Spec]:
    """The methods ``--methods`` lists, each parsed once (every registered one, the
    paper's first, when it is not given)."""
    if text is None:
        known = [m for m in METHOD_TITLES if m in POLICIES]
        names = known + [m for m in POLICIES.names() if m not in known]
    else:
        names = [m.strip() for m in text.split(",") if m.strip()]
        if not names:
            raise ConfigError(f"--methods must list methods, e.g. frontier,ours; got {text!r}")
    specs = [method_spec(m) for m in names]
    seen: set[str] = set()
    for spec in specs:
        if spec.text in seen:
            raise ConfigError(f"--methods names {spec.text} twice; name each method once")
        seen.add(spec.text)
    return specs


class _Bar:
    """A progress bar that draws only when an episode finishes.

    No refresh thread: the process pool forks its workers after the bar exists, and
    forking a process that runs threads is unsafe.
    """

    def __init__(self, console: Console, enabled: bool) -> None:
        self.progress = Progress(
            TextColumn("[bold]bench[/]"), BarColumn(), MofNCompleteColumn(),
            TimeElapsedColumn(), TextColumn("eta"), TimeRemainingColumn(),
            TextColumn("{task.description}"), console=console, auto_refresh=False,
            disable=not enabled, transient=False)
        self.task: TaskID | None = None
        self.started = False
        self.done = 0  # episodes finished by this run

    def start(self, jobs: int, skipped: int) -> None:
        self.progress.start()
        self.started = True
        self.task = self.progress.add_task("", total=jobs, completed=skipped)
        self.progress.refresh()

    def advance(self, record: EpisodeRecord) -> None:
        assert self.task is not None
        self.done += 1
        mark = "ok" if record.success else record.reason
        self.progress.update(self.task, advance=1,
                             description=safe_markup(f"{record.env} {record.method} "
                                                     f"#{record.episode} {mark}"))
        self.progress.refresh()

    def stop(self) -> None:
        if self.started:
            self.started = False
            self.progress.stop()


@contextlib.contextmanager
def _sigterm_as_ctrl_c() -> Iterator[list[int]]:
    """While this runs, a SIGTERM is a first Ctrl-C: the running episodes finish and are
    kept; a second signal (SIGTERM or SIGINT) stops at once. A SIGKILL that follows (as
    SLURM sends after its grace time) loses nothing that finished either.

    Yields the SIGTERMs received (a list of them): the ``KeyboardInterrupt`` raised may
    reach the caller as a new one (Ray converts those raised while it waits).
    """
    received: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield received
        return

    def handler(signum: int, frame: object) -> None:
        received.append(signum)
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, handler)
    try:
        yield received
    finally:
        signal.signal(signal.SIGTERM, previous)


@app.command()
def bench(
    out: Annotated[str, typer.Option("--out", help="Output folder (rerun it to resume).")],
    suite: Annotated[str | None, typer.Option(
        "--suite", help="A named suite: paper (the paper's seven), generalisation, or real "
        "(real SLAM maps, annotated).")] = None,
    split: Annotated[str | None, typer.Option(
        "--split", help="generalisation suite: tune or test (default: both).")] = None,
    env: Annotated[list[str] | None, typer.Option(
        "--env", help="An environment (built-in name or map file); repeat for several.")] = None,
    methods: Annotated[str | None, typer.Option(
        "--methods", help=f"Comma-separated methods: {', '.join(POLICIES.names())} (default: "
                          "all; signnav methods lists their options).")] = None,
    llm: Annotated[str, typer.Option(
        "--llm", help="Reasoning backend (signnav backends lists them).")] = "rules",
    llm_option: Annotated[list[str] | None, typer.Option(
        "--llm-option", help="KEY=VALUE for the reasoning backend; repeatable.")] = None,
    sensor: SensorOption = "window",
    perception: PerceptionOption = "truth",
    text_noise: TextNoiseOption = "none",
    view: Annotated[int | None, typer.Option(
        "--view", help="Window size k (odd) of every episode (default: each episode's).")
    ] = None,
    horizon: Annotated[int | None, typer.Option(
        "--horizon", help="Step limit T of every episode (default: each episode's).")
    ] = None,
    episodes: Annotated[int | None, typer.Option(
        "--episodes", help="At most N episodes per environment (default: all).")] = None,
    workers: Annotated[int | None, typer.Option(
        "--workers", help="Parallel workers (default: the CPU count); joining a Ray cluster, "
        "at most this many jobs in flight (default: its CPUs).")] = None,
    executor: Annotated[str, typer.Option(
        "--executor", help=f"Where jobs run: {' or '.join(EXECUTORS.names())}.")] = "process",
    ray_address: Annotated[str | None, typer.Option(
        "--ray-address", help="HOST:PORT of a running Ray cluster to join (default: "
        "RAY_ADDRESS, else a private local one).")] = None,
    shard: Annotated[str, typer.Option(
        "--shard", help="Run only shard I of N (every N-th job), e.g. 2/4.")] = "1/1",
    no_paths: Annotated[bool, typer.Option(
        "--no-paths", help="Leave the paths and the answers each question got out of "
                           "results.jsonl (a report then cannot replay model answers).")
    ] = False,
    quiet: Annotated[bool, typer.Option("--quiet", help="No progress bar, no table.")] = False,
) -> None:
    """Run every (environment, method, episode), resumably, and write the paper's Table I."""
    if executor not in EXECUTORS:
        raise ConfigError(f"--executor must be one of {', '.join(EXECUTORS.names())}, "
                          f"got {executor!r}")
    if ray_address is not None and executor != "ray":
        raise ConfigError("--ray-address needs --executor ray")
    method_list = _methods(methods)
    shard_of = parse_shard(shard)
    if env:
        if suite is not None:
            raise ConfigError("give --suite or --env, not both")
        if split is not None:
            raise ConfigError("--split needs --suite generalisation")
        envs = [resolve_env(e) for e in env]
    else:
        envs = suite_envs(suite or "paper", split)
    config = JobConfig(llm=llm, llm_config=reasoner_options(None, None, None, False, llm_option),
                       keep_path=not no_paths,
                       settings=EpisodeSettings(view=view, horizon=horizon, sensor=sensor,
                                                perception=perception, text_noise=text_noise))
    runner = make_executor(executor, workers=workers, ray_address=ray_address)
    if executor == "ray":
        address, source = resolve_ray_address(ray_address)
        if address is not None:  # before the progress bar: a wrong one is one line
            check_ray_address(address, source)
    console = Console(stderr=True, soft_wrap=True)
    bar = _Bar(console, enabled=not quiet)
    t0 = time.perf_counter()
    terminated: list[int] = []
    try:
        with _sigterm_as_ctrl_c() as terminated:
            outcome = run_bench(out, envs=envs, methods=method_list, episodes=episodes,
                                shard=shard_of, config=config, executor=runner,
                                on_start=bar.start, on_record=bar.advance)
    except KeyboardInterrupt:
        bar.stop()
        what = "terminated" if terminated else "interrupted"
        console.print(f"signnav: {what}; {count(bar.done, 'new episode')} "
                      f"{'is' if bar.done == 1 else 'are'} kept in "
                      f"{safe_text(out)}/{RESULTS_FILE}: rerun the same command to go on",
                      markup=False, highlight=False)
        if terminated:
            raise typer.Exit(128 + signal.SIGTERM) from None
        raise
    finally:
        bar.stop()
    elapsed = time.perf_counter() - t0
    for note in outcome.dropped:
        console.print(f"signnav: warning: {safe_text(note)}", markup=False, highlight=False)
    if not quiet:
        sys.stdout.write(safe_text(table_markdown(outcome.summary), lines=True))
    console.print(
        f"ran {count(outcome.ran, 'episode')} ({outcome.skipped} of {outcome.jobs} were done "
        f"already) in {elapsed:.1f} s; wrote {_files(out, RESULTS_FILE, SUMMARY_FILE)}",
        markup=False, highlight=False)


def _files(folder: str, *first: str) -> str:
    """The files a bench command wrote into ``folder``, each as a path."""
    return ", ".join(safe_text(Path(folder) / name)
                     for name in (*first, TABLE_MD_FILE, TABLE_TEX_FILE))


@app.command("bench-report")
def bench_report(
    folders: Annotated[list[str], typer.Argument(help="signnav bench --out folders (shards).")],
    out: Annotated[str | None, typer.Option(
        "--out", help="Where to write the merged reports (default: the first folder).")] = None,
    quiet: Annotated[bool, typer.Option("--quiet", help="Do not print the table.")] = False,
) -> None:
    """Rebuild summary.json, table.md and table.tex from the results of one or more folders."""
    summary, notes = report(folders, out)
    console = Console(stderr=True, soft_wrap=True)
    for note in notes:
        console.print(f"signnav: warning: {safe_text(note)}", markup=False, highlight=False)
    if not quiet:
        sys.stdout.write(safe_text(table_markdown(summary), lines=True))
    episodes = sum(r.stats.episodes for r in summary.overall)
    console.print(f"{count(episodes, 'episode')} from {count(len(folders), 'folder')}; wrote "
                  f"{_files(out or folders[0], SUMMARY_FILE)}", markup=False, highlight=False)
