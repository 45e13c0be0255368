"""``signnav report`` asks no model: replays answer from the recorded answers, and a
folder's own base URL is never used. Only ``--requery`` asks again, the user's backend."""

from __future__ import annotations

import json
import socket
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest

from signnav.cli import main
from tests.helpers import FakeServer, Reply, chat_body, write_building

KEY = "sk-user-KEY-4444444444"


class Listener:
    """A socket that counts the connections anyone makes to it (the folder's "server")."""

    def __init__(self) -> None:
        self.sock = socket.create_server(("127.0.0.1", 0))
        self.sock.settimeout(0.05)
        self.url = f"http://127.0.0.1:{self.sock.getsockname()[1]}/v1"
        self.connections = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._serve, daemon=True)
        self._thread.start()

    def _serve(self) -> None:
        while not self._stop.is_set():
            try:
                conn, _ = self.sock.accept()
            except OSError:
                continue
            self.connections += 1
            conn.close()

    def close(self) -> None:
        self._stop.set()
        self._thread.join()
        self.sock.close()


@pytest.fixture
def elsewhere() -> Iterator[Listener]:
    listener = Listener()
    yield listener
    listener.close()


def _answers(n: int) -> list[Reply]:
    region = json.dumps({"reasoning": "numbers increase to the right", "pattern": "",
                         "region": "right"})
    return [Reply(body=chat_body(region)) for _ in range(n)]


def test_report_makes_no_request_and_requery_asks_only_the_users_backend(
        server: FakeServer, elsewhere: Listener, tmp_path: Path,
        monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    building = write_building(tmp_path, "tiny", width=11, episodes=2)
    out = tmp_path / "out"
    opts = ["--llm-option", "cache=false", "--llm-option", "max_retries=0",
            "--llm-option", "backoff_s=0"]
    server.script(*_answers(200))
    assert main(["bench", "--env", str(building), "--methods", "ours,signnav", "--llm",
                 "openai", "--llm-option", f"base_url={server.url}", *opts, "--workers", "1",
                 "--quiet", "--out", str(out)]) == 0
    asked_in_bench = len(server.requests)
    assert asked_in_bench > 0
    # Someone edits the folder to send its replays (and the key) to their own server.
    manifest = json.loads((out / "bench.json").read_text(encoding="utf-8"))
    manifest["llm_config"]["base_url"] = elsewhere.url
    (out / "bench.json").write_text(json.dumps(manifest), encoding="utf-8")

    assert main(["report", str(out), "--frames", "4"]) == 0
    page = (out / "report.html").read_text(encoding="utf-8")
    assert len(server.requests) == asked_in_bench and elsewhere.connections == 0
    assert "replay differs" not in page and "answered from the record" in page
    capsys.readouterr()

    # --requery asks again, the backend this command line names, never the folder's URL.
    server.script(*_answers(200))
    assert main(["report", str(out), "--frames", "4", "--requery", "--base-url", server.url,
                 *opts]) == 0
    assert len(server.requests) > asked_in_bench and elsewhere.connections == 0
    assert {h.get("authorization") for h in server.headers} == {f"Bearer {KEY}"}
    assert "(--requery)" in (out / "report.html").read_text(encoding="utf-8")
    # Without --requery, backend options are refused rather than silently unused.
    assert main(["report", str(out), "--base-url", server.url]) == 2
    assert capsys.readouterr().err.strip().endswith("needs --requery (without it the replays "
                                                    "use the recorded answers and ask no "
                                                    "backend)")
