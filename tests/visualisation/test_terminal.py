"""``--watch``: the seen grid as terminal text, redrawn with rich on a terminal."""

from __future__ import annotations

import io

from rich.console import Console

from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.evaluation.runner import run_episode
from signnav.policies.base import Policy
from signnav.reasoning.base import Reasoner
from signnav.visualisation.terminal import TerminalView, seen_text
from signnav.world.cells import Action


def test_seen_text_draws_what_the_agent_knows() -> None:
    texts: list[str] = []

    def observe(moves: int, policy: Policy, action: Action | None) -> None:
        memory = policy.memory  # type: ignore[attr-defined]
        texts.append(seen_text(memory, rows=40, cols=200).plain)
        assert texts[-1].count("@") == 1

    grid_map = load_env("small-plaza")
    run_episode(grid_map, load_env_episodes("small-plaza")[3], method="frontier",
                observer=observe)
    first, last = texts[0], texts[-1]
    assert "." in first and "#" not in first
    assert "#" in last and "S" in last and "r" in last
    # Two characters a cell on a wide terminal: every line is twice the map's width.
    assert {len(line) for line in first.splitlines()} == {2 * grid_map.shape[1]}
    assert sum(ch != " " for ch in last) > sum(ch != " " for ch in first)


def test_seen_text_crops_around_the_agent() -> None:
    texts: list[str] = []

    def observe(moves: int, policy: Policy, action: Action | None) -> None:
        texts.append(seen_text(policy.memory, rows=10, cols=30).plain)  # type: ignore[attr-defined]

    run_episode(load_env("large-offices"), load_env_episodes("large-offices")[0],
                method="frontier", observer=observe)
    for text in texts:
        lines = text.splitlines()
        assert len(lines) == 10 and {len(ln) for ln in lines} == {30} and text.count("@") == 1


def test_terminal_view_redraws_on_a_terminal() -> None:
    buf = io.StringIO()
    console = Console(file=buf, force_terminal=True, width=100, height=30)
    with TerminalView(console, title="ours on small-plaza", delay=0) as view:
        assert view.interactive
        run_episode(load_env("small-plaza"), load_env_episodes("small-plaza")[3],
                    method="ours", observer=view)
    out = buf.getvalue()
    assert "ours on small-plaza" in out and "questions" in out and "region=" in out
    assert "\x1b[" in out  # drawn with terminal control codes


def test_terminal_view_prints_questions_plainly_elsewhere() -> None:
    buf = io.StringIO()
    console = Console(file=buf, force_terminal=False, width=100)
    with TerminalView(console, delay=0) as view:
        record = run_episode(load_env("small-plaza"), load_env_episodes("small-plaza")[3],
                             method="ours", observer=view)
    lines = buf.getvalue().splitlines()
    assert len(lines) == record.llm_calls and all(": asked: region=" in ln for ln in lines)


def test_a_failed_answer_and_its_fallback_are_marked(flaky: type[Reasoner]) -> None:
    """--watch says when an answer failed, why, and that frontier exploration took the
    step; a capture (the animation, the figure) keeps the same note."""
    from signnav.visualisation.capture import capture_episode

    buf = io.StringIO()
    with TerminalView(Console(file=buf, force_terminal=False, width=200), delay=0) as view:
        record = run_episode(load_env("small-plaza"), load_env_episodes("small-plaza")[3],
                             method="ours:query=every-step", reasoner=flaky(), observer=view)
    lines = buf.getvalue().splitlines()
    failed = [ln for ln in lines if "NO VALID ANSWER" in ln]
    assert len(failed) == record.llm_failures > 0 and len(lines) == record.llm_calls
    assert all(f"({flaky.REASON}); frontier exploration this step" in ln  # type: ignore[attr-defined]
               for ln in failed)
    _, capture = capture_episode(load_env("small-plaza"), load_env_episodes("small-plaza")[3],
                                 method="ours:query=every-step", reasoner=flaky())
    frames = capture.frames(record.path, capture.available())
    marked = [f for f in frames if f.failure]
    assert marked and all(f.fallback and "NO VALID ANSWER" in f.note for f in marked)
    assert all("moved" in f.note for f in frames if f.asked and not f.failure
               and f.moved is not None)
