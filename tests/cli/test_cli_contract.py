"""The CLI's contract, for every command it has: a missing file, a folder, a file that
is not UTF-8, a bad value for each option, an unknown environment, method or backend is
one line on stderr and exit status 2, never a traceback (nor exit 1).

Commands and their parameters are discovered from the typer app, so a new command is
covered once it has a working invocation in :data:`BASE` (a test fails until it has).
"""

from __future__ import annotations

import re
import shutil
from dataclasses import dataclass, field
from pathlib import Path

import pytest
import typer.main
from PIL import Image

from signnav.buildings.annotate.drawn import draw_plan
from signnav.cli import _load_commands, main
from signnav.cli.app import app
from tests.helpers import CORRIDOR as MAP
from tests.helpers import DATA
from tests.helpers import ROBOT_EXAMPLE as ROBOT

MISSING = "@missing"
FOLDER = "@folder"
NOT_UTF8 = "@not-utf8"
#: Values every parameter gets in place of its good one (the markers are files made below).
BAD_VALUES = ("", "abc", "-1", "0", "99999999999999999999", "nan", "1,2,3", "x" * 300,
              MISSING, FOLDER, NOT_UTF8)
#: Parameters that name an input file or folder: a missing one, a folder (where a file
#: is wanted) or a file that is not UTF-8 must be refused.
INPUT_PATHS = {("run", "map_path"), ("predict", "map_path"), ("predict", "seen"),
               ("bench", "env"), ("bench-report", "folders"), ("map check", "path"),
               ("map show", "path"), ("map render", "source"), ("reasoning score", "folder"),
               ("report", "folder"), ("bench-plots", "folder"), ("deploy", "config"),
               ("map annotate", "plan")}


@dataclass
class Invocation:
    """A command line that works: its positionals by parameter name, then its options."""

    command: list[str]
    positionals: dict[str, str] = field(default_factory=dict)
    options: dict[str, list[str]] = field(default_factory=dict)

    def argv(self, param: str | None = None, opt: str | None = None,
             value: str | None = None) -> list[str]:
        args = list(self.command)
        for name, good in self.positionals.items():
            args.append(value if name == param and value is not None else good)
        for flag, values in self.options.items():
            if flag == opt:
                continue
            for v in values:
                args += [flag, v]
        if opt is not None and value is not None:
            args += [opt, value]
        return args


def base(root: Path) -> dict[str, Invocation]:
    """A working invocation of every command (files under ``root``)."""
    return {
        "run": Invocation(["run"], options={"--map": [str(MAP)], "--goal": ["Go to room 103"]}),
        "bench": Invocation(["bench"], options={
            "--env": [str(root / "b" / "corridor.yaml")], "--methods": ["frontier"],
            "--episodes": ["1"], "--workers": ["1"], "--out": [str(root / "bench-out")]}),
        "bench-report": Invocation(["bench-report"], {"folders": str(root / "done")},
                                   {"--out": [str(root / "merged")]}),
        "predict": Invocation(["predict"], options={"--map": [str(MAP)], "--at": ["1,1"],
                                                    "--goal": ["103"]}),
        "envs": Invocation(["envs"]),
        "methods": Invocation(["methods"]),
        "backends": Invocation(["backends"]),
        "sensors": Invocation(["sensors"]),
        "perceptions": Invocation(["perceptions"]),
        "map check": Invocation(["map", "check"], {"path": str(MAP)}),
        "map show": Invocation(["map", "show"], {"path": str(MAP)}),
        "map render": Invocation(["map", "render"], {"source": str(MAP)},
                                 {"--out": [str(root / "map.png")], "--dpi": ["20"]}),
        "reasoning score": Invocation(["reasoning", "score"], {"folder": str(root / "cases")}),
        "report": Invocation(["report"], {"folder": str(root / "done")},
                             {"--out": [str(root / "report.html")], "--frames": ["2"]}),
        "bench-plots": Invocation(["bench-plots"], {"folder": str(root / "done")},
                                  {"--out": [str(root)]}),
        "deploy": Invocation(["deploy"], options={"--config": [str(root / "robot.yaml")],
                                                  "--goal": ["Go to room 10"]}),
        "map annotate": Invocation(["map", "annotate"], {"plan": str(root / "plan.yaml")},
                                   {"--out": [str(root / "annotated.yaml")],
                                    "--episodes": ["1"]}),
        "map import-levels": Invocation(["map", "import-levels"], options={
            "--floor": [f"1={MAP}", f"2={MAP}"], "--link": ["lift:3 1:1,1 2:1,1"],
            "--out": [str(root / "levels.yaml")]}),
    }


def commands() -> dict[str, list[tuple[str, str | None, bool]]]:
    """Every command of the app: its (parameter, option flag or None, is_flag) list."""
    _load_commands()
    found: dict[str, list[tuple[str, str | None, bool]]] = {}

    def walk(cmd: object, prefix: list[str]) -> None:
        subs = getattr(cmd, "commands", None)
        if subs:
            for name, sub in subs.items():
                walk(sub, [*prefix, name])
            return
        found[" ".join(prefix)] = [
            (p.name or "", p.opts[0] if p.param_type_name == "option" else None,
             bool(getattr(p, "is_flag", False)))
            for p in getattr(cmd, "params", [])]

    walk(typer.main.get_command(app), [])
    return found


COMMANDS = commands()
CASES = [(cmd, name, opt, value) for cmd, params in COMMANDS.items()
         for name, opt, is_flag in params if not is_flag for value in BAD_VALUES]


@pytest.fixture(scope="module")
def root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("contract")
    (root / "b").mkdir()
    shutil.copy(MAP, root / "b" / "corridor.yaml")
    (root / "b" / "corridor.episodes.yaml").write_text(
        "format: signnav-episodes/1\nepisodes:\n"
        '  - {start: [1, 1], goal: "103", command: "Go to room 103"}\n', encoding="utf-8")
    (root / "cases").mkdir()
    shutil.copy(DATA / "reasoning" / "corridor-odd-even.yaml", root / "cases")
    shutil.copy(ROBOT, root / "robot.yaml")
    # a nav2 map of a drawn corridor with three offices a side (the tb3 sandbox is one
    # arena round its pillars: no rooms to annotate)
    Image.fromarray(draw_plan(pixel_m=0.05, rooms_a_side=3).image).save(root / "plan.pgm")
    (root / "plan.yaml").write_text("image: plan.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                    "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                                    encoding="utf-8")
    (root / "not-utf8.yaml").write_bytes(b"format: signnav-map/1\nname: \xff\xfe\x00bad\n")
    assert main(["bench", "--env", str(root / "b" / "corridor.yaml"), "--methods", "frontier",
                 "--workers", "1", "--quiet", "--out", str(root / "done")]) == 0
    return root


def resolve(value: str, root: Path, scratch: Path) -> str:
    """A marker as a path of its own for this test (a command may write to it)."""
    folder = scratch / "empty-folder"
    folder.mkdir(exist_ok=True)
    latin = scratch / "not-utf8.yaml"
    latin.write_bytes((root / "not-utf8.yaml").read_bytes())
    return {MISSING: str(scratch / "no-such-file.yaml"), FOLDER: str(folder),
            NOT_UTF8: str(latin)}.get(value, value)


def call(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str]:
    capsys.readouterr()
    try:
        code = main(argv)
    except BaseException as exc:  # anything escaping main is a traceback for a user
        pytest.fail(f"{argv[:3]}...: {type(exc).__name__} escaped main: {exc!s:.300}")
    return code, capsys.readouterr().err


def check_error(code: int, err: str, what: str) -> None:
    assert code in (0, 2), f"{what}: exit {code}: {err[-500:]}"
    assert "Traceback" not in err, f"{what}: {err[-500:]}"
    if code == 2:
        lines = err.splitlines()
        errors = [line for line in lines if line.startswith("signnav: error:")]
        assert len(errors) == 1 and lines[-1] == errors[0], f"{what}: {err[-500:]}"
        assert all(line.startswith("signnav: ") for line in lines), f"{what}: {err[-500:]}"


def test_every_command_has_a_working_invocation(root: Path, capsys: pytest.CaptureFixture[str],
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(root)
    invocations = base(root)
    assert set(COMMANDS) <= set(invocations), "add the new command(s) to BASE: " \
        f"{sorted(set(COMMANDS) - set(invocations))}"
    for name in COMMANDS:
        code, err = call(invocations[name].argv(), capsys)
        assert code == 0, f"{name}: {err}"


@pytest.mark.slow
@pytest.mark.parametrize(("command", "param", "opt", "value"), CASES,
                         ids=[f"{c}-{p}-{v[:8] or 'empty'}" for c, p, _, v in CASES])  # fmt: skip
def test_a_bad_value_is_one_line_and_exit_2(
        command: str, param: str, opt: str | None, value: str, root: Path, tmp_path: Path,
        capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)  # an output path of "" lands in a scratch folder
    invocation = base(root)[command]
    argv = invocation.argv(param, opt, resolve(value, root, tmp_path))
    code, err = call(argv, capsys)
    check_error(code, err, " ".join(argv)[:200])
    if (command, param) in INPUT_PATHS and value in (MISSING, FOLDER, NOT_UTF8, ""):
        assert code == 2, f"{' '.join(argv)}: a bad input path must be refused"


UNKNOWN_NAMES = [
    ["run", "--env", "no-such-env", "--goal", "103"],
    ["run", "--map", str(MAP), "--goal", "103", "--method", "no-such-method"],
    ["run", "--map", str(MAP), "--goal", "103", "--method", "ours", "--llm", "no-such-backend"],
    ["run", "--map", str(MAP), "--goal", "103", "--method", "ours:no_such_option=1"],
    ["run", "--map", str(MAP), "--goal", "103", "--method", "frontier:x=1"],
    ["run", "--map", str(MAP), "--goal", "103", "--method", "ours:alpha=abc"],
    ["run", "--map", str(MAP), "--goal", "103", "--method", "ours:alpha=0.5:alpha=0.6"],
    ["run", "--map", str(MAP), "--goal", "103", "--sensor", "cone:fov=0"],
    ["run", "--map", str(MAP), "--goal", "103", "--sensor", "no-such-sensor"],
    ["bench", "--env", "no-such-env", "--out", "x"],
    ["bench", "--suite", "no-such-suite", "--out", "x"],
    ["bench", "--env", "small-h-shape", "--methods", "frontier,no-such", "--out", "x"],
    ["bench", "--env", "small-h-shape", "--methods", "ours", "--llm", "no-such", "--out", "x",
     "--workers", "1"],
    ["bench", "--env", "small-h-shape", "--methods", "ours", "--llm", "openai",
     "--llm-option", "max_retries=lots", "--out", "x", "--workers", "1"],
    ["predict", "--env", "no-such-env", "--at", "1,1", "--goal", "103"],
    ["predict", "--map", str(MAP), "--at", "1,1", "--goal", "103", "--llm", "no-such"],
    ["predict", "--map", str(MAP), "--at", "1,1", "--goal", "103", "--llm", "openai",
     "--base-url", "http://127.0.0.1:9/v1", "--llm-option", "timeout_s=-1"],
    ["reasoning", "score", str(DATA / "reasoning"), "--llm", "no-such"],
    ["map", "render", "no-such-env", "--out", "x.png"],
    ["no-such-command"],
]


@pytest.mark.parametrize("argv", UNKNOWN_NAMES, ids=[" ".join(a[:2]) for a in UNKNOWN_NAMES])
def test_unknown_names_are_one_line_and_exit_2(argv: list[str], tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str],
                                               monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    code, err = call(argv, capsys)
    check_error(code, err, " ".join(argv))
    assert code == 2


def writers(root: Path, out: Path) -> dict[str, tuple[list[str], list[Path]]]:
    """A command line of every command (and picture option) that writes files, and the
    files it writes."""
    run = ["run", "--map", str(MAP), "--goal", "Go to room 103"]
    bench = ["--env", str(root / "b" / "corridor.yaml"), "--methods", "frontier,ours",
             "--workers", "1", "--quiet"]
    tables = ["summary.json", "table.md", "table.tex"]
    return {
        "run --picture": ([*run, "--picture", str(out / "p.png")], [out / "p.png"]),
        "run --figure": ([*run, "--figure", str(out / "f.png")], [out / "f.png"]),
        "run --animation": ([*run, "--animation", str(out / "a.gif")], [out / "a.gif"]),
        "map render": (["map", "render", str(MAP), "--out", str(out / "m.png"), "--dpi", "20"],
                       [out / "m.png"]),
        "map annotate": (["map", "annotate", str(root / "plan.yaml"), "--out",
                          str(out / "a.yaml"), "--episodes", "1"],
                         [out / "a.yaml", out / "a.episodes.yaml"]),
        "map import-levels": (["map", "import-levels", "--floor", f"1={MAP}", "--floor",
                               f"2={MAP}", "--link", "lift:3 1:1,1 2:1,1", "--out",
                               str(out / "b.yaml")], [out / "b.yaml"]),
        "bench": (["bench", *bench, "--out", str(out / "b")],
                  [out / "b" / name for name in ("results.jsonl", *tables)]),
        "bench-report": (["bench-report", str(root / "done"), "--out", str(out / "m")],
                         [out / "m" / name for name in tables]),
        "report": (["report", str(root / "done"), "--out", str(out / "r.html")],
                   [out / "r.html"]),
        "bench-plots": (["bench-plots", str(root / "done"), "--out", str(out)],
                        [out / "spl_sr.png", out / "steps.png"]),  # frontier asks nothing
        "deploy": (["deploy", "--config", str(root / "robot.yaml"), "--goal", "Go to room 10",
                    "--picture", str(out / "d.png"), "--save-calibration",
                    str(out / "cal.json")],
                   [Path("deploy-small-h-shape.jsonl"), out / "d.png", out / "cal.json"]),
        "deploy --log": (["deploy", "--config", str(root / "robot.yaml"), "--goal",
                          "Go to room 10", "--log", str(out / "log.jsonl")],
                         [out / "log.jsonl"]),
    }


WRITERS = sorted(writers(Path("r"), Path("o")))


@pytest.mark.parametrize("name", WRITERS)
def test_every_command_that_writes_says_what_it_wrote(
        name: str, root: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    argv, files = writers(root, tmp_path / "out")[name]
    (tmp_path / "out").mkdir()
    capsys.readouterr()
    assert main(argv) == 0
    printed = "\n".join(capsys.readouterr())
    # Each on one line (never wrapped): "wrote A (...) and B", "...; wrote A, B, C".
    said = {token for line in printed.splitlines() if "wrote " in line
            for token in re.split(r"[\s,()]+", line.partition("wrote ")[2])}
    for path in files:
        assert path.is_file(), path
        assert str(path) in said, f"{name} wrote {path} without saying so: {printed[-600:]}"
@pytest.mark.parametrize(("command", "registry"), [("methods", "signnav.policies:POLICIES"),
                                                   ("backends", "signnav.reasoning:REASONERS"),
                                                   ("sensors",
                                                    "signnav.world.observation:SENSORS"),
                                                   ("perceptions",
                                                    "signnav.perception:PERCEPTIONS")])
def test_every_registered_plugin_is_listed_with_its_options(
        command: str, registry: str, capsys: pytest.CaptureFixture[str]) -> None:
    import importlib
    import json

    from signnav.options import option_names

    module, name = registry.split(":")
    table = getattr(importlib.import_module(module), name)
    capsys.readouterr()
    assert main([command]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split(":")[0] for line in lines] == table.names()
    assert main([command, "--json"]) == 0
    listed = json.loads(capsys.readouterr().out)
    assert [e["name"] for e in listed] == table.names()
    for entry, line in zip(listed, lines, strict=True):
        config = table.entry(entry["name"]).config
        names = [o["name"] for o in entry["options"]]
        assert sorted(names) == (option_names(config) if config is not None else [])
        assert all(f"{n}=" in line or f"{n} (" in line for n in names)  # one line, all


@pytest.mark.parametrize("command", ["run", "bench"])
def test_help_names_the_methods(command: str, capsys: pytest.CaptureFixture[str]) -> None:
    from signnav.policies import POLICIES

    assert main([command, "--help"]) == 0
    text = " ".join(capsys.readouterr().out.split())
    assert all(name in text for name in POLICIES.names()) and "signnav methods" in text
