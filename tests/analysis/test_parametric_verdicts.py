"""Verdicts with modulated bearings agree with the Floquet exponents (issue 12, item 1).

The paper's Jeffcott rotor (examples/jeffcott.toml) with K and C modulated at ε = 0.8:

* at Ω_ex = 460 rad/s, just below twice its first natural frequencies (232.5 and 233.4 rad/s), the principal
  parametric resonance makes it unstable at every speed (its matrices do not depend on speed).  The run-up
  stops, calls it a parametric instability, and measures the growth rate of the motion within 5 % of the
  largest Floquet exponent's real part and its frequency at Ω_ex/2 (the principal resonance responds at half
  the pump frequency: Nayfeh & Mook, *Nonlinear Oscillations*, 1979, §5.2), while ``stability`` and
  ``response`` say unstable too;
* at Ω_ex = 600 rad/s the run-up through the combination resonances grows well above the unmodulated steady
  response; the Floquet check (stable) says that growth is forced, and the run goes on to the end, called
  stable, as the stability analysis says.  (On this speed-independent model the check is made once, before the
  run; on a shaft line it is made at the speed of each suspected growth:
  the last test.)

The RK4 stepper knows a Jeffcott bearing's clearance (``[bearing] clearance``).
"""

from __future__ import annotations

import numpy as np
import pytest
from builders import largest_real_part, onset, whirl_line
from conftest import EXAMPLE

from antiresonance.analysis.methods import model_run_up
from antiresonance.analysis.periodic.floquet import FloquetControl, floquet_growth
from antiresonance.analysis.periodic.range_stability import modulated_stability_threshold, parametric_stability
from antiresonance.analysis.transient.runup import RunUp
from antiresonance.analysis.transient.ttmm import ttmm_run_up
from antiresonance.bearings.excitation import Excitation
from antiresonance.io.model_file import load_model


def at(spec, omega_ex: float, eps: float = 0.8) -> Excitation:
    return spec.excitation.at_depth(eps).at_frequency(omega_ex)


def test_principal_parametric_resonance_stops_the_run_and_agrees_with_floquet(paper_spec):
    excitation = at(paper_spec, 460.0)
    rate, frequency = floquet_growth(paper_spec.model, excitation, 0.0)
    assert rate > 1.0 and abs(frequency) == pytest.approx(230.0, rel=1e-6)  # Ω_ex/2: the principal resonance
    result = model_run_up(paper_spec.model, excitation, RunUp(0.0, 300.0, 5.0))
    assert result.verdict == "unstable" and not result.stable
    assert result.message.startswith("unstable: parametric instability: amplitude grew")
    assert "largest Floquet exponent real part" in result.message
    growth = result.growth
    assert growth["max_real_per_s"] == pytest.approx(rate, rel=1e-12)
    assert growth["growth_rate_per_s"] == pytest.approx(rate, rel=0.05)  # measured from the motion
    assert abs(growth["frequency_rad_s"]) == pytest.approx(230.0, rel=0.01)
    assert growth["speed_end_rad_s"] < 100.0  # stopped early: the motion grows from the start
    assert len(result.floquet_checks) == 1 and result.floquet_checks[0]["max_real_per_s"] > 0
    # the stability analysis says the same, over any range
    check = modulated_stability_threshold(paper_spec.model, np.linspace(0.0, 300.0, 7), excitation=excitation)
    assert check.verdict == "unstable" and not check.stable
    assert check.parametric.onset_speed == 0.0 and "UNSTABLE at every speed" in check.message()


def test_combination_resonance_growth_is_checked_by_floquet_and_the_run_goes_on(paper_spec):
    excitation = at(paper_spec, 600.0)
    result = model_run_up(paper_spec.model, excitation, paper_spec.runup)
    assert result.verdict == "stable" and result.speeds[-1] > 0.99 * paper_spec.runup.speed_end
    # one Floquet check, before the run (the matrices do not depend on speed): stable, so growth is forced
    assert len(result.floquet_checks) == 1 and result.floquet_checks[0]["max_real_per_s"] < 0
    assert parametric_stability(paper_spec.model, excitation, 0.0, 2400.0).stable
    unmodulated = model_run_up(paper_spec.model, Excitation(), paper_spec.runup)
    assert unmodulated.floquet_checks == ()  # unmodulated, the eigenvalues decide: no Floquet check


def test_a_jeffcott_run_stops_at_its_bearing_clearance(paper_spec):
    runup = RunUp(0.0, 400.0, 20.0)
    free = model_run_up(paper_spec.model, Excitation(), runup)
    journal = free.curves()["journal_r"]
    assert free.stable and np.max(journal) > 3e-6
    tight = load_model(EXAMPLE, ["bearing.clearance=3e-6"]).model
    assert tight.bearing_clearance == 3e-6 and tight.parameters()["bearing_clearance_m"] == 3e-6
    result = model_run_up(tight, Excitation(), runup)
    assert result.verdict == "amplitude limit" and not result.stable
    assert "bearing clearance: the orbit at journal passed its radial clearance 3 µm" in result.message
    crossing = free.speeds[np.argmax(journal > 3e-6)]
    assert result.speeds[-1] == pytest.approx(crossing, abs=1.0)


def test_a_modulated_shaft_line_checks_each_growth_at_its_own_speed():
    # The speed-dependent whirl line (tests/builders.whirl_line: its forward mode goes unstable above the onset
    # of its eigenvalues) with its bearings modulated (ε = 0.2, Ω_ex = 300 rad/s), run up to twice the onset:
    # the growth past the onset is checked by Floquet at the speed it was seen (not before the run), found
    # growing, and not called parametric, because the unmodulated system grows there too.
    line = whirl_line()
    speed_onset = onset(line)
    result = ttmm_run_up(line, Excitation(0.2, 300.0), RunUp(0.0, 2.0 * speed_onset, 100.0))
    assert result.verdict == "unstable" and "parametric" not in result.message
    assert "unstable without the modulation too" in result.message
    (check,) = result.floquet_checks
    assert speed_onset < check["speed_rad_s"] < 1.5 * speed_onset and check["max_real_per_s"] > 0
    assert check["max_real_per_s"] == pytest.approx(
        floquet_growth(line, Excitation(0.2, 300.0), check["speed_rad_s"], 8, FloquetControl(basis="ritz"))[0],
        rel=1e-12)
    assert result.growth["max_real_unmodulated_per_s"] == pytest.approx(
        largest_real_part(line, check["speed_rad_s"]).real, rel=1e-6)
