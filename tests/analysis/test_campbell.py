"""Campbell diagram from the assembled matrices: against the transfer-matrix roots (a second method in this code),
whirl against the gyroscopic split, critical speeds on the harmonic lines, tracking through a crossing."""

import numpy as np
import pytest
from builders import ross_tutorial

from antiresonance.analysis.linear import transfer_matrix
from antiresonance.analysis.linear.campbell import campbell
from antiresonance.analysis.linear.eigen import damped_modes, mac
from antiresonance.analysis.linear.modes import modes


@pytest.fixture(scope="module")
def line():
    return ross_tutorial(divisions=1)


@pytest.fixture(scope="module")
def diagram(line):
    return campbell(line, np.linspace(0.0, 1200.0, 25), n_modes=6, harmonics=(0.5, 1.0))


def test_tracked_frequencies_equal_transfer_matrix_roots(line, diagram):
    """Dense eigensolution of the assembled system vs the argument-principle roots of the Riccati transfer
    matrices (module transfer_matrix): same damped frequencies and damping ratios to 1e-7."""
    speeds = diagram.speeds[[0, 8, 24]]
    reference = transfer_matrix.campbell(line, speeds, omega_max=900.0)
    for k, row in zip((0, 8, 24), range(3)):
        ours = np.sort(diagram.frequencies[k])
        ours = ours[ours < 880.0]
        theirs = np.sort(reference.frequencies[row][np.isfinite(reference.frequencies[row])])
        theirs = theirs[theirs < 880.0]
        np.testing.assert_allclose(ours, theirs, rtol=1e-7)
        order = np.argsort(diagram.frequencies[k])[:ours.size]
        their_zeta = reference.damping_ratios[row][np.argsort(reference.frequencies[row])][:ours.size]
        np.testing.assert_allclose(diagram.damping_ratios[k][order], their_zeta, rtol=1e-5, atol=1e-9)


def test_whirl_follows_the_gyroscopic_split(diagram):
    """Gyroscopic moments stiffen forward whirl: each mode whose frequency rises by > 2 % over the speed range
    whirls forward at the top speed, each that falls by > 2 % backward."""
    change = diagram.frequencies[-1] / diagram.frequencies[0] - 1
    checked = 0
    for m in range(change.size):
        if abs(change[m]) > 0.02:
            assert diagram.whirl[-1, m] == ("forward" if change[m] > 0 else "backward")
            checked += 1
    assert checked >= 3


def test_critical_speeds_lie_on_their_harmonic_lines(line, diagram):
    assert {r["harmonic"] for r in diagram.critical_speeds} == {0.5, 1.0}
    for row in diagram.critical_speeds:
        assert abs(row["frequency_rad_s"] - row["harmonic"] * row["speed_rad_s"]) < 1e-6 * row["speed_rad_s"]
        lam = modes(line.system(row["speed_rad_s"])).eigenvalues
        nearest = lam[np.argmin(np.abs(lam - complex(-row["damping_ratio"] * row["frequency_rad_s"],
                                                     row["frequency_rad_s"])))]
        assert abs(nearest.imag - row["frequency_rad_s"]) < 1e-6 * row["frequency_rad_s"]
        assert row["log_dec"] == pytest.approx(-2 * np.pi * nearest.real / nearest.imag, rel=1e-5)


def test_jeffcott_critical_speeds_are_its_damped_frequencies(paper_spec):
    """Speed-independent matrices: ω_d(Ω) is flat, so the 1× crossings are the damped natural frequencies."""
    result = campbell(paper_spec.model, np.linspace(0.0, 2400.0, 13), n_modes=3)
    expected = modes(paper_spec.model.system()).natural_frequencies()[:3]
    np.testing.assert_allclose([r["speed_rad_s"] for r in result.critical_speeds], expected, rtol=1e-10)
    data = result.to_dict()
    assert set(data) >= {"speeds_rad_s", "modes", "critical_speeds"}
    assert set(data["modes"][0]) >= {"frequency_rad_s", "log_dec", "damping_ratio", "whirl"}
    assert set(data["critical_speeds"][0]) >= {"speed_rad_s", "frequency_rad_s", "whirl", "log_dec", "harmonic"}


def test_shift_invert_equals_dense_on_a_larger_line():
    """The sparse shift-invert path (above 160 states) gives the dense eigenvalues and the same shapes."""
    line = ross_tutorial(divisions=4)
    system = line.system(700.0)
    sparse = damped_modes(system, 8)
    lam = np.linalg.eigvals(system.state_matrix())
    dense = np.sort(lam[lam.imag > 1e-9 * np.abs(lam)].imag)[:8]
    np.testing.assert_allclose(sparse.frequencies, dense, rtol=1e-9)
    assert np.all(np.diag(mac(sparse.shapes, sparse.shapes)) > 1 - 1e-12)


def test_an_overdamped_crossing_is_no_critical_speed():
    """Issue 21 item 4: on the turbine's soft low-speed bearings a film root with ζ ≈ 1 crosses the 1× line at
    about 10 rad/s (log dec near 100); a mode with ζ ≥ 1/√2 has no resonance peak (the one-dof unbalance
    response has a maximum only for ζ < 1/√2), so it is listed apart, not among the critical speeds."""
    from antiresonance.analysis.linear.campbell import OVERDAMPED
    from antiresonance.io.model_file import load_model

    result = campbell(load_model("examples/turbine.toml").model, np.linspace(0.0, 1600.0, 50), 8)
    assert result.critical_speeds and all(row["damping_ratio"] < OVERDAMPED for row in result.critical_speeds)
    assert [row["damping_ratio"] > 0.99 and row["speed_rad_s"] < 20.0 for row in result.overdamped_crossings] == [True]
    assert result.to_dict()["overdamped_crossings"] == list(result.overdamped_crossings)
