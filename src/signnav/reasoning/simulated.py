"""``simulated``: a measuring device, not a reasoner: a "model" of known accuracy.

It answers the paper's question from the TRUE map: with probability ``accuracy`` the
region that holds the goal (the nearest goal cell's direction along the axis it is
farther on, as ``benchmarks/ours_ceiling.py``'s oracle), otherwise one of the three
other regions uniformly at random; optionally with a target cell blurred by Gaussian
noise of ``target_sigma`` cells. It charts how a method uses answers of a given
quality (``benchmarks/answer_quality.py``): a robot never has it, and it is never a
default. ``--llm simulated:accuracy=0.7[:seed=S][:latency_ms=L][:target_sigma=T]``.

The evaluation loop tells it the episode's map and goal (:meth:`attach`); asked without
them it fails with a :class:`~signnav.errors.ReasonerError`.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from signnav.agent.memory import Snapshot
from signnav.errors import ReasonerError
from signnav.options import build_config, check_fields, option
from signnav.reasoning.base import (
    REASONERS,
    REGIONS,
    ActionChoice,
    ActionStyle,
    HistoryItem,
    RegionPrediction,
    Usage,
)
from signnav.reasoning.rules import region_of
from signnav.text.goals import extract_goal
from signnav.world.cells import ACTIONS, Cell
from signnav.world.files import check_seed
from signnav.world.grid import GridMap

__all__ = ["SimulatedConfig", "SimulatedReasoner"]


@dataclass(frozen=True, slots=True, kw_only=True)
class SimulatedConfig:
    """Options of the simulated model.

    Attributes:
        accuracy: Probability that a region answer is the true one, in [0, 1].
        seed: Seeds the wrong answers (with the episode's seed).
        latency_ms: Time each answer takes (to measure what slow answers cost).
        target_sigma: When set, answers also give the goal's cell blurred by Gaussian
            noise of this many cells (0: the exact cell).
    """

    accuracy: float = option(1.0, ge=0, le=1)
    seed: int = 0
    latency_ms: float = option(0.0, ge=0)
    target_sigma: float | None = option(None, ge=0)

    def __post_init__(self) -> None:
        check_fields(self)
        check_seed(self.seed, "simulated: seed")


class SimulatedReasoner:
    """Answers from the true map with a chosen accuracy (see the module docstring)."""

    def __init__(self, config: SimulatedConfig) -> None:
        self.config = config
        self.name = f"simulated:accuracy={config.accuracy:g}"
        self.usage = Usage()
        self._cells: list[Cell] = []
        self._shape = (1, 1)
        self._rng = np.random.default_rng(config.seed)

    def attach(self, grid_map: GridMap, goal: str, seed: int) -> None:
        """The episode's true map and goal; re-seeds the answers for the episode."""
        rows, cols = np.nonzero(grid_map.goal_mask(goal))
        self._cells = [(int(r), int(c)) for r, c in zip(rows, cols, strict=True)]
        self._shape = grid_map.shape
        self._rng = np.random.default_rng([self.config.seed, seed & 0xFFFFFFFF])

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        self.usage.calls += 1
        if not self._cells:
            self.usage.failures += 1
            raise ReasonerError("simulated: no true map attached; it is a measuring device "
                                "run through run_episode or signnav bench")
        if self.config.latency_ms:
            time.sleep(self.config.latency_ms / 1000.0)
        r, c = snapshot.position
        gr, gc = min(self._cells, key=lambda g: abs(g[0] - r) + abs(g[1] - c))
        truth = region_of(gr - r, gc - c)
        region = truth
        if self._rng.random() >= self.config.accuracy:
            others = [x for x in REGIONS if x != truth]
            region = others[int(self._rng.integers(len(others)))]
        target: Cell | None = None
        if self.config.target_sigma is not None:
            noise = self._rng.normal(0.0, self.config.target_sigma, size=2) \
                if self.config.target_sigma > 0 else np.zeros(2)
            target = (int(np.clip(round(gr + noise[0]), 0, self._shape[0] - 1)),
                      int(np.clip(round(gc + noise[1]), 0, self._shape[1] - 1)))
        return RegionPrediction(region=region, reasoning=f"simulated answer ({self.name})",
                                pattern="", target=target)

    def choose_action(
        self,
        snapshot: Snapshot,
        goal: str,
        history: Sequence[HistoryItem],
        *,
        style: ActionStyle | None = None,
        view: int | None = None,
    ) -> ActionChoice:
        """A move into the answered region (the action baselines' question)."""
        pred = self.predict_region(snapshot, goal)
        return ActionChoice(ACTIONS[pred.region], pred.reasoning)

    def extract_goal(self, command: str) -> str:
        return extract_goal(command)


@REASONERS.register("simulated", config=SimulatedConfig,
                    summary="a measuring device, not a reasoner: answers from the true map, "
                            "right with probability accuracy")
def _make_simulated(**config: object) -> SimulatedReasoner:
    return SimulatedReasoner(build_config(SimulatedConfig, config, "the simulated backend"))
