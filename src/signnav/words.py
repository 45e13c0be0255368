"""How signnav counts things in words for people: "1 question", "3 questions"."""

from __future__ import annotations

__all__ = ["count"]


def count(n: int, noun: str, plural: str | None = None) -> str:
    """``n`` and ``noun``, plural unless ``n`` is 1 (``plural``, else ``noun + "s"``)."""
    return f"{n} {noun if n == 1 else plural or noun + 's'}"
