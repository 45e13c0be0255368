"""Hostile input through the command line: one line, exit status 2, never a traceback."""

from __future__ import annotations

from pathlib import Path

import pytest
from PIL import Image

from signnav.errors import EpisodeFormatError
from signnav.world.episodes import load_episodes
from tests.helpers import CORRIDOR as MAP
from tests.helpers import DATA, cli, one_error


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


def test_an_empty_start_is_refused(capsys: pytest.CaptureFixture[str]) -> None:
    err = one_error(*cli(capsys, "run", "--map", str(MAP), "--goal", "103", "--start", "")[::2])
    assert "--start must be ROW,COL" in err


def test_a_method_named_twice_is_refused(tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    err = one_error(*cli(capsys, "bench", "--env", "small-h-shape", "--methods",
                         "frontier,ours,frontier", "--episodes", "1", "--out", str(out))[::2])
    assert "--methods names frontier twice" in err
    assert not out.exists()  # refused before anything ran or was written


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

