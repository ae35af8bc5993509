"""The smoke study's `snakemake --report` in a real browser (headless Chromium): every figure's
preview loads, the claims table is there and readable, no error text; a screenshot is taken.

The page is driven by tests/report_probe.html, which opens the report in a frame as a reader
would (each category, each result's eye button) and writes what the browser shows as JSON.
Skipped, with the reason, where no Chromium is installed (Debian: ``apt-get install chromium``).
"""

from __future__ import annotations

import html
import json
import re
import shutil
import subprocess
from pathlib import Path

import matplotlib.image
import numpy as np
import pytest

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
FIGURES = ("fig3_trajectories.png", "fig4_dx.png", "fig5_dz.png", "fig8_dtheta.png",
           "x0_sweep.png", "snapshots_twins.png", "figS1_bed.png")


def chromium() -> str | None:
    """The first headless-capable Chromium on PATH, or None."""
    return next((path for name in BROWSERS if (path := shutil.which(name))), None)


def _browse(browser: str, page: Path, profile: Path, *mode: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
         "--allow-file-access-from-files", f"--user-data-dir={profile}", "--hide-scrollbars",
         "--window-size=1400,1000", "--virtual-time-budget=30000", *mode, page.as_uri()],
        capture_output=True, text=True, timeout=180)


@pytest.fixture(scope="module")
def browsed(smoke_report, tiny_results, root):
    """(what the probe saw, screenshot path, the report's folder) of the smoke study's report."""
    browser = chromium()
    if browser is None:
        pytest.skip("no Chromium on PATH (looked for " + ", ".join(BROWSERS) + "); install "
                    "Debian's package: apt-get install chromium")
    out, report = tiny_results[0], smoke_report
    where = report.parent
    probe = where / "report_probe.html"
    shutil.copyfile(root / "tests" / "report_probe.html", probe)
    dom = _browse(browser, probe, where / "profile", "--dump-dom")
    assert dom.returncode == 0, dom.stderr[-3000:]
    found = re.search(r'<pre id="out">(.*?)</pre>', dom.stdout, re.S)
    assert found, dom.stdout[-2000:]
    assert found.group(1) != "pending", "the probe did not finish within the virtual time"
    shot = where / "report.png"
    taken = _browse(browser, probe, where / "profile", f"--screenshot={shot}")
    assert taken.returncode == 0, taken.stderr[-3000:]
    return json.loads(html.unescape(found.group(1))), shot, out


def test_every_figure_of_the_report_loads_in_the_browser(browsed):
    seen, _, _ = browsed
    assert "failure" not in seen and seen["missing"] == []
    figures = [p for p in seen["previews"] if p["file"].endswith(".png")]
    assert set(FIGURES) <= {p["file"] for p in figures}
    for preview in figures:
        (image,) = preview["images"]  # the preview shows the one figure
        assert image["src"].startswith(f"data:image/png;charset=utf8;filename={preview['file']};")
        assert image["complete"] and image["width"] > 100 and image["height"] > 100, preview
        assert image["shown"] > 100, preview  # laid out on the page, not collapsed


def test_the_claims_table_is_readable_in_the_browser(browsed):
    seen, _, out = browsed
    (table,) = seen["tables"]
    assert table["file"] == "claims.html"
    assert {"claim", "paper", "measured", "verdict"} <= set(table["headers"])
    on_disk = (out / "claims.html").read_text().count("<tr>")
    assert table["rows"] == on_disk > 1  # every claim's row arrived
    assert re.search(r"agrees|disagrees|inconclusive|not measured", table["text"])


def test_the_report_shows_no_error_text(browsed):
    seen, _, _ = browsed
    text = seen["text"] + " ".join(t["text"] for t in seen["tables"])
    assert "claims" in seen["text"] and "figures" in seen["text"]
    assert seen["errors"] == []  # no script error while clicking through
    # an error message, not the word (the claims say what "error" a rung has)
    assert not re.search(r"\berror:|exception|traceback|\bundefined\b|\[object object\]|"
                         r"\bNaN\b|failed to load", text, re.IGNORECASE), text[:2000]


def test_a_screenshot_of_the_report_shows_a_page(browsed):
    _, shot, _ = browsed
    pixels = matplotlib.image.imread(shot)
    assert pixels.shape[:2] == (1000, 1400)
    colours = np.unique((pixels[..., :3] * 255).astype(np.uint8).reshape(-1, 3), axis=0)
    assert len(colours) > 50 and float(pixels[..., :3].std()) > 0.05  # not a blank page
