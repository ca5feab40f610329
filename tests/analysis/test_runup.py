"""Run-up physics: steady state at slow acceleration, the classic transient attenuation against SciPy,
ε = 0 equal to constant coefficients, instability reported in words."""

from __future__ import annotations

import re

import numpy as np
import pytest
from conftest import isotropic_rotor
from scipy.integrate import solve_ivp

from antiresonance.analysis.linear.modes import modes
from antiresonance.analysis.linear.peaks import peak_of
from antiresonance.analysis.linear.response import steady_state, unbalance_response
from antiresonance.analysis.transient.runup import RunUp, check_convergence, run_up
from antiresonance.bearings.excitation import Excitation
from antiresonance.bearings.linear import LinearBearing
from antiresonance.models.jeffcott import JeffcottRotor
from antiresonance.solvers.step_rule import StepControl


def test_eps_zero_is_identical_to_constant_coefficients(paper_system):
    runup = RunUp(150.0, 320.0, 50.0)
    constant = run_up(paper_system, Excitation(), runup)
    zero_depth = run_up(paper_system, Excitation(eps=0.0, omega_ex=1338.24), runup)
    assert np.array_equal(constant.envelope, zero_depth.envelope)
    assert constant.step == zero_depth.step


def test_slow_runup_peaks_match_steady_state(paper_system):
    # Ω̇/ω² ≈ 4e-6 ≪ ζ1² ≈ 1.2e-4: the run-up passes the 1st critical quasi-statically, so its envelope
    # must reach the analytic steady peaks (within 2%, the bound) at the same speed.
    start = 200.0
    runup = RunUp(start, 270.0, 0.2)
    result = run_up(paper_system, Excitation(), runup, initial_state=steady_state(paper_system, start))
    steady = unbalance_response(paper_system, np.linspace(200.0, 270.0, 14001))
    for dof in ("disc_y", "disc_z", "disc_r", "journal_y", "journal_z", "journal_r"):
        transient = peak_of(result.peaks, dof, "mode 1")
        analytic = peak_of(steady.peaks, dof, "mode 1")
        assert transient["amplitude_m"] == pytest.approx(analytic["amplitude_m"], rel=0.02), dof
        assert transient["speed_rad_s"] == pytest.approx(analytic["speed_rad_s"], rel=0.01), dof


def _scipy_runup_peak(system, speed_start, accel, t_end):
    """Independent reference: DOP853 at rtol 1e-10 on the assembled first-order system, max |y_disc|."""
    a = system.state_matrix()
    n = system.n_dof
    minv_u = np.linalg.solve(system.mass, system.unbalance)

    def rhs(t, x):
        omega, phi = speed_start + accel * t, speed_start * t + 0.5 * accel * t * t
        force = (minv_u * np.exp(1j * phi) * (omega**2 - 1j * accel)).real
        return a @ x + np.concatenate([np.zeros(n), force])

    x0 = steady_state(system, speed_start)
    t = np.linspace(0.0, t_end, int(t_end * (speed_start + accel * t_end) / (2 * np.pi) * 80) + 1)
    solution = solve_ivp(rhs, (0.0, t_end), x0, method="DOP853", rtol=1e-10, atol=1e-16, t_eval=t)
    y = np.abs(solution.y[0])
    k = int(np.argmax(y))
    return y[k], speed_start + accel * t[k]


def test_transient_attenuation_and_shift_vs_scipy():
    # Classic result (Lewis 1932; Markert & Seidler 2001): passing a lightly damped critical at constant
    # acceleration, the peak falls below the steady peak and moves above the critical speed, both more as
    # Ω̇/ω² grows.  Reference: SciPy DOP853 (rtol 1e-10), an independent integrator.
    rotor = isotropic_rotor(k_bearing=4.0e8, c_bearing=2.0e4, delta=1e-5)
    system = rotor.system()
    omega = modes(system).natural_frequencies()[0]
    steady_peak = np.max(unbalance_response(system, np.linspace(0.8 * omega, 1.2 * omega, 40001)).amplitude[:, 0, 0])
    ratios, shifts = [], []
    for alpha in (3e-4, 1e-3, 3e-3):
        accel = alpha * omega**2
        start, end = 0.75 * omega, 1.35 * omega
        result = run_up(system, Excitation(), RunUp(start, end, accel), initial_state=steady_state(system, start))
        ours = peak_of(result.peaks, "disc_y", "mode 1")
        ref_amp, ref_speed = _scipy_runup_peak(system, start, accel, (end - start) / accel)
        assert ours["amplitude_m"] == pytest.approx(ref_amp, rel=2e-3)
        assert ours["speed_rad_s"] == pytest.approx(ref_speed, abs=2 * np.pi * accel / omega + 1e-3 * omega)
        ratios.append(ours["amplitude_m"] / steady_peak)
        shifts.append(ours["speed_rad_s"] / omega - 1)
    assert ratios[0] > ratios[1] > ratios[2]  # more attenuation at higher acceleration
    assert 0 < shifts[0] < shifts[1] < shifts[2]  # the peak moves up
    assert ratios[2] < 0.8


def test_unstable_system_is_reported_in_words():
    # Strong follower (cross-coupled) bearing stiffness destabilises the forward mode: the run-up must stop
    # with a growth message instead of producing NaN or overflowing.
    q = 1.5e9
    bearing = LinearBearing([[4.0e8, q], [-q, 4.0e8]], 2.0e4 * np.eye(2))
    system = JeffcottRotor(5000.0, 500.0, 2.88e8, bearing, 1e-5).system()
    assert np.any(modes(system).eigenvalues.real > 0)
    result = run_up(system, Excitation(), RunUp(0.0, 400.0, 50.0))
    assert not result.stable
    assert re.match(r"unstable: amplitude grew ×[\d.e+]+ between Ω = [\d.]+ and [\d.]+ rad/s \(growth rate "
                    r"[\d.e+]+ 1/s\)", result.message), result.message
    assert np.all(np.isfinite(result.envelope))
    assert result.speeds[-1] < 400.0


def test_convergence_check_and_history(paper_system):
    runup = RunUp(150.0, 330.0, 20.0)
    coarse, fine, report = check_convergence(paper_system, Excitation(0.8, 1338.24), runup)
    assert fine.step == pytest.approx(coarse.step / 2, rel=1e-4)  # whole steps: h = duration / n_steps
    assert report["peaks"] and report["max_relative_change"] < 1e-4
    with_history = run_up(paper_system, Excitation(), runup, history_interval=1e-3)
    assert with_history.history.shape[1] == 4
    assert np.allclose(np.diff(with_history.history_time), with_history.history_time[0], rtol=1e-9)


def test_step_rule_follows_fastest_dynamics(paper_system):
    result = run_up(paper_system, Excitation(0.8, 1338.24), RunUp(0.0, 50.0, 5.0), StepControl())
    rule = result.step_rule
    assert rule["lambda_max_per_s"] > 1.2e4  # the overdamped journal mode, damping scaled by 1 + ε
    assert result.step <= 2.0 / rule["lambda_max_per_s"] * (1 + 1e-12)
