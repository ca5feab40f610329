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
    """The Jeffcott rotor at ε = 0.3: its least log dec over 400-1000 rad/s is 0.069, so the overall verdict is
    marginal (not a pass; exit 0, as ``stability`` exits on a marginal verdict)."""
    out = tmp_path_factory.mktemp("report")
    assert main(["report", str(EXAMPLE), "--out", str(out), "--no-progress",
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
        assert re.search(f'<h2 id="[a-z0-9-]+">{heading}', page)
    data = json.loads((report / "report.json").read_text())
    assert data["api684"] and data["campbell"]["critical_speeds"]
    assert {r["dof"][-2:] for r in data["api684"]} == {"_y", "_z", "_r"}  # rows per probe (issue 21 item 5)


def test_verdict_block_links_every_check_to_its_section(report):
    """Issue 21 item 7: the page opens with the overall verdict, one row per check, each linking to an existing
    section; the API 684 table's passes do not hide the marginal stability."""
    page = (report / "report.html").read_text()
    data = json.loads((report / "report.json").read_text())
    assert page.index('id="verdict"') < page.index("<h2 id=")
    assert data["verdict"] == "marginal" and 'class="verdict verdict-marginal"' in page
    checks = {r["check"]: r["verdict"] for r in data["verdicts"]}
    assert checks == {"critical speeds and separation": "pass",
                      "API 684 amplification factors and separation margins": "pass",
                      "stability (API 684 Level I style)": "marginal", "clearance": "not assessed"}
    ids = set(re.findall(r'<h2 id="([a-z0-9-]+)"', page))
    links = re.findall(r'<a href="#([a-z0-9-]+)">', page)
    assert len(links) == 4 and set(links) <= ids


def test_design_section_has_the_checks_of_design(report):
    """The design section: the point, Floquet before/after, the whole-range checks, harmonic balance before and
    after, the stability map and the two verifying run-ups."""
    design = json.loads((report / "report.json").read_text())["design"]
    assert design["omega_ex_rad_s"] == pytest.approx(1338.24, abs=0.01) and design["eps"] == 0.3
    assert design["output"] == "disc_r" and design["critical_speed_rad_s"] == pytest.approx(232.9, abs=0.1)
    assert design["checks"]["stable_all_speeds"] is True
    assert design["checks"]["critical_peak_m"] < design["checks"]["critical_peak_unmodulated_m"]
    assert set(design["runups"]) == {"unmodulated", "at the point"} and 0 < design["runup_peak_reduction"] < 0.5
    page = (report / "report.html").read_text()
    section = page[page.index("Anti-resonance design"):]
    assert section.count("<img") == 4  # Floquet, harmonic balance, stability map, run-ups
    report_runup = json.loads((report / "report.json").read_text())["runup"]
    assert design["runups"]["at the point"]["peaks"] == report_runup["peaks"]  # the report's run, reused
    assert (report / "stability_map.nc").exists()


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
