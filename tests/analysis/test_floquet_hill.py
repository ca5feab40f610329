"""Full-state Floquet exponents by Hill's method against the compiled RK4 monodromy matrix (Jeffcott rotor),
their convergence in the harmonic count, and the reduced-basis check against them."""

from dataclasses import replace

import numpy as np
import pytest
from builders import chain

from antiresonance.analysis.periodic.floquet import FloquetControl, floquet
from antiresonance.analysis.periodic.hill import (
    HillControl,
    basis_study,
    choose_basis_size,
    hill_exponent,
    hill_floquet,
)
from antiresonance.bearings.excitation import Excitation
from antiresonance.io.model_file import load_model


@pytest.fixture(scope="module")
def jeffcott():
    spec = load_model("examples/jeffcott.toml")
    return spec.model.system(), spec.excitation


@pytest.mark.parametrize("eps", [0.4, 0.8])
def test_equals_the_rk4_monodromy_exponent(jeffcott, eps):
    """Mode 2 (the 1st critical) at the paper's Ω_ex: Hill's exponent equals the RK4 monodromy exponent at
    1280 steps per period (RK4 error 5e-13 there, from the order-4 sequence below) to 1e-8 relative."""
    system, excitation = jeffcott
    law = replace(excitation, eps=eps)
    hill = hill_exponent(system, law, 2, HillControl(tolerance=1e-10))
    assert hill.converged
    errors = []
    for steps in (160, 320, 1280):
        result = floquet(system, law, FloquetControl(steps=steps))
        errors.append(abs(result.exponents[result.mode_index(2)] - hill.exponent) / abs(hill.exponent))
    assert errors[2] <= 1e-8
    assert 12 <= errors[0] / errors[1] <= 20  # RK4's order 4 measured against Hill's exponent: 2^4 = 16


def test_harmonic_convergence_is_geometric(jeffcott):
    """A sine law couples neighbouring harmonics only: the exponent converges faster than any power of H."""
    system, excitation = jeffcott
    hill = hill_exponent(system, replace(excitation, eps=0.8), 2, HillControl(tolerance=1e-12))
    changes = [row["relative_change"] for row in hill.convergence[1:]]
    assert changes[0] > 1e-5 and changes[2] < 1e-8 and changes[1] < 0.2 * changes[0]


def test_eps_zero_is_the_eigenvalue(jeffcott):
    system, excitation = jeffcott
    hill = hill_exponent(system, replace(excitation, eps=0.0), 2)
    assert hill.exponent == pytest.approx(complex(-2.570749251133009, 233.3646107088624), rel=1e-12)


def test_reduced_bases_against_the_full_state():
    """12-mass chain, mode 1 damped by a combination with mode 3 (Ω_ex = ω3 − ω1, ε = 0.5), each basis against
    the Hill exponent.  All 12 modes reproduce it; the Ritz basis converges by doubling (3 → 6 modes: 1.4 %,
    6 → 12: 0.02 %); the complex-mode basis changes by only 0.9 % from 4 to 8 modes while 4 modes are 6 % off,
    which the full-state reference catches."""
    system = chain()
    omegas = np.sort(np.abs(np.linalg.eigvals(system.state_matrix()).imag))[::2]
    excitation = Excitation(eps=0.5, omega_ex=float(omegas[2] - omegas[0]))
    reference = hill_exponent(system, excitation, 1)
    study = basis_study(system, excitation, 1, sizes=(3, 6, 12), reference=reference)
    errors = {(row["basis"], row["modes"]): row["relative_error"] for row in study["rows"]}
    assert errors["modal", 12] <= 1e-5 and errors["ritz", 12] <= 1e-5  # the full state, up to the RK4 step
    ritz = choose_basis_size(system, excitation, 1, kind="ritz", start=3)
    assert ritz["converged"] and ritz["modes"] == 6 and errors["ritz", 6] < 1e-3
    fooled = choose_basis_size(system, excitation, 1, kind="modal", start=2)
    assert fooled["modes"] == 4 and fooled["history"][1]["relative_change"] > 0.01
    checked = choose_basis_size(system, excitation, 1, kind="modal", start=2, reference=reference)
    assert checked["modes"] == 12 and checked["relative_error_full_state"] <= 1e-5


def test_turbine_full_state_exponent():
    """examples/turbine.toml (488 states) at 310 rad/s, Ω_ex = 942.23 rad/s, ε = 0.8, mode 3 (the critical):
    σ = 53.853 1/s by Hill's method; the default 8-mode Ritz basis must be within 1 % of it."""
    spec = load_model("examples/turbine.toml")
    system = spec.model.system(310.0)
    law = replace(spec.excitation, eps=0.8)
    hill = hill_exponent(system, law, 3)
    assert hill.converged and hill.decay_rate == pytest.approx(53.853, rel=1e-4)
    ritz = floquet(system, law, FloquetControl(basis="ritz"), 8, check_truncation=False)
    assert ritz.decay_rate_of(3) == pytest.approx(hill.decay_rate, rel=0.01)


def test_choose_basis_size_stops_at_the_largest():
    """``largest`` ends the doubling unconverged (the CLI's automatic size stops at 32 modes): on the 12-mass
    chain the modal basis from 2 modes is not converged at 4 (changes 0.9 % then 6 %: see above), and with
    ``largest=2`` only one size is tried."""
    system = chain()
    omegas = np.sort(np.abs(np.linalg.eigvals(system.state_matrix()).imag))[::2]
    excitation = Excitation(eps=0.5, omega_ex=float(omegas[2] - omegas[0]))
    alone = choose_basis_size(system, excitation, 1, kind="modal", start=2, largest=2)
    assert alone["modes"] == 2 and not alone["converged"] and len(alone["history"]) == 1
    least = choose_basis_size(system, excitation, None, kind="ritz", start=3, largest=6)
    assert [row["modes"] for row in least["history"]] == [3, 6] and least["modes"] in (3, 6)


def test_hill_floquet_is_a_floquet_result(jeffcott):
    """:func:`hill_floquet`: Hill's exponents of the chosen modes as a FloquetResult (each with its conjugate,
    multipliers e^{ρT}, no time step), equal in real part to the RK4 monodromy's at 1280 steps (1e-8 relative,
    as above), its least-damped mode and verdict over those modes."""
    system, excitation = jeffcott
    law = replace(excitation, eps=0.8)
    result, found = hill_floquet(system, law, [1, 2], speed=233.0)
    assert [h.mode for h in found] == [1, 2] and result.n_steps == 0 and result.speed == 233.0
    assert list(result.modes) == [1, 1, 2, 2] and np.all(result.resolved)
    assert result.exponents[1] == np.conj(result.exponents[0])
    assert np.allclose(result.multipliers, np.exp(result.exponents * result.period), rtol=1e-14)
    reference = floquet(system, law, FloquetControl(steps=1280))
    for mode in (1, 2):
        assert result.decay_rate_of(mode) == pytest.approx(reference.decay_rate_of(mode), rel=1e-8)
    assert result.stable and result.to_dict()["least_damped_mode"] in (1, 2)
    assert result.basis == {"modes_kept": 3, "modes_total": 3, "states": 8}
