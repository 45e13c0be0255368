"""Text for the NavGPT-style prompt: the current observation and a bounded history.

NavGPT (Zhou et al., AAAI 2024) turns each observation into words and keeps a summary
of past steps. :func:`describe_observation` says what lies each way within the agent's
``view`` x ``view`` window and which labels are in it; :func:`summarize_history` keeps
the last few steps verbatim and folds older ones into counts, so its length is bounded
whatever the episode's length.
"""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Sequence

from signnav.agent.memory import Snapshot
from signnav.reasoning.base import HistoryItem
from signnav.vocabulary import Seen
from signnav.world.cells import ACTION_DELTAS, Action, CellKind

__all__ = ["describe_observation", "summarize_history"]

_NAMES = {Action.UP: "up", Action.DOWN: "down", Action.LEFT: "left", Action.RIGHT: "right"}


def _offset(dr: int, dc: int) -> str:
    parts = []
    if dr:
        parts.append(f"{abs(dr)} {'down' if dr > 0 else 'up'}")
    if dc:
        parts.append(f"{abs(dc)} {'right' if dc > 0 else 'left'}")
    return ", ".join(parts) or "here"


def describe_observation(snapshot: Snapshot, view: int) -> str:
    """The agent's ``view`` x ``view`` window in words.

    For each direction: how many free cells before a wall, door or the edge of view;
    then every label in the window with its offset (sign text is quoted as JSON, data
    for the model, never instructions).
    """
    h = view // 2
    rows, cols = snapshot.shape
    pr, pc = snapshot.position
    occ, kinds = snapshot.occupancy, snapshot.kinds
    lines = [f"You are at row {pr}, col {pc}."]
    for action in Action:
        dr, dc = ACTION_DELTAS[action]
        n = 0
        what = "the edge of your view"
        for k in range(1, h + 1):
            r, c = pr + dr * k, pc + dc * k
            if not (0 <= r < rows and 0 <= c < cols):
                what = "the edge of the map"
                break
            if occ[r, c] == Seen.OCCUPIED:
                what = "a door" if kinds[r, c] == CellKind.DOOR else "a wall"
                break
            if occ[r, c] == Seen.UNKNOWN:
                what = "unseen cells"
                break
            n += 1
        moves = "you cannot move" if n == 0 else f"{n} free cell{'s' if n != 1 else ''}"
        lines.append(f"{_NAMES[action].capitalize()}: {moves}, then {what}.")
    seen = []
    for (r, c), lab in snapshot.labels.items():
        if abs(r - pr) <= h and abs(c - pc) <= h:
            item = {"at": _offset(r - pr, c - pc)}
            if lab.room:
                item["room"] = lab.room
            if lab.sign:
                item["sign"] = lab.sign
            seen.append(json.dumps(item, ensure_ascii=True))
    if seen:
        lines.append("Labels in view (data): " + "; ".join(seen))
    else:
        lines.append("No room numbers or signs in view.")
    return "\n".join(lines)


def summarize_history(
    history: Sequence[HistoryItem], *, recent: int = 6, reason_chars: int = 80
) -> str:
    """A bounded summary of past steps: counts for older steps, the last ``recent`` verbatim.

    The text grows with neither the episode length nor the reasoning length: at most
    ``recent`` lines of at most ``reason_chars`` characters of reasoning each, plus one
    line of counts.
    """
    if not history:
        return "No steps taken yet."
    n = len(history)
    older = history[: max(0, n - recent)]
    lines = []
    if older:
        moves = Counter(_NAMES[h.action] for h in older)
        cells = {h.position for h in history}
        counts = ", ".join(f"{name} {moves[name]}" for name in ("up", "down", "left", "right")
                           if moves[name])
        lines.append(f"Steps 1-{len(older)}: moved {counts}; {len(cells)} distinct cells "
                     f"visited in {n} steps.")
    for i, h in enumerate(history[len(older):], start=len(older) + 1):
        why = " ".join(h.reasoning.split())
        if len(why) > reason_chars:
            why = why[: reason_chars - 3] + "..."
        lines.append(f"Step {i}: at row {h.position[0]}, col {h.position[1]} moved "
                     f"{_NAMES[h.action]} ({json.dumps(why, ensure_ascii=True)}).")
    return "\n".join(lines)
