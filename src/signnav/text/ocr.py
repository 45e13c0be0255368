"""Text read the way OCR reads it: a measuring device for how much a method leans on
perfect text (``--text-noise ocr:rate=Q[:seed=S]``).

Each label the agent reads comes through corrupted: every character, with probability
``Q``, is confused with one OCR mistakes it for (0/O, 1/I/l, 5/S, 8/B, 2/Z, 6/G, ./,),
dropped (a lost space runs two words together) or doubled; an arrow or pictogram is lost
with probability ``Q``; and with probability ``Q / 2`` the line is cut short (a third to
all of it kept). Every reading is drawn anew (the environment draws them from ``S`` and
the episode's seed: the same seed gives the same run), as a camera reads a plate afresh
from each place, and carries the confidence an OCR engine of that error rate would give
it: ``1 - Q``, the mean reliability of its characters, whatever its length (what an
engine reports for a line; the environment sets it). ``Q = 0`` reads every label as it
is.
"""

from __future__ import annotations

import math
import unicodedata
from dataclasses import dataclass

import numpy as np

from signnav.errors import ConfigError

__all__ = ["CONFUSIONS", "OcrNoise", "corrupt", "parse_text_noise"]

#: What OCR mistakes a character for.
CONFUSIONS: dict[str, str] = {
    "0": "O", "O": "0", "o": "0", "1": "Il", "I": "1l", "l": "1I", "5": "S", "S": "5",
    "8": "B", "B": "8", "2": "Z", "Z": "2", "6": "G", "G": "6", ".": ",", ",": ".",
    "e": "c", "c": "e", "rn": "m",
}
_ASCII_ARROWS = frozenset("<>^")


@dataclass(frozen=True, slots=True)
class OcrNoise:
    """OCR-like corruption of every label read: ``rate`` Q in [0, 1], ``seed`` S."""

    rate: float
    seed: int = 0

    def __str__(self) -> str:
        return f"ocr:rate={self.rate:g}:seed={self.seed}"

    def rng(self, episode_seed: int | None) -> np.random.Generator:
        """The draws of one episode."""
        return np.random.default_rng([self.seed, episode_seed or 0, 0x0C2])


def parse_text_noise(spec: str | OcrNoise | None) -> OcrNoise | None:
    """``none`` (or ``None``) for text as it is, else ``ocr:rate=Q[:seed=S]``; anything
    else is a :class:`ConfigError` that says what is allowed."""
    if spec is None or isinstance(spec, OcrNoise):
        return spec
    text = str(spec).strip()
    if text == "none":
        return None
    usage = "give --text-noise none or ocr:rate=Q[:seed=S] (Q in [0, 1], S >= 0)"
    name, *parts = text.split(":")
    if name != "ocr" or not parts:
        raise ConfigError(f"text noise {text[:60]!r} is not understood; {usage}")
    values: dict[str, str] = {}
    for part in parts:
        key, sep, value = part.partition("=")
        if not sep or key not in ("rate", "seed") or key in values:
            raise ConfigError(f"text noise option {part[:40]!r} is not understood; {usage}")
        values[key] = value
    if "rate" not in values:
        raise ConfigError(f"text noise {text[:60]!r} has no rate; {usage}")
    try:
        rate = float(values["rate"])
    except ValueError:
        raise ConfigError(f"text noise rate must be a number, got {values['rate'][:20]!r}; "
                          f"{usage}") from None
    if not math.isfinite(rate) or not 0.0 <= rate <= 1.0:
        raise ConfigError(f"text noise rate must be in [0, 1], got {values['rate'][:20]}; "
                          f"{usage}")
    seed_text = values.get("seed", "0")
    if not seed_text.isdigit() or len(seed_text) > 18:
        raise ConfigError(f"text noise seed must be a whole number >= 0, got "
                          f"{seed_text[:20]!r}; {usage}")
    return OcrNoise(rate=rate, seed=int(seed_text))


def _pictogram(ch: str) -> bool:
    return ch in _ASCII_ARROWS or (ord(ch) > 127 and unicodedata.category(ch) in ("So", "Sm"))


def corrupt(text: str, rate: float, rng: np.random.Generator) -> str:
    """``text`` as OCR with error rate ``rate`` might read it (see the module doc)."""
    if rate <= 0.0 or not text:
        return text
    out: list[str] = []
    i = 0
    while i < len(text):
        ch = text[i]
        pair = text[i:i + 2]
        if rng.random() >= rate:
            out.append(ch)
            i += 1
            continue
        if _pictogram(ch):
            i += 1  # a lost arrow or pictogram
            continue
        if pair in CONFUSIONS:
            out.append(CONFUSIONS[pair])
            i += 2
            continue
        op = rng.random()
        if ch in CONFUSIONS and op < 0.5:
            options = CONFUSIONS[ch]
            out.append(options[int(rng.integers(len(options)))])
        elif ch.isspace() or op < 0.8:
            pass  # dropped (a lost space runs two words together)
        else:
            out.append(ch + ch)
        i += 1
    result = "".join(out)
    if result and rng.random() < rate / 2:
        keep = int(rng.integers(max(1, len(result) // 3), len(result) + 1))
        result = result[:keep]
    return result
