"""Floquet analysis: kernel vs plain RK4, ε = 0 limit, step convergence, free-vibration decay, reduced basis,
first-order averaging on a textbook 2-DOF system."""

from dataclasses import replace

import numpy as np
import pytest
from builders import chain, two_dof

from antiresonance.analysis.linear.modes import modes
from antiresonance.analysis.periodic.averaging import averaged_decay_rate
from antiresonance.analysis.periodic.floquet import (
    RESOLUTION,
    FloquetControl,
    first_order_terms,
    floquet,
    floquet_convergence,
    floquet_path,
    monodromy,
    steps_per_period,
)
from antiresonance.analysis.transient.runup import RunUp, run_up
from antiresonance.bearings.excitation import Excitation
from antiresonance.io.model_file import load_model
from antiresonance.solvers.monodromy import propagate_reference

OMEGA0 = 240.0


@pytest.fixture(scope="module")
def jeffcott():
    spec = load_model("examples/jeffcott.toml")
    return spec.model.system(), spec.excitation


def test_kernel_matches_plain_rk4(jeffcott):
    system, excitation = jeffcott
    excitation = replace(excitation, eps=0.6, eps_c=0.3, phase_c=0.7)
    a0, (a_k, a_c), _ = first_order_terms(system, excitation)
    n_steps = 64
    h = excitation.period / n_steps

    def matrix(t):
        return a0 + (excitation.stiffness_factor(t) - 1) * a_k + (excitation.damping_factor(t) - 1) * a_c

    reference = propagate_reference(matrix, np.eye(8), h, n_steps)
    compiled = monodromy(system, excitation, n_steps)
    assert np.max(np.abs(compiled - reference)) <= 1e-12 * np.max(np.abs(reference))


def test_eps_zero_exponents_are_the_eigenvalues(jeffcott):
    system, excitation = jeffcott
    result = floquet(system, replace(excitation, eps=0.0))
    lam = result.eigenvalues
    assert np.allclose(np.sort_complex(lam), np.sort_complex(modes(system).eigenvalues), rtol=1e-12)
    ok = result.resolved
    assert ok.sum() == 7  # all but the stiff overdamped root at −12770 1/s (e^{λT} ≈ 1e-26)
    assert np.max(np.abs(result.exponents[ok] - lam[ok]) / np.abs(lam[ok])) < 1e-5
    assert np.all(lam[~ok].real * result.period < np.log(RESOLUTION))
    assert result.stable


def test_step_convergence(jeffcott):
    system, excitation = jeffcott
    check = floquet_convergence(system, replace(excitation, eps=0.8))
    assert check["max_relative_change"] < 1e-5
    assert check["decay_rate_change_per_s"] < 1e-4


def test_modes_are_continued(jeffcott):
    system, excitation = jeffcott
    result = floquet(system, replace(excitation, eps=0.8))
    for mode, omega in ((1, 232.5), (2, 233.4), (3, 1575.8)):
        members = result.exponents[result.modes == mode]
        assert members.size == 2
        assert np.allclose(np.sort(np.abs(members.imag)), omega, rtol=0.1)
    # paper section 3: modulation at Ω_ex = 5.576 Ω0, ε = 0.8 adds damping to the least-damped mode
    assert result.decay_rate > 1.8 * floquet(system, replace(excitation, eps=0.0)).decay_rate


def test_free_vibration_decay_matches_largest_exponent(jeffcott):
    """The RK4 run-up kernel on the assembled system at (almost) constant speed, zero unbalance, an initial disc offset:
    the per-revolution envelope decays at the rate of the largest Floquet exponent's real part."""
    system, excitation = jeffcott
    excitation = replace(excitation, eps=0.4)
    system = replace(system, unbalance=np.zeros(4, complex))
    speed, duration = 233.0, 3.0
    x0 = np.zeros(8)
    x0[[0, 1, 2]] = 1e-5, 0.5e-5, 1e-6
    result = run_up(system, excitation, RunUp(speed, speed + 1e-3, 1e-3 / duration), initial_state=x0)
    late = result.times > 1.0
    slope = np.polyfit(result.times[late], np.log(result.envelope[late, 0, 2]), 1)[0]
    expected = np.max(floquet(system, excitation).exponents.real)
    assert slope == pytest.approx(expected, rel=0.01)


def test_reduced_basis_truncation_check(jeffcott):
    system = chain()
    lam = modes(system).eigenvalues
    omega = np.sort(lam.imag[lam.imag > 0])
    excitation = Excitation(eps=0.3, omega_ex=omega[1] - omega[0])
    full = floquet(system, excitation)
    six = floquet(system, excitation, n_modes=6)
    assert six.basis["states"] == 12 and six.truncation["check_states"] == 24
    assert six.truncation["relative_change"] == pytest.approx(abs(six.decay_rate - full.decay_rate)
                                                              / full.decay_rate, rel=1e-9)
    assert six.truncation["relative_change"] < 0.05
    assert six.n_steps < full.n_steps  # the step follows the kept modes, not the dropped fast ones
    # the Ritz basis (undamped modes + static shapes at the bearing dofs) spanning every dof is the full system
    ritz = floquet(system, excitation, FloquetControl(basis="ritz"), n_modes=12, check_truncation=False)
    assert ritz.decay_rate == pytest.approx(full.decay_rate, rel=1e-8)
    assert floquet(system, excitation, FloquetControl(basis="ritz"), n_modes=6).truncation["relative_change"] < 0.05
    # a target mode is checked on its own decay rate
    third = floquet(system, excitation, n_modes=6, mode=3)
    wider = floquet(system, excitation, n_modes=12, check_truncation=False)
    assert third.truncation["mode"] == 3
    assert third.truncation["decay_rate_check_per_s"] == pytest.approx(wider.decay_rate_of(3), rel=1e-12)
    # The Jeffcott rotor's stiff overdamped root (journal mass on the film damping, −12770 1/s) takes part in
    # the modulated damping: dropping it changes the least-damped decay rate by 13 %, and the check says so.
    system, excitation = jeffcott
    three = floquet(system, replace(excitation, eps=0.8), n_modes=3)
    assert three.basis["states"] == 7
    assert three.truncation["relative_change"] > 0.1


@pytest.mark.parametrize("eps", [0.03, 0.06])
@pytest.mark.parametrize("detuning", [0.95, 1.0, 1.05])
def test_averaging_difference_combination(eps, detuning):
    system = two_dof()
    lam = modes(system).eigenvalues
    omega = np.sort(lam.imag[lam.imag > 0])
    omega_ex = detuning * (omega[1] - omega[0])
    excitation = Excitation(eps=eps, omega_ex=omega_ex)
    computed = floquet(system, excitation).decay_rate
    averaged = averaged_decay_rate(system, excitation, [omega_ex])[0]
    sigma1 = -lam.real[np.argmin(np.abs(lam - 1j * omega[0]))]
    assert computed - sigma1 > 0.01 * sigma1  # the anti-resonance adds damping to mode 1
    assert averaged == pytest.approx(computed, rel=1e-3)


def test_averaging_principal_parametric_instability():
    system = two_dof()
    lam = modes(system).eigenvalues
    omega1 = np.min(lam.imag[lam.imag > 0])
    excitation = Excitation(eps=0.1, omega_ex=2 * omega1)
    result = floquet(system, excitation)
    assert not result.stable
    assert averaged_decay_rate(system, excitation, [2 * omega1])[0] == pytest.approx(result.decay_rate, rel=0.02)


def test_path_equals_single_points(jeffcott):
    system, excitation = jeffcott
    path = floquet_path(system, replace(excitation, eps=0.8), (0.25, 0.5, 1.0))
    single = floquet(system, replace(excitation, eps=0.4))
    assert path[1].decay_rate == pytest.approx(single.decay_rate, rel=1e-5)  # steps set by the top depth
    assert path[1].excitation.eps == pytest.approx(0.4)


def test_control_validation():
    with pytest.raises(Exception, match="max_eps_step"):
        FloquetControl(max_eps_step=0.0)
    system = two_dof()
    assert steps_per_period(system, Excitation(eps=0.1, omega_ex=1.0), FloquetControl(steps=100)) == 100


def test_third_order_combination_needs_the_third_harmonic():
    """Ω_ex = (ω2 − ω1)/3: a square wave (harmonics 1, 1/3, 1/5 …) couples the modes at first order, a sine
    does not; the averaging over the waveform's 3rd harmonic gives the square wave's gain."""
    system = two_dof()
    lam = modes(system).eigenvalues
    omega = np.sort(lam.imag[lam.imag > 0])
    omega_ex = (omega[1] - omega[0]) / 3
    sigma1 = -lam.real[np.argmin(np.abs(lam - 1j * omega[0]))]
    fine = FloquetControl(steps=2000)  # the square wave's jumps make RK4 first order: small steps
    gains = {}
    for waveform in ("sin", "square"):
        excitation = Excitation(eps=0.06, omega_ex=omega_ex, waveform=waveform)
        gains[waveform] = (floquet(system, excitation, fine).decay_rate - sigma1,
                           averaged_decay_rate(system, excitation, [omega_ex])[0] - sigma1)
    assert gains["square"][1] == pytest.approx(gains["square"][0], rel=0.05)
    assert gains["sin"][1] == pytest.approx(0.0, abs=1e-12)  # no 3rd harmonic: nothing at first order
    assert gains["sin"][0] < 0.05 * gains["square"][0]


def test_speed_dependent_models_get_their_speed():
    """A model's ``system(speed)`` is assembled at the speed asked for (the protocol every model type offers),
    and ``--speed criticalK`` of a model without a method of its own iterates the critical speed at that
    speed (:func:`~antiresonance.analysis.methods.assembled_critical_speeds`)."""
    from antiresonance.commands.options import resolve_speed

    class Stiffening:
        def system(self, speed=None):
            base = two_dof()
            return replace(base, stiffness=base.stiffness * (1 + 0.01 * (speed or 0.0)))

    assert Stiffening().system(10.0).stiffness[0, 0] == pytest.approx(1.1)
    assert two_dof().system(10.0).stiffness[0, 0] == pytest.approx(1.0)  # a RotorSystem is its own model
    first = resolve_speed("critical1", Stiffening())
    omega_at_first = modes(Stiffening().system(first)).natural_frequencies()[0]
    assert first == pytest.approx(omega_at_first, rel=1e-3)  # two fixed-point passes converge this fast here
    assert resolve_speed("600 rpm", two_dof()) == pytest.approx(20 * np.pi)


def test_coefficient_table_law_equals_the_sine_law(jeffcott):
    """A :class:`PeriodicCoefficients` table holding ε·K_b sin θ, ε·C_b sin θ per bearing gives the same
    exponents and averaging estimate as the (1 + ε sin Ω_ex t) law."""
    from antiresonance.bearings.periodic import PeriodicCoefficients

    system, excitation = jeffcott
    spec = load_model("examples/jeffcott.toml")
    k, c = spec.model.bearing.stiffness, spec.model.bearing.damping
    zeros = np.zeros((1, 1, 2, 2))
    table = PeriodicCoefficients(excitation.omega_ex, zeros, 0.8 * k[None, None], zeros, 0.8 * c[None, None],
                                 k[None], c[None])
    law = replace(excitation, eps=0.8)
    by_table, by_law = floquet(system, table), floquet(system, law)
    assert by_table.n_steps == by_law.n_steps
    assert np.allclose(np.sort_complex(by_table.exponents[by_table.resolved]),
                       np.sort_complex(by_law.exponents[by_law.resolved]), rtol=1e-9)
    omega_ex = [1300.0]
    assert averaged_decay_rate(system, table, omega_ex)[0] == pytest.approx(
        averaged_decay_rate(system, law, omega_ex)[0], rel=1e-9)


def test_waveform_rows_realigned_to_a_wider_table():
    from antiresonance.analysis.periodic.floquet import aligned_rows
    from antiresonance.solvers.waveform import pack_term, waveform_values

    row = pack_term("fourier", 0.7, 0.3, (0.2, 0.5), (1.0, -0.4))[None]
    wide = aligned_rows(row, row.shape[1] + 6)
    theta = np.linspace(0.0, 6.0, 50)
    assert np.array_equal(waveform_values(row[0], theta), waveform_values(wide[0], theta))
