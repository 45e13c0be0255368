"""Text from elsewhere made safe to print on a terminal: the one place that does it.

A map name, a sign, a room id, a config value, a file name or a model's answer can hold
characters a terminal obeys rather than shows: an escape sequence that recolours or
clears the screen (``\\x1b[31m``), a carriage return that overwrites the line, NUL, a
bidi override (U+202E) that reorders what follows. Rich adds its own: ``[/bogus]`` in a
string printed as markup raises ``MarkupError`` and ``[link=...]`` makes a link.

:func:`safe_text` writes every such character as a visible escape (``\\x1b``,
``\\u202e``); :func:`safe_markup` also escapes rich markup, for text put inside a string
that rich prints as markup; :func:`safe_json` escapes the same characters inside a JSON
document (as ``\\uXXXX``, so the parsed value is unchanged). The CLI and the terminal view
pass every piece of text they did not write themselves through one of these.
"""

from __future__ import annotations

import re

__all__ = ["UNSAFE", "safe_json", "safe_markup", "safe_text"]

#: Characters a terminal acts on or that reorder text: C0 and C1 controls (ESC, CR, NUL,
#: the 8-bit CSI U+009B), the bidi embeddings, overrides, isolates and marks, the line and
#: paragraph separators, and lone surrogates (which cannot even be encoded). Tab and
#: newline are in the set too; :func:`safe_text` keeps them where asked.
UNSAFE = re.compile("[\x00-\x1f\x7f-\x9f\u061c\u200e\u200f\u2028-\u202e\u2066-\u2069"
                    "\ud800-\udfff]")
_UNSAFE_IN_LINES = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u061c\u200e\u200f\u2028-\u202e"
                              "\u2066-\u2069\ud800-\udfff]")
# What json.dumps(ensure_ascii=False) leaves raw (it escapes C0 controls itself).
_UNSAFE_IN_JSON = re.compile("[\x7f-\x9f\u061c\u200e\u200f\u2028-\u202e\u2066-\u2069"
                             "\ud800-\udfff]")


_NAMED = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}


def _escape(match: re.Match[str]) -> str:
    char = match.group()
    code = ord(char)
    named = _NAMED.get(char)
    return named or (f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}")


def safe_text(text: object, *, lines: bool = False) -> str:
    """``str(text)`` with every unsafe character written as a visible escape.

    With ``lines=True`` newlines and tabs are kept (a model's multi-line reasoning, a
    prompt, a table); otherwise the result is one line.
    """
    s = text if isinstance(text, str) else str(text)
    pattern = _UNSAFE_IN_LINES if lines else UNSAFE
    return pattern.sub(_escape, s) if pattern.search(s) else s


def safe_markup(text: object, *, lines: bool = False) -> str:
    """:func:`safe_text`, then rich's markup escaped: for text inside a markup string."""
    from rich.markup import escape

    return escape(safe_text(text, lines=lines))


def safe_json(json_text: str) -> str:
    """A JSON document with the unsafe characters ``json.dumps`` leaves raw as ``\\uXXXX``.

    ``json.dumps(..., ensure_ascii=False)`` escapes C0 controls but writes C1 controls,
    bidi overrides and lone surrogates as they are; escaped, the document parses to the
    same value and prints safely.
    """
    if not _UNSAFE_IN_JSON.search(json_text):
        return json_text
    return _UNSAFE_IN_JSON.sub(lambda m: f"\\u{ord(m.group()):04x}", json_text)
