"""The reasoning interface the policies call, its answer types and the backend registry.

Every backend answers the same three questions (Section IV of the paper):

* :meth:`Reasoner.predict_region`: where the goal room probably lies relative to the
  agent (the paper's method);
* :meth:`Reasoner.choose_action`: the next move (the LLM-only and NavGPT baselines);
* :meth:`Reasoner.extract_goal`: the room id a command names.

A backend that cannot give a valid answer raises :class:`~signnav.errors.ReasonerError`;
the policy then falls back to frontier exploration for that step.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal, Protocol, runtime_checkable

from signnav.agent.memory import Snapshot
from signnav.errors import require
from signnav.registry import Registry, Spec
from signnav.text.signs import SignWay
from signnav.vocabulary import Direction
from signnav.world.cells import Action, Cell
from signnav.world.grid import GridMap

__all__ = [
    "OFFLINE_BACKENDS",
    "REASONERS",
    "REGIONS",
    "ActionChoice",
    "ActionStyle",
    "EvidenceKind",
    "GroundTruthReasoner",
    "HistoryItem",
    "Reasoner",
    "Region",
    "RegionPrediction",
    "SignReading",
    "Usage",
    "answers_are_readings",
    "make_reasoner",
    "users_reasoner",
]

#: Where an answer says the goal lies, named by the direction it lies in from the agent
#: (:data:`~signnav.vocabulary.Direction`, the same four words).
Region = Direction
#: The four region answers in the order prompts and answer schemas list them.
REGIONS: tuple[Region, ...] = ("left", "right", "up", "down")
#: What an answer's region and target came from.
EvidenceKind = Literal["sign", "pattern", "none"]
#: Which prompt a model backend's ``choose_action`` uses: the LLM-only baseline's (the
#: seen grids) or NavGPT's (a text description of the current observation and a bounded
#: history summary). Backends without prompts ignore it.
ActionStyle = Literal["llm_only", "navgpt"]

@dataclass(frozen=True, slots=True)
class SignReading:
    """What one sign says about the goal: the way to it starts ``direction`` from the sign.

    Attributes:
        cell: Where the sign is.
        direction: The way the sign sends the goal (map frame).
        then: For a compound clause ("right northward"), the general heading beyond the
            first leg; ``None`` otherwise.
        rooms: The sign's text that named the goal (for people reading the record).
        other_blocks: The clause sends rooms of other numbering blocks than the goal's
            the same way ("Rooms 102-137, 202-221 upwards"), so it does not tell the
            goal's block from theirs.
        ways: The clause's readings with their probabilities (map directions, summing
            to at most 1, the rest "no direction") when it is not sure of one: an
            ambiguous clause ("Toilets -> Rooms 301-329", "ahead" on a sign that does
            not say which way it faces). Empty: the one sure reading
            (``direction``, ``then``); otherwise ``direction`` and ``then`` are the
            likeliest reading's.
        superseded: A later sign on this sign's way names the goal too and says where the
            way goes on (the reader decides: :func:`signnav.reasoning.signs.superseded`);
            this sign then says only where the way started.
    """

    cell: Cell
    direction: Region
    then: Region | None = None
    rooms: str = ""
    other_blocks: bool = False
    ways: tuple[SignWay, ...] = ()
    superseded: bool = False

    @property
    def readings(self) -> tuple[SignWay, ...]:
        """Every reading with its probability (the sure one with probability 1)."""
        return self.ways or (SignWay(self.direction, self.then, 1.0),)

    @property
    def sure(self) -> bool:
        """Whether the sign has one reading and is sure of it."""
        return not self.ways


@dataclass(frozen=True, slots=True)
class RegionPrediction:
    """A reasoner's answer: where the goal probably lies, and the evidence for it.

    Only evidence crosses the reasoner boundary; what to do with it (a confidence grid,
    a belief over the goal's cell, which frontier to head for) is the policy's business.

    Attributes:
        region: ``left`` = smaller column than the agent, ``up`` = smaller row, etc.
        reasoning: Short text saying why.
        pattern: The numbering pattern inferred ("numbers increase to the right"), or "".
        target: Best estimate of the goal's cell (clipped to the grid) when the backend
            can place it; ``None`` otherwise.
        evidence: Where ``target``/``region`` came from: a sign (or the goal's own label),
            the numbering pattern, or nothing (exploration heuristic).
        signs: The signs that name the goal and what each says (the rules backend fills
            it; a model backend leaves it empty).
        pattern_target: Where the numbering pattern puts the goal (row, col; unclipped),
            when there is a pattern.
        nearest_room: The label cell of the seen room whose number is nearest the goal's,
            and how far from it the goal probably is (cells: the numbers between the
            two times the cells a number the pattern shows). Rooms with near numbers are
            near each other in any numbering.
        elsewhere: Cells of rooms numbered in another block than the goal (the goal is
            probably not near them).
        confidence: How sure the backend is of ``region``, in (0, 1], when it says.
    """

    region: Region
    reasoning: str
    pattern: str
    target: Cell | None = None
    evidence: EvidenceKind = "none"
    signs: tuple[SignReading, ...] = ()
    pattern_target: tuple[float, float] | None = None
    nearest_room: tuple[Cell, float] | None = None
    elsewhere: tuple[Cell, ...] = ()
    confidence: float | None = None


@dataclass(frozen=True, slots=True)
class ActionChoice:
    """The next move and why."""

    action: Action
    reasoning: str


@dataclass(frozen=True, slots=True)
class HistoryItem:
    """One past step: where the agent was, what it did, and why."""

    position: Cell
    action: Action
    reasoning: str


@dataclass(slots=True)
class Usage:
    """Cumulative counters of one backend (latency in seconds, tokens as reported)."""

    calls: int = 0
    failures: int = 0
    cache_hits: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    latency_s: float = 0.0
    unreadable_usage: int = 0  # replies whose token counts were not counts (not counted)

    def reset(self) -> None:
        self.calls = self.failures = self.cache_hits = 0
        self.prompt_tokens = self.completion_tokens = 0
        self.latency_s = 0.0
        self.unreadable_usage = 0


@runtime_checkable
class Reasoner(Protocol):
    """A reasoning backend. ``name`` identifies it in records ("rules", "openai:gpt-4o-mini")."""

    name: str
    usage: Usage

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction: ...

    def choose_action(
        self,
        snapshot: Snapshot,
        goal: str,
        history: Sequence[HistoryItem],
        *,
        style: ActionStyle | None = None,
        view: int | None = None,
    ) -> ActionChoice: ...

    def extract_goal(self, command: str) -> str: ...


ReasonerFactory = Callable[..., Reasoner]
#: Every reasoning backend, by name; a package outside signnav adds one through the
#: ``signnav.reasoners`` entry-point group (its module registers the backend on import).
REASONERS: Registry[ReasonerFactory] = Registry("reasoner", "the {name} backend",
                                                entry_points="signnav.reasoners")
#: Backends that ask no model: their answers are computed here from what they are given
#: and nothing is sent anywhere, so asking them again costs nothing and repeats them.
OFFLINE_BACKENDS = frozenset({"rules", "simulated"})


@runtime_checkable
class GroundTruthReasoner(Protocol):
    """A measuring device, not a reasoner a robot could have: it reads the true map.

    The evaluation loop calls :meth:`attach` before an episode's first question (the
    ``simulated`` backend answers from the true map with a chosen accuracy).
    """

    def attach(self, grid_map: GridMap, goal: str, seed: int) -> None: ...


def answers_are_readings(reasoner: object) -> bool:
    """Whether a backend's answers are the embedded rules reader's readings of the signs
    and numbers in view (a backend says so with ``answers_are_readings = True``; a
    recording or a replay of one says what the backend it records said)."""
    return bool(getattr(reasoner, "answers_are_readings", False))


def make_reasoner(name: str, *, settings_from: str | None = None, **config: Any) -> Reasoner:
    """Build the backend a spec names ("rules", "openai", "llamacpp",
    "simulated:accuracy=0.7").

    Options in the spec and keyword arguments go to the backend's config (keyword
    arguments win); an unknown one is a :class:`~signnav.errors.ConfigError`. No backend
    touches the network here.

    Args:
        name: The spec.
        settings_from: Where ``name`` and ``config`` were read from, when that is a file
            rather than the user's own command line: a results folder's ``bench.json``,
            a robot config. Anyone may have written such a file, so an endpoint it names
            is never given the user's key (from the environment): it gets only a key the
            same settings hold (:func:`signnav.secrets.withhold_user_key`).
        config: More options.
    """
    # Importing the package registers the built-in backends.
    import signnav.reasoning  # noqa: F401
    from signnav.secrets import withhold_user_key

    require(name, (str, Spec), "make_reasoner(): name", "a backend spec such as 'rules' or "
            "'simulated:accuracy=0.7' (a str)")
    spec = REASONERS.parse(name, build=False)  # names, types and ranges of the spec's options
    options = {**spec.options, **config}
    if settings_from is not None:
        options = withhold_user_key(options)
    return REASONERS.get(spec.name)(**options)


def users_reasoner(llm: str, options: Mapping[str, Any]) -> Reasoner:
    """The reasoner the user asked for on this command line: ``llm`` is their ``--llm``
    spec and ``options`` their ``--llm-option``s (and ``--base-url``, ``--model``...);
    anything not given comes from their environment (``OPENAI_API_KEY``,
    ``SIGNNAV_OPENAI_BASE_URL``...).

    This is what a command that asks a model again on the user's behalf (``signnav
    report --requery``) builds: the user's key then goes only where the user sends it.
    Never pass it settings read from a results folder, a map or a config file; build
    those with ``make_reasoner(spec, settings_from=PATH, **options)``.
    """
    return make_reasoner(llm, **dict(options))
