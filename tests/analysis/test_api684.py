"""API 684 assessment: the separation-margin rule, half-power amplification factors against a closed form,
peaks refined off the grid and listed once per dof and critical."""

import numpy as np
import pytest
from builders import ross_tutorial
from scipy.optimize import brentq, minimize_scalar

from antiresonance.analysis.linear.api684 import assessment, required_separation_margin, separation_margin
from antiresonance.analysis.linear.response import dof_curves, station_amplitudes, station_response, unbalance_response
from antiresonance.analysis.linear.transfer_matrix import unbalance_response as line_response
from antiresonance.models.system import RotorSystem, Station


def test_required_margin_rule():
    """API 617: none below AF 2.5; 17(1 − 1/(AF − 1.5)) capped at 16 below the range; +10, capped at 26, above."""
    assert required_separation_margin(2.4, True) == 0.0 and required_separation_margin(None, False) == 0.0
    assert required_separation_margin(3.5, True) == pytest.approx(8.5)
    assert required_separation_margin(3.5, False) == pytest.approx(18.5)
    assert required_separation_margin(100.0, True) == 16.0 and required_separation_margin(100.0, False) == 26.0
    assert separation_margin(80.0, 100.0, 200.0) == (pytest.approx(20.0), True)
    assert separation_margin(230.0, 100.0, 200.0) == (pytest.approx(15.0), False)
    assert separation_margin(150.0, 100.0, 200.0)[0] < 0


def single_mode(m=100.0, k=1e6, zeta=0.02, unbalance=1e-4):
    """An isotropic mass on springs: |q̂| = UΩ²/|k − mΩ² + icΩ| (closed form)."""
    c = 2 * zeta * np.sqrt(k * m)
    eye, zero = np.eye(2), np.zeros((2, 2))
    system = RotorSystem(m * eye, k * eye, c * eye, zero, zero, np.array([1j * unbalance, unbalance]),
                         (Station("mass", 0, 1),))
    closed = lambda s: unbalance * s**2 / abs(k - m * s**2 + 1j * c * s)  # noqa: E731
    return system, closed


def test_amplification_factor_against_the_closed_form():
    system, closed = single_mode()
    speeds = np.linspace(0.0, 200.0, 401)
    result = unbalance_response(system, speeds)
    evaluate = lambda at: dof_curves(("mass",), station_amplitudes(station_response(system, at))[0])  # noqa: E731
    rows = assessment(result, evaluate, (150.0, 200.0))
    assert len(rows) == 1
    peak = minimize_scalar(lambda s: -closed(s), bounds=(90.0, 110.0), method="bounded", options={"xatol": 1e-10})
    top = closed(peak.x)
    n1 = brentq(lambda s: closed(s) - top / np.sqrt(2), 80.0, peak.x)
    n2 = brentq(lambda s: closed(s) - top / np.sqrt(2), peak.x, 130.0)
    row = rows[0]
    assert row["speed_rad_s"] == pytest.approx(peak.x, rel=1e-6)
    assert row["amplitude_m"] == pytest.approx(top, rel=1e-6)
    assert row["amplification_factor"] == pytest.approx(peak.x / (n2 - n1), rel=1e-7)
    assert row["amplification_factor"] == pytest.approx(1 / (2 * 0.02), rel=0.02)  # ≈ 1/2ζ for light damping
    required = 17 * (1 - 1 / (row["amplification_factor"] - 1.5))
    assert row["required_separation_margin_pct"] == pytest.approx(min(16.0, required))
    assert row["pass"] == (row["separation_margin_pct"] >= row["required_separation_margin_pct"])


def test_a_half_power_point_beyond_the_sweep_is_found_on_the_response():
    """Issue 21 item 3: a sweep that ends just past the peak leaves its upper half-power point outside; it is
    found on the analytic response beyond the sweep, to the same AF as the closed form (was: no AF, no margin
    required, and a critical 5 % below the operating range passed)."""
    system, closed = single_mode()
    speeds = np.linspace(0.0, 100.5, 202)  # the peak near 100 rad/s, its upper half-power point near 102
    evaluate = lambda at: dof_curves(("mass",), station_amplitudes(station_response(system, at))[0])  # noqa: E731
    row = assessment(unbalance_response(system, speeds), evaluate, (105.0, 150.0))[0]
    peak = minimize_scalar(lambda s: -closed(s), bounds=(90.0, 110.0), method="bounded", options={"xatol": 1e-10})
    n1, n2 = (brentq(lambda s: closed(s) - closed(peak.x) / np.sqrt(2), *bracket)
              for bracket in ((80.0, peak.x), (peak.x, 130.0)))
    assert n2 > speeds[-1]
    assert row["amplification_factor"] == pytest.approx(peak.x / (n2 - n1), rel=1e-7)
    assert row["amplification_factor_status"] == "determined"
    assert row["required_separation_margin_pct"] == 16.0 and not row["pass"]  # AF ≈ 25, SM 4.8 %


def test_an_undetermined_amplification_factor_never_passes_a_close_critical():
    """A peak that never falls to 1/√2 of itself (a shoulder on a plateau) has no half-power AF: the row says
    why and is held to the largest margin any AF requires (16 % below the range), so it fails 5 % below the
    range and passes 23 % below it."""
    from types import SimpleNamespace

    shoulder = lambda at: {"mass_r": 1.0 + 0.25 * np.exp(-((np.asarray(at) - 100.0) / 2.0) ** 2)}  # noqa: E731
    speeds = np.linspace(50.0, 150.0, 201)
    response = SimpleNamespace(speeds=speeds, curves=lambda: shoulder(speeds),
                               peaks=[{"dof": "mass_r", "near": "mode 1", "speed_rad_s": 100.0, "amplitude_m": 1.25}])
    close, far = (assessment(response, shoulder, operating)[0] for operating in ((105.0, 150.0), (130.0, 150.0)))
    assert close["amplification_factor"] is None and close["amplification_factor_status"].startswith("not determined")
    assert "lower half-power point: the curve does not fall to it between 25 and 100 rad/s" in \
        close["amplification_factor_status"]
    assert close["required_separation_margin_pct"] == 16.0 and not close["pass"]
    assert far["separation_margin_pct"] == pytest.approx(100 * 30 / 130) and far["pass"]


def test_jeffcott_peak_is_not_grid_limited(paper_system):
    """The default grid (2001 speeds) put the disc peak 0.6 % low; refined, it is the optimiser's maximum."""
    result = unbalance_response(paper_system, np.linspace(0.0, 2400.0, 2001))
    row = next(p for p in result.peaks if p["dof"] == "disc_y" and p["near"] == "mode 1")
    disc = lambda s: abs(station_response(paper_system, np.array([s]))[0, 0, 0])  # noqa: E731
    best = minimize_scalar(lambda s: -disc(s), bounds=(row["speed_rad_s"] - 2, row["speed_rad_s"] + 2),
                           method="bounded", options={"xatol": 1e-9})
    assert row["amplitude_m"] == pytest.approx(disc(best.x), rel=1e-8)
    assert row["speed_rad_s"] == pytest.approx(best.x, rel=1e-6)


def test_shaft_line_peaks_are_refined_and_listed_once():
    """The issue's 7-station line: one row per (dof, critical); each peak the transfer-matrix response's maximum."""
    line = ross_tutorial(divisions=1)
    speeds = np.linspace(0.0, 1200.0, 1201)
    result = line_response(line, speeds, criticals=[("critical 1", 82.7), ("critical 2", 86.7),
                                                     ("critical 3", 248.2), ("critical 4", 282.2)])
    keys = [(p["dof"], p["near"]) for p in result.peaks]
    assert len(keys) == len(set(keys))
    assert len(result.peaks) <= 4 * len(result.curves())
    assert set(result.peaks[0]) >= {"dof", "speed_rad_s", "amplitude_m", "near", "near_speed_rad_s", "interior"}
    row = max((p for p in result.peaks if p["dof"] == "disk2_r"), key=lambda p: p["amplitude_m"])
    from antiresonance.analysis.linear.transfer_matrix import station_response as line_station

    index = result.station_names.index("disk2")
    radius = lambda s: station_amplitudes(line_station(line, np.array([s])))[0][0, index, 2]  # noqa: E731
    best = minimize_scalar(lambda s: -radius(s), bounds=(row["speed_rad_s"] - 1, row["speed_rad_s"] + 1),
                           method="bounded", options={"xatol": 1e-9})
    assert row["amplitude_m"] == pytest.approx(radius(best.x), rel=1e-7)
