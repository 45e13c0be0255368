"""An example reasoning backend, ``fixed``: it always answers the same region (a
stand-in for a model, to show the interface). One file, one registration
(docs/extending.md)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from signnav.agent.memory import Snapshot
from signnav.options import build_config
from signnav.reasoning.base import (
    REASONERS,
    ActionChoice,
    ActionStyle,
    HistoryItem,
    RegionPrediction,
    Usage,
)
from signnav.text.goals import extract_goal
from signnav.vocabulary import Direction
from signnav.world.cells import ACTIONS


@dataclass(frozen=True, slots=True, kw_only=True)
class FixedConfig:
    """Options of the ``fixed`` backend.

    Attributes:
        region: The region it always answers.
    """

    region: Direction = "left"


class FixedReasoner:
    """Answers ``config.region`` to every question; reads goals as the text layer does."""

    def __init__(self, config: FixedConfig) -> None:
        self.config = config
        self.name = f"fixed:region={config.region}"  # how records name it
        self.usage = Usage()

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        self.usage.calls += 1
        return RegionPrediction(region=self.config.region, reasoning="it always says so",
                                pattern="")

    def choose_action(self, snapshot: Snapshot, goal: str, history: Sequence[HistoryItem],
                      *, style: ActionStyle | None = None,
                      view: int | None = None) -> ActionChoice:
        self.usage.calls += 1
        return ActionChoice(ACTIONS[self.config.region], "it always goes this way")

    def extract_goal(self, command: str) -> str:
        return extract_goal(command)


@REASONERS.register("fixed", config=FixedConfig,
                    summary="always the same region (an example backend)")
def make_fixed(**options: Any) -> FixedReasoner:
    return FixedReasoner(build_config(FixedConfig, options, REASONERS.describe("fixed")))
