"""Prompts for the model backends, rendered from the package's template files.

One template per method (``signnav/data/prompts/*.txt``, sections ``[system]`` and
``[user]``, ``$name`` placeholders):

* ``region``: the paper's method: goal, position, seen occupancy, seen labels; answers
  reasoning, pattern, region;
* ``action``: the LLM-only baseline: the same knowledge; answers the next action;
* ``navgpt``: the NavGPT baseline: a description of the current observation and a
  bounded history summary; answers reasoning then action;
* ``goal``: goal extraction.

The agent's knowledge is rendered compactly: the seen occupancy cropped to the explored
bounding box (and to at most ``max_side`` cells a side around the agent), one character
a cell, and the labels as JSON lines with their cells. Label and sign text is untrusted:
it goes in as JSON strings inside a ``<data>`` block, with ``<``, ``>`` and ``&``
escaped, so a sign cannot close the block or change the answer's format.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from string import Template

import numpy as np

from signnav.agent.levels import LevelSnapshot
from signnav.agent.memory import Snapshot
from signnav.reasoning.base import HistoryItem
from signnav.reasoning.describe import describe_observation, summarize_history
from signnav.world.cells import CellKind

__all__ = [
    "LEGEND",
    "Messages",
    "PromptTemplate",
    "action_messages",
    "data_json",
    "goal_messages",
    "level_messages",
    "load_prompt",
    "navgpt_messages",
    "region_messages",
    "render_knowledge",
]

Messages = list[dict[str, str]]
LEGEND = "# wall, D door, . free, ? unseen, @ robot"
DEFAULT_MAX_SIDE = 48
DEFAULT_MAX_LABELS = 60


@dataclass(frozen=True, slots=True)
class PromptTemplate:
    name: str
    system: str
    user: Template

    def messages(self, **values: object) -> Messages:
        return [{"role": "system", "content": self.system},
                {"role": "user", "content": self.user.substitute(values)}]


@cache
def load_prompt(name: str) -> PromptTemplate:
    """The template ``signnav/data/prompts/<name>.txt``."""
    text = resources.files("signnav").joinpath("data", "prompts", f"{name}.txt").read_text(
        encoding="utf-8")
    head, _, user = text.partition("[user]\n")
    system = head.removeprefix("[system]\n").strip()
    return PromptTemplate(name, system, Template(user.strip()))


def data_json(value: object) -> str:
    """JSON for a ``<data>`` block: ASCII only, with ``< > &`` escaped."""
    text = json.dumps(value, ensure_ascii=True, separators=(", ", ": "))
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def render_knowledge(
    snapshot: Snapshot, *, max_side: int = DEFAULT_MAX_SIDE, max_labels: int = DEFAULT_MAX_LABELS
) -> dict[str, object]:
    """Template values for the agent's knowledge: the cropped grid and the labels."""
    rows, cols = snapshot.shape
    pr, pc = snapshot.position
    explored = snapshot.explored
    if explored.any():
        rr = np.flatnonzero(explored.any(axis=1))
        cc = np.flatnonzero(explored.any(axis=0))
        r0, r1, c0, c1 = int(rr[0]), int(rr[-1]), int(cc[0]), int(cc[-1])
    else:
        r0 = r1 = pr
        c0 = c1 = pc
    r0, r1 = min(r0, pr), max(r1, pr)
    c0, c1 = min(c0, pc), max(c1, pc)
    h = max_side // 2
    r0, r1 = max(r0, pr - h), min(r1, pr + h)
    c0, c1 = max(c0, pc - h), min(c1, pc + h)
    kinds = snapshot.kinds[r0:r1 + 1, c0:c1 + 1]
    chars = np.full(kinds.shape, "?", dtype="<U1")
    chars[kinds == CellKind.FREE] = "."
    chars[kinds == CellKind.WALL] = "#"
    chars[kinds == CellKind.DOOR] = "D"
    chars[pr - r0, pc - c0] = "@"
    grid = "\n".join("".join(row) for row in chars)

    items = sorted(snapshot.labels.items(),
                   key=lambda kv: (kv[1].sign is None, abs(kv[0][0] - pr) + abs(kv[0][1] - pc)))
    lines = []
    for (r, c), lab in items[:max_labels]:
        item: dict[str, object] = {"cell": [r, c]}
        if lab.room:
            item["room"] = lab.room
        if lab.sign:
            item["sign"] = lab.sign
        lines.append(data_json(item))
    if len(items) > max_labels:
        lines.append(data_json({"note": f"{len(items) - max_labels} farther labels omitted"}))
    if not lines:
        lines.append(data_json({"note": "no room numbers or signs seen yet"}))
    return {"row": pr, "col": pc, "rows": rows, "cols": cols, "r0": r0, "r1": r1,
            "c0": c0, "c1": c1, "legend": LEGEND, "grid": grid, "labels": "\n".join(lines)}


def region_messages(snapshot: Snapshot, goal: str, **limits: int) -> Messages:
    return load_prompt("region").messages(goal=data_json(goal),
                                          **render_knowledge(snapshot, **limits))


def action_messages(snapshot: Snapshot, goal: str, **limits: int) -> Messages:
    return load_prompt("action").messages(goal=data_json(goal),
                                          **render_knowledge(snapshot, **limits))


def navgpt_messages(
    snapshot: Snapshot, goal: str, history: Sequence[HistoryItem], *, view: int
) -> Messages:
    return load_prompt("navgpt").messages(
        goal=data_json(goal),
        history=summarize_history(history),
        observation=describe_observation(snapshot, view).replace("<", "\\u003c")
        .replace(">", "\\u003e"))


def level_messages(snapshot: LevelSnapshot, goal: str, *,
                   max_labels: int = DEFAULT_MAX_LABELS) -> Messages:
    """The question "on which floor is ``goal``": the floors, the agent's, those searched,
    and what it read on each (room ids and signs, signs first, at most ``max_labels``)."""
    items: list[dict[str, object]] = []
    for level, labels in enumerate(snapshot.labels):
        floor = snapshot.floors[level]
        for lab in sorted(labels.values(), key=lambda lab: lab.sign is None):
            item: dict[str, object] = {"floor": floor}
            if lab.sign:
                item["sign"] = lab.sign
            elif lab.room:
                item["room"] = lab.room
            else:
                continue
            items.append(item)
    items.sort(key=lambda item: "sign" not in item)
    lines = [data_json(item) for item in items[:max_labels]]
    if len(items) > max_labels:
        lines.append(data_json({"note": f"{len(items) - max_labels} more labels omitted"}))
    if not lines:
        lines.append(data_json({"note": "no room numbers or signs read yet"}))
    searched = [str(f) for f, done in zip(snapshot.floors, snapshot.exhausted, strict=True)
                if done]
    return load_prompt("level").messages(
        goal=data_json(goal), floors=", ".join(str(f) for f in snapshot.floors),
        floor=snapshot.floor, searched=", ".join(searched) or "none", labels="\n".join(lines))


def goal_messages(command: str) -> Messages:
    return load_prompt("goal").messages(command=data_json(command))
