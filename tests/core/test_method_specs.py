"""One method, one name (issue 30 item 7): an option given twice is refused, and two
spellings of one method (``alpha=0.5`` and ``alpha=0.50``, options in another order)
are one method in records, in ``bench`` and in its folder."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from evaluation.conftest import write_building
from hostile import cli, one_line
from signnav.errors import ConfigError
from signnav.policies.base import method_name, split_method
from signnav.reasoning import make_reasoner
from signnav.registry import format_value, join_spec, parse_value, split_spec

DATA = Path(__file__).resolve().parents[1] / "data"
MAP = DATA / "maps" / "corridor.yaml"


@pytest.mark.parametrize("spec", ["ours:alpha=0.5:alpha=0.6", "ours:alpha=0.5:alpha=0.5",
                                  "ours:max-labels=3:max_labels=4"])
def test_an_option_given_twice_is_refused(spec: str) -> None:
    key = "max_labels" if "labels" in spec else "alpha"
    with pytest.raises(ConfigError, match=f"option '{key}' is given twice"):
        split_method(spec)


def test_a_backend_option_given_twice_is_refused() -> None:
    with pytest.raises(ConfigError, match="backend option 'accuracy' is given twice"):
        make_reasoner("simulated:accuracy=0.5:accuracy=1")


def test_a_method_given_twice_on_the_command_line_is_one_line(
        capsys: pytest.CaptureFixture[str]) -> None:
    ran = cli(capsys, "run", "--map", str(MAP), "--goal", "103", "--method",
              "ours:alpha=0.5:alpha=0.6")
    one_line(ran, needle="method option 'alpha' is given twice in 'ours:alpha=0.5:alpha=0.6'")


@pytest.mark.parametrize(("a", "b"), [
    ("ours:alpha=0.5", "ours:alpha=0.50"),
    ("ours:alpha=0.5", "ours:alpha=.5"),
    ("ours:alpha=0.9", "ours:alpha=9e-1"),
    ("ours:query=every-step:alpha=0.8", "ours:alpha=0.80:query=every-step"),
])
def test_two_spellings_of_one_method_have_one_name(a: str, b: str) -> None:
    assert method_name(a) == method_name(b)


def test_different_methods_keep_different_names() -> None:
    assert method_name("ours:alpha=0.5") != method_name("ours:alpha=0.6")
    assert method_name("ours") == "ours" and method_name("frontier") == "frontier"


@pytest.mark.parametrize("value", [0, 7, -3, 0.5, 1e-5, 0.1 + 0.2, 3.0, True, False,
                                   "every-step", "a b"])
def test_a_formatted_value_reads_back_as_itself(value: object) -> None:
    back = parse_value(format_value(value))
    assert back == value
    # A whole float is written as a whole number (option types make it a float again).
    whole_float = isinstance(value, float) and value.is_integer()
    assert type(back) is (int if whole_float else type(value))


def test_a_joined_spec_splits_back_to_its_options() -> None:
    options = {"query": "every-step", "alpha": 0.8, "fallback": True}
    assert split_spec(join_spec("ours", options)) == ("ours", options)


def test_a_record_is_named_by_the_one_spelling(capsys: pytest.CaptureFixture[str]) -> None:
    ran = cli(capsys, "run", "--map", str(MAP), "--goal", "103", "--method", "ours:alpha=0.50",
              "--json")
    assert ran.code == 0, ran.err
    assert json.loads(ran.out)["method"] == "ours:alpha=0.5"


def test_bench_runs_two_spellings_as_one_method(tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    path = write_building(tmp_path, "tiny", width=9, episodes=2)
    out = tmp_path / "out"
    both = cli(capsys, "bench", "--env", str(path), "--methods",
               "ours:alpha=0.5,ours:alpha=0.50", "--out", str(out), "--quiet")
    one_line(both, needle="methods 'ours:alpha=0.5' and 'ours:alpha=0.50' are one method "
                          "(ours:alpha=0.5)")
    first = cli(capsys, "bench", "--env", str(path), "--methods", "ours:alpha=0.50", "--out",
                str(out), "--quiet")
    assert first.code == 0, first.err
    again = cli(capsys, "bench", "--env", str(path), "--methods", "ours:alpha=.5", "--out",
                str(out), "--quiet")
    assert again.code == 0, again.err
    assert "ran 0 episodes (2 of 2 were done already)" in again.err, again.err
    manifest = json.loads((out / "bench.json").read_text(encoding="utf-8"))
    assert manifest["methods"] == ["ours:alpha=0.5"]
    methods = {json.loads(line)["method"]
               for line in (out / "results.jsonl").read_text(encoding="utf-8").splitlines()}
    assert methods == {"ours:alpha=0.5"}
