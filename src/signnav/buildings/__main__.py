"""``python -m signnav.buildings [NAME ...]``: rebuild the shipped environment files."""

from __future__ import annotations

import sys

from signnav.buildings.build import rebuild_all
from signnav.buildings.catalog import ENV_NAMES


def main(argv: list[str]) -> int:
    names = tuple(argv) or ENV_NAMES
    for path in rebuild_all(names=names):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
