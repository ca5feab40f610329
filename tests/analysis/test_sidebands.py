"""Sideband resonances Ω ± Ω_ex = ω_k of a modulated run-up: the crossing speeds against the closed form for
speed-independent modes, and the response the modulation adds there (the paper's Jeffcott rotor, ε = 0.8)."""

from dataclasses import replace

import numpy as np
import pytest

from antiresonance.analysis.linear.campbell import campbell
from antiresonance.analysis.periodic.sidebands import sideband_crossings, sideband_peaks
from antiresonance.analysis.transient.runup import run_up


@pytest.fixture(scope="module")
def jeffcott(paper_spec):
    return paper_spec


def test_crossings_are_omega_ex_plus_or_minus_the_natural_frequencies(jeffcott):
    """Constant bearings, no gyroscopics: ω_k does not change with speed, so the crossings are Ω = ω_k − Ω_ex
    and Ω = Ω_ex ± ω_k (ω_k: |Im λ| of the state matrix, numpy.linalg.eigvals)."""
    omega_ex, top = jeffcott.excitation.omega_ex, jeffcott.runup.speed_end
    lam = np.linalg.eigvals(jeffcott.model.system().state_matrix())
    omega = np.unique(np.round(np.abs(lam.imag[lam.imag > 0]), 9))
    expected = sorted(s for w in omega for s in (w - omega_ex, omega_ex - w, omega_ex + w) if 0 <= s <= top)
    found = sideband_crossings(campbell(jeffcott.model, np.linspace(0.0, top, 25), n_modes=4), omega_ex, 0.0, top)
    assert len(found) == len(expected) == 5
    assert np.allclose([row["speed_rad_s"] for row in found], expected, rtol=1e-9)


def test_modulation_excites_the_difference_resonances(jeffcott):
    """ε = 0.8, Ω_ex = 1338 rad/s: at |Ω − Ω_ex| = ω_1,2 (≈ 1105 and 1571 rad/s) the disc orbit is about 3×
    the unmodulated one (measured 2.9 and 3.6); at Ω + Ω_ex = ω_3, on the 1st critical, it is smaller
    (the anti-resonance: measured 0.49)."""
    model, top = jeffcott.model, jeffcott.runup.speed_end
    crossings = sideband_crossings(campbell(model, np.linspace(0.0, top, 25), n_modes=4),
                                   jeffcott.excitation.omega_ex, 0.0, top)
    system = model.system()
    modulated = run_up(system, replace(jeffcott.excitation, eps=0.8), jeffcott.runup)
    plain = run_up(system, replace(jeffcott.excitation, eps=0.0), jeffcott.runup)
    rows = sideband_peaks(crossings, modulated, plain, "disc_r")
    difference = [r for r in rows if r["combination"].startswith("|Ω − Ω_ex|")]
    assert len(difference) == 4 and all(2.0 < r["ratio"] < 6.0 for r in difference)
    (on_critical,) = [r for r in rows if r["combination"].startswith("Ω + Ω_ex")]
    assert on_critical["ratio"] < 0.8
