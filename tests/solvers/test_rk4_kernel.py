"""The compiled RK4 kernel: agreement with the plain-NumPy reference, order 4, resumable chunks."""

from __future__ import annotations

import math

import numpy as np
import pytest

from antiresonance.analysis.transient.rk4_stepper import assembled_operands
from antiresonance.bearings.excitation import Excitation
from antiresonance.solvers import rk4
from antiresonance.solvers.envelope import REVOLUTIONS, new_recorder


def _integrate(system, excitation, omega_start, accel, h, n_steps, x0, chunks=1):
    operands = assembled_operands(system, excitation)
    x = np.array(x0, dtype=float)
    stations = np.array([[s.iy, s.iz] for s in system.stations], dtype=np.int64)
    recorder = new_recorder(stations, 100000, 0, 0, 1, np.inf)
    phasors = np.full(6, np.nan)
    bounds = np.linspace(0, n_steps, chunks + 1).astype(np.int64)
    for begin, end in zip(bounds[:-1], bounds[1:]):
        rk4.runup_chunk(operands, omega_start, accel, excitation.omega_ex, h, int(begin), int(end), x, phasors,
                        recorder)
    return x, recorder.envelope[: int(recorder.counters[REVOLUTIONS])]


def _reference(system, excitation, omega_start, accel, h, n_steps, x0):
    n = system.n_dof

    def a_of_t(t):
        return system.state_matrix(float(excitation.stiffness_factor(t)), float(excitation.damping_factor(t)))

    minv_u = np.linalg.solve(system.mass, system.unbalance)

    def b_of_t(t):
        omega, phi = omega_start + accel * t, omega_start * t + 0.5 * accel * t * t
        force = (minv_u * np.exp(1j * phi) * (omega**2 - 1j * accel)).real
        return np.concatenate([np.zeros(n), force])

    return rk4.rk4_reference(a_of_t, b_of_t, x0, h, n_steps)[-1]


@pytest.mark.parametrize("waveform", ["sin", "square", "triangle"])
def test_kernel_matches_numpy_reference(paper_system, waveform):
    excitation = Excitation(eps=0.6, omega_ex=1338.24, eps_c=0.3, phase_c=0.7, waveform=waveform)
    x0 = np.linspace(1e-6, 8e-6, 8)
    h, n_steps = 1e-4, 3000  # 3000 steps crosses the phasor resync (every 1024 steps) twice
    x, _ = _integrate(paper_system, excitation, 150.0, 5.0, h, n_steps, x0)
    ref = _reference(paper_system, excitation, 150.0, 5.0, h, n_steps, x0)
    assert np.allclose(x, ref, rtol=1e-9, atol=1e-9 * np.max(np.abs(ref)))


def test_fourier_waveform_equals_sin():
    # fourier with b_1 = 1 is the sine waveform; scaling keeps the peak at 1
    theta = np.linspace(0, 2 * np.pi, 101)
    assert np.allclose(Excitation(0.5, 10.0, waveform="fourier", fourier_sin=(2.0,)).w(theta), np.sin(theta))
    three = Excitation(0.5, 10.0, waveform="fourier", fourier_sin=(1.0, 0.0, 1 / 3))
    assert np.max(np.abs(three.w(np.linspace(0, 2 * np.pi, 20001)))) == pytest.approx(1.0, abs=1e-6)


def test_chunked_equals_single_call(paper_system):
    excitation = Excitation(eps=0.8, omega_ex=1338.24)
    x0 = np.zeros(8)
    one, env_one = _integrate(paper_system, excitation, 0.0, 5.0, 1.2e-4, 20480, x0, chunks=1)
    for chunks in (7, 20):  # 20 slices put boundaries on multiples of the phasor resync interval (1024)
        many, env_many = _integrate(paper_system, excitation, 0.0, 5.0, 1.2e-4, 20480, x0, chunks=chunks)
        assert np.array_equal(one, many)
        assert np.array_equal(env_one, env_many)


def test_fourth_order_convergence(paper_system):
    # Global error of RK4 ∝ h⁴: halving the step divides the error by ≈ 16.  Modulated coefficients and
    # a chirped unbalance force, so every term of the kernel contributes.
    excitation = Excitation(eps=0.5, omega_ex=1338.24)
    x0 = np.linspace(1e-6, 8e-6, 8)
    span = 0.02
    steps = [400, 800, 1600, 3200]  # h·max|λ| ≤ 1 from the coarsest step on
    finals = [_integrate(paper_system, excitation, 200.0, 5.0, span / n, n, x0)[0] for n in steps]
    reference = _integrate(paper_system, excitation, 200.0, 5.0, span / 51200, 51200, x0)[0]
    errors = [np.linalg.norm(f - reference) for f in finals]
    orders = [math.log2(errors[i] / errors[i + 1]) for i in range(len(errors) - 1)]
    assert all(3.7 < p < 4.3 for p in orders), orders
