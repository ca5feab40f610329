"""One excitation per bearing (BearingExcitations): the same law on every bearing is the whole-rotor law (RK4,
TTMM, Floquet), a law on one bearing only is the Fourier table that moves only that bearing, and TTMM and RK4
agree on it."""

import numpy as np
import pytest
from builders import make_rotor

from antiresonance.analysis.periodic.floquet import floquet
from antiresonance.analysis.transient.runup import RunUp, run_up
from antiresonance.analysis.transient.ttmm import ttmm_run_up
from antiresonance.bearings.excitation import Excitation
from antiresonance.bearings.periodic import BearingExcitations, PeriodicCoefficients
from antiresonance.errors import InputError
from antiresonance.solvers.step_rule import StepControl

LAW = Excitation(eps=0.4, omega_ex=700.0, eps_c=0.2, phase_c=0.3)
RUNUP = RunUp(100.0, 500.0, 200.0)


@pytest.fixture(scope="module")
def linear_rotor():
    return make_rotor(gyroscopic=False, speed_dependent=False, cross=0.0)


def test_the_same_law_on_every_bearing_is_the_whole_rotor_law(paper_system, linear_rotor):
    runup = RunUp(150.0, 320.0, 50.0)
    whole = run_up(paper_system, Excitation(0.6, 1338.24), runup)
    per_bearing = run_up(paper_system, BearingExcitations((Excitation(0.6, 1338.24),)), runup)
    assert whole.step == per_bearing.step
    np.testing.assert_allclose(per_bearing.envelope, whole.envelope, rtol=1e-12, atol=1e-18)
    line = make_rotor()
    ttmm_whole = ttmm_run_up(line, LAW, RUNUP)
    ttmm_each = ttmm_run_up(line, BearingExcitations((LAW, LAW)), RUNUP)
    np.testing.assert_allclose(ttmm_each.envelope, ttmm_whole.envelope, rtol=1e-12, atol=1e-18)
    system = linear_rotor.system(300.0)
    a = floquet(system, LAW)
    b = floquet(system, BearingExcitations((LAW, LAW)))
    np.testing.assert_allclose(np.sort_complex(b.multipliers), np.sort_complex(a.multipliers), atol=1e-10)


def test_a_law_on_one_bearing_is_the_fourier_table_that_moves_only_it(linear_rotor):
    """Sine law of depth ε on the left bearing only = PeriodicCoefficients with ε K_left sin θ, ε C_left sin θ on
    slot 0 and nothing on slot 1 (a second representation: one harmonic term per slot)."""
    system = linear_rotor.system(0.0)
    eps, omega_ex = 0.5, 600.0
    law = BearingExcitations((Excitation(eps, omega_ex), Excitation()))
    left = system.bearing_slots[0]
    index = np.ix_([left.iy, left.iz], [left.iy, left.iz])
    k_left, c_left = system.bearing_stiffness[index], system.bearing_damping[index]
    zeros = np.zeros((2, 1, 2, 2))
    sine_k, sine_c = zeros.copy(), zeros.copy()
    sine_k[0, 0], sine_c[0, 0] = eps * k_left, eps * c_left
    table = PeriodicCoefficients(omega_ex, zeros, sine_k, zeros, sine_c, np.array([k_left, k_left]),
                                 np.array([c_left, c_left]))
    control = StepControl(step=2e-5)
    ours, reference = run_up(system, law, RUNUP, control), run_up(system, table, RUNUP, control)
    np.testing.assert_allclose(ours.envelope, reference.envelope, rtol=1e-10, atol=1e-18)
    still = run_up(system, Excitation(), RUNUP, control)
    assert not np.allclose(ours.envelope, still.envelope, rtol=1e-3)


def test_ttmm_honours_a_law_per_bearing_as_rk4_does(linear_rotor):
    """Constant bearings, no gyroscopics: TTMM (40 points per period) against RK4 on the assembled system,
    the left bearing modulated only; every peak within 1 % (measured below 0.3 %), and not the whole-rotor run."""
    law = BearingExcitations((Excitation(0.4, 400.0), Excitation()))
    ours = ttmm_run_up(linear_rotor, law, RUNUP, StepControl(points_per_period=40))
    theirs = run_up(linear_rotor.system(0.0), law, RUNUP)
    whole = ttmm_run_up(linear_rotor, Excitation(0.4, 400.0), RUNUP, StepControl(points_per_period=40))
    for dof in ("mid_y", "mid_z", "left_y", "right_z"):
        a, b = np.max(ours.curves()[dof]), np.max(theirs.curves()[dof])
        assert abs(a - b) / b < 0.01, dof
    assert not np.allclose(ours.envelope, whole.envelope, rtol=1e-3)


def test_moving_bearings_share_one_excitation_frequency():
    with pytest.raises(InputError) as error:
        BearingExcitations((Excitation(0.2, 500.0), Excitation(0.0, 900.0), Excitation(0.3, 600.0)))
    assert error.value.key == "[2].excitation.omega_ex"
    law = BearingExcitations((Excitation(0.2, 500.0), Excitation(0.0, 900.0)))  # a still bearing may differ
    assert law.omega_ex == 500.0 and law.active and law.eps == 0.2
    rows_k, rows_c = law.kernel_terms()
    assert rows_k.shape == rows_c.shape == (2, 6) and rows_k[1, 1] == 0.0


def test_per_bearing_laws_scale_alike_to_a_depth_and_move_at_one_frequency():
    """A map's point of per-bearing laws (issue 11): ε scales every bearing's depths by one factor (the deepest
    to ε, each bearing's ε_C/ε_K kept), Ω_ex moves every bearing; a template of all-still bearings has nothing
    to scale."""
    from antiresonance.analysis.design.maps import at_depth

    laws = BearingExcitations((Excitation(0.3, 300.0, eps_c=0.15), Excitation(0.1, 300.0)))
    point = at_depth(laws, 0.15, 420.0)
    assert [(law.eps, law.eps_c, law.omega_ex) for law in point.laws] == [(0.15, 0.075, 420.0),
                                                                          (0.05, None, 420.0)]
    assert point.eps == 0.15 and point.omega_ex == 420.0
    assert not laws.scaled(0.0).active and laws.scaled(0.0).eps_damping == 0.0
    still = BearingExcitations((Excitation(0.0, 300.0), Excitation(0.0, 300.0)))
    assert at_depth(still, 0.0).eps == 0.0
    with pytest.raises(InputError, match="nothing|no shape to scale"):
        at_depth(still, 0.2)


def test_a_floquet_line_over_eps_of_per_bearing_laws_is_that_of_each_point(paper_system, linear_rotor):
    """The (Ω_ex, ε) map's continuation in ε on per-bearing laws (it raised a TypeError in
    ``dataclasses.replace``): the same law on every bearing gives the whole-rotor line, and unequal laws give
    at each ε the Floquet result of :func:`at_depth` there."""
    from antiresonance.analysis.design.maps import at_depth, floquet_line

    law = Excitation(0.4, 1338.24, eps_c=0.2)
    whole = floquet_line(paper_system, law, 1300.0, [0.2, 0.4])
    each = floquet_line(paper_system, BearingExcitations((law,)), 1300.0, [0.2, 0.4])
    np.testing.assert_allclose(each["decay_rate"], whole["decay_rate"], rtol=1e-9)
    system = linear_rotor.system(300.0)
    laws = BearingExcitations((Excitation(0.4, 700.0), Excitation(0.1, 700.0, eps_c=0.0)))
    line = floquet_line(system, laws, 650.0, [0.1, 0.3])
    for k, eps in enumerate((0.1, 0.3)):
        assert line["decay_rate"][k] == pytest.approx(floquet(system, at_depth(laws, eps, 650.0)).decay_rate,
                                                      rel=1e-9)
    assert line["decay_rate"][1] != pytest.approx(floquet_line(system, Excitation(0.4, 700.0), 650.0,
                                                               [0.1, 0.3])["decay_rate"][1], rel=1e-6)
