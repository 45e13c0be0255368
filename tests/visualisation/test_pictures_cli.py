"""``signnav run --figure/--animation/--watch``, ``signnav report`` and ``bench-plots``
through their argv: the files they write, and one-line errors with exit status 2."""

from __future__ import annotations

import importlib.util
import shutil
from pathlib import Path

import pytest
from PIL import Image

from tests.helpers import EXAMPLES, cli

OFFICES = ["run", "--env", "large-offices", "--episode", "0", "--method", "ours"]


def test_figure_at_steps(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "fig.png"
    code, stdout, err = cli(capsys, *OFFICES, "--figure", str(out), "--at-steps", "1,40,121")
    assert code == 0, err
    assert "ours on large-offices: reached" in stdout
    with Image.open(out) as im:
        w, h = im.size
    assert w > 1.5 * h  # three columns side by side


def test_figure_default_steps_and_no_belief(capsys: pytest.CaptureFixture[str],
                                           tmp_path: Path) -> None:
    with_belief, without = tmp_path / "ours.png", tmp_path / "frontier.png"
    assert cli(capsys, "run", "--env", "small-plaza", "--episode", "3", "--method", "ours",
               "--figure", str(with_belief))[0] == 0
    assert cli(capsys, "run", "--env", "small-plaza", "--episode", "3", "--method",
               "frontier", "--figure", str(without))[0] == 0
    with Image.open(with_belief) as a, Image.open(without) as b:
        # The belief row makes the figure taller than the seen row alone.
        assert a.size[1] > 1.5 * b.size[1]


def test_gif_animation_is_bounded(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "ep.gif"
    code, _, err = cli(capsys, "run", "--env", "noisy-polycam", "--episode", "0", "--method",
                       "ours", "--animation", str(out), "--frames", "25")
    assert code == 0, err
    with Image.open(out) as im:
        assert im.n_frames <= 25
        assert im.size[0] > 200 and im.size[1] > 200
    assert out.stat().st_size < 2_000_000


@pytest.mark.skipif(importlib.util.find_spec("imageio_ffmpeg") is None,
                    reason="imageio-ffmpeg is not installed (pip install 'signnav[pictures]')")
def test_mp4_animation(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "ep.mp4"
    code, _, err = cli(capsys, "run", "--env", "small-plaza", "--episode", "3", "--method",
                       "ours", "--animation", str(out))
    assert code == 0, err
    assert out.read_bytes()[4:8] == b"ftyp"


def test_watch_prints_plain_lines_when_not_a_terminal(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = cli(capsys, "run", "--env", "small-plaza", "--episode", "3", "--method",
                         "ours", "--watch", "--watch-delay", "0")
    assert code == 0, err
    lines = out.splitlines()
    assert lines[0].startswith("step 1: asked: region=")
    assert "\x1b[" not in out and lines[-1].startswith("ours on small-plaza: reached")


def test_report_and_plots(capsys: pytest.CaptureFixture[str], bench_dir: Path,
                          tmp_path: Path) -> None:
    out = tmp_path / "r.html"
    code, _, err = cli(capsys, "report", str(bench_dir), "--out", str(out), "--frames", "10")
    assert code == 0, err
    assert f"wrote {out}" in err and out.read_text(encoding="utf-8").startswith("<!DOCTYPE")
    code, _, err = cli(capsys, "bench-plots", str(bench_dir), "--out", str(tmp_path))
    assert code == 0, err
    for stem in ("spl_sr", "steps", "questions"):
        with Image.open(tmp_path / f"{stem}.png") as im:
            assert im.size[0] > 300


def _copy_bench(bench_dir: Path, tmp_path: Path) -> Path:
    folder = tmp_path / "copy"
    shutil.copytree(bench_dir, folder)
    return folder


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        ([*OFFICES, "--at-steps", "1,2"], "--at-steps needs --figure"),
        ([*OFFICES, "--figure", "{tmp}/f.png", "--at-steps", "a,b"], "--at-steps must be"),
        ([*OFFICES, "--figure", "{tmp}/f.png", "--at-steps", "1,500"],
         "--at-steps 500 is past the episode's last step (121)"),
        ([*OFFICES, "--animation", "{tmp}/a.avi"], "--animation must end in .gif or .mp4"),
        ([*OFFICES, "--animation", "{tmp}/a.gif", "--frames", "1"], "--frames must be"),
        ([*OFFICES, "--figure", "{tmp}/no/such/f.png"], "no folder"),
        ([*OFFICES, "--figure", "{tmp}/file.txt/f.png"], "no folder"),
        ([*OFFICES, "--figure", "{tmp}"], "is a folder"),
        (["run", "--env", "small-plaza", "--episode", "0", "--method", "oracle", "--figure",
          "{tmp}/f.png"], "keeps no seen grid"),
        (["run", "--map", "examples/corridor.yaml", "--goal", "103", "--start", "1,4",
          "--figure", "{tmp}/f.png"], "the episode took no steps (reached): nothing to draw"),
        (["report", "{tmp}/missing"], "no such folder"),
        (["report", "{tmp}"], "no results.jsonl here"),
        (["bench-plots", "{tmp}"], "no results.jsonl here"),
        (["report", "{bench}", "--out", "{tmp}/no/such/r.html"], "no folder"),
        (["report", "{bench}", "--frames", "0"], "--frames must be"),
    ],
)
def test_user_errors_are_one_line_exit_2(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                         bench_dir: Path, argv: list[str], needle: str) -> None:
    (tmp_path / "file.txt").write_text("x")
    args = [a.replace("{tmp}", str(tmp_path)).replace("{bench}", str(bench_dir))
            .replace("examples/", str(EXAMPLES) + "/") for a in argv]
    code, out, err = cli(capsys, *args)
    assert code == 2, err
    assert err.startswith("signnav: error: ") and err.count("\n") == 1, err
    assert needle in err
    assert "Traceback" not in err + out


def test_report_of_a_truncated_results_file(capsys: pytest.CaptureFixture[str],
                                            bench_dir: Path, tmp_path: Path) -> None:
    folder = _copy_bench(bench_dir, tmp_path)
    results = folder / "results.jsonl"
    lines = results.read_text(encoding="utf-8").splitlines(keepends=True)
    results.write_text("".join(lines[:-1]) + lines[-1][: len(lines[-1]) // 2],
                       encoding="utf-8")
    code, _, err = cli(capsys, "report", str(folder))
    assert code == 2 and err.count("\n") == 1
    assert f"results.jsonl:{len(lines)}: truncated line" in err


def test_report_of_a_corrupt_line_in_the_middle(capsys: pytest.CaptureFixture[str],
                                                bench_dir: Path, tmp_path: Path) -> None:
    folder = _copy_bench(bench_dir, tmp_path)
    results = folder / "results.jsonl"
    lines = results.read_text(encoding="utf-8").splitlines(keepends=True)
    lines[1] = lines[1][:20] + "\n"
    results.write_text("".join(lines), encoding="utf-8")
    code, _, err = cli(capsys, "report", str(folder))
    assert code == 2 and err.count("\n") == 1 and "results.jsonl:2: not an episode record" in err


def test_report_of_an_unknown_env(capsys: pytest.CaptureFixture[str], bench_dir: Path,
                                  tmp_path: Path) -> None:
    folder = _copy_bench(bench_dir, tmp_path)
    results = folder / "results.jsonl"
    text = results.read_text(encoding="utf-8")
    results.write_text(text.replace('"env": "small-plaza"', '"env": "atlantis"'),
                       encoding="utf-8")
    code, _, err = cli(capsys, "bench-plots", str(folder))
    assert code == 2 and err.count("\n") == 1
    assert "unknown environment 'atlantis'" in err


def test_report_of_an_empty_results_file(capsys: pytest.CaptureFixture[str],
                                         tmp_path: Path) -> None:
    (tmp_path / "results.jsonl").write_text("", encoding="utf-8")
    code, _, err = cli(capsys, "report", str(tmp_path))
    assert code == 2 and "no episode records yet" in err


def test_a_camera_animation_shows_what_the_cameras_saw_under_the_map(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    import numpy as np

    from signnav.visualisation.raster import PALETTE

    base = ["run", "--env", "small-hallways", "--episode", "0", "--method", "frontier"]
    plain, camera = tmp_path / "plain.gif", tmp_path / "camera.gif"
    assert cli(capsys, *base, "--animation", str(plain), "--frames", "6")[0] == 0
    code, _, err = cli(capsys, *base, "--sensor", "camera:size=320x180:cameras=2",
                       "--animation", str(camera), "--frames", "6")
    assert code == 0, err
    with Image.open(plain) as a, Image.open(camera) as b:
        assert b.size[1] >= a.size[1] + 100  # a strip of camera pictures under the map
        b.seek(b.n_frames - 1)
        pixels = np.asarray(b.convert("RGB")).reshape(-1, 3)
    greys = {tuple(c) for c in PALETTE[224:]}  # the camera's grey ramp
    shown = {tuple(p) for p in pixels[::7]} & greys
    assert len(shown) > 8  # a picture in many greys, not a blank strip


def test_camera_tap_boxes_what_was_read() -> None:
    import numpy as np

    from signnav.perception import PerceptionSpec
    from signnav.perception.reader import Reading
    from signnav.visualisation.capture import CameraTap
    from signnav.visualisation.raster import ROOM, camera_index
    from signnav.world.camera import ImageFrame

    frame = ImageFrame.of(np.full((180, 320, 3), 128, dtype=np.uint8), depth_m=None,
                          camera=0, x=1.5, y=1.5, yaw=0.0, fov=90.0, cell_m=1.0,
                          range_m=8.0)
    reading = Reading(cell=(1, 3), room="607", sign=None, confidence=0.9, text="607",
                      hung_on=(1, 3), face=0, distance_m=2.0, angle_deg=0.0, camera=0,
                      box=(100, 40, 160, 70))

    class Reader:
        spec = PerceptionSpec(kind="ocr")
        last = (reading,)

        def reset(self, shape: tuple[int, int]) -> None: ...

        def perceive(self, obs: dict[str, object]) -> dict[str, object]:
            return obs

        def stats(self) -> dict[str, object]:
            return {}

    tap = CameraTap(Reader())
    tap.perceive({"frames": (frame,)})
    assert tap.last is not None
    pictures, marks = tap.last
    assert marks == [[((100, 40, 160, 70), ROOM)]]  # the preview is the full frame here
    strip = camera_index(pictures, marks, 90)
    assert strip.shape == (90, 160)
    assert strip[20, 50:80].tolist() == [ROOM] * 30  # the box's top edge, at half size
    assert set(np.unique(strip)) == {ROOM, 224 + round(128 * 31 / 255)}
