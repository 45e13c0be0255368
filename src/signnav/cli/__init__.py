"""The ``signnav`` command line: a thin layer over the library.

Each command lives in its own module and attaches itself to :data:`signnav.cli.app.app`.
Every user error is one line on stderr and exit status 2, never a traceback. Whatever a
command prints passes a :class:`~signnav.secrets.Redactor` of the keys and passwords on
its command line and in the environment (in any escaped form), the last guard behind
each command's own care.
"""

from __future__ import annotations

import contextlib
import importlib
import io
import sys
import warnings
from collections.abc import Callable, Iterator
from typing import TextIO

import typer
from typer._click import exceptions as cx  # typer 0.29 vendors click here

from signnav.cli.app import app
from signnav.errors import SignnavError
from signnav.safe_text import safe_text
from signnav.secrets import Redactor, argv_secrets, environment_secrets

__all__ = ["app", "main"]

# Modules that define commands; importing one registers its commands.
_COMMAND_MODULES = (
    "signnav.cli.run",
    "signnav.cli.maps",
    "signnav.cli.bench",
    "signnav.cli.predict",
    "signnav.cli.reasoning",
    "signnav.cli.envs",
    "signnav.cli.render",
    "signnav.cli.report",
    "signnav.cli.deploy",
    "signnav.cli.plugins",
)


_LONGEST = 600  # characters of an error message shown (a 100 KB command is not echoed)


def _error(message: str, redact: Callable[[str], str] = str) -> None:
    """A user error as one line on stderr, however long or many-lined its message
    (redacted before it is cut, so no part of a key is left)."""
    line = safe_text(redact(" ".join(message.split())))
    if len(line) > _LONGEST:
        line = f"{line[:_LONGEST - 100]} ... {line[-60:]} ({len(line)} characters in all)"
    print(f"signnav: error: {line}", file=sys.stderr)


def _warning(message: Warning | str, category: type[Warning], filename: str, lineno: int,
             file: TextIO | None = None, line: str | None = None) -> None:
    """A warning as one line on stderr (Python's default adds the file and source line)."""
    print(f"signnav: warning: {safe_text(' '.join(str(message).split()))}",
          file=file or sys.stderr)


class _Redacting(io.TextIOBase):
    """A text stream that masks secrets in what is written to ``stream``."""

    def __init__(self, stream: TextIO, redact: Redactor) -> None:
        self._stream = stream
        self._redact = redact

    def write(self, text: str) -> int:
        self._stream.write(self._redact(text))
        return len(text)

    def flush(self) -> None:
        self._stream.flush()

    def isatty(self) -> bool:
        return self._stream.isatty()

    def fileno(self) -> int:
        return self._stream.fileno()

    @property
    def encoding(self) -> str:  # type: ignore[override]
        return getattr(self._stream, "encoding", None) or "utf-8"

    @property
    def errors(self) -> str | None:  # type: ignore[override]
        return getattr(self._stream, "errors", None)


@contextlib.contextmanager
def _redacted_output(redact: Redactor) -> Iterator[None]:
    if not redact:
        yield
        return
    out, err = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = _Redacting(out, redact), _Redacting(err, redact)
    try:
        yield
    finally:
        sys.stdout, sys.stderr = out, err


def _load_commands() -> None:
    for name in _COMMAND_MODULES:
        importlib.import_module(name)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``signnav`` script; returns the exit status."""
    _load_commands()
    args = sys.argv[1:] if argv is None else argv
    redact = Redactor([*argv_secrets(args), *environment_secrets()])
    with warnings.catch_warnings(), _redacted_output(redact):
        warnings.showwarning = _warning
        return _main(args, redact)


def _main(args: list[str], redact: Redactor) -> int:
    try:
        result = app(args=args, prog_name="signnav", standalone_mode=False)
    except cx.NoArgsIsHelpError:
        return 0
    except cx.UsageError as exc:
        _error(exc.format_message(), redact)
        return 2
    except typer.Exit as exc:
        return int(exc.exit_code)
    except typer.Abort:
        print("signnav: interrupted", file=sys.stderr)
        return 130
    except cx.ClickException as exc:
        _error(exc.format_message(), redact)
        return 2
    except SignnavError as exc:
        _error(str(exc), redact)
        return 2
    except OSError as exc:  # a file or folder named on the command line that the OS refuses
        _error(f"{exc.filename}: {exc.strerror}" if exc.filename and exc.strerror else str(exc),
               redact)
        return 2
    except KeyboardInterrupt:
        print("signnav: interrupted", file=sys.stderr)
        return 130
    return int(result) if isinstance(result, int) else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
