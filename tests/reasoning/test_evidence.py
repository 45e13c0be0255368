"""The reasoner boundary carries evidence only; signnav's method follows any backend."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import pytest

from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.errors import ConfigError, ReasonerError
from signnav.evaluation.runner import run_episode
from signnav.reasoning import RegionPrediction, make_reasoner
from signnav.reasoning.schema import RegionAnswer, parse_answer
from signnav.reasoning.simulated import SimulatedReasoner
from tests.helpers import FakeServer, Reply, chat_body

pytestmark = pytest.mark.filterwarnings("ignore::ResourceWarning")


def test_a_prediction_holds_evidence_and_no_plan() -> None:
    names = {f.name for f in dataclasses.fields(RegionPrediction)}
    assert {"region", "reasoning", "pattern", "target", "signs", "confidence"} <= names
    assert not names & {"frontier", "candidates", "path", "cost"}


def _scripted(server: FakeServer, region: str, n: int = 200) -> None:
    body = chat_body(json.dumps({"reasoning": "scripted", "pattern": "", "region": region}))
    server.script(*[Reply(body=body) for _ in range(n)])


def _run_with(server: FakeServer, tmp_path: Path, region: str) -> list[tuple[int, int]]:
    _scripted(server, region)
    reasoner = make_reasoner("openai", base_url=server.url, api_key="sk-test", model="m",
                             cache=False, timeout_s=5.0, max_retries=0)
    grid_map = load_env("large-offices")
    episode = load_env_episodes("large-offices")[0]
    rec = run_episode(grid_map, episode, method="signnav:rules=false", reasoner=reasoner,
                      horizon=120)
    assert rec.llm_calls > 0 and rec.llm_failures == 0
    return rec.path


def test_signnav_follows_a_model_backend(server: FakeServer, tmp_path: Path) -> None:
    left = _run_with(server, tmp_path, "left")
    right = _run_with(server, tmp_path, "right")
    assert left != right
    start = left[0]
    # After a few steps each run has gone the way its model said.
    k = 15
    assert min(c for _, c in left[:k]) < start[1] or max(c for _, c in right[:k]) > start[1]
    assert sum(c for _, c in left[:k]) < sum(c for _, c in right[:k])


def test_model_answers_may_carry_a_target() -> None:
    a = parse_answer('{"reasoning": "r", "pattern": "", "region": "up", "target": [3, 4]}',
                     RegionAnswer)
    assert a.target == (3, 4)
    b = parse_answer('{"reasoning": "r", "pattern": "", "region": "up", "target": "x"}',
                     RegionAnswer)
    assert b.region == "up" and b.target is None
    assert "target" not in RegionAnswer.wire_schema()["required"]


def test_simulated_backend_is_a_seeded_measuring_device() -> None:
    grid_map = load_env("small-plaza")
    episode = load_env_episodes("small-plaza")[0]
    a = run_episode(grid_map, episode, method="ours",
                    reasoner=make_reasoner("simulated:accuracy=0.5:seed=3"))
    b = run_episode(grid_map, episode, method="ours",
                    reasoner=make_reasoner("simulated", accuracy=0.5, seed=3))
    assert a.path == b.path and a.llm == "simulated:accuracy=0.5"
    perfect = make_reasoner("simulated:accuracy=1")
    assert isinstance(perfect, SimulatedReasoner)
    with pytest.raises(ReasonerError, match="measuring device"):
        from signnav.agent.memory import AgentMemory

        perfect.predict_region(AgentMemory(grid_map.shape).snapshot(), "101")
    for bad in ("simulated:accuracy=2", "simulated:accuracy=abc", "simulated:bogus=1"):
        with pytest.raises(ConfigError):
            make_reasoner(bad)


def test_perfect_answers_beat_random_ones() -> None:
    grid_map = load_env("small-plaza")
    eps = load_env_episodes("small-plaza").episodes
    def spl(p: float) -> float:
        recs = [run_episode(grid_map, ep, method="signnav:rules=false", index=i,
                            reasoner=make_reasoner(f"simulated:accuracy={p}"))
                for i, ep in enumerate(eps)]
        return sum(r.spl for r in recs) / len(recs)
    assert spl(1.0) > spl(0.25)


def test_world_does_not_import_reasoning() -> None:
    code = ("import sys, signnav.world.env, signnav.world.mapfile; "
            "print(any(m.startswith('signnav.reasoning') for m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "False"


def test_chat_does_not_import_its_backends() -> None:
    code = ("import sys, signnav.reasoning.chat; "
            "print('signnav.reasoning.openai_compat' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    # chat is imported through the package, which registers every backend; what must not
    # exist is chat itself importing the backends that subclass it (an import cycle).
    src = Path(__file__).resolve().parents[2] / "src" / "signnav" / "reasoning" / "chat.py"
    assert "openai_compat" not in src.read_text(encoding="utf-8")
    assert "llamacpp" not in src.read_text(encoding="utf-8")
    assert out.returncode == 0
