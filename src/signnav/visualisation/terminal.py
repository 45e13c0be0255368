"""``signnav run --watch``: the agent's knowledge redrawn in the terminal as it moves.

A :class:`TerminalView` is an observer for :func:`~signnav.evaluation.runner.run_episode`.
On a terminal it redraws (rich ``Live``) a window of the seen grid around the agent:
walls ``#``, free ``.``, doors ``+``, signs ``S``, room ids ``r``, unknown cells blank or,
for a method with a belief grid, shaded by that belief; the agent ``@``, its subgoal
``X``, its path in orange. When the output is not a terminal it prints one plain line per
question instead. A question that got no valid answer says so, with the reason, and a
step frontier exploration decided instead of the reasoner is marked as a fallback.
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from signnav.agent.memory import AgentMemory
from signnav.policies.base import Believes, Policy
from signnav.safe_text import safe_text
from signnav.visualisation.capture import step_note
from signnav.vocabulary import Seen
from signnav.words import count
from signnav.world.cells import Cell, CellKind
from signnav.world.levels import Move

if TYPE_CHECKING:
    from rich.console import Console
    from rich.live import Live
    from rich.text import Text

__all__ = ["TerminalView", "seen_text"]

_CHARS = {int(Seen.UNKNOWN): " ", int(CellKind.FREE): ".", int(CellKind.WALL): "#",
          int(CellKind.DOOR): "+"}
_STYLES = {int(Seen.UNKNOWN): "", int(CellKind.FREE): "grey50", int(CellKind.WALL): "bold white",
           int(CellKind.DOOR): "yellow"}


def seen_text(memory: AgentMemory, *, belief: NDArray[np.floating] | None = None,
              subgoal: Cell | None = None, path: set[Cell] | None = None,
              rows: int = 40, cols: int = 100) -> Text:
    """The seen grid as rich text, cropped to ``rows`` x ``cols`` around the agent."""
    from rich.text import Text

    height, width = memory.shape
    wide = 2 * width <= cols  # two characters a cell look square on most terminals
    cols = cols // 2 if wide else cols
    ar, ac = memory.position
    r0 = int(np.clip(ar - rows // 2, 0, max(0, height - rows)))
    c0 = int(np.clip(ac - cols // 2, 0, max(0, width - cols)))
    r1, c1 = min(height, r0 + rows), min(width, c0 + cols)
    kinds = memory.kinds[r0:r1, c0:c1].astype(np.int64)
    kinds[(memory.occupancy[r0:r1, c0:c1] == Seen.OCCUPIED) & (kinds == Seen.UNKNOWN)] = \
        int(CellKind.WALL)
    shade = None
    if belief is not None and float(belief.max()) > 0:
        shade = np.clip(belief[r0:r1, c0:c1] / float(belief.max()) * 4, 0, 4).astype(int)
    labels = {c: lab for c, lab in memory.labels.items() if r0 <= c[0] < r1 and c0 <= c[1] < c1}
    text = Text(no_wrap=True, overflow="crop")
    shades = ("", "on grey11", "on grey23", "on dark_blue", "on blue")
    for i in range(r1 - r0):
        for j in range(c1 - c0):
            cell = (r0 + i, c0 + j)
            k = int(kinds[i, j])
            ch, style = _CHARS.get(k, "?"), _STYLES.get(k, "")
            if cell in labels:
                ch, style = ("S", "bold blue") if labels[cell].sign else ("r", "red")
            if path and cell in path and k == int(CellKind.FREE):
                ch, style = "·", "dark_orange"
            if cell == subgoal:
                ch, style = "X", "bold magenta"
            if cell == memory.position:
                ch, style = "@", "bold green"
            if k == Seen.UNKNOWN and shade is not None and ch == " ":
                style = shades[int(shade[i, j])]
            text.append(ch + (ch if wide and ch not in "@X" else " " if wide else ""),
                        style=style)
        text.append("\n")
    return text


class TerminalView:
    """Redraws the agent's knowledge each step (see the module docstring)."""

    def __init__(self, console: Console, *, title: str = "", delay: float = 0.05) -> None:
        self.console = console
        self.title = title
        self.delay = delay
        self.live: Live | None = None
        self._path: set[Cell] = set()
        self._calls = 0
        self._failures = 0
        self._fallbacks = 0

    @property
    def interactive(self) -> bool:
        return bool(self.console.is_terminal)

    def __enter__(self) -> TerminalView:
        if self.interactive:
            from rich.live import Live

            self.live = Live(console=self.console, auto_refresh=False, transient=False)
            self.live.start()
        return self

    def __exit__(self, *exc: object) -> None:
        if self.live is not None:
            self.live.stop()
            self.live = None

    def __call__(self, moves: int, policy: Policy, action: Move | None) -> None:
        memory = getattr(policy, "memory", None)
        view = policy.belief_view() if isinstance(policy, Believes) else None
        stats = policy.stats
        asked, self._calls = stats.llm_calls > self._calls, stats.llm_calls
        failed, self._failures = stats.llm_failures > self._failures, stats.llm_failures
        fallback, self._fallbacks = stats.fallback_steps > self._fallbacks, stats.fallback_steps
        calls = stats.llm_calls
        note = step_note(asked=asked, answer=view.answer if view is not None else "",
                         failure=stats.last_failure if failed else "", fallback=fallback)
        if self.live is None:
            if asked or failed:  # the answer is a model's text: made safe to print
                self.console.print(f"step {moves + 1}: {safe_text(note)}", markup=False,
                                   highlight=False, soft_wrap=True)
            return
        if not isinstance(memory, AgentMemory):
            return
        from rich.panel import Panel
        from rich.text import Text

        self._path.add(memory.position)
        size = self.console.size
        body = seen_text(memory, belief=None if view is None else view.grid,
                         subgoal=None if view is None else view.subgoal, path=self._path,
                         rows=max(5, size.height - 6), cols=max(10, size.width - 4))
        caption = f"step {moves + 1}, {count(calls, 'question')}" + (f" | {note}" if note
                                                                      else "")
        # Text, not markup: an answer's "[...]" is shown as written.
        self.live.update(Panel(body, title=Text(safe_text(self.title)),
                               subtitle=Text(safe_text(caption))),
                         refresh=True)
        if self.delay > 0:
            time.sleep(self.delay)
