"""Run-up verdicts that agree with the eigenvalues: a growing whirl is found and measured (speed, growth
rate, frequency) on models whose instability onset is known from their eigenvalues; a numerical blow-up is
blamed on the step; an amplitude limit stops the run."""

from __future__ import annotations

import numpy as np
import pytest
from builders import largest_real_part, onset, whirl_line

from antiresonance.analysis.linear.modes import modes
from antiresonance.analysis.transient.rk4_stepper import AssembledRK4, rk4_stability_radius
from antiresonance.analysis.transient.runup import RunUp, run_up
from antiresonance.analysis.transient.ttmm import ttmm_run_up
from antiresonance.bearings.excitation import Excitation
from antiresonance.bearings.linear import LinearBearing
from antiresonance.models.jeffcott import JeffcottRotor
from antiresonance.solvers.step_rule import StepControl


@pytest.fixture(scope="module")
def line():
    return whirl_line()


@pytest.fixture(scope="module")
def line_onset(line):
    speed = onset(line)
    assert 200.0 < speed < 1500.0
    return speed


def test_eigenvalue_verdict_below_onset_is_stable(line, line_onset):
    result = ttmm_run_up(line, Excitation(), RunUp(0.0, 0.95 * line_onset, 100.0))
    assert result.stable and result.verdict == "stable"


def test_growing_whirl_above_onset_is_found_and_measured(line, line_onset):
    # Run-up through the onset: the run must stop soon after it, name the speeds of the growth (beginning no
    # earlier than where the eigenvalues say the mode is still well damped), and measure the growth rate and the
    # frequency of the motion against the eigenvalue of the unstable mode over the same speeds.
    result = ttmm_run_up(line, Excitation(), RunUp(0.0, 2.0 * line_onset, 100.0))
    assert not result.stable and result.verdict == "unstable"
    growth = result.growth
    assert growth["speed_end_rad_s"] > line_onset
    assert growth["speed_end_rad_s"] < 1.5 * line_onset  # the run stopped, far before the 1000× guard
    assert growth["speed_begin_rad_s"] > 0.8 * line_onset
    sigma = [largest_real_part(line, w).real for w in (growth["speed_begin_rad_s"], growth["speed_end_rad_s"])]
    assert sigma[0] * 1.1 - 1.0 < growth["growth_rate_per_s"] < sigma[1] * 1.1 + 1.0
    whirl = largest_real_part(line, growth["speed_end_rad_s"]).imag
    assert growth["frequency_rad_s"] == pytest.approx(abs(whirl), rel=0.03)  # forward whirl: positive
    assert growth["frequency_rad_s"] < 0.8 * growth["speed_end_rad_s"]  # subsynchronous, as an oil whip
    assert "forward whirl" in result.message and result.message.startswith("unstable: amplitude grew ×")


def test_constant_unstable_system_growth_rate_and_frequency_match_eigenvalue():
    # Strong follower stiffness on the Jeffcott rotor (speed-independent): the forward mode grows at Re λ > 0;
    # the run-up measures σ and ω of the motion within a few percent of that eigenvalue.
    q = 1.5e9
    bearing = LinearBearing([[4.0e8, q], [-q, 4.0e8]], 2.0e4 * np.eye(2))
    system = JeffcottRotor(5000.0, 500.0, 2.88e8, bearing, 1e-5).system()
    lam = modes(system).eigenvalues
    unstable = lam[np.argmax(lam.real)]
    result = run_up(system, Excitation(), RunUp(0.0, 400.0, 50.0))
    assert result.verdict == "unstable"
    assert result.growth["growth_rate_per_s"] == pytest.approx(unstable.real, rel=0.1)
    assert abs(result.growth["frequency_rad_s"]) == pytest.approx(abs(unstable.imag), rel=0.02)


def test_rk4_stability_radius():
    # RK4's stability interval on the negative real axis ends at 2.7853 (the real root of 1 + z + z²/2 + z³/6
    # + z⁴/24 = −1... i.e. |R| = 1), on the imaginary axis at 2√2 (|R(iy)|² = 1 − y⁶/72 + y⁸/576).
    radius = rk4_stability_radius(np.array([np.pi, np.pi / 2 + 1e-9]))
    assert radius[0] == pytest.approx(2.7853, abs=2e-3)
    assert radius[1] == pytest.approx(2 * np.sqrt(2), abs=2e-3)


def test_too_large_step_is_the_integrators_fault(paper_system):
    stable = AssembledRK4(paper_system).stable_step(Excitation())
    lam_max = np.max(np.abs(modes(paper_system).eigenvalues))
    assert stable == pytest.approx(2.785 / lam_max, rel=0.01)  # set by the real overdamped journal root
    result = run_up(paper_system, Excitation(), RunUp(0.0, 300.0, 50.0), StepControl(step=1.2 * stable))
    assert result.verdict == "numerical" and not result.stable
    assert "not of the system" in result.message and f"{stable:.3e} s" in result.message
    fine = run_up(paper_system, Excitation(), RunUp(0.0, 300.0, 50.0), StepControl(step=0.9 * stable))
    assert fine.stable  # the same system with a stable step


def test_amplitude_limit_stops_the_run(paper_system):
    free = run_up(paper_system, Excitation(), RunUp(0.0, 400.0, 20.0))
    peak = np.max(free.envelope[:, 0, 2])  # disc orbit radius
    limited = run_up(paper_system, Excitation(), RunUp(0.0, 400.0, 20.0, amplitude_limit=0.5 * peak))
    assert limited.verdict == "amplitude limit" and not limited.stable
    assert limited.speeds[-1] < free.speeds[np.argmax(free.envelope[:, 0, 2])]
    assert "amplitude_limit" in limited.message
    assert run_up(paper_system, Excitation(), RunUp(0.0, 400.0, 20.0, amplitude_limit=2 * peak)).stable


def test_amplitude_limit_is_validated():
    from antiresonance.errors import InputError

    for bad in (0.0, -1e-5, float("nan"), float("inf")):
        with pytest.raises(InputError):
            RunUp(0.0, 100.0, 1.0, amplitude_limit=bad)


def test_a_run_stops_at_a_bearing_clearance_and_says_so():
    """A shaft-line bearing with a radial clearance: the run-up stops the first step its journal orbit passes
    it (here 2 µm, below the steady orbit at the bearing), with the station and the clearance in the words and
    the verdict "amplitude limit"; without the clearance the same run is stable."""
    from dataclasses import replace as swap

    from builders import make_rotor

    line = make_rotor()
    runup = RunUp(100.0, 500.0, 200.0)
    free = ttmm_run_up(line, Excitation(), runup)
    assert free.stable and np.max(free.curves()["left_r"]) > 2e-6
    tight = swap(line, bearings=(swap(line.bearings[0], clearance=2e-6), line.bearings[1]))
    result = ttmm_run_up(tight, Excitation(), runup)
    assert not result.stable and result.verdict == "amplitude limit"
    assert "bearing clearance: the orbit at left passed its radial clearance 2 µm" in result.message
    crossing = free.speeds[np.argmax(free.curves()["left_r"] > 2e-6)]
    assert result.speeds[-1] == pytest.approx(crossing, abs=2 * runup.acceleration * 2 * np.pi / crossing + 1.0)


def test_the_whirl_of_a_growing_motion_is_measured_without_the_unbalance_response():
    """Issue 21 item 2: a whip at 0.42 × the running speed growing under a synchronous unbalance response ten
    times larger (an elliptical orbit: forward and backward parts) was reported at the synchronous frequency.
    The bands the forced response sweeps (±Ω(t) of the run-up's unbalance) are left out of the spectral peak:
    the frequency is the whip's to 0.5 % and the growth rate its own."""
    from types import SimpleNamespace

    from antiresonance.analysis.transient.driver import forced_frequencies, measured_whirl
    from antiresonance.solvers.envelope import RING

    runup, law = RunUp(0.0, 700.0, 40.0), Excitation()
    t = np.linspace(13.0, 14.0, min(RING, 4000))  # Ω from 520 to 560 rad/s
    phi = runup.speed_start * t + 0.5 * runup.acceleration * t**2
    whip, sigma = 0.42 * 540.0, 1.5
    w = (10.0 * np.exp(1j * phi) + 3.0 * np.exp(-1j * phi) * (1 + 0.1 * (t - 13.0))
         + 0.5 * np.exp((sigma + 1j * whip) * (t - 13.0)))
    ring = np.zeros((RING, 3))
    ring[:t.size] = np.column_stack([t, w.real, w.imag])
    recorder = SimpleNamespace(ring=ring, ring_shift=0)
    frequency, rate = measured_whirl(recorder, t.size, 0, 13.0, lambda at: forced_frequencies(runup, law, at))
    assert frequency == pytest.approx(whip, rel=5e-3)
    assert rate == pytest.approx(sigma, rel=0.05)
    unfiltered, _ = measured_whirl(recorder, t.size, 0, 13.0)
    assert abs(unfiltered) > 500.0  # without the forced part removed: the unbalance response's frequency


def test_growth_words_never_print_inf():
    """Issue 21's adversarial class "inf printed in results": a growth from a zero amplitude, or over no time,
    is said in words (the JSON copy is already null)."""
    from antiresonance.analysis.transient.driver import growth_words

    assert growth_words(3.5, 0.25, (100.0, 120.0)) == ("amplitude grew ×3.5 between Ω = 100.0 and 120.0 rad/s "
                                                       "(growth rate 0.25 1/s)")
    text = growth_words(float("inf"), float("inf"), (100.0, 120.0))
    assert "inf" not in text and "from zero" in text and "not measurable" in text
