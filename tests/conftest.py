from __future__ import annotations

from pathlib import Path

import pytest

DATA = Path(__file__).parent / "data"


@pytest.fixture
def data_dir() -> Path:
    return DATA


@pytest.fixture
def corridor_path() -> Path:
    return DATA / "maps" / "corridor.yaml"


class Flaky:
    """A backend that fails every other question with a reason (a fake for unit tests:
    how a model that sometimes answers nonsense looks to a policy), else answers as the
    rules backend does."""

    name = "flaky"
    REASON = "flaky: no valid answer after 2 tries: not JSON"

    def __init__(self) -> None:
        from signnav.reasoning import make_reasoner
        from signnav.reasoning.base import Usage

        self.usage = Usage()
        self.inner = make_reasoner("rules")

    def predict_region(self, snapshot: object, goal: str) -> object:
        from signnav.errors import ReasonerError

        self.usage.calls += 1
        if self.usage.calls % 2 == 0:
            raise ReasonerError(self.REASON)
        return self.inner.predict_region(snapshot, goal)  # type: ignore[arg-type]

    def choose_action(self, snapshot: object, goal: str, history: object, *,
                      style: object = None, view: object = None) -> object:
        raise NotImplementedError

    def extract_goal(self, command: str) -> str:
        return self.inner.extract_goal(command)


@pytest.fixture
def flaky() -> type[Flaky]:
    return Flaky
