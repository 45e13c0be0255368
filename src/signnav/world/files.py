"""Files and numbers that come from elsewhere, read within bounds.

Every reader of something signnav did not make in this run (a map, an episodes file, a
floor plan, a robot config, a results folder someone handed over, a response-cache
entry, a ``--seen`` mask, a reasoning test set) goes through this module, so that no
such input can hang, exhaust or crash a run:

* :func:`read_bytes` / :func:`read_text` read a **regular file** only: a FIFO, a device
  (``/dev/zero``), a socket or a folder is refused before it is read (and a FIFO is
  never opened, so nothing waits for a writer); the size is checked against a cap
  before reading, and the read stops at the cap whatever the file claims; a symlink
  loop is one line, not a traceback.
* :func:`list_files` lists a folder's files, looking at a bounded number of entries and
  following no symlink to a folder (so no loop and no deep tree is walked).
* :func:`loads_json` checks how deeply JSON nests *before* parsing it (the parser
  recurses), with :func:`json_depth`, a vectorised scan.
* :func:`check_number`, :func:`check_seed` and :func:`check_cells` are the one check of a
  number that becomes a size, a count or a seed: a finite real in range, before any
  array is allocated; image headers and grid shapes are checked by :func:`check_cells`
  before anything is decoded.

Each reader passes the :class:`~signnav.errors.SignnavError` it raises (a map reader a
:class:`~signnav.errors.MapFormatError`, a config reader a ``ConfigError``) and what the
file is, so the one line names the file, what it should have been and how to fix it.
"""

from __future__ import annotations

import json
import math
import os
import stat
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np

from signnav.errors import ConfigError, SignnavError

__all__ = [
    "MAX_CACHE_ENTRY_BYTES",
    "MAX_CELLS",
    "MAX_FILE_BYTES",
    "MAX_FOLDER_ENTRIES",
    "MAX_IMAGE_BYTES",
    "MAX_JSON_DEPTH",
    "MAX_LOG_BYTES",
    "MAX_RESULTS_BYTES",
    "MAX_SEED",
    "check_cells",
    "check_number",
    "check_seed",
    "json_depth",
    "list_files",
    "loads_json",
    "read_bytes",
    "read_text",
]

_MiB = 1 << 20

#: The largest map, episodes, plan sidecar, recipe or config file read (bytes). A map
#: of this size is a grid of ~30 million cells, far past the largest building shipped
#: (40 KB); the cap keeps any one file's text, and the arrays made from it, well under
#: a gigabyte.
MAX_FILE_BYTES = 32 * _MiB
#: The largest image read (PNG, PGM, JPEG bytes; its pixels are capped by MAX_CELLS).
MAX_IMAGE_BYTES = 64 * _MiB
#: A results.jsonl is signnav's own output but may come from elsewhere (a shared folder).
MAX_RESULTS_BYTES = 1024 * _MiB
#: A deployment log (one JSON line an event) read back for its path.
MAX_LOG_BYTES = 256 * _MiB
#: One response-cache entry: a request (prompts of at most 48 x 48 cells) and an answer.
MAX_CACHE_ENTRY_BYTES = 4 * _MiB
#: Entries of one folder looked at by :func:`list_files`.
MAX_FOLDER_ENTRIES = 10_000
#: How deeply JSON from elsewhere may nest (signnav's own files nest at most 6 deep).
MAX_JSON_DEPTH = 128
#: The most cells of a grid, or pixels of an image, signnav makes arrays for: 16
#: million (4000 x 4000, a 200 m square at 5 cm a pixel). Images are checked by their
#: header before they are decoded; grids before their arrays are allocated.
MAX_CELLS = 16_000_000
#: The largest seed taken (numpy's and gymnasium's seeds are unsigned 32-bit at most in
#: the places a seed is passed on: ``RandomState``, llama.cpp).
MAX_SEED = 2**32 - 1


def _size(n: float) -> str:
    if n >= _MiB:
        return f"{n / _MiB:.1f} MB"
    if n >= 1024:
        return f"{n / 1024:.1f} KB"
    return f"{int(n)} bytes"


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def _why(exc: OSError) -> str:
    import errno

    if exc.errno == errno.ELOOP:
        return "a symlink loop"
    return str(exc.strerror or exc)


def read_bytes(path: str | Path, what: str, error: type[SignnavError] = ConfigError, *,
               max_bytes: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of the regular file ``path``, at most ``max_bytes`` of them.

    A FIFO, device, socket or folder, a file larger than the cap (by its size, checked
    before reading, or by what reading it gives), a missing file, a symlink loop: one
    line of ``error`` naming ``path`` and ``what`` it should be.
    """
    p = Path(path)
    try:
        # stat first: a FIFO or a device is refused without being opened at all.
        mode = os.stat(p).st_mode
        if not stat.S_ISREG(mode):
            raise error(f"{p}: {what} is {_kind(mode)}, not a regular file; give a file")
        flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0) \
            | getattr(os, "O_CLOEXEC", 0) | getattr(os, "O_BINARY", 0)
        fd = os.open(p, flags)
    except OSError as exc:
        raise error(f"{p}: cannot read {what} ({_why(exc)})") from None
    try:
        st = os.fstat(fd)  # what was opened (it may have been swapped since the stat)
        if not stat.S_ISREG(st.st_mode):
            raise error(f"{p}: {what} is {_kind(st.st_mode)}, not a regular file; give a file")
        if st.st_size > max_bytes:
            raise error(f"{p}: {what} is {_size(st.st_size)}; signnav reads at most "
                        f"{_size(max_bytes)} of it")
        chunks: list[bytes] = []
        total = 0
        while True:
            chunk = os.read(fd, min(4 * _MiB, max_bytes + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
            if total > max_bytes:  # it grew, or its size said nothing (/proc)
                raise error(f"{p}: {what} is larger than {_size(max_bytes)}; signnav reads "
                            "at most that much of it")
        return b"".join(chunks)
    except OSError as exc:
        raise error(f"{p}: cannot read {what} ({_why(exc)})") from None
    finally:
        os.close(fd)


def read_text(path: str | Path, what: str, error: type[SignnavError] = ConfigError, *,
              max_bytes: int = MAX_FILE_BYTES) -> str:
    """The UTF-8 text of the regular file ``path`` (read by :func:`read_bytes`); a
    one-line ``error`` when it cannot be read or is not UTF-8 (naming the first bad
    byte and its line)."""
    data = read_bytes(path, what, error, max_bytes=max_bytes)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise error(f"{path}:{line}: {what} is not UTF-8 text (byte {data[exc.start]:#04x} at "
                    f"offset {exc.start}); save it as UTF-8") from None


def list_files(folder: str | Path, suffixes: Iterable[str], what: str,
               error: type[SignnavError] = ConfigError, *,
               max_entries: int = MAX_FOLDER_ENTRIES) -> list[Path]:
    """The regular files directly in ``folder`` whose names end in one of ``suffixes``,
    sorted by name.

    At most ``max_entries`` entries are looked at (more is one line of ``error``); no
    subfolder is entered, so neither a symlink loop nor a deep tree is walked. An entry
    with a wanted suffix that is not a regular file (a FIFO, a folder, a symlink loop)
    is an error naming it.
    """
    root = Path(folder)
    wanted = tuple(suffixes)
    found: list[Path] = []
    try:
        with os.scandir(root) as entries:
            for n, entry in enumerate(entries, start=1):
                if n > max_entries:
                    raise error(f"{root}: more than {max_entries} entries in the folder of "
                                f"{what}; give a folder holding only them")
                if not entry.name.endswith(wanted):
                    continue
                path = root / entry.name
                try:
                    mode = os.stat(path).st_mode
                except OSError as exc:
                    raise error(f"{path}: cannot read {what} ({_why(exc)})") from None
                if not stat.S_ISREG(mode):
                    raise error(f"{path}: {what} is {_kind(mode)}, not a regular file; "
                                "remove it from the folder")
                found.append(path)
    except OSError as exc:
        raise error(f"{root}: cannot list the folder of {what} ({_why(exc)})") from None
    return sorted(found)


def json_depth(data: bytes | str) -> int:
    """How deeply the JSON text ``data`` nests (``[]`` and ``{}`` outside strings).

    Exact for valid JSON, and for the valid prefix of invalid JSON (which is all a
    parser reads before it fails), in a few vectorised passes: a 4 MB document takes
    milliseconds whatever it holds.
    """
    raw = data.encode("utf-8", "surrogatepass") if isinstance(data, str) else data
    if not raw:
        return 0
    a = np.frombuffer(raw, dtype=np.uint8)
    quotes = np.flatnonzero(a == 0x22)
    backslash = a == 0x5C
    if quotes.size and backslash.any():
        # A quote is escaped when an odd run of backslashes ends right before it.
        edges = np.diff(np.concatenate(([0], backslash.view(np.int8), [0])))
        starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
        run = np.maximum(np.searchsorted(starts, quotes - 1, side="right") - 1, 0)
        length = np.where((ends[run] == quotes) & (starts[run] < quotes),
                          quotes - starts[run], 0) if starts.size else np.zeros_like(quotes)
        quotes = quotes[length % 2 == 0]
    opens = np.flatnonzero((a == 0x5B) | (a == 0x7B))
    closes = np.flatnonzero((a == 0x5D) | (a == 0x7D))
    if not opens.size:
        return 0
    # A bracket counts outside strings: after an even number of (unescaped) quotes.
    opens = opens[np.searchsorted(quotes, opens) % 2 == 0]
    closes = closes[np.searchsorted(quotes, closes) % 2 == 0]
    steps = np.zeros(a.size, dtype=np.int8)
    steps[opens] = 1
    steps[closes] = -1
    return int(max(0, np.cumsum(steps, dtype=np.int32).max()))


def loads_json(data: bytes | str, what: str, error: type[SignnavError] = ConfigError, *,
               max_depth: int = MAX_JSON_DEPTH) -> Any:
    """``json.loads(data)`` with the nesting checked first (at most ``max_depth``);
    anything that is not JSON Python can hold (bad syntax, a number of 5000 digits) is
    one line of ``error`` naming ``what``."""
    depth = json_depth(data)
    if depth > max_depth:
        raise error(f"{what} nests {depth} levels deep; signnav reads at most {max_depth}")
    try:
        return json.loads(data)
    except json.JSONDecodeError as exc:
        raise error(f"{what} is not JSON ({exc.msg} at line {exc.lineno} column "
                    f"{exc.colno})") from None
    except (ValueError, RecursionError, UnicodeDecodeError) as exc:
        raise error(f"{what}: a value cannot be read ({str(exc)[:120]})") from None


def check_number(value: object, what: str, error: type[SignnavError] = ConfigError, *,
                 low: float | None = None, high: float | None = None,
                 low_open: bool = False, integer: bool = False) -> float:
    """``value`` as a float, if it is a finite real number (not a bool, not NaN, not
    infinite) within ``[low, high]`` (``(low, high]`` with ``low_open``) and, with
    ``integer``, a whole number; else one line of ``error`` naming ``what``.

    The one check of every number that becomes a size (a resolution, a pixel size, a
    window, a count): used before the number is divided by, multiplied out or turned
    into an array's shape.
    """
    number: float | None = None
    if not isinstance(value, bool):
        if isinstance(value, int):
            number = float(value) if abs(value) < 2**1000 else math.inf
        elif isinstance(value, float | np.floating | np.integer):
            number = float(value)
    if number is None or not math.isfinite(number):
        raise error(f"{what} must be a finite number{_range(low, high, low_open)}, "
                    f"got {_shown(value)}")
    if integer and not number.is_integer():
        raise error(f"{what} must be a whole number{_range(low, high, low_open)}, "
                    f"got {_shown(value)}")
    if (low is not None and (number < low or (low_open and number == low))) or \
            (high is not None and number > high):
        raise error(f"{what} must be{_range(low, high, low_open)}, got {_shown(value)}")
    return number


def check_seed(value: object, what: str, error: type[SignnavError] = ConfigError) -> int:
    """``value`` as a seed: a whole number from 0 to :data:`MAX_SEED`; else one line."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise error(f"{what} must be a whole number from 0 to {MAX_SEED}, got {_shown(value)}")
    if not 0 <= int(value) <= MAX_SEED:
        raise error(f"{what} must be a whole number from 0 to {MAX_SEED}, got {_shown(value)}")
    return int(value)


def check_cells(rows: object, cols: object, what: str,
                error: type[SignnavError] = ConfigError, *,
                max_cells: int = MAX_CELLS) -> tuple[int, int]:
    """``(rows, cols)`` as the shape of a grid or image to allocate: whole numbers >= 1
    whose product is at most ``max_cells``; else one line of ``error``.

    Image headers are checked with it before decoding; grids before their arrays exist.
    """
    r = int(check_number(rows, f"{what}: the number of rows", error, low=1, integer=True))
    c = int(check_number(cols, f"{what}: the number of columns", error, low=1, integer=True))
    if r * c > max_cells:
        raise error(f"{what} is {c} x {r} = {r * c:,} cells; signnav makes grids of at most "
                    f"{max_cells:,} (scale it down first)")
    return r, c


def _range(low: float | None, high: float | None, low_open: bool) -> str:
    if low is None and high is None:
        return ""
    if high is None:
        return f" {'>' if low_open else '>='} {low:g}"
    if low is None:
        return f" <= {high:g}"
    return f" {'above' if low_open else 'from'} {low:g} {'and at most' if low_open else 'to'} " \
        f"{high:g}"


def _shown(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."
