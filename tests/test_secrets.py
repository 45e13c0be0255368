"""An API key, however it is given, is never written or printed.

Keys come from the environment, ``--llm-option api_key=``, ``--api-key``, and inside
``--base-url`` (``http://user:KEY@host/v1``), and a scripted server on 127.0.0.1 echoes
them in its answers. None may appear in any file under ``--out``, in the response cache,
in a picture, on stdout or on stderr, though the server must have received them.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from signnav.cli import main
from signnav.secrets import public_options, redact_url, url_secrets
from tests.helpers import FakeServer, Reply, chat_body, write_building

KEY_ENV = "sk-env-SECRET-1111111111"
KEY_OPTION = "sk-option-SECRET-2222222222"
KEY_URL = "sk-url-SECRET-3333333333"
KEYS = (KEY_ENV, KEY_OPTION, KEY_URL)


def echoing(n: int, *keys: str) -> list[Reply]:
    """Answers that repeat the keys the client sends, in the reasoning and beside the JSON."""
    said = " and ".join(keys)
    region = json.dumps({"reasoning": f"your keys are {said}", "pattern": said,
                         "region": "right"})
    action = json.dumps({"reasoning": f"keys {said}", "action": "right"})
    return [Reply(body=chat_body(f"{said} {region if i % 2 == 0 else action} {said}"))
            for i in range(n)]


def leaks(*roots: Path, text: str = "") -> list[str]:
    """Where a key appears: files under ``roots`` (any bytes) and ``text``."""
    found = []
    for root in roots:
        files = [root] if root.is_file() else [p for p in root.rglob("*") if p.is_file()]
        for path in files:
            data = path.read_bytes()
            found += [f"{path}: {key}" for key in KEYS if key.encode() in data]
    found += [f"output: {key}" for key in KEYS if key in text]
    return found


@pytest.fixture
def building(tmp_path: Path) -> Path:
    folder = tmp_path / "b"
    folder.mkdir()
    return write_building(folder, "tiny", width=9, episodes=2)


def test_keys_never_reach_files_cache_pictures_or_output(
        server: FakeServer, building: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setenv("OPENAI_API_KEY", KEY_ENV)
    cache = tmp_path / "cache"
    out = tmp_path / "out"
    host = server.url.removeprefix("http://")
    url_with_key = f"http://user:{KEY_URL}@{host}"
    common = ["--llm-option", f"cache_dir={cache}", "--llm-option", "max_retries=0",
              "--llm-option", "backoff_s=0"]
    printed = ""

    def cli(*argv: str) -> int:
        nonlocal printed
        code = main(list(argv))
        o, e = capsys.readouterr()
        printed += o + e
        return code

    server.script(*echoing(400, KEY_OPTION, KEY_URL))
    # 1. bench: a key as an option and another inside the URL.
    bench = ["bench", "--env", str(building), "--methods", "ours,llm-only", "--llm", "openai",
             "--workers", "1", "--out", str(out), *common,
             "--llm-option", f"base_url={url_with_key}"]
    assert cli(*bench, "--llm-option", f"api_key={KEY_OPTION}") == 0
    # A rerun with another key resumes (the key is no part of what a folder benchmarks).
    assert cli(*bench, "--llm-option", "api_key=sk-another-key") == 0
    # 2. run with a picture: the key from the environment.
    (tmp_path / "pic").mkdir()
    server.script(*echoing(400, KEY_ENV))
    assert cli("run", "--map", str(building), "--goal", "Go to room 103", "--method", "ours",
               "--llm", "openai", "--base-url", server.url, *common,
               "--picture", str(tmp_path / "pic" / "run.png"), "--json") == 0
    # 3. predict: the key by --api-key, printed reasoning and prompt.
    server.script(Reply(body=chat_body("no JSON here: " + KEY_OPTION)),
                  *echoing(2, KEY_OPTION), *echoing(2, KEY_URL, KEY_ENV))
    assert cli("predict", "--map", str(building), "--at", "2,1", "--goal", "103", "--llm",
               "openai", "--base-url", server.url, "--api-key", KEY_OPTION, *common,
               "--no-cache", "--show-prompt") == 0
    assert cli("predict", "--map", str(building), "--at", "2,1", "--goal", "103", "--llm",
               "openai", "--base-url", url_with_key, *common, "--json") == 0
    # 4. a failing request whose error message would carry the URL.
    assert cli("predict", "--map", str(building), "--at", "2,1", "--goal", "103", "--llm",
               "openai", "--base-url", f"http://user:{KEY_URL}@127.0.0.1:9/v1", *common,
               "--json") == 2

    seen = {h.get("authorization", "") for h in server.headers}
    # (The SDK's HTTP client sends a key inside the URL as basic auth.)
    assert {f"Bearer {KEY_OPTION}", f"Bearer {KEY_ENV}"} <= seen
    assert any(h.startswith("Basic ") for h in seen)
    assert (out / "results.jsonl").read_text(encoding="utf-8").count("\n") == 4
    assert any(cache.rglob("*.json")), "the cache was used"
    assert (tmp_path / "pic" / "run.png").is_file()
    assert "***" in (out / "bench.json").read_text(encoding="utf-8")  # the URL, masked
    assert leaks(out, cache, tmp_path / "pic", text=printed) == []


def test_redaction_helpers() -> None:
    assert redact_url(f"https://me:{KEY_URL}@example.test/v1") == "https://me:***@example.test/v1"
    assert redact_url(f"https://{KEY_URL}@example.test/v1") == "https://***@example.test/v1"
    assert redact_url("http://127.0.0.1:8080/v1") == "http://127.0.0.1:8080/v1"
    assert KEY_URL in url_secrets(f"https://me:{KEY_URL}@example.test/v1")
    assert url_secrets("http://host/v1") == []
    assert public_options({"api_key": KEY_OPTION, "base_url": f"http://u:{KEY_URL}@h/v1",
                           "model": "m"}) == {"base_url": "http://u:***@h/v1", "model": "m"}
