"""Files from elsewhere that are not files, or not sane ones (issue 28 item 3 and issue
29 item 5): every reader refuses them in one line, in bounded time and memory.

Each case asserts the exact exit status and that stderr is one line; the cases that
would once exhaust memory run in a subprocess under a 1 GB address-space cap, and every
in-process case under a deadline (so a hang fails instead of stalling the suite).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from signnav.errors import ConfigError, MapFormatError
from signnav.world.files import (
    MAX_CELLS,
    check_cells,
    check_number,
    check_seed,
    json_depth,
    list_files,
    loads_json,
    read_bytes,
)
from signnav.world.yamlio import safe_load
from tests.helpers import bounded, cli_in_time, one_line, write_building

DATA = Path(__file__).resolve().parents[1] / "data"
MAP = DATA / "maps" / "corridor.yaml"

# What a file from elsewhere may be instead of a file, and what the one line says.
NOT_FILES = {
    "fifo": "is a FIFO (named pipe), not a regular file",
    "zero": "is a device, not a regular file",
    "urandom": "is a device, not a regular file",
    "loop": "(a symlink loop)",
    "folder": "is a folder, not a regular file",
    "huge": "signnav reads at most 32.0 MB",
}


def make_not_file(folder: Path, kind: str, name: str = "x.yaml") -> Path:
    path = folder / name
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "zero":
        path.symlink_to("/dev/zero")
    elif kind == "urandom":
        path.symlink_to("/dev/urandom")
    elif kind == "loop":
        path.symlink_to(path.name)
    elif kind == "folder":
        path.mkdir()
    elif kind == "huge":  # sparse: no disk used
        with path.open("wb") as fh:
            fh.truncate(40 << 20)
    return path


# The commands that read a map, an episodes file, a mask, a config: {f} is the file.
READERS = {
    "map check": ["map", "check", "{f}"],
    "map show": ["map", "show", "{f}"],
    "map render": ["map", "render", "{f}", "--out", "{tmp}/m.png"],
    "run --map": ["run", "--map", "{f}", "--goal", "103"],
    "predict --map": ["predict", "--map", "{f}", "--at", "1,1", "--goal", "103"],
    "predict --seen": ["predict", "--map", str(MAP), "--at", "1,1", "--goal", "103",
                       "--seen", "{f}"],
    "reasoning score": ["reasoning", "score", "{f}"],
    "deploy --config": ["deploy", "--config", "{f}", "--goal", "Go to room 103"],
    "bench --env": ["bench", "--env", "{f}", "--methods", "frontier", "--out", "{tmp}/o",
                    "--quiet"],
}


@pytest.mark.parametrize("kind", list(NOT_FILES))
@pytest.mark.parametrize("reader", list(READERS))
def test_a_reader_refuses_what_is_not_a_file(kind: str, reader: str, tmp_path: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    path = make_not_file(tmp_path, kind)
    (tmp_path / "x.episodes.yaml").write_text(
        "format: signnav-episodes/1\nepisodes: []\n", encoding="utf-8")  # for bench
    argv = [a.format(f=path, tmp=tmp_path) for a in READERS[reader]]
    needle = NOT_FILES[kind]
    if (reader, kind) == ("reasoning score", "folder"):  # a folder of cases, empty
        needle = "no *.yaml reasoning cases found"
    one_line(cli_in_time(capsys, *argv), needle=needle)


@pytest.mark.parametrize("kind", list(NOT_FILES))
@pytest.mark.parametrize("command", ["run", "bench"])
def test_episodes_beside_a_map_that_are_not_a_file(kind: str, command: str, tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    path = write_building(tmp_path, "tiny", width=9, episodes=2)
    (tmp_path / "tiny.episodes.yaml").unlink()
    make_not_file(tmp_path, kind, "tiny.episodes.yaml")
    argv = ["run", "--map", str(path), "--episode", "0"] if command == "run" else \
        ["bench", "--env", str(path), "--methods", "frontier", "--out", str(tmp_path / "o")]
    one_line(cli_in_time(capsys, *argv), needle=NOT_FILES[kind])


@pytest.mark.parametrize("kind", ["zero", "urandom", "fifo"])
def test_devices_and_fifos_end_within_a_gigabyte_and_the_deadline(kind: str,
                                                                 tmp_path: Path) -> None:
    path = make_not_file(tmp_path, kind)
    one_line(bounded("map", "check", str(path)), needle=NOT_FILES[kind])
    one_line(bounded("predict", "--map", str(MAP), "--at", "1,1", "--goal", "103", "--seen",
                     str(path)), needle=NOT_FILES[kind])


# -- YAML: aliases, duplicate keys, nesting -------------------------------------------------
BASE = "format: signnav-map/1\nname: x\ngrid: '#.#'\n"
ALIAS_BOMB = BASE + "meta:\n" + "".join(
    f"  l{i}: &l{i} [{', '.join([f'*l{i - 1}'] * 9) if i else ', '.join(['lol'] * 9)}]\n"
    for i in range(9))


@pytest.mark.parametrize(("text", "needle"), [
    (ALIAS_BOMB, "an alias (*name) repeats an anchored value"),
    (BASE + "meta: {a: &x 1, b: *x}\n", "an alias (*name) repeats an anchored value"),
    (BASE + "name: y\n", ":4: key 'name' is given twice in one mapping"),
    (BASE + "meta: {a: 1, a: 2}\n", "key 'a' is given twice"),
    (BASE + "meta: " + "[" * 990 + "]" * 990 + "\n", "nested too deeply"),
    (BASE + "meta: " + "{a: " * 200 + "1" + "}" * 200 + "\n", "nested too deeply"),
])
def test_yaml_bombs_duplicates_and_depth_are_one_line(text: str, needle: str, tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]
                                                      ) -> None:
    path = tmp_path / "m.yaml"
    path.write_text(text, encoding="utf-8")
    one_line(cli_in_time(capsys, "map", "check", str(path)), needle=needle)


def test_an_alias_bomb_in_a_benchmarked_map_is_refused_within_a_gigabyte(
        tmp_path: Path) -> None:
    path = write_building(tmp_path, "tiny", width=9, episodes=2)
    text = path.read_text(encoding="utf-8") + ALIAS_BOMB.removeprefix(BASE)
    path.write_text(text, encoding="utf-8")
    ran = bounded("bench", "--env", str(path), "--methods", "frontier", "--out",
                  str(tmp_path / "out"), "--quiet")
    one_line(ran, needle="an alias (*name)")


def test_meta_nested_990_deep_is_one_line_in_bench(tmp_path: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    path = write_building(tmp_path, "tiny", width=9, episodes=2)
    path.write_text(path.read_text(encoding="utf-8") + "meta: " + "[" * 990 + "]" * 990 + "\n",
                    encoding="utf-8")
    one_line(cli_in_time(capsys, "bench", "--env", str(path), "--methods", "frontier", "--out",
                 str(tmp_path / "out"), "--quiet"), needle="nested too deeply")


def test_the_yaml_loader_refuses_before_building_values() -> None:
    with pytest.raises(Exception, match="alias"):
        safe_load("a: &a [1]\nb: *a\n")
    assert safe_load("a: [1, {b: 2}]\n") == {"a": [1, {"b": 2}]}
    assert safe_load("") is None


# -- episodes: seeds and counts --------------------------------------------------------------
@pytest.mark.parametrize(("seed", "ok"), [(-1, False), (2**32, False), (2**32 - 1, True),
                                          (0, True)])
def test_an_episode_seed_is_checked_where_it_enters(seed: int, ok: bool, tmp_path: Path,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    path = write_building(tmp_path, "tiny", width=9, episodes=2)
    episodes = tmp_path / "tiny.episodes.yaml"
    episodes.write_text(episodes.read_text(encoding="utf-8").replace("seed: 1000",
                                                                     f"seed: {seed}"),
                        encoding="utf-8")
    bench = cli_in_time(capsys, "bench", "--env", str(path), "--methods", "frontier", "--out",
                str(tmp_path / "out"), "--quiet", "--workers", "1")
    if ok:
        assert bench.code == 0, bench.err
        return
    line = one_line(bench, needle="seed must be a whole number from 0 to 4294967295")
    assert "tiny.episodes.yaml:4: seed" in line


def test_an_episodes_file_of_very_many_episodes_is_refused_at_once(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write_building(tmp_path, "tiny", width=9, episodes=2)
    line = json.dumps({"start": [2, 1], "goal": "103", "command": "Go to room 103"})
    (tmp_path / "tiny.episodes.yaml").unlink()
    (tmp_path / "tiny.episodes.jsonl").write_text((line + "\n") * 100_001, encoding="utf-8")
    ran = cli_in_time(capsys, "bench", "--env", str(path), "--methods", "frontier", "--out",
              str(tmp_path / "out"), "--quiet", seconds=60)
    one_line(ran, needle="more than 100000 episodes")


def test_a_jsonl_episode_nested_deeply_is_one_line(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    path = write_building(tmp_path, "tiny", width=9, episodes=2)
    (tmp_path / "tiny.episodes.yaml").unlink()
    (tmp_path / "tiny.episodes.jsonl").write_text('{"a": ' + "[" * 5000 + "]" * 5000 + "}\n",
                                                  encoding="utf-8")
    one_line(cli_in_time(capsys, "bench", "--env", str(path), "--methods", "frontier", "--out",
                 str(tmp_path / "out"), "--quiet"), needle="nests 5001 levels deep")


# -- nav2 maps and images ----------------------------------------------------------------------
def _nav2(folder: Path, resolution: str = "0.05", image: str = "m.png") -> Path:
    if not (folder / "m.png").exists():
        Image.fromarray(np.full((20, 30), 254, dtype=np.uint8)).save(folder / "m.png")
    path = folder / "m.yaml"
    path.write_text(f"image: {image}\nresolution: {resolution}\norigin: [0, 0, 0]\n",
                    encoding="utf-8")
    return path


@pytest.mark.parametrize(("resolution", "needle"), [
    ("1.0e-300", "must be from 0.0001 to 1000, got 1e-300"),
    ("1.0e+300", "must be from 0.0001 to 1000, got 1e+300"),
    (".nan", "'resolution' must be a number"),
    ("0", "must be > 0"),
])
def test_nav2_resolutions_that_are_no_size(resolution: str, needle: str, tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    one_line(cli_in_time(capsys, "map", "check", str(_nav2(tmp_path, resolution))), needle=needle)


@pytest.mark.parametrize("kind", ["fifo", "zero", "folder", "loop"])
def test_a_nav2_image_that_is_not_a_file(kind: str, tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    make_not_file(tmp_path, kind, "bad.png")
    one_line(cli_in_time(capsys, "map", "check", str(_nav2(tmp_path, image="bad.png"))),
             needle=NOT_FILES[kind])


def _declared(path: Path, width: int, height: int) -> None:
    """A valid PNG of a few KB whose header declares ``width`` x ``height`` pixels."""
    Image.new("L", (width, height), 254).save(path, optimize=True)


def test_an_image_declaring_too_many_pixels_is_refused_before_decoding(tmp_path: Path) -> None:
    _declared(tmp_path / "m.png", 20_000, 20_000)
    assert (tmp_path / "m.png").stat().st_size < 1_000_000
    ran = bounded("map", "check", str(_nav2(tmp_path)))
    one_line(ran, needle="signnav reads at most 16000000")
    assert ran.seconds < 20


@pytest.mark.slow
def test_a_4kb_png_of_6000_by_6000_ends_within_a_gigabyte(tmp_path: Path) -> None:
    _declared(tmp_path / "plan.png", 6000, 6000)
    ran = bounded("map", "check", str(_nav2(tmp_path, image="plan.png")))
    one_line(ran, needle="6000 x 6000 pixels; signnav reads at most 16000000")


# -- the response cache ----------------------------------------------------------------------
# (tests/reasoning/test_bounded_client.py runs a model server; here the cache alone.)
@pytest.mark.parametrize("kind", ["nested", "fifo", "zero", "folder", "junk", "no-text",
                                  "loop"])
def test_a_corrupt_cache_entry_is_ignored_with_a_warning_and_replaced(
        kind: str, tmp_path: Path) -> None:
    from signnav.reasoning.cache import CacheWarning, ResponseCache

    cache = ResponseCache(tmp_path / "cache")
    request = {"messages": [{"role": "user", "content": "hi"}]}
    cache.put(request, {"text": "first"})
    path = cache._path(cache.key(request))
    path.unlink()
    if kind == "nested":
        path.write_text('{"response": ' + "[" * 100_000 + "]" * 100_000 + "}",
                        encoding="utf-8")
    elif kind == "junk":
        path.write_bytes(b"\xff\x00not json")
    elif kind == "no-text":
        path.write_text('{"response": {"text": 5}}', encoding="utf-8")
    else:
        make_not_file(path.parent, kind, path.name)
    with pytest.warns(CacheWarning, match="it is ignored and will be replaced"):
        assert cache.get(request) is None
    if kind != "folder":  # a folder in the way cannot be replaced; it stays ignored
        cache.put(request, {"text": "second"})
        assert cache.get(request) == {"text": "second"}


def test_a_corrupt_cache_entry_is_one_warning_line_and_a_normal_run(
        tmp_path: Path, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    from signnav.reasoning.cache import ResponseCache
    from signnav.reasoning.chat import ChatConfig, ChatReasoner, Completion

    class Echo(ChatReasoner):
        backend = "echo"

        def _complete(self, messages: object, schema: object, name: str) -> Completion:
            return Completion(text='{"reasoning": "r", "pattern": "", "region": "up"}')

    cache_dir = tmp_path / "cache"
    reasoner = Echo(ChatConfig(model="m", cache_dir=str(cache_dir)))
    from signnav.reasoning.views import reveal
    from signnav.world.mapfile import load_map

    view = reveal(load_map(MAP), (1, 1), view=3)
    assert reasoner.predict_region(view, "103").region == "up"
    (entry,) = cache_dir.rglob("*.json")
    entry.unlink()
    os.mkfifo(entry)
    with pytest.warns(UserWarning):
        assert reasoner.predict_region(view, "103").region == "up"
    assert entry.is_file()  # replaced by the new answer
    assert ResponseCache(cache_dir).get  # (the cache still works)


# -- reasoning score folders -----------------------------------------------------------------
def _case_map(folder: Path, name: str = "a.yaml", case: str | None = None) -> Path:
    text = MAP.read_text(encoding="utf-8")
    case = case or '{"id": "c", "at": [1, 1], "goal": "103", "view": 3, "answer": "right", ' \
        '"category": "pattern"}'
    path = folder / name
    path.write_text(text.replace("meta: {}", f"meta: {{cases: [{case}]}}"), encoding="utf-8")
    return path


@pytest.mark.parametrize("kind", ["fifo", "zero", "loop", "folder"])
def test_reasoning_score_refuses_a_case_file_that_is_not_a_file(
        kind: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _case_map(tmp_path)
    make_not_file(tmp_path, kind, "b.yaml")
    one_line(cli_in_time(capsys, "reasoning", "score", str(tmp_path)), needle=NOT_FILES[kind])


def test_reasoning_score_enters_no_subfolder_and_follows_no_folder_link(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _case_map(tmp_path)
    deep = tmp_path
    for _ in range(200):  # a deep tree beside the cases is not walked
        deep = deep / "d"
    deep.mkdir(parents=True)
    (tmp_path / "up").symlink_to(tmp_path)  # a loop of folders is not walked either
    ran = cli_in_time(capsys, "reasoning", "score", str(tmp_path))
    assert ran.code == 0, ran.err
    assert "determined" in ran.out


def test_reasoning_score_bounds_the_entries_it_looks_at(tmp_path: Path) -> None:
    _case_map(tmp_path)
    for i in range(30):
        (tmp_path / f"junk{i}.txt").write_text("", encoding="utf-8")
    with pytest.raises(ConfigError, match="more than 20 entries"):
        list_files(tmp_path, (".yaml",), "reasoning cases", max_entries=20)
    assert list_files(tmp_path, (".yaml",), "cases") == [tmp_path / "a.yaml"]


@pytest.mark.parametrize(("case", "needle"), [
    ('{"id": "c", "at": [99, 1], "goal": "103", "answer": "up", "category": "sign"}',
     "meta.cases[0].at: cell [99, 1] is outside the 3 x 9 map"),
    ('{"id": "c", "at": [-1, 1], "goal": "103", "answer": "up", "category": "sign"}',
     "meta.cases[0].at: cell [-1, 1] is outside"),
    ('{"id": "c", "at": [1, 1], "goal": "103", "answer": "up", "category": "sign", '
     '"walked": [[1, 1], [1, 100000000000]]}', "walked: cell [1, 100000000000] is outside"),
    ('{"id": "c", "at": [1, 1], "goal": "103", "answer": "up", "category": "sign", '
     '"walked": [[1]]}', "meta.cases[0].walked.0"),
    ('{"id": "c", "at": [0, 0], "goal": "103", "answer": "up", "category": "sign"}',
     "is not a free cell"),
    ('{"id": "c", "at": [1, 1], "goal": "103", "view": 4, "answer": "up", '
     '"category": "sign"}', "view"),
    ('{"id": "c", "at": [1, 1], "goal": "103", "view": -3, "answer": "up", '
     '"category": "sign"}', "view"),
])
def test_a_malformed_reasoning_case_is_one_line(case: str, needle: str, tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    _case_map(tmp_path, case=case)
    one_line(cli_in_time(capsys, "reasoning", "score", str(tmp_path)), needle=needle)


# -- results folders ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def bench_folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished benchmark folder (frontier on a tiny building)."""
    from signnav.cli import main

    root = tmp_path_factory.mktemp("bench")
    path = write_building(root, "tiny", width=9, episodes=2)
    assert main(["bench", "--env", str(path), "--methods", "frontier", "--out",
                 str(root / "out"), "--quiet", "--workers", "1"]) == 0
    return root / "out"


@pytest.mark.parametrize("kind", ["fifo", "zero", "loop", "folder"])
@pytest.mark.parametrize("name", ["results.jsonl", "bench.json"])
@pytest.mark.parametrize("command", ["report", "bench-report"])
def test_a_results_folder_whose_files_are_not_files(kind: str, name: str, command: str,
                                                   tmp_path: Path, bench_folder: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    import shutil

    folder = tmp_path / "out"
    shutil.copytree(bench_folder, folder)
    (folder / name).unlink()
    make_not_file(folder, kind, name)
    one_line(cli_in_time(capsys, command, str(folder), "--quiet") if command == "bench-report"
             else cli_in_time(capsys, command, str(folder), "--no-replays"), needle=NOT_FILES[kind])


def test_a_bench_manifest_nested_deeply_is_one_line(tmp_path: Path,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    folder = tmp_path / "out"
    folder.mkdir()
    (folder / "results.jsonl").write_text("", encoding="utf-8")
    (folder / "bench.json").write_text("[" * 100_000 + "]" * 100_000, encoding="utf-8")
    one_line(cli_in_time(capsys, "bench-report", str(folder)), needle="nests 100000 levels deep")


# -- the shared checks themselves ---------------------------------------------------------
@pytest.mark.parametrize(("text", "depth"), [
    ("", 0), ("1", 0), ("[]", 1), ('{"a": [1, {"b": []}]}', 4), ('["[[[[", "\\"[["]', 1),
    ('"\\\\"[[]]', 2), ("]]][[", 0), ("[[[", 3),
])
def test_json_depth(text: str, depth: int) -> None:
    assert json_depth(text) == depth
    assert json_depth(text.encode()) == depth


def test_loads_json_checks_depth_before_parsing() -> None:
    with pytest.raises(ConfigError, match="nests 100000 levels deep; signnav reads at most 128"):
        loads_json("[" * 100_000 + "]" * 100_000, "x")
    with pytest.raises(ConfigError, match="x is not JSON"):
        loads_json("{", "x")
    with pytest.raises(ConfigError, match="a value cannot be read"):
        loads_json("1" * 5000, "x")
    assert loads_json('{"a": [1]}', "x") == {"a": [1]}


@pytest.mark.parametrize("value", [float("nan"), float("inf"), -float("inf"), 1e300, -1.0,
                                   True, "3", None, 10**400, 0])
def test_check_number_refuses_what_is_no_size(value: object) -> None:
    with pytest.raises(MapFormatError, match="the pixel"):
        check_number(value, "the pixel", MapFormatError, low=0, high=10, low_open=True)


def test_check_number_cells_and_seeds_accept_what_is_in_range() -> None:
    assert check_number(0.05, "x", low=0, high=1, low_open=True) == 0.05
    assert check_number(np.float32(2), "x", low=1) == 2.0
    assert check_cells(4000, 4000, "x") == (4000, 4000)
    with pytest.raises(ConfigError, match="cells; signnav makes grids of at most"):
        check_cells(4001, 4000, "x")
    with pytest.raises(ConfigError, match="whole number"):
        check_cells(2.5, 3, "x")
    assert MAX_CELLS == 16_000_000
    assert check_seed(7, "s") == 7
    for bad in (-1, 2**32, 1.0, True, "1"):
        with pytest.raises(ConfigError, match="s must be a whole number from 0 to"):
            check_seed(bad, "s")


def test_read_bytes_reads_at_most_the_cap(tmp_path: Path) -> None:
    path = tmp_path / "f"
    path.write_bytes(b"x" * 100)
    assert read_bytes(path, "f", max_bytes=100) == b"x" * 100
    with pytest.raises(ConfigError, match="f is 100 bytes; signnav reads at most 99 bytes"):
        read_bytes(path, "f", max_bytes=99)
    with pytest.raises(ConfigError, match="cannot read f"):
        read_bytes(tmp_path / "missing", "f")



@pytest.mark.parametrize("seed", ["-1", "4294967296"])
def test_a_backend_seed_is_checked_where_it_enters(seed: str, tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    path = write_building(tmp_path, "tiny", width=9, episodes=2)
    ran = cli_in_time(capsys, "run", "--map", str(path), "--goal", "Go to room 103", "--method",
              "ours", "--llm", f"simulated:accuracy=0:seed={seed}")
    one_line(ran, needle=f"simulated: seed must be a whole number from 0 to 4294967295, "
                         f"got {seed}")


@pytest.mark.parametrize("delay", ["inf", "nan", "-1", "1e300"])
def test_a_watch_delay_that_is_no_number_of_seconds(delay: str,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    ran = cli_in_time(capsys, "run", "--env", "small-h-shape", "--episode", "0", "--watch",
                      "--watch-delay", delay)
    one_line(ran, needle="--watch-delay (seconds) must be")
