"""Small helpers shared by command modules: argument parsing and map resolution."""

from __future__ import annotations

import contextlib
import json
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any

import typer

from signnav.errors import ConfigError, MapFormatError, OutputError, SignnavError
from signnav.registry import parse_value
from signnav.safe_text import safe_json, safe_text
from signnav.world.cells import Cell
from signnav.world.episodes import EpisodeSet, load_episodes
from signnav.world.grid import GridMap
from signnav.world.levels import MultiLevelMap
from signnav.world.mapfile import load_map

__all__ = ["PICTURE_SUFFIXES", "PerceptionOption", "SensorOption", "TextNoiseOption",
           "check_picture", "draw_picture", "emit_json", "kept_if_valid", "map_episodes",
           "note_view", "note_wrote", "parse_cell", "reasoner_options", "resolve_building",
           "resolve_map", "start_floor", "writable_path"]

#: The picture types ``--out``/``--picture`` may name (what matplotlib writes here).
PICTURE_SUFFIXES = (".png", ".jpg", ".jpeg", ".pdf", ".svg", ".svgz", ".tif", ".tiff",
                    ".webp", ".gif", ".eps", ".ps")


#: ``--sensor``, ``--perception`` and ``--text-noise``: how the agent sees and reads, the
#: same on every command that runs episodes.
SensorOption = Annotated[str, typer.Option(
    "--sensor", help="window (the whole k x k window), cone:fov=DEG:range=CELLS, or "
                     "camera[:fov=DEG][:range=CELLS][:size=WxH][:cameras=N] "
                     "(signnav sensors lists them).")]
PerceptionOption = Annotated[str, typer.Option(
    "--perception", help="truth (the labels, exact) or ocr[:engine=rapidocr|tesseract] "
                         "(read from the camera frames; needs --sensor camera).")]
TextNoiseOption = Annotated[str, typer.Option(
    "--text-noise", help="none, or ocr:rate=Q[:seed=S]: read every label as OCR "
                         "would, Q the error rate a character.")]


def parse_cell(text: str, what: str = "--start") -> Cell:
    """``"R,C"`` as a cell; a one-line error otherwise."""
    if not text.strip():
        raise ConfigError(f"{what} must be ROW,COL (e.g. 3,4), got an empty value")
    parts = text.replace(" ", "").split(",")
    try:
        if len(parts) != 2:
            raise ValueError
        return (int(parts[0]), int(parts[1]))
    except ValueError:
        raise ConfigError(f"{what} must be ROW,COL (e.g. 3,4), got {text!r}") from None


def resolve_map(map_path: str | None, env: str | None) -> tuple[str, GridMap]:
    """The map named by ``--map FILE`` or ``--env NAME`` (exactly one of them)."""
    if (map_path is None) == (env is None):
        raise ConfigError("give exactly one of --map FILE or --env NAME")
    if env is not None:
        from signnav.buildings.catalog import load_env

        return env, load_env(env)
    assert map_path is not None
    try:
        from signnav.buildings.catalog import resolve_map as resolve_any
    except ImportError:  # no catalog: signnav-map/1 files only
        if not Path(map_path).exists():
            raise MapFormatError(f"{map_path}: no such map file") from None
        grid_map = load_map(map_path)
        return grid_map.name, grid_map
    # A built-in name, a signnav-map/1 file or a nav2 map.yaml, as everywhere else.
    return resolve_any(map_path)


def resolve_building(map_path: str | None, env: str | None
                     ) -> tuple[str, GridMap | MultiLevelMap]:
    """:func:`resolve_map`, and a ``signnav-map/1`` building of levels too (``--map``)."""
    if map_path is None or env is not None:
        return resolve_map(map_path, env)
    from signnav.buildings.catalog import resolve_building as resolve_any

    return resolve_any(map_path)


def start_floor(grid_map: GridMap | MultiLevelMap, floor: int | None,
                flag: str = "--floor") -> int | None:
    """``floor`` checked to be a floor of ``grid_map`` (``None`` stays ``None``); a
    one-line error for a floor the building lacks, or any floor on a single-floor map."""
    if floor is None:
        return None
    if not isinstance(grid_map, MultiLevelMap):
        raise ConfigError(f"{flag} {floor}: map {grid_map.name!r} has one floor; {flag} "
                          "picks the start floor of a building of levels")
    if grid_map.level_of_floor(floor) is None:
        have = ", ".join(str(f) for f in grid_map.floors)
        raise ConfigError(f"{flag} {floor} is not a floor of {grid_map.name!r} (its floors: "
                          f"{have})")
    return floor


def check_picture(flag: str, out: str) -> Path:
    """``out`` as a picture path (a known type, not a folder), or a one-line error."""
    path = Path(out)
    if path.is_dir():
        raise ConfigError(f"{flag} {out} is a folder; give a file name such as map.png")
    if path.suffix.lower() not in PICTURE_SUFFIXES:
        raise ConfigError(f"{flag} {out}: unknown picture type {path.suffix or '(none)'!r}; "
                          f"use one of {', '.join(PICTURE_SUFFIXES)}")
    return writable_path(out, flag)


def note_view(view: int | None, grid_map: GridMap | MultiLevelMap,
              flag: str = "--view") -> None:
    """Say on stderr, in one line, when ``view`` is cut to the map's size."""
    if view is None:
        return
    from signnav.world.observation import fit_view

    k = fit_view(view, grid_map.shape)
    if k != view:
        rows, cols = grid_map.shape
        print(f"signnav: note: {flag} {view} is simulated as {k}: a {k} x {k} window already "
              f"sees all of the {rows} x {cols} map", file=sys.stderr)


def draw_picture(flag: str, out: str, draw: Callable[[Path], Path]) -> Path:
    """Run ``draw(path)`` to write the picture ``out`` named by ``flag``; one-line errors.

    The type must be one of :data:`PICTURE_SUFFIXES` and the folder must exist. A
    picture drawn smaller than asked (a huge map) is said on stderr in one line.
    """
    import warnings

    from signnav.visualisation.render import PictureScaled

    path = check_picture(flag, out)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", PictureScaled)
            written = draw(path)
    except OSError as exc:
        raise OutputError(f"{flag} {out}: cannot write the picture "
                          f"({exc.strerror or exc})") from None
    for w in caught:
        if issubclass(w.category, PictureScaled):
            print(f"signnav: note: {safe_text(w.message)}", file=sys.stderr)
    return written


def note_wrote(path: str | Path, detail: str = "") -> None:
    """Say on stderr, in one line, that a file was written (stdout stays for --json)."""
    from signnav.safe_text import safe_text

    print(f"wrote {safe_text(path)}" + (f" ({safe_text(detail)})" if detail else ""),
          file=sys.stderr)


def map_episodes(env: str | None, map_path: str | Path | None,
                 flag: str = "--episode") -> EpisodeSet:
    """The shipped episodes of a built-in environment, or those beside a map file
    (``NAME.episodes.yaml``, as ``signnav map annotate`` writes them)."""
    if env is not None or (map_path is not None and not Path(map_path).exists()):
        from signnav.buildings.catalog import load_env_episodes

        return load_env_episodes(env or str(map_path))
    assert map_path is not None
    from signnav.evaluation.suite import file_env

    try:
        spec = file_env(map_path)
    except ConfigError:
        path = Path(map_path)
        stem = path.name.removesuffix(path.suffix)
        raise ConfigError(f"{path}: {flag} needs the map's episodes beside it, as "
                          f"{stem}.episodes.yaml (signnav map annotate writes them)") from None
    assert spec.episodes_path is not None
    return load_episodes(spec.episodes_path)


def emit_json(obj: Any) -> None:
    """One JSON document on stdout (what a terminal would obey written as ``\\uXXXX``)."""
    sys.stdout.write(safe_json(json.dumps(obj, ensure_ascii=False)) + "\n")


def reasoner_options(
    base_url: str | None, model: str | None, api_key: str | None, no_cache: bool,
    llm_options: list[str] | None,
) -> dict[str, Any]:
    """Backend keyword options from the common flags (KEY=VALUE for the rest)."""
    opts: dict[str, Any] = {}
    for item in llm_options or []:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ConfigError(f"--llm-option must be KEY=VALUE, got {item!r}")
        opts[key.strip().replace("-", "_")] = parse_value(value.strip())
    if base_url:
        opts["base_url"] = base_url
    if model:
        opts["model"] = model
    if api_key:
        opts["api_key"] = api_key
    if no_cache:
        opts["cache"] = False
    return opts


def kept_if_valid(paths: list[Path], write_and_check: Callable[[], None]) -> None:
    """Run ``write_and_check`` (which writes ``paths`` and reads them back as their
    users will); if it fails, remove every one of ``paths`` and say why in one line, so
    that a command never exits 0 leaving files that do not work."""
    try:
        write_and_check()
    except (SignnavError, OSError) as exc:
        for path in paths:
            with contextlib.suppress(OSError):
                path.unlink()
        what = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
        names = " and ".join(str(p) for p in paths)
        raise OutputError(f"what was written to {names} does not load back ({what}); "
                          "nothing is kept") from None


def writable_path(text: str, what: str) -> Path:
    """``text`` as a file path that can be written (checked before any work is done).

    A bench folder's own files (its records, its manifest, the reports rebuilt from
    them) are refused: only ``signnav bench`` writes those.
    """
    from signnav.evaluation.outfolder import refuse_records

    path = Path(text)
    refuse_records(path, what)
    parent = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise ConfigError(f"{what} {text}: is a folder; give a file name")
    if not parent.is_dir():
        raise ConfigError(f"{what} {text}: no folder {str(parent)!r} to write into")
    if not os.access(parent, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise ConfigError(f"{what} {text}: not writable (permission denied)")
    return path
