"""Every robot test runs in its own scratch folder: a deployment writes its log
(``deploy-MAP.jsonl``) where it runs unless told otherwise, and a test must never write
into the repository."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(autouse=True)
def _in_scratch_folder(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
