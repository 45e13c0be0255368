"""The CLI through its argv: outputs, JSON, and one-line errors with exit status 2."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from signnav.cli import main
from tests.helpers import cli


def test_run_json(capsys: pytest.CaptureFixture[str], corridor_path: Path) -> None:
    code, out, err = cli(capsys, "run", "--map", str(corridor_path), "--goal", "Go to Room 103",
                         "--start", "1,7", "--json")
    assert code == 0, err
    obj = json.loads(out)
    assert obj["success"] is True and obj["method"] == "signnav" and obj["reason"] == "reached"
    assert obj["steps"] == obj["shortest"] == 3 and obj["spl"] == 1.0
    assert obj["path"][0] == [1, 7] and obj["path"][-1] == [1, 4]


def test_run_summary_uses_map_default_start(capsys: pytest.CaptureFixture[str],
                                            corridor_path: Path) -> None:
    code, out, _ = cli(capsys, "run", "--map", str(corridor_path), "--goal", "103",
                       "--method", "oracle")
    assert code == 0
    assert "oracle on Small corridor: reached room 103 in 3 steps (shortest 3), SPL 1.00" in out


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["run", "--goal", "103"], "give exactly one of --map FILE or --env NAME"),
        (["run", "--map", "{map}", "--goal", "hello there"], "no room id in the command"),
        (["run", "--map", "{map}", "--goal", "room 104"], "no room '104'; closest ids: 103"),
        (["run", "--map", "{map}", "--goal", "103", "--start", "1;7"], "--start must be ROW,COL"),
        (["run", "--map", "{map}", "--goal", "103", "--start", "0,0"], "not a free cell"),
        (["run", "--map", "{map}", "--goal", "103", "--view", "4"], "view must be an odd"),
        (["run", "--map", "{map}", "--goal", "103", "--view", "x"], "Invalid value for '--view'"),
        (["run", "--map", "{map}", "--goal", "103", "--method", "magic"], "unknown method 'magic'"),
        (["run", "--map", "missing.yaml", "--goal", "103"], "missing.yaml"),
        (["run", "--nope"], "No such option: --nope"),
        (["map", "check", "missing.yaml"], "missing.yaml"),
    ],
)
def test_user_errors_are_one_line_exit_2(capsys: pytest.CaptureFixture[str], corridor_path: Path,
                                         argv: list[str], needle: str) -> None:
    code, out, err = cli(capsys, *[a.replace("{map}", str(corridor_path)) for a in argv])
    assert code == 2
    assert err.startswith("signnav: error: ") and err.count("\n") == 1, err
    assert needle in err
    assert "Traceback" not in err + out


def test_map_check_and_show(capsys: pytest.CaptureFixture[str], corridor_path: Path) -> None:
    code, out, _ = cli(capsys, "map", "check", str(corridor_path), "--json")
    assert code == 0
    info = json.loads(out)
    assert info["ok"] and (info["rows"], info["cols"], info["rooms"], info["signs"]) == (3, 9, 2, 1)
    code, out, _ = cli(capsys, "map", "show", str(corridor_path))
    assert code == 0 and "█████████" in out and "room 101" in out


def test_bad_map_file_error_has_line(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: signnav-map/1\nname: x\ngrid: |\n  ###\n  #.\n")
    code, _, err = cli(capsys, "map", "check", str(bad))
    assert code == 2 and f"{bad}:5: grid row 1 has 2 cells" in err


def test_run_builtin_episode_with_picture(capsys: pytest.CaptureFixture[str],
                                          tmp_path: Path) -> None:
    out = tmp_path / "ep.png"
    code, text, err = cli(capsys, "run", "--env", "small-h-shape", "--episode", "0",
                          "--method", "signnav", "--picture", str(out))
    assert code == 0, err
    assert "signnav on small-h-shape: reached room" in text
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_run_episode_index_out_of_range(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = cli(capsys, "run", "--env", "small-h-shape", "--episode", "10")
    assert code == 2 and "--episode must be 0-9" in err


def test_envs_lists_the_generalisation_suite(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["envs", "--suite", "generalisation", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert len(rows) >= 40
    families = {r["family"] for r in rows}
    for family in families:
        splits = [r["split"] for r in rows if r["family"] == family]
        assert splits.count("tune") == splits.count("test") > 0, family
    assert all(r["rows"] > 0 and r["rooms"] > 0 for r in rows)
    assert main(["envs", "--suite", "nope"]) == 2
    err = capsys.readouterr().err
    assert "unknown suite" in err and err.count("\n") == 1


def test_one_default_method_everywhere(capsys: pytest.CaptureFixture[str],
                                       corridor_path: Path) -> None:
    import inspect

    from signnav.evaluation.runner import run_episode
    from signnav.policies import DEFAULT_METHOD
    from signnav.robot.config import PolicySpec
    from signnav.visualisation.capture import capture_episode

    assert DEFAULT_METHOD == "signnav"
    assert PolicySpec().method == DEFAULT_METHOD  # deploy, and a robot config without one
    for fn in (run_episode, capture_episode):
        assert inspect.signature(fn).parameters["method"].default == DEFAULT_METHOD
    code, out, err = cli(capsys, "run", "--map", str(corridor_path), "--goal", "103", "--json")
    assert code == 0 and json.loads(out)["method"] == DEFAULT_METHOD, err
