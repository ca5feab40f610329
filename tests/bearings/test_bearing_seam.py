"""One bearing seam: constant, tabulated and Reynolds bearings answer the same protocol, each can be built from
another, tables refuse (or hold) outside their speeds, and the cross-coupling sign convention against ROSS."""

import math

import numpy as np
import pytest
from builders import make_rotor

from antiresonance.bearings import frames, geometry
from antiresonance.bearings.fluid_film import FluidFilmBearing
from antiresonance.bearings.linear import LinearBearing
from antiresonance.bearings.protocol import Bearing
from antiresonance.bearings.reynolds import Grid
from antiresonance.bearings.short_bearing import short_bearing_coefficients, short_bearing_table
from antiresonance.bearings.speed_table import SpeedTable
from antiresonance.errors import InputError
from antiresonance.models.shaft_line import ShaftLine, StationBearing

K = np.array([[4.0e8, 1.5e8], [-2.0e8, 3.0e8]])
C = np.array([[2.0e5, 1.0e4], [1.0e4, 3.0e5]])
PLAIN = geometry.plain(0.18, 0.12, 180e-6, 0.03, name="plain")
LOAD = np.array([-26e3, 0.0])
# ROSS 2.3.0 BearingFluidFlow on PLAIN at 700 rad/s (tests/validation/test_bearing_ross.py, recorded there):
# ROSS's frame is x horizontal, y vertical
ROSS_K = np.array([[301476793.94650954, 370441061.6686934], [-584790590.3049927, 220587592.04455566]])


def test_every_kind_of_bearing_answers_the_protocol():
    fluid = FluidFilmBearing(PLAIN, LOAD, Grid(48, 6), speeds=[300.0, 700.0])
    for bearing in (LinearBearing(K, C, "constant"), SpeedTable.from_rows([[0.0, *K.ravel(), *C.ravel()]]),
                    fluid.table(), fluid):
        assert isinstance(bearing, Bearing)
        speeds, k, c = bearing.breakpoints()
        assert k.shape == (speeds.size, 2, 2) and c.shape == (speeds.size, 2, 2)


def test_a_bearing_sampled_into_a_table_is_the_same_bearing():
    constant = LinearBearing(K, C, "constant")
    table = SpeedTable.sampled(constant, [100.0, 500.0, 900.0])
    for speed in (100.0, 333.0, 900.0):
        np.testing.assert_array_equal(table.coefficients(speed)[0], K)
    # the Reynolds geometry solved at each speed is what its own table holds (Newton tolerance 1e-9 W)
    fluid = FluidFilmBearing(PLAIN, LOAD, Grid(48, 6), speeds=[300.0, 700.0])
    sampled = SpeedTable.sampled(fluid, fluid.speeds)
    direct = fluid.table()
    np.testing.assert_allclose(sampled.stiffness, direct.stiffness, rtol=1e-6)
    np.testing.assert_allclose(sampled.damping, direct.damping, rtol=1e-6)
    assert direct.eccentricity[1] < direct.eccentricity[0] < 1  # faster → thicker film


def test_outside_its_speeds_a_table_names_itself_and_its_range_unless_held():
    table = short_bearing_table(PLAIN, LOAD, [100.0, 400.0, 800.0])
    with pytest.raises(InputError, match=r"outside the speed range \[100, 800\] rad/s of bearing 'plain'"):
        table.coefficients(50.0)
    held = table.holding()
    np.testing.assert_array_equal(held.coefficients(50.0)[0], table.stiffness[0])
    np.testing.assert_array_equal(held.coefficients(2000.0)[1], table.damping[-1])
    assert held.speed_range == (0.0, math.inf) and held.table_range == (100.0, 800.0)
    one_row = SpeedTable.from_rows([[300.0, *K.ravel(), *C.ravel()]])
    np.testing.assert_array_equal(one_row.coefficients(5000.0)[0], K)  # one speed: constant


def test_a_shaft_line_on_a_constant_bearing_equals_one_on_its_one_row_table():
    base = make_rotor(speed_dependent=False)
    constant = ShaftLine(base.segments, base.station_names, base.added_masses,
                         tuple(StationBearing(b.station, LinearBearing(K, C)) for b in base.bearings),
                         base.unbalances)
    rows = ShaftLine(base.segments, base.station_names, base.added_masses,
                     tuple(StationBearing.from_rows(b.station, [[0.0, *K.ravel(), *C.ravel()]])
                           for b in base.bearings), base.unbalances)
    a, b = constant.system(450.0), rows.system(450.0)
    np.testing.assert_array_equal(a.bearing_stiffness, b.bearing_stiffness)
    np.testing.assert_array_equal(a.bearing_damping, b.bearing_damping)
    assert [s.iy for s in a.bearing_slots] == [4 * base.index("left"), 4 * base.index("right")]


def whirl_work(stiffness: np.ndarray, radius: float = 1e-6) -> float:
    """Work (J) of the film force −K q on the journal over one forward circular whirl orbit of ``radius``,
    q = r (cos t, sin t), by quadrature (the sense of rotation is the first axis towards the second)."""
    t = np.linspace(0.0, 2 * math.pi, 20001)
    q = radius * np.array([np.cos(t), np.sin(t)])
    dq = radius * np.array([-np.sin(t), np.cos(t)])
    force = -stiffness @ q
    return float(np.trapezoid(np.sum(force * dq, axis=0), t))


@pytest.mark.parametrize("source", ["short bearing (closed form)", "Reynolds"])
def test_cross_coupling_feeds_forward_whirl_in_our_frame_and_in_ross(source):
    """Physical check of the sign convention: a rotating film drags the journal ahead in the sense of rotation.

    Ours: y up, z horizontal, rotation from +y towards +z.  A journal displaced up (+y) is pushed towards +z
    (−K_zy > 0), and over a forward whirl orbit (y → z) the film does positive work π r² (K_yz − K_zy) (the
    oil-whirl mechanism).  ROSS: x horizontal, y vertical, rotation from +x towards +y, with x_ROSS = −z and
    y_ROSS = y, so that the same film is positive-work over ROSS's forward orbit (x → y) as well."""
    if source == "Reynolds":
        stiffness = FluidFilmBearing(PLAIN, LOAD, Grid(72, 8)).coefficients(700.0)[0]
    else:
        stiffness = short_bearing_coefficients(PLAIN, LOAD, 700.0).stiffness
    assert -stiffness[1, 0] > 0 and stiffness[0, 1] > 0
    r = 1e-6
    work = whirl_work(stiffness, r)
    assert work == pytest.approx(math.pi * r * r * (stiffness[0, 1] - stiffness[1, 0]), rel=1e-6)
    assert work > 0
    in_ross = frames.to_ross(stiffness)
    assert whirl_work(in_ross, r) == pytest.approx(work, rel=1e-9)  # the same physical orbit
    np.testing.assert_array_equal(frames.from_ross(in_ross), stiffness)


def test_closed_form_circulation_is_positive_at_every_eccentricity():
    """Short bearing (Ocvirk, closed form), in the load frame:
    K̄_xy − K̄_yx = π[π²(1−ε²)(2+ε²) + 32ε² + 16ε⁴]/(ε√(1−ε²) Q^{3/2}) > 0, and the antisymmetric part of a 2×2 matrix does not change under the frame rotation, so
    the film feeds forward whirl at every ε, though K_zy itself changes sign at high ε."""
    from antiresonance.bearings.short_bearing import dimensionless_coefficients

    for eps in np.linspace(0.05, 0.95, 19):
        k_bar = dimensionless_coefficients(eps)[0]
        q = (math.pi ** 2 * (1 - eps ** 2) + 16 * eps ** 2) ** 1.5
        expected = math.pi * (math.pi ** 2 * (1 - eps ** 2) * (2 + eps ** 2) + 32 * eps ** 2 + 16 * eps ** 4) / (
            eps * math.sqrt(1 - eps ** 2) * q)
        assert k_bar[0, 1] - k_bar[1, 0] == pytest.approx(expected, rel=1e-12)
        in_yz = frames.from_load_frame(k_bar, LOAD)
        assert in_yz[0, 1] - in_yz[1, 0] == pytest.approx(expected, rel=1e-12)


def test_recorded_ross_film_does_the_same_work_as_ours():
    """ROSS's own numbers for the same plain bearing, read in its frame, also feed forward whirl, and mapped to
    ours they give work within 2 % of our film's (measured 0.7 %; the matrices differ by up to 7.4 %)."""
    r = 1e-6
    ross_work = whirl_work(ROSS_K, r)
    ours = FluidFilmBearing(PLAIN, LOAD, Grid(90, 10)).coefficients(700.0)[0]
    assert ross_work > 0
    assert whirl_work(frames.from_ross(ROSS_K), r) == pytest.approx(ross_work, rel=1e-9)
    assert whirl_work(ours, r) == pytest.approx(ross_work, rel=0.02)  # measured 0.7 %
