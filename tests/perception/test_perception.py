"""Reading the camera's frames: the OCR pipeline, where readings go, bad inputs."""

from __future__ import annotations

import logging

import numpy as np
import pytest

from signnav.agent.memory import AgentMemory
from signnav.errors import ConfigError, SignnavError, UnknownNameError
from signnav.evaluation.runner import run_episode
from signnav.perception import OcrPerception, PerceptionSpec, make_perception, parse_perception
from signnav.perception.engines import TextLine
from signnav.perception.reader import PlateReader, interpret, plate_text
from signnav.world.camera import CameraRig, ImageFrame
from signnav.world.cells import Action
from signnav.world.episodes import Episode
from tests.helpers import corridor_map


def test_perception_specs() -> None:
    assert parse_perception(None) == PerceptionSpec()
    assert str(parse_perception("ocr")) == "ocr:engine=rapidocr"
    assert str(parse_perception("ocr:engine=tesseract")) == "ocr:engine=tesseract"
    with pytest.raises(UnknownNameError, match="rapidocr, tesseract"):
        parse_perception("ocr:engine=easyocr")
    for bad in ("sonar", "ocr:lang=de", "truth:x=1"):
        with pytest.raises(SignnavError):
            parse_perception(bad)


def test_ocr_needs_the_camera_sensor() -> None:
    from signnav.world.observation import parse_sensor

    with pytest.raises(ConfigError, match="--sensor camera"):
        make_perception("ocr", sensor=parse_sensor("window"))


@pytest.mark.parametrize(("text", "room", "sign"), [
    ("607", "607", None), ("Room 607", "607", None), ("ROOM 6O7", "607", None),
    ("Room 600A", "600A", None), ("45-621", "45-621", None),
    ("Rooms 601-615 to the left", None, "Rooms 601-615 to the left"),
    ("", None, None), ("~~", None, None), ("Exit", None, None),
])
def test_a_plate_reads_as_a_room_a_sign_or_nothing(text: str, room: str | None,
                                                   sign: str | None) -> None:
    assert interpret(text) == (room, sign)


def test_lines_of_a_plate_join_into_clauses() -> None:
    lines = [TextLine((0, 40, 90, 60), "Rooms 631-641 left", 0.8),
             TextLine((0, 0, 90, 20), "Rooms 601-615 to the", 0.9),
             TextLine((0, 20, 90, 40), "right", 1.0)]
    text, conf = plate_text(lines)
    assert text == "Rooms 601-615 to the right; Rooms 631-641 left"
    assert 0.8 < conf < 0.9


def test_readings_of_one_cell_are_fused_and_the_best_wins() -> None:
    mem = AgentMemory((5, 5))
    window = {"position": np.array([2, 2]), "occupancy": np.zeros((3, 3), np.int8),
              "kinds": np.zeros((3, 3), np.int8)}

    def read(room: str, conf: float) -> bool:
        item = {"cell": np.array([0, 2]), "room": room, "sign": "", "confidence": conf}
        return mem.update({**window, "labels": (item,)})

    assert read("607", 0.6)
    first = mem.confidence[(0, 2)]
    assert not read("607", 0.6)  # the same text: more sure, not new
    assert mem.confidence[(0, 2)] > first
    assert not read("601", 0.5)  # a weaker rival lowers the confidence only
    assert mem.labels[(0, 2)].room == "607"
    assert read("601", 0.95) and mem.labels[(0, 2)].room == "601"
    assert mem.rooms_seen == 1


@pytest.fixture(scope="module")
def rapidocr() -> object:
    pytest.importorskip("rapidocr_onnxruntime")
    from signnav.perception.engines import make_engine

    return make_engine("rapidocr")


def test_rapidocr_reads_a_door_plate_and_places_it_at_its_door(rapidocr: object) -> None:
    m = corridor_map()
    rig = CameraRig(m, fov=90, range_cells=16, size=(640, 360), cameras=4)
    reader = PlateReader(rapidocr)  # type: ignore[arg-type]
    readings = reader.read(rig.frames((4, 10), Action.RIGHT), m.kinds)
    rooms = {r.room: r for r in readings if r.room}
    assert "103" in rooms
    assert rooms["103"].cell == (1, 10)
    assert rooms["103"].confidence > 0.9
    # Read once: the same view again reads nothing new (cached by plate and band).
    assert not [r for r in reader.read(rig.frames((4, 10), Action.RIGHT), m.kinds) if r.room]


def test_an_ocr_episode_reaches_its_goal_on_what_was_read(rapidocr: object) -> None:
    m = corridor_map()
    ep = Episode(start=(3, 2), goal="", command="Go to room 104")
    record = run_episode(m, ep, method="signnav", sensor="camera:size=480x270",
                         perception="ocr")
    assert record.success
    stats = record.extra["perception"]
    assert stats["reads"] > 0 and stats["readings"] > 0


def test_bad_frames_are_skipped_and_logged(rapidocr: object,
                                           caplog: pytest.LogCaptureFixture) -> None:
    eyes = make_perception("ocr", sensor=None)
    assert isinstance(eyes, OcrPerception)
    eyes.reset((10, 24))
    window = {"position": np.array([3, 3]), "occupancy": np.zeros((3, 3), np.int8),
              "kinds": np.zeros((3, 3), np.int8)}
    black = ImageFrame.of(np.zeros((120, 160, 3), np.uint8), depth_m=None, camera=0,
                          x=3.5, y=3.5, yaw=0.0, fov=90, cell_m=0.5, range_m=8)
    glare = ImageFrame.of(np.full((120, 160), 255, np.uint8), depth_m=np.ones(160), camera=1,
                          x=3.5, y=3.5, yaw=0.0, fov=90, cell_m=0.5, range_m=8)
    with caplog.at_level(logging.WARNING):
        out = eyes.perceive({**window, "frames": (black, glare), "labels": ()})
        assert out["labels"] == ()
        out = eyes.perceive({**window, "labels": ({"cell": np.array([1, 1]), "room": "9",
                                                   "sign": ""},)})
        assert out["labels"] == ()  # no frames: nothing read, and never the truth
    assert "black frame" in caplog.text and "all glare" in caplog.text
    assert "no camera frames" in caplog.text


def test_a_missing_engine_names_what_to_install(monkeypatch: pytest.MonkeyPatch) -> None:
    import builtins

    from signnav.perception.engines import RapidOcrEngine, TesseractEngine

    real = builtins.__import__

    def deny(name: str, *args: object, **kw: object) -> object:
        if name.startswith(("rapidocr_onnxruntime", "pytesseract")):
            raise ImportError(name)
        return real(name, *args, **kw)  # type: ignore[arg-type]

    monkeypatch.setattr(builtins, "__import__", deny)
    with pytest.raises(ConfigError, match="pip install rapidocr-onnxruntime"):
        RapidOcrEngine()
    with pytest.raises(ConfigError, match="apt-get install tesseract-ocr"):
        TesseractEngine()


@pytest.mark.parametrize("argv", [
    ["run", "--env", "small-plaza", "--episode", "0", "--perception", "ocr"],
    ["run", "--env", "small-plaza", "--episode", "0", "--sensor", "camera:fov=500"],
    ["run", "--env", "small-plaza", "--episode", "0", "--sensor", "camera",
     "--perception", "ocr:engine=nope"],
    ["bench", "--env", "small-plaza", "--methods", "frontier", "--episodes", "1",
     "--perception", "ocr", "--out", "{tmp}"],
])
def test_cli_perception_errors_are_one_line(argv: list[str], capsys: pytest.CaptureFixture[str],
                                            tmp_path: object) -> None:
    from signnav.cli import main

    code = main([a.replace("{tmp}", str(tmp_path)) for a in argv])
    _, err = capsys.readouterr()
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_the_reading_band_is_where_a_plate_shows_whole_and_its_text_big_enough() -> None:
    from types import SimpleNamespace

    from signnav.perception import reading_band

    # 90 degrees, 1280 x 720, at 1.3 m: a plate up to 2.45 m shows whole from 2.04 m
    # (1.15 m / tan 29.4 deg); 7 cm text is 9 px tall out to 4.98 m (640 px focal).
    cam = SimpleNamespace(fov=90.0, width=1280, height=720, z_m=1.3, range_m=8.0, cell_m=0.5,
                          focal=640.0)
    near, far = reading_band(cam)  # type: ignore[arg-type]
    assert abs(near - 2.0444 / 0.5) < 1e-3 and abs(far - 4.9778 / 0.5) < 1e-3
    near, far = reading_band(SimpleNamespace(**{**vars(cam), "range_m": 3.0}))  # type: ignore[arg-type]
    assert far == 6.0  # no farther than the camera sees
