"""Eigenvalues: closed-form 2-DOF solution, the paper's λ1, λ2, and the anti-resonance candidates."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import isotropic_rotor

from antiresonance.analysis.linear.modes import critical_speeds, modes


def test_undamped_isotropic_matches_closed_form():
    # Per direction: m_d ÿ + k(y − y_j) = 0, 2 m_j ÿ_j + k(y_j − y) + 2 k_b y_j = 0.  det = 0 gives
    # 2 m_d m_j ω⁴ − (m_d (k + 2k_b) + 2 m_j k) ω² + 2 k k_b = 0.
    md, mj, k, kb = 5000.0, 500.0, 2.88e8, 4.0e8
    a, b, c = 2 * md * mj, -(md * (k + 2 * kb) + 2 * mj * k), 2 * k * kb
    omega_sq = np.sort(np.roots([a, b, c]).real)
    closed = np.sqrt(omega_sq)
    result = modes(isotropic_rotor(kb, 0.0).system())
    assert np.allclose(result.eigenvalues.real, 0.0, atol=1e-6 * closed.max())
    # each frequency twice (y and z) and ± imaginary parts: 8 roots
    assert np.allclose(np.sort(result.frequencies), np.repeat(closed, 4), rtol=1e-10)


def test_damped_isotropic_matches_characteristic_quartic():
    # (m_d λ² + k)(2 m_j λ² + 2c λ + k + 2k_b) − k² = 0, each root doubled (y and z)
    md, mj, k, kb, cb = 5000.0, 500.0, 2.88e8, 4.0e8, 2.0e5
    quartic = [2 * md * mj, 2 * md * cb, md * (k + 2 * kb) + 2 * mj * k, 2 * cb * k, 2 * k * kb]
    roots = np.roots(quartic)
    result = modes(isotropic_rotor(kb, cb).system())
    for root in roots:
        distance = np.sort(np.abs(result.eigenvalues - root))
        assert distance[1] < 1e-8 * abs(root)  # found twice


def test_paper_table1_eigenvalues(paper_spec, paper_system):
    # Paper section 3: λ1 = 0.971 Ω0 and λ2 = 6.547 Ω0; the literal Table 1 reading gives 0.9724 and 6.566.
    omega0 = paper_spec.model.omega0
    result = modes(paper_system)
    w = result.natural_frequencies() / omega0
    assert w.size == 3
    assert w[1] == pytest.approx(0.971, rel=3e-3)
    assert w[2] == pytest.approx(6.547, rel=3.5e-3)
    assert np.all(result.damping_ratios > 0)  # stable
    assert np.sum(np.abs(result.eigenvalues.imag) < 1e-9) == 2  # two overdamped (real) roots


def test_candidates_and_criticals(paper_system):
    result = modes(paper_system)
    w = result.natural_frequencies()
    rows = result.candidates()
    difference = [r for r in rows if r["kind"] == "difference" and r["mode_i"] == 1 and r["mode_j"] == 3]
    assert [r["n"] for r in difference] == [1, 2, 3]
    assert difference[1]["omega_ex_rad_s"] == pytest.approx((w[2] - w[0]) / 2)
    summed = [r for r in rows if r["kind"] == "sum" and r["mode_i"] == 2 and r["mode_j"] == 3 and r["n"] == 1]
    assert summed[0]["omega_ex_rad_s"] == pytest.approx(w[2] + w[1])
    crit = critical_speeds(paper_system)
    assert crit.size == 2  # the two close modes near 0.97 Ω0 merge into one critical speed
    assert crit[0] == pytest.approx(np.mean(w[:2]))
