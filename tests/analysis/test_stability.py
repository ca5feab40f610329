"""Onset of instability against an independent bisection on all eigenvalues of the assembled system."""

import numpy as np
import pytest
from builders import ross_tutorial
from scipy.optimize import brentq

from antiresonance.analysis.linear.stability import stability_threshold


def growth(line, speed):
    """Largest Re λ over every eigenvalue of the dense state matrix (1/s)."""
    return float(np.max(np.linalg.eigvals(line.system(speed).state_matrix()).real))


def test_onset_and_whirl_frequency_ratio_against_all_eigenvalues():
    """Cross-coupled bearing stiffness k_yz = −k_zy = 40 Ω N/m grows with speed and destabilises the first
    forward mode; the onset located from the 8 lowest modes matches the root of max Re λ over all eigenvalues
    (brentq, 1e-10) within the promised 0.1 %, and the whirl frequency ratio is that mode's ω_d/Ω there."""
    line = ross_tutorial(divisions=1, damping=300.0, cross_per_speed=40.0)
    speeds = np.linspace(0.0, 2000.0, 21)
    result = stability_threshold(line, speeds, n_modes=8)
    exact = brentq(lambda s: growth(line, s), 100.0, 2000.0, xtol=1e-10)
    assert result.onset_speed == pytest.approx(exact, rel=1e-3)
    lam = np.linalg.eigvals(line.system(exact * 1.0001).state_matrix())
    unstable = lam[np.argmax(lam.real)]
    assert result.whirl_frequency_ratio == pytest.approx(abs(unstable.imag) / exact, rel=2e-3)
    assert not result.stable and result.verdict == "unstable"
    data = result.to_dict()
    assert {"onset_speed_rad_s", "whirl_frequency_ratio", "speeds_rad_s", "min_log_dec"} <= set(data)


def test_stable_rotor_verdict_and_least_log_dec():
    """No cross-coupling: stable everywhere; the least log dec is the lowest of the dense eigenvalues'."""
    line = ross_tutorial(divisions=1, damping=300.0)
    result = stability_threshold(line, np.linspace(0.0, 1200.0, 7), n_modes=8, operating=(400.0, 1000.0))
    assert result.stable and result.onset_speed is None
    lam = np.linalg.eigvals(line.system(600.0).state_matrix())
    lam = lam[lam.imag > 1.0]
    lam = lam[np.argsort(lam.imag)][:8]
    assert result.min_log_dec[3] == pytest.approx(np.min(-2 * np.pi * lam.real / lam.imag), rel=1e-9)
    assert result.verdict == ("pass" if result.assessed()[0] >= 0.1 else "marginal")


def test_a_rotor_unstable_from_standstill_gets_a_verdict_not_a_division_by_zero():
    """Issue 21: a Jeffcott rotor whose bearings' cross-coupling makes it unstable at Ω = 0 has its onset at
    the lowest speed checked, 0: no whirl frequency ratio (no ratio to a speed of 0; was ZeroDivisionError),
    and the verdict says so, in the message and the JSON."""
    import json

    from antiresonance.io.model_file import load_model

    spec = load_model("examples/jeffcott.toml", ["bearing.stiffness_relative=[[1.5, -30.0], [30.0, 7.0]]"])
    result = stability_threshold(spec.model, np.linspace(0.0, 400.0, 5), 8, (0.0, 400.0))
    assert result.onset_speed == 0.0 and result.whirl_frequency_ratio is None
    assert result.verdict == "unstable" and not result.stable
    assert "unstable from 0.00 rad/s, the lowest speed checked" in result.message()
    assert json.loads(json.dumps(result.to_dict()))["whirl_frequency_ratio"] is None


def test_the_stability_check_covers_the_operating_range_whatever_the_speeds():
    """Issue 21 item 1: speeds that miss the operating range get speeds inside it (the verdict is for it)."""
    line = ross_tutorial(cross_per_speed=40.0)
    result = stability_threshold(line, np.linspace(0.0, 300.0, 4), 4, (600.0, 900.0))
    inside = result.speeds[(result.speeds >= 600.0) & (result.speeds <= 900.0)]
    assert inside.size >= 9 and inside[0] == 600.0 and inside[-1] == 900.0
    least, at, low, high = result.assessed()
    assert (low, high) == (600.0, 900.0) and 600.0 <= at <= 900.0
