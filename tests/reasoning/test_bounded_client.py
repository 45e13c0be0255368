"""The model client against a hostile server (issue 28 item 2): every reply is read
within a size cap, a total deadline, decompression limits and a nesting limit, and every
field is validated at the edge; what fails is one line and a counted fallback.

The server (tests/reasoning/hostile_server.py) writes raw bytes: trickled headers and
bodies, 1.5 GB bodies, gzip bombs, deep nesting, malformed usage, echoed keys and
redirects. In-process cases check the answer and the counters; the CLI cases run
``signnav predict`` in a subprocess under a 1 GB address-space cap and a deadline, and
check its exit status and its one line on stderr.
"""

from __future__ import annotations

import json
import time
import urllib.parse
from collections.abc import Iterator
from pathlib import Path

import pytest

from signnav.agent.memory import Snapshot
from signnav.errors import ReasonerError
from signnav.reasoning import make_reasoner
from signnav.reasoning.chat import completion_of
from signnav.reasoning.openai_compat import OpenAIReasoner
from signnav.reasoning.schema import MAX_ANSWER_CHARS, RegionAnswer, parse_answer
from tests.helpers import bounded, one_line
from tests.helpers import cli_in_time as cli

from . import hostile_server as hs

KEY = "sk-hostile-SECRET-0123456789abcdef"
DATA = Path(__file__).resolve().parents[1] / "data" / "reasoning"
SPOT = DATA / "spot-45.yaml"
SLACK_S = 2.0  # what a loaded CI machine may add to a deadline (a hang adds far more)


@pytest.fixture
def hostile() -> Iterator[hs.HostileServer]:
    yield from hs.serve()


@pytest.fixture
def other() -> Iterator[hs.HostileServer]:
    yield from hs.serve()


def make(server: hs.HostileServer, **kw: object) -> OpenAIReasoner:
    opts: dict[str, object] = {"base_url": server.url, "api_key": KEY, "model": "m",
                               "cache": False, "timeout_s": 1.0, "max_retries": 0,
                               "max_invalid": 0, "backoff_s": 0.0}
    opts.update(kw)
    r = make_reasoner("openai", **opts)
    assert isinstance(r, OpenAIReasoner)
    r._sdk()  # the SDK imported and its client made: timings below are the requests'
    return r


def ask(r: OpenAIReasoner, view: Snapshot) -> str:
    return r.predict_region(view, "621").region


# -- a total deadline, not a timeout per read ------------------------------------------------
@pytest.mark.parametrize("behaviour", [hs.trickle_headers, hs.trickle_body],
                         ids=["headers", "body"])
def test_a_trickling_server_ends_at_the_deadline(behaviour: hs.Behaviour,
                                                 hostile: hs.HostileServer,
                                                 spot_view: Snapshot) -> None:
    hostile.script(behaviour(0.2))  # a byte every 0.2 s: no read ever waits 1 s
    r = make(hostile, timeout_s=1.0)
    t0 = time.monotonic()
    with pytest.raises(ReasonerError, match="no complete reply within the 1 s deadline"):
        ask(r, spot_view)
    assert time.monotonic() - t0 < 1.0 + SLACK_S
    assert r.usage.failures == 1


def test_retries_of_a_trickle_end_within_their_deadlines(hostile: hs.HostileServer,
                                                         spot_view: Snapshot) -> None:
    hostile.script(*(hs.trickle_body(0.2) for _ in range(3)))
    r = make(hostile, timeout_s=0.8, max_retries=2, backoff_s=0.05)
    t0 = time.monotonic()
    with pytest.raises(ReasonerError, match="gave up after 3 requests"):
        ask(r, spot_view)
    assert time.monotonic() - t0 < 3 * 0.8 + 0.15 + SLACK_S  # (1 + retries) deadlines


# -- size caps, on the wire and decompressed -------------------------------------------------
@pytest.mark.parametrize(("behaviour", "needle"), [
    (lambda: hs.huge(), "the reply is larger than 2,000,000 bytes"),
    (lambda: hs.huge(claim=False), "the reply is larger than 2,000,000 bytes"),
    (lambda: hs.bomb(50_000_000), "decompresses to more than 2,000,000 bytes"),
    (lambda: hs.bomb(50_000_000, "deflate"), "decompresses to more than 2,000,000 bytes"),
    (lambda: hs.reply(b"\x00" * 100, Content_Encoding="br"), "encoded as 'br'"),
    (lambda: hs.reply(b"not gzip at all", Content_Encoding="gzip"), "compressed body is broken"),
    (lambda: hs.reply(b'{"choices": ' + b"[" * 100_000 + b"]" * 100_000 + b"}"),
     "the reply nests 100001 levels deep"),
])
def test_a_reply_past_a_bound_is_one_line_and_a_counted_failure(
        behaviour: object, needle: str, hostile: hs.HostileServer,
        spot_view: Snapshot) -> None:
    hostile.script(behaviour())  # type: ignore[operator]
    r = make(hostile)
    with pytest.raises(ReasonerError, match=needle) as caught:
        ask(r, spot_view)
    assert "\n" not in str(caught.value)
    assert (r.usage.calls, r.usage.failures) == (1, 1)


def test_max_response_bytes_is_an_option(hostile: hs.HostileServer,
                                         spot_view: Snapshot) -> None:
    hostile.script(hs.reply(hs.chat(hs.GOOD + " " * 5000)))
    with pytest.raises(ReasonerError, match="larger than 4,000 bytes"):
        ask(make(hostile, max_response_bytes=4000), spot_view)
    hostile.script(hs.gzipped(hs.chat(hs.GOOD + " " * 5000)))
    assert ask(make(hostile, max_response_bytes=8000), spot_view) == "up"


def test_a_gzipped_reply_within_the_cap_is_read(hostile: hs.HostileServer,
                                                spot_view: Snapshot) -> None:
    hostile.script(hs.gzipped(hs.chat(hs.GOOD, {"prompt_tokens": 5, "completion_tokens": 3})))
    r = make(hostile)
    assert ask(r, spot_view) == "up"
    assert (r.usage.prompt_tokens, r.usage.completion_tokens) == (5, 3)
    assert hostile.requests[0]["accept-encoding"] == "gzip, deflate"


# -- nesting and size of the answer itself ---------------------------------------------------
@pytest.mark.parametrize("answer", [
    '{"a": ' * 250_000,  # 1.5 MB of unclosed objects, under the body cap
    "[" * 300_000 + '{"region": "up"}' + "]" * 300_000,
    '{"region": "up", "x": ' + "[" * 5000 + "]" * 5000 + "}",
])
def test_a_deeply_nested_answer_costs_no_time(answer: str) -> None:
    t0 = time.perf_counter()
    try:
        parse_answer(answer, RegionAnswer)
    except ValueError as exc:  # AnswerError
        assert "\n" not in str(exc)
    assert time.perf_counter() - t0 < 1.0


def test_an_answer_past_its_cap_is_refused_at_once() -> None:
    with pytest.raises(ValueError, match=f"signnav reads at most {MAX_ANSWER_CHARS}"):
        parse_answer(hs.GOOD + " " * MAX_ANSWER_CHARS, RegionAnswer)


def test_a_nested_answer_from_the_server_is_a_counted_failure(hostile: hs.HostileServer,
                                                              spot_view: Snapshot) -> None:
    hostile.script(hs.reply(hs.chat('{"a": ' * 200_000)))
    r = make(hostile)
    t0 = time.monotonic()
    with pytest.raises(ReasonerError, match="no valid answer after 1 tries"):
        ask(r, spot_view)
    assert time.monotonic() - t0 < 1.0 + SLACK_S


# -- every field validated at the edge ---------------------------------------------------------
@pytest.mark.parametrize("usage", ['"12"', "[1, 2]", "1e400", "NaN", "-5", "1e30",
                                   '{"prompt_tokens": "7", "completion_tokens": 3}',
                                   '{"prompt_tokens": 1e400}', '{"prompt_tokens": [1]}',
                                   '{"prompt_tokens": -1}', '{"prompt_tokens": true}',
                                   '{"completion_tokens": 1.5}'])
def test_malformed_usage_keeps_the_answer_and_is_counted(usage: str,
                                                         hostile: hs.HostileServer,
                                                         spot_view: Snapshot) -> None:
    hostile.script(hs.reply(hs.chat(hs.GOOD, raw_usage=usage)))
    r = make(hostile)
    assert ask(r, spot_view) == "up"
    assert (r.usage.prompt_tokens, r.usage.completion_tokens) == (0, 0)
    assert r.usage.unreadable_usage == 1
    assert r.usage.failures == 0


@pytest.mark.parametrize(("body", "needle"), [
    (b'{"choices": []}', "choices: List should have at least 1 item"),
    (b'{"choices": [{"message": {"content": 5}}]}', "choices.0.message.content"),
    (b'{"nothing": true}', "choices: Field required"),
    (b"<html>busy</html>", "Invalid JSON"),
    (b'[1, 2, 3]', "not a chat completion"),
])
def test_a_reply_that_is_no_chat_completion(body: bytes, needle: str,
                                            hostile: hs.HostileServer,
                                            spot_view: Snapshot) -> None:
    hostile.script(hs.reply(body))
    r = make(hostile)
    with pytest.raises(ReasonerError, match="not a chat completion") as caught:
        ask(r, spot_view)
    assert needle in str(caught.value)


def test_completion_of_validates_an_in_process_reply_too() -> None:
    got = completion_of({"choices": [{"message": {"content": "x"}}],
                         "usage": {"prompt_tokens": "lots"}})
    assert (got.text, got.prompt_tokens, got.problem) == ("x", 0, "")
    assert "usage.prompt_tokens" in got.usage_problem
    parts = completion_of({"choices": [{"message": {"content": [
        {"type": "text", "text": "a"}, {"type": "image", "text": "no"},
        {"type": "text", "text": "b"}]}}]})
    assert parts.text == "ab"
    assert completion_of({"choices": "x"}).problem.startswith("the server's reply is not")


# -- keys: echoed in every form, never shown; never sent where the user did not send them ----
def _escaped(text: str) -> str:
    return "".join(f"\\u{ord(c):04x}" for c in text)


@pytest.mark.parametrize("form", ["plain", "json-escaped", "url-encoded", "html", "mixed"])
def test_a_key_the_server_echoes_is_masked_however_it_is_written(
        form: str, hostile: hs.HostileServer, spot_view: Snapshot) -> None:
    written = {"plain": KEY, "json-escaped": _escaped(KEY),
               "url-encoded": "".join(f"%{ord(c):02X}" for c in KEY),
               "html": "".join(f"&#{ord(c)};" for c in KEY),
               "mixed": KEY[:5] + _escaped(KEY[5:9]) + urllib.parse.quote(KEY[9:], safe="")
               .replace("-", "%2D")}[form]
    # JSON inside the answer: "\\u0073" in the body is "\u0073" in the answer text, and
    # the key itself only once the answer is parsed.
    answer = json.dumps({"reasoning": f"your key is {written}", "pattern": written,
                         "region": "up"})
    hostile.script(hs.reply(hs.chat(answer)))
    pred = make(hostile).predict_region(spot_view, "621")
    assert KEY not in pred.reasoning + pred.pattern
    assert "***" in pred.reasoning


def test_a_key_echoed_in_an_error_body_is_masked(hostile: hs.HostileServer,
                                                 spot_view: Snapshot) -> None:
    hostile.script(hs.reply(json.dumps({"error": {"message": f"bad key {KEY} "
                                                             f"{_escaped(KEY)}"}}).encode(),
                            401))
    with pytest.raises(ReasonerError) as caught:
        ask(make(hostile), spot_view)
    assert "HTTP 401" in str(caught.value)
    assert KEY not in str(caught.value) and "\\u0073" not in str(caught.value)


def test_a_redirect_is_not_followed_and_the_key_goes_nowhere_else(
        hostile: hs.HostileServer, other: hs.HostileServer, spot_view: Snapshot) -> None:
    hostile.script(hs.reply(b"", 307, Location=f"{other.url}/chat/completions"))
    other.script(hs.reply(hs.chat(hs.GOOD)))
    with pytest.raises(ReasonerError, match=r"HTTP 307: the server redirects to .*; signnav "
                                            r"follows no redirect"):
        ask(make(hostile), spot_view)
    assert other.requests == []
    assert hostile.authorizations == [f"Bearer {KEY}"]


# -- URLs checked where they enter -------------------------------------------------------------
@pytest.mark.parametrize(("url", "needle"), [
    ("http://[::1", "is not a URL"),
    ("http://host:99999/v1", "is not a URL"),
    ("http://host:port/v1", "is not a URL"),
    ("ftp://host/v1", "is not an http:// or https:// URL with a host"),
    ("http:///v1", "is not an http:// or https:// URL with a host"),
    ("localhost:8080", "is not an http:// or https:// URL with a host"),
    ("http://user:sk-pass-SECRET-99@[::1", "is not a URL"),
])
@pytest.mark.parametrize("how", ["--base-url", "--llm-option", "OPENAI_BASE_URL",
                                 "SIGNNAV_OPENAI_BASE_URL"])
def test_a_url_that_does_not_parse_is_one_line_naming_where_it_came_from(
        url: str, needle: str, how: str, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    argv = ["predict", "--map", str(SPOT), "--at", "15,20", "--goal", "621", "--llm", "openai",
            "--no-cache"]
    if how == "--base-url":
        argv += ["--base-url", url]
    elif how == "--llm-option":
        argv += ["--llm-option", f"base_url={url}"]
    else:
        monkeypatch.setenv(how, url)
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    line = one_line(cli(capsys, *argv), needle=needle)
    assert (f"${how}" if how.isupper() else "option 'base_url'") in line
    assert "sk-pass-SECRET-99" not in line


# -- the CLI, bounded: exit 2, one line, within the deadline and a gigabyte ------------------
@pytest.mark.parametrize(("behaviour", "needle"), [
    (lambda: hs.trickle_headers(0.2), "no complete reply within the 2 s deadline"),
    (lambda: hs.trickle_body(0.2), "no complete reply within the 2 s deadline"),
    (lambda: hs.huge(), "larger than 2,000,000 bytes"),
    (lambda: hs.reply(b'{"choices": ' + b"[" * 1_200_000 + b"]" * 1_200_000 + b"}"),
     "larger than 2,000,000 bytes"),
    (lambda: hs.reply(b'{"choices": ' + b"[" * 200_000 + b"]" * 200_000 + b"}"),
     "nests 200001 levels deep"),
    (lambda: hs.reply(hs.chat('{"a": ' * 300_000)), "no valid answer"),
])
def test_predict_against_a_hostile_server_is_bounded(behaviour: object,
                                                     needle: str,
                                                     hostile: hs.HostileServer) -> None:
    hostile.script(behaviour())  # type: ignore[operator]
    ran = bounded("predict", "--map", str(SPOT), "--at", "15,20", "--goal", "621", "--llm",
                  "openai", "--base-url", hostile.url, "--no-cache", "--llm-option",
                  "timeout_s=2", "--llm-option", "max_retries=0", "--llm-option",
                  "max_invalid=0", env={"OPENAI_API_KEY": KEY}, seconds=30)
    one_line(ran, needle=needle)
    assert KEY not in ran.out + ran.err


@pytest.mark.slow
@pytest.mark.parametrize("encoding", ["gzip", "deflate"])
def test_a_2_6_gb_bomb_ends_within_a_gigabyte(encoding: str,
                                             hostile: hs.HostileServer) -> None:
    hostile.script(hs.bomb(2_600_000_000, encoding))
    ran = bounded("predict", "--map", str(SPOT), "--at", "15,20", "--goal", "621", "--llm",
                  "openai", "--base-url", hostile.url, "--no-cache", "--llm-option",
                  "max_retries=0", "--llm-option", "max_invalid=0",
                  env={"OPENAI_API_KEY": KEY}, seconds=60)
    one_line(ran, needle="decompresses to more than 2,000,000 bytes")
