"""The openai backend against a scripted server on 127.0.0.1: every failure mode."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from signnav.agent.memory import Snapshot
from signnav.errors import ConfigError, ReasonerError
from signnav.reasoning import make_reasoner
from signnav.reasoning.base import HistoryItem
from signnav.reasoning.openai_compat import OpenAIReasoner
from signnav.world.cells import Action
from tests.helpers import FakeServer, Reply, chat_body

KEY = "sk-test-SECRET-0123456789"
GOOD = json.dumps({"reasoning": "the sign says up", "pattern": "", "region": "up"})


def make(server: FakeServer, tmp_path: Path, **kw: object) -> OpenAIReasoner:
    sleeps: list[float] = []
    opts: dict[str, object] = {"base_url": server.url, "api_key": KEY, "model": "test-model",
                               "cache": False, "timeout_s": 2.0, "max_retries": 2,
                               "backoff_s": 0.01, "sleep": sleeps.append}
    opts.update(kw)
    r = make_reasoner("openai", **opts)
    assert isinstance(r, OpenAIReasoner)
    r.sleeps = sleeps  # type: ignore[attr-defined]
    return r


def test_structured_answer_round_trip(server: FakeServer, tmp_path: Path,
                                      spot_view: Snapshot) -> None:
    server.script(Reply(body=chat_body(GOOD)))
    r = make(server, tmp_path)
    pred = r.predict_region(spot_view, "621")
    assert (pred.region, pred.reasoning) == ("up", "the sign says up")
    req = server.requests[0]
    assert req["model"] == "test-model"
    assert req["response_format"]["type"] == "json_schema"
    sent = req["response_format"]["json_schema"]["schema"]
    assert sent["properties"]["region"]["enum"] == ["left", "right", "up", "down"]
    assert sent["required"] == ["reasoning", "pattern", "region"]
    assert server.headers[0]["authorization"] == f"Bearer {KEY}"
    assert (r.usage.calls, r.usage.prompt_tokens, r.usage.completion_tokens) == (1, 11, 7)
    assert r.usage.latency_s > 0
    assert r.name == "openai:test-model"


def test_json_in_free_text_and_fences(server: FakeServer, tmp_path: Path,
                                      spot_view: Snapshot) -> None:
    server.script(Reply(body=chat_body("Sure! ```json\n" + GOOD + "\n``` hope that helps")))
    assert make(server, tmp_path).predict_region(spot_view, "621").region == "up"


def test_schema_rejected_falls_back_to_json_object_then_text(
        server: FakeServer, tmp_path: Path, spot_view: Snapshot) -> None:
    server.script(Reply(400, {"error": {"message": "response_format not supported"}}),
                  Reply(400, {"error": {"message": "json_object not supported"}}),
                  Reply(body=chat_body(GOOD)))
    r = make(server, tmp_path)
    assert r.predict_region(spot_view, "621").region == "up"
    formats = [req.get("response_format", {}).get("type") for req in server.requests]
    assert formats == ["json_schema", "json_object", None]


@pytest.mark.parametrize("status", [429, 500, 502, 503])
def test_transient_errors_are_retried_with_backoff(
        status: int, server: FakeServer, tmp_path: Path, spot_view: Snapshot) -> None:
    server.script(Reply(status, {"error": {"message": "busy"}}), Reply(body=chat_body(GOOD)))
    r = make(server, tmp_path)
    assert r.predict_region(spot_view, "621").region == "up"
    assert len(server.requests) == 2
    assert r.sleeps == [0.01]  # type: ignore[attr-defined]


def test_retries_are_bounded(server: FakeServer, tmp_path: Path, spot_view: Snapshot) -> None:
    server.script(*[Reply(503, {"error": {"message": "down"}})] * 10)
    r = make(server, tmp_path, max_retries=2)
    with pytest.raises(ReasonerError, match="gave up after 3 requests"):
        r.predict_region(spot_view, "621")
    assert len(server.requests) == 3
    assert r.sleeps == [0.01, 0.02]  # type: ignore[attr-defined]
    assert r.usage.failures == 1


def test_timeout(server: FakeServer, tmp_path: Path, spot_view: Snapshot) -> None:
    server.script(Reply(body=chat_body(GOOD), delay=1.5), Reply(body=chat_body(GOOD), delay=1.5))
    r = make(server, tmp_path, timeout_s=0.3, max_retries=1)
    start = time.monotonic()
    with pytest.raises(ReasonerError, match="timed out"):
        r.predict_region(spot_view, "621")
    assert time.monotonic() - start < 3.0


def test_server_down(tmp_path: Path, spot_view: Snapshot) -> None:
    import socket

    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    r = make_reasoner("openai", base_url=f"http://127.0.0.1:{port}/v1", api_key=KEY,
                      cache=False, max_retries=1, backoff_s=0.0, sleep=lambda s: None)
    with pytest.raises(ReasonerError, match="cannot reach the server"):
        r.predict_region(spot_view, "621")


@pytest.mark.parametrize("content", [
    "I think it is up.",                                  # no JSON at all
    '{"reasoning": "x", "region": "up"',                 # truncated JSON
    '{"reasoning": "x", "pattern": "", "region": "north"}',  # not a region
    '{"reasoning": "x", "pattern": ""}',                 # region missing
    '["up"]',                                            # wrong type
])
def test_invalid_answers_are_asked_again_then_fail(
        content: str, server: FakeServer, tmp_path: Path, spot_view: Snapshot) -> None:
    server.script(*[Reply(body=chat_body(content))] * 5)
    r = make(server, tmp_path, max_invalid=1)
    with pytest.raises(ReasonerError, match="no valid answer after 2 tries"):
        r.predict_region(spot_view, "621")
    assert len(server.requests) == 2
    assert r.usage.failures == 1


def test_an_invalid_answer_is_cached_as_invalid_with_its_reason(
        server: FakeServer, tmp_path: Path, spot_view: Snapshot) -> None:
    """A rerun does not ask again what got no valid answer (a 6-minute episode with a
    small local model took 3 m 44 s again before); a transient failure is not cached."""
    cache = tmp_path / "cache"
    server.script(*[Reply(body=chat_body("no JSON here"))] * 2)
    first = make(server, tmp_path, cache=True, cache_dir=str(cache), max_invalid=1)
    with pytest.raises(ReasonerError, match="no valid answer after 2 tries") as asked:
        first.predict_region(spot_view, "621")
    assert len(server.requests) == 2
    again = make(server, tmp_path, cache=True, cache_dir=str(cache), max_invalid=1)
    with pytest.raises(ReasonerError, match="cached from an earlier run") as cached:
        again.predict_region(spot_view, "621")  # nothing scripted: from the cache
    assert len(server.requests) == 2
    assert str(asked.value).split(": ", 1)[1] in str(cached.value)  # with the reason
    assert (again.usage.calls, again.usage.cache_hits, again.usage.failures) == (1, 1, 1)
    # A server that is down is not an answer: nothing is cached, the next run asks.
    server.script(Reply(status=503, body={"error": "busy"}), Reply(body=chat_body(GOOD)))
    down = make(server, tmp_path, cache=True, cache_dir=str(cache), max_retries=0)
    with pytest.raises(ReasonerError, match="gave up"):
        down.predict_region(spot_view, "622")
    assert down.predict_region(spot_view, "622").region == "up"


def test_malformed_http_body(server: FakeServer, tmp_path: Path, spot_view: Snapshot) -> None:
    server.script(Reply(body="<html>oops</html>"), Reply(body={"unexpected": True}))
    with pytest.raises(ReasonerError):
        make(server, tmp_path).predict_region(spot_view, "621")


def test_auth_error_is_not_retried(server: FakeServer, tmp_path: Path,
                                   spot_view: Snapshot) -> None:
    server.script(Reply(401, {"error": {"message": f"bad key {KEY}"}}))
    r = make(server, tmp_path)
    with pytest.raises(ReasonerError) as info:
        r.predict_region(spot_view, "621")
    assert len(server.requests) == 1
    assert KEY not in str(info.value)


def test_key_is_never_printed_logged_or_cached(
        server: FakeServer, tmp_path: Path, spot_view: Snapshot,
        capsys: pytest.CaptureFixture[str], caplog: pytest.LogCaptureFixture) -> None:
    cache = tmp_path / "cache"
    server.script(Reply(body=chat_body(GOOD)), Reply(503, {"error": {"message": KEY}}),
                  Reply(503, {"error": {"message": KEY}}), Reply(503, {"error": {"message": KEY}}))
    r = make(server, tmp_path, cache=True, cache_dir=str(cache))
    r.predict_region(spot_view, "621")
    with pytest.raises(ReasonerError) as info:
        r.choose_action(spot_view, "621", [])
    assert KEY not in str(info.value)
    assert KEY not in repr(r)
    assert KEY not in str(vars(r))
    out = capsys.readouterr()
    assert KEY not in out.out + out.err + caplog.text
    files = list(cache.rglob("*.json"))
    assert files
    for f in files:
        assert KEY not in f.read_text()


def test_response_cache(server: FakeServer, tmp_path: Path, spot_view: Snapshot) -> None:
    cache = tmp_path / "cache"
    server.script(Reply(body=chat_body(GOOD)))
    first = make(server, tmp_path, cache=True, cache_dir=str(cache))
    a = first.predict_region(spot_view, "621")
    second = make(server, tmp_path, cache=True, cache_dir=str(cache))
    b = second.predict_region(spot_view, "621")  # no reply scripted: must come from the cache
    assert a == b
    assert len(server.requests) == 1
    assert (second.usage.calls, second.usage.cache_hits) == (1, 1)
    # another model is another key
    server.script(Reply(body=chat_body(GOOD)))
    make(server, tmp_path, cache=True, cache_dir=str(cache), model="other").predict_region(
        spot_view, "621")
    assert len(server.requests) == 2


def test_choose_action_styles(server: FakeServer, tmp_path: Path, spot_view: Snapshot) -> None:
    answer = json.dumps({"reasoning": "go up the corridor", "action": "UP"})
    server.script(Reply(body=chat_body(answer)), Reply(body=chat_body(answer)))
    r = make(server, tmp_path)
    history = [HistoryItem((16, 20), Action.UP, "start")]
    assert r.choose_action(spot_view, "621", history).action is Action.UP
    nav = r.choose_action(spot_view, "621", history, style="navgpt", view=5)
    assert nav.action is Action.UP and nav.reasoning == "go up the corridor"
    assert "Current observation" in server.requests[1]["messages"][1]["content"]
    assert "Seen occupancy" in server.requests[0]["messages"][1]["content"]


def test_extract_goal_with_model_and_fallback(server: FakeServer, tmp_path: Path) -> None:
    server.script(Reply(body=chat_body('{"goal": "641l"}')),
                  Reply(body=chat_body('{"goal": "rm -rf /"}')),
                  Reply(body=chat_body('{"goal": "rm -rf /"}')))
    r = make(server, tmp_path)
    assert r.extract_goal("find room 641L please") == "641L"
    # an answer that is no room id falls back to the rules parser
    assert r.extract_goal("take me to 45-621") == "45-621"


def test_config_errors() -> None:
    with pytest.raises(ConfigError, match="API key"):
        make_reasoner("openai", api_key=None, base_url=None)
    with pytest.raises(ConfigError, match="unknown option 'bogus' for the openai backend"):
        make_reasoner("openai", base_url="http://127.0.0.1:9/v1", bogus=1)
    with pytest.raises(ConfigError, match="response_format"):
        make_reasoner("openai", base_url="http://127.0.0.1:9/v1", response_format="yaml")


def test_no_network_in_constructor() -> None:
    # Port 9 on loopback: nothing listens, and constructing must not try.
    r = make_reasoner("openai", base_url="http://127.0.0.1:9/v1", cache=False)
    assert r.usage.calls == 0
