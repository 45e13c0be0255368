"""Secrets passed every way, found nowhere (issue 28 item 1).

Each way a key or a password reaches signnav (the environment, ``--api-key``,
``--llm-option api_key=``, an inline ``--llm openai:api_key=`` spec, ``user:pass@`` in a
URL given by flag, option or variable, a robot config's options, spec and URL), with a
server that echoes it back plain, JSON-escaped, URL-encoded and in error bodies, through
every command that writes or prints (bench, report, run with pictures, predict,
reasoning score, deploy with its log and picture, and their error paths). Afterwards no
secret is in any file written, on stdout or on stderr, in any of those forms; and no
key reached a server the user did not name: a results folder or a robot config that
names another server makes it get no key at all.
"""

from __future__ import annotations

import json
import re
import urllib.parse
from pathlib import Path

import pytest

from signnav.cli import main
from signnav.secrets import NO_KEY, Redactor, argv_secrets, public_spec
from tests.helpers import FakeServer, Reply, chat_body, one_line, write_building
from tests.helpers import cli_in_time as cli

EXAMPLE = Path(__file__).parents[2] / "examples" / "robot-small-h-shape.yaml"
DATA = Path(__file__).resolve().parents[1] / "data" / "reasoning"

# One secret per way in; each long, distinct, and easy to find in any form.
WAYS = {
    "env OPENAI_API_KEY": "sk-envA-SECRET-1111111111",
    "env SIGNNAV_OPENAI_API_KEY": "sk-envB-SECRET-2222222222",
    "--api-key": "sk-flag-SECRET-3333333333",
    "--llm-option api_key": "sk-option-SECRET-4444444444",
    "--llm openai:api_key": "sk-inline-SECRET-5555555555",
    "--base-url user:pass@": "pw-flagurl-SECRET-6666666666",
    "--llm-option base_url user:pass@": "pw-optionurl-SECRET-7777777777",
    "env OPENAI_BASE_URL user:pass@": "pw-envurl-SECRET-8888888888",
    "robot llm_options.api_key": "sk-robot-SECRET-9999999999",
    "robot llm spec api_key": "sk-robotspec-SECRET-0000000000",
    "robot base_url user:pass@": "pw-roboturl-SECRET-1212121212",
    "url-encoded password": "pw@enc:SECRET-1313131313",
}
SECRETS = tuple(WAYS.values())


def forms(secret: str) -> list[str]:
    """A secret as it may be written: plain, JSON-escaped, URL-encoded, HTML-escaped."""
    return [secret, "".join(f"\\u{ord(c):04x}" for c in secret),
            urllib.parse.quote(secret, safe=""),
            "".join(f"%{ord(c):02X}" for c in secret),
            "".join(f"&#{ord(c)};" for c in secret)]


def found_in(text: str) -> list[str]:
    """Which secrets ``text`` holds, in any form (or a telling piece of one)."""
    hits = []
    for way, secret in WAYS.items():
        core = secret.split("SECRET-")[1]  # the digits: a cut or re-encoded key shows them
        if any(f.lower() in text.lower() for f in forms(secret)) or \
                re.search(rf"SECRET-{core[:6]}", text):
            hits.append(way)
    return hits


def leaks(root: Path, printed: str) -> list[str]:
    out = [f"printed: {w}" for w in found_in(printed)]
    for path in sorted(p for p in root.rglob("*") if p.is_file()):
        text = path.read_bytes().decode("latin-1")
        out += [f"{path.relative_to(root)}: {w}" for w in found_in(text)]
    return out


def _say(got: list[str], i: int) -> dict[str, object]:
    said = " ".join(f for s in got if s for f in forms(s))
    region = json.dumps({"reasoning": f"keys: {said}", "pattern": said, "region": "right"})
    action = json.dumps({"reasoning": f"keys: {said}", "action": "right"})
    return chat_body(f"{said} {region if i % 2 == 0 else action} {said}")


def echoing(n: int) -> list[Reply]:
    """Answers that say back what each request carried (its key, or its basic auth's
    user and password), in every form, inside and beside the JSON."""
    return [Reply(echo=lambda got, i=i: _say(got, i)) for i in range(n)]


class Printed:
    def __init__(self, capsys: pytest.CaptureFixture[str]) -> None:
        self.capsys = capsys
        self.text = ""
        self.codes: list[int] = []

    def __call__(self, *argv: str) -> int:
        code = main(list(argv))
        out, err = self.capsys.readouterr()
        self.text += out + err
        self.codes.append(code)
        return code


def _robot_config(folder: Path, server: FakeServer, secret_way: str) -> Path:
    """A robot config holding a secret the way named; its log goes to ``folder``."""
    host = server.url.removeprefix("http://")
    options = {"robot llm_options.api_key": f"{{api_key: {WAYS[secret_way]}, "
                                            f"base_url: '{server.url}'}}",
               "robot llm spec api_key": f"{{base_url: '{server.url}'}}",
               "robot base_url user:pass@":
                   f"{{base_url: 'http://u:{WAYS[secret_way]}@{host}'}}"}[secret_way]
    llm = f"openai:api_key={WAYS[secret_way]}" if secret_way == "robot llm spec api_key" \
        else "openai"
    text = EXAMPLE.read_text(encoding="utf-8").replace(
        "  llm: rules                    # any reasoner (rules, openai, llamacpp)",
        f"  llm: '{llm}'\n  llm_options: {options}").replace(
        "log: deploy-small-h-shape.jsonl", f"log: '{folder / 'deploy.jsonl'}'")
    inputs = folder.parent / "inputs"  # the config is an input: it holds the secret
    inputs.mkdir(exist_ok=True)
    path = inputs / f"robot-{len(list(inputs.iterdir()))}.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_every_way_in_every_command_leaks_nothing(
        server: FakeServer, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    root = tmp_path / "written"
    root.mkdir()
    building = write_building(root, "tiny", width=9, episodes=2)
    host = server.url.removeprefix("http://")
    cache = root / "cache"
    common = ["--llm-option", f"cache_dir={cache}", "--llm-option", "max_retries=0",
              "--llm-option", "backoff_s=0"]
    monkeypatch.setenv("OPENAI_API_KEY", WAYS["env OPENAI_API_KEY"])
    monkeypatch.setenv("SIGNNAV_OPENAI_API_KEY", WAYS["env SIGNNAV_OPENAI_API_KEY"])
    run = Printed(capsys)
    server.script(*echoing(2000))

    # bench, with the key inline in the spec and a password in the URL option.
    url_opt = f"http://u:{WAYS['--llm-option base_url user:pass@']}@{host}"
    bench = ["bench", "--env", str(building), "--methods", "ours,llm-only", "--workers", "1",
             "--out", str(root / "out"), *common]
    assert run(*bench, "--llm", f"openai:api_key={WAYS['--llm openai:api_key']}",
               "--llm-option", f"base_url={url_opt}") == 0
    # The same folder with another --llm: the error names the spec without its key.
    assert run(*bench, "--llm", f"openai:api_key={WAYS['--llm openai:api_key']}:model=other",
               "--llm-option", f"base_url={url_opt}") == 2
    # report (with its replays) and bench-report of that folder.
    assert run("report", str(root / "out")) == 0
    assert run("bench-report", str(root / "out")) == 0
    # run with a picture and an animation: the key by option, a password in --base-url.
    url_flag = f"http://u:{WAYS['--base-url user:pass@']}@{host}"
    assert run("run", "--map", str(building), "--goal", "Go to room 103", "--method", "ours",
               "--llm", "openai", "--base-url", url_flag, "--llm-option",
               f"api_key={WAYS['--llm-option api_key']}", *common, "--json",
               "--picture", str(root / "run.png"), "--animation", str(root / "run.gif")) == 0
    # predict: --api-key, --show-prompt; then a URL-encoded password from the environment.
    assert run("predict", "--map", str(building), "--at", "2,1", "--goal", "103", "--llm",
               "openai", "--base-url", server.url, "--api-key", WAYS["--api-key"], *common,
               "--no-cache", "--show-prompt") == 0
    enc = urllib.parse.quote(WAYS["url-encoded password"], safe="")
    monkeypatch.setenv("OPENAI_BASE_URL",
                       f"http://u:{WAYS['env OPENAI_BASE_URL user:pass@']}@{host}/v1")
    assert run("predict", "--map", str(building), "--at", "2,1", "--goal", "103", "--llm",
               "openai", "--base-url", f"http://u:{enc}@{host}", *common, "--json") == 0
    assert run("predict", "--map", str(building), "--at", "2,1", "--goal", "103", "--llm",
               "openai", *common, "--json") == 0
    monkeypatch.delenv("OPENAI_BASE_URL")
    # reasoning score.
    assert run("reasoning", "score", str(DATA / "l-shape.yaml"), "--llm", "openai",
               "--base-url", server.url, *common, "--json") == 0
    # deploy, with a key, a spec key and a URL password in three robot configs.
    for way in ("robot llm_options.api_key", "robot llm spec api_key",
                "robot base_url user:pass@"):
        config = _robot_config(root, server, way)
        assert run("deploy", "--config", str(config), "--goal", "Go to room 10", "--json",
                   "--picture", str(root / f"deploy-{way.split()[1]}.png"),
                   "--log", str(root / f"deploy-{way.split()[1]}.jsonl")) == 0, way
    # Errors that would carry a key: a malformed inline spec, an unreachable server, a
    # server that says the key back in its error.
    assert run("run", "--map", str(building), "--goal", "103", "--method", "ours", "--llm",
               f"openai:api_key={WAYS['--llm openai:api_key']}:oops") == 2
    assert run("predict", "--map", str(building), "--at", "2,1", "--goal", "103", "--llm",
               "openai", "--base-url",
               f"http://u:{WAYS['--base-url user:pass@']}@127.0.0.1:9/v1",
               "--api-key", WAYS["--api-key"], *common, "--no-cache") == 2
    server.script(Reply(401, echo=lambda got: {"error": {"message": " ".join(
        f for s in got for f in forms(s))}}))
    assert run("predict", "--map", str(building), "--at", "2,1", "--goal", "103", "--llm",
               "openai", "--base-url", server.url, *common, "--no-cache") == 2

    assert run.codes.count(2) == 4
    assert (root / "out" / "report.html").is_file() and (root / "run.gif").is_file()
    assert any(cache.rglob("*.json")), "the cache was used"
    sent = {h.get("authorization", "") for h in server.headers}
    assert f"Bearer {WAYS['--api-key']}" in sent  # the keys did go where they were sent
    assert leaks(root, run.text) == []


def test_a_results_folder_naming_another_server_gets_no_key(
        server: FakeServer, other_server: FakeServer, tmp_path: Path,
        monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    """Issue 28's first case: a colleague's bench.json points at their server B."""
    key = WAYS["env OPENAI_API_KEY"]
    monkeypatch.setenv("OPENAI_API_KEY", key)
    building = write_building(tmp_path, "tiny", width=9, episodes=2)
    out = tmp_path / "out"
    server.script(*echoing(400))
    run = Printed(capsys)
    assert run("bench", "--env", str(building), "--methods", "ours", "--workers", "1",
               "--llm", "openai", "--llm-option", f"base_url={server.url}", "--llm-option",
               "cache=false", "--llm-option", "max_retries=0", "--out", str(out)) == 0
    manifest = json.loads((out / "bench.json").read_text(encoding="utf-8"))
    manifest["llm_config"]["base_url"] = other_server.url
    (out / "bench.json").write_text(json.dumps(manifest), encoding="utf-8")
    other_server.script(*echoing(400))
    run("report", str(out))
    assert f"Bearer {key}" not in {h.get("authorization", "") for h in other_server.headers}
    assert all(h.get("authorization") == f"Bearer {NO_KEY}" for h in other_server.headers)
    assert leaks(tmp_path, run.text) == []


def test_a_robot_config_naming_a_server_gets_no_key_from_the_environment(
        server: FakeServer, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.chdir(tmp_path)  # deploy logs where it is run
    key = WAYS["env OPENAI_API_KEY"]
    monkeypatch.setenv("OPENAI_API_KEY", key)
    text = EXAMPLE.read_text(encoding="utf-8").replace(
        "  llm: rules                    # any reasoner (rules, openai, llamacpp)",
        f"  llm: openai\n  llm_options: {{base_url: '{server.url}', cache: false, "
        "max_retries: 0}").replace("log: deploy-small-h-shape.jsonl", "log: deploy.jsonl")
    config = tmp_path / "robot.yaml"
    config.write_text(text, encoding="utf-8")
    server.script(*echoing(400))
    assert main(["deploy", "--config", str(config), "--goal", "Go to room 10"]) == 0
    assert server.headers and all(h.get("authorization") == f"Bearer {NO_KEY}"
                                  for h in server.headers)
    # Named by the user (the environment), the same server gets the key.
    server.headers.clear()
    config.write_text(text.replace(f"base_url: '{server.url}', ", ""), encoding="utf-8")
    monkeypatch.setenv("SIGNNAV_OPENAI_BASE_URL", server.url)
    server.script(*echoing(400))
    assert main(["deploy", "--config", str(config), "--goal", "Go to room 10"]) == 0
    assert {h.get("authorization") for h in server.headers} == {f"Bearer {key}"}
    capsys.readouterr()


def test_a_server_that_wants_a_key_it_was_not_sent_says_what_to_do(
        server: FakeServer, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    for name in ("OPENAI_API_KEY", "SIGNNAV_OPENAI_API_KEY"):
        monkeypatch.delenv(name, raising=False)
    building = write_building(tmp_path, "tiny", width=9, episodes=2)
    server.script(Reply(401, {"error": {"message": "a key is needed"}}))
    ran = cli(capsys, "predict", "--map", str(building), "--at", "2,1", "--goal", "103",
              "--llm", "openai", "--base-url", server.url, "--no-cache")
    one_line(ran, needle="HTTP 401")
    assert "signnav sent it no key: set OPENAI_API_KEY, and name the server yourself" \
        in ran.err
    assert server.headers[0]["authorization"] == f"Bearer {NO_KEY}"


# -- the pieces ----------------------------------------------------------------------------
@pytest.mark.parametrize("secret", SECRETS)
def test_the_redactor_finds_a_secret_in_every_form(secret: str) -> None:
    redact = Redactor([secret])
    for form in forms(secret):
        assert redact(f"before {form} after") == "before *** after", form
    mixed = secret[:4] + "".join(f"\\u{ord(c):04x}" for c in secret[4:8]) + \
        "".join(f"%{ord(c):02x}" for c in secret[8:])
    assert redact(mixed) == "***"


def test_the_redactor_leaves_other_text_and_short_values_alone() -> None:
    redact = Redactor(["abc", NO_KEY, "sk-real-SECRET-12345"])
    assert redact("abc sk-no-key-needed") == "abc sk-no-key-needed"
    assert not Redactor([])


@pytest.mark.parametrize(("spec", "shown"), [
    ("openai:api_key=sk-x-SECRET-1:model=m", "openai:model=m"),
    ("openai:model=m:api-key=sk-x-SECRET-1", "openai:model=m"),
    ("openai:base_url=http://u:pw-SECRET-2@h:8080/v1", "openai:base_url=http://***@h:8080/v1"),
    ("openai:api_key=sk-x-SECRET-1:oops", "openai:oops"),
    ("rules", "rules"),
])
def test_a_spec_is_shown_without_its_secrets(spec: str, shown: str) -> None:
    assert public_spec(spec) == shown


def test_argv_secrets_finds_keys_however_given() -> None:
    argv = ["--api-key", "sk-a-SECRET-1", "--api-key=sk-b-SECRET-2", "--llm-option",
            "api_key=sk-c-SECRET-3", "--llm", "openai:api_key=sk-d-SECRET-4:model=m",
            "--base-url", "http://u:pw-e-SECRET-5@h/v1"]
    found = set(argv_secrets(argv))
    assert {"sk-a-SECRET-1", "sk-b-SECRET-2", "sk-c-SECRET-3", "sk-d-SECRET-4",
            "pw-e-SECRET-5"} <= found


def test_a_malformed_spec_error_holds_no_key(capsys: pytest.CaptureFixture[str],
                                             tmp_path: Path) -> None:
    building = write_building(tmp_path, "tiny", width=9, episodes=2)
    ran = cli(capsys, "run", "--map", str(building), "--goal", "103", "--method", "ours",
              "--llm", "openai:api_key=sk-x-SECRET-777777:base_url=http://h:80/v1")
    line = one_line(ran, needle="must be KEY=VALUE")
    assert "SECRET" not in line


def test_the_deploy_log_holds_the_config_without_its_secrets(server: FakeServer,
                                                             tmp_path: Path) -> None:
    config = _robot_config(tmp_path, server, "robot llm_options.api_key")
    from signnav.robot.config import load_config

    public = load_config(config).public()
    assert "api_key" not in public["policy"]["llm_options"]
    assert found_in(json.dumps(public)) == []
