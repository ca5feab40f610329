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
