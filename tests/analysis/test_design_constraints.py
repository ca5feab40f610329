"""Whole-range design checks: the target mode, the resonance speeds added to the stability grid, stability
verdicts, sideband flags, flat objectives."""

from dataclasses import replace

import numpy as np
import pytest
from builders import make_rotor, two_dof

from antiresonance.analysis.design.constraints import flat_objective, target_mode, verify_design
from antiresonance.analysis.periodic.range_stability import resonance_speeds, stability_speeds
from antiresonance.bearings.excitation import Excitation
from antiresonance.io.model_file import load_model


@pytest.fixture(scope="module")
def jeffcott():
    spec = load_model("examples/jeffcott.toml")
    return spec.model, spec.excitation


def test_target_is_the_mode_carrying_the_response(jeffcott):
    """Jeffcott at its 1st critical: modes 1 (232.5 rad/s, ζ 0.088) and 2 (233.4 rad/s, ζ 0.011) are a few
    rad/s apart; the disc's 90 µm peak is the lightly damped mode 2's."""
    model, _ = jeffcott
    assert target_mode(model.system(), 232.9) == 2


def test_resonance_speeds_of_a_speed_dependent_line():
    """Ω_ex set to ω1 + ω2 at 400 rad/s on a shaft line whose bearings stiffen with speed: the sum combination
    is found at 400 rad/s (interpolated between grid speeds 129 rad/s apart; ω1 + ω2 moves by 0.8 rad/s per
    100 rad/s there)."""
    line = make_rotor()
    values = np.linalg.eigvals(line.system(400.0).state_matrix())
    omegas = np.sort(values.imag[values.imag > 1.0])
    rows = resonance_speeds(line, float(omegas[0] + omegas[1]), np.linspace(0.0, 900.0, 8), orders=(1,))
    found = [r["speed_rad_s"] for r in rows if r["reason"] == "1·Ω_ex = ω2 + ω1"]
    assert found and min(abs(s - 400.0) for s in found) < 10.0


def test_principal_resonance_is_reported_unstable():
    """Textbook 2-DOF at Ω_ex = 2ω1, ε = 0.1 (growth 0.0023 1/s by averaging, tests/analysis/test_floquet.py):
    speed-independent, so one check, and it is unstable."""
    system = two_dof()
    omega1 = float(np.sort(np.abs(np.linalg.eigvals(system.state_matrix()).imag))[0])
    rows = stability_speeds(system, Excitation(eps=0.1, omega_ex=2 * omega1), 0.0, 10.0)
    assert len(rows) == 1 and not rows[0]["stable"] and rows[0]["max_real_per_s"] == pytest.approx(0.0023, rel=0.05)


def test_verify_design_fields_and_sideband(jeffcott):
    """Jeffcott, ε = 0.8 at Ω_ex = 700 rad/s: the Ω − Ω_ex sideband meets the 1st critical at Ω = 700 − 233 =
    467 rad/s inside the operating range and is flagged with its mode."""
    model, excitation = jeffcott
    point = replace(excitation, eps=0.8, omega_ex=700.0)
    fields = verify_design(model, point, 232.9, np.linspace(0.0, 720.0, 361), "disc_r", 720.0, (600.0, 1400.0, 50.0))
    assert {"omega_ex_rad_s", "eps", "stable_all_speeds", "unstable_speeds_rad_s", "operating_max_m",
            "operating_max_unmodulated_m", "critical_peak_m", "critical_peak_unmodulated_m", "sidebands",
            "on_range_edge", "basis"} <= set(fields)
    assert fields["stable_all_speeds"] and fields["on_range_edge"] is False
    near = [row for row in fields["sidebands"] if abs(row["speed_rad_s"] - 467.0) < 10.0]
    assert near and near[0]["mode"] in (1, 2) and near[0]["amplitude_m"] > 0
    assert fields["critical_peak_unmodulated_m"] == pytest.approx(107.16e-6, rel=2e-3)  # analytic disc r peak


def test_flat_objective():
    assert flat_objective(np.array([5.0, 5.01, 5.02, 7.0]), 1)
    assert not flat_objective(np.array([5.0, 5.5, 5.02, 7.0]), 1)


def test_stability_map_of_a_principal_resonance():
    """2-DOF textbook system, ε = 0.1: unstable only near Ω_ex = 2ω1 (band about ±0.005 ω1 wide at this depth),
    the same at every speed (its matrices do not depend on speed)."""
    from antiresonance.analysis.periodic.range_stability import stability_map

    system = two_dof()
    omega1 = float(np.sort(np.abs(np.linalg.eigvals(system.state_matrix()).imag))[0])
    grid = omega1 * np.array([1.6, 2.0, 2.4])
    result = stability_map(system, Excitation(eps=0.1, omega_ex=1.0), grid, [0.0, 5.0])
    assert result.max_real.shape == (3, 2) and np.all(result.max_real[:, 0] == result.max_real[:, 1])
    assert result.max_real[1, 0] > 0 and result.max_real[0, 0] < 0 and result.max_real[2, 0] < 0


def test_averaging_curve_of_the_target_mode():
    """The design figure's averaging curve follows the target mode: on the textbook 2-DOF system (modes damped
    0.001 and 0.05 1/s) near the difference combination, the target = mode 2 curve is mode 2's exponent, not the
    group's least-damped one; far from it, each is its mode's unmodulated decay rate."""
    from antiresonance.analysis.periodic.averaging import averaged_decay_rate, modal_form

    system = two_dof()
    law = Excitation(eps=0.03, omega_ex=1.0)
    form = modal_form(system, law)
    upper = np.flatnonzero(form.eigenvalues.imag > 0)
    second = int(upper[np.argmax(form.eigenvalues.imag[upper])])
    omegas = np.sort(form.eigenvalues.imag[upper])
    far, near = [0.3 * (omegas[1] - omegas[0])], [omegas[1] - omegas[0]]
    assert averaged_decay_rate(system, law, far, form=form, target=second)[0] == pytest.approx(
        -form.eigenvalues[second].real, rel=1e-9)
    least = averaged_decay_rate(system, law, near, form=form)[0]
    own = averaged_decay_rate(system, law, near, form=form, target=second)[0]
    assert own > least  # at the combination the target keeps more damping than the least-damped exponent
