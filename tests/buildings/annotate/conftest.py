from __future__ import annotations

from pathlib import Path

import pytest

#: The project's shared maps (beside the repository): the drawn Stage hospital plan is
#: GPL-2.0 and read from there, never copied into the repository.
SHARED_REAL = Path(__file__).resolve().parents[3].parent / "shared" / "maps" / "real"


@pytest.fixture
def stage_plan() -> Path:
    path = SHARED_REAL / "hospital-stage.png"
    if not path.is_file():
        pytest.skip(f"the Stage hospital plan (GPL-2.0, not shipped) is not at {path}")
    return path
