"""Regression tests of issue 13's classes: each failed before its fix.

Classes 1 (secrets) and 2 (Ctrl-C, killed workers) and 8 (resume with changed inputs)
have their own files: tests/reasoning/test_secrets.py, tests/evaluation/test_bench_faults.py.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
import pytest
from PIL import Image

from signnav.cli import main
from signnav.errors import ConfigError, EpisodeFormatError, MapFormatError, ReasonerError
from signnav.evaluation.suite import check_episodes
from signnav.options import build_config
from signnav.policies import make_policy
from signnav.policies.base import split_method
from signnav.reasoning import make_reasoner
from signnav.text.rooms import parse_room
from signnav.world.env import NavEnv
from signnav.world.episodes import Episode, EpisodeSet, load_episodes
from signnav.world.mapfile import load_map, loads_map
from signnav.world.nav2 import load_nav2
from signnav.world.observation import MAX_VIEW, fit_view

DATA = Path(__file__).resolve().parents[1] / "data"
MAP = DATA / "maps" / "corridor.yaml"


def cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def one_error(code: int, err: str) -> str:
    assert code == 2, err
    assert err.count("\n") == 1 and err.startswith("signnav: error: "), err
    return err


# -- 3. input that is not UTF-8 -----------------------------------------------------------
def test_a_map_that_is_not_utf8_is_one_line(tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "latin1.yaml"
    bad.write_bytes(MAP.read_bytes().replace(b"Small corridor", "Flur für".encode("latin-1")))
    with pytest.raises(MapFormatError, match=r"latin1.yaml:2: map file is not UTF-8 text"):
        load_map(bad)
    for argv in (["map", "check", str(bad)], ["run", "--map", str(bad), "--goal", "103"]):
        assert "not UTF-8" in one_error(*cli(capsys, *argv)[::2])


def test_a_seen_file_and_an_episodes_file_that_are_not_utf8(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    seen = tmp_path / "seen.txt"
    seen.write_bytes(b"\xff\xfe?????????\n")
    err = one_error(*cli(capsys, "predict", "--map", str(MAP), "--at", "1,1", "--goal", "103",
                         "--seen", str(seen))[::2])
    assert "seen.txt:1: the seen file is not UTF-8" in err
    episodes = tmp_path / "e.episodes.yaml"
    episodes.write_bytes(b"format: signnav-episodes/1\nepisodes: [\x81]\n")
    with pytest.raises(EpisodeFormatError, match="not UTF-8"):
        load_episodes(episodes)


def test_yaml_nested_too_deeply_is_a_map_error() -> None:
    with pytest.raises(MapFormatError, match="nest"):  # libyaml: "maximum nesting depth"
        loads_map("format: signnav-map/1\nmeta: " + "[" * 20000 + "]" * 20000 + "\n")


# -- 4. options ---------------------------------------------------------------------------
@dataclass(frozen=True, slots=True, kw_only=True)
class _Example:
    rate: float = 0.5
    count: int = 1
    on: bool = False
    mode: Literal["a", "b"] = "a"
    name: str | None = None


def test_build_config_converts_and_checks_every_field_type() -> None:
    got = build_config(_Example, {"rate": "0.25", "count": "3", "on": "true", "mode": "b",
                                  "name": "none"}, "x")
    assert got == _Example(rate=0.25, count=3, on=True, mode="b", name=None)
    assert build_config(_Example, {"count": 2.0, "name": 7}, "x") == _Example(count=2, name="7")
    for options, needle in [({"rate": "abc"}, "option 'rate' of x must be a number, got 'abc'"),
                            ({"rate": "nan"}, "must be a number"),
                            ({"count": "1.5"}, "must be a whole number"),
                            ({"count": True}, "must be a whole number"),
                            ({"on": "maybe"}, "must be true or false"),
                            ({"mode": "c"}, "must be one of a, b"),
                            ({"bogus": 1}, "unknown option 'bogus' for x; valid: count, mode")]:
        with pytest.raises(ConfigError, match=needle.replace("(", r"\(")):
            build_config(_Example, options, "x")


@pytest.mark.parametrize(("spec", "needle"), [
    ("ours:alpha=abc", "option 'alpha' of method 'ours' must be a number"),
    ("ours:steps_per_query=abc", "option 'steps_per_query' of method 'ours' must be a whole"),
    ("ours:query=sometimes", "must be one of every-step, on-new-information"),
    ("ours:alpha=2", "alpha must be in (0, 1)"),
    ("frontier:x=1", "unknown option 'x' for method 'frontier'; valid: none"),
    ("frontier-sampled:x=1", "unknown option 'x' for method 'frontier-sampled'"),
    ("oracle:x=1", "unknown option 'x' for method 'oracle'"),
    ("navgpt:x=1", "unknown option 'x' for method 'navgpt'; valid: history"),
    ("llm-only:history=lots", "option 'history' of method 'llm-only' must be a whole number"),
])
def test_every_method_checks_its_options(spec: str, needle: str) -> None:
    with pytest.raises(ConfigError, match=needle.replace("(", r"\(").replace(")", r"\)")):
        split_method(spec)  # before any work: where bench and run check a spec
        make_policy(spec)


def test_signnav_options_are_checked() -> None:
    with pytest.raises(ConfigError, match="option 'trust' of method 'signnav' must be"):
        make_policy("signnav:trust=abc", _setup())


def test_method_options_are_converted() -> None:
    assert split_method("ours:alpha=0.5:query=every-step") == \
        ("ours", {"alpha": 0.5, "query": "every-step"})
    assert make_policy("navgpt:history=3", _setup()).history_size == 3  # type: ignore[attr-defined]
    assert make_policy("navgpt", _setup()).history_size == 50  # type: ignore[attr-defined]


def _setup() -> object:
    from signnav.policies.base import PolicySetup

    return PolicySetup(reasoner=make_reasoner("rules"))


@pytest.mark.parametrize(("options", "needle"), [
    ({"max_retries": "lots"}, "option 'max_retries' of the openai backend must be a whole"),
    ({"timeout_s": -1}, "option 'timeout_s' must be > 0"),
    ({"temperature": "hot"}, "option 'temperature' of the openai backend must be a number"),
    ({"cache": "maybe"}, "option 'cache' of the openai backend must be true or false"),
    ({"response_format": "yaml"}, "option 'response_format' of the openai backend must be one"),
])
def test_backend_options_are_checked(options: dict[str, object], needle: str) -> None:
    with pytest.raises(ConfigError, match=needle):
        make_reasoner("openai", base_url="http://127.0.0.1:9/v1", **options)


# -- 5. output paths ----------------------------------------------------------------------
def test_output_paths_are_checked(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    a_file = tmp_path / "a-file"
    a_file.write_text("x", encoding="utf-8")
    run = ["run", "--map", str(MAP), "--goal", "103"]
    cases = [
        (["bench", "--env", "small-h-shape", "--methods", "frontier", "--out", str(a_file)],
         "is a file, not a folder"),
        (["bench", "--env", "small-h-shape", "--methods", "frontier", "--out",
          str(a_file / "sub")], "cannot create the folder"),
        (["map", "render", str(MAP), "--out", str(tmp_path / "x.bmpx")], "unknown picture type"),
        (["map", "render", str(MAP), "--out", str(tmp_path)], "is a folder"),
        ([*run, "--picture", str(tmp_path / "x.nope")], "unknown picture type"),
        ([*run, "--picture", str(a_file / "x.png")], "no folder"),
        ([*run, "--picture", str(tmp_path / "missing" / "x.png")], "no folder"),
        (["map", "render", str(MAP), "--out", str(tmp_path / "missing" / "x.png")], "no folder"),
    ]
    for argv, needle in cases:
        assert needle in one_error(*cli(capsys, *argv)[::2])
    code, _, err = cli(capsys, *run, "--picture", str(tmp_path / "x.png"))
    assert code == 0, err
    assert (tmp_path / "x.png").stat().st_size > 0


# -- 6. sizes -----------------------------------------------------------------------------
def test_a_view_larger_than_the_map_is_cut_with_a_note(
        capsys: pytest.CaptureFixture[str]) -> None:
    grid_map = load_map(MAP)  # 3 x 9
    assert fit_view(1001, grid_map.shape) == 17
    assert fit_view(3, grid_map.shape) == 3
    big = NavEnv(grid_map, view=1001)
    small = NavEnv(grid_map, view=17)
    a, _ = big.reset(seed=0, options={"start": (1, 1), "goal": "103"})
    b, _ = small.reset(seed=0, options={"start": (1, 1), "goal": "103"})
    assert np.array_equal(a["occupancy"], b["occupancy"])
    with pytest.raises(ConfigError, match=f"at most {MAX_VIEW}"):
        fit_view(MAX_VIEW + 2, (500, 500))
    code, _, err = cli(capsys, "run", "--map", str(MAP), "--goal", "103", "--view", "1001")
    assert code == 0
    assert err == ("signnav: note: --view 1001 is simulated as 17: a 17 x 17 window already "
                   "sees all of the 3 x 9 map\n")


def test_a_huge_map_picture_is_scaled_with_a_note(capsys: pytest.CaptureFixture[str],
                                                  tmp_path: Path) -> None:
    rows = cols = 400
    grid = "\n".join("  " + ("#" * cols if r in (0, rows - 1) else "#" + "." * (cols - 2) + "#")
                     for r in range(rows))
    path = tmp_path / "big.yaml"
    path.write_text(f"format: signnav-map/1\nname: big\ngrid: |\n{grid}\n", encoding="utf-8")
    code, _, err = cli(capsys, "map", "render", str(path), "--out", str(tmp_path / "big.png"),
                       "--dpi", "600")
    assert code == 0, err
    assert err.startswith("signnav: note: a 400 x 400 map at 600 dpi would be a ")
    with Image.open(tmp_path / "big.png") as img:
        assert img.size[0] * img.size[1] <= 16_000_000


def test_a_decompression_bomb_is_refused(tmp_path: Path) -> None:
    Image.fromarray(np.full((200, 200), 254, dtype=np.uint8)).save(tmp_path / "m.png")
    (tmp_path / "m.yaml").write_text("image: m.png\nresolution: 0.05\norigin: [0, 0, 0]\n",
                                     encoding="utf-8")
    assert load_nav2(tmp_path / "m.yaml").shape == (200, 200)
    import signnav.world.yamlio as yamlio

    limit = yamlio.MAX_IMAGE_PIXELS
    try:
        yamlio.MAX_IMAGE_PIXELS = 100 * 100
        with pytest.raises(MapFormatError, match="200 x 200 pixels; signnav reads at most"):
            load_nav2(tmp_path / "m.yaml")
    finally:
        yamlio.MAX_IMAGE_PIXELS = limit
    (tmp_path / "junk.png").write_bytes(b"\x89PNG\r\n\x1a\n" + b"\x00" * 64)
    (tmp_path / "j.yaml").write_text("image: junk.png\nresolution: 0.05\norigin: [0, 0, 0]\n",
                                     encoding="utf-8")
    with pytest.raises(MapFormatError, match="cannot read map image"):
        load_nav2(tmp_path / "j.yaml")


def test_long_room_ids_are_refused_and_long_numbers_are_no_numbers() -> None:
    text = MAP.read_text(encoding="utf-8").replace('room: "101"', f'room: "{"1" * 5000}"')
    with pytest.raises(MapFormatError, match="room id is 5000 characters long"):
        loads_map(text)
    room = parse_room("1" * 400)
    assert room.number is None and math.isnan(room.key)
    assert parse_room("641A").number == 641


# -- 7. values accepted that should not be ------------------------------------------------
@pytest.mark.parametrize(("extra", "needle"), [
    ("resolution: 0", "'resolution' (metres a cell) must be > 0"),
    ("resolution: -0.05", "must be > 0"),
    ("resolution: .nan", "'resolution' must be a number"),
    ("occupied_thresh: 0.1\nfree_thresh: 0.5", "'free_thresh' (0.5) must be below"),
    ("occupied_thresh: 1.5", "'occupied_thresh' must be between 0 and 1"),
    ("negate: 7", "'negate' must be 0 or 1 (got 7)"),
])
def test_nav2_values_are_checked(tmp_path: Path, extra: str, needle: str) -> None:
    Image.fromarray(np.full((5, 5), 254, dtype=np.uint8)).save(tmp_path / "m.png")
    lines = {"image": "m.png", "resolution": "0.05", "origin": "[0, 0, 0]"}
    for line in extra.splitlines():
        key, _, value = line.partition(": ")
        lines[key] = value
    (tmp_path / "m.yaml").write_text("".join(f"{k}: {v}\n" for k, v in lines.items()),
                                     encoding="utf-8")
    with pytest.raises(MapFormatError, match=needle.replace("(", r"\(").replace(")", r"\)")):
        load_nav2(tmp_path / "m.yaml")


def test_episodes_are_checked_against_their_map_with_file_and_line(tmp_path: Path) -> None:
    grid_map = load_map(MAP)
    path = tmp_path / "corridor.episodes.yaml"

    def check(*lines: str) -> None:
        path.write_text("format: signnav-episodes/1\nepisodes:\n" + "".join(
            f"  - {line}\n" for line in lines), encoding="utf-8")
        check_episodes(grid_map, load_episodes(path))

    good = '{start: [1, 1], goal: "103", command: "Go to room 103"}'
    check(good)
    for bad, needle in [
        ('{start: [1, 1], goal: "101", command: "Go to room 103"}',
         "goal '101' but the command 'Go to room 103' names room '103'"),
        ('{start: [0, 0], goal: "103", command: "Go to room 103"}', "is not a free cell"),
        ('{start: [9, 9], goal: "103", command: "Go to room 103"}', "is outside the 3 x 9"),
        ('{start: [1, 1], goal: "999", command: "Go to room 999"}', "has no room '999'"),
        ('{start: [1, 1], goal: "103", command: "Go somewhere"}', "names no room id"),
    ]:
        with pytest.raises(EpisodeFormatError, match=f"{path.name}:4: .*{needle[:20]}"):
            check(good, bad)
    jsonl = tmp_path / "e.jsonl"
    jsonl.write_text('{"start": [1, 1], "goal": "103", "command": "Go to room 103"}\n\n'
                     '{"start": [1, 1], "goal": "1", "command": "Go to room 103"}\n',
                     encoding="utf-8")
    with pytest.raises(EpisodeFormatError, match=r"e.jsonl:3: goal '1'"):
        check_episodes(grid_map, load_episodes(jsonl))
    bare = EpisodeSet([Episode(start=(1, 1), goal="1", command="Go to room 103")])
    with pytest.raises(EpisodeFormatError, match="<episodes>: episode 0: goal"):
        check_episodes(grid_map, bare)


def test_an_empty_start_is_refused(capsys: pytest.CaptureFixture[str]) -> None:
    err = one_error(*cli(capsys, "run", "--map", str(MAP), "--goal", "103", "--start", "")[::2])
    assert "--start must be ROW,COL" in err


# -- 9. messages --------------------------------------------------------------------------
def test_a_nav2_map_works_wherever_a_map_is_expected(capsys: pytest.CaptureFixture[str]) -> None:
    nav2 = DATA / "nav2" / "depot.yaml"
    code, out, err = cli(capsys, "run", "--map", str(nav2), "--goal", "103", "--start", "1,1")
    assert "got None" not in err
    assert code == 2 and "has no room '103'" in err  # read as a map; it has no rooms
    for command in ("check", "show"):
        code, out, err = cli(capsys, "map", command, str(nav2))
        assert code == 0, err
    assert "depot" in out


def test_a_huge_command_is_not_echoed_whole(capsys: pytest.CaptureFixture[str]) -> None:
    err = one_error(*cli(capsys, "run", "--map", str(MAP), "--goal",
                         "Go to room " + "9" * 100_000)[::2])
    assert len(err) < 700 and "characters in all" in err


def test_garbage_from_a_server_is_described(tmp_path: Path) -> None:
    from signnav.reasoning.chat import ChatConfig, ChatReasoner, Completion
    from signnav.reasoning.views import reveal

    class Scripted(ChatReasoner):
        backend = "scripted"

        def __init__(self, *completions: Completion) -> None:
            super().__init__(ChatConfig(model="m", cache=False, max_invalid=0))
            self.completions = list(completions)

        def _complete(self, messages: object, schema: object, name: str) -> Completion:
            return self.completions.pop(0)

    view = reveal(load_map(MAP), (1, 1), view=3)
    with pytest.raises(ReasonerError, match="the model's answer is empty"):
        Scripted(Completion(text="  ")).predict_region(view, "103")
    with pytest.raises(ReasonerError, match="the server's reply is not a chat completion"):
        Scripted(Completion(text="", problem="the server's reply is not a chat completion"))\
            .predict_region(view, "103")
