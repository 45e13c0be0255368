"""How long importing a part of signnav takes, and what it loads, with ``python -X importtime``.

Run from the repository root::

    .venv/bin/python benchmarks/import_time.py                 # signnav, signnav.text, ...
    .venv/bin/python benchmarks/import_time.py --repeat 9 signnav.policies

Each module is imported in a fresh interpreter ``--repeat`` times. For each run,
``-X importtime`` gives every module's own (self) and cumulative time; the script reports
the median over runs of the cumulative time of the module asked for (everything it
loaded, the standard library included) and of signnav's own time (the self times of the
``signnav.*`` modules only), and which heavy third-party packages it loaded.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys

MODULES = ("signnav", "signnav.text", "signnav.world", "signnav.policies", "signnav.cli")
HEAVY = ("gymnasium", "scipy", "numpy", "pydantic", "yaml", "matplotlib", "typer")


def measure(module: str) -> tuple[float, float, list[str]]:
    """(cumulative s, signnav's own s, heavy packages loaded) of one fresh import."""
    out = subprocess.run([sys.executable, "-X", "importtime", "-c", f"import {module}"],
                         capture_output=True, text=True, check=True)
    own = total = 0.0
    loaded: set[str] = set()
    for line in out.stderr.splitlines():
        if not line.startswith("import time:") or "|" not in line:
            continue
        fields = line[len("import time:"):].split("|")
        if not fields[0].strip().isdigit():
            continue  # the header line
        self_us, cum_us, name = int(fields[0]), int(fields[1]), fields[2].strip()
        if name.startswith("signnav"):
            own += self_us / 1e6
        if name == module:
            total = cum_us / 1e6
        if name.split(".")[0] in HEAVY:
            loaded.add(name.split(".")[0])
    return total, own, sorted(loaded)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("modules", nargs="*", default=list(MODULES))
    parser.add_argument("--repeat", type=int, default=7, help="fresh imports a module")
    args = parser.parse_args(argv)
    print(f"| module | import s (median of {args.repeat}) | signnav's own s | heavy loaded |")
    print("|---|---:|---:|---|")
    for module in args.modules:
        runs = [measure(module) for _ in range(args.repeat)]
        total = statistics.median(r[0] for r in runs)
        own = statistics.median(r[1] for r in runs)
        print(f"| {module} | {total:.3f} | {own:.3f} | {', '.join(runs[-1][2]) or '-'} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
