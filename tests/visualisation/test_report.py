"""The HTML report: self-contained, Table I as the bench wrote it, replays that match."""

from __future__ import annotations

import base64
import io
import re
from pathlib import Path

import pytest
from PIL import Image

from signnav.evaluation.bench import MANIFEST_FILE, RESULTS_FILE, read_results
from signnav.evaluation.metrics import EpisodeRecord
from signnav.visualisation.report import build_report, load_bench, pick_episodes

NOTE = re.compile(r"<p class='note(?: bad)?'>(replay [^<]*|not replayed[^<]*)</p>")

IMG = re.compile(r"<img alt='([^']*)' src='data:(image/\w+);base64,([A-Za-z0-9+/=]+)'>")


@pytest.fixture(scope="module")
def page(bench_dir: Path) -> str:
    return build_report(bench_dir, max_frames=12)


def test_report_is_self_contained(page: str) -> None:
    assert not re.search(r"""(src|href)\s*=\s*['"]?(https?:|//)""", page)
    assert "<script" not in page and "<link" not in page
    assert page.count("<img") == len(IMG.findall(page))


def test_every_image_decodes(page: str) -> None:
    images = IMG.findall(page)
    assert images
    for alt, mime, data in images:
        with Image.open(io.BytesIO(base64.b64decode(data))) as im:
            assert im.format == mime.split("/")[1].upper(), alt
            assert im.size[0] > 50 and im.size[1] > 50, alt


def test_table_and_settings_come_from_the_folder(page: str, bench_dir: Path) -> None:
    table = (bench_dir / "table.md").read_text(encoding="utf-8")
    first_row = table.splitlines()[2].split("|")[3].strip()  # Frontier SPL of H-Shape
    assert first_row.replace("**", "") in page
    assert "Table I" in page and "git commit" in page and "numpy" in page
    assert "<th>llm</th><td><code>rules</code>" in page


def test_replays_best_median_worst_of_each_reasoning_method(page: str,
                                                            bench_dir: Path) -> None:
    gifs = [alt for alt, mime, _ in IMG.findall(page) if mime == "image/gif"]
    records = read_results(bench_dir / RESULTS_FILE).records
    expected = sum(len(pick_episodes([r for r in records if r.env == env and r.method == m]))
                   for env in ("small-h-shape", "small-plaza") for m in ("ours", "signnav"))
    assert len(gifs) == expected and expected >= 4
    assert not any(alt.startswith("replay of frontier") for alt in gifs)
    assert page.count("replay matches the record") == expected


def _rec(episode: int, spl: float, steps: int) -> EpisodeRecord:
    return EpisodeRecord(env="e", method="ours", episode=episode, seed=episode, start=(0, 0),
                         goal="1", success=spl > 0, steps=steps, shortest=5, spl=spl,
                         reason="reached" if spl > 0 else "horizon")


def test_pick_episodes() -> None:
    recs = [_rec(0, 0.5, 10), _rec(1, 1.0, 5), _rec(2, 0.0, 50), _rec(3, 0.8, 6),
            _rec(4, 1.0, 4)]
    picks = pick_episodes(recs)
    assert [(label, r.episode) for label, r in picks] == [("best", 4), ("median", 3),
                                                          ("worst", 2)]
    assert [label for label, _ in pick_episodes(recs[:1])] == ["best"]
    assert pick_episodes([]) == []


def test_load_bench_reads_what_the_bench_wrote(bench_dir: Path) -> None:
    bench = load_bench(bench_dir)
    assert bench.methods == ["frontier", "ours", "signnav"] and bench.llm == "rules"
    assert set(bench.specs) == {"small-h-shape", "small-plaza"} and len(bench.records) == 18


def test_a_replay_that_does_not_match_its_record_says_so(bench_dir: Path) -> None:
    from dataclasses import replace

    from signnav.visualisation.report import replay_episode

    bench = load_bench(bench_dir)
    record = next(r for r in bench.records if r.method == "ours")
    same = replay_episode(bench, record, max_frames=5)
    assert same.matches and same.gif.startswith(b"GIF8")
    other = replay_episode(bench, replace(record, steps=record.steps + 3, path=[]),
                           max_frames=5)
    assert not other.matches
    assert f"{record.steps} steps (reached) against {record.steps + 3}" in other.note


# The target: a bench with a non-default sensor, window, method option and
# reasoner options replays with every one of them (settings_dir, in conftest.py).
METHODS = ["ours:alpha=0.8", "signnav"]


def test_every_replay_matches_with_the_benchs_own_settings(settings_dir: Path) -> None:
    page = build_report(settings_dir, max_frames=4)
    notes = NOTE.findall(page)
    records = read_results(settings_dir / RESULTS_FILE).records
    expected = sum(len(pick_episodes([r for r in records if r.env == env and r.method == m]))
                   for env in ("small-h-shape", "small-plaza") for m in METHODS)
    assert len(notes) == expected >= 8
    assert [n for n in notes if not n.startswith("replay matches the record")] == []
    assert all("answered from the record" in n for n in notes)
    # The Settings list every one of them.
    for shown in ("<th>sensor</th><td><code>cone:fov=120:range=15</code>",
                  "<th>view</th><td><code>9</code>", "<th>horizon</th><td><code>300</code>",
                  "simulated:accuracy=0.7", '"seed": 4', "ours:alpha=0.8"):
        assert shown in page, shown


def test_a_replay_with_other_settings_than_the_records_is_caught(settings_dir: Path,
                                                                tmp_path: Path) -> None:
    """The check can fail: the same records replayed with a window sensor differ."""
    import json
    import shutil

    folder = tmp_path / "edited"
    shutil.copytree(settings_dir, folder)
    manifest = json.loads((folder / MANIFEST_FILE).read_text(encoding="utf-8"))
    manifest["sensor"] = "window"
    (folder / MANIFEST_FILE).write_text(json.dumps(manifest), encoding="utf-8")
    notes = NOTE.findall(build_report(folder, max_frames=4))
    assert notes and sum(not n.startswith("replay matches") for n in notes) >= len(notes) // 2
