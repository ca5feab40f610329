"""Timoshenko shear deformation of shaft-line segments against closed forms and the transfer matrices.

References: the Timoshenko beam frequency equation of a simply supported beam (Timoshenko, *Vibration
Problems in Engineering*, 1955, §62; e.g. Han, Benaroya & Wei, *J. Sound Vib.* 225, 1999, eq. 49), the
cantilever's tip deflection PL³/3EI + PL/κGA, and Cowper's shear coefficients (*J. Appl. Mech.* 33, 1966).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from builders import make_rotor

from antiresonance.analysis.linear import transfer_matrix as tm
from antiresonance.analysis.linear.modes import modes
from antiresonance.io.model_file import build
from antiresonance.models.shaft_line import Segment, ShaftLine, StationBearing, discretise

E, RHO, NU = 2.1e11, 7850.0, 0.3
PIN = 1e16  # N/m: the pinned supports' springs (their compliance shifts the 1st mode by ~1e-7)


def timoshenko_frequency(segment: Segment, length: float, n: int, shear: bool) -> float:
    r"""n-th natural frequency (rad/s) of a simply supported uniform beam with rotary inertia: the lower root of
    :math:`\frac{\rho^2 I}{\kappa G}\omega^4 - \bigl(\rho A + \rho I(1 + \frac{E}{\kappa G})k^2\bigr)\omega^2
    + EIk^4 = 0`, :math:`k = n\pi/L` (Rayleigh beam, :math:`G \to \infty`, without shear)."""
    area, inertia, k = segment.area, segment.second_moment, n * math.pi / length
    if not shear:
        return math.sqrt(E * inertia * k**4 / (RHO * area + RHO * inertia * k**2))
    kappa_g = segment.timoshenko_coefficient * segment.shear_modulus
    a = RHO**2 * inertia / kappa_g
    b = RHO * area + RHO * inertia * (1 + E / kappa_g) * k**2
    return math.sqrt((b - math.sqrt(b * b - 4 * a * E * inertia * k**4)) / (2 * a))


def pinned_beam(length, diameter, divisions, shear, inner=0.0) -> ShaftLine:
    segments, names = discretise([Segment(length, diameter, inner, E, RHO, NU)], ["a", "b"], [divisions])
    pins = tuple(StationBearing.from_rows(s, [[0.0, PIN, 0, 0, PIN, 0, 0, 0, 0]]) for s in ("a", "b"))
    return ShaftLine(segments, names, (), pins, (), gyroscopic=False, shear=shear)


def bending_frequencies(line: ShaftLine, count: int) -> np.ndarray:
    """The first ``count`` distinct frequencies (each appears twice, in y and in z)."""
    w = np.sort(modes(line.system(0.0)).natural_frequencies())
    return w[w > 1.0][0:2 * count:2]


def test_cowper_coefficient_limits():
    """Solid circle 6(1+ν)/(7+6ν); thin-walled tube 2(1+ν)/(4+3ν) (Cowper 1966, table 1)."""
    assert Segment(1.0, 0.1, 0.0, poisson_ratio=NU).timoshenko_coefficient == pytest.approx(
        6 * (1 + NU) / (7 + 6 * NU), rel=1e-14)
    thin = Segment(1.0, 0.1, 0.1 * (1 - 1e-7), poisson_ratio=NU).timoshenko_coefficient
    assert thin == pytest.approx(2 * (1 + NU) / (4 + 3 * NU), rel=1e-6)
    assert Segment(1.0, 0.1, shear_coefficient=0.75).timoshenko_coefficient == 0.75


def test_cantilever_tip_deflection_is_bending_plus_shear():
    """One Timoshenko segment clamped at end a, tip load P at end b: δ = PL³/3EI + PL/κGA, θ = PL²/2EI."""
    segment = Segment(0.3, 0.1, 0.04, E, RHO, NU)
    free = [4, 6]  # y and θy at end b
    stiffness = segment.stiffness(shear=True)[np.ix_(free, free)]
    deflection, slope = np.linalg.solve(stiffness, [1.0, 0.0])
    ei = E * segment.second_moment
    kga = segment.timoshenko_coefficient * segment.shear_modulus * segment.area
    assert deflection == pytest.approx(0.3**3 / (3 * ei) + 0.3 / kga, rel=1e-12)
    assert slope == pytest.approx(0.3**2 / (2 * ei), rel=1e-12)
    bending_only = np.linalg.solve(segment.stiffness()[np.ix_(free, free)], [1.0, 0.0])[0]
    assert bending_only == pytest.approx(0.3**3 / (3 * ei), rel=1e-12)


@pytest.mark.parametrize("shear", [False, True])
def test_pinned_stubby_beam_converges_to_the_closed_form(shear):
    """L/D = 3: the lumped model's first two modes converge at second order to the Timoshenko (or Rayleigh)
    closed form; measured errors at 64 segments 1.6e-5 / 1.6e-4 with shear, 4.8e-7 / 1.9e-5 without."""
    segment = Segment(0.3, 0.1, 0.0, E, RHO, NU)
    exact = np.array([timoshenko_frequency(segment, 0.3, n, shear) for n in (1, 2)])
    coarse = bending_frequencies(pinned_beam(0.3, 0.1, 32, shear), 2) / exact - 1
    fine = bending_frequencies(pinned_beam(0.3, 0.1, 64, shear), 2) / exact - 1
    assert np.all(np.abs(fine) < 3e-4)
    assert 3.0 < coarse[1] / fine[1] < 5.0  # halving the segments divides the 2nd-mode error by ~4


def test_shear_lowers_the_stubby_first_mode_by_the_closed_form_amount():
    """Shear lowers the 1st mode of an L/D = 3 hollow shaft (bore 0.4 D) by 11 %, as the closed forms say
    (to 1e-4); 7.9 % for the solid shaft."""
    segment = Segment(0.3, 0.1, 0.04, E, RHO, NU)
    expected = timoshenko_frequency(segment, 0.3, 1, True) / timoshenko_frequency(segment, 0.3, 1, False) - 1
    with_shear = bending_frequencies(pinned_beam(0.3, 0.1, 64, True, 0.04), 1)[0]
    without = bending_frequencies(pinned_beam(0.3, 0.1, 64, False, 0.04), 1)[0]
    assert -0.13 < expected < -0.09
    assert with_shear / without - 1 == pytest.approx(expected, abs=1e-4)


def test_transfer_matrix_roots_with_shear_match_the_assembled_eigenvalues():
    """The transfer matrices and the assembled model share the Timoshenko segments (a second method)."""
    line = replace(make_rotor(), shear=True)
    found, count = tm.roots(line, 300.0, 3000.0)
    lam = modes(line.system(300.0)).eigenvalues
    lo, hi = tm.region(3000.0)
    inside = lam[(lam.real > lo.real) & (lam.real < hi.real) & (lam.imag > lo.imag) & (lam.imag < hi.imag)]
    assert count == found.size == inside.size >= 6
    for root in found:
        assert np.min(np.abs(inside - root)) / abs(root) < 1e-6


def test_model_file_keys_switch_shear_on():
    data = {"model": {"type": "shaft_line"}, "runup": {"speed_end": 100.0, "acceleration": 1.0},
            "rotor": {"start": "a", "shear_deformation": True, "poisson_ratio": NU},
            "segment": [{"length": 0.3, "outer_diameter": 0.1, "divisions": 16, "end": "b"}],
            "bearing": [{"station": s, "coefficients": [[0.0, PIN, 0, 0, PIN, 0, 0, 0, 0]]} for s in ("a", "b")]}
    line = build(data).model
    assert line.shear and line.segments[0].poisson_ratio == NU
    assert bending_frequencies(line, 1)[0] == pytest.approx(
        bending_frequencies(pinned_beam(0.3, 0.1, 16, True), 1)[0], rel=1e-12)
    data["segment"][0]["shear_coefficient"] = 0.5
    softer = build(data).model
    assert softer.segments[0].timoshenko_coefficient == 0.5
    assert bending_frequencies(softer, 1)[0] < bending_frequencies(line, 1)[0]
