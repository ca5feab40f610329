"""The film-force table against direct Reynolds solves, and the two exact properties it rests on
(:mod:`antiresonance.bearings.film_table`)."""

import math

import numpy as np
import pytest

from antiresonance.bearings import film_table, geometry
from antiresonance.bearings.reynolds import FilmContact, FilmModel, Grid

GRID = Grid(72, 8)


@pytest.fixture(scope="module")
def three_arc():
    bearing = geometry.adjustable(0.18, 0.12, 180e-6, 0.03, 3, 100.0)
    return film_table.build(bearing, GRID)


def test_pad_displacement_is_journal_motion_for_that_pad():
    """Property 1: a pad displaced by d along θ_p gives the force of the journal moved by d n_p (one pad)."""
    bearing = geometry.partial_arc(0.1, 0.05, 100e-6, 0.02, 120.0)
    bearing = bearing.with_displacements([0.0])
    film = FilmModel(bearing, GRID)
    d, rate = 0.07, -0.03
    n = np.array([math.cos(bearing.pads[0].centre_line), math.sin(bearing.pads[0].centre_line)])
    moved_pad = film.dimensionless_force((0.3, 0.2), (0.05, -0.1), np.array([d]), np.array([rate]))
    film.pressure[:] = 0.0
    moved_journal = film.dimensionless_force(np.array([0.3, 0.2]) + d * n, np.array([0.05, -0.1]) + rate * n)
    np.testing.assert_allclose(moved_pad, moved_journal, rtol=1e-8)


def test_force_scales_with_the_right_hand_side():
    """Property 2: at a fixed film, doubling the speed (ω and the velocities in cω alike) doubles the force
    (positive homogeneity of the cavitation problem)."""
    bearing = geometry.adjustable(0.18, 0.12, 180e-6, 0.03, 2, 150.0)
    film = FilmModel(bearing, GRID)
    low = film.force(300.0, (-60e-6, 40e-6), (0.01, -0.02))
    film.pressure[:] = 0.0
    high = film.force(600.0, (-60e-6, 40e-6), (0.02, -0.04))
    np.testing.assert_allclose(high, 2 * low, rtol=1e-7)


def test_three_arc_table_against_direct_solves(three_arc):
    """200 random states (|e| ≤ 0.95 c, |ė| ≤ 0.5 cω, pads ±0.1 c at rates ±0.1 cω), error measured in units of
    max(1 % W, 2 % |F|).  Measured at the default resolution (32 × 96 × 128) on four geometries, 400 states each
    (seed 7): 399-400 within 1 unit, the worst 0.76-1.09 units; with another seed one 2-arc state at 2.9 units
    (ε 0.90).  The worst states all lie near contact (ε > 0.85), where the active film changes shape.  Here:
    every state within 1 unit, median relative error < 3e-4."""
    report = film_table.accuracy(three_arc, 26000.0, 700.0, count=200, seed=3)
    assert report["states"] == 200
    assert report["passed"] == 200
    assert report["median_relative_error"] < 3e-4


def test_plain_bearing_uses_its_symmetry():
    bearing = geometry.plain(0.1, 0.05, 100e-6, 0.02)
    table = film_table.build(bearing, GRID)
    assert table.values.shape[2] == 1  # one φ column
    report = film_table.accuracy(table, 5000.0, 1000.0, count=200, seed=4)
    assert report["passed"] == 200


def test_equilibrium_force_matches_direct_solve(three_arc):
    from antiresonance.bearings.equilibrium import bearing_coefficients

    load = np.array([-26000.0, 0.0])
    static = bearing_coefficients(FilmModel(three_arc.bearing, GRID), 700.0, load)
    np.testing.assert_allclose(three_arc.force(700.0, static.position), -load, rtol=2e-3, atol=26.0)


def test_beyond_the_table_is_contact_in_words(three_arc):
    with pytest.raises(FilmContact, match="beyond the film table"):
        three_arc.force(700.0, (0.0, 0.995 * 180e-6))
