"""Whether two benchmark folders hold the same records, timing fields aside.

Run from the repository root, after benching the same suite before and after a change::

    .venv/bin/python benchmarks/compare_records.py /tmp/before/paper runs/paper
    .venv/bin/python benchmarks/compare_records.py A B --ignore fallback_steps

Records are matched by (env, method, episode). Every field must be equal except the
wall-clock ones, ``ms_per_step``, a backend's ``extra.usage.latency_s`` and the camera
reader's ``extra.perception`` times (its ``*_s`` fields and ``ms_per_step``; its counts
stay), and any ``--ignore`` field (a dotted path reaches inside: ``--ignore
extra.perception`` leaves out the reader's counts, to compare what a change to how often
it reads does to the episodes themselves). Prints one line per folder pair (same /
differ / only in one) and the first differing fields; exits 1 when anything differs, so
a script can stop on it.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

TIMING = ("ms_per_step",)


def load(folder: Path, ignore: tuple[str, ...]) -> dict[tuple[str, str, int], dict[str, Any]]:
    """The records of ``folder/results.jsonl`` by (env, method, episode), timings dropped;
    a later record of an episode replaces an earlier one, as the benchmark reads them."""
    records: dict[tuple[str, str, int], dict[str, Any]] = {}
    with (folder / "results.jsonl").open(encoding="utf-8") as lines:
        for line in lines:
            if not line.strip():
                continue
            record = json.loads(line)
            for key in (*TIMING, *ignore):
                _drop(record, key)
            extra = record.get("extra", {})
            usage = extra.get("usage")
            if isinstance(usage, dict):
                usage.pop("latency_s", None)
            perception = extra.get("perception")
            if isinstance(perception, dict):
                for key in [k for k in perception if k.endswith("_s") or k in TIMING]:
                    del perception[key]
            records[(record["env"], record["method"], record["episode"])] = record
    return records


def _drop(record: dict[str, Any], path: str) -> None:
    """``record`` without the field at the dotted ``path`` (nothing if it has none)."""
    *parents, last = path.split(".")
    for part in parents:
        inner = record.get(part)
        if not isinstance(inner, dict):
            return
        record = inner
    record.pop(last, None)


def differences(a: dict[str, Any], b: dict[str, Any]) -> list[str]:
    """The fields of two records that differ (``path`` shown by its length)."""
    out = []
    for key in sorted(set(a) | set(b)):
        if a.get(key) != b.get(key):
            va, vb = a.get(key), b.get(key)
            if key == "path":
                va, vb = f"{len(va or [])} cells", f"{len(vb or [])} cells"
            out.append(f"{key}: {va!r} != {vb!r}")
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--ignore", action="append", default=[],
                        help="a further field to leave out, dotted for one inside another "
                             "(extra.perception); repeatable")
    parser.add_argument("--show", type=int, default=10, help="differing records shown")
    args = parser.parse_args(argv)
    ignore = tuple(args.ignore)
    before, after = load(args.before, ignore), load(args.after, ignore)
    same = [k for k in before if k in after and before[k] == after[k]]
    differ = [k for k in before if k in after and before[k] != after[k]]
    only = sorted(set(before) ^ set(after))
    print(f"{args.before} vs {args.after}: {len(same)} same, {len(differ)} differ, "
          f"{len(only)} in one folder only")
    for key in sorted(differ)[: args.show]:
        print(f"  {key}: " + "; ".join(differences(before[key], after[key])))
    for key in only[: args.show]:
        print(f"  {key}: only in {args.before if key in before else args.after}")
    return 1 if differ or only else 0


if __name__ == "__main__":
    sys.exit(main())
