"""The package's exceptions. Every message says what is wrong and how to fix it.

The CLI turns any :class:`SignnavError` into one line on stderr and exit status 2.
"""

from __future__ import annotations

__all__ = [
    "ConfigError",
    "EpisodeFormatError",
    "GoalError",
    "MapFormatError",
    "OutputError",
    "ReasonerError",
    "RobotError",
    "SignnavError",
    "UnknownNameError",
    "WorkerError",
    "require",
]


class SignnavError(Exception):
    """Base class of every error signnav raises on purpose."""


class ConfigError(SignnavError, ValueError):
    """A parameter or option has a value signnav cannot use."""


class MapFormatError(SignnavError, ValueError):
    """A map file is not valid ``signnav-map/1`` (or a map import failed)."""


class EpisodeFormatError(SignnavError, ValueError):
    """An episodes file is not valid ``signnav-episodes/1``."""


class GoalError(SignnavError, ValueError):
    """A command names no room id, or a room the map does not have."""


class UnknownNameError(ConfigError, KeyError):
    """A registry was asked for a name it does not know (a method, a backend, a sensor,
    an executor, a robot, an environment): a configuration error like any other."""

    def __str__(self) -> str:  # KeyError would repr() the message
        return str(self.args[0]) if self.args else ""


class ReasonerError(SignnavError, RuntimeError):
    """A reasoning backend could not give a valid answer."""


class RobotError(SignnavError, RuntimeError):
    """A robot or its bridge failed: unreachable, E-stopped, lost, or a fault mid-move."""


class OutputError(SignnavError, OSError):
    """An output file or folder cannot be created or written (a full disk, say)."""


class WorkerError(SignnavError, RuntimeError):
    """A worker process died (killed, out of memory) before finishing its job."""


def require(value: object, kinds: type | tuple[type, ...], what: str, wanted: str) -> None:
    """The check of a public entry point's argument: a ``TypeError`` naming it (``what``,
    as ``"load_map(): path"``) and what it must be, when ``value`` is not of ``kinds``."""
    if not isinstance(value, kinds):
        shown = repr(value)
        shown = shown if len(shown) <= 40 else shown[:37] + "..."
        raise TypeError(f"{what} must be {wanted}, got {type(value).__name__} {shown}")
