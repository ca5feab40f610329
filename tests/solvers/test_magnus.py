"""The compiled exponential integrators (solvers.magnus): the Padé scaling-and-squaring exponential against
SciPy's, the kernel against its plain-NumPy reference (1e-10), the orders 2 and 4 by step halving against the
compiled RK4 monodromy matrix (Jeffcott rotor, stiff overdamped journal root at −12770 1/s), and a stiff
constant system that RK4 would need 10⁶ steps for and the exponential takes exactly in one."""

from dataclasses import replace

import numpy as np
import pytest
import scipy.linalg

from antiresonance.analysis.periodic.floquet import first_order_terms, monodromy
from antiresonance.io.model_file import load_model
from antiresonance.solvers.magnus import (
    WORK,
    expm_into,
    magnus_monodromy,
    magnus_monodromy_reference,
)
from antiresonance.solvers.waveform import pack_term


@pytest.fixture(scope="module")
def jeffcott_terms():
    spec = load_model("examples/jeffcott.toml")
    system = spec.model.system()
    law = replace(spec.excitation, eps=0.8, eps_c=0.5, phase_c=0.7)
    return system, law, first_order_terms(system, law)


@pytest.mark.parametrize("norm", [1e-3, 0.1, 0.6, 1.5, 4.0, 40.0, 800.0])
def test_expm_equals_scipy(norm):
    """Every Padé degree (3, 5, 7, 9 chosen by the 1-norm; 13 with squarings beyond 5.37) to rounding."""
    rng = np.random.default_rng(1)
    a = rng.standard_normal((9, 9)) - 2 * np.eye(9)
    a *= norm / np.max(np.sum(np.abs(a), axis=0))
    out = np.empty_like(a)
    expm_into(a, out, np.empty((WORK, 9, 9)), np.empty(9, dtype=np.int64), np.empty(9))
    expected = scipy.linalg.expm(a)
    assert np.max(np.abs(out - expected)) <= 1e-13 * max(1.0, np.max(np.abs(expected)))


@pytest.mark.parametrize("order", [2, 4])
def test_kernel_equals_the_reference(jeffcott_terms, order):
    system, law, (a0, terms, waves) = jeffcott_terms
    compiled = magnus_monodromy(a0, terms, waves, law.omega_ex, 24, order)
    reference = magnus_monodromy_reference(a0, terms, waves, law.omega_ex, 24, order)
    assert np.max(np.abs(compiled - reference)) <= 1e-10 * np.max(np.abs(reference))


def errors_against_rk4(jeffcott_terms, order, counts):
    """Relative errors of the monodromy matrix against RK4 at 5120 steps (error ~1e-15)."""
    system, law, (a0, terms, waves) = jeffcott_terms
    reference = monodromy(system, law, 5120)
    return [np.linalg.norm(magnus_monodromy(a0, terms, waves, law.omega_ex, n, order) - reference)
            / np.linalg.norm(reference) for n in counts]


def test_order_four_and_agreement_with_rk4(jeffcott_terms):
    """The commutator-free Magnus method: the error falls 16× per halving (measured 15.5 from 64 to 128
    sub-intervals) and reaches 1e-8 with 512 (measured 2.4e-9)."""
    errors = errors_against_rk4(jeffcott_terms, 4, (64, 128, 512))
    assert 14 <= errors[0] / errors[1] <= 18
    assert errors[2] <= 1e-8


def test_order_two_by_step_halving(jeffcott_terms):
    """The exponential midpoint rule: 4× per halving (measured 3.95 from 64 to 128, error 4.7e-4 at 128)."""
    errors = errors_against_rk4(jeffcott_terms, 2, (64, 128))
    assert 3.5 <= errors[0] / errors[1] <= 4.5
    assert errors[1] <= 1e-3


def test_stiff_constant_system_is_exact():
    """ẋ = A x with eigenvalues −1e6 and −1 ± 50i (1/s), ε = 0: any number of sub-intervals gives exp(AT), T = 1 s,
    where RK4 would need T·1e6/2.8 ≈ 3.6e5 steps a period to stay stable."""
    rotation = np.linalg.qr(np.array([[1.0, 2.0, 0.0], [0.5, 1.0, 1.0], [0.0, 1.0, 3.0]]))[0]
    diagonal = np.array([[-1e6, 0.0, 0.0], [0.0, -1.0, 50.0], [0.0, -50.0, -1.0]])
    a0 = rotation @ diagonal @ rotation.T
    exact = np.zeros((3, 3))
    exact[1:, 1:] = np.exp(-1.0) * np.array([[np.cos(50.0), np.sin(50.0)], [-np.sin(50.0), np.cos(50.0)]])
    exact = rotation @ exact @ rotation.T
    terms = np.zeros((1, 3, 3))
    waves = pack_term("sin", 0.0, 0.0)[None, :]
    for order in (2, 4):
        for n in (1, 8):
            got = magnus_monodromy(a0, terms, waves, 2 * np.pi, n, order)
            # measured 4e-12: the 18 squarings at ‖A‖ = 1e6 cost a few digits
            assert np.max(np.abs(got - exact)) <= 1e-10 * np.max(np.abs(exact))
