"""Exit 0 only for output that works (issue 28 item 4): a writer reads back what it wrote
(an annotated map and its episodes load and check as bench and run will check them, an
animation's frames decode), or fails in one line and leaves no partial file.

A file-size limit (``RLIMIT_FSIZE``) stands in for a full disk: the command runs in a
subprocess under it (and under the 1 GB memory cap).
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
from pathlib import Path

import pytest

from signnav.cli.common import kept_if_valid
from signnav.errors import EpisodeFormatError, OutputError
from tests.helpers import MEMORY_CAP, ROOT, Ran, one_line


def limited(*argv: str, file_bytes: int, cwd: Path) -> Ran:
    """``signnav ARGV`` with files it writes limited to ``file_bytes``."""
    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (file_bytes, file_bytes))
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))

    code = "import sys; from signnav.cli import main; sys.exit(main(sys.argv[1:]))"
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "MPLBACKEND": "Agg",
           "OPENBLAS_NUM_THREADS": "1"}
    done = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True,
                          timeout=120, env=env, cwd=cwd, preexec_fn=limit)
    return Ran(done.returncode, done.stdout, done.stderr)


@pytest.mark.parametrize("suffix", [".gif", ".mp4"])
@pytest.mark.parametrize("file_bytes", [1024, 4096])
def test_an_animation_cut_short_is_an_error_and_is_removed(suffix: str, file_bytes: int,
                                                           tmp_path: Path) -> None:
    if suffix == ".mp4":
        pytest.importorskip("imageio_ffmpeg")
    out = tmp_path / f"a{suffix}"
    ran = limited("run", "--env", "small-h-shape", "--episode", "0", "--method", "ours",
                  "--animation", str(out), file_bytes=file_bytes, cwd=tmp_path)
    one_line(ran, needle="the animation could not be written whole")
    assert not out.exists()


def test_an_animation_that_fits_is_kept_and_decodes(tmp_path: Path) -> None:
    out = tmp_path / "a.gif"
    ran = limited("run", "--env", "small-h-shape", "--episode", "0", "--method", "ours",
                  "--animation", str(out), file_bytes=50_000_000, cwd=tmp_path)
    assert ran.code == 0, ran.err
    from PIL import Image

    with Image.open(out) as img:
        assert getattr(img, "n_frames", 1) > 1


@pytest.mark.slow
def test_an_annotation_cut_short_is_an_error_and_leaves_nothing(tmp_path: Path) -> None:
    # A real plan that annotates into rooms (a sandbox with no rooms is refused before
    # anything is written, so it would not reach the write).
    plans = ROOT / "src" / "signnav" / "data" / "real" / "plans"
    for name in ("hospital-aws.yaml", "hospital-aws.pgm"):
        (tmp_path / name).write_bytes((plans / name).read_bytes())
    ran = limited("map", "annotate", str(tmp_path / "hospital-aws.yaml"), "--out",
                  str(tmp_path / "out" / "a.yaml"), "--episodes", "1", file_bytes=2048,
                  cwd=tmp_path)
    one_line(ran, needle="does not load back")
    assert list((tmp_path / "out").iterdir()) == []


def test_written_files_that_do_not_load_back_are_removed(tmp_path: Path) -> None:
    files = [tmp_path / "m.yaml", tmp_path / "m.episodes.yaml"]

    def write() -> None:
        for f in files:
            f.write_text("junk", encoding="utf-8")
        raise EpisodeFormatError(f"{files[1]}:1: an episodes file starts with 'format: ...'")

    with pytest.raises(OutputError, match=r"does not load back .*; nothing is kept"):
        kept_if_valid(files, write)
    assert not any(f.exists() for f in files)
    kept_if_valid(files, lambda: files[0].write_text("ok", encoding="utf-8"))
    assert files[0].read_text(encoding="utf-8") == "ok"
