"""The text-noise measuring device: labels read the way OCR reads them, seeded, recorded."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from signnav.buildings.catalog import load_env
from signnav.cli import main
from signnav.errors import ConfigError
from signnav.text.ocr import OcrNoise, corrupt, parse_text_noise
from signnav.world.env import NavEnv

SIGN = "Rooms 607-609, 611-615, 621 to the right; Rooms 631-633, 641, 646 to the left."


@pytest.mark.parametrize(("spec", "want"), [
    ("none", None), ("ocr:rate=0.1", OcrNoise(0.1, 0)), ("ocr:rate=0.3:seed=7", OcrNoise(0.3, 7)),
    ("ocr:seed=2:rate=0", OcrNoise(0.0, 2)), (" ocr:rate=1 ", OcrNoise(1.0, 0)),
])
def test_specs(spec: str, want: OcrNoise | None) -> None:
    assert parse_text_noise(spec) == want


@pytest.mark.parametrize("spec", ["", "ocr", "ocr:rate=", "ocr:rate=x", "ocr:rate=-0.1",
                                  "ocr:rate=1.5", "ocr:rate=nan", "ocr:rate=0.1:seed=-1",
                                  "ocr:rate=0.1:seed=1.5", "ocr:rate=0.1:rate=0.2",
                                  "ocr:rate=0.1:speed=2", "blur:rate=0.1", "ocr:0.1"])
def test_a_malformed_spec_says_what_is_allowed(spec: str) -> None:
    with pytest.raises(ConfigError, match=r"ocr:rate=Q\[:seed=S\]"):
        parse_text_noise(spec)


def test_corruption_is_seeded_and_grows_with_the_rate() -> None:
    def read(rate: float, seed: int) -> str:
        return corrupt(SIGN, rate, np.random.default_rng(seed))

    assert read(0.0, 1) == SIGN
    assert read(0.1, 1) == read(0.1, 1) and read(0.1, 1) != read(0.1, 2)
    diffs = {q: np.mean([sum(a != b for a, b in zip(read(q, s), SIGN, strict=False))
                         + abs(len(read(q, s)) - len(SIGN)) for s in range(40)])
             for q in (0.05, 0.1, 0.3)}
    assert 0 < diffs[0.05] < diffs[0.1] < diffs[0.3]
    # what OCR does: confusions, drops, doubles; arrows and pictograms lost
    many = [corrupt("0158 ← 0158 → 0158", 0.5, np.random.default_rng(s)) for s in range(50)]
    assert any("O" in t or "I" in t or "S" in t or "B" in t for t in many)
    assert sum(t.count("←") + t.count("→") for t in many) < 100


def test_the_env_reads_noisy_labels_and_keeps_the_true_goal() -> None:
    m = load_env("small-h-shape")
    clean = NavEnv(m, view=11)
    noisy = NavEnv(m, view=11, text_noise="ocr:rate=0.5:seed=3")
    a, _ = clean.reset(seed=4, options={"goal": "Go to room 10"})
    b, _ = noisy.reset(seed=4, options={"goal": "Go to room 10"})
    again, _ = noisy.reset(seed=4, options={"goal": "Go to room 10"})
    texts = [(lab["room"], lab["sign"]) for lab in b["labels"]]
    assert texts == [(lab["room"], lab["sign"]) for lab in again["labels"]]  # same seed
    assert texts != [(lab["room"], lab["sign"]) for lab in a["labels"]]
    assert noisy.goal == "10" and (noisy.goal_mask == clean.goal_mask).all()
    other, _ = noisy.reset(seed=5, options={"goal": "Go to room 10"})
    assert texts != [(lab["room"], lab["sign"]) for lab in other["labels"]]


def test_a_noisy_reading_carries_its_characters_reliability_whatever_its_length() -> None:
    """The confidence of a reading is what an OCR engine of that error rate reports (the
    mean of its characters' probabilities, 1 - Q), not the chance that all of a long
    sign's characters come through (0.9 ** 40 is 0.01: a sign read rightly would weigh as
    hardly read)."""
    from signnav.agent.memory import AgentMemory
    from signnav.world.env import _misread

    rng = np.random.default_rng(0)
    item = {"cell": np.array([2, 3]), "room": "", "sign": SIGN}
    short = {"cell": np.array([2, 4]), "room": "12", "sign": ""}
    for rate in (0.1, 0.3):
        assert _misread(item, rate, rng)["confidence"] == pytest.approx(1.0 - rate)
        assert _misread(short, rate, rng)["confidence"] == pytest.approx(1.0 - rate)
    # one reading of a sign at Q = 0.1 is a sign the agent is 0.9 sure of
    memory = AgentMemory((8, 8))
    obs = {"position": np.array([2, 2]), "occupancy": np.zeros((3, 3), dtype=np.int8),
           "kinds": np.zeros((3, 3), dtype=np.int8),
           "labels": ({**item, "confidence": 0.9},)}
    memory.update(obs)
    assert memory.confidence[(2, 3)] == pytest.approx(0.9)


def test_bench_records_the_text_noise_and_a_folder_keeps_one(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "b"
    args = ["bench", "--env", "small-h-shape", "--methods", "frontier", "--episodes", "2",
            "--workers", "1", "--out", str(out), "--quiet"]
    assert main([*args, "--text-noise", "ocr:rate=0.2:seed=1"]) == 0
    assert json.loads((out / "bench.json").read_text())["text_noise"] == "ocr:rate=0.2:seed=1"
    capsys.readouterr()
    assert main([*args, "--text-noise", "ocr:rate=0.3"]) == 2
    err = capsys.readouterr().err
    assert "--text-noise ocr:rate=0.2:seed=1" in err and err.count("\n") == 1
    assert main(["run", "--env", "small-h-shape", "--episode", "0", "--text-noise",
                 "ocr:rate=2"]) == 2
    assert "rate must be in [0, 1]" in capsys.readouterr().err


@pytest.mark.parametrize(("text", "want"), [
    ("Rooms 1-5, l2 up", "Rooms 1-5, 12 up"),  # a first l before a digit is a 1
    ("Rooms 7-l0, 13", "Rooms 7-10, 13"),
    ("Rooms 13, 14 d0wn", "Rooms 13, 14 down"),
    ("Rooms 6-11 0wn", "Rooms 6-11 own"),  # a short lower-case word
    ("2nd floor, 1st floor", "2nd floor, 1st floor"),  # ordinals are left as they are
    ("B2-14, E1-203, 1D-103.C, 600A, 2F", "B2-14, E1-203, 1D-103.C, 600A, 2F"),  # real ids
])
def test_ocr_folding_puts_confused_characters_back(text: str, want: str) -> None:
    from signnav.text.rooms import fold_ocr

    assert fold_ocr(text) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Rooms 9, 10 let.", "left"), ("Rooms 13, 14 dow.", "down"), ("Rooms 13, 14 0wn", "down"),
    ("Rooms 1-5, l2 upp", "up"),
])
def test_a_direction_word_misread_by_a_letter_still_gives_its_way(text: str, want: str) -> None:
    from signnav.text.signs import read_sign

    clauses = read_sign(text)
    assert [w.heading for c in clauses for w in c.ways] == [want]


def test_a_short_word_two_direction_words_could_be_gives_no_way() -> None:
    from signnav.text.signs import read_sign

    # "est" is east or west with a letter dropped: no direction, no evidence
    assert not [w for c in read_sign("Rooms 9, 10 est") for w in c.ways]
