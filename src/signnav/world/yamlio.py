"""YAML reading with line numbers, so file errors can say where they are."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from signnav.errors import SignnavError

__all__ = ["MAX_IMAGE_PIXELS", "YamlDoc", "describe_validation_error", "open_image",
           "read_text", "safe_load"]

_Model = TypeVar("_Model", bound=BaseModel)

#: The largest map image read (pixels; 6000 x 6000): each pixel becomes at least a cell.
MAX_IMAGE_PIXELS = 36_000_000


def read_text(path: str | Path, what: str, error: type[SignnavError]) -> str:
    """The UTF-8 text of ``path``; a one-line ``error`` when it cannot be read or is not
    UTF-8 (naming the first bad byte), or is a folder."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise error(f"{p}: cannot read {what} ({exc.strerror or exc})") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise error(f"{p}:{line}: {what} is not UTF-8 text (byte {data[exc.start]:#04x} at "
                    f"offset {exc.start}); save it as UTF-8") from None


_LOADER: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def open_image(path: str | Path, what: str = "map image") -> Any:
    """``PIL.Image.open(path)`` for a map image: one-line :class:`MapFormatError` for a
    file that is missing, no image, broken, or larger than :data:`MAX_IMAGE_PIXELS`."""
    from PIL import Image

    from signnav.errors import MapFormatError

    try:
        img = Image.open(path)
    except Image.DecompressionBombError:
        raise MapFormatError(f"{path}: {what} has far too many pixels (a decompression "
                             f"bomb?); signnav reads at most {MAX_IMAGE_PIXELS}") from None
    except (OSError, ValueError, SyntaxError, EOFError) as exc:
        raise MapFormatError(f"{path}: cannot read {what} ({exc})") from None
    w, h = img.size
    if w * h > MAX_IMAGE_PIXELS:
        img.close()
        raise MapFormatError(f"{path}: {what} is {w} x {h} pixels; signnav reads at most "
                             f"{MAX_IMAGE_PIXELS} (scale it down first)")
    if w * h == 0:
        img.close()
        raise MapFormatError(f"{path}: {what} is empty ({w} x {h} pixels)")
    return _Checked(img, path, what)


class _Checked:
    """A context manager over an opened image whose decoding errors are one line."""

    def __init__(self, img: Any, path: str | Path, what: str) -> None:
        self.img, self.path, self.what = img, path, what

    def __enter__(self) -> Any:
        return self.img

    def __exit__(self, kind: Any, exc: Any, tb: Any) -> None:
        from signnav.errors import MapFormatError

        self.img.close()
        if exc is not None and isinstance(exc, OSError | ValueError | SyntaxError | EOFError) \
                and not isinstance(exc, SignnavError):
            raise MapFormatError(f"{self.path}: cannot read {self.what} ({exc})") from None


class _TooDeep(yaml.YAMLError):
    problem = "the YAML is nested too deeply"
    problem_mark = None


class _Unreadable(yaml.YAMLError):
    problem_mark = None

    @property
    def problem(self) -> str:
        return str(self.args[0]) if self.args else "a value cannot be read"


def safe_load(text: str) -> Any:
    """``yaml.safe_load``, with YAML Python cannot hold (nested too deeply, a number of
    thousands of digits) a ``yaml.YAMLError``."""
    try:
        return yaml.safe_load(text)
    except RecursionError:
        raise _TooDeep("the YAML is nested too deeply") from None
    except (ValueError, OverflowError) as exc:
        raise _Unreadable(f"a value cannot be read ({exc})"[:200]) from None


class YamlDoc:
    """A parsed YAML document together with its node tree (for line numbers)."""

    def __init__(self, text: str, source: str) -> None:
        self.source = source
        try:
            # Parse once (with libyaml where installed: a map may be megabytes), then
            # build the data from the same node tree.
            self.node = yaml.compose(text, Loader=_LOADER)
            self.data: Any = yaml.constructor.SafeConstructor().construct_document(self.node) \
                if self.node is not None else None
        except RecursionError:
            raise _TooDeep("the YAML is nested too deeply") from None
        except (ValueError, OverflowError) as exc:  # e.g. an integer of 5000 digits
            raise _Unreadable(f"a value cannot be read ({exc})"[:200]) from None

    def is_block_scalar(self, loc: Sequence[int | str]) -> bool:
        """Whether the value at ``loc`` is a literal or folded block scalar."""
        node = self.node
        for part in loc:
            if not isinstance(node, yaml.MappingNode):
                return False
            node = next((v for k, v in node.value if k.value == str(part)), None)
        return isinstance(node, yaml.ScalarNode) and node.style in ("|", ">")

    def validate(self, model: type[_Model], error: type[SignnavError]) -> _Model:
        """The document as ``model``, or ``error`` saying ``SOURCE:LINE: what is wrong``
        (the line of the first offending key)."""
        try:
            return model.model_validate(self.data)
        except ValidationError as exc:
            loc, msg = describe_validation_error(exc)
            raise error(f"{self.source}:{self.line_of(loc)}: {msg}") from None

    def line_of(self, loc: Sequence[int | str]) -> int:
        """1-based line of the node at ``loc`` (keys and indices), or of its nearest parent."""
        node = self.node
        if node is None:
            return 1
        for part in loc:
            child = None
            if isinstance(node, yaml.MappingNode):
                for key, value in node.value:
                    if key.value == str(part):
                        child = value if part != loc[-1] else key
                        break
            elif isinstance(node, yaml.SequenceNode) and isinstance(part, int) \
                    and 0 <= part < len(node.value):
                child = node.value[part]
            if child is None:
                break
            node = child
        return int(node.start_mark.line) + 1


def _key(part: int | str) -> str:
    """A location part as text on one line (a key holding a line break is quoted)."""
    text = str(part)
    return text if text.isprintable() else repr(text)


def describe_validation_error(exc: ValidationError) -> tuple[tuple[int | str, ...], str]:
    """The location and a readable message of the first error in ``exc``."""
    err = exc.errors()[0]
    loc = tuple(p for p in err["loc"] if isinstance(p, int | str))
    what = ".".join(_key(p) for p in loc) or "document"
    kind = err["type"]
    if kind == "extra_forbidden":
        return loc, f"unknown key {loc[-1]!r}; remove it or fix its spelling"
    if kind == "missing":
        return loc, f"missing required key {what!r}"
    if kind in {"string_type"}:
        shown = " ".join(str(err.get("input")).split())[:60]
        return loc, f"{what} must be a string; quote it, e.g. \"{shown}\""
    return loc, f"{what}: {' '.join(str(err['msg']).split())}"
