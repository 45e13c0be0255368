"""Layers point one way, over the whole import graph, lazy imports counted.

Every ``import signnav.X`` anywhere in a module (at the top, inside a function, under
``TYPE_CHECKING``) is an arrow from the importing part to the imported one. A part is a
subpackage (``signnav.world``) or a top-level module (``signnav.errors``). An arrow may
only point to a lower layer; parts on one layer do not import each other, so the graph of
parts has no cycle. ``signnav/__init__.py`` is the facade over all of them.
"""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "signnav"

#: The layers, lowest first. A part may import parts of lower layers only.
LAYERS: tuple[frozenset[str], ...] = tuple(frozenset(layer) for layer in (
    {"errors", "vocabulary", "safe_text", "words", "secrets"},
    {"options"},
    {"registry"},
    {"text"},
    {"world"},
    {"agent", "planning"},
    {"reasoning", "perception"},
    {"policies", "buildings"},
    {"evaluation"},
    {"visualisation", "robot"},
    {"cli"},
))
RANK = {part: rank for rank, layer in enumerate(LAYERS) for part in layer}
FACADE = "signnav"


def _part(module: str) -> str | None:
    names = module.split(".")
    if names[0] != "signnav":
        return None
    return FACADE if len(names) == 1 else names[1]


def _module_of(path: Path) -> str:
    parts = path.relative_to(SRC.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def arrows(source: str, me: str) -> list[tuple[str, int]]:
    """(imported part, line) for every import of another part of signnav in ``source``."""
    found: list[tuple[str, int]] = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            targets = [node.module]
        elif isinstance(node, ast.ImportFrom):
            raise AssertionError(f"line {node.lineno}: a relative import; import absolutely")
        else:
            continue
        for target in targets:
            part = _part(target)
            if part is not None and part != me:
                found.append((part, node.lineno))
    return sorted(found, key=lambda arrow: arrow[1])


def import_graph() -> dict[str, set[tuple[str, str]]]:
    """part -> {(imported part, where)} over every module of src/signnav."""
    graph: dict[str, set[tuple[str, str]]] = defaultdict(set)
    for path in sorted(SRC.rglob("*.py")):
        me = _part(_module_of(path))
        assert me is not None
        for part, line in arrows(path.read_text(encoding="utf-8"), me):
            graph[me].add((part, f"{path.relative_to(SRC)}:{line}"))
    return graph


GRAPH = import_graph()


def test_every_part_has_a_layer() -> None:
    parts = {_part(_module_of(p)) for p in SRC.rglob("*.py")} - {FACADE}
    assert parts == set(RANK), "a new part of signnav needs a layer in LAYERS"


@pytest.mark.parametrize("part", sorted(RANK))
def test_no_arrow_points_up_or_sideways(part: str) -> None:
    wrong = sorted(f"{where} imports signnav.{target}" for target, where in GRAPH[part]
                   if target == FACADE or RANK[target] >= RANK[part])
    assert not wrong, wrong


def test_the_text_layer_is_a_leaf() -> None:
    assert {t for t, _ in GRAPH["text"]} <= {"errors", "vocabulary"}


def test_no_cycle_among_parts() -> None:
    # Implied by the layers; checked on its own so a change to LAYERS cannot hide one.
    edges = {p: {t for t, _ in arrows} for p, arrows in GRAPH.items()}
    state: dict[str, int] = {}

    def visit(node: str, trail: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(edges.get(node, ())):
            assert state.get(nxt) != 1, " -> ".join([*trail, node, nxt])
            if nxt not in state:
                visit(nxt, [*trail, node])
        state[node] = 2

    for node in sorted(edges):
        if node not in state:
            visit(node, [])


def test_lazy_and_type_checking_imports_are_arrows() -> None:
    source = (
        "from typing import TYPE_CHECKING\n"
        "import signnav.errors\n"
        "if TYPE_CHECKING:\n"
        "    from signnav.reasoning.base import Reasoner\n"
        "def f():\n"
        "    import signnav.cli.app\n"
        "    from signnav.world import cells\n"
    )
    assert arrows(source, "world") == [("errors", 2), ("reasoning", 4), ("cli", 6)]
