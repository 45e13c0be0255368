"""``signnav report`` (a benchmark folder as one HTML page) and ``signnav bench-plots``."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.console import Console

from signnav.cli.app import app
from signnav.cli.common import reasoner_options, writable_path
from signnav.errors import ConfigError
from signnav.safe_text import safe_text

if TYPE_CHECKING:
    from signnav.reasoning.base import Reasoner


@app.command("report")
def report(
    folder: Annotated[str, typer.Argument(help="A signnav bench --out folder.")],
    out: Annotated[str | None, typer.Option(
        "--out", help="The HTML file to write (default: FOLDER/report.html).")] = None,
    no_replays: Annotated[bool, typer.Option(
        "--no-replays", help="Leave out the replay animations (faster).")] = False,
    frames: Annotated[int, typer.Option(
        "--frames", help="At most this many frames per replay animation.")] = 48,
    requery: Annotated[bool, typer.Option(
        "--requery", help="Replay by asking a backend again (the one --llm and its options "
                          "on this command line name) instead of from the recorded "
                          "answers.")] = False,
    llm: Annotated[str | None, typer.Option(
        "--llm", help="With --requery: the backend to ask (default: the folder's kind of "
                      "backend, with none of the folder's options).")] = None,
    base_url: Annotated[str | None, typer.Option(
        "--base-url", help="With --requery: openai server URL (or OPENAI_BASE_URL).")] = None,
    model: Annotated[str | None, typer.Option(
        "--model", help="With --requery: model name.")] = None,
    llm_option: Annotated[list[str] | None, typer.Option(
        "--llm-option", help="With --requery: KEY=VALUE for the backend; repeatable.")
    ] = None,
) -> None:
    """Write a self-contained HTML report: Table I, plots, replays, settings, versions.

    Replays answer every question from the answers the benchmark recorded: the report
    asks no model and sends nothing anywhere unless --requery is given.
    """
    from signnav.visualisation.report import load_bench, write_report

    if frames < 2:
        raise ConfigError(f"--frames must be at least 2, got {frames}")
    asked = [flag for flag, value in (("--llm", llm), ("--base-url", base_url),
                                      ("--model", model), ("--llm-option", llm_option))
             if value]
    if asked and not requery:
        raise ConfigError(f"{asked[0]} needs --requery (without it the replays use the "
                          "recorded answers and ask no backend)")
    if requery and no_replays:
        raise ConfigError("--requery needs the replays; leave out --no-replays")
    bench = load_bench(folder)  # a folder it cannot report on fails before anything is written
    factory = _requery_backend(llm, bench.llm, base_url, model, llm_option) \
        if requery else None
    target = writable_path(out or str(Path(folder) / "report.html"), "--out")
    t0 = time.perf_counter()
    try:
        write_report(folder, target, replays=not no_replays, max_frames=frames,
                     requery=factory)
    except OSError as exc:
        raise ConfigError(f"--out {target}: cannot write it ({exc.strerror or exc})") from None
    Console(stderr=True, soft_wrap=True).print(
        f"wrote {safe_text(target)} ({target.stat().st_size / 1e6:.2f} MB) in "
        f"{time.perf_counter() - t0:.1f} s", markup=False, highlight=False)


def _requery_backend(llm: str | None, folder_llm: str, base_url: str | None,
                     model: str | None, llm_option: list[str] | None) -> Callable[[], Reasoner]:
    """The backend ``--requery`` asks: built from this command line and the environment
    only (``--llm`` as given, else the folder's kind of backend, ``openai`` say). None of
    the folder's options is used: a base URL read from a folder someone else wrote would
    send them your key."""
    from signnav.reasoning import users_reasoner
    from signnav.registry import split_spec

    options = reasoner_options(base_url, model, None, False, llm_option)
    spec = llm if llm is not None else split_spec(folder_llm, "backend option")[0]
    users_reasoner(spec, options)  # a bad backend or option fails before any work
    return lambda: users_reasoner(spec, options)


@app.command("bench-plots")
def bench_plots(
    folder: Annotated[str, typer.Argument(help="A signnav bench --out folder.")],
    out: Annotated[str | None, typer.Option(
        "--out", help="Folder for the PNGs (default: FOLDER).")] = None,
) -> None:
    """Plot a benchmark: SPL and SR per environment, steps against shortest, questions."""
    from signnav.visualisation.bench_plots import write_bench_plots
    from signnav.visualisation.report import load_bench

    bench = load_bench(folder)
    target = Path(out or folder)
    writable_path(str(target / "spl_sr.png"), "--out")
    try:
        paths = write_bench_plots(bench.summary(), bench.records, target)
    except OSError as exc:
        raise ConfigError(f"--out {target}: cannot write there ({exc.strerror or exc})") from None
    Console(stderr=True, soft_wrap=True).print(
        "wrote " + safe_text(", ".join(str(p) for p in paths)), markup=False, highlight=False)
