"""``signnav bench`` on buildings of the generalisation suite: tables grouped by family."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.helpers import cli


def test_bench_two_generalisation_buildings(capsys: pytest.CaptureFixture[str],
                                            tmp_path: Path) -> None:
    out = tmp_path / "gen"
    code, stdout, err = cli(capsys, "bench", "--env", "ring-compact", "--env", "atrium-small",
                            "--methods", "frontier,ours,signnav", "--episodes", "2",
                            "--workers", "1", "--out", str(out), "--quiet")
    assert code == 0, err
    summary = json.loads((out / "summary.json").read_text())
    groups = {(g["group"], g["method"]) for g in summary["groups"]}
    assert groups == {(f, m) for f in ("ring", "courtyard")
                      for m in ("frontier", "ours", "signnav")}
    assert all(r["episodes"] == 2 and r["sr_mean"] == 1.0 for r in summary["rows"])
    table = (out / "table.md").read_text()
    assert "| Ring | Compact |" in table and "| Courtyard | Atrium-Small |" in table
    code, stdout, err = cli(capsys, "bench-report", str(out))
    assert code == 0, err
    assert "| Ring | Compact |" in stdout


@pytest.mark.parametrize(("argv", "needle"), [
    (["--suite", "paper", "--split", "tune"], "--split needs --suite generalisation"),
    (["--suite", "generalisation", "--split", "train"], "--split must be one of tune, test"),
    (["--env", "ring-compact", "--split", "tune"], "--split needs --suite generalisation"),
])
def test_bad_split_is_one_line(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                               argv: list[str], needle: str) -> None:
    code, _, err = cli(capsys, "bench", *argv, "--out", str(tmp_path / "x"))
    assert code == 2 and needle in err and err.count("\n") == 1
