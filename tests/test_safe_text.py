"""Text from a map, a sign, a room id, a config, a file name or a model answer is shown by
the CLI, never obeyed: rich markup is printed as it is written, and control characters,
NUL and bidi overrides come out as visible escapes (issue 29 item 1, issue 30 item 4)."""

from __future__ import annotations

import io
import json
import re
from pathlib import Path

import pytest
from rich.console import Console

from signnav.cli import main
from signnav.reasoning.base import RegionPrediction
from signnav.safe_text import safe_json, safe_markup, safe_text

#: Markup that crashed rich (``[/bogus]``, ``[/]``), a link and a style, an escape that
#: recolours, an OSC 8 hyperlink, NUL, CR, DEL, the 8-bit CSI and bidi controls; and
#: matplotlib mathtext that does not parse (in the pictures).
HOSTILE = ("[/bogus][/][/x] [link=https://x.example]click[/link] [bold red]loud $\\frac{$ "
           "\x1b[31mred\x1b]8;;http://x.example\x07\x00\r\x7f\x9b\u202eabc\u2066\u200f")
#: What a terminal would obey, in any printed text (newline and tab are fine).
RAW = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u061c\u200e\u200f\u2028-\u202e\u2066-\u2069"
                 "\ud800-\udfff]")


def _yaml(text: str) -> str:
    """``text`` as a YAML double-quoted scalar (JSON escapes are YAML escapes)."""
    return json.dumps(text)


def test_safe_text_escapes_what_a_terminal_obeys() -> None:
    shown = safe_text(HOSTILE)
    assert not RAW.search(shown) and "\n" not in shown
    for escape in ("\\x1b[31m", "\\x00", "\\r", "\\x7f", "\\x9b", "\\u202e", "\\u2066",
                   "\\u200f", "\\x07"):
        assert escape in shown
    assert "[/bogus]" in shown  # markup is left to safe_markup
    assert safe_text("two\nlines\tand a tab", lines=True) == "two\nlines\tand a tab"
    assert safe_text("two\nlines") == "two\\nlines"
    assert safe_text("a lone surrogate \udc80") == "a lone surrogate \\udc80"
    assert safe_text("room 621, Büro 3") == "room 621, Büro 3"  # ordinary text is untouched


def test_safe_markup_prints_markup_as_written() -> None:
    console = Console(file=io.StringIO(), force_terminal=True, color_system="truecolor",
                      width=400)
    console.print(f"[bold]name[/] {safe_markup(HOSTILE)}", highlight=False)
    out = console.file.getvalue()  # type: ignore[attr-defined]
    assert "[/bogus][/][/x] [link=https://x.example]click[/link] [bold red]loud" in out
    assert "\x1b]8;" not in out  # no hyperlink was made
    assert out.count("\x1b[") == 2  # rich's own bold on and off, nothing from the text


def test_safe_json_parses_to_the_same_value() -> None:
    doc = json.dumps({"name": HOSTILE + "\udc80"}, ensure_ascii=False)
    shown = safe_json(doc)
    assert not RAW.search(shown)
    assert json.loads(shown) == json.loads(doc)


# ---------------------------------------------------------------- through the CLI's argv


def _hostile_map(folder: Path) -> Path:
    """A map whose name, room ids and signs all carry :data:`HOSTILE`, with episodes."""
    path = folder / "ev[bold]il[link=x].yaml"
    path.write_text(f"""format: signnav-map/1
name: {_yaml("Evil " + HOSTILE)}
grid: |
  #########
  #.......#
  ##D#D####
labels:
  - {{cell: [2, 2], room: "101"}}
  - {{cell: [2, 4], room: {_yaml("1[/x]$^$" + HOSTILE[-12:])}}}
  - {{cell: [1, 1], sign: {_yaml("Rooms 101-103 to the right " + HOSTILE)}}}
defaults: {{view: 3, horizon: 200, start: [1, 1]}}
meta: {{note: {_yaml(HOSTILE)}}}
""", encoding="utf-8")
    path.with_name(path.name.removesuffix(".yaml") + ".episodes.yaml").write_text(
        "format: signnav-episodes/1\nepisodes:\n"
        f"  - {{start: [1, 1], goal: '101', command: {_yaml('Go to room 101 ' + HOSTILE)}}}\n"
        "  - {start: [1, 7], goal: '101', command: 'Go to room 101'}\n", encoding="utf-8")
    return path


def _robot(folder: Path, map_path: Path, options: str = "{}") -> Path:
    path = folder / "robot.yaml"
    path.write_text(f"""format: signnav-robot/1
map: {_yaml(map_path.name)}
frame: {{resolution: 1.0, origin: [0.0, 0.0], heading_deg: 0.0}}
calibration: {{cell: [1, 1], facing: right}}
policy: {{method: ours, llm: rules, llm_options: {options}}}
log: {_yaml("log[bold]" + HOSTILE.replace("/", "").replace(chr(0), "") + ".jsonl")}
""", encoding="utf-8")
    return path


def _cli(capsys: pytest.CaptureFixture[str], *argv: str, code: int = 0) -> str:
    status = main(list(argv))
    out, err = capsys.readouterr()
    both = out + err
    assert status == code, both
    assert not RAW.search(both), f"raw control text printed by {argv[:2]}: {both!r}"
    assert "Traceback" not in both and "MarkupError" not in both
    if code == 2:
        assert err.startswith("signnav: error: ") and err.count("\n") == 1, err
    return both


@pytest.fixture
def hostile(tmp_path: Path) -> Path:
    return _hostile_map(tmp_path)


def test_map_commands_show_names_and_labels_as_written(
        capsys: pytest.CaptureFixture[str], hostile: Path, tmp_path: Path) -> None:
    out = _cli(capsys, "map", "check", str(hostile))
    assert "[/bogus][/][/x]" in out and "\\x1b[31m" in out
    obj = json.loads(_cli(capsys, "map", "check", str(hostile), "--json"))
    assert obj["name"] == "Evil " + HOSTILE  # JSON keeps the value, escaped
    out = _cli(capsys, "map", "show", str(hostile))
    assert "[/bogus]" in out and "room 1[/x]" in out and "\\u202e" in out
    assert "Rooms 101-103 to the right [/bogus]" in out
    out = _cli(capsys, "map", "render", str(hostile), "--out", str(tmp_path / "m.png"))
    assert "[/bogus]" in out


def test_run_and_watch_show_names_as_written(capsys: pytest.CaptureFixture[str],
                                             hostile: Path) -> None:
    out = _cli(capsys, "run", "--map", str(hostile), "--episode", "0", "--method", "ours",
               "--picture", str(hostile.with_name("p.png")), "--figure",
               str(hostile.with_name("f.png")))
    assert "reached room 101" in out and "Evil [/bogus]" in out
    assert hostile.with_name("f.png").stat().st_size > 0
    _cli(capsys, "run", "--map", str(hostile), "--episode", "0", "--method", "ours", "--json")
    _cli(capsys, "run", "--map", str(hostile), "--goal", "Go to room 101", "--watch",
         "--watch-delay", "0", "--method", "llm-only")
    # a user error that names the map is one escaped line
    out = _cli(capsys, "run", "--map", str(hostile), "--goal", "Go to room 999", code=2)
    assert "Evil [/bogus]" in out


def test_deploy_shows_config_and_map_text_as_written(capsys: pytest.CaptureFixture[str],
                                                     hostile: Path, tmp_path: Path) -> None:
    robot = _robot(tmp_path, hostile)
    out = _cli(capsys, "deploy", "--config", str(robot), "--goal", "Go to room 101",
               "--picture", str(tmp_path / "d.png"))
    assert "reached room 101" in out and "Evil [/bogus]" in out
    _cli(capsys, "deploy", "--config", str(robot), "--goal", "Go to room 101", "--json")
    out = _cli(capsys, "deploy", "--config", str(robot), "--goal", "Go to room 999", code=2)
    assert "[/bogus]" in out
    robot = _robot(tmp_path, hostile, options=f"{{{_yaml(HOSTILE)}: 1}}")
    out = _cli(capsys, "deploy", "--config", str(robot), "--goal", "Go to room 101", code=2)
    assert "[/bogus]" in out


def test_bench_and_its_reports_show_names_as_written(capsys: pytest.CaptureFixture[str],
                                                     hostile: Path, tmp_path: Path) -> None:
    out_dir = tmp_path / "b[bold]\x1b[31m"
    out = _cli(capsys, "bench", "--env", str(hostile), "--out", str(out_dir), "--methods",
               "ours,frontier", "--workers", "1")
    assert "ev[bold]il[link=x]" in out.lower() or "Ev[bold]il[link=x]" in out
    _cli(capsys, "bench-report", str(out_dir))
    _cli(capsys, "report", str(out_dir), "--no-replays")
    _cli(capsys, "bench-plots", str(out_dir))


def test_predict_shows_a_model_answer_as_written(capsys: pytest.CaptureFixture[str],
                                                 hostile: Path,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    import signnav.reasoning as reasoning

    class Hostile:
        name = "hostile-" + HOSTILE

        def predict_region(self, snapshot: object, goal: str) -> RegionPrediction:
            return RegionPrediction(region="right", reasoning="because\n" + HOSTILE,
                                    pattern=HOSTILE, target=(1, 2), evidence="pattern")

    monkeypatch.setattr(reasoning, "make_reasoner", lambda *a, **k: Hostile())
    out = _cli(capsys, "predict", "--map", str(hostile), "--at", "1,1", "--goal", "101",
               "--show-prompt")
    assert "reasoning: because\\n[/bogus]" in out and "\\x1b[31mred" in out
    obj = json.loads(_cli(capsys, "predict", "--map", str(hostile), "--at", "1,1", "--goal",
                          "101", "--json"))
    assert obj["reasoning"] == "because\n" + HOSTILE


def test_reasoning_score_shows_case_names_and_answers_as_written(
        capsys: pytest.CaptureFixture[str], tmp_path: Path,
        monkeypatch: pytest.MonkeyPatch) -> None:
    import signnav.reasoning as reasoning

    class Hostile:
        name = "hostile"

        def predict_region(self, snapshot: object, goal: str) -> RegionPrediction:
            return RegionPrediction(region="left", reasoning=HOSTILE, pattern="")

    folder = tmp_path / "cases"
    folder.mkdir()
    (folder / "c.yaml").write_text(f"""format: signnav-map/1
name: c
grid: |
  #####
  #...#
  #####
labels: [{{cell: [1, 3], room: "103"}}]
meta:
  cases:
    - {{"id": {_yaml(HOSTILE)}, "at": [1, 1], "goal": "103", "view": 3, "answer": "right",
       "category": "sign"}}
""", encoding="utf-8")
    monkeypatch.setattr(reasoning, "make_reasoner", lambda *a, **k: Hostile())
    out = _cli(capsys, "reasoning", "score", str(folder), "-v")
    assert "MISS" in out and "[/bogus]" in out


def test_the_live_terminal_view_shows_answers_as_written(hostile: Path) -> None:
    from signnav.evaluation.runner import run_episode
    from signnav.visualisation.terminal import TerminalView
    from signnav.world.episodes import Episode
    from signnav.world.mapfile import load_map

    class Hostile:
        name = "hostile"

        def predict_region(self, snapshot: object, goal: str) -> RegionPrediction:
            return RegionPrediction(region="right", reasoning=HOSTILE, pattern=HOSTILE)

        def __getattr__(self, name: str) -> object:
            from signnav.reasoning import make_reasoner

            return getattr(make_reasoner("rules"), name)

    grid_map = load_map(hostile)
    console = Console(file=io.StringIO(), force_terminal=True, width=120, height=30)
    with TerminalView(console, title="ours on " + grid_map.name, delay=0) as view:
        run_episode(grid_map, Episode(start=(1, 7), goal="101", command="Go to room 101"),
                    method="signnav:rules=false", reasoner=Hostile(),  # type: ignore[arg-type]
                    observer=view)
    out = console.file.getvalue()  # type: ignore[attr-defined]
    assert "[/bogus]" in out and "\\x1b[31m" in out
    assert "\x00" not in out and "\u202e" not in out and "\x1b[31mred" not in out


def test_a_warning_is_one_escaped_line(capsys: pytest.CaptureFixture[str]) -> None:
    from signnav.cli import _warning

    _warning(UserWarning("Glyph 27 (\x1b) missing from font(s)\nDejaVu Sans."), UserWarning,
             "x.py", 1)
    err = capsys.readouterr().err
    assert err == "signnav: warning: Glyph 27 (\\x1b) missing from font(s) DejaVu Sans.\n"
