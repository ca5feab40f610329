"""The design-review report opened in a real browser (headless Chromium): every image loads and nothing is clipped.

The page is loaded with a small checking script appended (in a copy: the report itself has no script); the
script writes what it found into the DOM, which ``chromium --dump-dom`` prints.  Skipped where no Chromium is
installed (``make report-check`` installs Debian's ``chromium`` and runs this test).
"""

import json
import re
import shutil
import subprocess

import pytest
from conftest import EXAMPLE

from antiresonance.cli import main

CHECK = """<script>
window.addEventListener('load', () => {
  const width = document.documentElement.clientWidth;
  const images = [...document.images].map(i => ({ok: i.complete && i.naturalWidth > 0, w: i.getBoundingClientRect().width}));
  const cut = [...document.querySelectorAll('table, img, p, h1, h2')].filter(e => {
    const box = e.getBoundingClientRect();
    const wrapper = e.closest('.scroll');
    return wrapper ? e.scrollWidth > wrapper.clientWidth + 1 && getComputedStyle(wrapper).overflowX !== 'auto'
                   : box.right > width + 1;
  }).map(e => e.tagName);
  const out = document.createElement('pre');
  out.id = 'check';
  out.textContent = JSON.stringify({images, cut, overflow: document.documentElement.scrollWidth > width + 1,
                                    tables: document.querySelectorAll('table').length});
  document.body.appendChild(out);
});
</script>"""


def browser():
    return next((shutil.which(name) for name in ("chromium", "chromium-browser", "google-chrome") if shutil.which(name)),
                None)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    assert main(["report", str(EXAMPLE), "--out", str(out), "--no-runup", "--no-progress",
                 "--operating-range", "400:1000", "--set", "excitation.eps=0.3"]) == 0
    return out


def test_report_files(report):
    names = {p.name for p in report.iterdir()}
    assert {"report.html", "report.json", "campbell.nc", "stability.nc", "response.nc", "modes.nc",
            "floquet.nc"} <= names
    page = (report / "report.html").read_text()
    assert "<script" not in page and "src=\"http" not in page  # self-contained
    for heading in ("Model", "Modes", "Campbell diagram and critical speeds", "API 684", "Stability",
                    "Unbalance response", "Anti-resonance design"):
        assert f"<h2>{heading}" in page
    data = json.loads((report / "report.json").read_text())
    assert data["api684"] and data["campbell"]["critical_speeds"]


def test_report_in_headless_chromium(report, tmp_path):
    executable = browser()
    if executable is None:
        pytest.skip("no Chromium installed (apt-get install chromium, or `make report-check`)")
    page = (report / "report.html").read_text().replace("</body>", CHECK + "</body>")
    checked = tmp_path / "checked.html"
    checked.write_text(page)
    done = subprocess.run([executable, "--headless", "--no-sandbox", "--disable-gpu", "--window-size=1280,2000",
                           "--virtual-time-budget=10000", "--dump-dom", checked.as_uri()],
                          capture_output=True, text=True, timeout=120)
    found = re.search(r'<pre id="check">(.*?)</pre>', done.stdout, re.S)
    assert found, done.stderr[-2000:]
    result = json.loads(found.group(1).replace("&quot;", '"'))
    assert len(result["images"]) >= 5 and all(i["ok"] and i["w"] > 100 for i in result["images"])
    assert result["cut"] == [] and not result["overflow"]
    assert result["tables"] >= 5
