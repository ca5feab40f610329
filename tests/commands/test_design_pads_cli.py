"""``design MODEL --actuation pads`` on a Jeffcott rotor (issue 20 item 5): the search on the linear pad-motion
model, each pad's phase free, the point verified on the nonlinear film; the JSON contract of the pad design."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

JEFFCOTT = Path(__file__).parents[2] / "examples" / "jeffcott_film.toml"


def cli(*args):
    return subprocess.run([sys.executable, "-m", "antiresonance.cli", *args], capture_output=True, text=True)


def test_jeffcott_pad_design_with_free_phases():
    process = cli("design", str(JEFFCOTT), "--actuation", "pads", "--speed", "critical1", "--omega-ex-range",
                  "400:700", "--pad-grid", "2x1", "--pad-amplitude-max", "0.02", "--pad-patterns", "together,free",
                  "--pad-free-budget", "3", "--pad-candidates", "1", "--no-progress", "--json")
    assert process.returncode in (0, 1), process.stderr  # 1: not recommended
    design = json.loads(process.stdout)
    assert design["actuation"] == "pads" and design["output"] == "disc_r"
    assert abs(design["speed_rad_s"] - 173.2) < 0.5  # critical1 of the example's linear coefficients
    pad, check = design["pad_motion"], design["verified"]
    assert {"amplitude_m", "amplitude_over_clearance", "omega_ex_rad_s", "phases_deg"} <= set(pad)
    assert {"film", "critical_peak_m", "critical_peak_unmodulated_m", "largest_sideband_m",
            "min_film_thickness_m"} <= set(check)
    assert check["film"] == "nonlinear" and check["stable"] and 0 < check["min_film_thickness_m"] < 180e-6
    rows = design["candidates"]
    assert [row["pattern"] for row in rows] == ["together", "together", "free"]
    free = rows[-1]
    assert free["critical_peak_m"] <= min(row["critical_peak_m"] for row in rows[:-1])
    assert len(free["phases_deg"]) == 1 and len(free["phases_deg"][0]) == 2 and free["phases_deg"][0][0] == 0.0
    # the free point is the search's best: the one verified
    assert pad["pattern"] == "free" and pad["phases_deg"] == free["phases_deg"] and "nonlinear_critical_peak_m" in free
    assert abs(pad["amplitude_m"] - pad["amplitude_over_clearance"] * 180e-6) < 1e-12
    assert design["search"]["free"]["evaluations"] <= 3 and design["search"]["patterns"] == ["together", "free"]
    # the linear film at the design speed and the nonlinear film agree on the unmodulated peak within 15 %
    assert abs(check["critical_peak_unmodulated_m"] / pad["linear_critical_peak_unmodulated_m"] - 1) < 0.15
    assert design["recommended"] == (check["critical_peak_m"] < check["critical_peak_unmodulated_m"])
    assert process.returncode == (0 if design["recommended"] else 1)


def test_a_jeffcott_pad_design_needs_the_film(tmp_path):
    plain = tmp_path / "plain.toml"  # the Jeffcott example without its film
    plain.write_text("\n".join(line for line in JEFFCOTT.read_text().splitlines() if not line.startswith("film")))
    process = cli("design", str(plain), "--actuation", "pads", "--speed", "200", "--omega-ex-range", "400:700",
                  "--no-progress")
    assert process.returncode == 2 and "bearing.film" in process.stderr, process.stderr
