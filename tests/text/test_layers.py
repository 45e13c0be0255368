"""Layers point one way: the text layer is a leaf (it may use only the errors and the shared
vocabulary) and the world knows nothing above it."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[2] / "src" / "signnav"


def _loaded_after(module: str) -> set[str]:
    code = (f"import sys, {module}; "
            "print(' '.join(m for m in sys.modules if m.startswith('signnav')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return set(out.stdout.split())


@pytest.mark.parametrize("module", ["signnav.world.env", "signnav.world.mapfile"])
def test_world_loads_no_reasoning_or_policy(module: str) -> None:
    loaded = _loaded_after(module)
    assert module in loaded
    assert not {m for m in loaded
                if m.startswith(("signnav.reasoning", "signnav.policies", "signnav.evaluation"))}


def test_text_layer_imports_only_errors() -> None:
    for path in sorted((SRC / "text").glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            for name in names:
                if name.startswith("signnav"):
                    assert name in ("signnav.errors", "signnav.vocabulary") or \
                        name.startswith("signnav.text"), \
                        f"{path.name} imports {name}"
