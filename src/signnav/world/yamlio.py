"""YAML reading with line numbers, so file errors can say where they are.

Every YAML document signnav reads comes from elsewhere, so it is composed with libyaml
(no Python objects are built from tags), then checked before any value is built from
it: an alias (``*name``, which a few bytes can make expand to gigabytes) is refused, as
is a key given twice in one mapping (YAML would silently keep the last) and nesting
deeper than :data:`MAX_YAML_DEPTH`. Files themselves are read by
:mod:`signnav.world.files` (regular files of bounded size only).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Annotated, Any, TypeVar

import yaml
from pydantic import BaseModel, Field, StrictInt, ValidationError

from signnav.errors import SignnavError
from signnav.world.files import MAX_CELLS, MAX_IMAGE_BYTES, check_cells, read_bytes, read_text

__all__ = ["MAX_IMAGE_PIXELS", "MAX_YAML_DEPTH", "CellPair", "YamlDoc", "YamlRefused",
           "describe_validation_error", "open_image", "read_text", "safe_load", "validate_yaml",
           "yaml_problem"]

#: A cell in a file: ``[row, col]``, two whole numbers.
CellPair = Annotated[list[StrictInt], Field(min_length=2, max_length=2)]

_Model = TypeVar("_Model", bound=BaseModel)

#: The largest map image read (pixels, checked in its header before decoding): each
#: pixel becomes at least a cell, so it is the grid cap, :data:`~signnav.world.files.MAX_CELLS`.
MAX_IMAGE_PIXELS = MAX_CELLS
#: How deeply a YAML document may nest (signnav's own formats nest at most 5 deep; a
#: map's free-form ``meta`` may nest more).
MAX_YAML_DEPTH = 128


_LOADER: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def open_image(path: str | Path, what: str = "map image") -> Any:
    """``PIL.Image.open`` of a map image, header only: a one-line :class:`MapFormatError`
    for a file that is missing, not a regular file, larger than
    :data:`~signnav.world.files.MAX_IMAGE_BYTES`, no image, broken, or whose header
    declares more than :data:`MAX_IMAGE_PIXELS` pixels (checked before any pixel is
    decoded)."""
    import io

    from PIL import Image, UnidentifiedImageError

    from signnav.errors import MapFormatError

    data = read_bytes(path, what, MapFormatError, max_bytes=MAX_IMAGE_BYTES)
    try:
        img = Image.open(io.BytesIO(data))
    except Image.DecompressionBombError:
        raise MapFormatError(f"{path}: {what} has far too many pixels (a decompression "
                             f"bomb?); signnav reads at most {MAX_IMAGE_PIXELS}") from None
    except UnidentifiedImageError:
        found = "an empty file" if not data else f"{len(data)} bytes in no image format"
        raise MapFormatError(f"{path}: cannot read {what}: found {found} Pillow reads "
                             "(PNG, PGM, JPEG, ...)" if data else
                             f"{path}: cannot read {what}: found {found}") from None
    except (OSError, ValueError, SyntaxError, EOFError) as exc:
        raise MapFormatError(f"{path}: cannot read {what} ({exc})") from None
    w, h = img.size
    if w * h == 0:
        img.close()
        raise MapFormatError(f"{path}: {what} is empty ({w} x {h} pixels)")
    if w * h > MAX_IMAGE_PIXELS:
        img.close()
        raise MapFormatError(f"{path}: {what} is {w} x {h} pixels; signnav reads at most "
                             f"{MAX_IMAGE_PIXELS} (scale it down first)")
    check_cells(h, w, f"{path}: {what}", MapFormatError, max_cells=MAX_IMAGE_PIXELS)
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


class YamlRefused(yaml.YAMLError):
    """YAML that is valid but that signnav does not read: it says what and where."""

    def __init__(self, problem: str, mark: Any = None) -> None:
        super().__init__(problem)
        self.problem = problem
        self.problem_mark = mark


class _TooDeep(YamlRefused):
    def __init__(self, mark: Any = None) -> None:
        super().__init__(f"the YAML is nested too deeply (more than {MAX_YAML_DEPTH} levels)",
                         mark)


class _Unreadable(YamlRefused):
    def __init__(self, detail: str) -> None:
        super().__init__(f"a value cannot be read ({detail})"[:200])


def _check_tree(root: yaml.Node | None) -> None:
    """Refuse aliases, a key twice in one mapping and nesting deeper than
    :data:`MAX_YAML_DEPTH`, walking the composed nodes a level at a time (no value is
    built yet; a file of 100,000 episodes is a million nodes)."""
    seen: set[int] = set()
    level: list[yaml.Node] = [root] if root is not None else []
    depth = 1
    while level:
        if depth > MAX_YAML_DEPTH:
            raise _TooDeep(level[0].start_mark)
        below: list[yaml.Node] = []
        for node in level:
            if id(node) in seen:
                # The composer hands out an anchored node again for each alias of it.
                raise YamlRefused("an alias (*name) repeats an anchored value; signnav "
                                  "files do not use YAML anchors and aliases: write the "
                                  "value out", node.start_mark)
            seen.add(id(node))
            if isinstance(node, yaml.MappingNode):
                keys: set[tuple[str, str]] = set()
                for key, value in node.value:
                    if isinstance(key, yaml.ScalarNode):
                        ident = (key.tag, key.value)
                        if ident in keys:
                            raise YamlRefused(f"key {_key(key.value)!r} is given twice in "
                                              "one mapping; keep one", key.start_mark)
                        keys.add(ident)
                    below.append(key)
                    below.append(value)
            elif isinstance(node, yaml.SequenceNode):
                below.extend(node.value)
        level = below
        depth += 1


def _compose(text: str) -> yaml.Node | None:
    """The checked node tree of ``text`` (see :func:`_check_tree`)."""
    try:
        # With libyaml where installed: a map may be megabytes.
        node = yaml.compose(text, Loader=_LOADER)
    except RecursionError:
        raise _TooDeep() from None
    _check_tree(node)
    return node


def _construct(node: yaml.Node | None) -> Any:
    if node is None:
        return None
    try:
        return yaml.constructor.SafeConstructor().construct_document(node)
    except RecursionError:  # pragma: no cover - _check_tree bounds the depth
        raise _TooDeep(node.start_mark) from None
    except (ValueError, OverflowError) as exc:  # e.g. an integer of 5000 digits
        raise _Unreadable(str(exc)) from None


def yaml_problem(exc: yaml.YAMLError, source: str | Path) -> str:
    """``SOURCE:LINE: invalid YAML (what)`` of a YAML error, for a one-line message."""
    mark = getattr(exc, "problem_mark", None)
    problem = getattr(exc, "problem", None) or "a syntax error"
    line = f":{mark.line + 1}" if mark is not None else ""
    return f"{source}{line}: invalid YAML ({' '.join(str(problem).split())})"


def safe_load(text: str) -> Any:
    """The data of one YAML document, checked as :class:`YamlDoc` checks it (no aliases,
    no key twice, bounded nesting); anything refused is a ``yaml.YAMLError``."""
    return _construct(_compose(text))


class YamlDoc:
    """A parsed YAML document together with its node tree (for line numbers).

    Built from text that has passed the checks of this module (no aliases, no key
    twice, nesting at most :data:`MAX_YAML_DEPTH`); a refusal is a ``yaml.YAMLError``
    whose ``problem`` says what and whose ``problem_mark`` says where.
    """

    def __init__(self, text: str, source: str) -> None:
        self.source = source
        # Parse once, then build the data from the same node tree.
        self.node = _compose(text)
        self.data: Any = _construct(self.node)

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


def validate_yaml(text: str, model: type[_Model], error: type[SignnavError],
                  source: str) -> _Model:
    """``text`` parsed as a :class:`YamlDoc` and validated as ``model``; a refusal of
    either is ``error`` in one line naming ``source``."""
    try:
        doc = YamlDoc(text, source)
    except yaml.YAMLError as exc:
        raise error(yaml_problem(exc, source)) from None
    return doc.validate(model, error)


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
