"""The real-plan suite: real SLAM maps annotated by ``signnav map annotate`` with fixed
options (the Willow Garage office and the AWS hospital; see ``data/real/plans/SOURCE.md``).

``signnav/data/real/suite.yaml`` lists them, ``recipes/`` records each annotation
(``signnav-annotate/1``, as the generalisation suite's imported plans are), and the built
maps and episodes are shipped beside them; ``python -m signnav.buildings.real`` rebuilds
them and a test checks a rebuild is identical. ``signnav bench --suite real`` runs it.
"""

from __future__ import annotations

import sys
from importlib import resources
from pathlib import Path

from signnav.buildings.generalisation import SuiteEntry, entries, rebuild

__all__ = ["real_dir", "real_entries", "rebuild_real"]


def real_dir() -> Path:
    return Path(str(resources.files("signnav") / "data" / "real"))


def real_entries() -> tuple[SuiteEntry, ...]:
    """The suite's plans, in the order of its ``suite.yaml``."""
    return entries(real_dir())


def rebuild_real(names: tuple[str, ...] = ()) -> list[Path]:
    """Rebuild the named plans (default: all) into the suite folder."""
    return rebuild(names, root=real_dir())


if __name__ == "__main__":
    for p in rebuild_real(tuple(sys.argv[1:])):
        print(p)
