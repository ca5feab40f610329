"""The mechanism study (reproduce mechanism) on the paper's Jeffcott rotor: full state by two methods, the
Ritz basis against it, which coefficients carry the gain, and the reduction against ζ1."""

import numpy as np
import pytest

from antiresonance.analysis.periodic.floquet import floquet
from antiresonance.bearings.excitation import Excitation
from antiresonance.reproduce.mechanism import EPS, study


@pytest.fixture(scope="module")
def jeffcott(paper_spec):
    system = paper_spec.model.system()
    return system, study("Jeffcott rotor", system, paper_spec.excitation.omega_ex, paper_spec.model.omega0, (2, 3),
                         None, sweep=np.linspace(1.0, 6.0, 6))


def test_full_state_hill_equals_the_monodromy_matrix(jeffcott, paper_spec):
    """Hill's method (no time step) and the full-state RK4 monodromy matrix give the same decay rate (1e-3)."""
    system, result = jeffcott
    mono = floquet(system, Excitation(eps=EPS, omega_ex=paper_spec.excitation.omega_ex)).decay_rate_of(result["mode"])
    assert result["parts"]["K and C"] == pytest.approx(mono, rel=1e-3)


def test_target_is_the_lightly_damped_first_critical_mode_and_the_ritz_basis_is_exact(jeffcott):
    """Mode 2 (−2.6 ± 233.4i, ζ = 0.011); the Ritz basis (its static shapes span the bearing dofs) equals the
    full state, the two lowest complex modes alone show no gain (measured 2.57 vs 2.57 unmodulated)."""
    _, result = jeffcott
    assert result["mode"] == 2 and result["zeta1"] == pytest.approx(0.011, abs=5e-4)
    ritz = [b["decay_rate_per_s"] for b in result["bases"] if b["basis"] == "ritz"]
    assert np.allclose(ritz, result["parts"]["K and C"], rtol=2e-3)
    (two_modes,) = [b["decay_rate_per_s"] for b in result["bases"] if b["basis"] == "modal" and b["modes"] == 2]
    assert two_modes == pytest.approx(result["sigma0_per_s"], rel=0.02)


def test_stiffness_carries_the_gain_and_the_reduction_falls_with_zeta(jeffcott):
    """σ: unmodulated 2.6, K and C 5.0, K only 5.6, C only 1.7 1/s (damping modulation alone removes
    damping); the predicted reduction 1 − σ0/σ falls as the bearing damping (ζ1) grows: 77 % … 32 %."""
    _, result = jeffcott
    parts, sigma0 = result["parts"], result["sigma0_per_s"]
    assert parts["K only"] > parts["K and C"] > 1.5 * sigma0 > sigma0 > parts["C only"]
    reductions = [row["reduction"] for row in result["damping_scan"]]
    assert np.all(np.diff(reductions) < 0) and reductions[0] > 0.7 and reductions[-1] < 0.4
