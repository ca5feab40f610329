"""Harmonic balance (Hill's method) steady response of the time-periodic system: the ε = 0 limit against the
analytic and transfer-matrix responses, the condensed solve against the full Hill matrix, the table and Fourier
laws against the sine law, the harmonic-count check, and slow RK4 run-up peaks."""

from dataclasses import replace

import numpy as np
import pytest
import scipy.sparse.linalg as spla
from builders import make_rotor

from antiresonance.analysis.linear.response import steady_state, unbalance_response
from antiresonance.analysis.linear.transfer_matrix import unbalance_response as line_response
from antiresonance.analysis.periodic.harmonic_balance import HarmonicControl, harmonic_balance, time_maximum
from antiresonance.analysis.periodic.system import periodic_system
from antiresonance.analysis.transient.runup import RunUp, run_up
from antiresonance.bearings.excitation import Excitation
from antiresonance.bearings.periodic import PeriodicCoefficients
from antiresonance.io.model_file import load_model
from antiresonance.solvers.waveform import fourier_coefficients, pack_term, waveform_values


@pytest.fixture(scope="module")
def jeffcott():
    spec = load_model("examples/jeffcott.toml")
    return spec.model, spec.excitation


def test_eps_zero_is_the_analytic_response(jeffcott):
    model, excitation = jeffcott
    speeds = np.linspace(50.0, 900.0, 171)
    hb = harmonic_balance(model, replace(excitation, eps=0.0), speeds)
    analytic = unbalance_response(model.system(), speeds)
    assert hb.convergence["harmonics"] == 0 and hb.orders.tolist() == [0]
    assert np.max(np.abs(hb.maximum - analytic.amplitude)) <= 1e-9 * np.max(analytic.amplitude)
    assert np.max(np.abs(hb.harmonics[:, 0] - analytic.complex_response)) <= 1e-9 * np.max(analytic.amplitude)


def test_eps_zero_shaft_line_is_the_transfer_matrix_response():
    """Speed-dependent bearings and gyroscopics: the system is re-assembled per speed; reference: the
    transfer-matrix (Riccati sweep) response, an independent algorithm."""
    line = make_rotor()
    speeds = np.linspace(20.0, 900.0, 45)
    hb = harmonic_balance(line, Excitation(eps=0.0, omega_ex=700.0), speeds)
    reference = line_response(line, speeds)
    assert np.max(np.abs(hb.maximum - reference.amplitude)) <= 1e-9 * np.max(reference.amplitude)


def test_condensed_solve_equals_the_full_hill_matrix():
    """The solve condensed on the bearing dofs equals a sparse LU of the whole block system (shaft line with
    speed-dependent, cross-coupled bearings, ε = 0.6, H = 3)."""
    line = make_rotor()
    excitation = Excitation(eps=0.6, omega_ex=450.0, eps_c=0.3, phase_c=0.5)
    speed, h = 310.0, 3
    hb = harmonic_balance(line, excitation, [speed], HarmonicControl(harmonics=h))
    system = line.system(speed)
    periodic = periodic_system(system, excitation, 2 * h)
    rhs = np.zeros((2 * h + 1) * system.n_dof, complex)
    rhs[h * system.n_dof:(h + 1) * system.n_dof] = system.unbalance * speed**2
    full = spla.spsolve(periodic.block_matrix(1j * speed, h), rhs).reshape(2 * h + 1, system.n_dof)
    index = [[s.iy, s.iz] for s in system.stations]
    expected = full[:, index]
    assert np.max(np.abs(hb.harmonics[0] - expected)) <= 1e-10 * np.max(np.abs(expected))


def test_table_and_fourier_laws_equal_the_sine_law(jeffcott):
    model, excitation = jeffcott
    k, c = model.bearing.stiffness, model.bearing.damping
    zeros = np.zeros((1, 1, 2, 2))
    law = replace(excitation, eps=0.7)
    table = PeriodicCoefficients(law.omega_ex, zeros, 0.7 * k[None, None], zeros, 0.7 * c[None, None], k[None],
                                 c[None])
    fourier = replace(law, waveform="fourier", fourier_sin=(1.0,))
    speeds = np.linspace(150.0, 400.0, 26)
    control = HarmonicControl(harmonics=4)
    by_law = harmonic_balance(model, law, speeds, control)
    for other in (table, fourier):
        result = harmonic_balance(model, other, speeds, control)
        assert np.max(np.abs(result.harmonics - by_law.harmonics)) <= 1e-9 * np.max(np.abs(by_law.harmonics))


@pytest.mark.parametrize("kind", ["sin", "square", "triangle", "fourier"])
def test_waveform_fourier_coefficients(kind):
    """The series of :func:`fourier_coefficients` reproduces the kernel's waveform (square: in the mean, it has
    Gibbs overshoot at its jumps)."""
    row = pack_term(kind, 0.7, 0.4, (0.3, 0.1, 0.2), (0.5, -0.4))
    theta = np.linspace(0.0, 2 * np.pi, 2048, endpoint=False) + 1e-3
    c = fourier_coefficients(row, 600)
    series = 2 * np.real(np.exp(1j * np.outer(theta, np.arange(1, 601))) @ c)
    error = np.sqrt(np.mean((series - waveform_values(row, theta)) ** 2))
    assert error <= {"sin": 1e-14, "fourier": 1e-14, "triangle": 1e-4, "square": 0.03}[kind]


def test_harmonic_count_is_chosen_by_convergence(jeffcott):
    model, excitation = jeffcott
    control = HarmonicControl(tolerance=1e-4)
    hb = harmonic_balance(model, replace(excitation, eps=0.8), np.linspace(200.0, 270.0, 36), control)
    history = hb.convergence["history"]
    assert hb.convergence["converged"] and history[-1]["max_relative_change"] < 1e-4
    assert all(row["max_relative_change"] >= 1e-4 for row in history[1:-1])
    fixed = harmonic_balance(model, replace(excitation, eps=0.8), np.linspace(200.0, 270.0, 36),
                             HarmonicControl(harmonics=hb.convergence["harmonics"] + 4))
    assert np.max(np.abs(fixed.maximum - hb.maximum)) <= 1e-4 * np.max(fixed.maximum)


def test_time_maximum_of_one_sideband_pair():
    """Q(θ) = 1 + a e^{iθ}: max |Q| = 1 + |a| (y only, z zero; r equals |y| then)."""
    harmonics = np.zeros((3, 1, 2), complex)
    harmonics[1, 0, 0], harmonics[2, 0, 0] = 1.0, 0.3j
    top = time_maximum(harmonics)
    assert top[0, 0] == pytest.approx(1.3, rel=1e-12) and top[0, 2] == pytest.approx(1.3, rel=1e-12)


@pytest.mark.parametrize("eps", [0.4, 0.8])
def test_slow_runup_peak_matches(jeffcott, eps):
    """RK4 run-up at 0.5 rad/s² from the steady orbit at 180 rad/s through the 1st critical (ζ ≈ 0.011,
    σ ≈ 2.6-5 1/s: the sweep attenuates the disc peak by about 0.1 %) against the harmonic-balance maximum:
    measured 0.15 % (ε = 0.4) and 0.12 % (ε = 0.8)."""
    model, excitation = jeffcott
    system, law = model.system(), replace(excitation, eps=eps)
    runup = run_up(system, law, RunUp(180.0, 290.0, 0.5), initial_state=steady_state(system, 180.0))
    hb = harmonic_balance(model, law, np.linspace(180.0, 290.0, 551))
    inside = runup.speeds > 200.0
    peak = np.max(runup.curves()["disc_r"][inside])
    assert peak == pytest.approx(np.max(hb.curves()["disc_r"]), rel=0.01)


def test_time_maximum_against_dense_sampling():
    """Random harmonics (H = 5, decaying like a converged series): the sampled and refined maximum
    give the maximum of |y|, |z| and r within 1e-4 of 8192 samples (12 samples per harmonic and the parabola)."""
    from antiresonance.analysis.periodic.harmonic_balance import major_axis

    rng = np.random.default_rng(7)
    orders = np.arange(-5, 6)
    harmonics = (rng.normal(size=(11, 3, 2)) + 1j * rng.normal(size=(11, 3, 2))) * 0.5 ** np.abs(orders)[:, None, None]
    theta = np.linspace(0, 2 * np.pi, 8192, endpoint=False)
    path = np.einsum("tk,ksd->tsd", np.exp(1j * np.outer(theta, orders)), harmonics)
    dense = np.stack([np.abs(path[..., 0]).max(0), np.abs(path[..., 1]).max(0),
                      major_axis(path[..., 0], path[..., 1]).max(0)], -1)
    assert np.max(np.abs(time_maximum(harmonics) - dense) / dense) <= 1e-4
