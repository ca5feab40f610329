"""The method table: each model type gets its run-up, steady response and critical speeds in one place."""

from pathlib import Path

import numpy as np
import pytest
import scipy.linalg
from builders import make_rotor, two_dof

from antiresonance.analysis.linear.response import unbalance_response
from antiresonance.analysis.linear.transfer_matrix import unbalance_response as line_response
from antiresonance.analysis.methods import (
    ASSEMBLED,
    METHODS,
    find_critical_speeds,
    merged,
    methods_of,
    model_run_up,
    orbit_critical_speeds,
    steady_response,
)
from antiresonance.analysis.transient.runup import RunUp, run_up
from antiresonance.analysis.transient.ttmm import ttmm_run_up
from antiresonance.bearings.excitation import Excitation
from antiresonance.models.shaft_line import ShaftLine


def test_table_picks_by_type(jeffcott):
    assert methods_of(make_rotor()) is METHODS[ShaftLine]
    assert METHODS[ShaftLine].run_up is ttmm_run_up
    assert methods_of(jeffcott) is ASSEMBLED and methods_of(jeffcott.system()) is ASSEMBLED


def test_entry_points_equal_the_methods_they_name(jeffcott):
    """model_run_up / steady_response give exactly what the type's own method gives."""
    runup, excitation = RunUp(200.0, 280.0, 80.0), Excitation(eps=0.3, omega_ex=1300.0)
    direct = run_up(jeffcott.system(), excitation, runup)
    assert model_run_up(jeffcott, excitation, runup).peaks == direct.peaks
    speeds = np.linspace(0.0, 400.0, 41)
    np.testing.assert_array_equal(steady_response(jeffcott, speeds).amplitude,
                                  unbalance_response(jeffcott.system(), speeds).amplitude)
    line = make_rotor()
    np.testing.assert_array_equal(steady_response(line, speeds).amplitude, line_response(line, speeds).amplitude)
    assert model_run_up(line, excitation, RunUp(100.0, 150.0, 500.0)).step_rule["solver"] == "ttmm"


def undamped_frequencies(line: ShaftLine) -> np.ndarray:
    """√eig(K + K_b, M) of the assembled line: the independent reference for a non-gyroscopic rotor on
    constant, uncoupled, lightly damped bearings."""
    system = line.system(0.0)
    return np.sqrt(scipy.linalg.eigh(system.stiffness + system.bearing_stiffness, system.mass, eigvals_only=True))


def test_critical_speeds_with_constant_bearings():
    """Issue 10 item 6: a shaft line whose bearings are one-row speed tables (constant coefficients) has
    critical speeds (it had none: the response was swept from 0 to the tables' top, 0 rad/s).  Without
    gyroscopics or cross-coupling they are the undamped natural frequencies: the response peaks on a grid of
    0.25 % of the lowest mode, the light bearing damping shifting them by < 0.5 % (z first: k_zz = 0.6 k_yy)."""
    line = make_rotor(gyroscopic=False, speed_dependent=False, cross=0.0)
    found = find_critical_speeds(line, 2)
    assert len(found) == 2
    reference = undamped_frequencies(line)[:2]
    np.testing.assert_allclose([value for _, value in found], reference, rtol=0.006)
    assert [label for label, _ in found] == ["z critical 1", "y critical 1"]


def test_speed_dependent_tables_keep_their_span():
    """With tables that span speeds, the response is swept over their span as before (the first critical
    of the TM/TTMM cross-check rotor stays where the tests of analysis/test_design.py put it)."""
    from antiresonance.analysis.linear.transfer_matrix import line_critical_speeds

    line = make_rotor()
    assert find_critical_speeds(line, 1) == merged(line_critical_speeds(line, 1000.0))[:1]


def test_merged_joins_coincident_directions():
    rows = [("y critical 1", 100.0), ("z critical 1", 100.2), ("y critical 2", 300.0)]
    assert merged(rows) == [("y critical 1 / z critical 1", 100.0), ("y critical 2", 300.0)]


def test_assembled_critical_speeds_of_a_fixed_system():
    """A RotorSystem's critical speeds are its damped natural frequencies (speed-independent: exact)."""
    from antiresonance.analysis.linear.modes import modes

    system = two_dof()
    found = find_critical_speeds(system, 5)
    np.testing.assert_allclose([v for _, v in found], modes(system).natural_frequencies(), rtol=1e-12)
    assert [label for label, _ in found] == ["mode 1", "mode 2"]


@pytest.fixture
def jeffcott(paper_spec):
    return paper_spec.model


FLUID_FILM = Path(__file__).resolve().parents[2] / "examples" / "ross_tutorial_fluid_film.toml"


def test_split_critical_is_one_orbit_peak_at_its_largest_member():
    """Issue 21 item 8.  The ROSS tutorial rotor on plain bearings has a minor horizontal (z) peak at 109 rad/s
    under the orbit peak of the 1st critical (111 rad/s, disc orbit 105 µm against 17 µm of z at 109 rad/s):
    ``--speed critical1`` took the minor peak.  The orbit's critical is the member where the orbit is largest;
    critical speeds of two distinct orbit peaks stay apart (the Jeffcott's two modes, 233 and 1576 rad/s)."""
    from antiresonance.commands.options import resolve_speed
    from antiresonance.io.model_file import load_model

    line = load_model(FLUID_FILM).model
    labelled = find_critical_speeds(line, 2)
    assert [value for _, value in labelled] == pytest.approx([109.0, 111.0], abs=0.6)
    (label, speed), = orbit_critical_speeds(line, 1)
    assert speed == pytest.approx(111.0, abs=0.6) and "z critical 1" in label
    assert resolve_speed("critical1", line, announce=lambda _: None) == speed
    disc = steady_response(line, np.array([labelled[0][1], speed])).curves()["disk1_r"]
    assert disc[1] > 3 * disc[0]  # the chosen speed is the disc's large orbit, not the minor peak


def test_orbit_critical_speeds_keep_distinct_modes_apart(jeffcott):
    assert [value for _, value in orbit_critical_speeds(jeffcott, 2)] == pytest.approx(
        [value for _, value in find_critical_speeds(jeffcott, 2)])


def test_more_critical_speeds_keep_the_lower_ones():
    """Asking a shaft line for more critical speeds than its bearing tables' span holds swept from rest to far
    beyond it on a coarser grid and lost the peaks inside the span (the ROSS tutorial rotor on plain bearings:
    3 critical speeds started at 5730 rad/s, dropping 109 and 111 rad/s)."""
    from antiresonance.io.model_file import load_model

    line = load_model(FLUID_FILM).model
    assert find_critical_speeds(line, 3)[:2] == find_critical_speeds(line, 2)
