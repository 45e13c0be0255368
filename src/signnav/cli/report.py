"""``signnav report`` (a benchmark folder as one HTML page) and ``signnav bench-plots``."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console

from signnav.cli.app import app
from signnav.cli.common import writable_path
from signnav.errors import ConfigError
from signnav.safe_text import safe_text


@app.command("report")
def report(
    folder: Annotated[str, typer.Argument(help="A signnav bench --out folder.")],
    out: Annotated[str | None, typer.Option(
        "--out", help="The HTML file to write (default: FOLDER/report.html).")] = None,
    no_replays: Annotated[bool, typer.Option(
        "--no-replays", help="Leave out the replay animations (faster).")] = False,
    frames: Annotated[int, typer.Option(
        "--frames", help="At most this many frames per replay animation.")] = 48,
) -> None:
    """Write a self-contained HTML report: Table I, plots, replays, settings, versions."""
    from signnav.visualisation.report import load_bench, write_report

    if frames < 2:
        raise ConfigError(f"--frames must be at least 2, got {frames}")
    load_bench(folder)  # a folder it cannot report on fails before anything is written
    target = writable_path(out or str(Path(folder) / "report.html"), "--out")
    t0 = time.perf_counter()
    try:
        write_report(folder, target, replays=not no_replays, max_frames=frames)
    except OSError as exc:
        raise ConfigError(f"--out {target}: cannot write it ({exc.strerror or exc})") from None
    Console(stderr=True, soft_wrap=True).print(
        f"wrote {safe_text(target)} ({target.stat().st_size / 1e6:.2f} MB) in "
        f"{time.perf_counter() - t0:.1f} s", markup=False, highlight=False)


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
