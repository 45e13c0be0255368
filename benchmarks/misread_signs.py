"""How often one reading of a sign through OCR-like noise tells the rules reader the goal's
way: every sign of a suite, every room of its map that the sign, read clean, sends a way,
``--draws`` noisy readings each (``signnav.text.ocr.corrupt`` at ``--rate``), each read as
the rules reader reads a reading with doubt (its repairs, weighed; ``signnav.text.signs``).

    .venv/bin/python benchmarks/misread_signs.py --suite generalisation --split tune

A reading is *right* when all its weight is on the clean reading's ways, *wrong* when
none is, *partial* between, *none* when it gives the goal no way. On a checkout without
``repairs`` (before the text-noise stop of issue 21) readings are read as they are.
"""

from __future__ import annotations

import argparse
import collections

import numpy as np

from signnav.evaluation.suite import load_spec, suite_envs
from signnav.text.ocr import corrupt
from signnav.text.rooms import parse_room
from signnav.text.signs import clause_for

try:
    from signnav.text.signs import repairs
except ImportError:  # an older checkout: a reading is read as it is
    def repairs(text: str) -> tuple[tuple[str, float], ...]:
        return ((text, 1.0),)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", default="paper")
    parser.add_argument("--split", default=None)
    parser.add_argument("--rate", type=float, default=0.1)
    parser.add_argument("--draws", type=int, default=2, help="noisy readings a sign and goal")
    parser.add_argument("--seed", type=int, default=11)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    counts: collections.Counter[str] = collections.Counter()
    for spec in suite_envs(args.suite, args.split):
        grid_map, _ = load_spec(spec)
        labels = getattr(grid_map, "labels", {})
        rooms = sorted({lab.room for lab in labels.values() if lab.room})
        for label in labels.values():
            if not label.sign:
                continue
            for room in rooms:
                goal = parse_room(room)
                truth = clause_for(label.sign, goal, label.facing)
                if truth is None:
                    continue
                want = {(w.heading, w.then): w.weight for w in truth.ways}
                for _ in range(args.draws):
                    votes: collections.Counter[tuple[str, str | None]] = collections.Counter()
                    for text, p in repairs(corrupt(label.sign, args.rate, rng)):
                        clause = clause_for(text, goal, label.facing)
                        for w in clause.ways if clause is not None else ():
                            votes[(w.heading, w.then)] += p * w.weight
                    if not votes:
                        counts["none"] += 1
                        continue
                    right = sum(min(v, want.get(k, 0.0)) for k, v in votes.items()) / \
                        sum(votes.values())
                    counts["right" if right > 0.99 else "wrong" if right < 0.01
                           else "partial"] += 1
    n = sum(counts.values())
    print(f"{args.suite}{' ' + args.split if args.split else ''}, Q = {args.rate:g}, "
          f"{n} readings: " + ", ".join(f"{k} {counts[k] / n:.3f}"
                                        for k in ("right", "partial", "wrong", "none")))


if __name__ == "__main__":
    main()
