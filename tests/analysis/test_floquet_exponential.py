"""The exponential-integrator monodromy matrix (floquet.integration, exponential_monodromy): its Floquet exponents
equal the RK4 ones within the stated tolerance (decay rates to 1e-4 (|Re ρ| + 1 1/s)), the rule keeps RK4 where
its steps are few or fixed and takes the exponential integrator on the stiff Ritz basis of the 180-dof
plain-bearing rotor (8370 RK4 steps a period)."""

from dataclasses import replace

import numpy as np
import pytest

import antiresonance.analysis.periodic.floquet as floquet_module
from antiresonance.analysis.design.maps import at_depth
from antiresonance.analysis.periodic.floquet import (
    EXPONENTIAL_TOLERANCE,
    FloquetControl,
    check_basis,
    floquet_growth,
    floquet_path,
    integration,
)
from antiresonance.io.model_file import load_model


def assert_within_tolerance(exponential, rk4, tolerance=EXPONENTIAL_TOLERANCE):
    ok = exponential.resolved & rk4.resolved
    real = np.abs(exponential.exponents.real - rk4.exponents.real)[ok] / (np.abs(rk4.exponents.real[ok]) + 1.0)
    imag = np.abs(exponential.exponents.imag - rk4.exponents.imag)[ok] / (np.abs(rk4.exponents[ok]) + 1.0)
    assert ok.sum() >= 4 and np.max(real) <= tolerance and np.max(imag) <= tolerance


@pytest.fixture(scope="module")
def jeffcott():
    spec = load_model("examples/jeffcott.toml")
    return spec.model.system(), replace(spec.excitation, eps=0.8, eps_c=0.5, phase_c=0.7)


def test_jeffcott_stays_on_rk4_and_the_forced_exponential_agrees(jeffcott, monkeypatch):
    """The Jeffcott rotor's 48 RK4 steps (stiff root −12770 1/s) stay RK4; forced, the exponential path's
    exponents along the continuation equal RK4's (at 4× its steps, error ~1e-12) within the tolerance."""
    system, law = jeffcott
    assert integration(system, law, FloquetControl()).method == "rk4"
    assert integration(system, law, FloquetControl(steps=4000), method="exponential").method == "rk4"
    reference = floquet_path(system, law, (0.5, 1.0), FloquetControl(points_per_period=160))
    monkeypatch.setattr(floquet_module, "MONODROMY_METHOD", "exponential")
    results = floquet_path(system, law, (0.5, 1.0))
    for got, expected in zip(results, reference):
        assert got.integrator == "exponential" and expected.integrator == "rk4"
        assert_within_tolerance(got, expected)


@pytest.fixture(scope="module")
def two_disc():
    spec = load_model("benchmarks/data/two_disc_180dof.toml")
    system = spec.model.system(110.0)
    return spec.model, system, at_depth(spec.excitation, 0.8, 300.0)


def test_stiff_ritz_basis_takes_the_exponential_and_agrees_with_rk4(two_disc, monkeypatch):
    """180 dof, 8 Ritz modes + 4 static shapes (24 states), Ω = 110, Ω_ex = 300, ε = 0.8: 8370 RK4 steps (root
    −4.4e5 1/s) against 128 sub-intervals; the least-damped and target decay rates and the growth verdict equal
    RK4's within the tolerance (measured 1.3e-5 of |Re ρ| + 1)."""
    model, system, law = two_disc
    control = FloquetControl(basis="ritz")
    plan = integration(system, law, control, check_basis(system, 8, "ritz"))
    assert plan.method == "exponential" and plan.rk4_steps == 8370
    exponential = floquet_path(system, law, (1.0,), control, 8)[-1]
    growth = floquet_growth(model, law, 110.0, 8, control)
    monkeypatch.setattr(floquet_module, "MONODROMY_METHOD", "rk4")
    rk4 = floquet_path(system, law, (1.0,), control, 8)[-1]
    assert exponential.integrator == "exponential" and exponential.n_steps < 400 and rk4.n_steps == 8370
    assert_within_tolerance(exponential, rk4)
    assert abs(growth[0] - float(np.max(rk4.exponents.real))) <= EXPONENTIAL_TOLERANCE * (abs(growth[0]) + 1)
