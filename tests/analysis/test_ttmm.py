"""TTMM run-up: compiled kernel vs its NumPy reference, vs RK4 on the assembled model,
step halving, the nonlinear-force hook and instability detection."""

import numpy as np
import pytest
from builders import make_rotor

from antiresonance.analysis.transient.runup import RunUp, peak_changes, run_up
from antiresonance.analysis.transient.ttmm import newmark_reference, ttmm_run_up
from antiresonance.bearings.excitation import Excitation
from antiresonance.models.shaft_line import ShaftLine, StationBearing
from antiresonance.solvers.step_rule import StepControl

RUNUP = RunUp(100.0, 500.0, 200.0)  # through the 1st critical pair (≈ 250 and 260 rad/s)


def test_kernel_matches_numpy_reference():
    """Speed-dependent cross-coupled bearings, gyroscopics, modulation: the sweep equals a dense solve."""
    line = make_rotor()
    excitation = Excitation(eps=0.4, omega_ex=700.0, waveform="square")
    runup, h, n = RunUp(0.0, 400.0, 2000.0), 1e-4, 300
    result = ttmm_run_up(line, excitation, runup, StepControl(step=h), history_interval=h)
    reference = newmark_reference(line, excitation, runup, h, n)
    index = [4 * line.index(name) + c for name in ("left", "mid", "right") for c in (0, 1)]
    assert np.max(np.abs(result.history[:n] - reference[1:, index])) < 1e-10 * np.max(np.abs(reference))


@pytest.fixture(scope="module")
def linear_rotor():
    return make_rotor(gyroscopic=False, speed_dependent=False, cross=0.0)


@pytest.mark.parametrize("eps", [0.0, 0.3])
def test_peaks_agree_with_assembled_rk4(linear_rotor, eps):
    """Constant coefficients, no gyroscopics: RK4 on the assembled RotorSystem (step 2.8e-5 s, stability
    limited) is the independent reference; TTMM at 40 points per period agrees within 1% on every peak
    (measured 0.18% at ε = 0 and 0.21% at ε = 0.3)."""
    excitation = Excitation(eps=eps, omega_ex=400.0)
    ours = ttmm_run_up(linear_rotor, excitation, RUNUP, StepControl(points_per_period=40))
    theirs = run_up(linear_rotor.system(0.0), excitation, RUNUP)
    assert ours.stable and theirs.stable
    for dof in ("mid_y", "mid_z", "left_y", "right_z"):
        a = np.max(ours.curves()[dof])
        b = np.max(theirs.curves()[dof])
        assert abs(a - b) / b < 0.01, dof


def test_step_halving_converges(linear_rotor):
    """Newmark is second order: halving the step from N = 20 changes the peaks by well under 1%."""
    coarse = ttmm_run_up(linear_rotor, Excitation(), RUNUP, StepControl(points_per_period=20))
    fine = ttmm_run_up(linear_rotor, Excitation(), RUNUP, StepControl(points_per_period=40))
    finer = ttmm_run_up(linear_rotor, Excitation(), RUNUP, StepControl(points_per_period=80))
    first, second = peak_changes(coarse, fine)["max_relative_change"], peak_changes(fine, finer)["max_relative_change"]
    assert 0 < second < first < 0.01
    assert first / second > 2.5  # ≈ 4 for a second-order method


def test_nonlinear_hook_reproduces_an_added_linear_spring(linear_rotor):
    """A force −k_e y at the mid station, given through the hook and iterated within each step, gives the
    run of a rotor with that spring in a bearing table (the iteration's fixed point is the linear solve)."""
    k_extra = 2e6
    mid = 4 * linear_rotor.index("mid")

    def force(t, q, v):
        out = np.zeros_like(q)
        out[mid] = -k_extra * q[mid]
        return out

    spring = StationBearing.from_rows("mid", [[0.0, k_extra, 0, 0, 0, 0, 0, 0, 0]])
    stiffer = ShaftLine(linear_rotor.segments, linear_rotor.station_names, linear_rotor.added_masses,
                        linear_rotor.bearings + (spring,), linear_rotor.unbalances, gyroscopic=False)
    runup, h, n = RunUp(200.0, 300.0, 200.0), 2e-4, 400
    hooked = newmark_reference(linear_rotor, Excitation(), runup, h, n, bearing_force=force)
    direct = newmark_reference(stiffer, Excitation(), runup, h, n)
    assert np.max(np.abs(hooked - direct)) < 1e-8 * np.max(np.abs(direct))


def test_instability_is_reported_in_words():
    """Strong cross-coupled stiffness (k_yz = −k_zy = 1e8 N/m) destabilises the 1st forward mode."""
    line = make_rotor(cross=1e8, speed_dependent=False)
    result = ttmm_run_up(line, Excitation(), RunUp(100.0, 600.0, 500.0))
    assert not result.stable
    assert result.message.startswith("unstable: amplitude grew ×")
