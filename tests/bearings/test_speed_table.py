"""SpeedTable interpolation and extrapolation: linear (the default, unchanged), PCHIP against a hand computation
and SciPy, shape preservation, linear extrapolation from the end slopes, and the breakpoints' stated error."""

import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator

from antiresonance.bearings.speed_table import BREAKPOINT_TOLERANCE, SpeedTable
from antiresonance.errors import InputError


def _rows(speeds, kyy, czz=None):
    """Rows whose K_yy is ``kyy``, K_zz twice it, C_zz ``czz`` (default 1e3), the rest 0."""
    czz = np.full(len(speeds), 1e3) if czz is None else czz
    return [[w, k, 0.0, 0.0, 2 * k, 1e3, 0.0, 0.0, c] for w, k, c in zip(speeds, kyy, czz)]


def test_pchip_matches_the_hand_computed_hermite_cubic():
    """x = (0, 1, 2), y = (0, 1, 4): secants 1 and 3, so PCHIP's slopes are d0 = 0 (the three-point end formula
    (3·1 − 3)/2), d1 = 2/(1/1 + 1/3) = 1.5 (harmonic mean) and d2 = (3·3 − 1)/2 = 4; at x = 0.5 the Hermite basis
    (1/2, 1/8, 1/2, −1/8) gives 0·½ + 0·⅛ + 1·½ − 1.5·⅛ = 0.3125, at x = 1.5: ½ + 1.5/8 + 2 − 4/8 = 2.1875."""
    table = SpeedTable.from_rows(_rows([0.0, 1.0, 2.0], [0.0, 1.0, 4.0]), interpolation="pchip")
    assert table.coefficients(0.5)[0][0, 0] == pytest.approx(0.3125, rel=1e-14)
    assert table.coefficients(1.5)[0][0, 0] == pytest.approx(2.1875, rel=1e-14)
    assert table.coefficients(0.5)[0][1, 1] == pytest.approx(0.625, rel=1e-14)  # every entry alike
    assert table.coefficients(1.0)[0][0, 0] == 1.0  # through the rows


def test_pchip_agrees_with_scipy_at_the_midpoints_and_linear_is_unchanged():
    rng = np.random.default_rng(23)
    speeds = np.cumsum(rng.uniform(50.0, 200.0, 9))
    kyy, czz = rng.uniform(1e6, 5e7, 9), rng.uniform(1e3, 1e5, 9)
    pchip = SpeedTable.from_rows(_rows(speeds, kyy, czz), interpolation="pchip")
    middle = 0.5 * (speeds[:-1] + speeds[1:])
    ours = np.array([pchip.coefficients(w) for w in middle])
    np.testing.assert_allclose(ours[:, 0, 0, 0], PchipInterpolator(speeds, kyy)(middle), rtol=1e-13)
    np.testing.assert_allclose(ours[:, 1, 1, 1], PchipInterpolator(speeds, czz)(middle), rtol=1e-13)
    linear = SpeedTable.from_rows(_rows(speeds, kyy, czz))  # the default
    assert linear.interpolation == "linear"
    assert [linear.coefficients(w)[0][0, 0] for w in middle] == list(np.interp(middle, speeds, kyy))
    np.testing.assert_array_equal(linear.breakpoints()[0], speeds)  # its own rows, as before


def test_pchip_stays_monotone_where_the_rows_are_and_does_not_overshoot():
    """A stiffening step (flat, a jump, flat): PCHIP is monotone on every interval and stays within each
    interval's end values, where a cubic spline through the same rows overshoots."""
    from scipy.interpolate import CubicSpline

    speeds = np.array([100.0, 200.0, 300.0, 400.0, 500.0, 600.0])
    kyy = np.array([1e7, 1e7, 1.05e7, 4e7, 4.1e7, 4.1e7])
    table = SpeedTable.from_rows(_rows(speeds, kyy), interpolation="pchip")
    fine = np.linspace(100.0, 600.0, 2001)
    k = np.array([table.coefficients(w)[0][0, 0] for w in fine])
    assert np.all(np.diff(k) >= 0)
    for a, b, low, high in zip(speeds[:-1], speeds[1:], kyy[:-1], kyy[1:]):
        inside = (fine >= a) & (fine <= b)
        assert np.all((k[inside] >= low - 1e-6) & (k[inside] <= high + 1e-6))
    spline = CubicSpline(speeds, kyy)(fine)
    assert np.min(np.diff(spline)) < 0 or np.max(spline) > kyy.max()  # what PCHIP avoids


def test_linear_extrapolation_goes_on_with_the_end_slopes_and_hold_holds():
    speeds, kyy = [100.0, 300.0, 600.0, 1000.0], [1e7, 1.2e7, 1.9e7, 2e7]
    curve = PchipInterpolator(speeds, kyy)
    pchip = SpeedTable.from_rows(_rows(speeds, kyy), extrapolate="linear", interpolation="pchip")
    low, high = curve.derivative()(100.0), curve.derivative()(1000.0)
    assert pchip.coefficients(20.0)[0][0, 0] == pytest.approx(1e7 - 80.0 * low, rel=1e-13)
    assert pchip.coefficients(1800.0)[0][0, 0] == pytest.approx(2e7 + 800.0 * high, rel=1e-13)
    assert pchip.speed_range == (0.0, np.inf)
    linear = SpeedTable.from_rows(_rows(speeds, kyy), extrapolate="linear")
    assert linear.coefficients(1800.0)[0][0, 0] == pytest.approx(2e7 + 800.0 * 1e6 / 400.0, rel=1e-13)
    held = SpeedTable.from_rows(_rows(speeds, kyy), extrapolate="hold", interpolation="pchip")
    assert held.coefficients(1800.0)[0][0, 0] == 2e7 and held.coefficients(20.0)[0][0, 0] == 1e7
    with pytest.raises(InputError, match="outside the speed range"):
        SpeedTable.from_rows(_rows(speeds, kyy), interpolation="pchip").coefficients(1800.0)


def test_pchip_breakpoints_follow_the_curve_within_the_stated_tolerance():
    """The piecewise-linear form the run-up kernels interpolate: within BREAKPOINT_TOLERANCE of the largest entry
    of the curve (checked here on a fine grid, not only at the cut midpoints), and over a run's range carrying
    the linear extrapolation exactly (``over``)."""
    speeds, kyy = [100.0, 300.0, 600.0, 1000.0], [1e7, 1.2e7, 1.9e7, 2e7]
    table = SpeedTable.from_rows(_rows(speeds, kyy), extrapolate="linear", interpolation="pchip")
    at, stiffness, _ = table.breakpoints()
    fine = np.linspace(100.0, 1000.0, 4001)
    chord = np.interp(fine, at, stiffness[:, 0, 0])
    curve = PchipInterpolator(speeds, kyy)(fine)
    assert np.max(np.abs(chord - curve)) < 1.2 * BREAKPOINT_TOLERANCE * 4e7  # largest K entry: K_zz = 4e7
    assert 0 < table.breakpoint_deviation <= BREAKPOINT_TOLERANCE
    run = table.over(0.0, 1500.0)
    for w in (0.0, 50.0, 1200.0, 1500.0):
        assert run.coefficients(w)[0][0, 0] == pytest.approx(table.coefficients(w)[0][0, 0], rel=1e-13)


@pytest.mark.parametrize("key,value", [("interpolation", "cubic"), ("extrapolate", "clamp")])
def test_an_unknown_interpolation_or_extrapolation_is_refused_by_name(key, value):
    with pytest.raises(InputError) as error:
        SpeedTable.from_rows(_rows([0.0, 1.0, 2.0], [1.0, 2.0, 3.0]), **{key: value})
    assert (error.value.key, error.value.value) == (key, value)
    assert "linear" in error.value.allowed
