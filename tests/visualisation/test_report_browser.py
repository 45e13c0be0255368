"""The report in a real browser (headless Chromium): every image decodes and has an alt
text, every replay matches its record, no element is wider than its container, the
console shows no errors, and a screenshot shows a page. The screenshot is kept under
``runs/ci/`` (``$SIGNNAV_ARTEFACTS`` to choose), where CI keeps it as an artefact.

scripts/test.sh installs Debian's ``chromium`` when it runs as root with apt; elsewhere
this test skips and says why.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from PIL import Image, ImageStat

from signnav.visualisation.report import write_report

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run",
         "--enable-logging=stderr", "--v=0", "--virtual-time-budget=10000"]

# Put at the top of <head> of a copy of the page: records errors and console.error
# calls, and after the load event writes what it found into the DOM for --dump-dom.
PROBE = """<script>
window.__errors = [];
window.addEventListener("error", function (e) {
  window.__errors.push(String(e.message || (e.target && e.target.tagName) || e.type));
}, true);
var __error = console.error;
console.error = function () {
  window.__errors.push(Array.prototype.join.call(arguments, " "));
  __error.apply(console, arguments);
};
window.addEventListener("load", function () {
  var imgs = Array.prototype.slice.call(document.images);
  var bad = imgs.filter(function (i) { return !(i.complete && i.naturalWidth > 0); })
                .map(function (i) { return i.alt; });
  var noalt = imgs.filter(function (i) { return !(i.alt && i.alt.trim()); }).length;
  var wide = [];
  Array.prototype.forEach.call(document.querySelectorAll("body *"), function (el) {
    var parent = el.parentElement;
    if (!parent || el.id === "signnav-probe") { return; }
    var r = el.getBoundingClientRect(), p = parent.getBoundingClientRect();
    if (r.width > 0 && (r.right > p.right + 1 || r.left < p.left - 1 ||
                        el.scrollWidth > el.clientWidth + 1)) {
      wide.push(el.tagName + ": " + (el.textContent || el.alt || "").slice(0, 50));
    }
  });
  var notes = Array.prototype.map.call(document.querySelectorAll(".card .note"),
                                       function (p) { return p.textContent; });
  var pre = document.createElement("pre");
  pre.id = "signnav-probe";
  pre.textContent = JSON.stringify({images: imgs.length, bad: bad, noalt: noalt, wide: wide,
                                    notes: notes, errors: window.__errors});
  document.body.appendChild(pre);
});
</script>"""


def _chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome", "chrome"):
        found = shutil.which(name)
        if found:
            return found
    pytest.skip("no chromium on PATH: scripts/test.sh installs Debian's chromium when run "
                "as root with apt-get; install it to run the real-browser test")


def _browse(page: Path, profile: Path, *extra: str) -> subprocess.CompletedProcess[str]:
    profile.mkdir(exist_ok=True)
    return subprocess.run([_chromium(), *FLAGS, f"--user-data-dir={profile}", *extra,
                           page.resolve().as_uri()], capture_output=True, text=True,
                          timeout=120, check=False)


def _probe(page: Path, tmp_path: Path) -> tuple[dict[str, object], str]:
    probed = tmp_path / f"probe-{page.name}"
    probed.write_text(page.read_text(encoding="utf-8").replace("<head>", "<head>" + PROBE, 1),
                      encoding="utf-8")
    done = _browse(probed, tmp_path / f"profile-{page.stem}", "--dump-dom")
    found = re.search(r'<pre id="signnav-probe">(.*?)</pre>', done.stdout, re.S)
    assert found, f"no probe in the page (exit {done.returncode}): {done.stderr[-2000:]}"
    text = found.group(1).replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">")
    return json.loads(text.replace("&amp;", "&")), done.stderr


def _console_errors(stderr: str) -> list[str]:
    return [ln for ln in stderr.splitlines() if "CONSOLE" in ln]


def artefacts() -> Path:
    """Where CI keeps what a test leaves for people to look at: ``runs/ci/`` of the
    checkout (or ``$SIGNNAV_ARTEFACTS``)."""
    folder = Path(os.environ.get("SIGNNAV_ARTEFACTS")
                  or Path(__file__).resolve().parents[2] / "runs" / "ci")
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def test_report_in_a_real_browser(settings_dir: Path, tmp_path: Path) -> None:
    """The report of issue 27's bench (a cone sensor, a 9 x 9 window, ours:alpha=0.8 and
    signnav, a simulated reasoner of accuracy 0.7)."""
    page = write_report(settings_dir, tmp_path / "report.html", max_frames=10)
    expected = page.read_text(encoding="utf-8").count("<img")
    found, stderr = _probe(page, tmp_path)
    notes = found.pop("notes")
    assert found == {"images": expected, "bad": [], "noalt": 0, "wide": [], "errors": []}
    assert notes and all(n.startswith("replay matches the record") for n in notes), notes
    shot = artefacts() / "report-browser.png"
    shot.unlink(missing_ok=True)
    done = _browse(page, tmp_path / "profile-shot", f"--screenshot={shot}",
                   "--window-size=1280,2400")
    assert shot.is_file(), done.stderr[-2000:]
    assert _console_errors(done.stderr) == [] and _console_errors(stderr) == []
    with Image.open(shot) as im:
        assert im.size == (1280, 2400)
        # A page of tables, plots and animations, not a blank or error page.
        assert max(ImageStat.Stat(im.convert("L")).stddev) > 20


def test_the_probe_sees_broken_images_and_errors(tmp_path: Path) -> None:
    """The check can fail: a broken image, one without alt text, an element wider than
    its box, a replay that differs and a script error are all caught."""
    page = tmp_path / "broken.html"
    page.write_text("<!DOCTYPE html><html><head><title>x</title></head><body>"
                    "<img alt='broken' src='data:image/png;base64,AAAA'>"
                    "<div style='width:100px'><p style='width:300px'>too wide</p></div>"
                    "<div class='card'><p class='note bad'>replay differs from the record"
                    "</p></div>"
                    "<script>console.error('boom')</script></body></html>", encoding="utf-8")
    found, stderr = _probe(page, tmp_path)
    assert found["images"] == 1 and found["bad"] == ["broken"]
    assert "P: too wide" in found["wide"]  # type: ignore[operator]
    assert found["notes"] == ["replay differs from the record"]
    assert "boom" in found["errors"]  # type: ignore[operator]
    assert any("boom" in ln for ln in _console_errors(stderr))
    page.write_text("<!DOCTYPE html><html><head></head><body><img src='data:image/gif;base64,"
                    "R0lGODlhAQABAAAAACw='></body></html>", encoding="utf-8")
    assert _probe(page, tmp_path)[0]["noalt"] == 1
