"""Records and ``bench.json`` are typed: one model of each, used by every reader (issue 30
item 5). A forged record or manifest field ends in one line naming the file, the line
and the field, and exit status 2, through every command that reads a bench folder; the
newest record of an episode wins by fingerprint; no table shows an SPL outside [0, 1]."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import pytest

from signnav.cli import main
from signnav.errors import ConfigError
from signnav.evaluation.bench import MANIFEST_FILE, RESULTS_FILE, read_results, run_bench
from signnav.evaluation.metrics import EpisodeRecord, spl
from signnav.evaluation.suite import file_env, load_spec
from signnav.world.episodes import load_episodes, save_episodes
from tests.helpers import write_building

READERS = (["bench-report", "{out}", "--quiet"], ["bench-plots", "{out}"],
           ["report", "{out}", "--no-replays"], ["bench", "--env", "{map}", "--methods",
                                                  "frontier", "--workers", "1", "--quiet",
                                                  "--out", "{out}"])


@pytest.fixture
def folder(tmp_path: Path) -> tuple[Path, Path]:
    """A bench folder of 4 episodes of one small building, and the building's map."""
    buildings = tmp_path / "buildings"
    buildings.mkdir()
    map_path = write_building(buildings, "alpha", width=11, episodes=4)
    out = tmp_path / "run"
    run_bench(out, envs=[file_env(map_path)], methods=["frontier"])
    return out, map_path


def _forge(out: Path, line: int, **fields: Any) -> None:
    path = out / RESULTS_FILE
    lines = path.read_text().splitlines()
    record = json.loads(lines[line])
    for key, value in fields.items():
        if value is _DROP:
            record.pop(key)
        else:
            record[key] = value
    lines[line] = json.dumps(record)
    path.write_text("\n".join(lines) + "\n")


_DROP = object()
FORGED_RECORDS = {
    "spl abc": {"spl": "abc"}, "spl 57": {"spl": 57.0}, "spl -0.5": {"spl": -0.5},
    "spl NaN": {"spl": float("nan")}, "spl of a failure": {"success": False, "spl": 0.5},
    "steps string": {"steps": "12"}, "steps float": {"steps": 12.0},
    "steps negative": {"steps": -1}, "ms_per_step string": {"ms_per_step": "0.2"},
    "ms_per_step inf": {"ms_per_step": float("inf")}, "llm_calls string": {"llm_calls": "3"},
    "episode string": {"episode": "1"}, "episode float": {"episode": 1.0},
    "success string": {"success": "yes"}, "start of three": {"start": [1, 2, 3]},
    "path of strings": {"path": [["a", "b"]]}, "reason unknown": {"reason": "teleported"},
    "no env": {"env": _DROP}, "env a number": {"env": 7}, "shortest string": {"shortest": "4"},
    "fingerprint a number": {"fingerprint": 12},
}


@pytest.mark.parametrize("name", sorted(FORGED_RECORDS))
def test_a_forged_record_is_one_line_naming_the_line_and_field(
        name: str, folder: tuple[Path, Path], capsys: pytest.CaptureFixture[str]) -> None:
    out, map_path = folder
    _forge(out, 1, **FORGED_RECORDS[name])
    before = (out / RESULTS_FILE).read_bytes()
    for argv in READERS:
        code = main([a.format(out=out, map=map_path) for a in argv])
        captured = capsys.readouterr()
        assert code == 2, (argv[0], captured.err)
        err = captured.err
        assert err.startswith("signnav: error: ") and err.count("\n") == 1, (argv[0], err)
        assert f"{RESULTS_FILE}:2: not an episode record" in err, (argv[0], err)
        assert "Traceback" not in captured.out + err
        field = next(iter(FORGED_RECORDS[name]))
        assert field in err, (argv[0], err)
    assert (out / RESULTS_FILE).read_bytes() == before  # nothing cut or rewritten


FORGED_MANIFESTS = {
    "map_path an int": lambda d: d["envs"][0].update(map_path=5),
    "envs not a list": lambda d: d.update(envs="alpha"),
    "env without a name": lambda d: d["envs"][0].pop("name"),
    "methods of numbers": lambda d: d.update(methods=[1, 2]),
    "llm a list": lambda d: d.update(llm=["rules"]),
    "no llm": lambda d: d.pop("llm"),
    "another format": lambda d: d.update(format="signnav-bench/9"),
    "sensor a number": lambda d: d.update(sensor=3),
    "llm_config a list": lambda d: d.update(llm_config=[1]),
}


@pytest.mark.parametrize("name", sorted(FORGED_MANIFESTS))
def test_a_forged_manifest_field_is_one_line(name: str, folder: tuple[Path, Path],
                                             capsys: pytest.CaptureFixture[str]) -> None:
    out, map_path = folder
    manifest = json.loads((out / MANIFEST_FILE).read_text())
    FORGED_MANIFESTS[name](manifest)
    (out / MANIFEST_FILE).write_text(json.dumps(manifest))
    for argv in READERS:
        code = main([a.format(out=out, map=map_path) for a in argv])
        captured = capsys.readouterr()
        assert code == 2, (argv[0], captured.err)
        assert captured.err.count("\n") == 1 and "not a signnav bench manifest" in captured.err
        assert "Traceback" not in captured.out + captured.err


@pytest.mark.parametrize("text", ["", "[]", "{", "null", '{"format": "signnav-bench/1"}',
                                  "[" * 100_000])
def test_a_manifest_that_is_not_one_is_one_line(text: str, folder: tuple[Path, Path],
                                                capsys: pytest.CaptureFixture[str]) -> None:
    out, _ = folder
    (out / MANIFEST_FILE).write_text(text)
    assert main(["bench-report", str(out), "--quiet"]) == 2
    assert capsys.readouterr().err.count("\n") == 1


def test_a_cut_last_line_is_still_skipped_and_repaired(folder: tuple[Path, Path]) -> None:
    out, _ = folder
    path = out / RESULTS_FILE
    whole = path.read_bytes()
    path.write_bytes(whole + b'{"env": "alpha", "meth')
    read = read_results(path, repair=True)
    assert len(read.records) == 4 and "truncated last line" in read.dropped[0]
    assert path.read_bytes() == whole


def test_a_whole_last_line_that_does_not_fit_is_refused_not_cut(
        folder: tuple[Path, Path]) -> None:
    out, _ = folder
    _forge(out, 3, spl=57.0)
    before = (out / RESULTS_FILE).read_bytes()
    with pytest.raises(ConfigError, match=r":4: not an episode record \(spl: "):
        read_results(out / RESULTS_FILE, repair=True)
    assert (out / RESULTS_FILE).read_bytes() == before  # a forged record is not "repaired"


def test_the_newest_record_of_an_episode_wins_when_its_map_is_gone(
        folder: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The issue's case: an episodes file changes, bench reruns the changed episode,
    then the map is moved away; bench-report must use the new record, not the first."""
    out, map_path = folder
    episodes_path = map_path.with_name("alpha.episodes.yaml")
    episodes = load_episodes(episodes_path)
    from dataclasses import replace

    changed = replace(episodes[0], start=(3, 1))  # the other row of the corridor
    save_episodes(type(episodes)([changed, *episodes.episodes[1:]], map="alpha"),
                  episodes_path)
    load_spec.cache_clear()  # as a new process would see it
    assert main(["bench", "--env", str(map_path), "--methods", "frontier", "--workers", "1",
                 "--quiet", "--out", str(out)]) == 0
    capsys.readouterr()
    assert len((out / RESULTS_FILE).read_text().splitlines()) == 5  # the old line stays
    shutil.move(map_path, tmp_path / "elsewhere.yaml")
    shutil.move(episodes_path, tmp_path / "elsewhere.episodes.yaml")
    read = read_results(out / RESULTS_FILE)
    (first,) = [r for r in read.records if r.episode == 0]
    assert first.start == (3, 1)  # the newer one
    assert len(read.records) == 4 and read.stale == 1
    assert main(["bench-report", str(out), "--quiet"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary  # the table was rebuilt from the 4 current records
    assert "4 episodes" in capsys.readouterr().err


def test_two_records_from_one_version_keep_the_first(folder: tuple[Path, Path]) -> None:
    out, _ = folder
    path = out / RESULTS_FILE
    lines = path.read_text().splitlines()
    path.write_text("\n".join([*lines, lines[0]]) + "\n")
    read = read_results(path)
    assert len(read.records) == 4 and "skipped a second record" in read.dropped[0]


def test_the_model_has_every_field_of_a_record() -> None:
    """A field added to EpisodeRecord and not to RecordModel would be dropped on reading."""
    import dataclasses

    from signnav.evaluation.metrics import RecordModel

    assert set(RecordModel.model_fields) == {f.name for f in dataclasses.fields(EpisodeRecord)}


def test_records_round_trip_through_the_model(folder: tuple[Path, Path]) -> None:
    out, _ = folder
    for record in read_results(out / RESULTS_FILE).records:
        assert EpisodeRecord.from_dict(record.to_dict()) == record
        assert 0.0 <= record.spl <= 1.0


@pytest.mark.parametrize(("args", "needle"), [
    ((True, -5, 3), "shortest must be >= 0"), ((True, 3, -1), "steps must be >= 0"),
    ((1, 3, 3), "success must be a bool"), ((True, 3.0, 3), "shortest must be a whole"),
    ((True, 3, "3"), "steps must be a whole"), ((True, True, 3), "shortest must be a whole"),
])
def test_spl_refuses_impossible_inputs_naming_the_argument(args: Any, needle: str) -> None:
    with pytest.raises((TypeError, ValueError), match=needle):
        spl(*args)


def test_spl_of_valid_inputs_is_in_0_1() -> None:
    import numpy as np

    assert spl(True, 3, 5) == pytest.approx(0.6)
    assert spl(True, np.int64(3), 3) == 1.0  # numpy counts are whole numbers too
    assert spl(False, 3, 3) == 0.0 and spl(True, None, 3) == 0.0 and spl(True, 0, 0) == 1.0
