"""results.jsonl: one record a line, appended at once, read back after a kill."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from signnav.errors import ConfigError
from signnav.evaluation.bench import append_record, read_results
from signnav.evaluation.metrics import EpisodeRecord


def record(episode: int, method: str = "frontier") -> EpisodeRecord:
    return EpisodeRecord(env="e", method=method, episode=episode, seed=episode, start=(1, 1),
                         goal="101", success=True, steps=4, shortest=3, spl=0.75,
                         reason="reached", path=[(1, 1), (1, 2)], ms_per_step=0.5)


def write(path: Path, records: list[EpisodeRecord]) -> None:
    fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT)
    try:
        for r in records:
            append_record(fd, r)
    finally:
        os.close(fd)


def test_round_trip(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    write(path, [record(0), record(1)])
    lines = path.read_text().splitlines()
    assert len(lines) == 2 and json.loads(lines[0])["episode"] == 0
    read = read_results(path)
    assert read.records == [record(0), record(1)] and read.dropped == []


def test_missing_file_is_empty(tmp_path: Path) -> None:
    assert read_results(tmp_path / "none.jsonl").records == []


def test_truncated_last_line_is_skipped_reported_and_repaired(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    write(path, [record(0), record(1)])
    whole = path.read_bytes()
    path.write_bytes(whole + json.dumps(record(2).to_dict()).encode()[:40])
    read = read_results(path)
    assert read.records == [record(0), record(1)]
    assert len(read.dropped) == 1 and "truncated last line" in read.dropped[0]
    assert path.read_bytes() != whole  # reading alone changes nothing
    read_results(path, repair=True)
    assert path.read_bytes() == whole  # the next append starts a line of its own
    write(path, [record(2)])
    assert read_results(path).records == [record(0), record(1), record(2)]


def test_whole_last_record_without_newline_is_kept(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    path.write_text(json.dumps(record(0).to_dict()))
    assert read_results(path, repair=True).records == [record(0)]
    write(path, [record(1)])
    assert read_results(path).records == [record(0), record(1)]


def test_malformed_line_in_the_middle_is_an_error(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    write(path, [record(0)])
    with path.open("a") as fh:
        fh.write("{not json\n")
    write(path, [record(1)])
    with pytest.raises(ConfigError, match=r"results\.jsonl:2: not an episode record"):
        read_results(path)


def test_first_record_of_a_job_wins(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    write(path, [record(0), record(1), record(0)])
    read = read_results(path)
    assert [r.episode for r in read.records] == [0, 1]
    assert "second record" in read.dropped[0]
