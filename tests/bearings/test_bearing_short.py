"""Short (Ocvirk) bearing closed form and the speed-table accessor.

References: Hamrock, *Fundamentals of Fluid Film Lubrication* (1994), ch. 11 (short-bearing load and attitude);
Friswell, Penny, Garvey & Lees, *Dynamics of Rotating Machines* (2010), sec. 5.5 (coefficients).
"""

import math

import numpy as np
import pytest

from antiresonance.bearings import geometry
from antiresonance.bearings.frames import journal_position, load_rotation
from antiresonance.bearings.short_bearing import (
    attitude_angle,
    dimensionless_coefficients,
    eccentricity_for_sommerfeld,
    load_capacity,
    short_bearing_coefficients,
    short_bearing_table,
)
from antiresonance.errors import InputError
from antiresonance.io.bearing_table import read_bearing_table, write_bearing_table


def short_force(position):
    """Static short-bearing film force in the (y, z) frame, units μωRL³/c², journal at e/c = position.

    F_r (along the line of centres, towards the journal's offset) = -ε²/(1-ε²)²,
    F_t (90° ahead of the line of centres, in rotation) = +πε/(4(1-ε²)^1.5): the film pushes the journal back
    and forward in the sense of rotation (Hamrock, ch. 11)."""
    e = math.hypot(*position)
    radial = np.asarray(position) / e
    ahead = np.array([-radial[1], radial[0]])
    return (-e * e / (1 - e * e) ** 2) * radial + (math.pi * e / (4 * (1 - e * e) ** 1.5)) * ahead


@pytest.mark.parametrize("eps", [0.2, 0.5, 0.8])
def test_stiffness_is_the_derivative_of_the_closed_form_force(eps):
    # K̄ = -dF/dq c/W must follow from the static force law on its own (second route to the same matrix).
    load = np.array([-1.0, 0.0])
    q0 = journal_position(eps, attitude_angle(eps), load)
    f0 = short_force(q0)
    w = np.hypot(*f0)
    assert w == pytest.approx(load_capacity(eps), rel=1e-12)
    np.testing.assert_allclose(-f0 / w, load, atol=1e-12)  # equilibrium: film force carries the load
    h = 1e-6
    k = np.zeros((2, 2))
    for j in range(2):
        dq = np.zeros(2)
        dq[j] = h
        k[:, j] = -(short_force(q0 + dq) - short_force(q0 - dq)) / (2 * h) / w
    r = load_rotation(load)
    k_bar, _ = dimensionless_coefficients(eps)
    np.testing.assert_allclose(r @ k @ r.T, k_bar, rtol=1e-7, atol=1e-7)


def test_sommerfeld_round_trip_and_damping_symmetry():
    b = geometry.plain(0.1, 0.02, 100e-6, 0.02)
    result = short_bearing_coefficients(b, [-2000.0, 0.0], 300.0)
    lhs = 2000.0 * b.clearance ** 2 / (b.viscosity * 300.0 * b.radius * b.length ** 3)
    assert load_capacity(result.eccentricity) == pytest.approx(lhs, rel=1e-10)
    assert eccentricity_for_sommerfeld(result.sommerfeld, 0.2) == pytest.approx(result.eccentricity, rel=1e-12)
    np.testing.assert_allclose(result.damping, result.damping.T, rtol=1e-12)
    assert math.degrees(result.attitude) == pytest.approx(math.degrees(attitude_angle(result.eccentricity)))


def test_speed_table_interpolates_round_trips_and_refuses_extrapolation(tmp_path):
    b = geometry.plain(0.18, 0.12, 180e-6, 0.03, name="bearing 1")
    speeds = np.linspace(50.0, 1600.0, 12)
    table = short_bearing_table(b, [-26e3, 0.0], speeds)
    k, c = table.coefficients(speeds[3])
    np.testing.assert_allclose(k, table.stiffness[3])
    mid = 0.5 * (speeds[3] + speeds[4])
    np.testing.assert_allclose(table.coefficients(mid)[1], 0.5 * (table.damping[3] + table.damping[4]))
    for name in ("t.nc", "t.csv"):
        back = read_bearing_table(write_bearing_table(table, tmp_path / name))
        np.testing.assert_allclose(back.stiffness, table.stiffness, rtol=1e-15)
        np.testing.assert_allclose(back.damping, table.damping, rtol=1e-15)
        np.testing.assert_allclose(back.load, [-26e3, 0.0])
    with pytest.raises(InputError, match=r"outside the speed range \[50, 1600\] rad/s of bearing 'bearing 1'"):
        table.coefficients(1700.0)
